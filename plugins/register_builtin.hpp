#pragma once
/// @file
/// @brief Explicit registration of the built-in bias strategies (no static self-registration: the linker drops
/// unreferenced registrars in static libraries, STYLE.md 1.4 #4). Call once per registry, e.g. from the engine
/// or the CLI, before loading third-party plugins (plugins/plugin_loader.hpp).
#include "init/registry.hpp"

namespace shipnav::plugins {

/// Adds every built-in strategy with a one-line description: mean, median, ncc, least_squares, fft,
/// butterworth (the paper's estimators, METHOD.md section 5) and the baselines none, static, ekf. Throws
/// std::invalid_argument if one of the names is already registered.
void register_builtin_strategies(init::StrategyRegistry& registry);

}  // namespace shipnav::plugins

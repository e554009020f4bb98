#pragma once
/// @file
/// @brief What `shipnav init` and `shipnav demo` share to run the bias initialization from a resolved config:
/// the strategy registry (built-in strategies, the X/Y refiners, the plugins of init.plugin_paths), the
/// InitConfig with the `init.xy` selection, and the truth biases of a simulated voyage.
#include "init/init_config.hpp"
#include "init/init_report.hpp"
#include "init/registry.hpp"
#include "io/config.hpp"
#include "nav/simulator.hpp"

namespace shipnav::app {

/// The built-in strategies and X/Y refiners, then the libraries of cfg.init.plugin_paths (throws
/// plugins::PluginLoadError, a std::invalid_argument, naming a library that cannot be loaded).
init::StrategyRegistry make_strategy_registry(const io::Config& cfg);

/// cfg.init with the X/Y refiner selected by `init.xy.method` (and its parameters); none keeps it empty.
init::InitConfig init_config_of(const io::Config& cfg);

/// The truth of a simulated voyage for the error tables: the realised mean bias of the simulated IMU (and the
/// configured constant beside it).
init::TruthBiases truth_biases_of(const SimulatedVoyage& voyage);

}  // namespace shipnav::app

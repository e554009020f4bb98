#pragma once
/// @file
/// @brief The horizontal accelerometer refiners (METHOD.md section 6): `xy_ceres` (Ceres bounded
/// least squares over the per-epoch altitude residuals, init/xy_objective.hpp) and `xy_grid` (the paper's
/// coordinate-descent grid loop, the baseline). Explicit registration, like register_builtin.hpp.
#include <memory>

#include "init/registry.hpp"
#include "init/xy_config.hpp"

namespace shipnav::plugins {

/// Adds "xy_ceres" and "xy_grid". Their factories read the `init.xy` options from the StrategyParams
/// (init::xy_config_from_params; keys = the YAML names, see init::to_params) and reject unknown keys.
/// Throws std::invalid_argument if a name is already registered.
void register_xy_refiners(init::StrategyRegistry& registry);

/// Direct construction with typed options (tests, benchmarks, the engine). Throws std::invalid_argument
/// when config.validate() fails.
std::unique_ptr<init::XyRefiner> make_xy_ceres_refiner(const init::XyRefineConfig& config);
std::unique_ptr<init::XyRefiner> make_xy_grid_refiner(const init::XyRefineConfig& config);

}  // namespace shipnav::plugins

#include "plugins/register_xy.hpp"

#include <utility>

namespace shipnav::plugins {

namespace {

/// Factory for the registry: the `init.xy` keys from the params, unknown keys rejected.
template <class Make>
init::RefinerFactory factory(const char* name, Make make) {
  return [name, make](const init::StrategyParams& params) {
    const init::XyRefineConfig c = init::xy_config_from_params(params);
    params.require_all_used(name, init::xy_param_keys());
    return make(c);
  };
}

}  // namespace

void register_xy_refiners(init::StrategyRegistry& registry) {
  registry.add_refiner("xy_ceres",
                       "X/Y (optionally Z) accelerometer bias by Ceres least squares over the altitude residuals of "
                       "EKF re-runs (METHOD.md section 6)",
                       factory("xy_ceres", make_xy_ceres_refiner));
  registry.add_refiner("xy_grid",
                       "X/Y accelerometer bias by the paper's coordinate-descent grid loop (0.01 m/s^2 steps, then "
                       "golden-section refinement), same objective",
                       factory("xy_grid", make_xy_grid_refiner));
}

}  // namespace shipnav::plugins

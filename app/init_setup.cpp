#include "app/init_setup.hpp"

#include <string>

#include "plugins/plugin_loader.hpp"
#include "plugins/register_builtin.hpp"
#include "plugins/register_xy.hpp"

namespace shipnav::app {

init::StrategyRegistry make_strategy_registry(const io::Config& cfg) {
  init::StrategyRegistry registry;
  plugins::register_builtin_strategies(registry);
  plugins::register_xy_refiners(registry);
  plugins::load_strategy_plugins(cfg.init.plugin_paths, registry);
  return registry;
}

init::InitConfig init_config_of(const io::Config& cfg) {
  init::InitConfig c = cfg.init;
  c.xy = {};
  if (cfg.init_xy.method != init::XyMethod::kNone) {
    c.xy.method = init::to_string(cfg.init_xy.method);
    c.xy.params = init::to_params(cfg.init_xy).values();
  }
  return c;
}

init::TruthBiases truth_biases_of(const SimulatedVoyage& voyage) {
  init::TruthBiases t;
  t.bias << voyage.injected.gyro_bias_mean_radps, voyage.injected.accel_bias_mean_mps2;
  init::Vector6d c;
  c << voyage.injected.imu.gyro_bias_radps, voyage.injected.imu.accel_bias_mps2;
  t.constant = c;
  t.source = "simulation (realised mean bias of the simulated IMU, seed " + std::to_string(voyage.injected.seed) + ")";
  return t;
}

}  // namespace shipnav::app

#include <cmath>
#include <stdexcept>
#include <string>

#include "filters/replay.hpp"
#include "plugins/strategies.hpp"

namespace shipnav::plugins {

std::unique_ptr<init::BiasInitializer> EkfBaselineStrategy::from_params(const init::StrategyParams& params) {
  EkfBaselineOptions o;
  o.start_from_prior = params.boolean("start_from_prior", o.start_from_prior);
  o.use_prior_covariance = params.boolean("use_prior_covariance", o.use_prior_covariance);
  o.average_last_s = params.number("average_last_s", o.average_last_s, 0.0, 1e6);
  params.require_all_used("ekf", {"start_from_prior", "use_prior_covariance", "average_last_s"});
  return std::make_unique<EkfBaselineStrategy>(o);
}

init::BiasEstimate EkfBaselineStrategy::estimate(const init::StrategyContext& context) const {
  if (context.window == nullptr) throw std::invalid_argument("ekf: no initialization window was given");
  if (context.ekf == nullptr) throw std::invalid_argument("ekf: no filter configuration was given");
  const init::InitWindow& w = *context.window;
  if (w.imu.size < 2) throw std::invalid_argument("ekf: fewer than two IMU samples in the window");

  filters::EkfConfig cfg = *context.ekf;
  cfg.freeze_gyro_bias = false;  // the conventional method: the filter estimates the biases itself
  cfg.freeze_accel_bias = false;
  filters::ReplayOptions opt;
  opt.collect_solutions = false;
  opt.output_interval_s = 1.0;
  if (w.end_ns > w.start_ns) {
    opt.start_ns = w.start_ns;
    opt.end_ns = w.end_ns - 1;  // the window is [start, end); run_replay's end is inclusive
  }
  filters::BiasSeed seed;
  if (opt_.start_from_prior) {
    seed.gyro_bias_radps = context.prior.gyro_bias_radps;
    seed.accel_bias_mps2 = context.prior.accel_bias_mps2;
  }
  if (opt_.use_prior_covariance) {
    seed.covariance = context.prior.covariance;
  } else {
    // NOTE(plugins): the filter's own initial bias sigmas (EkfConfig::initial), not the prior's covariance:
    // a prior that is only a config value (1e-8 default) would pin the biases and defeat the baseline.
    seed.covariance.setZero();
    seed.covariance.diagonal().head<3>() = cfg.initial.gyro_bias_radps.array().square();
    seed.covariance.diagonal().tail<3>() = cfg.initial.accel_bias_mps2.array().square();
  }
  opt.bias_seed = seed;

  const TimeNs t_end = w.end_ns > w.start_ns ? w.end_ns : w.imu[w.imu.size - 1].t_ns;
  const TimeNs avg_from = t_end - from_seconds(opt_.average_last_s);
  init::Vector6d sum = init::Vector6d::Zero();
  std::size_t n_avg = 0;
  const filters::SolutionCallback on_solution = [&](const filters::NavSolution& s) {
    if (opt_.average_last_s <= 0.0 || s.t_ns < avg_from || !s.valid) return;
    sum.head<3>() += s.state.gyro_bias_b;
    sum.tail<3>() += s.state.accel_bias_b;
    ++n_avg;
  };
  const filters::ReplayResult r =
      filters::run_replay(cfg, filters::ReplayInputs{w.imu, w.gnss, w.heading, w.speed_log}, opt, on_solution);
  if (!r.initialized) {
    throw std::invalid_argument("ekf: the filter never aligned in the window (needs IMU, a GNSS fix and a heading)");
  }
  const filters::NavSolution& f = r.final_solution;
  init::BiasEstimate e;
  if (opt_.average_last_s > 0.0) {
    if (n_avg == 0) {
      throw std::invalid_argument("ekf: no valid solution in the last average_last_s of the window");
    }
    e.bias = sum / static_cast<double>(n_avg);
  } else {
    e.bias.head<3>() = f.state.gyro_bias_b;
    e.bias.tail<3>() = f.state.accel_bias_b;
  }
  e.sigma.head<3>() = f.sigma_gyro_bias_radps;
  e.sigma.tail<3>() = f.sigma_accel_bias_mps2;
  if (!e.bias.allFinite() || !e.sigma.allFinite()) throw std::invalid_argument("ekf: the filter diverged (non-finite)");
  if (!f.valid) e.warnings.push_back("ekf: the final solution is flagged invalid (" + filters::alerts_to_string(f.alerts) + ")");
  const double run_s = to_seconds(f.t_ns - r.init_time_ns);
  e.diagnostics["ekf.run_s"] = run_s;
  e.diagnostics["ekf.gnss_fused"] = static_cast<double>(r.health.gnss_position.fused);
  e.diagnostics["ekf.heading_fused"] = static_cast<double>(r.health.heading.fused);
  e.diagnostics["ekf.averaged_solutions"] = static_cast<double>(n_avg);
  // The conventional method observes the horizontal accelerometer biases only through heading changes; say
  // so when the filter has learnt little about them (sigma above half its initial value).
  for (int k = 3; k < 5; ++k) {
    if (e.sigma[k] > 0.5 * cfg.initial.accel_bias_mps2[k - 3]) {
      e.warnings.push_back(std::string("ekf: ") + init::axis_name(static_cast<std::size_t>(k)) +
                           " is weakly observed over this window (sigma " + std::to_string(e.sigma[k]) + " m/s^2)");
    }
  }
  return e;
}

}  // namespace shipnav::plugins

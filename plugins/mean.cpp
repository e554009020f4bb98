#include <string>

#include "plugins/strategies.hpp"
#include "plugins/strategy_common.hpp"

namespace shipnav::plugins {

std::unique_ptr<init::BiasInitializer> MeanStrategy::from_params(const init::StrategyParams& params) {
  params.require_all_used("mean", {});
  return std::make_unique<MeanStrategy>();
}

init::BiasEstimate MeanStrategy::estimate(const init::StrategyContext& context) const {
  const init::DifferenceSeries& d = require_difference(context, "mean");
  init::BiasEstimate e;
  for (std::size_t a = 0; a < init::kAxes; ++a) {
    // METHOD.md section 5 #1: b = mean(d).
    e.bias[static_cast<Eigen::Index>(a)] = accurate_mean(d.diff[a]);
    e.sigma[static_cast<Eigen::Index>(a)] = batch_mean_sigma(d.diff[a]);
  }
  e.diagnostics["mean.samples"] = static_cast<double>(d.size());
  mark_horizontal_accel_unobservable(e, "mean");
  return e;
}

}  // namespace shipnav::plugins

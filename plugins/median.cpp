#include <string>

#include "plugins/strategies.hpp"
#include "plugins/strategy_common.hpp"

namespace shipnav::plugins {

std::unique_ptr<init::BiasInitializer> MedianStrategy::from_params(const init::StrategyParams& params) {
  params.require_all_used("median", {});
  return std::make_unique<MedianStrategy>();
}

init::BiasEstimate MedianStrategy::estimate(const init::StrategyContext& context) const {
  const init::DifferenceSeries& d = require_difference(context, "median", 1);
  init::BiasEstimate e;
  for (std::size_t a = 0; a < init::kAxes; ++a) {
    // METHOD.md section 5 #2: b = median(d) (breakdown point 50 %).
    e.bias[static_cast<Eigen::Index>(a)] = median_of(d.diff[a]);
    e.sigma[static_cast<Eigen::Index>(a)] = batch_median_sigma(d.diff[a].data(), d.diff[a].size());
  }
  e.diagnostics["median.samples"] = static_cast<double>(d.size());
  mark_horizontal_accel_unobservable(e, "median");
  return e;
}

}  // namespace shipnav::plugins

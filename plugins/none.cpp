#include <cmath>

#include "plugins/strategies.hpp"

namespace shipnav::plugins {

std::unique_ptr<init::BiasInitializer> NoneStrategy::from_params(const init::StrategyParams& params) {
  params.require_all_used("none", {});
  return std::make_unique<NoneStrategy>();
}

init::BiasEstimate NoneStrategy::estimate(const init::StrategyContext& context) const {
  init::BiasEstimate e;
  e.bias.head<3>() = context.prior.gyro_bias_radps;
  e.bias.tail<3>() = context.prior.accel_bias_mps2;
  for (Eigen::Index i = 0; i < 6; ++i) {
    const double v = context.prior.covariance(i, i);
    if (!std::isfinite(v) || v < 0.0) {
      throw std::invalid_argument(std::string("none: the prior bias covariance has an invalid variance for ") +
                                  init::axis_name(static_cast<std::size_t>(i)));
    }
    e.sigma[i] = std::sqrt(v);
  }
  if (!e.bias.allFinite()) throw std::invalid_argument("none: the prior biases are not finite");
  return e;
}

}  // namespace shipnav::plugins

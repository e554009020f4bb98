#include "filters/innovation_rate.hpp"

#include <algorithm>
#include <cmath>

namespace shipnav::filters {

InnovationRateTest innovation_rate_test(const Eigen::Vector2d& nu0, const Eigen::Vector2d& sigma0, TimeNs t0_ns,
                                        const Eigen::Vector2d& nu1, const Eigen::Vector2d& sigma1, TimeNs t1_ns,
                                        double p_vv_h_trace, double floor_mps, double sigma_factor) {
  InnovationRateTest t;
  const double span = to_seconds(t1_ns - t0_ns);
  if (!(span > 0.0)) {
    t.allowed_mps = floor_mps;
    return t;
  }
  t.rate_mps = (nu1 - nu0).norm() / span;
  // Equation (1): trace of P_vv,h + (R_h(t0) + R_h(t1)) / T^2.
  const double var = std::max(0.0, p_vv_h_trace) + (sigma0.squaredNorm() + sigma1.squaredNorm()) / (span * span);
  t.sigma_mps = std::sqrt(var);
  t.allowed_mps = std::max(floor_mps, sigma_factor * t.sigma_mps);
  t.drag = t.rate_mps > t.allowed_mps;
  return t;
}

}  // namespace shipnav::filters

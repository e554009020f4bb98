#pragma once
/// @file
/// @brief The drag (spoofing) test of a GNSS rejection streak: is the horizontal position innovation changing
/// faster than the INS's own velocity error and the receiver noise can explain?
///
/// Derivation. During a rejection streak neither GNSS position nor velocity is fused, so between two rejected
/// epochs t0 < t1 (T = t1 - t0) the INS position error grows by its velocity error, dr_ins(t1) - dr_ins(t0) =
/// integral of dv dt ~ dv T (the velocity-to-position block of the INS error system matrix F, Groves 2nd ed.
/// section 14.2; over 5 s the Schuler and tilt terms are second order). If the fix only jumped (offset b,
/// constant: a relocation, a multipath jump, or the INS drift after an outage), the innovation
/// nu = z - h(x) = b + e_gnss - dr_ins, and its rate over the span is
///     r = (nu(t1) - nu(t0)) / T = -dv + (e1 - e0) / T,
///     Cov(r) = P_vv,h + (R_h(t0) + R_h(t1)) / T^2                                                     (1)
/// with P_vv,h the horizontal velocity block of P (taken at t1: it includes the growth over the streak, the
/// conservative end) and R_h the fixes' horizontal position variances. This is innovation-sequence monitoring
/// (Groves 2nd ed. section 17.3.2) applied to the differenced innovation. The test compares |r| with
/// factor * sigma_r, sigma_r = sqrt(trace Cov(r)). For an isotropic 2-D Gaussian r with per-axis variance s^2,
/// trace = 2 s^2 and |r|^2 / s^2 is chi-square with 2 dof, so
///     P(|r| > f sigma_r) = P(chi2_2 > 2 f^2) = exp(-f^2)                                               (2)
/// (the Rayleigh tail): f = 3 is a false-alarm probability of 1.2e-4 per evaluated epoch (an anisotropic
/// Cov(r) has a lower one for the same trace). A floor keeps the test from trusting an over-optimistic P.
/// A drag at rate d adds d to r; it is detected once |r| > max(floor, f sigma_r).
#include <Eigen/Core>

#include "nav/time.hpp"

namespace shipnav::filters {

/// One evaluation of the test.
struct InnovationRateTest {
  double rate_mps = 0.0;     ///< |r|
  double sigma_mps = 0.0;    ///< sqrt(trace Cov(r)), equation (1)
  double allowed_mps = 0.0;  ///< max(floor, factor * sigma)
  bool drag = false;         ///< rate > allowed (and a span > 0)
};

/// nu0 / nu1: horizontal (N, E) innovations at t0 / t1 [m]; sigma0 / sigma1: the fixes' horizontal position
/// sigmas (N, E) [m]; p_vv_h_trace: P_vN,vN + P_vE,vE at t1 [m^2/s^2].
InnovationRateTest innovation_rate_test(const Eigen::Vector2d& nu0, const Eigen::Vector2d& sigma0, TimeNs t0_ns,
                                        const Eigen::Vector2d& nu1, const Eigen::Vector2d& sigma1, TimeNs t1_ns,
                                        double p_vv_h_trace, double floor_mps, double sigma_factor);

}  // namespace shipnav::filters

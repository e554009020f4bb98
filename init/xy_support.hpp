#pragma once
/// @file
/// @brief Pieces shared by the X/Y refiners (plugins/xy_ceres.cpp, plugins/xy_grid.cpp): the mapping between
/// the refined parameters and the full accel bias, the central-difference Jacobian of the residuals (its
/// 2p EKF re-runs evaluated concurrently), the residual-variance-scaled covariance and the observability
/// guard, so both refiners report the same way.
#include <Eigen/Core>
#include <string>

#include "init/bias_initializer.hpp"
#include "init/xy_objective.hpp"

namespace shipnav::init {

/// Number of refined parameters: 2 (x, y) or 3 (x, y, z with joint_z).
inline int xy_num_params(const XyRefineConfig& c) { return c.joint_z ? 3 : 2; }

/// Full accel bias from the refined parameters (the others from `prior`).
Eigen::Vector3d xy_full_bias(const Eigen::VectorXd& params, const Eigen::Vector3d& prior);

/// Central-difference step of parameter j (diff_step_mps2 for x / y, diff_step_z_mps2 for z).
inline double xy_step(const XyRefineConfig& c, Eigen::Index j) { return j == 2 ? c.diff_step_z_mps2 : c.diff_step_mps2; }

/// J (N x p) by central differences with steps xy_step() around `params`, the 2p runs in parallel
/// when configured.
Eigen::MatrixXd xy_central_jacobian(const XyObjective& objective, const Eigen::VectorXd& params);

/// Covariance of the p refined parameters, scaled by the residual variance:
/// C = s^2 (J'J)^-1, s^2 = sum r^2 / (N - p) (Gauss-Newton; Groves 2nd ed. eq. (7.12) with R = s^2 I).
/// NOTE: the per-epoch altitude residuals are strongly correlated in time (a drift, not white noise), so this
/// treats N as independent and is optimistic; it ranks observability (the guard) rather than being a
/// calibrated 1-sigma. `condition` is cond(J'J) in m/s^2 units.
struct XyCovariance {
  Eigen::MatrixXd covariance;  ///< p x p [m^2/s^4]
  double residual_variance_m2 = 0.0;
  double condition = 0.0;
  bool ok = false;  ///< false when J'J is singular / not finite
};
XyCovariance xy_scaled_covariance(const Eigen::MatrixXd& jtj_inverse_or_jtj, bool is_inverse, double sum_r2,
                                  std::size_t num_residuals);

/// Fills out.covariance (3x3, refined block), applies the guard (config.guard_max_sigma_mps2,
/// guard_max_condition) and, when it fires, sets observable = false, restores the prior bias and explains
/// why in out.message. out.accel_bias_mps2 must hold the refined estimate before the call.
void xy_apply_guard(const XyCovariance& cov, const XyRefineConfig& config, const Eigen::Vector3d& prior,
                    XyRefinement& out);

}  // namespace shipnav::init

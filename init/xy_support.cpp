#include "init/xy_support.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdio>
#include <functional>
#include <vector>

namespace shipnav::init {

Eigen::Vector3d xy_full_bias(const Eigen::VectorXd& params, const Eigen::Vector3d& prior) {
  Eigen::Vector3d b = prior;
  for (Eigen::Index i = 0; i < params.size() && i < 3; ++i) b[i] = params[i];
  return b;
}

Eigen::MatrixXd xy_central_jacobian(const XyObjective& objective, const Eigen::VectorXd& params) {
  const Eigen::Index p = params.size();
  std::vector<Eigen::Vector3d> candidates;
  for (Eigen::Index j = 0; j < p; ++j) {
    Eigen::VectorXd plus = params, minus = params;
    plus[j] += xy_step(objective.config(), j);
    minus[j] -= xy_step(objective.config(), j);
    candidates.push_back(xy_full_bias(plus, objective.prior_accel_bias()));
    candidates.push_back(xy_full_bias(minus, objective.prior_accel_bias()));
  }
  const std::vector<XyEvaluation> ev = objective.evaluate_many(candidates);
  const auto n = static_cast<Eigen::Index>(objective.num_residuals());
  Eigen::MatrixXd J(n, p);
  for (Eigen::Index j = 0; j < p; ++j) {
    const auto& rp = ev[static_cast<std::size_t>(2 * j)].residuals_m;
    const auto& rm = ev[static_cast<std::size_t>(2 * j + 1)].residuals_m;
    for (Eigen::Index k = 0; k < n; ++k) {
      J(k, j) = (rp[static_cast<std::size_t>(k)] - rm[static_cast<std::size_t>(k)]) /
                (2.0 * xy_step(objective.config(), j));
    }
  }
  return J;
}

XyCovariance xy_scaled_covariance(const Eigen::MatrixXd& m, bool is_inverse, double sum_r2,
                                  std::size_t num_residuals) {
  XyCovariance c;
  const Eigen::Index p = m.rows();
  const double dof = static_cast<double>(num_residuals) - static_cast<double>(p);
  c.residual_variance_m2 = dof > 0.0 ? sum_r2 / dof : 0.0;
  if (!m.allFinite() || p == 0) return c;
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(0.5 * (m + m.transpose()));
  if (es.info() != Eigen::Success) return c;
  const double lo = es.eigenvalues().minCoeff(), hi = es.eigenvalues().maxCoeff();
  if (!(lo > 0.0) || !std::isfinite(hi)) {
    c.condition = std::numeric_limits<double>::infinity();
    c.covariance = Eigen::MatrixXd::Constant(p, p, std::numeric_limits<double>::infinity());
    return c;
  }
  c.condition = hi / lo;  // the same for J'J and its inverse
  const Eigen::MatrixXd inv = is_inverse ? Eigen::MatrixXd(m)
                                         : Eigen::MatrixXd(es.eigenvectors() * es.eigenvalues().cwiseInverse().asDiagonal() *
                                                           es.eigenvectors().transpose());
  c.covariance = c.residual_variance_m2 * inv;
  c.ok = c.covariance.allFinite();
  return c;
}

void xy_apply_guard(const XyCovariance& cov, const XyRefineConfig& config, const Eigen::Vector3d& prior,
                    XyRefinement& out) {
  const Eigen::Index p = cov.covariance.rows();
  out.covariance.setZero();
  if (p > 0) out.covariance.topLeftCorner(p, p) = cov.covariance;
  const double sx = std::sqrt(std::max(0.0, out.covariance(0, 0)));
  const double sy = std::sqrt(std::max(0.0, out.covariance(1, 1)));
  std::string why;
  char buf[256];
  if (!cov.ok) {
    why = "the Gauss-Newton Hessian J'J is singular or not finite (flat objective)";
  } else if (cov.condition > config.guard_max_condition) {
    std::snprintf(buf, sizeof buf, "cond(J'J) = %.3g exceeds init.xy.guard_max_condition = %.3g", cov.condition,
                  config.guard_max_condition);
    why = buf;
  } else if (!(sx <= config.guard_max_sigma_mps2) || !(sy <= config.guard_max_sigma_mps2)) {
    std::snprintf(buf, sizeof buf, "1-sigma x %.3g, y %.3g m/s^2 exceeds init.xy.guard_max_sigma_mps2 = %.3g", sx,
                  sy, config.guard_max_sigma_mps2);
    why = buf;
  }
  std::snprintf(buf, sizeof buf, "sigma x %.3g y %.3g m/s^2, cond(J'J) %.3g, residual RMS %.4g m", sx, sy,
                cov.condition, std::sqrt(cov.residual_variance_m2));
  if (why.empty()) {
    out.observable = true;
    if (!out.message.empty()) out.message += "; ";
    out.message += buf;
    return;
  }
  char est[160];
  std::snprintf(est, sizeof est, " (the search ended at x %.5f, y %.5f, z %.6f m/s^2; %s)", out.accel_bias_mps2.x(),
                out.accel_bias_mps2.y(), out.accel_bias_mps2.z(), buf);
  out.observable = false;
  out.message = "X/Y not observable on this window: " + why +
                "; the voyage lacks the turns / accelerations that make X/Y visible in the altitude, so the prior "
                "is kept" +
                est;
  out.accel_bias_mps2 = prior;
}

}  // namespace shipnav::init

#include <Eigen/Dense>
#include <string>

#include "plugins/strategies.hpp"
#include "plugins/strategy_common.hpp"

namespace shipnav::plugins {

std::unique_ptr<init::BiasInitializer> LeastSquaresStrategy::from_params(const init::StrategyParams& params) {
  LeastSquaresOptions o;
  const std::string m = params.choice("model", "constant", {"constant", "linear"});
  o.model = m == "linear" ? LeastSquaresOptions::Model::kLinear : LeastSquaresOptions::Model::kConstant;
  params.require_all_used("least_squares", {"model"});
  return std::make_unique<LeastSquaresStrategy>(o);
}

init::BiasEstimate LeastSquaresStrategy::estimate(const init::StrategyContext& context) const {
  const bool linear = opt_.model == LeastSquaresOptions::Model::kLinear;
  const init::DifferenceSeries& d = require_difference(context, "least_squares", linear ? 3 : 1);
  const auto n = static_cast<Eigen::Index>(d.size());
  // Design matrix A (n x p): the constant column, plus the centred time for the drift model. Centring makes
  // the columns orthogonal, so the offset is the mean and is the bias at the mean epoch of the window.
  Eigen::MatrixXd A(n, linear ? 2 : 1);
  A.col(0).setOnes();
  if (linear) {
    double t_mean = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) t_mean += to_seconds(d.t_ns[static_cast<std::size_t>(i)] - d.t_ns[0]);
    t_mean /= static_cast<double>(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      A(i, 1) = to_seconds(d.t_ns[static_cast<std::size_t>(i)] - d.t_ns[0]) - t_mean;
    }
  }
  // NOTE(plugins): Householder QR (backward stable, no normal equations: cond(A'A) = cond(A)^2 would matter for
  // a richer model). For the constant model R = -sqrt(n) and Q'd = -sum(d)/sqrt(n), i.e. exactly the mean.
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(A);
  if (linear) {
    const Eigen::MatrixXd R = qr.matrixQR().topLeftCorner(2, 2).triangularView<Eigen::Upper>();
    if (std::fabs(R(1, 1)) <= 1e-12 * std::fabs(R(0, 0))) {
      throw std::invalid_argument("least_squares: the linear model needs distinct time stamps");
    }
  }
  init::BiasEstimate e;
  Eigen::VectorXd rhs(n);
  for (std::size_t a = 0; a < init::kAxes; ++a) {
    for (Eigen::Index i = 0; i < n; ++i) rhs(i) = d.diff[a][static_cast<std::size_t>(i)];
    // Groves 2nd ed. eq. (7.11) with W = I: theta = (A'A)^-1 A' d, here R theta = Q' d.
    const Eigen::VectorXd theta = qr.solve(rhs);
    const auto ia = static_cast<Eigen::Index>(a);
    e.bias[ia] = theta(0);
    std::vector<double> r(d.diff[a]);
    if (linear) {
      e.diagnostics[std::string("least_squares.") + init::axis_name(a) + ".drift_per_s"] = theta(1);
      for (Eigen::Index i = 0; i < n; ++i) r[static_cast<std::size_t>(i)] -= theta(1) * A(i, 1);
    }
    // Sigma of the offset: batch means of the (detrended) series; see strategy_common.hpp.
    e.sigma[ia] = batch_mean_sigma(r);
  }
  e.diagnostics["least_squares.samples"] = static_cast<double>(n);
  mark_horizontal_accel_unobservable(e, "least_squares");
  return e;
}

}  // namespace shipnav::plugins

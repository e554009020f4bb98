// xy_ceres: the X/Y (optionally X/Y/Z) accelerometer bias as a bounded nonlinear least-squares problem over
// the per-epoch altitude residuals of init::XyObjective (METHOD.md 6.3-6.4, Q12-Q15), solved with Ceres'
// Levenberg-Marquardt trust region (dense QR; p <= 3 parameters, N ~ 10^4 residuals), started from the best
// point of a coarse grid (init.xy.coarse_points; see the coarse stage in refine()).
//
// Derivatives: one EKF re-run per residual vector, so the Jacobian is by central differences on the whole
// residual vector (2p re-runs, evaluated concurrently; the residuals at the point itself are cached from the
// cost evaluation that accepted the step, so a Jacobian costs 2p re-runs, not 2p + 1). The step
// (init.xy.diff_step_mps2 = 1e-4 m/s^2 for x / y, diff_step_z_mps2 = 1e-6 for z) is justified by the step study
// in tests/init/xy_objective_test.cpp: for x / y the derivative is flat to ~1e-6 relative from 1e-5 to
// 1e-2 m/s^2 (the innovations are linear in x / y there) and round-off shows below 1e-6 (3e-3 relative at
// 1e-8); for z it is constant from 1e-6 to 1e-3 with the re-runs' gates open (it moved by 1 % at 1e-4 with the
// filter's gates), and the z response is ~270x stronger.
#include <ceres/ceres.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <vector>

#include "init/xy_objective.hpp"
#include "init/xy_support.hpp"
#include "plugins/register_xy.hpp"

namespace shipnav::plugins {

namespace {

using init::XyEvaluation;
using init::XyObjective;
using init::XyRefineConfig;
using init::XyRefinement;

/// All residuals of the objective as one Ceres cost function of the p refined parameters.
class AltitudeCost final : public ceres::CostFunction {
 public:
  AltitudeCost(const XyObjective& objective, int p) : objective_(objective), p_(p) {
    set_num_residuals(static_cast<int>(objective.num_residuals()));
    mutable_parameter_block_sizes()->push_back(p);
  }

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(parameters[0], p_);
    const std::size_t n = objective_.num_residuals();
    const std::vector<double>* r = nullptr;
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (has_cache_ && x == cache_x_) r = &cache_.residuals_m;
    }
    const bool want_jacobian = jacobians != nullptr && jacobians[0] != nullptr;
    XyEvaluation nominal;
    Eigen::MatrixXd J;
    if (r == nullptr && want_jacobian) {
      // Nominal point and the 2p perturbed points in one concurrent batch.
      std::vector<Eigen::Vector3d> c{init::xy_full_bias(x, objective_.prior_accel_bias())};
      for (int j = 0; j < p_; ++j) {
        const double h = init::xy_step(objective_.config(), j);
        Eigen::VectorXd xp = x, xm = x;
        xp[j] += h;
        xm[j] -= h;
        c.push_back(init::xy_full_bias(xp, objective_.prior_accel_bias()));
        c.push_back(init::xy_full_bias(xm, objective_.prior_accel_bias()));
      }
      std::vector<XyEvaluation> ev = objective_.evaluate_many(c);
      J.resize(static_cast<Eigen::Index>(n), p_);
      for (int j = 0; j < p_; ++j) {
        const auto& rp = ev[static_cast<std::size_t>(1 + 2 * j)].residuals_m;
        const auto& rm = ev[static_cast<std::size_t>(2 + 2 * j)].residuals_m;
        const double h = init::xy_step(objective_.config(), j);
        for (std::size_t k = 0; k < n; ++k) J(static_cast<Eigen::Index>(k), j) = (rp[k] - rm[k]) / (2.0 * h);
      }
      nominal = std::move(ev[0]);
      store(x, nominal);
      r = &nominal.residuals_m;
    } else if (r == nullptr) {
      nominal = objective_.evaluate(init::xy_full_bias(x, objective_.prior_accel_bias()));
      store(x, nominal);
      r = &nominal.residuals_m;
    } else if (want_jacobian) {
      J = init::xy_central_jacobian(objective_, x);
    }
    XyEvaluation local;
    if (r != &nominal.residuals_m) {
      // Copy out of the cache under the lock (the cache may be replaced by the next call).
      const std::lock_guard<std::mutex> lock(mutex_);
      local = cache_;
      r = &local.residuals_m;
    }
    for (std::size_t k = 0; k < n; ++k) residuals[k] = (*r)[k];
    if (want_jacobian) {
      // Ceres wants row-major N x p.
      for (std::size_t k = 0; k < n; ++k) {
        for (int j = 0; j < p_; ++j) {
          jacobians[0][k * static_cast<std::size_t>(p_) + static_cast<std::size_t>(j)] =
              J(static_cast<Eigen::Index>(k), j);
        }
      }
    }
    const XyEvaluation& used = r == &nominal.residuals_m ? nominal : local;
    return used.missing == 0;
  }

 private:
  void store(const Eigen::VectorXd& x, const XyEvaluation& ev) const {
    const std::lock_guard<std::mutex> lock(mutex_);
    cache_x_ = x;
    cache_ = ev;
    has_cache_ = true;
  }

  const XyObjective& objective_;
  int p_;
  mutable std::mutex mutex_;
  mutable bool has_cache_ = false;
  mutable Eigen::VectorXd cache_x_;
  mutable XyEvaluation cache_;
};

/// Records the start and the iterate after every successful trust-region step (the parameter block is
/// current because Solver::Options::update_state_every_iteration is set).
class PathRecorder final : public ceres::IterationCallback {
 public:
  PathRecorder(const double* x, int p, const Eigen::Vector3d& prior, XyRefinement& out)
      : x_(x), p_(p), prior_(prior), out_(out) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    // The start (iteration 0) is recorded by the refiner with its coarse stage; an unsuccessful step leaves the
    // iterate where it was (and its summary's cost is the rejected trial's).
    if (s.iteration > 0 && s.step_is_successful) {
      out_.path.push_back({s.iteration, '-', init::xy_full_bias(Eigen::Map<const Eigen::VectorXd>(x_, p_), prior_),
                           s.cost});
    }
    return ceres::SOLVER_CONTINUE;
  }

 private:
  const double* x_;
  int p_;
  Eigen::Vector3d prior_;
  XyRefinement& out_;
};

class XyCeresRefiner final : public init::XyRefiner {
 public:
  explicit XyCeresRefiner(const XyRefineConfig& config) : config_(config) {
    if (const std::string err = config.validate(); !err.empty()) throw std::invalid_argument(err);
  }
  std::string name() const override { return "xy_ceres"; }

  XyRefinement refine(const init::RefineContext& context) const override {
    const XyObjective objective(context, config_);
    const int p = init::xy_num_params(config_);
    const Eigen::Vector3d prior = objective.prior_accel_bias();
    double x[3] = {prior.x(), prior.y(), prior.z()};
    // Start inside the box (a prior outside the bounds is clamped, and said so).
    XyRefinement out;
    out.refined_z = config_.joint_z;
    for (int i = 0; i < p; ++i) {
      if (x[i] < config_.lower_mps2[i] || x[i] > config_.upper_mps2[i]) {
        out.message += std::string(out.message.empty() ? "" : "; ") + "start " + "xyz"[i] +
                       " clamped into the bounds";
        x[i] = std::min(std::max(x[i], config_.lower_mps2[i]), config_.upper_mps2[i]);
      }
    }
    // Coarse global stage: the objective has more than one basin when a bias is large (a horizontal bias of
    // 0.16 m/s^2 is a 0.9 deg tilt, past the small-angle range of the error-state filter), and a local method
    // started at the strategy's (unobservable, ~0) x / y can end in the wrong one. The start is the best of
    // the prior and a coarse_points x coarse_points grid over [grid_min, grid_max]^2 (z at the prior), one
    // concurrent batch of EKF re-runs.
    const Eigen::Vector3d start_prior(x[0], x[1], x[2]);
    std::vector<Eigen::Vector3d> starts{start_prior};
    const int coarse = config_.coarse_points;
    if (coarse >= 2) {
      for (int iy = 0; iy < coarse; ++iy) {
        for (int ix = 0; ix < coarse; ++ix) {
          const double fx = static_cast<double>(ix) / (coarse - 1), fy = static_cast<double>(iy) / (coarse - 1);
          Eigen::Vector3d c = start_prior;
          c.x() = config_.grid_min_mps2 + fx * (config_.grid_max_mps2 - config_.grid_min_mps2);
          c.y() = config_.grid_min_mps2 + fy * (config_.grid_max_mps2 - config_.grid_min_mps2);
          for (int i = 0; i < 2; ++i) c[i] = std::min(std::max(c[i], config_.lower_mps2[i]), config_.upper_mps2[i]);
          starts.push_back(c);
        }
      }
    }
    const std::vector<XyEvaluation> start_costs = objective.evaluate_many(starts);
    std::size_t best = 0;
    for (std::size_t i = 1; i < starts.size(); ++i) {
      if (start_costs[i].missing == 0 && start_costs[i].cost < start_costs[best].cost) best = i;
    }
    out.path.push_back({0, '-', start_prior, start_costs[0].cost});
    if (best != 0) {
      out.path.push_back({0, 'c', starts[best], start_costs[best].cost});
      for (int i = 0; i < p; ++i) x[i] = starts[best][i];
    }

    ceres::Problem::Options popt;
    popt.cost_function_ownership = ceres::TAKE_OWNERSHIP;
    popt.loss_function_ownership = ceres::TAKE_OWNERSHIP;
    ceres::Problem problem(popt);
    ceres::LossFunction* loss = nullptr;
    if (config_.loss == init::XyLoss::kHuber) loss = new ceres::HuberLoss(config_.loss_scale_m);
    if (config_.loss == init::XyLoss::kCauchy) loss = new ceres::CauchyLoss(config_.loss_scale_m);
    auto* cost = new AltitudeCost(objective, p);
    problem.AddResidualBlock(cost, loss, x);
    for (int i = 0; i < p; ++i) {
      problem.SetParameterLowerBound(x, i, config_.lower_mps2[i]);
      problem.SetParameterUpperBound(x, i, config_.upper_mps2[i]);
    }

    ceres::Solver::Options opt;
    opt.minimizer_type = ceres::TRUST_REGION;
    opt.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
    opt.linear_solver_type = ceres::DENSE_QR;
    opt.max_num_iterations = config_.max_iterations;
    opt.function_tolerance = config_.function_tolerance;
    opt.gradient_tolerance = config_.gradient_tolerance;
    opt.parameter_tolerance = config_.parameter_tolerance;
    // NOTE: with bounds, Ceres' trust-region minimizer improves a projected step by a line search that
    // evaluates the Jacobian at every trial point (2p EKF re-runs each); measured 20 re-runs per iteration
    // instead of 7. Off: a step leaving the box is simply projected.
    opt.max_num_line_search_step_size_iterations = 0;
    opt.num_threads = 1;  // the parallelism is inside the cost function (concurrent EKF re-runs)
    opt.logging_type = ceres::SILENT;
    opt.minimizer_progress_to_stdout = false;
    PathRecorder recorder(x, p, prior, out);
    opt.update_state_every_iteration = true;
    opt.callbacks.push_back(&recorder);
    ceres::Solver::Summary summary;
    ceres::Solve(opt, &problem, &summary);

    out.iterations = summary.num_successful_steps + summary.num_unsuccessful_steps;
    out.initial_cost = out.path.front().cost;  // at the strategy's estimate, before the coarse stage
    out.final_cost = summary.final_cost;
    out.termination = std::string(ceres::TerminationTypeToString(summary.termination_type)) + ": " + summary.message;
    out.accel_bias_mps2 = init::xy_full_bias(Eigen::Map<const Eigen::VectorXd>(x, p), prior);

    // Covariance (J'J)^-1 at the solution from ceres::Covariance (it re-evaluates the Jacobian: 2p re-runs),
    // scaled by the residual variance s^2 = sum r^2 / (N - p) of the plain (un-robustified) residuals.
    double sum_r2 = 2.0 * summary.final_cost;
    if (loss != nullptr) {
      sum_r2 = 0.0;
      for (double r : objective.evaluate(out.accel_bias_mps2).residuals_m) sum_r2 += r * r;
    }
    ceres::Covariance::Options copt;
    copt.algorithm_type = ceres::DENSE_SVD;
    copt.null_space_rank = -1;  // pseudo-inverse; singularity shows as a huge condition number
    copt.min_reciprocal_condition_number = 1e-300;
    ceres::Covariance covariance(copt);
    std::vector<std::pair<const double*, const double*>> blocks{{x, x}};
    init::XyCovariance cov;
    if (summary.IsSolutionUsable() && covariance.Compute(blocks, &problem)) {
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> c(p, p);
      covariance.GetCovarianceBlock(x, x, c.data());
      cov = init::xy_scaled_covariance(Eigen::MatrixXd(c), true, sum_r2, objective.num_residuals());
    } else {
      cov.covariance = Eigen::MatrixXd::Constant(p, p, std::numeric_limits<double>::infinity());
    }
    out.objective_evaluations = objective.evaluations();
    if (!summary.IsSolutionUsable()) {
      out.observable = false;
      out.accel_bias_mps2 = prior;
      out.message = "Ceres found no usable solution (" + out.termination + "); the prior is kept";
      return out;
    }
    init::xy_apply_guard(cov, config_, prior, out);
    char buf[160];
    std::snprintf(buf, sizeof buf, "; %d iterations, %d EKF re-runs, cost %.6g -> %.6g m^2", out.iterations,
                  out.objective_evaluations, out.initial_cost, out.final_cost);
    out.message += buf;
    return out;
  }

 private:
  XyRefineConfig config_;
};

}  // namespace

std::unique_ptr<init::XyRefiner> make_xy_ceres_refiner(const init::XyRefineConfig& config) {
  return std::make_unique<XyCeresRefiner>(config);
}

}  // namespace shipnav::plugins

// xy_grid: the paper's coordinate-descent grid loop for the X/Y accelerometer biases (METHOD.md 6.2, T11,
// Q14), on the same objective as xy_ceres (init::XyObjective), as the baseline.
//
//   start (0, 0) (z at the strategy's value); loop (<= grid_max_loops):
//     x = argmin_{g in G} J(g, y, z);  y = argmin_{g in G} J(x, g, z)      G = [grid_min, grid_max] step grid_step
//     [joint_z: z = golden-section minimiser of J(x, y, .) in z +- 50 refine_tolerance, to refine_tolerance / 100]
//     stop when x and y did not change over the loop (and z moved by less than refine_tolerance)
//   refine: golden-section line searches on x, then y [then z], in value +- grid_step, to refine_tolerance,
//     repeated until no coordinate moves by more than refine_tolerance (at most grid_max_loops times).
// J is the cost 0.5 sum r^2 (robust loss not applied: the grid is the paper's plain objective). The grid
// points of one scan are independent EKF re-runs, evaluated concurrently when init.xy.parallel.
//
// NOTE(z in the loop): the paper's loop is over x and y only. With joint_z the grid cannot resolve z (its
// altitude sensitivity is ~100x that of x / y, METHOD.md 6.3), so z gets a 1-D line search in the loop.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <vector>

#include "init/xy_objective.hpp"
#include "init/xy_support.hpp"
#include "plugins/register_xy.hpp"

namespace shipnav::plugins {

namespace {

using init::XyObjective;
using init::XyRefineConfig;
using init::XyRefinement;

class XyGridRefiner final : public init::XyRefiner {
 public:
  explicit XyGridRefiner(const XyRefineConfig& config) : config_(config) {
    if (const std::string err = config.validate(); !err.empty()) throw std::invalid_argument(err);
  }
  std::string name() const override { return "xy_grid"; }

  XyRefinement refine(const init::RefineContext& context) const override {
    const XyObjective objective(context, config_);
    const Eigen::Vector3d prior = objective.prior_accel_bias();
    const int p = init::xy_num_params(config_);
    XyRefinement out;
    out.refined_z = config_.joint_z;

    auto cost_at = [&](const Eigen::Vector3d& b) { return objective.evaluate(b).cost; };
    // The grid G (integer multiples of the step from grid_min, endpoints included up to rounding).
    std::vector<double> grid;
    const auto n_grid =
        static_cast<int>(std::floor((config_.grid_max_mps2 - config_.grid_min_mps2) / config_.grid_step_mps2 + 1e-9));
    for (int i = 0; i <= n_grid; ++i) grid.push_back(config_.grid_min_mps2 + i * config_.grid_step_mps2);

    Eigen::Vector3d b(0.0, 0.0, prior.z());
    out.initial_cost = cost_at(b);
    double best = out.initial_cost;
    out.path.push_back({0, '-', b, best});

    auto scan = [&](int axis) {  // argmin over the grid along one axis; returns the cost there
      std::vector<Eigen::Vector3d> c;
      for (double g : grid) {
        Eigen::Vector3d x = b;
        x[axis] = g;
        c.push_back(x);
      }
      const std::vector<init::XyEvaluation> ev = objective.evaluate_many(c);
      std::size_t arg = 0;
      for (std::size_t i = 1; i < ev.size(); ++i) {
        if (ev[i].cost < ev[arg].cost) arg = i;
      }
      b[axis] = grid[arg];
      return ev[arg].cost;
    };
    // Golden-section search of J along `axis` in [lo, hi] down to an interval of tol (Press et al.,
    // Numerical Recipes 3rd ed. section 10.2). Keeps the current value when it is better than the result.
    auto golden = [&](int axis, double lo, double hi, double tol, double current_cost) {
      constexpr double kInvPhi = 0.6180339887498949;
      lo = std::max(lo, config_.lower_mps2[axis]);
      hi = std::min(hi, config_.upper_mps2[axis]);
      Eigen::Vector3d x1 = b, x2 = b;
      double a = lo, d = hi;
      x1[axis] = d - kInvPhi * (d - a);
      x2[axis] = a + kInvPhi * (d - a);
      std::vector<init::XyEvaluation> ev = objective.evaluate_many({x1, x2});
      double f1 = ev[0].cost, f2 = ev[1].cost;
      while (d - a > tol) {
        if (f1 < f2) {
          d = x2[axis];
          x2[axis] = x1[axis];
          f2 = f1;
          x1[axis] = d - kInvPhi * (d - a);
          f1 = cost_at(x1);
        } else {
          a = x1[axis];
          x1[axis] = x2[axis];
          f1 = f2;
          x2[axis] = a + kInvPhi * (d - a);
          f2 = cost_at(x2);
        }
      }
      const double v = f1 < f2 ? x1[axis] : x2[axis];
      const double f = std::min(f1, f2);
      if (f < current_cost) {
        b[axis] = v;
        return f;
      }
      return current_cost;
    };

    const double z_tol = config_.refine_tolerance_mps2 / 100.0;
    const double z_half = 50.0 * config_.refine_tolerance_mps2;
    bool converged = false;
    int loop = 0;
    for (loop = 1; loop <= config_.grid_max_loops; ++loop) {
      const Eigen::Vector3d before = b;
      best = scan(0);
      out.path.push_back({loop, 'x', b, best});
      best = scan(1);
      out.path.push_back({loop, 'y', b, best});
      if (config_.joint_z) {
        best = golden(2, b.z() - z_half, b.z() + z_half, z_tol, cost_at(b));
        out.path.push_back({loop, 'z', b, best});
      }
      ++out.iterations;
      if (b.x() == before.x() && b.y() == before.y() && std::fabs(b.z() - before.z()) < config_.refine_tolerance_mps2) {
        converged = true;
        break;
      }
    }
    const int grid_loops = std::min(loop, config_.grid_max_loops);
    const Eigen::Vector3d grid_result = b;

    // Refinement below the grid step.
    int refine_loops = 0;
    for (; refine_loops < config_.grid_max_loops; ++refine_loops) {
      const Eigen::Vector3d before = b;
      for (int axis = 0; axis < p; ++axis) {
        const double half = axis == 2 ? z_half : config_.grid_step_mps2;
        const double tol = axis == 2 ? z_tol : config_.refine_tolerance_mps2;
        best = golden(axis, b[axis] - half, b[axis] + half, tol, best);
        out.path.push_back({config_.grid_max_loops + 1 + refine_loops, "xyz"[axis], b, best});
      }
      ++out.iterations;
      if (((b - before).head(2).cwiseAbs().maxCoeff() <= config_.refine_tolerance_mps2) &&
          std::fabs(b.z() - before.z()) <= config_.refine_tolerance_mps2) {
        ++refine_loops;
        break;
      }
    }
    out.final_cost = best;
    out.accel_bias_mps2 = b;
    char buf[320];
    std::snprintf(buf, sizeof buf,
                  "grid: %s after %d loop(s) at x %.4f y %.4f; refined in %d pass(es) to tolerance %.1e m/s^2",
                  converged ? "loop unchanged" : "max loops reached", grid_loops, grid_result.x(), grid_result.y(),
                  refine_loops, config_.refine_tolerance_mps2);
    out.termination = buf;

    // Same covariance and guard as xy_ceres: J by central differences at the result.
    Eigen::VectorXd params = b.head(p);
    const Eigen::MatrixXd J = init::xy_central_jacobian(objective, params);
    const init::XyCovariance cov =
        init::xy_scaled_covariance(J.transpose() * J, false, 2.0 * out.final_cost, objective.num_residuals());
    out.objective_evaluations = objective.evaluations();
    init::xy_apply_guard(cov, config_, prior, out);
    std::snprintf(buf, sizeof buf, "; %d EKF re-runs, cost %.6g -> %.6g m^2", out.objective_evaluations,
                  out.initial_cost, out.final_cost);
    out.message += buf;
    return out;
  }

 private:
  XyRefineConfig config_;
};

}  // namespace

std::unique_ptr<init::XyRefiner> make_xy_grid_refiner(const init::XyRefineConfig& config) {
  return std::make_unique<XyGridRefiner>(config);
}

}  // namespace shipnav::plugins

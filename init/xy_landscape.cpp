#include "init/xy_landscape.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace shipnav::init {

void xy_landscape_box(const std::vector<const XyRefinement*>& refinements, const std::vector<Eigen::Vector2d>& extra,
                      const XyRefineConfig& config, double min_half_width_mps2, Eigen::Vector2d* lo,
                      Eigen::Vector2d* hi) {
  Eigen::Vector2d a = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d b = -a;
  const auto add = [&](const Eigen::Vector2d& p) {
    a = a.cwiseMin(p);
    b = b.cwiseMax(p);
  };
  for (const XyRefinement* r : refinements) {
    if (r == nullptr) continue;
    add(r->accel_bias_mps2.head<2>());
    for (const XyRefinement::PathPoint& p : r->path) add(p.accel_bias_mps2.head<2>());
  }
  for (const Eigen::Vector2d& p : extra) add(p);
  if (!a.allFinite() || !b.allFinite()) a = b = Eigen::Vector2d::Zero();
  const Eigen::Vector2d centre = 0.5 * (a + b);
  const Eigen::Vector2d half = (0.5 * (b - a) * 1.25).cwiseMax(Eigen::Vector2d::Constant(min_half_width_mps2));
  for (int i = 0; i < 2; ++i) {
    (*lo)[i] = std::max(centre[i] - half[i], config.lower_mps2[i]);
    (*hi)[i] = std::min(centre[i] + half[i], config.upper_mps2[i]);
  }
}

XyLandscape compute_xy_landscape(const XyObjective& objective, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
                                 int points, double z_mps2) {
  if (points < 2) throw std::invalid_argument("X/Y landscape: points must be >= 2, got " + std::to_string(points));
  if (!lo.allFinite() || !hi.allFinite() || !(lo.array() < hi.array()).all()) {
    throw std::invalid_argument("X/Y landscape: the box is empty or not finite");
  }
  XyLandscape out;
  out.z_mps2 = z_mps2;
  const auto n = static_cast<std::size_t>(points);
  for (std::size_t i = 0; i < n; ++i) {
    const double f = static_cast<double>(i) / static_cast<double>(n - 1);
    out.x_mps2.push_back(lo.x() + f * (hi.x() - lo.x()));
    out.y_mps2.push_back(lo.y() + f * (hi.y() - lo.y()));
  }
  std::vector<Eigen::Vector3d> candidates;
  candidates.reserve(n * n);
  for (double y : out.y_mps2) {
    for (double x : out.x_mps2) candidates.emplace_back(x, y, z_mps2);
  }
  const int before = objective.evaluations();
  const std::vector<XyEvaluation> ev = objective.evaluate_many(candidates);
  out.cost_m2.reserve(ev.size());
  for (const XyEvaluation& e : ev) out.cost_m2.push_back(e.cost);
  out.evaluations = objective.evaluations() - before;
  return out;
}

}  // namespace shipnav::init

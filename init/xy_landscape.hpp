#pragma once
/// @file
/// @brief The X/Y objective landscape: the altitude cost 0.5 sum r^2 of init::XyObjective on a regular grid of
/// (bx, by) with bz held, for the report's contour plot with the refiners' paths drawn over it
/// (tools/plot_demo.py). Every grid point is one EKF re-run (evaluated concurrently per the objective's config).
#include <Eigen/Core>
#include <vector>

#include "init/bias_initializer.hpp"
#include "init/xy_objective.hpp"

namespace shipnav::init {

struct XyLandscape {
  std::vector<double> x_mps2;  ///< grid of bx, increasing [m/s^2]
  std::vector<double> y_mps2;  ///< grid of by, increasing [m/s^2]
  double z_mps2 = 0.0;         ///< bz of every point [m/s^2]
  /// cost_m2[iy * x_mps2.size() + ix] = 0.5 sum r^2 at (x_mps2[ix], y_mps2[iy], z_mps2) [m^2]; no robust loss.
  std::vector<double> cost_m2;
  int evaluations = 0;  ///< EKF re-runs
};

/// Box [lo, hi] of (bx, by) that holds every point of the paths and `extra` points with a 25 % margin on
/// each side (at least `min_half_width_mps2` around the centre), clipped to the objective's bounds
/// (XyRefineConfig::lower_mps2 / upper_mps2).
void xy_landscape_box(const std::vector<const XyRefinement*>& refinements, const std::vector<Eigen::Vector2d>& extra,
                      const XyRefineConfig& config, double min_half_width_mps2, Eigen::Vector2d* lo,
                      Eigen::Vector2d* hi);

/// The cost on points x n points spanning [lo, hi] (both ends included), bz = z_mps2. points >= 2.
/// Throws std::invalid_argument for points < 2 or an empty / inverted box.
XyLandscape compute_xy_landscape(const XyObjective& objective, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
                                 int points, double z_mps2);

}  // namespace shipnav::init

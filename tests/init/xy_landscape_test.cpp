// The refiners' search paths and the objective landscape (issue 8's landscape plot): what is recorded is
// where the search went, and the landscape is the objective itself.
#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>

#include "init/xy_landscape.hpp"
#include "plugins/register_xy.hpp"
#include "tests/init/xy_fixture.hpp"

namespace shipnav::init {
namespace {


// testing::short_zigzag_case() and a grid range cut to 11 points per scan.
XyRefineConfig config() {
  XyRefineConfig c = testing::test_xy_config();
  c.grid_min_mps2 = -0.02;
  c.grid_max_mps2 = 0.08;
  return c;
}

TEST(XyLandscape, CeresPathRunsFromTheStartToTheResultDownhill) {
  const XyRefinement r = plugins::make_xy_ceres_refiner(config())->refine(testing::short_zigzag_case().context);
  ASSERT_GE(r.path.size(), 2u);
  EXPECT_EQ(r.path.front().loop, 0);
  const Eigen::Vector3d prior = testing::short_zigzag_case().context.strategy_estimate.bias.tail<3>();
  EXPECT_EQ(r.path.front().accel_bias_mps2, prior);  // inside the bounds: not clamped
  EXPECT_DOUBLE_EQ(r.path.front().cost, r.initial_cost);
  // Then the coarse stage's best grid point when it beats the estimate (loop 0, axis 'c'), then the
  // successful trust-region steps.
  for (std::size_t i = 1; i < r.path.size(); ++i) {
    EXPECT_LT(r.path[i].cost, r.path[i - 1].cost) << i;
    if (r.path[i].axis == 'c') {
      EXPECT_EQ(i, 1u);
      EXPECT_EQ(r.path[i].loop, 0);
    } else {
      EXPECT_GT(r.path[i].loop, r.path[i - 1].loop) << i;
    }
  }
  // Without the coarse stage Ceres starts where the estimate is.
  XyRefineConfig local = config();
  local.coarse_points = 0;
  const XyRefinement l = plugins::make_xy_ceres_refiner(local)->refine(testing::short_zigzag_case().context);
  ASSERT_GE(l.path.size(), 2u);
  EXPECT_NE(l.path[1].axis, 'c');
  EXPECT_LT(l.objective_evaluations, r.objective_evaluations);
  ASSERT_TRUE(r.observable) << r.message;
  EXPECT_EQ(r.path.back().accel_bias_mps2, r.accel_bias_mps2);
  EXPECT_DOUBLE_EQ(r.path.back().cost, r.final_cost);
}

TEST(XyLandscape, GridPathIsTheLoopTable) {
  // Two loops and refinement passes are enough for the structure (the grid walks the smooth valley in many
  // loops otherwise: 380 s under ASan with ten).
  XyRefineConfig cfg = config();
  cfg.grid_max_loops = 2;
  const XyRefinement r = plugins::make_xy_grid_refiner(cfg)->refine(testing::short_zigzag_case().context);
  ASSERT_GE(r.path.size(), 4u);
  EXPECT_EQ(r.path[0].axis, '-');
  EXPECT_EQ(r.path[0].accel_bias_mps2.head<2>(), Eigen::Vector2d::Zero());  // the paper's start (0, 0)
  EXPECT_EQ(r.path[1].axis, 'x');  // x first (METHOD.md Q14), y held at 0
  EXPECT_EQ(r.path[1].accel_bias_mps2.y(), 0.0);
  EXPECT_EQ(r.path[2].axis, 'y');
  EXPECT_EQ(r.path[2].accel_bias_mps2.x(), r.path[1].accel_bias_mps2.x());
  // Grid scans land on the grid; the cost never rises along the path.
  for (std::size_t i = 1; i < r.path.size(); ++i) {
    EXPECT_LE(r.path[i].cost, r.path[i - 1].cost) << i;
    if (r.path[i].loop <= cfg.grid_max_loops && r.path[i].axis != 'z') {
      const double v = r.path[i].accel_bias_mps2[r.path[i].axis == 'x' ? 0 : 1];
      const double k = (v - cfg.grid_min_mps2) / cfg.grid_step_mps2;
      EXPECT_NEAR(k, std::round(k), 1e-9) << i;
    }
  }
  ASSERT_TRUE(r.observable) << r.message;
  EXPECT_EQ(r.path.back().accel_bias_mps2, r.accel_bias_mps2);
  EXPECT_DOUBLE_EQ(r.path.back().cost, r.final_cost);
}

TEST(XyLandscape, IsTheObjectiveOnTheGridAroundThePaths) {
  const XyRefineConfig cfg = config();
  const XyObjective objective(testing::short_zigzag_case().context, cfg);
  XyRefinement a;
  a.accel_bias_mps2 = Eigen::Vector3d(0.03, 0.01, -0.01);
  a.path.push_back({0, '-', Eigen::Vector3d(0.0, -0.01, -0.01), 1.0});
  Eigen::Vector2d lo, hi;
  xy_landscape_box({&a, nullptr}, {Eigen::Vector2d(0.05, 0.02)}, cfg, 0.001, &lo, &hi);
  // Span x [0, 0.05], y [-0.01, 0.02], each widened by 25 %.
  EXPECT_NEAR(lo.x(), 0.025 - 0.03125, 1e-12);
  EXPECT_NEAR(hi.x(), 0.025 + 0.03125, 1e-12);
  EXPECT_NEAR(lo.y(), 0.005 - 0.01875, 1e-12);
  EXPECT_NEAR(hi.y(), 0.005 + 0.01875, 1e-12);
  // A tiny span gets the minimum half width; the box never leaves the bounds.
  XyRefinement b;
  b.accel_bias_mps2 = Eigen::Vector3d(0.29, 0.0, 0.0);
  xy_landscape_box({&b}, {}, cfg, 0.05, &lo, &hi);
  EXPECT_NEAR(lo.x(), 0.24, 1e-12);
  EXPECT_EQ(hi.x(), cfg.upper_mps2.x());
  EXPECT_NEAR(hi.y() - lo.y(), 0.1, 1e-12);

  const Eigen::Vector2d l(0.0, 0.0), h(0.06, 0.03);
  const XyLandscape land = compute_xy_landscape(objective, l, h, 3, -0.0102);
  ASSERT_EQ(land.x_mps2.size(), 3u);
  ASSERT_EQ(land.cost_m2.size(), 9u);
  EXPECT_EQ(land.evaluations, 9);
  EXPECT_DOUBLE_EQ(land.x_mps2[1], 0.03);
  EXPECT_DOUBLE_EQ(land.y_mps2[2], 0.03);
  // Row-major in y: point (ix = 2, iy = 1) is the objective at (0.06, 0.015).
  EXPECT_EQ(land.cost_m2[1 * 3 + 2], objective.evaluate(Eigen::Vector3d(0.06, 0.015, -0.0102)).cost);
  EXPECT_EQ(land.cost_m2[0], objective.evaluate(Eigen::Vector3d(0.0, 0.0, -0.0102)).cost);
  EXPECT_THROW(compute_xy_landscape(objective, l, h, 1, 0.0), std::invalid_argument);
  EXPECT_THROW(compute_xy_landscape(objective, h, l, 3, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace shipnav::init

// xy_grid (plugins/xy_grid.cpp) on a small budget: one grid loop of three points per axis and one refinement
// pass, with accel z held. It runs the refiner's loop, its golden-section refinement, the covariance and the
// guard in ~30 EKF re-runs, so the sanitizer run of scripts/test.sh covers xy_grid while it leaves out the
// full-size path test (XyLandscape.GridPathIsTheLoopTable, label `slow`: two loops of 11 points and joint z,
// ~100 re-runs), which runs in the Release suite.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "init/xy_config.hpp"
#include "plugins/register_xy.hpp"
#include "tests/init/xy_fixture.hpp"

namespace shipnav::plugins {
namespace {

TEST(XyGridSmall, OneLoopOfThreePointsThenOneRefinementPass) {
  init::XyRefineConfig cfg = init::testing::test_xy_config();
  cfg.joint_z = false;
  cfg.grid_min_mps2 = -0.05;
  cfg.grid_max_mps2 = 0.05;
  cfg.grid_step_mps2 = 0.05;  // the grid {-0.05, 0, 0.05}: it holds the start, so no scan can raise the cost
  cfg.grid_max_loops = 1;
  cfg.refine_tolerance_mps2 = 5e-3;
  const init::testing::XyCase& c = init::testing::short_zigzag_case();
  const init::XyRefinement r = make_xy_grid_refiner(cfg)->refine(c.context);
  // Start (0, 0) with z at the strategy's value, the x scan (y held at 0), the y scan, then one refinement pass
  // over x and y (loop number grid_max_loops + 1).
  ASSERT_EQ(r.path.size(), 5u) << r.message;
  EXPECT_EQ(r.path[0].axis, '-');
  EXPECT_EQ(r.path[0].accel_bias_mps2.head<2>(), Eigen::Vector2d::Zero());
  EXPECT_EQ(r.path[0].accel_bias_mps2.z(), c.context.strategy_estimate.bias(5));
  EXPECT_EQ(r.path[1].axis, 'x');
  EXPECT_EQ(r.path[1].accel_bias_mps2.y(), 0.0);
  EXPECT_EQ(r.path[2].axis, 'y');
  EXPECT_EQ(r.path[2].accel_bias_mps2.x(), r.path[1].accel_bias_mps2.x());
  for (int i = 1; i <= 2; ++i) {  // the scans land on the grid
    const double v = r.path[static_cast<std::size_t>(i)].accel_bias_mps2[i - 1];
    const double k = (v - cfg.grid_min_mps2) / cfg.grid_step_mps2;
    EXPECT_NEAR(k, std::round(k), 1e-9) << i;
  }
  EXPECT_EQ(r.path[3].axis, 'x');
  EXPECT_EQ(r.path[4].axis, 'y');
  EXPECT_EQ(r.path[3].loop, cfg.grid_max_loops + 1);
  // The refinement stays within one grid step of the scan's point; the cost never rises along the path.
  EXPECT_LE(std::fabs(r.path[4].accel_bias_mps2.x() - r.path[2].accel_bias_mps2.x()), cfg.grid_step_mps2 + 1e-12);
  EXPECT_LE(std::fabs(r.path[4].accel_bias_mps2.y() - r.path[2].accel_bias_mps2.y()), cfg.grid_step_mps2 + 1e-12);
  for (std::size_t i = 1; i < r.path.size(); ++i) EXPECT_LE(r.path[i].cost, r.path[i - 1].cost) << i;
  EXPECT_DOUBLE_EQ(r.path.front().cost, r.initial_cost);
  EXPECT_DOUBLE_EQ(r.path.back().cost, r.final_cost);
  EXPECT_EQ(r.accel_bias_mps2.z(), c.context.strategy_estimate.bias(5));  // z held (joint_z off)
  // The covariance and the guard ran on the result: either observable with the refined biases, or the prior kept
  // with the reason.
  if (r.observable) {
    EXPECT_EQ(r.path.back().accel_bias_mps2, r.accel_bias_mps2);
  } else {
    EXPECT_NE(r.message.find("not observable"), std::string::npos) << r.message;
  }
  EXPECT_GT(r.objective_evaluations, 10);
  EXPECT_LT(r.objective_evaluations, 60);
}

}  // namespace
}  // namespace shipnav::plugins

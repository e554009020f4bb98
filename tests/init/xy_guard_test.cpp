// The X/Y observability guard on a calm straight voyage, and the registry entries of both refiners (issue 5).
// The ten-seed accuracy runs are in xy_refine_test.cpp.
#include <gtest/gtest.h>

#include <cstdio>
#include <stdexcept>
#include <string>

#include "init/registry.hpp"
#include "plugins/register_xy.hpp"
#include "tests/init/xy_fixture.hpp"

namespace shipnav::init {
namespace {

using testing::Manoeuvre;
using testing::XyCase;

TEST(XyRefine, StraightCalmVoyageTriggersTheGuard) {
  // No turn and no speed change: a_h = 0, so x / y enter the altitude only through the quadratic tilt term
  // (which accel z absorbs): the guard must keep the prior and say why.
  XyCase c(testing::xy_voyage_config(4, 0.039, 0.016, Manoeuvre::kStraight));
  // The coarse stage (init.xy.coarse_points) cannot make a straight voyage observable; it is left out for time
  // (284 s under ASan with it).
  XyRefineConfig cfg = testing::test_xy_config();
  cfg.coarse_points = 0;
  const std::unique_ptr<XyRefiner> ceres = plugins::make_xy_ceres_refiner(cfg);
  const XyRefinement r = ceres->refine(c.context);
  std::printf("[xy] guard: %s\n", r.message.c_str());
  EXPECT_FALSE(r.observable);
  EXPECT_NE(r.message.find("not observable"), std::string::npos);
  EXPECT_EQ(r.accel_bias_mps2, c.context.strategy_estimate.bias.tail<3>());
}

TEST(XyRefine, RegistryCreatesBothRefinersFromParams) {
  StrategyRegistry reg;
  plugins::register_xy_refiners(reg);
  EXPECT_TRUE(reg.has_refiner("xy_ceres"));
  EXPECT_TRUE(reg.has_refiner("xy_grid"));
  EXPECT_EQ(reg.create_refiner("xy_grid", to_params(XyRefineConfig{}))->name(), "xy_grid");
  EXPECT_EQ(reg.create_refiner("xy_ceres")->name(), "xy_ceres");
  // A misspelt key is named.
  try {
    reg.create_refiner("xy_ceres", StrategyParams({{"grid_stepp_mps2", "0.01"}}, "init.xy"));
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("grid_stepp_mps2"), std::string::npos) << e.what();
  }
  // A bad value is named.
  try {
    reg.create_refiner("xy_grid", StrategyParams({{"grid_step_mps2", "-1"}}, "init.xy"));
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("grid_step_mps2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(plugins::register_xy_refiners(reg), std::invalid_argument);
}

}  // namespace
}  // namespace shipnav::init

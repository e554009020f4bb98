// The YAML section `init.xy` (io/config_section_init_xy.cpp): defaults, values in, bad values named.
#include <gtest/gtest.h>

#include <string>

#include "io/config.hpp"

namespace shipnav::io {
namespace {

TEST(XyConfigSection, DefaultsMatchTheStruct) {
  const Config c = load_config_string("");
  const init::XyRefineConfig d;
  EXPECT_EQ(c.init_xy.method, d.method);
  EXPECT_EQ(c.init_xy.joint_z, d.joint_z);
  EXPECT_EQ(c.init_xy.residual, d.residual);
  EXPECT_EQ(c.init_xy.diff_step_mps2, d.diff_step_mps2);
  EXPECT_EQ(c.init_xy.grid_min_mps2, d.grid_min_mps2);
  EXPECT_EQ(c.init_xy.grid_step_mps2, d.grid_step_mps2);
  EXPECT_EQ(c.init_xy.lower_mps2, d.lower_mps2);
  EXPECT_EQ(c.init_xy.guard_max_sigma_mps2, d.guard_max_sigma_mps2);
  EXPECT_TRUE(c.init_xy.validate().empty());
}

TEST(XyConfigSection, ValuesAreRead) {
  const Config c = load_config_string(
      "init:\n"
      "  xy:\n"
      "    method: xy_grid\n"
      "    joint_z: false\n"
      "    residual: difference\n"
      "    loss: huber\n"
      "    loss_scale_m: 0.5\n"
      "    lower_mps2: [-0.1, -0.2, -0.05]\n"
      "    upper_mps2: 0.25\n"
      "    grid_step_mps2: 0.005\n"
      "    grid_max_loops: 4\n"
      "    parallel: false\n");
  EXPECT_EQ(c.init_xy.method, init::XyMethod::kGrid);
  EXPECT_FALSE(c.init_xy.joint_z);
  EXPECT_EQ(c.init_xy.residual, init::XyResidual::kDifference);
  EXPECT_EQ(c.init_xy.loss, init::XyLoss::kHuber);
  EXPECT_EQ(c.init_xy.loss_scale_m, 0.5);
  EXPECT_EQ(c.init_xy.lower_mps2, Eigen::Vector3d(-0.1, -0.2, -0.05));
  EXPECT_EQ(c.init_xy.upper_mps2, Eigen::Vector3d::Constant(0.25));
  EXPECT_EQ(c.init_xy.grid_step_mps2, 0.005);
  EXPECT_EQ(c.init_xy.grid_max_loops, 4);
  EXPECT_FALSE(c.init_xy.parallel);
}

TEST(XyConfigSection, BadValueNamesTheKey) {
  for (const char* bad : {"init:\n  xy:\n    grid_step_mps2: -0.01\n", "init:\n  xy:\n    residual: sideways\n",
                          "init:\n  xy:\n    lower_mps2: [0.1, 0, 0]\n", "init:\n  xy:\n    threads: 0\n"}) {
    try {
      load_config_string(bad);
      FAIL() << bad;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("init.xy."), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace shipnav::io

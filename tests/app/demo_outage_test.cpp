// `shipnav demo`: the GNSS-outage comparison of three ways of starting it (app/outage_demo.hpp) on the default
// voyage with a fixed seed (30 min + 60 min), checked against bounds. Release suite only (ctest label
// monte_carlo: about 15 s of work, minutes under ASan); tests/app/demo_test.cpp runs the short cases everywhere.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#include "app/demo.hpp"
#include "app/outage_demo.hpp"
#include "io/config.hpp"

namespace shipnav::app {
namespace {

constexpr double kD = M_PI / 180.0;

// The default demo: 30 min with GNSS (the initialization window), a 60-min outage, seed 1, the paper's IMU,
// butterworth + xy_ceres. Computed once, in the one test below: ctest runs every test in its own process
// (gtest_discover_tests), so four tests meant four runs of the same demo (about 15 s each in Release).
OutageDemoResult run_default_demo() {
  const io::Config cfg = io::load_config_string("", "test", {});
  return run_outage_demo(cfg, OutageDemoSettings{});
}

void check_EveryCaseAlignsAndTheAidedPartIsCentimetreLevel(const OutageDemoResult& r) {
  ASSERT_EQ(r.cases.size(), 6u);
  ASSERT_TRUE(r.init.has_value());
  EXPECT_EQ(r.init->strategy, "butterworth");
  EXPECT_EQ(r.init->xy_method, "xy_ceres");
  ASSERT_EQ(r.checkpoints_s.size(), 3u);
  for (const OutageCase& c : r.cases) {
    SCOPED_TRACE(std::string(to_string(c.start)) + (c.speed_log ? " + log" : ""));
    EXPECT_TRUE(c.initialized);
    EXPECT_LT(c.aided.horizontal_rms_m, 0.1);
    for (double d : c.drift_m) EXPECT_TRUE(std::isfinite(d));
    EXPECT_GE(c.max_drift_m, c.final_drift_m);
  }
}

void check_TheInitializationCaseStartsTheOutageWithTheInitializationsBiases(const OutageDemoResult& r) {
  // The re-seed at the end of the window carries the estimator's accuracy into the filter: gyro x / y within the
  // issue-4 bound (2.5e-3 deg/s), z within 1e-4 deg/s, accel z within 2e-4 m/s^2 of the realised mean.
  const OutageCase* c = r.find(BiasStart::kInitialization, false);
  ASSERT_NE(c, nullptr);
  const init::Vector6d& e = c->bias_error_at_outage;
  EXPECT_LT(std::abs(e[0]), 2.5e-3 * kD);
  EXPECT_LT(std::abs(e[1]), 2.5e-3 * kD);
  EXPECT_LT(std::abs(e[2]), 1e-4 * kD);
  EXPECT_LT(std::abs(e[5]), 2e-4);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(c->bias_at_outage[i], r.init->seed.gyro_bias_radps[i], 1e-4 * kD);
  // Zero: the biases start the outage near zero (the first solution comes after up to 0.1 s of updates with the
  // prior's 0.2 deg/s sigma); the error is about the whole bias.
  const OutageCase* z = r.find(BiasStart::kZero, false);
  ASSERT_NE(z, nullptr);
  EXPECT_LT(z->bias_at_outage.head<3>().norm(), 0.03 * kD);
  EXPECT_GT(std::abs(z->bias_error_at_outage[0]), 0.05 * kD);
  EXPECT_GT(std::abs(z->bias_error_at_outage[1]), 0.05 * kD);
}

void check_WithTheSpeedLogEveryStartStaysInsideOneNauticalMileAfterOneHour(const OutageDemoResult& r) {
  for (BiasStart s : kBiasStarts) {
    const OutageCase* c = r.find(s, true);
    ASSERT_NE(c, nullptr);
    EXPECT_TRUE(c->inside_1nm()) << to_string(s) << ": " << c->final_drift_m << " m";
    // The filter knows it is coasting: its 3 sigma covers the drift.
    EXPECT_LT(c->final_drift_m, 3.0 * c->final_sigma_h_m) << to_string(s);
  }
}

void check_WithoutTheSpeedLogZeroBiasesDriftTheMost(const OutageDemoResult& r) {
  // IMU + gyrocompass alone: a MEMS IMU's free-inertial hour. Zero biases (0.1 deg/s gyro bias left in) drift
  // the furthest; the two estimates both leave the 1 NM criterion far behind (the bias instability of the
  // paper's IMU, 5e-3 deg/s at 300 s, moves the bias by more than either estimate's error within minutes).
  const OutageCase* zero = r.find(BiasStart::kZero, false);
  const OutageCase* ours = r.find(BiasStart::kInitialization, false);
  const OutageCase* ekf = r.find(BiasStart::kEkfConvergence, false);
  ASSERT_TRUE(zero && ours && ekf);
  EXPECT_GT(zero->final_drift_m, ours->final_drift_m);
  EXPECT_GT(zero->final_drift_m, ekf->final_drift_m);
  for (std::size_t k = 0; k < r.checkpoints_s.size(); ++k) EXPECT_GT(zero->drift_m[k], ours->drift_m[k]) << k;
}

// The four checks of the default demo, each in its own function: a fatal failure (ASSERT) ends only its own check,
// as it did when they were four tests.
TEST(DemoOutage, DefaultDemoChecks) {
  const OutageDemoResult r = run_default_demo();
  {
    SCOPED_TRACE("EveryCaseAlignsAndTheAidedPartIsCentimetreLevel");
    check_EveryCaseAlignsAndTheAidedPartIsCentimetreLevel(r);
  }
  {
    SCOPED_TRACE("TheInitializationCaseStartsTheOutageWithTheInitializationsBiases");
    check_TheInitializationCaseStartsTheOutageWithTheInitializationsBiases(r);
  }
  {
    SCOPED_TRACE("WithTheSpeedLogEveryStartStaysInsideOneNauticalMileAfterOneHour");
    check_WithTheSpeedLogEveryStartStaysInsideOneNauticalMileAfterOneHour(r);
  }
  {
    SCOPED_TRACE("WithoutTheSpeedLogZeroBiasesDriftTheMost");
    check_WithoutTheSpeedLogZeroBiasesDriftTheMost(r);
  }
}

}  // namespace
}  // namespace shipnav::app

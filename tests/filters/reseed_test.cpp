// Navigator::reseed_biases and the scheduled re-seed of run_replay: an initialization that completes while the
// filter runs replaces the bias states it observed and leaves the others to the filter.
#include <gtest/gtest.h>

#include <cmath>
#include <Eigen/Eigenvalues>
#include <limits>

#include "filters/navigator.hpp"
#include "filters/replay.hpp"
#include "filters/state_layout.hpp"
#include "tests/filters/voyage_fixture.hpp"

namespace shipnav::filters {
namespace {

using testing::kD;

NavState start_state() {
  NavState x;
  x.kin.t_ns = 1'000'000'000;
  x.kin.pos = Geodetic{0.62, 2.44, 0.0};
  x.kin.v_n = Eigen::Vector3d(3.0, 1.0, 0.0);
  x.gyro_bias_b = Eigen::Vector3d(0.01, 0.02, 0.003) * kD;
  x.accel_bias_b = Eigen::Vector3d(0.004, -0.005, 0.006);
  return x;
}

BiasSeed some_seed() {
  BiasSeed s;
  s.gyro_bias_radps = Eigen::Vector3d(-0.09, 0.1, 0.0036) * kD;
  s.accel_bias_mps2 = Eigen::Vector3d(0.04, 0.016, -0.0103);
  Eigen::Matrix<double, 6, 1> sig;
  sig << Eigen::Vector3d::Constant(1e-3 * kD), Eigen::Vector3d(2e-3, 3e-3, 4e-4);
  s.covariance = sig.array().square().matrix().asDiagonal();
  s.covariance(0, 1) = s.covariance(1, 0) = 0.5 * sig[0] * sig[1];  // a correlation to carry over
  return s;
}

/// Runs a few IMU samples at rest so that the bias block gets correlated with the attitude and velocity.
void propagate(Navigator& nav, int n) {
  for (int k = 1; k <= n; ++k) {
    ImuSample s;
    s.t_ns = start_state().kin.t_ns + k * 10'000'000;
    s.gyro = Eigen::Vector3d::Zero();
    s.accel = Eigen::Vector3d(0.0, 0.0, -9.8);
    nav.push(s);
  }
}

TEST(Reseed, SeededAxesTakeTheSeedAndTheOthersKeepTheFiltersEstimate) {
  EkfConfig cfg;
  NavigatorOptions opt;
  opt.initial_state = start_state();
  Navigator nav(cfg, opt);
  propagate(nav, 50);
  const Eigen::MatrixXd P0 = nav.filter().covariance_copy();
  const NominalState x0 = nav.filter().nominal();
  const BiasSeed seed = some_seed();
  // The initialization observed every axis but accel x / y (the paper's finding).
  nav.reseed_biases(seed, {true, true, true, false, false, true});
  const NominalState& x = nav.filter().nominal();
  const Eigen::MatrixXd P = nav.filter().covariance_copy();
  const int g = blocks::kGyroBias.idx;
  for (int i = 0; i < 3; ++i) EXPECT_EQ(x.gyro_bias_b[i], seed.gyro_bias_radps[i]);
  EXPECT_EQ(x.accel_bias_b[0], x0.accel_bias_b[0]);
  EXPECT_EQ(x.accel_bias_b[1], x0.accel_bias_b[1]);
  EXPECT_EQ(x.accel_bias_b[2], seed.accel_bias_mps2[2]);
  // Variances: seeded axes from the seed (with its correlation), kept axes from the filter (with theirs).
  EXPECT_DOUBLE_EQ(P(g + 0, g + 0), seed.covariance(0, 0));
  EXPECT_DOUBLE_EQ(P(g + 0, g + 1), seed.covariance(0, 1));
  EXPECT_DOUBLE_EQ(P(g + 5, g + 5), seed.covariance(5, 5));
  EXPECT_DOUBLE_EQ(P(g + 3, g + 3), P0(g + 3, g + 3));
  EXPECT_DOUBLE_EQ(P(g + 3, g + 4), P0(g + 3, g + 4));
  // Between the groups, and between the bias block and the rest: cleared (independent information).
  EXPECT_EQ(P(g + 0, g + 3), 0.0);
  EXPECT_EQ(P(g + 5, g + 4), 0.0);
  EXPECT_EQ(P.block(0, g, g, 6).cwiseAbs().maxCoeff(), 0.0);
  // The rest of the state is untouched.
  EXPECT_EQ(x.kin.pos.lat_rad, x0.kin.pos.lat_rad);
  EXPECT_EQ(P.topLeftCorner(g, g), P0.topLeftCorner(g, g));
  // Still a covariance.
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(P).eigenvalues().minCoeff(), -1e-18);
}

TEST(Reseed, BeforeInitialisationTheSeedIsAppliedAtInitialisation) {
  EkfConfig cfg;
  ReplayOptions opt;
  opt.initial_state = start_state();
  Navigator nav(cfg, opt);  // initialised at construction with an initial state: reseed applies at once
  nav.reseed_biases(some_seed());
  EXPECT_EQ(nav.filter().nominal().gyro_bias_b, some_seed().gyro_bias_radps);
  // With alignment from the data, the filter starts later: the seed waits for it.
  NavigatorOptions aligning;
  Navigator later(cfg, aligning);
  EXPECT_FALSE(later.initialized());
  EXPECT_NO_THROW(later.reseed_biases(some_seed()));
}

TEST(Reseed, BadSeedsAreRejectedWithAClearError) {
  EkfConfig cfg;
  NavigatorOptions opt;
  opt.initial_state = start_state();
  Navigator nav(cfg, opt);
  BiasSeed nan_seed = some_seed();
  nan_seed.gyro_bias_radps.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(nav.reseed_biases(nan_seed), std::invalid_argument);
  BiasSeed not_psd = some_seed();
  not_psd.covariance(3, 3) = -1e-6;
  EXPECT_THROW(nav.reseed_biases(not_psd), std::invalid_argument);
  // A negative variance on an axis that is not seeded does not matter.
  EXPECT_NO_THROW(nav.reseed_biases(not_psd, {true, true, true, false, true, true}));
}

TEST(Reseed, TheReplayAppliesAScheduledReseedAtItsTime) {
  const SimulatorConfig sc = testing::voyage_config(120.0, 50.0, 7);
  const SimulatedVoyage v = simulate_voyage(sc);
  ReplayInputs in;
  in.imu = v.imu;
  in.gnss = v.gnss;
  in.heading = v.heading;
  ReplayOptions ro;
  ro.collect_solutions = true;
  ScheduledReseed rs;
  rs.t_ns = v.imu.front().t_ns + from_seconds(60.0);
  rs.seed = some_seed();
  rs.seed.gyro_bias_radps = Eigen::Vector3d(0.3, -0.2, 0.05) * kD;  // far from the voyage's bias: visible
  ro.reseed = rs;
  const ReplayResult r = run_replay(testing::ekf_config_for(sc), in, ro);
  ASSERT_TRUE(r.initialized);
  // The first solution at or after the re-seed carries the seed (to within what 0.1 s of updates can move it);
  // the last one before it does not.
  const NavSolution* before = nullptr;
  const NavSolution* after = nullptr;
  for (const NavSolution& s : r.solutions) {
    if (s.t_ns < rs.t_ns) before = &s;
    if (s.t_ns >= rs.t_ns && after == nullptr) after = &s;
  }
  ASSERT_TRUE(before && after);
  EXPECT_GT((before->state.gyro_bias_b - rs.seed.gyro_bias_radps).norm(), 0.01 * kD);
  EXPECT_LT((after->state.gyro_bias_b - rs.seed.gyro_bias_radps).norm(), 1e-3 * kD);
}

}  // namespace
}  // namespace shipnav::filters

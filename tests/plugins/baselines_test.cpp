// The baseline strategies: none (the prior), static (coarse alignment while moored) and ekf (the biases the
// filter converges to), on simulated data with the paper's IMU (METHOD.md T1, Sim A biases).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "init/registry.hpp"
#include "nav/earth.hpp"
#include "nav/simulator.hpp"
#include "plugins/register_builtin.hpp"
#include "plugins/strategies.hpp"
#include "tests/filters/voyage_fixture.hpp"
#include "tests/plugins/plugin_test_util.hpp"

namespace shipnav::plugins {
namespace {

using ::testing::HasSubstr;
constexpr double kD = M_PI / 180.0;

init::StrategyRegistry builtin_registry() {
  init::StrategyRegistry r;
  register_builtin_strategies(r);
  return r;
}

init::InitWindow window_of(const SimulatedVoyage& v) {
  init::InitWindow w;
  w.imu = v.imu;
  w.gnss = v.gnss;
  w.heading = v.heading;
  w.speed_log = v.speed_log;
  w.start_ns = v.imu.front().t_ns;
  w.end_ns = v.imu.back().t_ns + 1;
  return w;
}

TEST(Baselines, NoneReturnsThePrior) {
  init::StrategyContext c;
  c.prior.gyro_bias_radps = Eigen::Vector3d(1e-4, -2e-4, 3e-5);
  c.prior.accel_bias_mps2 = Eigen::Vector3d(0.01, 0.02, -0.03);
  c.prior.covariance = Eigen::Matrix<double, 6, 6>::Identity() * 4e-6;
  const auto s = builtin_registry().create_strategy("none");
  EXPECT_FALSE(s->needs_difference());
  const auto e = s->estimate(c);
  EXPECT_EQ(e.bias.head<3>(), c.prior.gyro_bias_radps);
  EXPECT_EQ(e.bias.tail<3>(), c.prior.accel_bias_mps2);
  for (Eigen::Index i = 0; i < 6; ++i) EXPECT_DOUBLE_EQ(e.sigma[i], 2e-3);
}

/// A moored ship: no speed, calm water, the paper's IMU; 300 s at 50 Hz.
SimulatorConfig still_ship_config(std::uint64_t seed) {
  SimulatorConfig sc = filters::testing::voyage_config(300.0, 50.0, seed);
  sc.voyage.start_speed_mps = 0.0;
  sc.voyage.start_heading_rad = 0.7;  // not north: the Earth-rate projection on x / y is exercised
  sc.voyage.legs = {VoyageLeg{300.0, 0.0, 0.0}};
  sc.sea.components = 0;
  return sc;
}

TEST(Baselines, StaticRecoversTheBiasesOfAStillShip) {
  const SimulatorConfig sc = still_ship_config(21);
  const SimulatedVoyage v = simulate_voyage(sc);
  const filters::EkfConfig ekf = filters::testing::ekf_config_for(sc);
  const init::InitWindow w = window_of(v);
  init::StrategyContext c;
  c.window = &w;
  c.ekf = &ekf;
  const auto s = builtin_registry().create_strategy("static");
  EXPECT_FALSE(s->needs_difference());
  const init::BiasEstimate e = s->estimate(c);
  const Eigen::Vector3d true_g = v.injected.gyro_bias_mean_radps, true_a = v.injected.accel_bias_mean_mps2;
  const double T = to_seconds(v.imu.back().t_ns - v.imu.front().t_ns);
  const double g = 9.8;
  for (int i = 0; i < 3; ++i) {
    std::printf("[static] gyro %c: est %+.6f true %+.6f deg/s (sigma %.6f)\n", "xyz"[i], e.bias[i] / kD,
                true_g[i] / kD, e.sigma[i] / kD);
    // Bound: white noise of the mean (ARW / sqrt(T)) at 4.5 sigma, plus the Earth-rate projection error of
    // the tilt that the levelling takes from the horizontal accel biases (Omega |b_xy| / g, ~1.7e-5 deg/s).
    const double noise = sc.imu.errors.gyro_arw_radps_rthz[i] / std::sqrt(T);
    const double tilt = std::hypot(true_a.x(), true_a.y()) / g;
    EXPECT_NEAR(e.bias[i], true_g[i], 4.5 * noise + wgs84::kEarthRate_radps * tilt) << "gyro " << i;
  }
  // Accel z: white noise of the mean plus the levelling's second-order term |b_xy|^2 / (2 g) (the bias
  // magnitude is read along the levelled vertical), ~9e-5 m/s^2 for the Sim A horizontal biases.
  const double noise_z = sc.imu.errors.accel_vrw_mps2_rthz.z() / std::sqrt(T);
  const double second_order = (true_a.x() * true_a.x() + true_a.y() * true_a.y()) / (2.0 * g);
  std::printf("[static] accel z: est %+.6f true %+.6f m/s^2 (sigma %.6f)\n", e.bias[5], true_a.z(), e.sigma[5]);
  EXPECT_NEAR(e.bias[5], true_a.z(), 4.5 * noise_z + 1.1 * second_order);
  // Horizontal accel: absorbed by the levelling (~0), flagged.
  EXPECT_FALSE(e.observable[3]);
  EXPECT_FALSE(e.observable[4]);
  EXPECT_LT(std::fabs(e.bias[3]), 1e-3);
  EXPECT_NEAR(e.diagnostics.at("static.heading_deg"), 0.7 / kD, 0.05);  // gyrocompass mean, 0.1 deg noise
  // The reported sigma is the zero-frequency noise of the mean (batch means) plus a small attitude term.
  // Lower: the white part ARW / sqrt(T) within the 19-dof band (0.53 x). Upper: 1.52 x the white part and
  // the attitude term, plus the Gauss-Markov bias wander that the batch means also see: the spread of 20
  // batch means of a GM process is at most its stationary sigma, divided by sqrt(B - 1).
  const double white_x = sc.imu.errors.gyro_arw_radps_rthz[0] / std::sqrt(T);
  EXPECT_GT(e.sigma[0], 0.53 * white_x);
  EXPECT_LT(e.sigma[0], 1.52 * std::hypot(white_x, wgs84::kEarthRate_radps * 0.05 / 9.80665) +
                            sc.imu.errors.gyro_bias_instability_radps[0] / std::sqrt(19.0));
}

TEST(Baselines, StaticRefusesAMovingShip) {
  SimulatorConfig sc = filters::testing::voyage_config(120.0, 50.0, 3);  // under way, default sea state
  const SimulatedVoyage v = simulate_voyage(sc);
  const filters::EkfConfig ekf = filters::testing::ekf_config_for(sc);
  const init::InitWindow w = window_of(v);
  init::StrategyContext c;
  c.window = &w;
  c.ekf = &ekf;
  const auto s = builtin_registry().create_strategy("static");
  try {
    s->estimate(c);
    ADD_FAILURE() << "a moving ship must be refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("the ship is not still"));
    EXPECT_THAT(e.what(), HasSubstr("max_gyro_std_dps"));
  }
  // Missing aids are named.
  const SimulatedVoyage still = simulate_voyage(still_ship_config(4));
  init::InitWindow ws = window_of(still);
  ws.heading = {};
  c.window = &ws;
  try {
    s->estimate(c);
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("heading"));
  }
}

TEST(Baselines, EkfConvergesTowardTheInjectedBiases) {
  // 15 min of the default voyage (departure, turns) at 50 Hz with RTK and a gyrocompass; the filter starts
  // from zero biases with its default 0.2 deg/s and 0.05 m/s^2 initial sigmas.
  const SimulatorConfig sc = filters::testing::voyage_config(900.0, 50.0, 17);
  const SimulatedVoyage v = simulate_voyage(sc);
  const filters::EkfConfig ekf = filters::testing::ekf_config_for(sc);
  const init::InitWindow w = window_of(v);
  init::StrategyContext c;
  c.window = &w;
  c.ekf = &ekf;
  c.prior.covariance.setIdentity();  // ignored by default (use_prior_covariance false)
  const auto s = builtin_registry().create_strategy("ekf");
  EXPECT_FALSE(s->needs_difference());
  const init::BiasEstimate e = s->estimate(c);
  const Eigen::Vector3d true_g = v.injected.gyro_bias_mean_radps, true_a = v.injected.accel_bias_mean_mps2;
  for (int i = 0; i < 3; ++i) {
    std::printf("[ekf] gyro %c: est %+.6f true %+.6f deg/s (sigma %.6f)\n", "xyz"[i], e.bias[i] / kD,
                true_g[i] / kD, e.sigma[i] / kD);
  }
  for (int i = 0; i < 3; ++i) {
    std::printf("[ekf] accel %c: est %+.6f true %+.6f m/s^2 (sigma %.6f)\n", "xyz"[i], e.bias[3 + i], true_a[i],
                e.sigma[3 + i]);
  }
  // Consistency: the final estimate tracks the current bias, which wanders around the run mean with the
  // Gauss-Markov sigma (T1 bias instability); 3 sqrt(sigma_filter^2 + sigma_GM^2), as the filter's own test.
  for (int i = 0; i < 3; ++i) {
    const double sg = std::hypot(e.sigma[i], sc.imu.errors.gyro_bias_instability_radps[i]);
    const double sa = std::hypot(e.sigma[3 + i], sc.imu.errors.accel_bias_instability_mps2[i]);
    EXPECT_NEAR(e.bias[i], true_g[i], 3.0 * sg) << "gyro " << i;
    EXPECT_NEAR(e.bias[3 + i], true_a[i], 3.0 * sa) << "accel " << i;
  }
  // Convergence: starting from 0, the well-observed axes got within 10 % of the injected value (gyro x / y
  // are 0.09 / 0.1 deg/s, observed through roll / pitch against the gravity vector within minutes; accel z
  // through the GNSS height), and the filter became much surer than its start (sigma < 1/4 of initial).
  EXPECT_LT(std::fabs(e.bias[0] - true_g[0]), 0.10 * std::fabs(true_g[0]));
  EXPECT_LT(std::fabs(e.bias[1] - true_g[1]), 0.10 * std::fabs(true_g[1]));
  EXPECT_LT(std::fabs(e.bias[5] - true_a[2]), 0.10 * std::fabs(true_a[2]));
  for (int i = 0; i < 3; ++i) EXPECT_LT(e.sigma[i], 0.25 * ekf.initial.gyro_bias_radps[i]) << i;
  EXPECT_LT(e.sigma[5], 0.25 * ekf.initial.accel_bias_mps2[2]);
  EXPECT_GT(e.diagnostics.at("ekf.gnss_fused"), 0.9 * 5.0 * 900.0 * 0.9);  // ~5 Hz fixes fused
}

TEST(Baselines, EkfNeedsTheWindowAndTheFilterConfig) {
  const auto s = builtin_registry().create_strategy("ekf", testing::params({{"average_last_s", "60"}}));
  init::StrategyContext c;
  EXPECT_THROW(s->estimate(c), std::invalid_argument);
  EXPECT_THROW(builtin_registry().create_strategy("ekf", testing::params({{"average_last", "60"}})),
               std::invalid_argument);
}

}  // namespace
}  // namespace shipnav::plugins

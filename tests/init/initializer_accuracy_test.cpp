// The whole initialization on simulated 30-minute voyages (100 Hz IMU with the paper's noise, METHOD.md T1 /
// Q6) with the paper's injected biases, averaged over 10 seeds: the butterworth strategy must recover gyro x / y
// to 2.5e-3 deg/s, gyro z to 1e-4 deg/s and accel z to 2e-4 m/s^2 (the acceptance levels; the paper's
// simulation errors are 1e-4 / 2.3e-3 / 1e-6 deg/s and 1.5e-4 m/s^2). Every strategy is run (--compare-all)
// and its mean error printed beside the paper's.
//
// Truth: the realised mean of the simulated bias over the run (constant + random walk + Gauss-Markov). The
// paper's bias instability (gyro x 5.3e-3 deg/s, tau 300 s) alone moves the 30-minute mean of the bias by
// ~0.58 sigma = 3e-3 deg/s from the configured constant, more than the acceptance level, so the constant is
// not what an estimator over the window can (or should) recover.
//
// Runtime (Release, this machine): ~1 s per 30-minute voyage for simulation + initialization, so one test
// case per bias set (10 voyages each).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "init/init_report.hpp"
#include "init/initializer.hpp"
#include "nav/simulator.hpp"
#include "plugins/register_builtin.hpp"
#include "tests/filters/voyage_fixture.hpp"

namespace shipnav::init {
namespace {

using filters::testing::kD;

constexpr int kSeeds = 10;

struct PaperRow {
  double gx, gy, gz, az;  // paper errors [deg/s, deg/s, deg/s, m/s^2]
};

struct BiasSet {
  const char* name;
  Eigen::Vector3d gyro_dps;
  double accel_z_mps2;
  std::map<std::string, PaperRow> paper;  // METHOD.md T7-T10
};

void run_set(const BiasSet& set) {
  StrategyRegistry registry;
  plugins::register_builtin_strategies(registry);
  std::map<std::string, Vector6d> sum_err;
  std::map<std::string, int> count;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    SimulatorConfig sc = filters::testing::voyage_config(1800.0, 100.0, static_cast<std::uint64_t>(seed));
    sc.imu.errors.gyro_bias_radps = set.gyro_dps * kD;
    sc.imu.errors.accel_bias_mps2.z() = set.accel_z_mps2;
    const SimulatedVoyage v = simulate_voyage(sc);
    InitWindow data;
    data.imu = v.imu;
    data.gnss = v.gnss;
    data.heading = v.heading;
    InitConfig ic;  // defaults: butterworth, 1800 s, EKF frozen-bias attitude, estimated lags
    InitRunOptions ro;
    ro.compare_all = true;
    const InitResult res = run_initialization(ic, filters::testing::ekf_config_for(sc), data, registry, ro);
    // 30 min of data minus the TG's edge trims.
    EXPECT_GT(res.window_length_s, 1799.0);
    ASSERT_TRUE(res.pipeline);
    EXPECT_GT(res.pipeline->series.size(), 17800u);
    bool warned = false;
    for (const auto& w : res.warnings) warned = warned || w == kAccelXyNotObservable;
    EXPECT_TRUE(warned);
    EXPECT_FALSE(res.selected.estimate.observable[3]);
    EXPECT_FALSE(res.selected.estimate.observable[4]);
    TruthBiases truth;
    truth.bias << v.injected.gyro_bias_mean_radps, v.injected.accel_bias_mean_mps2;
    const InitReport rep = make_init_report(res, truth);
    for (const StrategyReport& s : rep.strategies) {
      if (!s.ok) continue;
      Vector6d e;
      for (std::size_t a = 0; a < kAxes; ++a) e[static_cast<Eigen::Index>(a)] = s.axes[a].error;
      if (!sum_err.count(s.name)) sum_err[s.name] = Vector6d::Zero();
      sum_err[s.name] += e;
      ++count[s.name];
    }
  }
  std::printf("\n%s: mean |error| over %d seeds (ours) vs the paper's single run\n", set.name, kSeeds);
  std::printf("%-14s %11s %11s %11s %11s   | paper %9s %9s %9s %9s\n", "strategy", "gx[d/s]", "gy[d/s]", "gz[d/s]",
              "az[m/s2]", "gx", "gy", "gz", "az");
  for (const auto& [name, s] : sum_err) {
    const Vector6d m = s / count[name];
    std::printf("%-14s %11.3e %11.3e %11.3e %11.3e", name.c_str(), m[0] / kD, m[1] / kD, m[2] / kD, m[5]);
    const auto p = set.paper.find(name);
    if (p != set.paper.end()) {
      std::printf("   | %9.1e %9.1e %9.1e %9.1e", p->second.gx, p->second.gy, p->second.gz, p->second.az);
    }
    std::printf("\n");
  }
  ASSERT_EQ(count["butterworth"], kSeeds);
  const Vector6d b = sum_err["butterworth"] / kSeeds;
  EXPECT_LT(b[0] / kD, 2.5e-3);
  EXPECT_LT(b[1] / kD, 2.5e-3);
  EXPECT_LT(b[2] / kD, 1e-4);
  EXPECT_LT(b[5], 2e-4);
}

const std::map<std::string, PaperRow> kPaperA = {
    {"mean", {1e-4, 2.5e-3, 5e-6, 1.4413e-4}},        {"least_squares", {1e-4, 2.5e-3, 5e-6, 1.4413e-4}},
    {"fft", {1e-4, 2.5e-3, 5e-6, 1.4413e-4}},         {"butterworth", {1e-4, 2.3e-3, 1e-6, 1.4737e-4}},
    {"median", {1.2e-3, 7e-4, 8.6e-5, 4.4625e-5}},     {"ncc", {1.3e-3, 2e-3, 3.085e-3, 1.1764e-1}}};
const std::map<std::string, PaperRow> kPaperB = {
    {"mean", {1e-4, 2.5e-3, 5e-6, 1.4522e-4}},        {"least_squares", {1e-4, 2.5e-3, 5e-6, 1.4522e-4}},
    {"fft", {1e-4, 2.5e-3, 5e-6, 1.4522e-4}},         {"butterworth", {1e-4, 2.3e-3, 0.0, 1.4846e-4}},
    {"median", {1.2e-3, 7e-4, 8.5e-5, 4.0386e-5}},     {"ncc", {4.1e-3, 2e-4, 3.897e-3, 1.1755e-1}}};

TEST(InitializerAccuracy, PaperSimASetTenSeeds) {
  run_set({"Sim A (-0.0913, 0.102, 0.003585 deg/s; accel z -0.01033 m/s^2)", Eigen::Vector3d(-0.0913, 0.102, 0.003585),
           -0.01033, kPaperA});
}

TEST(InitializerAccuracy, PaperSimBSetTenSeeds) {
  run_set({"Sim B (-0.09413, 0.0998, 0.004397 deg/s; accel z -0.00956 m/s^2)",
           Eigen::Vector3d(-0.09413, 0.0998, 0.004397), -0.00956, kPaperB});
}

}  // namespace
}  // namespace shipnav::init

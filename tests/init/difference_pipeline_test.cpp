// The IMU - TG difference pipeline on simulated voyages: a bias-free ideal IMU gives a near-zero difference,
// injected biases appear in the mean of the difference, lags are recovered, bad inputs are named.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "init/difference_pipeline.hpp"
#include "init/window_select.hpp"
#include "nav/simulator.hpp"
#include "tests/filters/voyage_fixture.hpp"

namespace shipnav::init {
namespace {

using filters::testing::kD;

double mean_of(const std::vector<double>& v) {
  double s = 0.0;
  for (const double x : v) s += x;
  return s / static_cast<double>(v.size());
}

double rms_of(const std::vector<double>& v) {
  double s = 0.0;
  for (const double x : v) s += x * x;
  return std::sqrt(s / static_cast<double>(v.size()));
}

struct PipelineRun {
  SimulatedVoyage voyage;
  DifferencePipelineResult result;
};

InitWindow window_of(const SimulatedVoyage& v) {
  InitWindow w;
  w.imu = v.imu;
  w.gnss = v.gnss;
  w.heading = v.heading;
  w.speed_log = v.speed_log;
  return w;
}

PipelineRun run(const SimulatorConfig& sc, InitConfig ic = {}) {
  PipelineRun r;
  r.voyage = simulate_voyage(sc);
  const filters::EkfConfig ekf = filters::testing::ekf_config_for(sc);
  ic.window.length_s = sc.duration_s;
  ic.window.min_length_s = std::min(ic.window.min_length_s, sc.duration_s);
  const SelectedWindow sel = select_window(ic.window, window_of(r.voyage));
  r.result = run_difference_pipeline(ic, ekf, {}, sel.window, filters::BiasSeed{});
  return r;
}

TEST(DifferencePipeline, BiasFreeIdealImuGivesNearZeroDifference) {
  SimulatorConfig sc = filters::testing::voyage_config(600.0, 100.0, 3);
  sc.imu.errors = ImuErrorModel{};  // ideal IMU
  InitConfig ic;
  ic.window.min_length_s = 600.0;
  const PipelineRun r = run(sc, ic);
  const DifferenceSeries& d = r.result.series;
  ASSERT_GT(d.size(), 5000u);
  for (std::size_t a = 0; a < kAxes; ++a) {
    std::printf("%s mean %.3e rms %.3e tg_rms %.3e\n", axis_name(a), mean_of(d.diff[a]), rms_of(d.diff[a]),
                r.result.motion.axes[a].motion_rms);
  }
  // Bounds (600 s window, ideal IMU, RTK GNSS, 0.1 deg gyrocompass): the mean of a TG rate is (end - start) / T
  // of the smoothed angle, so heading noise (0.1 deg, ~0.04 deg after the 1 Hz smoother) gives gyro z
  // sqrt(2) * 7e-4 rad / 600 s = 1.7e-6 rad/s (1 sigma; bound 3.5 sigma); the EKF roll / pitch of an ideal
  // IMU are good to ~0.02 deg: 8e-7 rad/s (bound 2.5 sigma); accelerometers: GNSS velocity noise (2 cm/s)
  // gives sqrt(2) * 0.02 / 600 = 5e-5 m/s^2 on z (bound 2 sigma) and tilt errors g * 2e-5 rad on x / y.
  EXPECT_LT(std::abs(mean_of(d.diff[0])), 2e-6);
  EXPECT_LT(std::abs(mean_of(d.diff[1])), 2e-6);
  EXPECT_LT(std::abs(mean_of(d.diff[2])), 6e-6);
  EXPECT_LT(std::abs(mean_of(d.diff[3])), 2e-4);
  EXPECT_LT(std::abs(mean_of(d.diff[4])), 2e-4);
  EXPECT_LT(std::abs(mean_of(d.diff[5])), 1e-4);
  // The motion dominates the gyro x / y difference by far (residual RMS << signal RMS).
  EXPECT_GT(r.result.motion.axes[0].motion_fraction, 0.99);
  EXPECT_TRUE(r.result.motion.passed);
  std::printf("lags: gnss %.4f (%.3f) heading %.4f (%.3f)\n", r.result.gnss_lag.lag_s,
              r.result.gnss_lag.peak_correlation, r.result.heading_lag.lag_s, r.result.heading_lag.peak_correlation);
  for (const auto& t : r.result.timings) std::printf("%s %.3f s\n", t.stage.c_str(), t.seconds);
}

}  // namespace
}  // namespace shipnav::init

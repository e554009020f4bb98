// What limits the X/Y refinement: 30 minutes, moderate sea, the simulation pair (0.039, 0.016) m/s^2, the paper's
// IMU noise, with one error source of the simulation switched off at a time, on two voyages: the reference of
// the accuracy tests (the calibration zig-zag of a small ship) and the gentler zig-zag of a rigid hull. The
// source whose removal shrinks the error is the one the refinement's accuracy is limited by.
// Counters per source: rms_err_x_mps2 / rms_err_y_mps2, max_err_mps2 (largest |x| or |y| error), sigma_x_mps2 /
// sigma_y_mps2 (the mean reported 1-sigma), within_5e3 (seeds with both errors within 5e-3), ekf_reruns.
//   build/benchmarks/bench_xy_noise_bench --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "plugins/register_xy.hpp"
#include "tests/init/xy_fixture.hpp"

namespace shipnav::init {
namespace {

enum Source : int {
  kNone = 0,           // the paper's noise, as in the tests
  kGyroInstability,    // gyro Gauss-Markov bias (19 / 18 deg/h x / y, tau 300 s)
  kAccelInstability,   // accel Gauss-Markov bias (2.5e-5 .. 7.8e-5 m/s^2)
  kAccelWhite,         // accel velocity random walk
  kGyroWhite,          // gyro angle random walk
  kGnssHeight,         // GNSS vertical noise (5 cm -> 0)
  kAllBiasInstability  // gyro and accel instability both off
};

SimulatorConfig study_config(std::uint64_t seed, int source, bool reference) {
  SimulatorConfig sc =
      reference ? testing::xy_voyage_config(seed, 0.039, 0.016, testing::Manoeuvre::kCalibration, 1800.0,
                                            testing::small_ship_hull())
                : testing::xy_voyage_config(seed, 0.039, 0.016, testing::Manoeuvre::kZigZag);
  ImuErrorModel& e = sc.imu.errors;
  switch (source) {
    case kGyroInstability: e.gyro_bias_instability_radps.setZero(); break;
    case kAccelInstability: e.accel_bias_instability_mps2.setZero(); break;
    case kAccelWhite: e.accel_vrw_mps2_rthz.setZero(); break;
    case kGyroWhite: e.gyro_arw_radps_rthz.setZero(); break;
    case kGnssHeight: sc.gnss.sigma_vertical_m = 1e-4; break;
    case kAllBiasInstability:
      e.gyro_bias_instability_radps.setZero();
      e.accel_bias_instability_mps2.setZero();
      break;
    default: break;
  }
  return sc;
}

void BM_XyNoiseSource(benchmark::State& state) {
  const int source = static_cast<int>(state.range(0));
  const int seeds = static_cast<int>(state.range(1));
  const bool reference = state.range(2) != 0;
  const std::unique_ptr<XyRefiner> refiner = plugins::make_xy_ceres_refiner(testing::test_xy_config());
  double sx2 = 0.0, sy2 = 0.0, sig_x = 0.0, sig_y = 0.0, reruns = 0.0, worst = 0.0;
  int used = 0, within = 0;
  for (auto _ : state) {
    for (int seed = 1; seed <= seeds; ++seed) {
      testing::XyCase c(study_config(static_cast<std::uint64_t>(seed), source, reference));
      const XyRefinement r = refiner->refine(c.context);
      reruns += r.objective_evaluations;
      if (!r.observable) continue;
      const Eigen::Vector3d err = r.accel_bias_mps2 - c.truth();
      sx2 += err.x() * err.x();
      sy2 += err.y() * err.y();
      sig_x += std::sqrt(r.covariance(0, 0));
      sig_y += std::sqrt(r.covariance(1, 1));
      worst = std::max({worst, std::abs(err.x()), std::abs(err.y())});
      if (std::abs(err.x()) <= 5e-3 && std::abs(err.y()) <= 5e-3) ++within;
      ++used;
    }
  }
  state.counters["source"] = source;
  state.counters["reference"] = reference ? 1 : 0;
  state.counters["rms_err_x_mps2"] = used > 0 ? std::sqrt(sx2 / used) : std::nan("");
  state.counters["rms_err_y_mps2"] = used > 0 ? std::sqrt(sy2 / used) : std::nan("");
  state.counters["sigma_x_mps2"] = used > 0 ? sig_x / used : std::nan("");
  state.counters["sigma_y_mps2"] = used > 0 ? sig_y / used : std::nan("");
  state.counters["max_err_mps2"] = worst;
  state.counters["within_5e3"] = within;
  state.counters["guard_fired"] = seeds - used;
  state.counters["ekf_reruns"] = reruns / seeds;
}

// Args: source switched off (see Source), seeds, voyage (1: the reference, 0: the rigid-hull zig-zag).
BENCHMARK(BM_XyNoiseSource)
    ->ArgsProduct({{kNone, kGyroInstability, kAccelInstability, kAccelWhite, kGyroWhite, kGnssHeight,
                    kAllBiasInstability},
                   {10},
                   {1, 0}})
    ->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace
}  // namespace shipnav::init

// Sensitivity of the X/Y refinement (xy_ceres, default config) to what the paper names as future work: the
// window length (10, 20, 30, 60 min), the sea state (calm, moderate, rough) and the manoeuvring (straight,
// turns, zig-zag, the calibration zig-zag), and to the hull (rigid: the waves only; a small ship that heels in
// turns and trims with speed, testing::small_ship_hull()). One factor at a time around the reference of the
// accuracy tests (30 min, moderate sea, calibration zig-zag, small ship), and the same around the gentler
// zig-zag of a rigid hull (the reference until the hull response existed). Five seeds per point (seeds 1-5),
// the simulation pair (0.039, 0.016) m/s^2. Counters: rms_err_x_mps2 / rms_err_y_mps2 (over the seeds where the
// guard let the estimate through), max_err_mps2, guard_fired (seeds that kept the prior), ekf_reruns (mean).
// One iteration per point: a refinement is seconds. The table of the README / issue 5 note comes from here:
//   build/benchmarks/bench_xy_sensitivity_bench --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "plugins/register_xy.hpp"
#include "tests/init/xy_fixture.hpp"

namespace shipnav::init {
namespace {

using testing::Manoeuvre;

enum Sea : int { kCalm = 0, kModerate = 1, kRough = 2 };

SimulatorConfig sensitivity_config(std::uint64_t seed, double minutes, int sea, int manoeuvre, int hull) {
  const Manoeuvre kinds[4] = {Manoeuvre::kStraight, Manoeuvre::kDefault, Manoeuvre::kZigZag, Manoeuvre::kCalibration};
  SimulatorConfig sc = testing::xy_voyage_config(seed, 0.039, 0.016, kinds[manoeuvre], minutes * 60.0,
                                                 hull != 0 ? testing::small_ship_hull() : HullResponse{});
  // Sea state: roll / pitch / yaw amplitude [deg], heave [m]. Moderate is the simulator's default
  // (3 / 1 / 0.5 deg, 0.5 m); the straight voyage of the fixture is calm, so the sea is set for every point.
  const double amp[3][4] = {{0.5, 0.2, 0.1, 0.1}, {3.0, 1.0, 0.5, 0.5}, {10.0, 4.0, 2.0, 2.0}};
  sc.sea.roll_amplitude_rad = amp[sea][0] * filters::testing::kD;
  sc.sea.pitch_amplitude_rad = amp[sea][1] * filters::testing::kD;
  sc.sea.yaw_amplitude_rad = amp[sea][2] * filters::testing::kD;
  sc.sea.heave_amplitude_m = amp[sea][3];
  return sc;
}

void BM_XySensitivity(benchmark::State& state) {
  const double minutes = static_cast<double>(state.range(0));
  const int sea = static_cast<int>(state.range(1));
  const int manoeuvre = static_cast<int>(state.range(2));
  const int hull = static_cast<int>(state.range(3));
  const std::unique_ptr<XyRefiner> refiner = plugins::make_xy_ceres_refiner(testing::test_xy_config());
  constexpr int kSeeds = 5;
  double sx2 = 0.0, sy2 = 0.0, reruns = 0.0, worst = 0.0;
  int used = 0, guarded = 0;
  for (auto _ : state) {
    for (int seed = 1; seed <= kSeeds; ++seed) {
      testing::XyCase c(sensitivity_config(static_cast<std::uint64_t>(seed), minutes, sea, manoeuvre, hull));
      const XyRefinement r = refiner->refine(c.context);
      reruns += r.objective_evaluations;
      if (!r.observable) {
        ++guarded;
        continue;
      }
      const Eigen::Vector3d e = r.accel_bias_mps2 - c.truth();
      sx2 += e.x() * e.x();
      sy2 += e.y() * e.y();
      worst = std::max({worst, std::fabs(e.x()), std::fabs(e.y())});
      ++used;
    }
  }
  state.counters["window_min"] = minutes;
  state.counters["sea"] = sea;
  state.counters["manoeuvre"] = manoeuvre;
  state.counters["hull"] = hull;
  state.counters["max_err_mps2"] = worst;
  state.counters["rms_err_x_mps2"] = used > 0 ? std::sqrt(sx2 / used) : std::nan("");
  state.counters["rms_err_y_mps2"] = used > 0 ? std::sqrt(sy2 / used) : std::nan("");
  state.counters["guard_fired"] = guarded;
  state.counters["ekf_reruns"] = reruns / kSeeds;
}

// Args: window [min], sea (0 calm, 1 moderate, 2 rough), manoeuvre (0 straight, 1 turns, 2 zig-zag,
// 3 calibration zig-zag), hull (0 rigid, 1 small ship).
BENCHMARK(BM_XySensitivity)
    // around the reference (30 min, moderate sea, calibration zig-zag, small ship)
    ->Args({10, 1, 3, 1})->Args({20, 1, 3, 1})->Args({30, 1, 3, 1})->Args({60, 1, 3, 1})  // window length
    ->Args({30, 0, 3, 1})->Args({30, 2, 3, 1})                                            // sea state
    ->Args({30, 1, 0, 1})->Args({30, 1, 1, 1})->Args({30, 1, 2, 1})                       // manoeuvring
    ->Args({30, 1, 3, 0})                                                                 // rigid hull
    // around the gentler zig-zag of a rigid hull
    ->Args({10, 1, 2, 0})->Args({20, 1, 2, 0})->Args({30, 1, 2, 0})->Args({60, 1, 2, 0})
    ->Args({30, 0, 2, 0})->Args({30, 2, 2, 0})
    ->Args({30, 1, 0, 0})->Args({30, 1, 1, 0})
    ->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace
}  // namespace shipnav::init

// X/Y refinement: xy_ceres against the paper's grid loop (xy_grid) on the same 30-minute windows (the
// calibration zig-zag of a small ship, as in the accuracy tests), with and without concurrent EKF re-runs.
// Arguments: parallel (1: two threads, 0: sequential) and the number of seeds (windows 1..N, the same for both
// refiners). Counters: ekf_reruns (objective evaluations per window), error_mps2 (RMS over the windows of the
// larger of the |x|, |y| errors against the realised truth; with one window, that error), error_x_mps2 /
// error_y_mps2 (RMS), s_per_rerun, final_cost_m2 (mean), and on the grid its ratios to xy_ceres of the same run
// and arguments (reruns_ratio_grid_over_ceres, wall_ratio_grid_over_ceres, also printed with the per-window
// errors and costs). Several windows because on one window the two errors differ by a fraction of the
// reported sigma either way: both minimise the same cost and end in the same flat valley. One iteration each.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <utility>
#include <vector>

#include "plugins/register_xy.hpp"
#include "tests/init/xy_fixture.hpp"

namespace shipnav::init {
namespace {

/// The window of seed s: the reference voyage of tests/init/xy_refine_test.cpp. Built once per process.
testing::XyCase& bench_case(std::uint64_t seed) {
  static std::map<std::uint64_t, std::unique_ptr<testing::XyCase>> cases;
  auto& c = cases[seed];
  if (!c) {
    c = std::make_unique<testing::XyCase>(testing::xy_voyage_config(seed, 0.039, 0.016, testing::Manoeuvre::kCalibration,
                                                                    1800.0, testing::small_ship_hull()));
  }
  return *c;
}

/// xy_ceres' figures per argument pair, measured in this run, for the grid's ratios (BM_XyCeres runs first).
struct CeresRun {
  double reruns = 0.0, seconds = 0.0, error = 0.0;
};
std::map<std::pair<int, int>, CeresRun> g_ceres;

void run(benchmark::State& state, bool grid) {
  const bool parallel = state.range(0) != 0;
  const int seeds = static_cast<int>(state.range(1));
  XyRefineConfig cfg = testing::test_xy_config();
  cfg.parallel = parallel;
  const std::unique_ptr<XyRefiner> r = grid ? plugins::make_xy_grid_refiner(cfg) : plugins::make_xy_ceres_refiner(cfg);
  for (int s = 1; s <= seeds; ++s) bench_case(static_cast<std::uint64_t>(s));  // simulate outside the timing
  double seconds = 0.0, reruns = 0.0, e2 = 0.0, ex2 = 0.0, ey2 = 0.0, cost = 0.0;
  int observable = 0;
  for (auto _ : state) {
    for (int s = 1; s <= seeds; ++s) {
      testing::XyCase& c = bench_case(static_cast<std::uint64_t>(s));
      const auto t0 = std::chrono::steady_clock::now();
      const XyRefinement out = r->refine(c.context);
      seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      benchmark::DoNotOptimize(out);
      const Eigen::Vector3d e = out.accel_bias_mps2 - c.truth();
      const double worst = std::max(std::fabs(e.x()), std::fabs(e.y()));
      e2 += worst * worst;
      ex2 += e.x() * e.x();
      ey2 += e.y() * e.y();
      reruns += out.objective_evaluations;
      cost += out.final_cost;
      observable += out.observable ? 1 : 0;
      std::printf("[xy_bench] %-8s %s seed %d: error x %+.2e y %+.2e m/s^2, cost %.6f m^2, %d re-runs\n",
                  grid ? "xy_grid" : "xy_ceres", parallel ? "parallel" : "sequential", s, e.x(), e.y(),
                  out.final_cost, out.objective_evaluations);
    }
  }
  const double n = static_cast<double>(seeds) * static_cast<double>(state.iterations());
  const double error = std::sqrt(e2 / n);
  const double wall = seconds / n;  // per window
  state.counters["ekf_reruns"] = reruns / n;
  state.counters["error_mps2"] = error;
  state.counters["error_x_mps2"] = std::sqrt(ex2 / n);
  state.counters["error_y_mps2"] = std::sqrt(ey2 / n);
  state.counters["observable"] = observable / n;
  state.counters["final_cost_m2"] = cost / n;  // both minimise the same 0.5 sum r^2 (no robust loss)
  state.counters["s_per_rerun"] = seconds / reruns;
  const auto key = std::make_pair(parallel ? 1 : 0, seeds);
  if (!grid) {
    g_ceres[key] = {reruns / n, wall, error};
  } else if (const auto it = g_ceres.find(key); it != g_ceres.end()) {
    // The targets: >= 5x fewer re-runs and >= 5x less wall time at equal or better error.
    const CeresRun& ceres = it->second;
    state.counters["reruns_ratio_grid_over_ceres"] = (reruns / n) / ceres.reruns;
    state.counters["wall_ratio_grid_over_ceres"] = wall / ceres.seconds;
    std::printf("[xy_bench] %s, %d windows: grid / ceres re-runs %.0f / %.0f = %.1fx, wall %.1f / %.1f s = %.1fx, "
                "error %.2e / %.2e m/s^2\n",
                parallel ? "parallel" : "sequential", seeds, reruns / n, ceres.reruns, (reruns / n) / ceres.reruns,
                wall, ceres.seconds, wall / ceres.seconds, error, ceres.error);
  }
}

void BM_XyCeres(benchmark::State& state) { run(state, false); }
void BM_XyGrid(benchmark::State& state) { run(state, true); }

// Args: parallel (1 = two threads, 0 = sequential), windows (seeds 1..N).
BENCHMARK(BM_XyCeres)->Args({1, 5})->Args({0, 1})->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK(BM_XyGrid)->Args({1, 5})->Args({0, 1})->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace
}  // namespace shipnav::init

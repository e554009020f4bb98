// X/Y refinement: xy_ceres against the paper's grid loop (xy_grid) on the same 30-minute window (the calibration
// zig-zag of a small ship, as in the accuracy tests), with and
// without concurrent EKF re-runs. Counters: ekf_reruns (objective evaluations), error_mps2 (max |x|, |y| error
// against the realised truth), s_per_rerun, final_cost_m2, and on the grid its ratios to xy_ceres of the same run
// (reruns_ratio_grid_over_ceres, wall_ratio_grid_over_ceres, also printed). One iteration each: a refinement
// is seconds, not microseconds.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include "plugins/register_xy.hpp"
#include "tests/init/xy_fixture.hpp"

namespace shipnav::init {
namespace {

testing::XyCase& bench_case() {
  // The reference voyage of the accuracy tests (tests/init/xy_refine_test.cpp), seed 1.
  static testing::XyCase c(testing::xy_voyage_config(1, 0.039, 0.016, testing::Manoeuvre::kCalibration, 1800.0,
                                                     testing::small_ship_hull()));
  return c;
}

/// xy_ceres' figures per Arg, measured in this run, for the grid's ratios (BM_XyCeres is registered first).
struct CeresRun {
  bool done = false;
  double reruns = 0.0, seconds = 0.0, error = 0.0;
};
CeresRun g_ceres[2];

void run(benchmark::State& state, bool grid) {
  testing::XyCase& c = bench_case();
  XyRefineConfig cfg = testing::test_xy_config();
  cfg.parallel = state.range(0) != 0;
  const std::unique_ptr<XyRefiner> r = grid ? plugins::make_xy_grid_refiner(cfg) : plugins::make_xy_ceres_refiner(cfg);
  XyRefinement out;
  double seconds = 0.0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    out = r->refine(c.context);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    benchmark::DoNotOptimize(out);
  }
  const Eigen::Vector3d e = out.accel_bias_mps2 - c.truth();
  state.counters["ekf_reruns"] = out.objective_evaluations;
  state.counters["error_mps2"] = std::max(std::fabs(e.x()), std::fabs(e.y()));
  state.counters["error_x_mps2"] = e.x();
  state.counters["error_y_mps2"] = e.y();
  state.counters["observable"] = out.observable ? 1 : 0;
  state.counters["final_cost_m2"] = out.final_cost;  // both minimise the same 0.5 sum r^2 (no robust loss)
  const double wall = seconds / static_cast<double>(state.iterations());
  state.counters["s_per_rerun"] = wall / out.objective_evaluations;
  const double error = std::max(std::fabs(e.x()), std::fabs(e.y()));
  CeresRun& ceres = g_ceres[state.range(0) != 0 ? 1 : 0];
  if (!grid) {
    ceres = {true, static_cast<double>(out.objective_evaluations), wall, error};
  } else if (ceres.done) {
    // The targets: >= 5x fewer re-runs and >= 5x less wall time at equal or better error.
    state.counters["reruns_ratio_grid_over_ceres"] = out.objective_evaluations / ceres.reruns;
    state.counters["wall_ratio_grid_over_ceres"] = wall / ceres.seconds;
    std::printf("[xy_bench] %s: grid / ceres re-runs %.0f / %.0f = %.1fx, wall %.1f / %.1f s = %.1fx, error %.2e / %.2e "
                "m/s^2\n",
                state.range(0) != 0 ? "parallel" : "sequential", static_cast<double>(out.objective_evaluations),
                ceres.reruns, out.objective_evaluations / ceres.reruns, wall, ceres.seconds, wall / ceres.seconds,
                error, ceres.error);
  }
}

void BM_XyCeres(benchmark::State& state) { run(state, false); }
void BM_XyGrid(benchmark::State& state) { run(state, true); }

// Arg: 1 = parallel (2 threads), 0 = sequential.
BENCHMARK(BM_XyCeres)->Arg(1)->Arg(0)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK(BM_XyGrid)->Arg(1)->Arg(0)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace
}  // namespace shipnav::init

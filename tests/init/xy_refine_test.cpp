// X/Y accelerometer refinement on simulated 30-minute voyages (issue 5): xy_ceres over 10 seeds for the
// paper's simulation pair (0.039, 0.016) and its real-data pair (0.0405, 0.1615), and xy_grid beside it, on the
// calibration zig-zag of a small ship (see below). A
// Monte-Carlo executable (label monte_carlo); the guard and the registry are in xy_guard_test.cpp.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "init/registry.hpp"
#include "plugins/register_xy.hpp"
#include "tests/init/xy_fixture.hpp"

namespace shipnav::init {
namespace {

using testing::Manoeuvre;
using testing::XyCase;

struct Row {
  std::uint64_t seed = 0;
  Eigen::Vector3d err = Eigen::Vector3d::Zero();
  Eigen::Vector3d sigma = Eigen::Vector3d::Zero();
  bool observable = false;
  int evals = 0;
  int iterations = 0;
  double seconds = 0.0;
};

Row run(const XyRefiner& refiner, XyCase& c, std::uint64_t seed, XyRefinement* out = nullptr) {
  const auto t0 = std::chrono::steady_clock::now();
  const XyRefinement r = refiner.refine(c.context);
  Row row;
  row.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  row.seed = seed;
  row.err = r.accel_bias_mps2 - c.truth();
  row.sigma = r.covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
  row.observable = r.observable;
  row.evals = r.objective_evaluations;
  row.iterations = r.iterations;
  if (out != nullptr) *out = r;
  return row;
}

void print_row(const char* method, const char* pair, const Row& r) {
  std::printf("[xy] %-8s %-6s seed %2llu  err x %+.5f y %+.5f z %+.7f  sigma x %.1e y %.1e  obs %d  it %2d  "
              "re-runs %3d  %.1f s\n",
              method, pair, static_cast<unsigned long long>(r.seed), r.err.x(), r.err.y(), r.err.z(), r.sigma.x(),
              r.sigma.y(), r.observable ? 1 : 0, r.iterations, r.evals, r.seconds);
}

// The reference voyage of the accuracy tests: 30 minutes of the calibration zig-zag (+-40 deg every 100 s,
// 7 <-> 3 m/s) by a small ship that heels in turns and trims with speed (testing::small_ship_hull()), the
// paper's IMU noise. What the X/Y accuracy depends on (benchmarks/xy_noise_bench, xy_sensitivity_bench):
//  - x enters the altitude through the longitudinal accelerations (the pitch tilt that absorbs b_x, times
//    a_x) and the running trim; y through the turns (a_c times the roll tilt) and the heel (b_y sin(phi));
//  - against them stand the GNSS height noise (5 cm), the accel velocity random walk and the accel-z
//    Gauss-Markov wander (7.8e-5 m/s^2, tau 300 s) of the paper's IMU.
//  On the gentler zig-zag of a rigid hull (+-40 deg every 150 s, 6 <-> 4 m/s) the RMS error was x 6.0e-3,
//  y 4.8e-3 (5 of 10 seeds within 5e-3), information-limited: the errors matched the reported sigma.
// kTarget is the 5e-3 m/s^2, enforced per seed and per axis.
constexpr double kTarget = 5e-3;

void ceres_over_seeds(double ax, double ay, const char* pair) {
  const std::unique_ptr<XyRefiner> ceres = plugins::make_xy_ceres_refiner(testing::test_xy_config());
  double sx2 = 0.0, sy2 = 0.0;
  int n = 0, within = 0, evals = 0;
  double sum_sigma_x = 0.0, sum_sigma_y = 0.0;
  double seconds = 0.0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    XyCase c(testing::xy_voyage_config(seed, ax, ay, Manoeuvre::kCalibration, 1800.0, testing::small_ship_hull()));
    const Row r = run(*ceres, c, seed);
    print_row("xy_ceres", pair, r);
    EXPECT_TRUE(r.observable) << "seed " << seed;
    EXPECT_LT(std::fabs(r.err.x()), kTarget) << "seed " << seed;
    EXPECT_LT(std::fabs(r.err.y()), kTarget) << "seed " << seed;
    sum_sigma_x += r.sigma.x();
    sum_sigma_y += r.sigma.y();
    sx2 += r.err.x() * r.err.x();
    sy2 += r.err.y() * r.err.y();
    within += std::fabs(r.err.x()) < kTarget && std::fabs(r.err.y()) < kTarget;
    evals += r.evals;
    seconds += r.seconds;
    ++n;
  }
  const double rms_x = std::sqrt(sx2 / n), rms_y = std::sqrt(sy2 / n);
  std::printf("[xy] xy_ceres %s: RMS error x %.5f y %.5f m/s^2, mean sigma x %.5f y %.5f; %d / %d seeds with both "
              "within %.0e; mean %.1f re-runs, %.2f s per refinement\n",
              pair, rms_x, rms_y, sum_sigma_x / n, sum_sigma_y / n, within, n, kTarget,
              static_cast<double>(evals) / n, seconds / n);
  // The reported sigma is honest: the RMS error stays within 2x the mean reported 1-sigma per axis (the
  // residual-variance-scaled covariance treats the time-correlated residuals as independent).
  EXPECT_LT(rms_x, 2.0 * sum_sigma_x / n);
  EXPECT_LT(rms_y, 2.0 * sum_sigma_y / n);
}

TEST(XyRefine, CeresRecoversTheSimulationPairOverTenSeeds) { ceres_over_seeds(0.039, 0.016, "sim"); }

// The real-data pair: the start (TG strategy: y = -0.0025) is 0.164 m/s^2 off, a ~1 deg tilt. Started there
// Ceres ended 0.13-0.16 m/s^2 off on 6 of 10 seeds (gate rejections in the re-runs made the objective rugged);
// the coarse stage (init.xy.coarse_points) and the open re-run gates (init.xy.rerun_open_gates) fix both.
TEST(XyRefine, CeresRecoversTheRealDataPairOverTenSeeds) { ceres_over_seeds(0.0405, 0.1615, "real"); }

// xy_grid beside xy_ceres on the same window: seed 1 of the simulation pair (the grid's ~900 re-runs take about a
// minute with two threads; bench_xy_bench compares both on five windows). The real-data pair runs with
// --gtest_also_run_disabled_tests (XyRefine.DISABLED_GridBesideCeresRealPair).
void grid_beside_ceres(int first_pair, int last_pair) {
  // The paper's loop on the same objective. Reported beside Ceres with its loop table.
  const XyRefineConfig cfg = testing::test_xy_config();
  const std::unique_ptr<XyRefiner> grid = plugins::make_xy_grid_refiner(cfg);
  const std::unique_ptr<XyRefiner> ceres = plugins::make_xy_ceres_refiner(cfg);
  const double pairs[2][2] = {{0.039, 0.016}, {0.0405, 0.1615}};
  for (int p = first_pair; p <= last_pair; ++p) {
    const std::uint64_t seed = 1;
    XyCase c(testing::xy_voyage_config(seed, pairs[p][0], pairs[p][1], Manoeuvre::kCalibration, 1800.0,
                                       testing::small_ship_hull()));
    XyRefinement rg, rc;
    const Row g = run(*grid, c, seed, &rg);
    const Row k = run(*ceres, c, seed, &rc);
    print_row("xy_grid", p == 0 ? "sim" : "real", g);
    print_row("xy_ceres", p == 0 ? "sim" : "real", k);
    std::printf("[xy] grid loop table (%s): %s\n", p == 0 ? "sim" : "real", rg.termination.c_str());
    for (const XyRefinement::PathPoint& s : rg.path) {
      std::printf("[xy]   loop %2d  %c: x %+.5f y %+.5f  cost %.6g\n", s.loop, s.axis, s.accel_bias_mps2.x(),
                  s.accel_bias_mps2.y(), s.cost);
    }
    EXPECT_TRUE(g.observable);
    EXPECT_LT(std::fabs(g.err.x()), kTarget);
    EXPECT_LT(std::fabs(g.err.y()), kTarget);
    // Both minimise the same cost: the grid (0.01 steps + golden refinement to 1e-4) ends at a cost no lower
    // than Ceres' by more than the refinement resolution allows, and Ceres needs far fewer re-runs.
    EXPECT_LE(rc.final_cost, rg.final_cost * (1.0 + 1e-3));
    EXPECT_LT(5 * k.evals, g.evals);
    ASSERT_GE(rg.path.size(), 2u);
    EXPECT_EQ(rg.path[1].axis, 'x');  // X first (Q14)
  }
}

TEST(XyRefine, GridBesideCeresOnTheSameWindow) { grid_beside_ceres(0, 0); }
TEST(XyRefine, DISABLED_GridBesideCeresRealPair) { grid_beside_ceres(1, 1); }

}  // namespace
}  // namespace shipnav::init

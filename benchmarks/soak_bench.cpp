// Soak (issue 9): a simulated 24-hour voyage replayed through the engine's filter (filters::Navigator, as
// `shipnav run` drives it) as fast as possible, streaming.
//   bench_soak_bench --benchmark_counters_tabular=true
//
// Streaming: nav/simulator.hpp has no streaming mode (simulate_voyage returns whole vectors), so the voyage is
// simulated in 1-hour chunks, each started where the previous one ended (time, position, heading, speed) and
// freed before the next: memory holds one hour of samples, never 24. IMU 50 Hz (rate), GNSS RTK 1 Hz,
// gyrocompass 10 Hz. Continuity across chunks: calm sea (simulation.sea_state.components = 0; waves would restart with new
// phases at every boundary, an attitude jump the truth never made), legs at a constant 6 m/s that end
// straight, so position, velocity and attitude are continuous; the IMU noise processes restart from a new seed
// per chunk (a random-walk bias restarting from 0 is within the filter's bias model). The first chunk departs
// from rest and aligns as a run does.
//
// Counters:
//   rss_1h_mib / rss_24h_mib   peak resident set (getrusage ru_maxrss) after the first hour and at the end
//   rss_now_1h_mib / rss_now_24h_mib  current resident set (/proc/self/statm) at those two instants
//   min_eig                    smallest eigenvalue of P over the voyage (checked every 1 s of data)
//   min_eig_rel                smallest lambda_min / lambda_max seen
//   max_asym                   largest |P - P^T| element (checked at every 10 Hz output), and max_asym_rel
//                              the same over max |P|
//   chol_failures              LLT failures of P (not positive definite) among the checks
//   realtime_factor            data time / wall time of the whole soak (simulation included)
//   filter_realtime_factor     data time / wall time spent in Navigator::push (the engine's share)
//   max_hour_end_err_m         largest horizontal error against the truth at the end of each hour
#include <benchmark/benchmark.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <vector>

#include <sys/resource.h>
#include <unistd.h>

#include "app/run.hpp"
#include "filters/error_state.hpp"
#include "filters/navigator.hpp"
#include "filters/truth_compare.hpp"
#include "io/config.hpp"
#include "nav/rotation.hpp"
#include "nav/simulator.hpp"

namespace {

using namespace shipnav;
using Clock = std::chrono::steady_clock;

double peak_rss_mib() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return static_cast<double>(ru.ru_maxrss) / 1024.0;  // Linux: KiB
}

double rss_now_mib() {
  std::ifstream in("/proc/self/statm");
  long total = 0, resident = 0;
  in >> total >> resident;
  return static_cast<double>(resident) * static_cast<double>(::sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

struct CovarianceHealth {
  double min_eig = std::numeric_limits<double>::infinity();
  double min_eig_rel = std::numeric_limits<double>::infinity();
  double max_asym = 0.0;
  double max_asym_rel = 0.0;
  std::uint64_t checks = 0, eig_checks = 0, chol_failures = 0;
};

void BM_Soak(benchmark::State& state) {
  const int hours = static_cast<int>(state.range(0));
  const io::Config cfg = io::load_config_string(
      "", "soak", {"imu.rate_hz=50", "gnss.rate_hz=1", "gyrocompass.rate_hz=10", "simulation.sea_state.components=0"});
  const filters::NavigatorOptions nav_opt = app::navigator_options(cfg);

  for (auto _ : state) {
    CovarianceHealth h;
    std::uint64_t observed = 0;
    const auto observer = [&](const filters::NavFilter& f) {
      ++observed;
      const Eigen::MatrixXd P = f.covariance_copy();
      const double asym = (P - P.transpose()).cwiseAbs().maxCoeff();
      const double scale = P.cwiseAbs().maxCoeff();
      h.max_asym = std::max(h.max_asym, asym);
      if (scale > 0) h.max_asym_rel = std::max(h.max_asym_rel, asym / scale);
      ++h.checks;
      if (observed % 10 != 0) return;  // eigenvalues once per second of data (output at 10 Hz)
      ++h.eig_checks;
      const Eigen::MatrixXd S = 0.5 * (P + P.transpose());
      const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(S, Eigen::EigenvaluesOnly);
      const double lo = es.eigenvalues().minCoeff(), hi = es.eigenvalues().maxCoeff();
      h.min_eig = std::min(h.min_eig, lo);
      if (hi > 0) h.min_eig_rel = std::min(h.min_eig_rel, lo / hi);
      if (Eigen::LLT<Eigen::MatrixXd>(S).info() != Eigen::Success) ++h.chol_failures;
    };
    std::uint64_t solutions = 0;
    filters::Navigator nav(cfg.filter.ekf, nav_opt, [&](const filters::NavSolution&) { ++solutions; }, observer);

    double push_s = 0.0, rss_1h = 0.0, rss_now_1h = 0.0, max_hour_err_m = 0.0;
    const auto wall0 = Clock::now();
    SimulatorConfig sc = cfg.simulation;
    TimeNs last_imu = std::numeric_limits<TimeNs>::min(), last_gnss = last_imu, last_hdg = last_imu;
    std::uint64_t imu_n = 0;
    for (int hr = 0; hr < hours; ++hr) {
      sc.seed = 1000 + static_cast<std::uint64_t>(hr);
      sc.duration_s = 3600.0;
      // A constant 6 m/s with turns, ending straight: the next chunk starts in the same motion.
      sc.voyage.legs = {{300, 6.0, 0.0}, {600, 6.0, 1.5708}, {600, 6.0, 0.0},
                        {600, 6.0, -0.7854}, {600, 6.0, 0.0}, {600, 6.0, -0.7854}, {300, 6.0, 0.0}};
      SimulatedVoyage v = simulate_voyage(sc);
      // Merge by time, IMU first at equal times (as the run's merge); skip what the previous chunk delivered.
      std::size_t i = 0, g = 0, k = 0;
      const auto t0 = Clock::now();
      while (i < v.imu.size() || g < v.gnss.size() || k < v.heading.size()) {
        const TimeNs ti = i < v.imu.size() ? v.imu[i].t_ns : std::numeric_limits<TimeNs>::max();
        const TimeNs tg = g < v.gnss.size() ? v.gnss[g].t_ns : std::numeric_limits<TimeNs>::max();
        const TimeNs tk = k < v.heading.size() ? v.heading[k].t_ns : std::numeric_limits<TimeNs>::max();
        if (ti <= tg && ti <= tk) {
          if (ti > last_imu) {
            nav.push(v.imu[i]);
            last_imu = ti;
            ++imu_n;
          }
          ++i;
        } else if (tg <= tk) {
          if (tg > last_gnss) {
            nav.push(v.gnss[g]);
            last_gnss = tg;
          }
          ++g;
        } else {
          if (tk > last_hdg) {
            nav.push(v.heading[k]);
            last_hdg = tk;
          }
          ++k;
        }
      }
      push_s += std::chrono::duration<double>(Clock::now() - t0).count();
      // Hour end: error against the truth, then the next chunk starts from the truth's end state.
      const TrajectoryPoint& end = v.truth.back();
      const filters::NavSolution s = nav.solution();
      if (nav.initialized()) {
        if (const auto tp = filters::truth_at(v.truth, s.t_ns)) {
          const Eigen::Vector3d e = filters::position_difference_ned(tp->pos, s.state.kin.pos);
          max_hour_err_m = std::max(max_hour_err_m, e.head<2>().norm());
        }
      }
      sc.start_time_ns = end.t_ns;
      sc.voyage.start = end.pos;
      sc.voyage.start_heading_rad = rot::quat_to_euler(end.q_nb).yaw_rad;
      sc.voyage.start_speed_mps = end.v_n.head<2>().norm();
      if (hr == 0) {
        v = SimulatedVoyage{};  // freed before measuring, as every later chunk is freed before the next
        rss_1h = peak_rss_mib();
        rss_now_1h = rss_now_mib();
      }
    }
    nav.finish();
    const double wall_s = std::chrono::duration<double>(Clock::now() - wall0).count();
    const double data_s = hours * 3600.0;
    state.counters["hours"] = hours;
    state.counters["imu_samples"] = static_cast<double>(imu_n);
    state.counters["solutions"] = static_cast<double>(solutions);
    state.counters["rss_1h_mib"] = rss_1h;
    state.counters["rss_24h_mib"] = peak_rss_mib();
    state.counters["rss_now_1h_mib"] = rss_now_1h;
    state.counters["rss_now_24h_mib"] = rss_now_mib();
    state.counters["min_eig"] = h.min_eig;
    state.counters["min_eig_rel"] = h.min_eig_rel;
    state.counters["max_asym"] = h.max_asym;
    state.counters["max_asym_rel"] = h.max_asym_rel;
    state.counters["cov_checks"] = static_cast<double>(h.checks);
    state.counters["eig_checks"] = static_cast<double>(h.eig_checks);
    state.counters["chol_failures"] = static_cast<double>(h.chol_failures);
    state.counters["wall_s"] = wall_s;
    state.counters["realtime_factor"] = data_s / wall_s;
    state.counters["filter_realtime_factor"] = data_s / push_s;
    state.counters["max_hour_end_err_m"] = max_hour_err_m;
    std::printf("[reliability] soak/24h: injected=%d h simulated voyage (50 Hz IMU, 1 Hz RTK, 10 Hz HDT, 1 h chunks); "
                "engine=%llu IMU samples, %llu solutions, initialised %d; figure=peak RSS %.1f MiB at 1 h, %.1f MiB at "
                "%d h (current %.1f / %.1f MiB); P min eigenvalue %.3g (min lambda_min/lambda_max %.3g), max |P-P^T| "
                "%.3g (rel %.3g), %llu Cholesky failures in %llu checks; wall %.1f s = %.0fx real time (filter alone "
                "%.0fx); max horizontal error at hour ends %.3f m\n",
                hours, static_cast<unsigned long long>(imu_n), static_cast<unsigned long long>(solutions),
                nav.initialized() ? 1 : 0, rss_1h, peak_rss_mib(), hours, rss_now_1h, rss_now_mib(), h.min_eig,
                h.min_eig_rel, h.max_asym, h.max_asym_rel, static_cast<unsigned long long>(h.chol_failures),
                static_cast<unsigned long long>(h.eig_checks), wall_s, data_s / wall_s, data_s / push_s,
                max_hour_err_m);
  }
}

BENCHMARK(BM_Soak)->Arg(24)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace

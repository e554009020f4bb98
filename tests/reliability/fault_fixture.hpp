#pragma once
// Shared set-up of the fault-injection scenarios of issue 9 (tests/reliability): run the navigator over a
// simulated voyage (with faults injected into its sample streams), score every emitted solution against the
// simulated truth, and print the figures in the one-line form the README table is collected from:
//   [reliability] <scenario id>: injected=<what>; engine=<mode / flags>; figure=<numbers with units>
// Builds on tests/filters/voyage_fixture.hpp (the paper's IMU, RTK GNSS, gyrocompass) rather than repeating it.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "filters/navigator.hpp"
#include "filters/replay.hpp"
#include "filters/truth_compare.hpp"
#include "nav/earth.hpp"
#include "nav/rotation.hpp"
#include "tests/filters/voyage_fixture.hpp"

namespace shipnav::reliability {

using filters::EkfConfig;
using filters::FilterMode;
using filters::NavSolution;
using filters::testing::kD;
using filters::testing::ekf_config_for;
using filters::testing::voyage_config;
namespace alert = filters::alert;

/// printf-style formatting into a std::string (the figures of a report line).
inline std::string strf(const char* fmt, ...) {
  char buf[1024];  // longer lines are truncated (vsnprintf), never overflowed
  va_list ap;
  va_start(ap, fmt);
  std::vsnprintf(buf, sizeof buf, fmt, ap);
  va_end(ap);
  return buf;
}

/// The collected line; one per measured figure.
inline void report(const std::string& id, const std::string& injected, const std::string& engine,
                   const std::string& figure) {
  std::printf("[reliability] %s: injected=%s; engine=%s; figure=%s\n", id.c_str(), injected.c_str(), engine.c_str(),
              figure.c_str());
  std::fflush(stdout);
}

/// "mode=heading_coasting alerts=gnss_missing,..." of one solution.
inline std::string describe(const NavSolution& s) {
  const std::string a = filters::alerts_to_string(s.alerts);
  return strf("mode=%s alerts=%s", filters::to_string(s.mode), a.empty() ? "none" : a.c_str());
}

/// One emitted solution scored against the truth (interpolated at the solution time, so solutions off the
/// 10 Hz truth grid, e.g. after a clock step, are scored too).
struct Epoch {
  double t_s = 0.0;          ///< since the start of the voyage (solution time stamp)
  Eigen::Vector3d err_ned_m = Eigen::Vector3d::Zero();   ///< estimate - truth
  Eigen::Vector3d err_v_ned_mps = Eigen::Vector3d::Zero();
  double err_yaw_rad = 0.0;  ///< wrapped to (-pi, pi]
  NavSolution sol;
  double h_err_m() const { return err_ned_m.head<2>().norm(); }
  double h_sigma_m() const { return sol.sigma_pos_ned_m.head<2>().norm(); }
  /// Each horizontal axis within 3 reported sigma (the per-axis form of the 3-sigma criterion).
  bool inside_3sigma_h() const {
    return std::fabs(err_ned_m.x()) <= 3.0 * sol.sigma_pos_ned_m.x() &&
           std::fabs(err_ned_m.y()) <= 3.0 * sol.sigma_pos_ned_m.y();
  }
};

struct VoyageRun {
  std::vector<Epoch> epochs;
  NavSolution final_solution;
  /// The first epoch at or after t_s (the last one if none).
  const Epoch& at(double t_s) const {
    for (const Epoch& e : epochs) {
      if (e.t_s >= t_s - 1e-6) return e;
    }
    return epochs.back();
  }
  double max_h_err(double t0_s, double t1_s) const {
    double m = 0.0;
    for (const Epoch& e : epochs) {
      if (e.t_s >= t0_s && e.t_s <= t1_s) m = std::max(m, e.h_err_m());
    }
    return m;
  }
  /// Every emitted solution had a finite covariance and finite sigmas (no NaN / Inf propagation).
  bool all_finite() const {
    for (const Epoch& e : epochs) {
      if (!e.sol.sigma_pos_ned_m.allFinite() || !e.sol.sigma_vel_ned_mps.allFinite() ||
          !e.sol.sigma_att_ned_rad.allFinite() || !e.err_ned_m.allFinite()) {
        return false;
      }
    }
    return !epochs.empty();
  }
};

class Scorer {
 public:
  explicit Scorer(const SimulatedVoyage& v) : v_(v), t0_(v.truth.front().t_ns) {}
  void add(const NavSolution& s, VoyageRun& r) const {
    const std::optional<TrajectoryPoint> tp = filters::truth_at(v_.truth, s.t_ns);
    if (!tp) return;
    const Eigen::Matrix<double, 9, 1> e = filters::solution_error(s, *tp);
    Epoch ep;
    ep.t_s = to_seconds(s.t_ns - t0_);
    ep.err_ned_m = e.head<3>();
    ep.err_v_ned_mps = e.segment<3>(3);
    ep.err_yaw_rad = rot::wrap_pi(e(8));
    ep.sol = s;
    r.epochs.push_back(std::move(ep));
  }

 private:
  const SimulatedVoyage& v_;
  TimeNs t0_;
};

/// Runs alignment from the data and the filter over the voyage's streams (merged by time stamp, as a recorded
/// replay does) and scores the solutions emitted every output_interval_s.
inline VoyageRun run_voyage(const SimulatedVoyage& v, const EkfConfig& cfg, double output_interval_s = 0.1) {
  const Scorer scorer(v);
  VoyageRun r;
  filters::ReplayOptions opt;
  opt.output_interval_s = output_interval_s;
  opt.collect_solutions = false;
  const filters::ReplayResult res =
      filters::run_replay(cfg, filters::ReplayInputs{v.imu, v.gnss, v.heading, v.speed_log}, opt,
                          [&](const NavSolution& s) { scorer.add(s, r); });
  r.final_solution = res.final_solution;
  return r;
}

inline double rel_s(const SimulatedVoyage& v, TimeNs t) { return to_seconds(t - v.truth.front().t_ns); }

/// Moves a fix by an NED offset [m] (and its velocity by v_off_n_mps).
inline void displace(GnssFix& f, const Eigen::Vector3d& off_ned_m,
                     const Eigen::Vector3d& v_off_n_mps = Eigen::Vector3d::Zero()) {
  const Geodetic p = wgs84::ned_to_geodetic(off_ned_m, Geodetic{f.lat_rad, f.lon_rad, f.h_m});
  f.lat_rad = p.lat_rad;
  f.lon_rad = p.lon_rad;
  f.h_m = p.h_m;
  f.v_n_mps += v_off_n_mps;
}

/// The 600 s voyage of tests/filters/ekf_fault_test (paper IMU at 50 Hz, RTK at 5 Hz, 10 Hz gyrocompass,
/// seed 5): departure, two starboard turns, a speed change and a port turn. Faults start at kFaultS, after
/// 400 s of converged GNSS-aided navigation.
inline const SimulatedVoyage& base_voyage() {
  static const SimulatedVoyage v = simulate_voyage(voyage_config(600.0, 50.0, 5));
  return v;
}
inline constexpr double kFaultS = 400.0;

/// Counters that must stay bounded whatever the fault: the measurement queue never overflowed, P never had to
/// be repaired, no update was skipped for numerical reasons.
inline std::string bounded_counters(const NavSolution& s) {
  const filters::FilterCounters& c = s.health.counters;
  return strf("pending_overflow=%llu covariance_repairs=%llu numerical_rejections=%llu",
              static_cast<unsigned long long>(c.pending_overflow),
              static_cast<unsigned long long>(c.covariance_repairs),
              static_cast<unsigned long long>(c.numerical_rejections));
}

}  // namespace shipnav::reliability

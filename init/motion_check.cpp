#include "init/motion_check.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "nav/rotation.hpp"
#include "nav/signal.hpp"

namespace shipnav::init {

namespace {

std::string num(double v) {
  std::ostringstream o;
  o.precision(4);
  o << v;
  return o.str();
}

double std_of(const std::vector<double>& v) {
  if (v.size() < 2) return 0.0;
  double m = 0.0;
  for (const double x : v) m += x;
  m /= static_cast<double>(v.size());
  double s = 0.0;
  for (const double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

}  // namespace

MotionReport assess_motion(const TgSampledResult& tg, const DifferenceSeries& d, const MotionThresholds& th) {
  MotionReport r;
  const std::size_t n = tg.traj.size();
  if (n >= 2) {
    r.duration_s = to_seconds(tg.t_ns.back() - tg.t_ns.front());
    double rate2 = 0.0;
    std::vector<double> heading;
    heading.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
      const TrajectoryPoint& p = tg.traj[i];
      if (i > 0) {
        // Trapezoid of the horizontal speed over the grid step.
        const double v0 = tg.traj[i - 1].v_n.head<2>().norm();
        const double v1 = p.v_n.head<2>().norm();
        r.track_length_m += 0.5 * (v0 + v1) * to_seconds(tg.t_ns[i] - tg.t_ns[i - 1]);
      }
      rate2 += p.omega_nb_b.squaredNorm();
      heading.push_back(rot::quat_to_euler(p.q_nb).yaw_rad);
    }
    r.rate_rms_radps = std::sqrt(rate2 / static_cast<double>(n));
    r.mean_speed_mps = r.duration_s > 0.0 ? r.track_length_m / r.duration_s : 0.0;
    heading = dsp::unwrap(heading);
    const auto [lo, hi] = std::minmax_element(heading.begin(), heading.end());
    r.heading_change_rad = *hi - *lo;
  }
  for (std::size_t a = 0; a < kAxes; ++a) {
    AxisMotion& m = r.axes[a];
    m.motion_rms = std_of(d.tg[a]);
    m.noise_rms = std_of(d.diff[a]);
    const double vm = m.motion_rms * m.motion_rms;
    const double vn = m.noise_rms * m.noise_rms;
    m.motion_fraction = vm + vn > 0.0 ? vm / (vm + vn) : 0.0;
  }
  if (r.mean_speed_mps < th.min_mean_speed_mps) {
    r.failures.push_back("mean speed " + num(r.mean_speed_mps) + " m/s is below init.motion.min_mean_speed_mps = " +
                         num(th.min_mean_speed_mps) + " m/s");
  }
  if (r.track_length_m < th.min_track_length_m) {
    r.failures.push_back("track length " + num(r.track_length_m) + " m is below init.motion.min_track_length_m = " +
                         num(th.min_track_length_m) + " m");
  }
  if (th.min_rate_rms_radps > 0.0 && r.rate_rms_radps < th.min_rate_rms_radps) {
    r.failures.push_back("body-rate RMS " + num(r.rate_rms_radps * rot::kRadToDeg) +
                         " deg/s is below init.motion.min_rate_rms_dps = " +
                         num(th.min_rate_rms_radps * rot::kRadToDeg) + " deg/s");
  }
  r.passed = r.failures.empty();
  return r;
}

void enforce_motion(const MotionReport& report, const MotionThresholds& th, std::vector<std::string>& warnings) {
  if (report.passed || th.policy == MotionCheckPolicy::kOff) return;
  std::string all;
  for (const auto& f : report.failures) all += (all.empty() ? "" : "; ") + f;
  if (th.policy == MotionCheckPolicy::kError) {
    throw std::invalid_argument("init.motion: the ship did not move enough for the TG method: " + all +
                                " (a moored ship: init.strategy static; or init.motion.policy warn)");
  }
  warnings.push_back("the ship did not move enough for the TG method: " + all);
}

}  // namespace shipnav::init

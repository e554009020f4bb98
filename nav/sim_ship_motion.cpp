#include "nav/sim_ship_motion.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "nav/earth.hpp"
#include "nav/sim_random.hpp"
#include "nav/simulator.hpp"

namespace shipnav::sim {

SmoothStep SmoothStep::make(double t0_s, double delta, double max_rate, double ramp_s) {
  SmoothStep s;
  s.t0_s = t0_s;
  s.delta = delta;
  s.ramp_s = ramp_s;
  const double mag = std::abs(delta);
  if (mag >= max_rate * ramp_s) {
    // Two raised-cosine ramps change the value by peak * ramp_s together; the plateau does the rest.
    s.peak_rate = max_rate;
    s.plateau_s = mag / max_rate - ramp_s;
  } else {
    s.peak_rate = mag / ramp_s;
    s.plateau_s = 0.0;
  }
  return s;
}

SmoothStep::Value SmoothStep::eval(double t_s) const {
  Value out;
  const double u = t_s - t0_s;
  if (delta == 0.0 || u <= 0.0) return out;
  const double total = 2.0 * ramp_s + plateau_s;
  const double sign = delta > 0.0 ? 1.0 : -1.0;
  if (u >= total) {
    out.value = delta;
    return out;
  }
  const double k = M_PI / ramp_s;
  const double mag = std::abs(delta);
  if (u < ramp_s) {
    // rate = p (1 - cos(pi u / T)) / 2, value = p/2 (u - T/pi sin(pi u / T))
    out.rate = 0.5 * peak_rate * (1.0 - std::cos(k * u));
    out.rate_dot = 0.5 * peak_rate * k * std::sin(k * u);
    out.value = 0.5 * peak_rate * (u - std::sin(k * u) / k);
  } else if (u < ramp_s + plateau_s) {
    out.rate = peak_rate;
    out.value = 0.5 * peak_rate * ramp_s + peak_rate * (u - ramp_s);
  } else {
    const double w = total - u;  // mirror image of the ramp-up
    out.rate = 0.5 * peak_rate * (1.0 - std::cos(k * w));
    out.rate_dot = -0.5 * peak_rate * k * std::sin(k * w);
    out.value = mag - 0.5 * peak_rate * (w - std::sin(k * w) / k);
  }
  out.value *= sign;
  out.rate *= sign;
  out.rate_dot *= sign;
  return out;
}

SeaMotion draw_sea_motion(const SeaState& sea, std::uint64_t seed) {
  Rng rng(seed, Stream::kSeaState);
  SeaMotion m;
  const int n = sea.components;
  auto draw_axis = [&](double amplitude, std::vector<WaveComponent>& out) {
    out.clear();
    for (int i = 0; i < n; ++i) {
      const double period = rng.uniform(sea.period_min_s, sea.period_max_s);
      const double phase = rng.uniform(0.0, 2.0 * M_PI);
      out.push_back({amplitude / n, 2.0 * M_PI / period, phase});
    }
  };
  draw_axis(sea.roll_amplitude_rad, m.roll);
  draw_axis(sea.pitch_amplitude_rad, m.pitch);
  draw_axis(sea.yaw_amplitude_rad, m.yaw);
  draw_axis(sea.heave_amplitude_m, m.heave);
  return m;
}

namespace {

struct WaveValue {
  double x = 0.0, x_dot = 0.0, x_ddot = 0.0;
};

WaveValue eval_waves(const std::vector<WaveComponent>& comps, double t_s) {
  WaveValue v;
  for (const WaveComponent& c : comps) {
    const double arg = c.omega_radps * t_s + c.phase_rad;
    const double s = std::sin(arg);
    const double co = std::cos(arg);
    v.x += c.amplitude * s;
    v.x_dot += c.amplitude * c.omega_radps * co;
    v.x_ddot -= c.amplitude * c.omega_radps * c.omega_radps * s;
  }
  return v;
}

double eval_waves_rate(const std::vector<WaveComponent>& comps, double t_s) {
  double r = 0.0;
  for (const WaveComponent& c : comps) r += c.amplitude * c.omega_radps * std::cos(c.omega_radps * t_s + c.phase_rad);
  return r;
}

double eval_waves_value(const std::vector<WaveComponent>& comps, double t_s) {
  double r = 0.0;
  for (const WaveComponent& c : comps) r += c.amplitude * std::sin(c.omega_radps * t_s + c.phase_rad);
  return r;
}

SmoothStep::Value sum_steps(const std::vector<SmoothStep>& steps, double t_s) {
  SmoothStep::Value total;
  for (const SmoothStep& s : steps) {
    const SmoothStep::Value v = s.eval(t_s);
    total.value += v.value;
    total.rate += v.rate;
    total.rate_dot += v.rate_dot;
  }
  return total;
}

}  // namespace

void voyage_steps(const VoyageProfile& voyage, std::vector<SmoothStep>& speed_steps,
                  std::vector<SmoothStep>& course_steps) {
  speed_steps.clear();
  course_steps.clear();
  double t = 0.0;
  double speed = voyage.start_speed_mps;
  for (const VoyageLeg& leg : voyage.legs) {
    const double dv = leg.speed_mps - speed;
    if (dv != 0.0) speed_steps.push_back(SmoothStep::make(t, dv, voyage.max_accel_mps2, voyage.accel_ramp_s));
    if (leg.heading_change_rad != 0.0) {
      course_steps.push_back(
          SmoothStep::make(t, leg.heading_change_rad, voyage.max_turn_rate_radps, voyage.turn_ramp_s));
    }
    speed = leg.speed_mps;
    t += leg.duration_s;
  }
}

ShipMotion::ShipMotion(const VoyageProfile& voyage, SeaMotion sea) : ShipMotion(voyage, std::move(sea), HullResponse{}) {}

ShipMotion::ShipMotion(const VoyageProfile& voyage, SeaMotion sea, const HullResponse& hull)
    : start_speed_(voyage.start_speed_mps),
      start_course_(voyage.start_heading_rad),
      sea_(std::move(sea)),
      turn_heel_factor_(hull.turn_heel_factor),
      speed_trim_(hull.speed_trim_rad_per_mps2) {
  voyage_steps(voyage, speed_steps_, course_steps_);
  for (const auto* steps : {&speed_steps_, &course_steps_}) {
    for (const SmoothStep& s : *steps) {
      if (s.delta == 0.0) continue;
      breakpoints_.push_back(s.t0_s);
      breakpoints_.push_back(s.t0_s + s.ramp_s);
      if (s.plateau_s > 0.0) breakpoints_.push_back(s.t0_s + s.ramp_s + s.plateau_s);
      breakpoints_.push_back(s.t0_s + s.duration_s());
    }
  }
  std::sort(breakpoints_.begin(), breakpoints_.end());
  breakpoints_.erase(std::unique(breakpoints_.begin(), breakpoints_.end()), breakpoints_.end());
}

SmoothStep::Value ShipMotion::speed(double t_s) const {
  SmoothStep::Value v = sum_steps(speed_steps_, t_s);
  v.value += start_speed_;
  return v;
}

SmoothStep::Value ShipMotion::course(double t_s) const {
  SmoothStep::Value v = sum_steps(course_steps_, t_s);
  v.value += start_course_;
  return v;
}

ShipMotion::HullAngles ShipMotion::hull_angles(const SmoothStep::Value& s, const SmoothStep::Value& c) const {
  // HullResponse: phi = -k_heel s chi' / g (outward heel), theta = k_trim s^2; the rates by the chain rule
  // (s and chi are C2, so the added angles are C1 and the body rates continuous).
  HullAngles h;
  constexpr double kStandardGravity_mps2 = 9.80665;  // the balance is a small-angle approximation anyway
  const double k = turn_heel_factor_ / kStandardGravity_mps2;
  h.roll_rad = -k * s.value * c.rate;
  h.roll_rate_radps = -k * (s.rate * c.rate + s.value * c.rate_dot);
  h.pitch_rad = speed_trim_ * s.value * s.value;
  h.pitch_rate_radps = 2.0 * speed_trim_ * s.value * s.rate;
  return h;
}

Eigen::Vector3d ShipMotion::velocity_n(double t_s) const {
  const double s = speed(t_s).value;
  const double c = course(t_s).value;
  return {s * std::cos(c), s * std::sin(c), -eval_waves_rate(sea_.heave, t_s)};
}

rot::Euler ShipMotion::euler(double t_s) const {
  rot::Euler e;
  const SmoothStep::Value c = course(t_s);
  const HullAngles h = hull_angles(speed(t_s), c);
  e.roll_rad = eval_waves_value(sea_.roll, t_s) + h.roll_rad;
  e.pitch_rad = eval_waves_value(sea_.pitch, t_s) + h.pitch_rad;
  e.yaw_rad = c.value + eval_waves_value(sea_.yaw, t_s);
  return e;
}

MotionState ShipMotion::at(double t_s) const {
  MotionState m;
  const SmoothStep::Value s = speed(t_s);
  const SmoothStep::Value c = course(t_s);
  const WaveValue roll = eval_waves(sea_.roll, t_s);
  const WaveValue pitch = eval_waves(sea_.pitch, t_s);
  const WaveValue yaw = eval_waves(sea_.yaw, t_s);
  const WaveValue heave = eval_waves(sea_.heave, t_s);
  m.speed_mps = s.value;
  m.course_rad = c.value;
  const double cc = std::cos(c.value);
  const double sc = std::sin(c.value);
  // v_n = [s cos(chi), s sin(chi), -heave_dot]
  m.v_n = {s.value * cc, s.value * sc, -heave.x_dot};
  // a_n = d(v_n)/dt: [s' cos(chi) - s chi' sin(chi), s' sin(chi) + s chi' cos(chi), -heave_ddot]
  m.a_n = {s.rate * cc - s.value * c.rate * sc, s.rate * sc + s.value * c.rate * cc, -heave.x_ddot};
  const HullAngles h = hull_angles(s, c);
  m.euler.roll_rad = roll.x + h.roll_rad;
  m.euler.pitch_rad = pitch.x + h.pitch_rad;
  m.euler.yaw_rad = c.value + yaw.x;
  m.euler_rates_radps = {roll.x_dot + h.roll_rate_radps, pitch.x_dot + h.pitch_rate_radps, c.rate + yaw.x_dot};
  m.q_nb = rot::euler_to_quat(m.euler);
  m.omega_nb_b = rot::euler_rates_to_body_rate(m.euler, m.euler_rates_radps);
  return m;
}

PositionIntegrator::PositionIntegrator(const ShipMotion& motion, const Geodetic& start, double t0_s)
    : motion_(&motion), t0_(t0_s), t1_(t0_s) {
  y0_ = y1_ = Eigen::Vector3d(start.lat_rad, start.lon_rad, start.h_m);
  dy0_ = dy1_ = rate(t0_s, y0_);
}

Eigen::Vector3d PositionIntegrator::rate(double t_s, const Eigen::Vector3d& y) const {
  return wgs84::geodetic_rate(to_geodetic(y), motion_->velocity_n(t_s));
}

void PositionIntegrator::step_to(double t1_s) {
  const double h = t1_s - t1_;
  const Eigen::Vector3d& k1 = dy1_;
  // Classical RK4 (Runge-Kutta 4th order); the derivative at the new point is kept for the Hermite
  // interpolant and reused as k1 of the next step.
  const Eigen::Vector3d k2 = rate(t1_ + 0.5 * h, y1_ + 0.5 * h * k1);
  const Eigen::Vector3d k3 = rate(t1_ + 0.5 * h, y1_ + 0.5 * h * k2);
  const Eigen::Vector3d k4 = rate(t1_s, y1_ + h * k3);
  // Compensated (Kahan) accumulation: the per-step increments (~1e-8 rad in latitude at 100 Hz) are 1e8
  // times smaller than the position, so plain addition would lose ~0.5 ulp (0.35 nm) per step, and a
  // 30-min run at 100 Hz would accumulate micrometres of rounding drift. y1_ + carry_ is the position.
  const Eigen::Vector3d incr = (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4) + carry_;
  const Eigen::Vector3d y_new = y1_ + incr;
  carry_ = (y1_ - y_new) + incr;
  t0_ = t1_;
  y0_ = y1_;
  dy0_ = dy1_;
  t1_ = t1_s;
  y1_ = y_new;
  dy1_ = rate(t1_s, y1_);
}

Geodetic PositionIntegrator::at(double t_s) const {
  const double h = t1_ - t0_;
  if (h <= 0.0) return to_geodetic(y1_);
  const double s = (t_s - t0_) / h;
  const double s2 = s * s;
  const double s3 = s2 * s;
  // Cubic Hermite basis
  const double h00 = 2.0 * s3 - 3.0 * s2 + 1.0;
  const double h10 = s3 - 2.0 * s2 + s;
  const double h01 = -2.0 * s3 + 3.0 * s2;
  const double h11 = s3 - s2;
  return to_geodetic(h00 * y0_ + (h10 * h) * dy0_ + h01 * y1_ + (h11 * h) * dy1_);
}

}  // namespace shipnav::sim

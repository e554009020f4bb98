#pragma once
/// @file
/// @brief Truth kinematics of the simulated ship: smooth (jerk-limited) speed and course profiles from the
/// voyage legs, sea-state roll / pitch / yaw / heave as sums of sinusoids, all with analytic derivatives, and
/// the geodetic position integrated from them with RK4. Used by simulator.cpp; public so tests can probe it.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "nav/nav_state.hpp"
#include "nav/rotation.hpp"

namespace shipnav {
struct VoyageProfile;
struct SeaState;
struct HullResponse;
}  // namespace shipnav

namespace shipnav::sim {

/// A smooth change of a quantity by `delta`, starting at t0_s: its rate ramps from 0 to the peak with a
/// raised cosine over ramp_s, holds, and ramps back to 0 the same way. The value is C2 in time (rate C1),
/// |rate| <= max_rate, |d(rate)/dt| <= peak * pi / (2 ramp_s). Small changes (|delta| < max_rate * ramp_s)
/// use a lower peak |delta| / ramp_s and no plateau.
struct SmoothStep {
  double t0_s = 0.0;
  double delta = 0.0;
  double peak_rate = 0.0;  ///< >= 0; the sign comes from delta
  double ramp_s = 1.0;
  double plateau_s = 0.0;

  /// Requires max_rate > 0 and ramp_s > 0 (validated by the caller).
  static SmoothStep make(double t0_s, double delta, double max_rate, double ramp_s);
  /// Time from t0 to the end of the change [s] (0 when delta == 0).
  double duration_s() const { return delta == 0.0 ? 0.0 : 2.0 * ramp_s + plateau_s; }

  struct Value {
    double value = 0.0;     ///< change accomplished at t (0 before t0, delta after the end)
    double rate = 0.0;      ///< d value / dt
    double rate_dot = 0.0;  ///< d^2 value / dt^2
  };
  Value eval(double t_s) const;
};

/// One sinusoid x(t) = amplitude sin(omega t + phase).
struct WaveComponent {
  double amplitude = 0.0;  ///< [rad] or [m]
  double omega_radps = 0.0;
  double phase_rad = 0.0;
};

/// Realised sea state: components per axis. Heave is positive up.
struct SeaMotion {
  std::vector<WaveComponent> roll, pitch, yaw, heave;
};

/// Draws periods uniformly in [period_min_s, period_max_s] and phases uniformly in [0, 2 pi) from `seed`
/// (stream kSeaState), per axis in the order roll, pitch, yaw, heave, (period, phase) per component;
/// amplitude per component = axis amplitude / components.
SeaMotion draw_sea_motion(const SeaState& sea, std::uint64_t seed);

/// Everything about the IMU's motion at one instant except position.
struct MotionState {
  double speed_mps = 0.0;       ///< horizontal speed over ground
  double course_rad = 0.0;      ///< course over ground (unwrapped), the wave-free heading
  Eigen::Vector3d v_n = Eigen::Vector3d::Zero();  ///< NED velocity [m/s]
  Eigen::Vector3d a_n = Eigen::Vector3d::Zero();  ///< d(v_n)/dt, analytic [m/s^2]
  rot::Euler euler;                                ///< roll, pitch from the waves (+ hull response); yaw = course + yaw waves
  Eigen::Vector3d euler_rates_radps = Eigen::Vector3d::Zero();  ///< d(roll, pitch, yaw)/dt, analytic
  Eigen::Quaterniond q_nb = Eigen::Quaterniond::Identity();
  Eigen::Vector3d omega_nb_b = Eigen::Vector3d::Zero();  ///< from the Euler rates (Titterton & Weston 3.52)
};

/// The ship's kinematics as analytic functions of the time since the start of the simulation [s].
/// Horizontal velocity = speed * (cos course, sin course); vertical velocity = -d(heave)/dt.
class ShipMotion {
 public:
  ShipMotion(const VoyageProfile& voyage, SeaMotion sea);
  /// With the hull's attitude response to the manoeuvres (HullResponse: heel in turns, running trim).
  ShipMotion(const VoyageProfile& voyage, SeaMotion sea, const HullResponse& hull);

  MotionState at(double t_s) const;
  /// NED velocity only (what the position ODE needs), cheaper than at().
  Eigen::Vector3d velocity_n(double t_s) const;
  /// Euler angles only (what the gyrocompass needs).
  rot::Euler euler(double t_s) const;

  /// Sorted instants [s] where the speed or course profile switches between its analytic pieces (start and
  /// end of each ramp and plateau). Between consecutive breakpoints every kinematic quantity is analytic; at
  /// a breakpoint omega_nb_b and a_n are C1 but their second derivatives jump (with a hull response, whose heel
  /// rate holds the course acceleration, omega_nb_b is C0 and its first derivative jumps), so quadratures split
  /// there.
  const std::vector<double>& breakpoints() const { return breakpoints_; }

  const std::vector<SmoothStep>& speed_steps() const { return speed_steps_; }
  const std::vector<SmoothStep>& course_steps() const { return course_steps_; }
  const SeaMotion& sea() const { return sea_; }

 private:
  SmoothStep::Value speed(double t_s) const;
  SmoothStep::Value course(double t_s) const;
  /// Roll and pitch added by the hull response, and their rates.
  struct HullAngles {
    double roll_rad = 0.0, pitch_rad = 0.0, roll_rate_radps = 0.0, pitch_rate_radps = 0.0;
  };
  HullAngles hull_angles(const SmoothStep::Value& speed, const SmoothStep::Value& course) const;

  double start_speed_ = 0.0;
  double start_course_ = 0.0;
  std::vector<SmoothStep> speed_steps_;
  std::vector<SmoothStep> course_steps_;
  SeaMotion sea_;
  double turn_heel_factor_ = 0.0;
  double speed_trim_ = 0.0;
  std::vector<double> breakpoints_;
};

/// Leg manoeuvres of a voyage profile as smooth steps (speed, course), leg by leg; leg i's steps start at the
/// sum of the previous leg durations. Requires positive limits and ramps.
void voyage_steps(const VoyageProfile& voyage, std::vector<SmoothStep>& speed_steps,
                  std::vector<SmoothStep>& course_steps);

/// Truth position: classical RK4 on the geodetic-rate ODE (Groves eq. 5.56) driven by ShipMotion::velocity_n,
/// one step per call of step_to(); inside the last step the position is a cubic Hermite interpolant of the
/// two end points and their ODE derivatives (error O(h^4), ~1e-11 m for 5 s heave at 100 Hz).
/// The position is accumulated with Kahan compensation (rounding drift ~1e-12 m instead of ~1e-6 m over
/// 30 min at 100 Hz). Longitude is kept unwrapped (the caller wraps on output).
class PositionIntegrator {
 public:
  PositionIntegrator(const ShipMotion& motion, const Geodetic& start, double t0_s);

  /// Advances by one RK4 step to t1_s (> current time).
  void step_to(double t1_s);
  /// Position at t_s within the last step [previous time, current time] (at the start before any step).
  Geodetic at(double t_s) const;
  Geodetic current() const { return to_geodetic(y1_); }
  double current_time_s() const { return t1_; }

 private:
  Eigen::Vector3d rate(double t_s, const Eigen::Vector3d& y) const;
  static Geodetic to_geodetic(const Eigen::Vector3d& y) { return {y.x(), y.y(), y.z()}; }

  const ShipMotion* motion_;
  double t0_ = 0.0, t1_ = 0.0;
  Eigen::Vector3d y0_, y1_;    ///< (lat, lon, h) at t0_, t1_
  Eigen::Vector3d dy0_, dy1_;  ///< their time derivatives
  Eigen::Vector3d carry_ = Eigen::Vector3d::Zero();  ///< Kahan compensation of the accumulated position
};

}  // namespace shipnav::sim

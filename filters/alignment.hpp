#pragma once
/// @file
/// @brief Initial alignment for a moving ship, without truth: roll and pitch from the averaged specific
/// force (accelerometer leveling, Groves 2nd ed. section 5.6.2 / Titterton & Weston section 10.2.1), or
/// level, or given. On a rolling ship the body-frame mean of f_b is wrong by the mean roll / pitch over the
/// window (degrees for a 10 s window and 10-15 s wave periods), so every f_b is first rotated by the gyro into
/// one reference frame (the in-motion "inertial-frame" coarse alignment, Groves section 14.3.1 in spirit;
/// Earth rate over the window neglected), averaged there, and rotated to the latest body frame; the ship's
/// mean acceleration over the window, from GNSS velocities, is removed from the mean as well. Then;
/// heading from the gyrocompass; position and velocity from GNSS (lever arm removed). The result is a
/// NavState valid at the time of the last IMU sample pushed, plus the initial sigmas to use.
#include <Eigen/Core>
#include <deque>
#include <optional>
#include <string>

#include "filters/ekf_config.hpp"
#include "nav/nav_state.hpp"
#include "nav/samples.hpp"

namespace shipnav::filters {

enum class RollPitchSource : std::uint8_t {
  kLevel,                  ///< roll = pitch = 0
  kGiven,                  ///< AlignmentConfig::roll_rad / pitch_rad
  kAveragedSpecificForce,  ///< leveling from the mean accelerometer output over averaging_window_s
};
const char* to_string(RollPitchSource s);

struct AlignmentConfig {
  RollPitchSource roll_pitch = RollPitchSource::kAveragedSpecificForce;
  double roll_rad = 0.0;              ///< kGiven
  double pitch_rad = 0.0;             ///< kGiven
  double averaging_window_s = 10.0;   ///< kAveragedSpecificForce: covers a few wave periods [s]
  double max_aid_age_s = 1.0;         ///< the fix and the heading must be this recent at the alignment time [s]
  double velocity_from_fixes_max_dt_s = 2.0;  ///< difference two fixes when the fix has no velocity [s]
  Eigen::Vector3d gyro_bias_b = Eigen::Vector3d::Zero();   ///< initial gyro bias estimate [rad/s]
  Eigen::Vector3d accel_bias_b = Eigen::Vector3d::Zero();  ///< initial accel bias (subtracted before leveling)
  /// 1-sigma of roll / pitch from leveling on a moving ship [rad]. With the gyro rotation and the GNSS
  /// acceleration removed, what remains is the unknown gyro bias times half the window and the accelerometer
  /// bias / g: on 10 simulated 120 s voyages with the paper's biases (gyro ~0.1 deg/s, accel 0.039 m/s^2) the
  /// 10 s leveling errors were 0.84-1.01 deg (the plain body-frame mean: 3.3 deg, the ship accelerating).
  double leveling_sigma_rad = 1.5 * kDeg;
  double unknown_velocity_sigma_mps = 2.0;  ///< when no GNSS velocity could be formed [m/s]
  double differenced_velocity_sigma_mps = 0.5;  ///< velocity from two fixes (lever-arm motion averaged) [m/s]
  std::string validate() const;
};

struct AlignmentResult {
  NavState state;          ///< at the time of the last IMU sample pushed
  InitialSigmas sigmas;    ///< EkfConfig::initial, widened where the alignment is less certain
  bool velocity_from_gnss = false;
};

/// Accumulates the first samples of a stream and produces the initial state when it has what it needs.
class MovingAligner {
 public:
  /// Throws std::invalid_argument if either config is invalid.
  MovingAligner(const EkfConfig& ekf, const AlignmentConfig& cfg);
  void push(const ImuSample& s);
  void push(const GnssFix& fix);
  void push(const HeadingSample& h);
  /// True when a result is available (checked after each IMU sample).
  bool ready() const;
  std::optional<AlignmentResult> result() const;
  /// What is still missing, e.g. "waiting for heading" (for logs).
  std::string status() const;

 private:
  EkfConfig ekf_;
  AlignmentConfig cfg_;
  struct ForceSample {
    TimeNs t_ns;
    Eigen::Vector3d f_r;  ///< specific force rotated into the reference frame r (the body at the first sample)
  };
  std::deque<ForceSample> forces_;
  Eigen::Vector3d force_sum_r_ = Eigen::Vector3d::Zero();
  /// C_rb of the last sample: the body's rotation since the first sample, from the integrated gyro (minus
  /// the bias estimate). Only its change over the averaging window matters (gyro bias x window: ~0.1 deg).
  Eigen::Quaterniond q_rb_ = Eigen::Quaterniond::Identity();
  struct VelocitySample {
    TimeNs t_ns;
    Eigen::Vector3d v_ant_n;      ///< GNSS (antenna) velocity, NED
    Eigen::Vector3d lever_v_b;    ///< omega x lever at the fix: the antenna's rotation velocity, body
    Eigen::Quaterniond q_rb;      ///< C_rb at the fix
  };
  std::deque<VelocitySample> velocities_;  ///< GNSS velocities inside the averaging window
  TimeNs first_imu_ns_ = 0;
  TimeNs last_imu_ns_ = 0;
  bool have_imu_ = false;
  Eigen::Vector3d last_gyro_radps_ = Eigen::Vector3d::Zero();  ///< raw rate of the last IMU sample
  Eigen::Vector3d gyro_at_fix_radps_ = Eigen::Vector3d::Zero(); ///< ... when the last fix arrived
  std::optional<GnssFix> fix_;
  std::optional<GnssFix> prev_fix_;
  std::optional<HeadingSample> heading_;
};

}  // namespace shipnav::filters

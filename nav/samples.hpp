#pragma once
/// @file
/// @brief Sensor sample types. Frames: body FRD (x forward, y starboard, z down), navigation NED, WGS-84
/// geodetic. Units: SI (rad, m, m/s, m/s^2, rad/s) unless a member name says otherwise.
#include <Eigen/Core>
#include <cstdint>

#include "nav/time.hpp"

namespace shipnav {

/// How an IMU reports: instantaneous rates, or increments integrated over the interval ending at t_ns.
enum class ImuKind : std::uint8_t {
  kRate,       ///< gyro = omega_ib_b [rad/s], accel = f_b [m/s^2] at t_ns
  kIncrement,  ///< gyro = delta_theta_b [rad], accel = delta_v_b [m/s] over (t_ns - dt_ns, t_ns]
};

/// One IMU sample in the body frame (FRD). An accelerometer at rest, level, reads f_b.z() ~ -g.
struct ImuSample {
  TimeNs t_ns = 0;               ///< sample instant (kRate) or end of the integration interval (kIncrement)
  ImuKind kind = ImuKind::kRate;
  TimeNs dt_ns = 0;              ///< integration interval for kIncrement; 0 (unused) for kRate
  Eigen::Vector3d gyro = Eigen::Vector3d::Zero();   ///< omega_ib_b [rad/s] or delta_theta_b [rad]
  Eigen::Vector3d accel = Eigen::Vector3d::Zero();  ///< f_b [m/s^2] or delta_v_b [m/s]
};

/// GNSS fix quality, in the order of NMEA GGA field 6 where one exists.
enum class GnssQuality : std::uint8_t {
  kInvalid = 0,
  kAutonomous = 1,
  kDifferential = 2,
  kPps = 3,
  kRtkFixed = 4,
  kRtkFloat = 5,
  kDeadReckoning = 6,  ///< estimated (an INS output, never an input to fuse)
  kManual = 7,
  kSimulation = 8,
  kPpp = 9,            ///< not in GGA; reported by receivers through other sentences or modes
};

/// A GNSS position fix at the antenna phase centre, optionally with NED velocity.
struct GnssFix {
  TimeNs t_ns = 0;
  double lat_rad = 0.0;
  double lon_rad = 0.0;
  double h_m = 0.0;  ///< ellipsoidal height (GGA altitude + geoid separation)
  Eigen::Vector3d sigma_pos_ned_m = Eigen::Vector3d::Constant(-1.0);  ///< per-axis 1-sigma (e.g. GST); <0: unknown
  bool has_velocity = false;
  /// v_n_mps.z() is measured. NMEA (RMC / VTG: speed and course over ground) carries no vertical velocity, so
  /// decoded fixes set this false and the filter fuses the horizontal components only.
  bool has_vertical_velocity = true;
  Eigen::Vector3d v_n_mps = Eigen::Vector3d::Zero();                ///< NED velocity of the antenna
  Eigen::Vector3d sigma_vel_ned_mps = Eigen::Vector3d::Constant(-1.0);
  GnssQuality quality = GnssQuality::kInvalid;
  int num_satellites = 0;
  double hdop = 0.0;
};

/// Where a heading comes from.
enum class HeadingSource : std::uint8_t {
  kGyrocompassHdt,  ///< $--HDT: true heading
  kGyrocompassThs,  ///< $--THS: true heading with mode indicator
  kDualAntenna,
  kMagnetic,
  kSimulated,
};

/// A true heading (clockwise from north, about NED z) in [0, 2*pi).
struct HeadingSample {
  TimeNs t_ns = 0;
  double heading_rad = 0.0;
  HeadingSource source = HeadingSource::kGyrocompassHdt;
  bool valid = true;  ///< THS mode A/E counts as valid when configured; V (invalid) and S (simulator) do not
};

/// A speed-log (e.g. VBW / VHW) measurement: body-frame speed along x (longitudinal) and y (transverse).
struct SpeedLogSample {
  TimeNs t_ns = 0;
  double v_longitudinal_mps = 0.0;  ///< + forward
  double v_transverse_mps = 0.0;    ///< + starboard
  bool ground_referenced = false;   ///< true: speed over ground (bottom track); false: through the water
  bool valid = true;
};

}  // namespace shipnav

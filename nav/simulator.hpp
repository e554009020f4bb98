#pragma once
/// @file
/// @brief Ship-voyage simulator: a truth trajectory (departure, cruise, turns, speed changes, sea-state roll /
/// pitch / heave / yaw), and deterministic sensor streams from it (IMU, GNSS, gyrocompass, speed log), all in
/// memory. Writing them as files is io/'s job. Every random draw comes from the configured seed.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "nav/samples.hpp"
#include "nav/trajectory_generator.hpp"

namespace shipnav {

/// One leg of the voyage: the ship turns by heading_change_rad (at the profile's turn rate, starting at the
/// beginning of the leg) and changes speed to speed_mps (at the profile's acceleration), then holds.
/// Both manoeuvres are smooth (see VoyageProfile::accel_ramp_s / turn_ramp_s) and must end within the leg
/// (validate() says so otherwise).
struct VoyageLeg {
  double duration_s = 600.0;
  double speed_mps = 6.0;
  double heading_change_rad = 0.0;  ///< + clockwise (starboard)
};

struct VoyageProfile {
  Geodetic start{0.6213372, 2.4417328, 0.0};   ///< default: Tokyo Bay (35.6 N, 139.9 E), sea level; |lat| <= 89 deg
  double start_heading_rad = 0.0;
  double start_speed_mps = 0.0;                 ///< 0: departure from rest
  double max_accel_mps2 = 0.05;                 ///< longitudinal acceleration limit (smooth, jerk-limited)
  double max_turn_rate_radps = 0.0174532925199; ///< 1 deg/s
  /// Time [s] over which the longitudinal acceleration ramps (raised cosine) between 0 and max_accel_mps2;
  /// bounds the jerk to max_accel * pi / (2 accel_ramp_s). Speed is C2, a_n is C1.
  double accel_ramp_s = 20.0;
  /// Time [s] over which the turn rate ramps (raised cosine) between 0 and max_turn_rate_radps; bounds the
  /// yaw acceleration to max_turn_rate * pi / (2 turn_ramp_s). Heading is C2, omega_nb_b is C1.
  double turn_ramp_s = 10.0;
  /// Legs in order; when the duration outlasts them the last leg's speed and heading are held.
  std::vector<VoyageLeg> legs;
};

/// Sea-state motion as a sum of sinusoids per axis; periods are drawn uniformly in [period_min_s,
/// period_max_s] and phases uniformly, from the seed. Amplitudes are the amplitude of the sum's envelope
/// split equally over the components. Limits (validate()): components in [0, 64] (0: calm), roll <= 45 deg,
/// pitch and yaw <= 30 deg, heave <= 20 m (positive up).
struct SeaState {
  int components = 3;
  double period_min_s = 5.0;
  double period_max_s = 15.0;
  double roll_amplitude_rad = 0.0523598775598;    ///< 3 deg
  double pitch_amplitude_rad = 0.0174532925199;   ///< 1 deg
  double yaw_amplitude_rad = 0.00872664625997;    ///< 0.5 deg
  double heave_amplitude_m = 0.5;
};

/// Quasi-static attitude response of the hull to the manoeuvres, added to the sea-state roll / pitch. Both are
/// off (0) by default: the hull is then rigid and only the waves move it (the behaviour of every existing test).
///  - Heel in a steady turn: the centrifugal heeling moment Delta (V^2 / R) (KG - T/2) / g balances the righting
///    moment Delta GM sin(phi) (the classical small-angle turning balance, e.g. Biran & Lopez-Pulido, "Ship
///    Hydrostatics and Stability", 2nd ed., section 6.7), so phi = -turn_heel_factor * a_c / g with the
///    centripetal acceleration a_c = speed * course rate and turn_heel_factor = (KG - T/2) / GM. The heel is
///    outward: a starboard turn (course rate > 0) heels the ship to port (roll < 0 in FRD). A small ship with
///    KG - T/2 = 3 m and GM = 1 m (factor 3) heels 1.8 deg in a 1 deg/s turn at 6 m/s.
///  - Running trim: pitch += speed_trim_rad_per_mps2 * speed^2 (bow up at speed: squat and dynamic trim grow
///    with the square of the speed at displacement Froude numbers); 1.9e-4 rad/(m/s)^2 is 0.4 deg at 6 m/s.
/// The response is quasi-static (no roll lag): the manoeuvres' 10-20 s ramps are slower than a hull's roll
/// period. Both feed the IMU (the body rates of the added angles), the gyrocompass and the truth.
struct HullResponse {
  double turn_heel_factor = 0.0;         ///< (KG - T/2) / GM [-]; 0: no heel in turns; validate(): [0, 20]
  double speed_trim_rad_per_mps2 = 0.0;  ///< [rad / (m/s)^2]; 0: no running trim; validate(): |k| <= 0.01
};

/// IMU error model. Frames FRD, SI units. White noise is given as a density (angle / velocity random walk);
/// the per-sample STD at rate f is density * sqrt(f). See README "IMU noise units" for how the paper's
/// noise table maps onto these fields.
struct ImuErrorModel {
  Eigen::Vector3d gyro_bias_radps = Eigen::Vector3d::Zero();   ///< constant (turn-on) bias
  Eigen::Vector3d accel_bias_mps2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyro_arw_radps_rthz = Eigen::Vector3d::Zero();   ///< angle random walk [rad/s/sqrt(Hz)] = [rad/sqrt(s)]
  Eigen::Vector3d accel_vrw_mps2_rthz = Eigen::Vector3d::Zero();   ///< velocity random walk [m/s^2/sqrt(Hz)] = [m/s/sqrt(s)]
  Eigen::Vector3d gyro_bias_rw_radps_rts = Eigen::Vector3d::Zero();  ///< bias random walk [rad/s/sqrt(s)]
  Eigen::Vector3d accel_bias_rw_mps2_rts = Eigen::Vector3d::Zero();  ///< bias random walk [m/s^2/sqrt(s)]
  Eigen::Vector3d gyro_bias_instability_radps = Eigen::Vector3d::Zero();   ///< Gauss-Markov steady-state sigma
  Eigen::Vector3d accel_bias_instability_mps2 = Eigen::Vector3d::Zero();
  double bias_correlation_time_s = 300.0;  ///< Gauss-Markov correlation time
  double gyro_quantization_rad = 0.0;      ///< LSB of the angle increment (0: off); rate mode: LSB * rate
  double accel_quantization_mps = 0.0;     ///< LSB of the velocity increment (0: off)
};

/// IMU output. rate_hz is allowed in [1, 1000] Hz (validate()); ship-grade MEMS IMUs run at 50-200 Hz, the
/// wider range lets tests run cheap low-rate scenarios and lets high-rate studies run at all.
struct ImuSimConfig {
  double rate_hz = 100.0;
  ImuKind kind = ImuKind::kRate;
  ImuErrorModel errors;
  /// Increment mode: each interval is split into this many sub-intervals, each integrated with 3-point
  /// Gauss-Legendre quadrature (exact for polynomials of degree 5; error O(dt^7) per interval). 1 is ample
  /// for ship motion (wave periods >= 1 s); more is for validation.
  int increment_substeps = 1;
};

enum class GnssMode : std::uint8_t { kRtk, kPpp };

/// A window [start_s, end_s) of simulation time without output from a sensor.
struct OutageWindow {
  double start_s = 0.0;
  double end_s = 0.0;
};

/// GNSS receiver. rate_hz in [0.1, 20] Hz. Position and velocity are those of the antenna (IMU position +
/// C_nb lever_arm_b_m; velocity with the omega_eb x lever term).
struct GnssSimConfig {
  double rate_hz = 1.0;
  GnssMode mode = GnssMode::kRtk;
  double sigma_horizontal_m = 0.02;   ///< per-axis north/east 1-sigma white noise (both modes; PPP: ~0.1 m)
  double sigma_vertical_m = 0.05;     ///< down 1-sigma white noise (both modes)
  double sigma_velocity_mps = 0.02;   ///< per-axis NED velocity 1-sigma white noise
  Eigen::Vector3d lever_arm_b_m = Eigen::Vector3d(0.0, 0.0, -10.0);  ///< IMU -> antenna, FRD (default 10 m up)
  double geoid_separation_m = 36.7;   ///< written into GGA field 11 (Tokyo Bay ~ 36.7 m)
  std::vector<OutageWindow> outages;
  /// PPP mode only: a first-order Gauss-Markov position error (steady-state sigma, correlation time) added to
  /// the white noise; models the slowly varying orbit / clock / troposphere residuals of a PPP solution.
  double ppp_correlated_sigma_horizontal_m = 0.10;
  double ppp_correlated_sigma_vertical_m = 0.20;
  double ppp_correlation_time_s = 300.0;
  /// Quality reported in PPP mode: kPpp (9), or kDifferential (2) for consumers that only know GGA codes.
  /// RTK mode always reports kRtkFixed (4).
  GnssQuality ppp_quality = GnssQuality::kPpp;
  bool provide_velocity = true;       ///< fill GnssFix::v_n_mps (has_velocity)
  int nominal_satellites = 14;        ///< satellites in view vary slowly around this (+-2); hdop = 2.8/sqrt(n)
};

/// Gyrocompass. rate_hz in [0.1, 50] Hz.
struct HeadingSimConfig {
  double rate_hz = 10.0;
  double sigma_rad = 0.00174532925199;   ///< 0.1 deg
  double quantization_rad = 0.0;         ///< e.g. 0.1 deg = 0.00174533 (0: off)
  double latency_s = 0.0;                ///< output lags the truth by this much
  HeadingSource sentence = HeadingSource::kGyrocompassHdt;
  std::vector<OutageWindow> outages;
};

/// Speed log (VBW-like), body-axis speeds at the IMU location. Validated only when enabled; rate_hz in
/// [0.1, 50] Hz.
struct SpeedLogSimConfig {
  bool enabled = false;
  double rate_hz = 1.0;
  double sigma_mps = 0.05;
  bool ground_referenced = true;          ///< bottom track (true) or through the water (false)
  Eigen::Vector2d current_ne_mps = Eigen::Vector2d::Zero();  ///< water current (used when !ground_referenced)
  std::vector<OutageWindow> outages;
};

struct SimulatorConfig {
  std::uint64_t seed = 1;
  double duration_s = 1800.0;
  TimeNs start_time_ns = 1767225600LL * kNsPerSecond;  ///< UTC ns since 1970; default 2026-01-01T00:00:00Z
  double truth_rate_hz = 10.0;   ///< rate of the recorded truth trajectory (<= IMU rate, divides it)
  TgOptions tg;                  ///< physics used to produce the ideal IMU (keep defaults for realism)
  VoyageProfile voyage;
  SeaState sea;
  HullResponse hull;
  ImuSimConfig imu;
  GnssSimConfig gnss;
  HeadingSimConfig heading;
  SpeedLogSimConfig speed_log;
};

/// Everything that was injected, for the JSON report and for scoring estimators against truth.
struct InjectedErrors {
  std::uint64_t seed = 0;
  ImuErrorModel imu;                   ///< as configured
  /// Realised mean over the run of the total gyro bias b_const + b_rw + b_gm (white noise excluded): the mean
  /// over the IMU samples of the bias at the sample (rate mode) or over the interval (increment mode).
  Eigen::Vector3d gyro_bias_mean_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_bias_mean_mps2 = Eigen::Vector3d::Zero();   ///< same for the accelerometers
  std::vector<double> wave_periods_s;  ///< realised sea-state periods (all axes, in order roll, pitch, yaw, heave)
  std::vector<double> wave_phases_rad; ///< phase of each component, same order: x(t) = A sin(2 pi t / T + phase)
  std::vector<double> wave_amplitudes; ///< amplitude of each component [rad or m], same order
};

/// Output of simulate_voyage. Time grid: the IMU instants are t_k = start + round(k * 1e9 / imu.rate_hz) ns,
/// k = 0..N with N = floor(duration_s * imu.rate_hz) (the run ends at t_N <= duration_s). Rate mode has a
/// sample at every t_k (N + 1 samples); increment mode one per interval (t_{k-1}, t_k] (N samples, dt_ns =
/// t_k - t_{k-1}). The truth is at every (imu.rate_hz / truth_rate_hz)-th IMU instant from t_0. GNSS, heading
/// and speed-log instants are start + round(j * 1e9 / rate) ns up to t_N, minus those in an outage window.
///
/// IMU model (per axis): measured = ideal + b_const + b_rw(t) + b_gm(t) + white, then quantized.
///  * rate mode: ideal = ideal_imu(truth at t_k); white = density * sqrt(imu.rate_hz) * n_k.
///  * increment mode: ideal = integral of omega_ib_b / f_b over the interval (3-point Gauss-Legendre, split at
///    manoeuvre breakpoints), bias terms = (b_const + trapezoid of the sampled RW / GM processes) * dt,
///    white = density * sqrt(dt) * n_k.
///  * b_rw: random walk from 0, b_rw(t_k) = b_rw(t_{k-1}) + q sqrt(dt) n; b_gm: first-order Gauss-Markov,
///    stationary start, exact discretization (nav/sim_sensors.hpp).
///  * quantization (LSB > 0): residual carry, so the running sum of the outputs stays within LSB/2 of the
///    unquantized running sum and no bias is introduced; in rate mode the rate LSB is LSB * imu.rate_hz.
/// Randomness: one independent stream per sensor and error process (nav/sim_random.hpp), all derived from
/// `seed`, so enabling / disabling one sensor or process never changes the others' samples; noise is drawn for
/// instants inside outage windows too, so an outage removes samples without moving the others.
struct SimulatedVoyage {
  SimulatorConfig config;
  std::vector<TrajectoryPoint> truth;   ///< at truth_rate_hz, IMU location
  std::vector<ImuSample> imu;
  std::vector<GnssFix> gnss;            ///< at the antenna
  std::vector<HeadingSample> heading;
  std::vector<SpeedLogSample> speed_log;
  InjectedErrors injected;
};

/// Validates the config. Returns an empty string when valid, otherwise every problem found, each naming the
/// offending field (e.g. "imu.rate_hz = 0 must be in [1, 1000] Hz"), joined by "; ".
std::string validate(const SimulatorConfig& cfg);

/// Runs the simulation. Throws std::invalid_argument if validate() fails.
SimulatedVoyage simulate_voyage(const SimulatorConfig& cfg);

/// The default voyage used by `shipnav demo` and the tests: departure, cruise, two turns, a speed change
/// and a reverse turn, sized to `duration_s`.
VoyageProfile default_voyage_profile(double duration_s);

}  // namespace shipnav

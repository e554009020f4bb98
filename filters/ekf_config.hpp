#pragma once
/// @file
/// @brief Typed options of the INS/GNSS/gyrocompass error-state EKF. Plain structs, SI units inside (the unit
/// is in the member name where it is not obvious). The YAML loader of io/ maps the human-unit keys onto these
/// fields; `EkfConfig::validate()` names the first bad field. Defaults are the paper's IMU (METHOD.md T1,
/// with the Q6 reading: "Random Walk" = white-noise density, "Bias Instability" = Gauss-Markov sigma,
/// tau 300 s) and an RTK receiver.
#include <Eigen/Core>
#include <string>

#include "nav/samples.hpp"
#include "nav/strapdown.hpp"

namespace shipnav::filters {

inline constexpr double kDeg = 0.017453292519943295;  ///< one degree in radians

/// Stochastic model of one bias (or scale-factor) triad.
enum class BiasModel : std::uint8_t {
  kConstant,     ///< random constant: no process noise (the initial sigma only)
  kRandomWalk,   ///< d(db)/dt = w, w white with the configured density
  kGaussMarkov,  ///< d(db)/dt = -db / tau + w, steady-state sigma configured, q = 2 sigma^2 / tau
};
const char* to_string(BiasModel m);

/// sqrt(2 / 300 s): converts a Gauss-Markov sigma with tau = 300 s into the random-walk density with the same
/// short-term growth (q = 2 sigma^2 / tau) [1/sqrt(s)].
inline constexpr double kGm300ToRw = 0.08164965809277261;

/// IMU noise specification used for the discrete process noise Qd (Groves 2nd ed. section 14.2.7).
///
/// NOTE(ekf): the default bias model is a random walk whose density matches the paper's Gauss-Markov bias
/// instability at tau = 300 s (q = 2 sigma^2 / tau), not the Gauss-Markov model itself. A real bias is a
/// turn-on constant (in the initial covariance) plus the Gauss-Markov wander; a single Gauss-Markov error state
/// would make the filter believe the constant part decays by itself (P_bb -> sigma^2 within ~tau without any
/// measurement), which made the 30-minute runs overconfident on the horizontal accelerometer biases by 3-6
/// sigma. kGaussMarkov is there for sensors whose whole bias error is known to be Gauss-Markov.
struct ImuNoiseConfig {
  /// Gyro angle random walk (white rate noise density) [rad/sqrt(s)] = [rad/s/sqrt(Hz)]; T1 "Random Walk".
  Eigen::Vector3d gyro_arw_rad_rts{6.423e-3 * kDeg, 5.968e-3 * kDeg, 1.882e-4 * kDeg};
  /// Accelerometer velocity random walk [m/s/sqrt(s)] = [m/s^2/sqrt(Hz)]; T1 "Random Walk".
  Eigen::Vector3d accel_vrw_mps_rts{2.063e-4, 2.958e-4, 3.013e-4};

  BiasModel gyro_bias_model = BiasModel::kRandomWalk;
  /// Gauss-Markov steady-state sigma of the gyro bias [rad/s] (kGaussMarkov); T1 "Bias Instability".
  Eigen::Vector3d gyro_bias_sigma_radps{5.334e-3 * kDeg, 4.922e-3 * kDeg, 2.191e-5 * kDeg};
  double gyro_bias_tau_s = 300.0;  ///< Gauss-Markov correlation time [s] (kGaussMarkov)
  /// Random-walk density of the gyro bias [rad/s/sqrt(s)] (kRandomWalk): T1 bias instability * sqrt(2/300 s).
  Eigen::Vector3d gyro_bias_rw_radps_rts{kGm300ToRw * 5.334e-3 * kDeg, kGm300ToRw * 4.922e-3 * kDeg,
                                         kGm300ToRw * 2.191e-5 * kDeg};

  BiasModel accel_bias_model = BiasModel::kRandomWalk;
  Eigen::Vector3d accel_bias_sigma_mps2{2.534e-5, 3.073e-5, 7.848e-5};  ///< GM sigma [m/s^2]; T1
  double accel_bias_tau_s = 300.0;                                        ///< [s]
  /// Random-walk density [m/s^2/sqrt(s)]: T1 bias instability * sqrt(2/300 s).
  Eigen::Vector3d accel_bias_rw_mps2_rts{kGm300ToRw * 2.534e-5, kGm300ToRw * 3.073e-5, kGm300ToRw * 7.848e-5};

  /// Scale-factor states (21-state layout only): random walk densities [1/sqrt(s)]; kConstant by default.
  BiasModel scale_model = BiasModel::kConstant;
  Eigen::Vector3d gyro_scale_rw_rts = Eigen::Vector3d::Constant(1e-7);
  Eigen::Vector3d accel_scale_rw_rts = Eigen::Vector3d::Constant(1e-7);
};

/// Initial 1-sigma uncertainties used by `initialize(NavState, InitialSigmas)`.
struct InitialSigmas {
  Eigen::Vector3d pos_ned_m{0.05, 0.05, 0.10};
  Eigen::Vector3d vel_ned_mps{0.1, 0.1, 0.1};
  Eigen::Vector3d att_ned_rad{1.0 * kDeg, 1.0 * kDeg, 0.5 * kDeg};  ///< psi about N, E, D
  Eigen::Vector3d gyro_bias_radps = Eigen::Vector3d::Constant(0.2 * kDeg);
  Eigen::Vector3d accel_bias_mps2 = Eigen::Vector3d::Constant(0.05);
  Eigen::Vector3d gyro_scale = Eigen::Vector3d::Constant(1e-3);   ///< [-] (21-state only)
  Eigen::Vector3d accel_scale = Eigen::Vector3d::Constant(1e-3);  ///< [-] (21-state only)
  /// When the initial position is an antenna fix moved by the lever arm (r = r_ant - C_nb l_b), its error is
  /// correlated with the attitude error: dr = [(C l) x] psi + dr_ant. Non-zero: initialize() adds
  /// P_rr += L P_psipsi L', P_rpsi = L P_psipsi with L = [(C l) x] (a 10 m mast and 1 deg of tilt is 0.17 m).
  Eigen::Vector3d antenna_lever_b_m = Eigen::Vector3d::Zero();
};

/// Horizontal / vertical 1-sigma used for a fix that reports no sigma (no GST).
struct GnssSigma {
  double horizontal_m = 0.02;
  double vertical_m = 0.05;
};

/// What to do when GNSS stays inconsistent with the INS (N consecutive rejections over T seconds).
enum class GnssInconsistencyPolicy : std::uint8_t {
  kReset,  ///< reset position (and velocity when the fix has it) to GNSS with inflated covariance + alert
  kCoast,  ///< keep coasting on the INS, keep rejecting, raise the alert
};
const char* to_string(GnssInconsistencyPolicy p);

/// GNSS position / velocity aiding.
struct GnssAidConfig {
  bool enabled = true;
  Eigen::Vector3d lever_arm_b_m{0.0, 0.0, -10.0};  ///< IMU -> antenna phase centre, body FRD [m]
  bool use_height = true;          ///< fuse the vertical component (off for the X/Y altitude refinement)
  bool use_velocity = true;        ///< fuse the fix's NED velocity when it has one
  bool use_reported_sigma = true;  ///< take R from sigma_pos_ned_m when > 0 (GST), else the table below
  double reported_sigma_scale = 1.0;  ///< multiplies reported sigmas [-]
  double min_sigma_m = 0.005;         ///< floor on any position sigma [m]
  GnssSigma sigma_rtk_fixed{0.02, 0.05};
  GnssSigma sigma_rtk_float{0.3, 0.6};
  GnssSigma sigma_ppp{0.1, 0.2};
  GnssSigma sigma_differential{0.7, 1.5};
  GnssSigma sigma_autonomous{2.5, 5.0};
  GnssSigma sigma_other{2.5, 5.0};    ///< kPps, kSimulation (a simulator should report its own sigma)
  double sigma_velocity_mps = 0.05;   ///< when the fix reports no velocity sigma [m/s]
  double min_sigma_velocity_mps = 0.005;
  double gate_probability_pos = 0.999;  ///< chi-square gate probability (dof 2 or 3)
  double gate_probability_vel = 0.999;  ///< (dof 3)

  // Recovery / integrity (PERF-RELIABILITY F1, F2, F3).
  bool reset_enabled = true;
  int reset_min_rejections = 5;        ///< consecutive position rejections before the streak counts
  double reset_min_duration_s = 5.0;   ///< ... spanning at least this long (<= 10 s: IMO integrity warning)
  GnssInconsistencyPolicy inconsistency_policy = GnssInconsistencyPolicy::kReset;
  /// Classification of an inconsistency streak by the rate of change r of the horizontal innovation over the
  /// last reset_min_duration_s: steady (|r| <= max(floor, factor * sigma_r)) is a jump / relocation or an INS
  /// drift after an outage -> the policy applies; faster is a drag (spoofing) -> kGnssSpoofSuspected, never
  /// followed. sigma_r is the predicted 1-sigma of r if the fix only jumped (filters/innovation_rate.hpp):
  /// sqrt(P_vN + P_vE + (R_N + R_E)(t0) / T^2 + (R_N + R_E)(t1) / T^2), the INS's horizontal velocity
  /// uncertainty plus the receiver's position noise differenced over the span T.
  /// NOTE(ekf): defaults (derivation in filters/innovation_rate.hpp): factor 3 is a false-alarm probability of
  /// exp(-9) = 1.2e-4 per evaluated epoch for a 2-D Gaussian r (Rayleigh tail); the floor of 0.1 m/s is twice
  /// the RTK Doppler velocity sigma (sigma_velocity_mps = 0.05 m/s), the accuracy the aided INS velocity was
  /// calibrated to: an INS whose P claims better is not believed better than that. GNSS-aided, the horizontal
  /// velocity sigma is 0.006 m/s on the test voyage (sigma_r ~0.01 m/s with the 2 cm fixes differenced over
  /// 5 s), so the floor binds and a 0.2 m/s drag is detected (tests/reliability 3/drag-0.2mps: 5.4 s);
  /// after a coast sigma_r is large (it grows with the velocity sigma of the coasting INS), so a post-outage
  /// drift is still reset, at the price that a drag slower than 3 sigma_r right after a coast is not detected
  /// (the INS cannot referee it then).
  double reset_max_innovation_rate_floor_mps = 0.1;
  double reset_innovation_rate_sigma_factor = 3.0;
  /// After a spoofing classification GNSS is not fused (and never reset to) for this long: the filter coasts
  /// and says so; afterwards GNSS is re-admitted through the gate and the streak logic starts afresh [s].
  double spoof_hold_s = 60.0;
  double reset_sigma_inflation = 3.0;  ///< reset position sigma = inflation * fix sigma [-]
  double reset_velocity_sigma_mps = 0.5;  ///< velocity sigma after a reset without GNSS velocity [m/s]
  /// The spoofing classification trusts the filter's own drift; right after alignment (tilt from levelling on
  /// a moving ship, biases unknown) it cannot be trusted, and a fast-growing innovation is the INS's fault,
  /// not the receiver's. Until GNSS has been fused for this long since initialization, an inconsistency streak
  /// is therefore always handled by the policy (a reset), never latched as spoofing [s]. The same applies after
  /// a spoof hold (spoof_hold_s) ends: the clock restarts at the first fix fused after it (the INS that coasted
  /// through the hold is no referee), and within kAlertEventHoldS of an IMU anomaly (gap, failure, rejected
  /// sample) a streak is never latched as spoofing either (filters/error_state_ekf_impl.hpp, NOTE(ekf)).
  double spoof_min_aided_s = 60.0;
  /// A reset in that early phase also suspects the alignment: the roll / pitch error sigma is raised to at
  /// least this (cross-covariances cleared) so GNSS velocity can correct the tilt [rad].
  double early_reset_tilt_sigma_rad = 5.0 * 3.14159265358979323846 / 180.0;
};

/// Gyrocompass (HDT / THS) or other true-heading aiding.
struct HeadingAidConfig {
  bool enabled = true;
  double sigma_rad = 0.1 * kDeg;  ///< 1-sigma of the heading measurement [rad]
  double latency_s = 0.0;         ///< the output lags the truth by this much [s], 0..1 s
  double gate_probability = 0.999;
  bool accept_magnetic = false;   ///< HeadingSource::kMagnetic is rejected (counted) unless true
  /// A value identical to the previous one for longer than this is "stale" (stuck gyrocompass, F5) and
  /// rejected; 0 disables the check [s].
  double stale_after_s = 3.0;
};

/// Speed log (VBW / VHW) and the hull (non-holonomic) pseudo-measurements.
struct SpeedLogAidConfig {
  bool enabled = true;
  Eigen::Vector3d lever_arm_b_m = Eigen::Vector3d::Zero();  ///< IMU -> log transducer, body FRD [m]
  double sigma_mps = 0.1;                ///< bottom-track (ground-referenced) 1-sigma [m/s]
  bool use_water_referenced = false;     ///< through-water samples are rejected (counted) unless true
  double sigma_water_mps = 0.5;          ///< used for through-water samples (unknown current) [m/s]
  bool use_transverse = false;           ///< also fuse the transverse (y) component of the log
  double gate_probability = 0.999;
};

/// Zero lateral / vertical velocity of the hull, as pseudo-measurements (body y and z of the velocity at a
/// hull reference point). Off by default; meant for coasting without GNSS.
struct HullConstraintConfig {
  bool lateral = false;
  bool vertical = false;
  Eigen::Vector3d reference_point_b_m = Eigen::Vector3d::Zero();  ///< IMU -> hull reference point [m]
  double sigma_lateral_mps = 0.5;   ///< sway / leeway allowance [m/s]
  double sigma_vertical_mps = 0.5;  ///< heave allowance [m/s]
  double interval_s = 1.0;          ///< one pseudo-measurement every interval [s]
  bool only_without_gnss = true;    ///< apply only while GNSS is not being fused
  double gate_probability = 0.999;
};

/// External height aiding (push(HeightSample)): e.g. a sea-surface height while GNSS is out.
struct HeightAidConfig {
  bool enabled = true;
  double gate_probability = 0.999;
};

/// Plausibility limits on inputs (PERF-RELIABILITY F6, F7, F9).
struct InputSanityConfig {
  double max_gyro_radps = 10.0;       ///< |omega| above this: absurd [rad/s]
  double max_accel_mps2 = 200.0;      ///< |f| above this: absurd [m/s^2]
  /// Saturation (clipping) detector, filters/imu_saturation.hpp: a sample with any accelerometer component at
  /// or beyond kSaturationFraction of this full scale is clipped: not integrated (the interval is bridged like a
  /// rejected sample), counted, flagged imu_saturated; 0 disables [m/s^2].
  /// NOTE(ekf): the paper's IMU range is not documented (METHOD.md T1 gives noise only); the default is the
  /// typical MEMS full scale of +-16 g (PERF-RELIABILITY F8). A ship's navigation never sees 16 g (slamming
  /// peaks are shocks of a few ms), so with an IMU of larger range nothing usable is dropped; an IMU with a
  /// smaller range must configure its own, or its clipped samples pass (up to max_accel_mps2).
  double accel_full_scale_mps2 = 16.0 * 9.80665;
  /// The same for the gyro components [rad/s]; default +-2000 deg/s (typical MEMS, F8); 0 disables.
  double gyro_full_scale_radps = 2000.0 * kDeg;
  double imu_gap_warn_s = 0.1;        ///< an IMU interval longer than this is counted as a gap [s]
  double imu_gap_fail_s = 10.0;       ///< longer than this: IMU failure, integration restarts [s]
  double max_speed_mps = 51.4;        ///< 100 kn; GNSS velocity / speed log above this is absurd
  double min_height_m = -1000.0;
  double max_height_m = 20000.0;
  double late_tolerance_s = 0.02;     ///< a measurement older than the filter time by up to this is fused now
};

/// Mode and missing-aid timing.
struct HealthConfig {
  double gnss_aided_timeout_s = 2.0;     ///< GNSS-aided while a position was fused within this [s]
  double heading_aided_timeout_s = 2.0;  ///< heading-only coasting while a heading was fused within this [s]
  double gnss_missing_alert_s = 5.0;     ///< alert when no valid fix arrived for this long [s]
  double heading_missing_alert_s = 3.0;
  double speed_log_missing_alert_s = 10.0;  ///< only once a speed log has been seen
  double pd_check_interval_s = 1.0;      ///< full Cholesky check of P at this period [s]
  /// When the aiding samples' time runs ahead of the filter (no IMU sample accepted: IMU silent, or its stamps
  /// behind, e.g. a backward IMU clock step) by more than this, the Navigator publishes a solution at every
  /// output instant anyway: the filter's state extrapolated at constant velocity with the covariance coasted,
  /// flagged imu_missing and invalid; 0 disables [s].
  double imu_missing_publish_s = 1.0;
};

/// All options of the filter.
struct EkfConfig {
  /// 21-state layout with gyro and accel scale factors; otherwise 15 states.
  bool estimate_scale_factors = false;
  /// Propagate P once per this interval with the accumulated transition matrix (and always before an
  /// update); 0 propagates at every IMU sample [s]. The nominal state is always propagated at IMU rate.
  /// NOTE(ekf): 50 ms (20 Hz) is ample for ship dynamics (the F quantities are integrated over the interval,
  /// Phi is second order) and keeps a 200 Hz replay above 5000x real time; tests check it against per-sample
  /// propagation.
  double covariance_interval_s = 0.05;
  bool freeze_gyro_bias = false;   ///< hold the gyro bias at its value: zero process noise, zero gain
  bool freeze_accel_bias = false;  ///< same for the accelerometer bias
  StrapdownOptions strapdown;      ///< mechanization switches (shared with nav/strapdown)
  ImuNoiseConfig imu;
  InitialSigmas initial;
  GnssAidConfig gnss;
  HeadingAidConfig heading;
  SpeedLogAidConfig speed_log;
  HullConstraintConfig hull;
  HeightAidConfig height;
  InputSanityConfig sanity;
  HealthConfig health;

  /// Empty when valid, else a message naming the first offending field, e.g. "gnss.min_sigma_m must be > 0".
  std::string validate() const;
};

}  // namespace shipnav::filters

// The YAML `filter` section (io/filter_settings.hpp): the EKF's own choices. Sensor properties (noise, lever
// arm, latency) are not repeated here; assemble_filter() takes them from the sensor sections.
#include <Eigen/Core>

#include "filters/alignment.hpp"
#include "filters/ekf_config.hpp"
#include "io/config_keys.hpp"

namespace shipnav::io::schema {

namespace {

const Unit kPpm{"ppm", 1.0, 1e6};
const Unit kPerRootSec{"1/sqrt(s)"};

/// A GNSS sigma pair [horizontal, vertical] in metres, written into a filters::GnssSigma.
void add_gnss_sigma(Keys& k, const std::string& name, double h_m, double v_m, const std::string& what,
                    Ref<filters::GnssSigma> ref) {
  KeyInfo& key = k.add(name, KeyType::kVector, "[horizontal, vertical] 1-sigma used for " + what +
                                                   " fixes that report no sigma (no GST)");
  key.unit = kMeter;
  key.range = open_closed(0.0, 1000.0);
  key.size = 2;
  key.default_value = Value{std::vector<double>{h_m, v_m}};
  key.set = [ref](Config& c, std::size_t, const Value& v) {
    const auto& h = std::get<std::vector<double>>(v);
    ref(c).horizontal_m = h[0];
    ref(c).vertical_m = h[1];
  };
  key.get = [ref](const Config& c, std::size_t) -> Value {
    const filters::GnssSigma& s = ref(const_cast<Config&>(c));
    return std::vector<double>{s.horizontal_m, s.vertical_m};
  };
}

const std::vector<std::pair<std::string, filters::BiasModel>> kBiasModels = {
    {"random_walk", filters::BiasModel::kRandomWalk},
    {"gauss_markov", filters::BiasModel::kGaussMarkov},
    {"constant", filters::BiasModel::kConstant}};

}  // namespace

void filter_keys(Keys& k) {
  k.enumeration<bool>("states", {{"15", false}, {"21", true}}, false,
                      "15: position, velocity, attitude, gyro and accel bias; 21: also gyro and accel scale factors",
                      SHIPNAV_CFG(filter.ekf.estimate_scale_factors));
  k.number("covariance_interval_ms", kMilliSec, closed(0.0, 1000.0), 50.0,
           "propagate the covariance once per interval (and before every update); 0: at every IMU sample",
           SHIPNAV_CFG(filter.ekf.covariance_interval_s));
  k.number("output_interval_s", kSec, closed(0.0, 3600.0), 0.1,
           "period of the navigation output (solutions, CSV, NMEA, DDS); 0: every IMU sample",
           SHIPNAV_CFG(filter.output_interval_s));

  Keys m = k.sub("bias_model");
  m.enumeration<filters::BiasModel>(
      "gyro", kBiasModels, filters::BiasModel::kRandomWalk,
      "random_walk: density sqrt(2/tau) x imu bias instability (+ imu bias random walk); gauss_markov: sigma = "
      "bias instability, tau = imu.noise.bias_correlation_time_s; constant: initial sigma only",
      SHIPNAV_CFG(filter.ekf.imu.gyro_bias_model));
  m.enumeration<filters::BiasModel>("accel", kBiasModels, filters::BiasModel::kRandomWalk,
                                    "as gyro, for the accelerometer bias", SHIPNAV_CFG(filter.ekf.imu.accel_bias_model));
  m.enumeration<filters::BiasModel>("scale", {{"constant", filters::BiasModel::kConstant},
                                              {"random_walk", filters::BiasModel::kRandomWalk}},
                                    filters::BiasModel::kConstant, "21 states only: scale-factor model",
                                    SHIPNAV_CFG(filter.ekf.imu.scale_model));
  m.vector<3>("gyro_scale_rw", kPerRootSec, closed(0.0, 1.0), Eigen::Vector3d::Constant(1e-7), true,
              "21 states, random_walk: gyro scale-factor random-walk density",
              SHIPNAV_CFG(filter.ekf.imu.gyro_scale_rw_rts));
  m.vector<3>("accel_scale_rw", kPerRootSec, closed(0.0, 1.0), Eigen::Vector3d::Constant(1e-7), true,
              "21 states, random_walk: accelerometer scale-factor random-walk density",
              SHIPNAV_CFG(filter.ekf.imu.accel_scale_rw_rts));

  Keys s = k.sub("initial_sigma");
  s.vector<3>("position_m", kMeter, open_closed(0.0, 1e6), Eigen::Vector3d(0.05, 0.05, 0.10), true,
              "[north, east, down] 1-sigma of the initial position (with the fix's own sigma when larger)",
              SHIPNAV_CFG(filter.ekf.initial.pos_ned_m));
  s.vector<3>("velocity_mps", kMps, open_closed(0.0, 100.0), Eigen::Vector3d::Constant(0.1), true,
              "[north, east, down] 1-sigma of the initial velocity", SHIPNAV_CFG(filter.ekf.initial.vel_ned_mps));
  s.vector<3>("attitude_deg", kDeg, open_closed(0.0, 180.0), Eigen::Vector3d(1.0, 1.0, 0.5), true,
              "attitude error about [north, east, down] (alignment may widen roll / pitch)",
              SHIPNAV_CFG(filter.ekf.initial.att_ned_rad));
  s.vector<3>("gyro_bias_dps", kDegPerSec, open_closed(0.0, 100.0), Eigen::Vector3d::Constant(0.2), true,
              "gyro bias 1-sigma before initialization (a seed from init replaces it)",
              SHIPNAV_CFG(filter.ekf.initial.gyro_bias_radps));
  s.vector<3>("accel_bias_mps2", kMps2, open_closed(0.0, 100.0), Eigen::Vector3d::Constant(0.05), true,
              "accelerometer bias 1-sigma before initialization", SHIPNAV_CFG(filter.ekf.initial.accel_bias_mps2));
  s.vector<3>("gyro_scale_ppm", kPpm, open_closed(0.0, 1e6), Eigen::Vector3d::Constant(1000.0), true,
              "21 states: gyro scale-factor 1-sigma", SHIPNAV_CFG(filter.ekf.initial.gyro_scale));
  s.vector<3>("accel_scale_ppm", kPpm, open_closed(0.0, 1e6), Eigen::Vector3d::Constant(1000.0), true,
              "21 states: accelerometer scale-factor 1-sigma", SHIPNAV_CFG(filter.ekf.initial.accel_scale));

  Keys a = k.sub("alignment");
  a.enumeration<filters::RollPitchSource>("roll_pitch",
                                          {{"level", filters::RollPitchSource::kLevel},
                                           {"given", filters::RollPitchSource::kGiven},
                                           {"averaged_specific_force", filters::RollPitchSource::kAveragedSpecificForce}},
                                          filters::RollPitchSource::kAveragedSpecificForce,
                                          "initial roll / pitch: zero, the values below, or levelling from the mean "
                                          "accelerometer output",
                                          SHIPNAV_CFG(filter.alignment.roll_pitch));
  a.number("roll_deg", kDeg, closed(-90.0, 90.0), 0.0, "roll_pitch = given", SHIPNAV_CFG(filter.alignment.roll_rad));
  a.number("pitch_deg", kDeg, closed(-90.0, 90.0), 0.0, "roll_pitch = given", SHIPNAV_CFG(filter.alignment.pitch_rad));
  a.number("averaging_window_s", kSec, open_closed(0.0, 600.0), 10.0,
           "levelling window (covers a few wave periods)", SHIPNAV_CFG(filter.alignment.averaging_window_s));
  a.number("max_aid_age_s", kSec, open_closed(0.0, 60.0), 1.0,
           "the fix and the heading must be this recent at the alignment instant",
           SHIPNAV_CFG(filter.alignment.max_aid_age_s));
  a.number("velocity_from_fixes_max_dt_s", kSec, open_closed(0.0, 60.0), 2.0,
           "difference two fixes for the velocity when the fix has none, if they are this close",
           SHIPNAV_CFG(filter.alignment.velocity_from_fixes_max_dt_s));
  a.number("leveling_sigma_deg", kDeg, open_closed(0.0, 45.0), 1.5,
           "roll / pitch 1-sigma of levelling on a moving ship", SHIPNAV_CFG(filter.alignment.leveling_sigma_rad));
  a.number("unknown_velocity_sigma_mps", kMps, open_closed(0.0, 100.0), 2.0,
           "velocity 1-sigma when no GNSS velocity could be formed",
           SHIPNAV_CFG(filter.alignment.unknown_velocity_sigma_mps));
  a.number("differenced_velocity_sigma_mps", kMps, open_closed(0.0, 100.0), 0.5,
           "velocity 1-sigma when differenced from two fixes",
           SHIPNAV_CFG(filter.alignment.differenced_velocity_sigma_mps));

  Keys g = k.sub("gnss");
  g.boolean("enabled", true, "fuse GNSS position (and velocity)", SHIPNAV_CFG(filter.ekf.gnss.enabled));
  g.boolean("use_height", true, "fuse the vertical component (the X/Y refinement turns it off)",
            SHIPNAV_CFG(filter.ekf.gnss.use_height));
  g.boolean("use_velocity", true, "fuse the fix's NED velocity when it has one", SHIPNAV_CFG(filter.ekf.gnss.use_velocity));
  g.boolean("use_reported_sigma", true, "take R from the fix's reported sigma (GST) when present",
            SHIPNAV_CFG(filter.ekf.gnss.use_reported_sigma));
  g.number("reported_sigma_scale", kNoUnit, open_closed(0.0, 100.0), 1.0, "multiplies reported sigmas",
           SHIPNAV_CFG(filter.ekf.gnss.reported_sigma_scale));
  g.number("min_sigma_m", kMeter, open_closed(0.0, 100.0), 0.005, "floor on any position sigma",
           SHIPNAV_CFG(filter.ekf.gnss.min_sigma_m));
  add_gnss_sigma(g, "sigma_rtk_fixed_m", 0.02, 0.05, "RTK fixed (quality 4)", SHIPNAV_CFG(filter.ekf.gnss.sigma_rtk_fixed));
  add_gnss_sigma(g, "sigma_rtk_float_m", 0.3, 0.6, "RTK float (quality 5)", SHIPNAV_CFG(filter.ekf.gnss.sigma_rtk_float));
  add_gnss_sigma(g, "sigma_ppp_m", 0.1, 0.2, "PPP", SHIPNAV_CFG(filter.ekf.gnss.sigma_ppp));
  add_gnss_sigma(g, "sigma_differential_m", 0.7, 1.5, "differential / SBAS (quality 2)",
                 SHIPNAV_CFG(filter.ekf.gnss.sigma_differential));
  add_gnss_sigma(g, "sigma_autonomous_m", 2.5, 5.0, "autonomous (quality 1)", SHIPNAV_CFG(filter.ekf.gnss.sigma_autonomous));
  add_gnss_sigma(g, "sigma_other_m", 2.5, 5.0, "other-quality", SHIPNAV_CFG(filter.ekf.gnss.sigma_other));
  g.number("sigma_velocity_mps", kMps, open_closed(0.0, 100.0), 0.05, "velocity 1-sigma when the fix reports none",
           SHIPNAV_CFG(filter.ekf.gnss.sigma_velocity_mps));
  g.number("min_sigma_velocity_mps", kMps, open_closed(0.0, 100.0), 0.005, "floor on any velocity sigma",
           SHIPNAV_CFG(filter.ekf.gnss.min_sigma_velocity_mps));
  g.number("gate_probability_position", kNoUnit, Range{0.5, 1.0, true, true}, 0.999,
           "chi-square gate of the position innovation (dof 2 or 3)", SHIPNAV_CFG(filter.ekf.gnss.gate_probability_pos));
  g.number("gate_probability_velocity", kNoUnit, Range{0.5, 1.0, true, true}, 0.999,
           "chi-square gate of the velocity innovation (dof 3)", SHIPNAV_CFG(filter.ekf.gnss.gate_probability_vel));
  g.boolean("reset_enabled", true, "act on a streak of rejections while GNSS is healthy (see inconsistency_policy)",
            SHIPNAV_CFG(filter.ekf.gnss.reset_enabled));
  g.integer("reset_min_rejections", closed(1, 100000), 5, "consecutive position rejections before a streak counts",
            SHIPNAV_CFG(filter.ekf.gnss.reset_min_rejections));
  g.number("reset_min_duration_s", kSec, open_closed(0.0, 3600.0), 5.0, "... spanning at least this long",
           SHIPNAV_CFG(filter.ekf.gnss.reset_min_duration_s));
  g.enumeration<filters::GnssInconsistencyPolicy>(
      "inconsistency_policy", {{"reset", filters::GnssInconsistencyPolicy::kReset}, {"coast", filters::GnssInconsistencyPolicy::kCoast}},
      filters::GnssInconsistencyPolicy::kReset,
      "steady inconsistency (jump, drift after an outage): reset to GNSS with inflated covariance, or keep coasting",
      SHIPNAV_CFG(filter.ekf.gnss.inconsistency_policy));
  g.number("reset_max_innovation_rate_floor_mps", kMps, closed(0.0, 100.0), 0.1,
           "a streak whose innovation changes faster than max(this, factor x its predicted sigma) is a drag "
           "(spoofing suspected), never followed (2 x the RTK Doppler velocity sigma)",
           SHIPNAV_CFG(filter.ekf.gnss.reset_max_innovation_rate_floor_mps));
  g.number("reset_innovation_rate_sigma_factor", kNoUnit, closed(0.0, 100.0), 3.0,
           "factor x the predicted sigma of the innovation rate (INS velocity sigma and differenced fix noise); "
           "3: false alarm exp(-9) per epoch",
           SHIPNAV_CFG(filter.ekf.gnss.reset_innovation_rate_sigma_factor));
  g.number("spoof_hold_s", kSec, closed(0.0, 86400.0), 60.0, "after a spoofing classification, GNSS is not fused this long",
           SHIPNAV_CFG(filter.ekf.gnss.spoof_hold_s));
  g.number("reset_sigma_inflation", kNoUnit, closed(1.0, 1000.0), 3.0, "reset position sigma = inflation x fix sigma",
           SHIPNAV_CFG(filter.ekf.gnss.reset_sigma_inflation));
  g.number("reset_velocity_sigma_mps", kMps, open_closed(0.0, 100.0), 0.5,
           "velocity sigma after a reset without GNSS velocity", SHIPNAV_CFG(filter.ekf.gnss.reset_velocity_sigma_mps));
  g.number("spoof_min_aided_s", kSec, closed(0.0, 86400.0), 60.0,
           "no spoofing classification before GNSS has been fused this long since initialization (an early "
           "inconsistency is the alignment's: reset)",
           SHIPNAV_CFG(filter.ekf.gnss.spoof_min_aided_s));
  g.number("early_reset_tilt_sigma_deg", kDeg, open_closed(0.0, 45.0), 5.0,
           "a reset in that early phase raises the roll / pitch sigma to at least this",
           SHIPNAV_CFG(filter.ekf.gnss.early_reset_tilt_sigma_rad));

  Keys h = k.sub("heading");
  h.boolean("enabled", true, "fuse the gyrocompass heading (sigma and latency from the gyrocompass section)",
            SHIPNAV_CFG(filter.ekf.heading.enabled));
  h.number("gate_probability", kNoUnit, Range{0.5, 1.0, true, true}, 0.999, "chi-square gate (dof 1)",
           SHIPNAV_CFG(filter.ekf.heading.gate_probability));
  h.boolean("accept_magnetic", false, "fuse magnetic headings too (rejected and counted otherwise)",
            SHIPNAV_CFG(filter.ekf.heading.accept_magnetic));
  h.number("stale_after_s", kSec, closed(0.0, 3600.0), 3.0, "an unchanged heading for this long is stuck; 0: off",
           SHIPNAV_CFG(filter.ekf.heading.stale_after_s));

  Keys l = k.sub("speed_log");
  l.vector<3>("lever_arm_m", kMeter, closed(-500.0, 500.0), Eigen::Vector3d::Zero(), false,
              "IMU -> log transducer, body FRD (fused when speed_log.enabled; sigma from speed_log.sigma_mps)",
              SHIPNAV_CFG(filter.ekf.speed_log.lever_arm_b_m));
  l.boolean("use_water_referenced", false, "fuse through-water samples (rejected and counted otherwise)",
            SHIPNAV_CFG(filter.ekf.speed_log.use_water_referenced));
  l.number("sigma_water_mps", kMps, open_closed(0.0, 100.0), 0.5, "1-sigma of through-water samples (unknown current)",
           SHIPNAV_CFG(filter.ekf.speed_log.sigma_water_mps));
  l.boolean("use_transverse", false, "also fuse the transverse component", SHIPNAV_CFG(filter.ekf.speed_log.use_transverse));
  l.number("gate_probability", kNoUnit, Range{0.5, 1.0, true, true}, 0.999, "chi-square gate",
           SHIPNAV_CFG(filter.ekf.speed_log.gate_probability));

  Keys u = k.sub("hull");
  u.boolean("lateral", false, "zero lateral hull velocity pseudo-measurement", SHIPNAV_CFG(filter.ekf.hull.lateral));
  u.boolean("vertical", false, "zero vertical hull velocity pseudo-measurement", SHIPNAV_CFG(filter.ekf.hull.vertical));
  u.vector<3>("reference_point_m", kMeter, closed(-500.0, 500.0), Eigen::Vector3d::Zero(), false,
              "IMU -> hull reference point, body FRD", SHIPNAV_CFG(filter.ekf.hull.reference_point_b_m));
  u.number("sigma_lateral_mps", kMps, open_closed(0.0, 100.0), 0.5, "sway / leeway allowance",
           SHIPNAV_CFG(filter.ekf.hull.sigma_lateral_mps));
  u.number("sigma_vertical_mps", kMps, open_closed(0.0, 100.0), 0.5, "heave allowance",
           SHIPNAV_CFG(filter.ekf.hull.sigma_vertical_mps));
  u.number("interval_s", kSec, open_closed(0.0, 3600.0), 1.0, "one pseudo-measurement per interval",
           SHIPNAV_CFG(filter.ekf.hull.interval_s));
  u.boolean("only_without_gnss", true, "apply only while GNSS is not being fused",
            SHIPNAV_CFG(filter.ekf.hull.only_without_gnss));
  u.number("gate_probability", kNoUnit, Range{0.5, 1.0, true, true}, 0.999, "chi-square gate",
           SHIPNAV_CFG(filter.ekf.hull.gate_probability));

  Keys e = k.sub("height");
  e.boolean("enabled", true, "fuse external height samples (API push)", SHIPNAV_CFG(filter.ekf.height.enabled));
  e.number("gate_probability", kNoUnit, Range{0.5, 1.0, true, true}, 0.999, "chi-square gate",
           SHIPNAV_CFG(filter.ekf.height.gate_probability));

  Keys z = k.sub("sanity");
  z.number("max_gyro_dps", kDegPerSec, open_closed(0.0, 1e5), 500.0, "an IMU rate above this is absurd (rejected)",
           SHIPNAV_CFG(filter.ekf.sanity.max_gyro_radps));
  z.number("max_accel_mps2", kMps2, open_closed(0.0, 1e5), 200.0, "a specific force above this is absurd",
           SHIPNAV_CFG(filter.ekf.sanity.max_accel_mps2));
  z.number("accel_full_scale_mps2", kMps2, closed(0.0, 1e5), 16.0 * 9.80665,
           "an accelerometer component at 99.5 % of this is clipped: not used, imu_saturated (16 g); 0: off",
           SHIPNAV_CFG(filter.ekf.sanity.accel_full_scale_mps2));
  z.number("gyro_full_scale_dps", kDegPerSec, closed(0.0, 1e5), 2000.0,
           "a gyro component at 99.5 % of this is clipped: not used, imu_saturated; 0: off",
           SHIPNAV_CFG(filter.ekf.sanity.gyro_full_scale_radps));
  z.number("imu_gap_warn_ms", kMilliSec, open_closed(0.0, 1000.0), 100.0, "an IMU interval longer than this is a gap",
           SHIPNAV_CFG(filter.ekf.sanity.imu_gap_warn_s));
  z.number("imu_gap_fail_s", kSec, closed(1.0, 1e6), 10.0, "longer: IMU failure, the integration restarts",
           SHIPNAV_CFG(filter.ekf.sanity.imu_gap_fail_s));
  z.number("max_speed_mps", kMps, open_closed(0.0, 1000.0), 51.4, "GNSS / log speeds above this are absurd",
           SHIPNAV_CFG(filter.ekf.sanity.max_speed_mps));
  z.number("min_height_m", kMeter, closed_open(-1e5, 0.0), -1000.0, "GNSS heights below this are absurd",
           SHIPNAV_CFG(filter.ekf.sanity.min_height_m));
  z.number("max_height_m", kMeter, open_closed(0.0, 1e6), 20000.0, "GNSS heights above this are absurd",
           SHIPNAV_CFG(filter.ekf.sanity.max_height_m));
  z.number("late_tolerance_ms", kMilliSec, closed(0.0, 1e5), 20.0,
           "a measurement older than the filter time by up to this is fused now; older: rejected as late",
           SHIPNAV_CFG(filter.ekf.sanity.late_tolerance_s));

  Keys t = k.sub("health");
  t.number("gnss_aided_timeout_s", kSec, open_closed(0.0, 3600.0), 2.0, "GNSS-aided while a position was fused within this",
           SHIPNAV_CFG(filter.ekf.health.gnss_aided_timeout_s));
  t.number("heading_aided_timeout_s", kSec, open_closed(0.0, 3600.0), 2.0,
           "heading-only coasting while a heading was fused within this",
           SHIPNAV_CFG(filter.ekf.health.heading_aided_timeout_s));
  t.number("gnss_missing_alert_s", kSec, open_closed(0.0, 86400.0), 5.0, "alert when no valid fix arrived for this long",
           SHIPNAV_CFG(filter.ekf.health.gnss_missing_alert_s));
  t.number("heading_missing_alert_s", kSec, open_closed(0.0, 86400.0), 3.0, "alert when no heading arrived for this long",
           SHIPNAV_CFG(filter.ekf.health.heading_missing_alert_s));
  t.number("speed_log_missing_alert_s", kSec, open_closed(0.0, 86400.0), 10.0,
           "alert when the speed log (once seen) is silent this long", SHIPNAV_CFG(filter.ekf.health.speed_log_missing_alert_s));
  t.number("pd_check_interval_s", kSec, open_closed(0.0, 3600.0), 1.0, "full Cholesky check of the covariance",
           SHIPNAV_CFG(filter.ekf.health.pd_check_interval_s));
  t.number("imu_missing_publish_s", kSec, closed(0.0, 3600.0), 1.0,
           "aiding time ahead of the IMU by more than this: solutions published anyway (extrapolated, imu_missing, "
           "invalid); 0: off",
           SHIPNAV_CFG(filter.ekf.health.imu_missing_publish_s));

  Keys x = k.sub("mechanization");
  x.boolean("earth_rate", true, "include the Earth rate (attitude, Coriolis)", SHIPNAV_CFG(filter.ekf.strapdown.earth_rate));
  x.boolean("transport_rate", true, "include the transport rate", SHIPNAV_CFG(filter.ekf.strapdown.transport_rate));
  x.boolean("coning", true, "coning compensation of the attitude increment", SHIPNAV_CFG(filter.ekf.strapdown.coning));
  x.boolean("sculling", true, "sculling and rotation compensation of the velocity increment",
            SHIPNAV_CFG(filter.ekf.strapdown.sculling));
}

}  // namespace shipnav::io::schema

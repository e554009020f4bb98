#include "filters/ekf_config.hpp"

#include <cmath>
#include <sstream>

namespace shipnav::filters {

const char* to_string(BiasModel m) {
  switch (m) {
    case BiasModel::kConstant: return "constant";
    case BiasModel::kRandomWalk: return "random_walk";
    case BiasModel::kGaussMarkov: return "gauss_markov";
  }
  return "unknown";
}

const char* to_string(GnssInconsistencyPolicy p) {
  switch (p) {
    case GnssInconsistencyPolicy::kReset: return "reset";
    case GnssInconsistencyPolicy::kCoast: return "coast";
  }
  return "unknown";
}

namespace {

// Small helpers that return a message naming the field, or empty.
std::string need_finite_nonneg(const char* name, const Eigen::Vector3d& v) {
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(v[i]) || v[i] < 0.0) {
      std::ostringstream s;
      s << name << "[" << i << "] must be finite and >= 0 (got " << v[i] << ")";
      return s.str();
    }
  }
  return {};
}
std::string need_finite_pos(const char* name, const Eigen::Vector3d& v) {
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(v[i]) || v[i] <= 0.0) {
      std::ostringstream s;
      s << name << "[" << i << "] must be finite and > 0 (got " << v[i] << ")";
      return s.str();
    }
  }
  return {};
}
std::string need_finite(const char* name, const Eigen::Vector3d& v) {
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(v[i])) {
      std::ostringstream s;
      s << name << "[" << i << "] must be finite";
      return s.str();
    }
  }
  return {};
}
std::string need_pos(const char* name, double v) {
  if (!std::isfinite(v) || v <= 0.0) {
    std::ostringstream s;
    s << name << " must be finite and > 0 (got " << v << ")";
    return s.str();
  }
  return {};
}
std::string need_nonneg(const char* name, double v) {
  if (!std::isfinite(v) || v < 0.0) {
    std::ostringstream s;
    s << name << " must be finite and >= 0 (got " << v << ")";
    return s.str();
  }
  return {};
}
std::string need_prob(const char* name, double p) {
  if (!std::isfinite(p) || p <= 0.5 || p >= 1.0) {
    std::ostringstream s;
    s << name << " must be a probability in (0.5, 1) (got " << p << ")";
    return s.str();
  }
  return {};
}
std::string need_sigma(const char* name, const GnssSigma& g) {
  std::string e = need_pos((std::string(name) + ".horizontal_m").c_str(), g.horizontal_m);
  if (!e.empty()) return e;
  return need_pos((std::string(name) + ".vertical_m").c_str(), g.vertical_m);
}

}  // namespace

std::string EkfConfig::validate() const {
  std::string e;
#define SHIPNAV_CHECK(expr) \
  do {                      \
    e = (expr);             \
    if (!e.empty()) return e; \
  } while (false)

  SHIPNAV_CHECK(need_nonneg("covariance_interval_s", covariance_interval_s));
  if (covariance_interval_s > 1.0) return "covariance_interval_s must be <= 1 s";

  SHIPNAV_CHECK(need_finite_nonneg("imu.gyro_arw_rad_rts", imu.gyro_arw_rad_rts));
  SHIPNAV_CHECK(need_finite_nonneg("imu.accel_vrw_mps_rts", imu.accel_vrw_mps_rts));
  SHIPNAV_CHECK(need_finite_nonneg("imu.gyro_bias_sigma_radps", imu.gyro_bias_sigma_radps));
  SHIPNAV_CHECK(need_finite_nonneg("imu.gyro_bias_rw_radps_rts", imu.gyro_bias_rw_radps_rts));
  SHIPNAV_CHECK(need_pos("imu.gyro_bias_tau_s", imu.gyro_bias_tau_s));
  SHIPNAV_CHECK(need_finite_nonneg("imu.accel_bias_sigma_mps2", imu.accel_bias_sigma_mps2));
  SHIPNAV_CHECK(need_finite_nonneg("imu.accel_bias_rw_mps2_rts", imu.accel_bias_rw_mps2_rts));
  SHIPNAV_CHECK(need_pos("imu.accel_bias_tau_s", imu.accel_bias_tau_s));
  SHIPNAV_CHECK(need_finite_nonneg("imu.gyro_scale_rw_rts", imu.gyro_scale_rw_rts));
  SHIPNAV_CHECK(need_finite_nonneg("imu.accel_scale_rw_rts", imu.accel_scale_rw_rts));
  if (imu.scale_model == BiasModel::kGaussMarkov) return "imu.scale_model must be constant or random_walk";

  SHIPNAV_CHECK(need_finite_pos("initial.pos_ned_m", initial.pos_ned_m));
  SHIPNAV_CHECK(need_finite_pos("initial.vel_ned_mps", initial.vel_ned_mps));
  SHIPNAV_CHECK(need_finite_pos("initial.att_ned_rad", initial.att_ned_rad));
  SHIPNAV_CHECK(need_finite_pos("initial.gyro_bias_radps", initial.gyro_bias_radps));
  SHIPNAV_CHECK(need_finite_pos("initial.accel_bias_mps2", initial.accel_bias_mps2));
  SHIPNAV_CHECK(need_finite_pos("initial.gyro_scale", initial.gyro_scale));
  SHIPNAV_CHECK(need_finite_pos("initial.accel_scale", initial.accel_scale));
  for (int i = 0; i < 3; ++i) {
    if (initial.att_ned_rad[i] > 3.2) return "initial.att_ned_rad must be <= pi (small-angle error state)";
  }

  SHIPNAV_CHECK(need_finite("gnss.lever_arm_b_m", gnss.lever_arm_b_m));
  if (gnss.lever_arm_b_m.lpNorm<Eigen::Infinity>() > 500.0) return "gnss.lever_arm_b_m has a component beyond 500 m";
  SHIPNAV_CHECK(need_pos("gnss.reported_sigma_scale", gnss.reported_sigma_scale));
  SHIPNAV_CHECK(need_pos("gnss.min_sigma_m", gnss.min_sigma_m));
  SHIPNAV_CHECK(need_sigma("gnss.sigma_rtk_fixed", gnss.sigma_rtk_fixed));
  SHIPNAV_CHECK(need_sigma("gnss.sigma_rtk_float", gnss.sigma_rtk_float));
  SHIPNAV_CHECK(need_sigma("gnss.sigma_ppp", gnss.sigma_ppp));
  SHIPNAV_CHECK(need_sigma("gnss.sigma_differential", gnss.sigma_differential));
  SHIPNAV_CHECK(need_sigma("gnss.sigma_autonomous", gnss.sigma_autonomous));
  SHIPNAV_CHECK(need_sigma("gnss.sigma_other", gnss.sigma_other));
  SHIPNAV_CHECK(need_pos("gnss.sigma_velocity_mps", gnss.sigma_velocity_mps));
  SHIPNAV_CHECK(need_pos("gnss.min_sigma_velocity_mps", gnss.min_sigma_velocity_mps));
  SHIPNAV_CHECK(need_prob("gnss.gate_probability_pos", gnss.gate_probability_pos));
  SHIPNAV_CHECK(need_prob("gnss.gate_probability_vel", gnss.gate_probability_vel));
  if (gnss.reset_min_rejections < 1) return "gnss.reset_min_rejections must be >= 1";
  SHIPNAV_CHECK(need_nonneg("gnss.reset_min_duration_s", gnss.reset_min_duration_s));
  SHIPNAV_CHECK(need_nonneg("gnss.reset_max_innovation_rate_floor_mps", gnss.reset_max_innovation_rate_floor_mps));
  SHIPNAV_CHECK(need_nonneg("gnss.reset_innovation_rate_sigma_factor", gnss.reset_innovation_rate_sigma_factor));
  SHIPNAV_CHECK(need_pos("gnss.reset_sigma_inflation", gnss.reset_sigma_inflation));
  SHIPNAV_CHECK(need_nonneg("gnss.spoof_hold_s", gnss.spoof_hold_s));
  SHIPNAV_CHECK(need_pos("gnss.reset_velocity_sigma_mps", gnss.reset_velocity_sigma_mps));
  SHIPNAV_CHECK(need_nonneg("gnss.spoof_min_aided_s", gnss.spoof_min_aided_s));
  SHIPNAV_CHECK(need_pos("gnss.early_reset_tilt_sigma_rad", gnss.early_reset_tilt_sigma_rad));

  SHIPNAV_CHECK(need_pos("heading.sigma_rad", heading.sigma_rad));
  SHIPNAV_CHECK(need_nonneg("heading.latency_s", heading.latency_s));
  if (heading.latency_s > 1.0) return "heading.latency_s must be <= 1 s (attitude history length)";
  SHIPNAV_CHECK(need_prob("heading.gate_probability", heading.gate_probability));
  SHIPNAV_CHECK(need_nonneg("heading.stale_after_s", heading.stale_after_s));

  SHIPNAV_CHECK(need_finite("speed_log.lever_arm_b_m", speed_log.lever_arm_b_m));
  SHIPNAV_CHECK(need_pos("speed_log.sigma_mps", speed_log.sigma_mps));
  SHIPNAV_CHECK(need_pos("speed_log.sigma_water_mps", speed_log.sigma_water_mps));
  SHIPNAV_CHECK(need_prob("speed_log.gate_probability", speed_log.gate_probability));

  SHIPNAV_CHECK(need_finite("hull.reference_point_b_m", hull.reference_point_b_m));
  SHIPNAV_CHECK(need_pos("hull.sigma_lateral_mps", hull.sigma_lateral_mps));
  SHIPNAV_CHECK(need_pos("hull.sigma_vertical_mps", hull.sigma_vertical_mps));
  SHIPNAV_CHECK(need_pos("hull.interval_s", hull.interval_s));
  SHIPNAV_CHECK(need_prob("hull.gate_probability", hull.gate_probability));

  SHIPNAV_CHECK(need_prob("height.gate_probability", height.gate_probability));
  SHIPNAV_CHECK(need_pos("sanity.max_gyro_radps", sanity.max_gyro_radps));
  SHIPNAV_CHECK(need_pos("sanity.max_accel_mps2", sanity.max_accel_mps2));
  SHIPNAV_CHECK(need_nonneg("sanity.accel_full_scale_mps2", sanity.accel_full_scale_mps2));
  SHIPNAV_CHECK(need_nonneg("sanity.gyro_full_scale_radps", sanity.gyro_full_scale_radps));
  SHIPNAV_CHECK(need_pos("sanity.imu_gap_warn_s", sanity.imu_gap_warn_s));
  SHIPNAV_CHECK(need_pos("sanity.imu_gap_fail_s", sanity.imu_gap_fail_s));
  if (sanity.imu_gap_fail_s < sanity.imu_gap_warn_s) return "sanity.imu_gap_fail_s must be >= imu_gap_warn_s";
  SHIPNAV_CHECK(need_pos("sanity.max_speed_mps", sanity.max_speed_mps));
  if (!(sanity.min_height_m < sanity.max_height_m)) return "sanity.min_height_m must be < sanity.max_height_m";
  SHIPNAV_CHECK(need_nonneg("sanity.late_tolerance_s", sanity.late_tolerance_s));

  SHIPNAV_CHECK(need_pos("health.gnss_aided_timeout_s", health.gnss_aided_timeout_s));
  SHIPNAV_CHECK(need_pos("health.heading_aided_timeout_s", health.heading_aided_timeout_s));
  SHIPNAV_CHECK(need_pos("health.gnss_missing_alert_s", health.gnss_missing_alert_s));
  SHIPNAV_CHECK(need_pos("health.heading_missing_alert_s", health.heading_missing_alert_s));
  SHIPNAV_CHECK(need_pos("health.speed_log_missing_alert_s", health.speed_log_missing_alert_s));
  SHIPNAV_CHECK(need_pos("health.pd_check_interval_s", health.pd_check_interval_s));
  SHIPNAV_CHECK(need_nonneg("health.imu_missing_publish_s", health.imu_missing_publish_s));
#undef SHIPNAV_CHECK
  return {};
}

}  // namespace shipnav::filters

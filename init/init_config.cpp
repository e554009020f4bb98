#include "init/init_config.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace shipnav::init {

const char* to_string(AttitudeSource s) {
  switch (s) {
    case AttitudeSource::kEkfFrozenBias: return "ekf_frozen_bias";
    case AttitudeSource::kExternal: return "external";
    case AttitudeSource::kLevelling: return "levelling";
  }
  return "?";
}

const char* to_string(TimeAlignmentMode m) {
  switch (m) {
    case TimeAlignmentMode::kEstimate: return "estimate";
    case TimeAlignmentMode::kGiven: return "given";
  }
  return "?";
}

const char* to_string(ImuResampling r) {
  switch (r) {
    case ImuResampling::kMatchTg: return "match_tg";
    case ImuResampling::kCellAverage: return "cell_average";
    case ImuResampling::kInterpolate: return "interpolate";
  }
  return "?";
}

const char* to_string(MotionCheckPolicy p) {
  switch (p) {
    case MotionCheckPolicy::kError: return "error";
    case MotionCheckPolicy::kWarn: return "warn";
    case MotionCheckPolicy::kOff: return "off";
  }
  return "?";
}

namespace {

std::string num(double v) {
  std::ostringstream o;
  o.precision(10);
  o << v;
  return o.str();
}

[[noreturn]] void bad(const std::string& field, const std::string& what) {
  throw std::invalid_argument("init." + field + ": " + what);
}

void finite_at_least(const std::string& field, double v, double lo, bool open = false) {
  if (!std::isfinite(v) || v < lo || (open && v == lo)) {
    bad(field, num(v) + " must be " + (open ? "> " : ">= ") + num(lo));
  }
}

}  // namespace

void InitConfig::validate() const {
  if (strategy.empty()) bad("strategy", "must name a registered strategy");
  for (const auto& [key, value] : params) {
    if (key.empty()) bad("params", "a parameter has an empty name");
  }
  for (std::size_t i = 0; i < plugin_paths.size(); ++i) {
    if (plugin_paths[i].empty()) bad("plugin_paths[" + std::to_string(i) + "]", "empty path");
  }
  for (std::size_t i = 0; i < compare.size(); ++i) {
    if (compare[i].empty()) bad("compare[" + std::to_string(i) + "]", "empty strategy name");
  }

  finite_at_least("window.start_s", window.start_s, 0.0);
  finite_at_least("window.min_length_s", window.min_length_s, kMinWindowFloor_s);
  if (!std::isfinite(window.length_s) || window.length_s < window.min_length_s) {
    bad("window.length_s", num(window.length_s) + " s is below the minimum window of " + num(window.min_length_s) +
                               " s (window.min_length_s; METHOD.md Q16: bias windows >= 400 s)");
  }

  finite_at_least("motion.min_mean_speed_mps", motion.min_mean_speed_mps, 0.0);
  finite_at_least("motion.min_track_length_m", motion.min_track_length_m, 0.0);
  finite_at_least("motion.min_rate_rms_radps", motion.min_rate_rms_radps, 0.0);

  finite_at_least("levelling.window_s", levelling.window_s, 0.0, true);
  finite_at_least("ekf_pass.output_interval_s", ekf_pass.output_interval_s, 0.0, true);
  if (ekf_pass.output_interval_s > 1.0) bad("ekf_pass.output_interval_s", "must be <= 1 s (roll/pitch rate)");

  try {
    TgSampledOptions t = tg;
    t.lever_arm_b.setZero();
    t.validate();
  } catch (const std::invalid_argument& e) {
    bad("tg", e.what());
  }

  const TimeAlignmentOptions& ta = time_alignment;
  for (const auto& [name, v] : {std::pair<const char*, double>{"gnss_offset_s", ta.gnss_offset_s},
                                {"heading_offset_s", ta.heading_offset_s},
                                {"external_attitude_offset_s", ta.external_attitude_offset_s}}) {
    if (!std::isfinite(v) || std::abs(v) > 10.0) bad(std::string("time_alignment.") + name, "must be in [-10, 10] s");
  }
  if (!std::isfinite(ta.max_lag_s) || ta.max_lag_s <= 0.0 || ta.max_lag_s > 10.0) {
    bad("time_alignment.max_lag_s", num(ta.max_lag_s) + " must be in (0, 10] s");
  }
  if (!std::isfinite(ta.min_correlation) || ta.min_correlation < 0.0 || ta.min_correlation > 1.0) {
    bad("time_alignment.min_correlation", "must be in [0, 1]");
  }

  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(seed.prior_gyro_bias_radps[i]) || !std::isfinite(seed.prior_accel_bias_mps2[i])) {
      bad("seed.prior", "biases must be finite");
    }
    if (!(seed.prior_gyro_sigma_radps[i] > 0.0) || !(seed.prior_accel_sigma_mps2[i] > 0.0) ||
        !std::isfinite(seed.prior_gyro_sigma_radps[i]) || !std::isfinite(seed.prior_accel_sigma_mps2[i])) {
      bad("seed.prior_sigma", "sigmas must be finite and > 0");
    }
  }
  finite_at_least("seed.min_gyro_sigma_radps", seed.min_gyro_sigma_radps, 0.0, true);
  finite_at_least("seed.min_accel_sigma_mps2", seed.min_accel_sigma_mps2, 0.0, true);
}

}  // namespace shipnav::init

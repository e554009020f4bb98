// The YAML `init` section (init/init_config.hpp): the bias initialization framework. Strategy parameters are
// free-form (`init.params`, read and validated by the strategy); `init.xy` belongs to the X/Y refinement.
#include <Eigen/Core>

#include "init/init_config.hpp"
#include "io/config_keys.hpp"
#include "nav/tg_sampled.hpp"

namespace shipnav::io::schema {

namespace {

const Unit kDegPerSecUnit{"deg/s", kDegToRad, 1.0};

/// One TG smoothing group (position or attitude channels) under `k`.
void add_smoothing(Keys k, const std::string& what, Ref<TgSmoothingOptions> ref) {
  k.enumeration<TgSmoothingMethod>(
      "method",
      {{"butterworth", TgSmoothingMethod::kButterworth},
       {"savitzky_golay", TgSmoothingMethod::kSavitzkyGolay},
       {"none", TgSmoothingMethod::kNone}},
      TgSmoothingMethod::kButterworth,
      "smoother of the " + what + " channels before differentiation (METHOD.md 4.2): zero-phase Butterworth, "
      "Savitzky-Golay, or interpolation only",
      [ref](Config& c) -> auto& { return ref(c).method; });
  k.integer("butterworth_order", closed(1, 20), 4, "order of one pass of the zero-phase Butterworth",
            [ref](Config& c) -> auto& { return ref(c).butterworth_order; });
  k.number("cutoff_hz", kHz, open_closed(0.0, 100.0), 1.0,
           "-3 dB cutoff of one Butterworth pass (< output_rate_hz / 2)",
           [ref](Config& c) -> auto& { return ref(c).cutoff_hz; });
  k.number("savgol_window_s", kSec, open_closed(0.0, 600.0), 2.0, "Savitzky-Golay window length",
           [ref](Config& c) -> auto& { return ref(c).savgol_window_s; });
  k.integer("savgol_polyorder", closed(2, 10), 3, "Savitzky-Golay polynomial order (>= 2: second derivatives)",
            [ref](Config& c) -> auto& { return ref(c).savgol_polyorder; });
}

}  // namespace

void init_keys(Keys& k) {
  k.text("strategy", "butterworth",
         "bias strategy (registry name): mean, median, ncc, least_squares, fft, butterworth, none, static, ekf, or one "
         "from a plugin library (METHOD.md Q17: butterworth)",
         SHIPNAV_CFG(init.strategy));
  k.string_map("params", "parameters of the selected strategy, name: value (e.g. {cutoff_hz: 0.1}); unknown names "
                         "are an error of the strategy",
               SHIPNAV_CFG(init.params));
  auto plugins = k.list<std::string>("plugin_paths", "shared libraries with more strategies, loaded with dlopen",
                                     SHIPNAV_CFG(init.plugin_paths));
  plugins.text("path", std::nullopt, "path of the shared library", [](std::string& e) -> std::string& { return e; });
  KeyInfo& cmp = k.add("compare", KeyType::kString,
                       "strategies run by --compare-all, comma-separated; empty: every registered strategy");
  cmp.default_value = Value{std::string()};
  cmp.set = [](Config& c, std::size_t, const Value& v) {
    c.init.compare.clear();
    const std::string& s = std::get<std::string>(v);
    std::size_t start = 0;
    while (start <= s.size()) {
      const std::size_t comma = s.find(',', start);
      std::string name = s.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
      const auto b = name.find_first_not_of(" \t");
      const auto e = name.find_last_not_of(" \t");
      name = b == std::string::npos ? std::string() : name.substr(b, e - b + 1);
      if (!name.empty()) c.init.compare.push_back(name);
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
  };
  cmp.get = [](const Config& c, std::size_t) -> Value {
    std::string out;
    for (const auto& n : c.init.compare) out += (out.empty() ? "" : ", ") + n;
    return out;
  };

  Keys w = k.sub("window");
  w.number("start_s", kSec, closed(0.0, 1e7), 0.0, "window start after the first IMU sample",
           SHIPNAV_CFG(init.window.start_s));
  w.number("length_s", kSec, closed(init::kMinWindowFloor_s, 1e6), 1800.0,
           "window length (METHOD.md Q16: 30 min); must be >= min_length_s", SHIPNAV_CFG(init.window.length_s));
  w.number("min_length_s", kSec, closed(init::kMinWindowFloor_s, 1e6), 400.0,
           "shortest window accepted, as configured and after clipping to the data (METHOD.md Q16 / P3: 400 s)",
           SHIPNAV_CFG(init.window.min_length_s));
  w.boolean("clip_to_data", true, "shorten a window that reaches past the data (warning) instead of failing",
            SHIPNAV_CFG(init.window.clip_to_data));

  Keys m = k.sub("motion");
  m.enumeration<init::MotionCheckPolicy>(
      "policy",
      {{"error", init::MotionCheckPolicy::kError},
       {"warn", init::MotionCheckPolicy::kWarn},
       {"off", init::MotionCheckPolicy::kOff}},
      init::MotionCheckPolicy::kError, "what a ship that did not move enough does to the initialization",
      SHIPNAV_CFG(init.motion.policy));
  m.number("min_mean_speed_mps", kMps, closed(0.0, 50.0), 0.5, "minimum mean speed over ground in the window",
           SHIPNAV_CFG(init.motion.min_mean_speed_mps));
  m.number("min_track_length_m", kMeter, closed(0.0, 1e7), 300.0, "minimum distance travelled in the window",
           SHIPNAV_CFG(init.motion.min_track_length_m));
  m.number("min_rate_rms_dps", kDegPerSecUnit, closed(0.0, 100.0), 0.0,
           "minimum RMS body rate (waves, turns) of the TG trajectory; 0: not checked",
           SHIPNAV_CFG(init.motion.min_rate_rms_radps));

  k.enumeration<init::AttitudeSource>(
      "attitude_source",
      {{"ekf_frozen_bias", init::AttitudeSource::kEkfFrozenBias},
       {"external", init::AttitudeSource::kExternal},
       {"levelling", init::AttitudeSource::kLevelling}},
      init::AttitudeSource::kEkfFrozenBias,
      "roll/pitch of the TG (METHOD.md Q1): EKF pass with biases frozen at the prior, an external stream (PASHR), "
      "or accelerometer levelling",
      SHIPNAV_CFG(init.attitude_source));
  k.sub("levelling").number("window_s", kSec, open_closed(0.0, 600.0), 10.0,
                            "averaging window of the specific force (attitude_source levelling)",
                            SHIPNAV_CFG(init.levelling.window_s));
  k.sub("ekf_pass").number("output_interval_s", kSec, open_closed(0.0, 1.0), 0.1,
                           "roll/pitch sample period of the EKF pass (attitude_source ekf_frozen_bias)",
                           SHIPNAV_CFG(init.ekf_pass.output_interval_s));
  k.sub("ekf_pass").boolean("freeze_gyro_bias", false,
                            "hold the gyro bias at the prior in the EKF pass (true diverged with ~0.1 deg/s biases)",
                            SHIPNAV_CFG(init.ekf_pass.freeze_gyro_bias));
  k.sub("ekf_pass").boolean("freeze_accel_bias", true,
                            "hold the accel bias at the prior in the EKF pass (accel x/y then become tilt)",
                            SHIPNAV_CFG(init.ekf_pass.freeze_accel_bias));

  Keys tg = k.sub("tg");
  tg.number("output_rate_hz", kHz, open_closed(0.0, 1000.0), 10.0,
            "common grid of the TG and the difference (METHOD.md Q5)", SHIPNAV_CFG(init.tg.output_rate_hz));
  tg.enumeration<TgVelocitySource>("velocity_source",
                                   {{"auto", TgVelocitySource::kAuto},
                                    {"doppler", TgVelocitySource::kDoppler},
                                    {"differentiate_position", TgVelocitySource::kDifferentiatePosition}},
                                   TgVelocitySource::kAuto,
                                   "antenna velocity (METHOD.md Q2): Doppler when every fix has one (auto), "
                                   "Doppler only, or the derivative of the smoothed position",
                                   SHIPNAV_CFG(init.tg.velocity_source));
  tg.boolean("earth_rate", true, "the TG includes the earth rate (METHOD.md Q3; false: paper-parity tests)",
             SHIPNAV_CFG(init.tg.physics.earth_rate));
  tg.boolean("transport_rate", true, "the TG includes the transport rate (METHOD.md Q3)",
             SHIPNAV_CFG(init.tg.physics.transport_rate));
  tg.number("edge_trim_s", kSec, closed(-1.0, 600.0), -1.0,
            "TG output dropped at each end of the window; -1: automatic (4 / cutoff_hz for Butterworth)",
            SHIPNAV_CFG(init.tg.edge_trim_s));
  tg.number("gnss_max_gap_s", kSec, open_closed(0.0, 600.0), 5.0, "largest gap between used GNSS fixes",
            SHIPNAV_CFG(init.tg.gnss_max_gap_s));
  tg.number("heading_max_gap_s", kSec, open_closed(0.0, 600.0), 2.0, "largest gap between heading samples",
            SHIPNAV_CFG(init.tg.heading_max_gap_s));
  tg.number("roll_pitch_max_gap_s", kSec, open_closed(0.0, 600.0), 2.0, "largest gap between roll/pitch samples",
            SHIPNAV_CFG(init.tg.roll_pitch_max_gap_s));
  add_smoothing(tg.sub("position_smoothing"), "GNSS position / velocity", SHIPNAV_CFG(init.tg.position_smoothing));
  add_smoothing(tg.sub("attitude_smoothing"), "heading, roll and pitch", SHIPNAV_CFG(init.tg.attitude_smoothing));

  k.enumeration<init::ImuResampling>(
      "imu_resampling",
      {{"match_tg", init::ImuResampling::kMatchTg},
       {"cell_average", init::ImuResampling::kCellAverage},
       {"interpolate", init::ImuResampling::kInterpolate}},
      init::ImuResampling::kMatchTg,
      "IMU onto the TG grid: the TG's own zero-phase smoother (gyros: attitude, accels: position smoothing), the "
      "mean per grid cell, or linear interpolation",
      SHIPNAV_CFG(init.imu_resampling));

  Keys ta = k.sub("time_alignment");
  ta.enumeration<init::TimeAlignmentMode>(
      "mode", {{"estimate", init::TimeAlignmentMode::kEstimate}, {"given", init::TimeAlignmentMode::kGiven}},
      init::TimeAlignmentMode::kEstimate,
      "GNSS / heading lags: estimated by Pearson cross-correlation on top of the given offsets (METHOD.md Q5), or "
      "the given offsets only",
      SHIPNAV_CFG(init.time_alignment.mode));
  ta.number("gnss_offset_ms", kMilliSec, closed(-10000.0, 10000.0), 0.0,
            "added to the GNSS time stamps (a stream stamped 200 ms late: -200)",
            SHIPNAV_CFG(init.time_alignment.gnss_offset_s));
  ta.number("heading_offset_ms", kMilliSec, closed(-10000.0, 10000.0), 0.0, "added to the heading time stamps",
            SHIPNAV_CFG(init.time_alignment.heading_offset_s));
  ta.number("external_attitude_offset_ms", kMilliSec, closed(-10000.0, 10000.0), 0.0,
            "added to the external roll/pitch time stamps", SHIPNAV_CFG(init.time_alignment.external_attitude_offset_s));
  ta.number("max_lag_s", kSec, open_closed(0.0, 10.0), 1.0, "lag search range +-max_lag_s",
            SHIPNAV_CFG(init.time_alignment.max_lag_s));
  ta.number("min_correlation", kNoUnit, closed(0.0, 1.0), 0.5,
            "a correlation peak below this is not trusted (offset kept, warning)",
            SHIPNAV_CFG(init.time_alignment.min_correlation));
  ta.boolean("estimate_gnss", true, "estimate the GNSS lag (vertical acceleration)",
             SHIPNAV_CFG(init.time_alignment.estimate_gnss));
  ta.boolean("estimate_heading", true, "estimate the heading lag (yaw rate)",
             SHIPNAV_CFG(init.time_alignment.estimate_heading));

  Keys s = k.sub("seed");
  s.vector<3>("prior_gyro_dps", kDegPerSecUnit, closed(-10.0, 10.0), Eigen::Vector3d::Zero(), true,
              "prior gyro bias: the none strategy's result, the EKF pass is frozen at it",
              SHIPNAV_CFG(init.seed.prior_gyro_bias_radps));
  s.vector<3>("prior_accel_mps2", kMps2, closed(-5.0, 5.0), Eigen::Vector3d::Zero(), true,
              "prior accelerometer bias (kept for accel x/y unless init.xy refines them)",
              SHIPNAV_CFG(init.seed.prior_accel_bias_mps2));
  s.vector<3>("prior_gyro_sigma_dps", kDegPerSecUnit, open_closed(0.0, 10.0), Eigen::Vector3d::Constant(0.2), true,
              "1-sigma of the prior gyro bias (seed sigma of unobserved axes)",
              SHIPNAV_CFG(init.seed.prior_gyro_sigma_radps));
  s.vector<3>("prior_accel_sigma_mps2", kMps2, open_closed(0.0, 5.0), Eigen::Vector3d::Constant(0.05), true,
              "1-sigma of the prior accelerometer bias", SHIPNAV_CFG(init.seed.prior_accel_sigma_mps2));
  s.number("min_gyro_sigma_dps", kDegPerSecUnit, open_closed(0.0, 10.0), 0.005,
           "floor of the seed sigma of an estimated gyro bias", SHIPNAV_CFG(init.seed.min_gyro_sigma_radps));
  s.number("min_accel_sigma_mps2", kMps2, open_closed(0.0, 5.0), 3e-4,
           "floor of the seed sigma of an estimated accelerometer bias", SHIPNAV_CFG(init.seed.min_accel_sigma_mps2));
}

}  // namespace shipnav::io::schema

#include "io/voyage_writer.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <system_error>

#include "io/csv_writer.hpp"
#include "io/nmea_emit.hpp"
#include "io/utc_time.hpp"
#include "nav/rotation.hpp"

namespace shipnav::io {

namespace {

using Json = nlohmann::ordered_json;

constexpr double kG0 = 9.80665;        ///< standard gravity [m/s^2], the "g" of mg
constexpr double kSqrtSecPerRtHour = 60.0;  ///< 1/sqrt(s) = 60/sqrt(h)

// ---------------------------------------------------------------------------------------------------------
// Validation

bool valid_talker(const std::string& t) {
  auto ok = [](char c) { return (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9'); };
  return t.size() == 2 && ok(t[0]) && ok(t[1]);
}

void check_talkers(const VoyageWriterOptions& opt) {
  const std::pair<const std::string*, const char*> talkers[] = {{&opt.gnss_talker, "gnss_talker"},
                                                                {&opt.heading_talker, "heading_talker"},
                                                                {&opt.speed_log_talker, "speed_log_talker"}};
  for (const auto& [t, name] : talkers) {
    if (!valid_talker(*t)) {
      throw std::invalid_argument(std::string("write_voyage: options.") + name + " = '" + *t +
                                  "' must be 2 uppercase letters or digits");
    }
  }
}

template <typename T>
void check_time_order(const std::vector<T>& v, const char* stream) {
  for (std::size_t i = 1; i < v.size(); ++i) {
    if (v[i].t_ns <= v[i - 1].t_ns) {
      throw std::invalid_argument(std::string("write_voyage: ") + stream + " time not strictly increasing at index " +
                                  std::to_string(i) + " (t_ns " + std::to_string(v[i - 1].t_ns) + " then " +
                                  std::to_string(v[i].t_ns) + ")");
    }
  }
}

void check_voyage(const SimulatedVoyage& v) {
  check_time_order(v.imu, "imu");
  check_time_order(v.truth, "truth");
  check_time_order(v.gnss, "gnss");
  check_time_order(v.heading, "heading");
  check_time_order(v.speed_log, "speed_log");
  for (std::size_t i = 0; i < v.imu.size(); ++i) {
    if (v.imu[i].kind != v.config.imu.kind) {
      throw std::invalid_argument("write_voyage: imu sample " + std::to_string(i) +
                                  " is of another kind (rate/increment) than config.imu.kind");
    }
  }
  for (std::size_t i = 0; i < v.heading.size(); ++i) {
    if (v.heading[i].source == HeadingSource::kMagnetic) {
      // NOTE: HeadingSample is a true heading; writing a magnetic one as HDT/THS (true) would be wrong.
      throw std::invalid_argument("write_voyage: heading sample " + std::to_string(i) +
                                  " has source kMagnetic; only true-heading sentences (HDT/THS) are written");
    }
  }
}

// ---------------------------------------------------------------------------------------------------------
// NMEA rendering

void append_sentence(std::string& out, TimeNs t_ns, const std::string& sentence, bool tag) {
  if (tag) out += nmea_tag_block_unix_ms(t_ns);
  out += sentence;
}

std::string heading_line(const HeadingSample& h, const std::string& talker) {
  const std::optional<double> value =
      std::isfinite(h.heading_rad) ? std::optional<double>(h.heading_rad) : std::nullopt;
  switch (h.source) {
    case HeadingSource::kGyrocompassThs:
      return emit_ths(talker, value, h.valid ? ThsMode::kAutonomous : ThsMode::kInvalid);
    case HeadingSource::kSimulated:
      return emit_ths(talker, value, h.valid ? ThsMode::kSimulator : ThsMode::kInvalid);
    case HeadingSource::kGyrocompassHdt:
    case HeadingSource::kDualAntenna:
    case HeadingSource::kMagnetic:  // rejected by check_voyage
      break;
  }
  // HDT has no status field: an invalid heading is a null field.
  return emit_hdt(talker, h.valid ? value : std::nullopt);
}

std::string fmt_double(double x) {
  std::array<char, 32> b{};
  const auto r = std::to_chars(b.data(), b.data() + b.size(), x);
  return std::string(b.data(), r.ptr);
}

std::string fmt_vec(const Eigen::Vector3d& v, double scale) {
  return fmt_double(v.x() * scale) + " " + fmt_double(v.y() * scale) + " " + fmt_double(v.z() * scale);
}

// ---------------------------------------------------------------------------------------------------------
// JSON

Json vec3(const Eigen::Vector3d& v, double scale = 1.0) {
  return Json::array({v.x() * scale, v.y() * scale, v.z() * scale});
}

Json outages(const std::vector<OutageWindow>& w) {
  Json a = Json::array();
  for (const OutageWindow& o : w) a.push_back(Json{{"start_s", o.start_s}, {"end_s", o.end_s}});
  return a;
}

const char* heading_source_name(HeadingSource s) {
  switch (s) {
    case HeadingSource::kGyrocompassHdt: return "HDT";
    case HeadingSource::kGyrocompassThs: return "THS";
    case HeadingSource::kDualAntenna: return "dual_antenna";
    case HeadingSource::kMagnetic: return "magnetic";
    case HeadingSource::kSimulated: return "simulated";
  }
  return "unknown";
}

const char* gnss_quality_name(GnssQuality q) {
  switch (q) {
    case GnssQuality::kInvalid: return "invalid";
    case GnssQuality::kAutonomous: return "autonomous";
    case GnssQuality::kDifferential: return "differential";
    case GnssQuality::kPps: return "pps";
    case GnssQuality::kRtkFixed: return "rtk_fixed";
    case GnssQuality::kRtkFloat: return "rtk_float";
    case GnssQuality::kDeadReckoning: return "dead_reckoning";
    case GnssQuality::kManual: return "manual";
    case GnssQuality::kSimulation: return "simulation";
    case GnssQuality::kPpp: return "ppp";
  }
  return "unknown";
}

Json imu_errors_si(const ImuErrorModel& e) {
  return Json{{"gyro_bias_radps", vec3(e.gyro_bias_radps)},
              {"accel_bias_mps2", vec3(e.accel_bias_mps2)},
              {"gyro_arw_radps_rthz", vec3(e.gyro_arw_radps_rthz)},
              {"accel_vrw_mps2_rthz", vec3(e.accel_vrw_mps2_rthz)},
              {"gyro_bias_rw_radps_rts", vec3(e.gyro_bias_rw_radps_rts)},
              {"accel_bias_rw_mps2_rts", vec3(e.accel_bias_rw_mps2_rts)},
              {"gyro_bias_instability_radps", vec3(e.gyro_bias_instability_radps)},
              {"accel_bias_instability_mps2", vec3(e.accel_bias_instability_mps2)},
              {"bias_correlation_time_s", e.bias_correlation_time_s},
              {"gyro_quantization_rad", e.gyro_quantization_rad},
              {"accel_quantization_mps", e.accel_quantization_mps}};
}

// Human units: deg/h for gyro biases, mg (g = 9.80665 m/s^2) for accel biases, per sqrt(h) for densities
// (1/sqrt(s) = 60/sqrt(h)).
Json imu_errors_human(const ImuErrorModel& e) {
  constexpr double kDph = rot::kRadToDeg * 3600.0;  // rad/s -> deg/h
  constexpr double kMg = 1000.0 / kG0;              // m/s^2 -> mg
  return Json{{"gyro_bias_deg_per_h", vec3(e.gyro_bias_radps, kDph)},
              {"gyro_bias_deg_per_s", vec3(e.gyro_bias_radps, rot::kRadToDeg)},
              {"accel_bias_mg", vec3(e.accel_bias_mps2, kMg)},
              {"gyro_arw_deg_per_rt_h", vec3(e.gyro_arw_radps_rthz, rot::kRadToDeg * kSqrtSecPerRtHour)},
              {"accel_vrw_mps_per_rt_h", vec3(e.accel_vrw_mps2_rthz, kSqrtSecPerRtHour)},
              {"gyro_bias_rw_deg_per_h_per_rt_h", vec3(e.gyro_bias_rw_radps_rts, kDph * kSqrtSecPerRtHour)},
              {"accel_bias_rw_mg_per_rt_h", vec3(e.accel_bias_rw_mps2_rts, kMg * kSqrtSecPerRtHour)},
              {"gyro_bias_instability_deg_per_h", vec3(e.gyro_bias_instability_radps, kDph)},
              {"accel_bias_instability_mg", vec3(e.accel_bias_instability_mps2, kMg)},
              {"bias_correlation_time_min", e.bias_correlation_time_s / 60.0},
              {"gyro_quantization_urad", e.gyro_quantization_rad * 1e6},
              {"accel_quantization_mm_per_s", e.accel_quantization_mps * 1e3}};
}

std::string summary_text(const SimulatedVoyage& v, const std::vector<WrittenFile>& files,
                         const std::vector<std::string>& removed) {
  const SimulatorConfig& c = v.config;
  const TimeNs end_ns = c.start_time_ns + from_seconds(c.duration_s);
  std::string s;
  s += "shipnav simulated voyage\n";
  s += "seed: " + std::to_string(v.injected.seed) + "\n";
  s += "start_utc: " + format_iso8601_utc(c.start_time_ns) + "\n";
  s += "end_utc: " + format_iso8601_utc(end_ns) + "\n";
  s += "duration_s: " + fmt_double(c.duration_s) + "\n";
  s += "imu: " + std::to_string(v.imu.size()) + " samples at " + fmt_double(c.imu.rate_hz) + " Hz (" +
       (c.imu.kind == ImuKind::kRate ? "rate" : "increment") + ")\n";
  s += "gnss: " + std::to_string(v.gnss.size()) + " fixes at " + fmt_double(c.gnss.rate_hz) + " Hz (" +
       (c.gnss.mode == GnssMode::kRtk ? "RTK" : "PPP") + "), lever arm FRD [m]: " + fmt_vec(c.gnss.lever_arm_b_m, 1.0) +
       "\n";
  s += "heading: " + std::to_string(v.heading.size()) + " samples at " + fmt_double(c.heading.rate_hz) + " Hz (" +
       heading_source_name(c.heading.sentence) + ")\n";
  s += "speed_log: " + std::to_string(v.speed_log.size()) + " samples" +
       (c.speed_log.enabled ? " at " + fmt_double(c.speed_log.rate_hz) + " Hz" : std::string(" (disabled)")) + "\n";
  s += "truth: " + std::to_string(v.truth.size()) + " points at " + fmt_double(c.truth_rate_hz) + " Hz\n";
  s += "gyro bias realised mean [deg/h]: " + fmt_vec(v.injected.gyro_bias_mean_radps, rot::kRadToDeg * 3600.0) + "\n";
  s += "accel bias realised mean [mg]: " + fmt_vec(v.injected.accel_bias_mean_mps2, 1000.0 / kG0) + "\n";
  s += "files:\n";
  for (const WrittenFile& f : files) {
    s += "  " + f.name + ": " + std::to_string(f.lines) + " lines, " + std::to_string(f.bytes) + " bytes\n";
  }
  for (const std::string& r : removed) s += "  removed stale " + r + "\n";
  return s;
}

}  // namespace

std::string render_gnss_nmea(const SimulatedVoyage& v, const VoyageWriterOptions& opt) {
  check_talkers(opt);
  check_time_order(v.gnss, "gnss");
  const std::string& t = opt.gnss_talker;
  const double n_geoid = v.config.gnss.geoid_separation_m;
  const bool tag = opt.time_tags == NmeaTimeTags::kAll;
  std::string out;
  out.reserve(v.gnss.size() * (5 * 70 + (tag ? 5 * 20 : 0)));
  for (const GnssFix& f : v.gnss) {
    append_sentence(out, f.t_ns, emit_gga(t, gga_from_fix(f, n_geoid)), tag);
    append_sentence(out, f.t_ns, emit_rmc(t, rmc_from_fix(f)), tag);
    append_sentence(out, f.t_ns, emit_vtg(t, vtg_from_fix(f)), tag);
    append_sentence(out, f.t_ns, emit_gst(t, gst_from_fix(f)), tag);
    append_sentence(out, f.t_ns, emit_zda(t, f.t_ns), tag);
  }
  return out;
}

std::string render_heading_nmea(const SimulatedVoyage& v, const VoyageWriterOptions& opt) {
  check_talkers(opt);
  check_time_order(v.heading, "heading");
  const bool tag = opt.time_tags != NmeaTimeTags::kNone;
  std::string out;
  out.reserve(v.heading.size() * (20 + (tag ? 20 : 0)));
  for (std::size_t i = 0; i < v.heading.size(); ++i) {
    const HeadingSample& h = v.heading[i];
    if (h.source == HeadingSource::kMagnetic) {
      throw std::invalid_argument("write_voyage: heading sample " + std::to_string(i) +
                                  " has source kMagnetic; only true-heading sentences (HDT/THS) are written");
    }
    append_sentence(out, h.t_ns, heading_line(h, opt.heading_talker), tag);
  }
  return out;
}

std::string render_speed_log_nmea(const SimulatedVoyage& v, const VoyageWriterOptions& opt) {
  check_talkers(opt);
  check_time_order(v.speed_log, "speed_log");
  const bool tag = opt.time_tags != NmeaTimeTags::kNone;
  std::string out;
  out.reserve(v.speed_log.size() * (40 + (tag ? 20 : 0)));
  for (const SpeedLogSample& s : v.speed_log) {
    VbwData d;
    if (s.ground_referenced) {
      d.ground_longitudinal_mps = s.v_longitudinal_mps;
      d.ground_transverse_mps = s.v_transverse_mps;
      d.ground_valid = s.valid;
    } else {
      d.water_longitudinal_mps = s.v_longitudinal_mps;
      d.water_transverse_mps = s.v_transverse_mps;
      d.water_valid = s.valid;
    }
    append_sentence(out, s.t_ns, emit_vbw(opt.speed_log_talker, d), tag);
  }
  return out;
}

std::string render_injected_json(const SimulatedVoyage& v) {
  const SimulatorConfig& c = v.config;
  const InjectedErrors& inj = v.injected;
  const ImuErrorModel& e = inj.imu;
  const double sqrt_rate = std::sqrt(c.imu.rate_hz);

  Json j;
  j["format"] = "shipnav-injected-errors";
  j["format_version"] = 1;
  j["seed"] = inj.seed;
  j["start_time_utc"] = format_iso8601_utc(c.start_time_ns);
  j["start_time_ns"] = c.start_time_ns;
  j["duration_s"] = c.duration_s;
  j["frames"] = "body FRD, navigation NED, WGS-84 geodetic";

  Json imu;
  imu["kind"] = c.imu.kind == ImuKind::kRate ? "rate" : "increment";
  imu["rate_hz"] = c.imu.rate_hz;
  imu["errors_si"] = imu_errors_si(e);
  imu["errors_human"] = imu_errors_human(e);
  // Per-sample white-noise STD at the output rate: density * sqrt(rate) (README "IMU noise units").
  imu["white_noise_std_per_sample"] =
      Json{{"gyro_radps", vec3(e.gyro_arw_radps_rthz, sqrt_rate)},
           {"gyro_deg_per_s", vec3(e.gyro_arw_radps_rthz, sqrt_rate * rot::kRadToDeg)},
           {"accel_mps2", vec3(e.accel_vrw_mps2_rthz, sqrt_rate)}};
  imu["realised_bias_mean"] =
      Json{{"gyro_radps", vec3(inj.gyro_bias_mean_radps)},
           {"gyro_deg_per_h", vec3(inj.gyro_bias_mean_radps, rot::kRadToDeg * 3600.0)},
           {"gyro_deg_per_s", vec3(inj.gyro_bias_mean_radps, rot::kRadToDeg)},
           {"accel_mps2", vec3(inj.accel_bias_mean_mps2)},
           {"accel_mg", vec3(inj.accel_bias_mean_mps2, 1000.0 / kG0)}};
  j["imu"] = imu;

  j["sensor_rates_hz"] = Json{{"imu", c.imu.rate_hz},
                              {"truth", c.truth_rate_hz},
                              {"gnss", c.gnss.rate_hz},
                              {"heading", c.heading.rate_hz},
                              {"speed_log", c.speed_log.enabled ? Json(c.speed_log.rate_hz) : Json(nullptr)}};

  j["gnss"] = Json{{"mode", c.gnss.mode == GnssMode::kRtk ? "rtk" : "ppp"},
                   {"quality", c.gnss.mode == GnssMode::kRtk ? gnss_quality_name(GnssQuality::kRtkFixed)
                                                             : gnss_quality_name(c.gnss.ppp_quality)},
                   {"lever_arm_b_m", vec3(c.gnss.lever_arm_b_m)},
                   {"sigma_horizontal_m", c.gnss.sigma_horizontal_m},
                   {"sigma_vertical_m", c.gnss.sigma_vertical_m},
                   {"sigma_velocity_mps", c.gnss.sigma_velocity_mps},
                   {"ppp_correlated_sigma_horizontal_m", c.gnss.ppp_correlated_sigma_horizontal_m},
                   {"ppp_correlated_sigma_vertical_m", c.gnss.ppp_correlated_sigma_vertical_m},
                   {"ppp_correlation_time_s", c.gnss.ppp_correlation_time_s},
                   {"geoid_separation_m", c.gnss.geoid_separation_m},
                   {"provide_velocity", c.gnss.provide_velocity},
                   {"outages", outages(c.gnss.outages)}};
  j["heading"] = Json{{"sentence", heading_source_name(c.heading.sentence)},
                      {"sigma_rad", c.heading.sigma_rad},
                      {"sigma_deg", c.heading.sigma_rad * rot::kRadToDeg},
                      {"quantization_deg", c.heading.quantization_rad * rot::kRadToDeg},
                      {"latency_s", c.heading.latency_s},
                      {"outages", outages(c.heading.outages)}};
  j["speed_log"] = Json{{"enabled", c.speed_log.enabled},
                        {"ground_referenced", c.speed_log.ground_referenced},
                        {"sigma_mps", c.speed_log.sigma_mps},
                        {"current_ne_mps", Json::array({c.speed_log.current_ne_mps.x(), c.speed_log.current_ne_mps.y()})},
                        {"outages", outages(c.speed_log.outages)}};
  j["sea_state"] = Json{{"components_per_axis", c.sea.components},
                        {"axis_order", "roll, pitch, yaw, heave"},
                        {"roll_amplitude_deg", c.sea.roll_amplitude_rad * rot::kRadToDeg},
                        {"pitch_amplitude_deg", c.sea.pitch_amplitude_rad * rot::kRadToDeg},
                        {"yaw_amplitude_deg", c.sea.yaw_amplitude_rad * rot::kRadToDeg},
                        {"heave_amplitude_m", c.sea.heave_amplitude_m},
                        {"wave_periods_s", inj.wave_periods_s},
                        {"wave_phases_rad", inj.wave_phases_rad},
                        {"wave_amplitudes_rad_or_m", inj.wave_amplitudes}};
  j["hull"] = Json{{"turn_heel_factor", c.hull.turn_heel_factor},
                   {"speed_trim_deg_per_mps2", c.hull.speed_trim_rad_per_mps2 * rot::kRadToDeg}};
  j["trajectory_generator"] = Json{{"earth_rate", c.tg.earth_rate}, {"transport_rate", c.tg.transport_rate}};
  j["counts"] = Json{{"imu", v.imu.size()},
                     {"truth", v.truth.size()},
                     {"gnss", v.gnss.size()},
                     {"heading", v.heading.size()},
                     {"speed_log", v.speed_log.size()}};
  // NOTE: NaN/Inf (never produced by the simulator) would be written as null by nlohmann::json.
  return j.dump(2) + "\n";
}

VoyageFiles write_voyage(const SimulatedVoyage& v, const std::string& out_dir,
                                const VoyageWriterOptions& opt) {
  // Everything that can fail for a reason other than I/O fails here, before any file is touched.
  check_talkers(opt);
  check_voyage(v);
  const std::string gnss_text = render_gnss_nmea(v, opt);
  const std::string heading_text = render_heading_nmea(v, opt);
  const std::string speed_text = v.speed_log.empty() ? std::string() : render_speed_log_nmea(v, opt);
  const std::string json_text = render_injected_json(v);

  ensure_directory(out_dir);
  const std::filesystem::path dir(out_dir);
  VoyageFiles summary;
  summary.out_dir = out_dir;
  auto record = [&](const std::string& name, const FileStats& st) {
    summary.files.push_back(WrittenFile{name, st.path, st.lines, st.bytes});
  };
  auto path_of = [&](const char* name) { return (dir / name).string(); };

  record("imu.csv", write_imu_csv(path_of("imu.csv"), v.imu, v.config.imu.kind));
  record("gnss.nmea", write_file_atomic(path_of("gnss.nmea"), gnss_text));
  record("heading.nmea", write_file_atomic(path_of("heading.nmea"), heading_text));
  if (!v.speed_log.empty()) {
    record("speedlog.nmea", write_file_atomic(path_of("speedlog.nmea"), speed_text));
  } else {
    // NOTE: a speedlog.nmea left by an earlier run in the same directory would be read as this voyage's.
    const std::string stale = path_of("speedlog.nmea");
    std::error_code ec;
    if (std::filesystem::is_regular_file(stale, ec)) {
      if (!std::filesystem::remove(stale, ec) || ec) throw IoError("remove stale", stale, ec.value());
      summary.removed_stale.push_back(stale);
    }
  }
  record("truth.csv", write_truth_csv(path_of("truth.csv"), v.truth));
  record("injected.json", write_file_atomic(path_of("injected.json"), json_text));
  const std::string text = summary_text(v, summary.files, summary.removed_stale);
  record("summary.txt", write_file_atomic(path_of("summary.txt"), text));
  return summary;
}

}  // namespace shipnav::io

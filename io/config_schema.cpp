#include "io/config_schema.hpp"

#include <Eigen/Core>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <utility>

#include "io/config.hpp"
#include "io/config_keys.hpp"
#include "io/config_text.hpp"
#include "io/utc_time.hpp"
#include "nav/rotation.hpp"

namespace shipnav::io {

// ---------------------------------------------------------------------------------------------------------------
// Unit, Range, KeyInfo helpers
// ---------------------------------------------------------------------------------------------------------------

double Unit::to_si(double human) const {
  if (num == 1.0) return human / den;
  if (den == 1.0) return human * num;
  return human * num / den;
}

double Unit::from_si(double si) const {
  if ((num == 1.0 && den == 1.0) || si == 0.0 || !std::isfinite(si)) return si;
  const double h0 = si * den / num;
  if (!std::isfinite(h0)) return h0;
  // NOTE: the shortest decimal first, so that 35.6 deg prints as 35.6 and not as 35.600000000000001.
  std::array<char, 64> buf{};
  for (int precision = 1; precision <= 17; ++precision) {
    const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), h0, std::chars_format::general, precision);
    double h = 0.0;
    std::from_chars(buf.data(), res.ptr, h);
    if (to_si(h) == si) return h;
  }
  // An SI value produced by to_si(h) has its h within a few ulps of h0 (two roundings each way).
  double up = h0;
  double down = h0;
  for (int i = 0; i < 32; ++i) {
    up = std::nextafter(up, std::numeric_limits<double>::infinity());
    if (to_si(up) == si) return up;
    down = std::nextafter(down, -std::numeric_limits<double>::infinity());
    if (to_si(down) == si) return down;
  }
  return h0;
}

bool Range::contains(double v) const {
  if (std::isnan(v)) return false;
  if (min_open ? !(v > min) : !(v >= min)) return false;
  if (max_open ? !(v < max) : !(v <= max)) return false;
  return true;
}

std::string Range::to_string() const {
  auto bound = [](double b) {
    if (std::isinf(b)) return std::string(b > 0 ? "inf" : "-inf");
    return config_text::format_number(b);
  };
  return std::string(min_open ? "(" : "[") + bound(min) + ", " + bound(max) + (max_open ? ")" : "]");
}

std::string KeyInfo::name() const {
  const auto dot = path.rfind('.');
  return dot == std::string::npos ? path : path.substr(dot + 1);
}

std::string KeyInfo::parent() const { return config_text::parent_path(path); }

std::string KeyInfo::type_text() const {
  switch (type) {
    case KeyType::kBool: return "bool";
    case KeyType::kInteger: return "integer";
    case KeyType::kUnsigned: return "unsigned integer";
    case KeyType::kNumber: return "number";
    case KeyType::kVector:
      return std::to_string(size) + " numbers" + (broadcast ? " (or one, broadcast)" : "");
    case KeyType::kEnum: {
      std::string out;
      for (const auto& c : choices) out += (out.empty() ? "" : " \\| ") + c;
      return out;
    }
    case KeyType::kTimestamp: return "ISO-8601 UTC";
    case KeyType::kRecordList: return "list";
    case KeyType::kStringMap: return "mapping of scalars";
    case KeyType::kString: return "string";
  }
  return "?";
}

std::string format_value(const KeyInfo& key, const Value& value) {
  switch (key.type) {
    case KeyType::kBool: return std::get<bool>(value) ? "true" : "false";
    case KeyType::kInteger: return std::to_string(std::get<std::int64_t>(value));
    case KeyType::kUnsigned: return std::to_string(std::get<std::uint64_t>(value));
    case KeyType::kNumber: return config_text::format_number(std::get<double>(value));
    case KeyType::kVector: {
      std::string out = "[";
      const auto& v = std::get<std::vector<double>>(value);
      for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + config_text::format_number(v[i]);
      return out + "]";
    }
    case KeyType::kEnum: return std::get<std::string>(value);
    case KeyType::kTimestamp: return "\"" + format_iso8601_utc(std::get<std::int64_t>(value)) + "\"";
    case KeyType::kRecordList: return std::get<std::int64_t>(value) == 0 ? "[]" : "(list)";
    case KeyType::kStringMap: {
      // Flow mapping; the texts double-quoted as kString values (they read back as the same text).
      KeyInfo text_key;
      text_key.type = KeyType::kString;
      std::string out = "{";
      for (const auto& [name, text] : std::get<std::map<std::string, std::string>>(value)) {
        out += (out.size() > 1 ? ", " : "") + name + ": " + format_value(text_key, Value{text});
      }
      return out + "}";
    }
    case KeyType::kString: {
      // YAML double-quoted scalar: backslash escapes for the quote, the backslash and control characters.
      std::string out = "\"";
      for (const char ch : std::get<std::string>(value)) {
        const auto u = static_cast<unsigned char>(ch);
        if (ch == '"' || ch == '\\') {
          out += '\\';
          out += ch;
        } else if (u < 0x20) {
          static const char* const kHex = "0123456789abcdef";
          out += "\\x";
          out += kHex[u >> 4];
          out += kHex[u & 15];
        } else {
          out += ch;
        }
      }
      return out + "\"";
    }
  }
  return "?";
}

// ---------------------------------------------------------------------------------------------------------------
// The table
// ---------------------------------------------------------------------------------------------------------------

namespace schema {

/// An outage list "<name>: [{start_s, end_s}, ...]" of a sensor.
void add_outages(Keys& keys, const std::string& sensor, Ref<std::vector<OutageWindow>> ref) {
  auto fields = keys.list<OutageWindow>(
      "outages", "windows [start_s, end_s) of simulation time without " + sensor + " output", ref);
  fields
      .number("start_s", kSec, closed(0.0, 1e7), std::nullopt, "start of the outage (simulation time)",
              SHIPNAV_ELEM(OutageWindow, start_s))
      .number("end_s", kSec, closed(0.0, 1e7), std::nullopt, "end of the outage (exclusive)",
              SHIPNAV_ELEM(OutageWindow, end_s));
  fields.list_key().check_element = [ref](const Config& c, std::size_t i) -> std::string {
    const auto& list = ref(const_cast<Config&>(c));
    const OutageWindow& w = list.at(i);
    if (!(w.end_s > w.start_s)) {
      return "end_s (" + config_text::format_number(w.end_s) + ") must be greater than start_s (" +
             config_text::format_number(w.start_s) + ")";
    }
    // NOTE: the previous element may itself be invalid; only compare with a valid one.
    if (i > 0 && list[i - 1].end_s > list[i - 1].start_s && w.start_s < list[i - 1].end_s) {
      return "starts at " + config_text::format_number(w.start_s) + " s, before the previous outage ends (" +
             config_text::format_number(list[i - 1].end_s) + " s); outages must be ordered and disjoint";
    }
    return {};
  };
}

namespace {
/// The one-of alternative of a white-noise density: a per-sample STD at imu.rate_hz. The density written is
/// std / sqrt(rate_hz), expressed in the density key's human unit first so that the SI value is exactly
/// to_si(h) of a printable h (to_yaml then round-trips it).
void add_noise_std(Keys& keys, const std::string& name, const Unit& std_unit, const Unit& density_unit,
                   const std::string& group, std::string doc, Ref<Eigen::Vector3d> density_ref) {
  KeyInfo& k = keys.add(name, KeyType::kVector, std::move(doc));
  k.unit = std_unit;
  k.range = closed(0.0, 100.0);
  k.size = 3;
  k.broadcast = true;
  k.one_of = group;
  k.emit = false;
  k.set = [density_ref, std_unit, density_unit](Config& c, std::size_t, const Value& v) {
    const auto& h = std::get<std::vector<double>>(v);
    const double root_rate = std::sqrt(c.imu.rate_hz);
    for (int i = 0; i < 3; ++i) {
      // std [human/s-ish] -> density [human unit * sqrt(s)] -> density key unit (x60 per sqrt(h)).
      const double std_si = std_unit.to_si(h[static_cast<std::size_t>(i)]);
      const double density_si = std_si / root_rate;
      const double density_h = density_unit.from_si(density_si);
      density_ref(c)[i] = density_unit.to_si(density_h);
    }
  };
  k.get = [density_ref, std_unit](const Config& c, std::size_t) -> Value {
    std::vector<double> out(3);
    const double root_rate = std::sqrt(c.imu.rate_hz);
    for (int i = 0; i < 3; ++i) {
      out[static_cast<std::size_t>(i)] = std_unit.from_si(density_ref(const_cast<Config&>(c))[i] * root_rate);
    }
    return out;
  };
}

// ---- sections --------------------------------------------------------------------------------------------------

}  // namespace

void top_level_keys(Keys& k) {
  KeyInfo& v = k.integer("schema_version", closed(1, 1), 1, "version of this layout; must be 1", SHIPNAV_CFG(schema_version));
  v.range.reset();  // the check below says what is wrong more clearly than a range [1, 1]
  v.check = [](const Value& value) -> std::string {
    const auto n = std::get<std::int64_t>(value);
    if (n != 1) return std::to_string(n) + " is not supported (this build reads schema_version 1)";
    return {};
  };
}

void imu_keys(Keys& k) {
  k.number("rate_hz", kHz, closed(1.0, 1000.0), 100.0, "output rate of the IMU", SHIPNAV_CFG(imu.rate_hz));
  k.enumeration<ImuKind>("kind", {{"rate", ImuKind::kRate}, {"increment", ImuKind::kIncrement}}, ImuKind::kRate,
                         "rate: angular rate and specific force; increment: delta-theta and delta-v per interval",
                         SHIPNAV_CFG(imu.kind));
  k.integer("increment_substeps", closed(1, 64), 1,
            "increment kind: sub-intervals per sample, each integrated with 3-point Gauss-Legendre",
            SHIPNAV_CFG(imu.increment_substeps));

  Keys n = k.sub("noise");
  n.vector<3>("gyro_arw_dpsh", kDegPerRootHour, closed(0.0, 100.0), Eigen::Vector3d(0.38538, 0.35808, 0.011292),
              true, "gyro white noise as angle random walk (density); default: T1 Random Walk x 60",
              SHIPNAV_CFG(imu.errors.gyro_arw_radps_rthz))
      .one_of = "gyro_white_noise";
  add_noise_std(n, "gyro_noise_std_dps", kDegPerSec, kDegPerRootHour, "gyro_white_noise",
                "alternative to gyro_arw_dpsh: white-noise STD per sample at imu.rate_hz (density = std / "
                "sqrt(rate_hz))",
                SHIPNAV_CFG(imu.errors.gyro_arw_radps_rthz));
  n.vector<3>("accel_vrw_mpsph", kMpsPerRootHour, closed(0.0, 100.0), Eigen::Vector3d(0.012378, 0.017748, 0.018078),
              true, "accelerometer white noise as velocity random walk (density); default: T1 Random Walk x 60",
              SHIPNAV_CFG(imu.errors.accel_vrw_mps2_rthz))
      .one_of = "accel_white_noise";
  add_noise_std(n, "accel_noise_std_mps2", kMps2, kMpsPerRootHour, "accel_white_noise",
                "alternative to accel_vrw_mpsph: white-noise STD per sample at imu.rate_hz (density = std / "
                "sqrt(rate_hz))",
                SHIPNAV_CFG(imu.errors.accel_vrw_mps2_rthz));
  n.vector<3>("gyro_bias_instability_dph", kDegPerHour, closed(0.0, 36000.0),
              Eigen::Vector3d(19.2024, 17.7192, 0.078876), true,
              "steady-state sigma of the Gauss-Markov gyro bias; default: T1 Bias Instability (deg/s x 3600)",
              SHIPNAV_CFG(imu.errors.gyro_bias_instability_radps));
  n.vector<3>("accel_bias_instability_mps2", kMps2, closed(0.0, 10.0), Eigen::Vector3d(2.534e-5, 3.073e-5, 7.848e-5),
              true, "steady-state sigma of the Gauss-Markov accelerometer bias; default: T1 Bias Instability",
              SHIPNAV_CFG(imu.errors.accel_bias_instability_mps2));
  n.vector<3>("gyro_bias_rw_dphpsh", kDegPerHourPerRootHour, closed(0.0, 36000.0), Eigen::Vector3d::Zero(), true,
              "gyro bias random walk (rate random walk); 0: off", SHIPNAV_CFG(imu.errors.gyro_bias_rw_radps_rts));
  n.vector<3>("accel_bias_rw_mps2psh", kMps2PerRootHour, closed(0.0, 10.0), Eigen::Vector3d::Zero(), true,
              "accelerometer bias random walk; 0: off", SHIPNAV_CFG(imu.errors.accel_bias_rw_mps2_rts));
  n.number("bias_correlation_time_s", kSec, open_closed(0.0, 1e6), 300.0,
           "correlation time of the Gauss-Markov biases", SHIPNAV_CFG(imu.errors.bias_correlation_time_s));
  n.number("gyro_quantization_deg", kDeg, closed(0.0, 1.0), 0.0,
           "LSB of the angle increment (rate kind: LSB * rate_hz); 0: off", SHIPNAV_CFG(imu.errors.gyro_quantization_rad));
  n.number("accel_quantization_mps", kMps, closed(0.0, 1.0), 0.0,
           "LSB of the velocity increment (rate kind: LSB * rate_hz); 0: off",
           SHIPNAV_CFG(imu.errors.accel_quantization_mps));
}

void gnss_keys(Keys& k) {
  k.number("rate_hz", kHz, closed(0.1, 20.0), 1.0, "fix rate", SHIPNAV_CFG(gnss.rate_hz));
  k.enumeration<GnssMode>("mode", {{"rtk", GnssMode::kRtk}, {"ppp", GnssMode::kPpp}}, GnssMode::kRtk,
                          "rtk: white noise only, quality 4; ppp: adds a correlated error (gnss.ppp)",
                          SHIPNAV_CFG(gnss.mode));
  k.number("sigma_horizontal_m", kMeter, closed(0.0, 100.0), 0.02, "north and east position 1-sigma white noise",
           SHIPNAV_CFG(gnss.sigma_horizontal_m));
  k.number("sigma_vertical_m", kMeter, closed(0.0, 100.0), 0.05, "down position 1-sigma white noise",
           SHIPNAV_CFG(gnss.sigma_vertical_m));
  k.number("sigma_velocity_mps", kMps, closed(0.0, 10.0), 0.02, "per-axis NED velocity 1-sigma white noise",
           SHIPNAV_CFG(gnss.sigma_velocity_mps));
  k.vector<3>("lever_arm_m", kMeter, closed(-500.0, 500.0), Eigen::Vector3d(0.0, 0.0, -10.0), false,
              "IMU -> antenna phase centre, body FRD [x, y, z] (z negative: antenna above the IMU)",
              SHIPNAV_CFG(gnss.lever_arm_b_m));
  k.number("geoid_separation_m", kMeter, closed(-150.0, 150.0), 36.7,
           "geoid height above the ellipsoid written into GGA (Tokyo Bay ~ 36.7 m)",
           SHIPNAV_CFG(gnss.geoid_separation_m));
  k.boolean("provide_velocity", true, "fixes carry a NED velocity", SHIPNAV_CFG(gnss.provide_velocity));
  k.integer("nominal_satellites", closed(4, 60), 14, "satellites in view vary slowly around this (+-2)",
            SHIPNAV_CFG(gnss.nominal_satellites));
  Keys p = k.sub("ppp");
  p.number("correlated_sigma_horizontal_m", kMeter, closed(0.0, 100.0), 0.10,
           "ppp mode: steady-state sigma of the Gauss-Markov north/east error",
           SHIPNAV_CFG(gnss.ppp_correlated_sigma_horizontal_m));
  p.number("correlated_sigma_vertical_m", kMeter, closed(0.0, 100.0), 0.20,
           "ppp mode: steady-state sigma of the Gauss-Markov down error",
           SHIPNAV_CFG(gnss.ppp_correlated_sigma_vertical_m));
  p.number("correlation_time_s", kSec, open_closed(0.0, 1e6), 300.0, "ppp mode: correlation time of that error",
           SHIPNAV_CFG(gnss.ppp_correlation_time_s));
  p.enumeration<GnssQuality>("quality", {{"ppp", GnssQuality::kPpp}, {"differential", GnssQuality::kDifferential}},
                             GnssQuality::kPpp,
                             "ppp mode: reported quality, ppp (9) or differential (2, for GGA-only consumers)",
                             SHIPNAV_CFG(gnss.ppp_quality));
  add_outages(k, "GNSS", SHIPNAV_CFG(gnss.outages));
}

void gyrocompass_keys(Keys& k) {
  k.number("rate_hz", kHz, closed(0.1, 50.0), 10.0, "heading output rate", SHIPNAV_CFG(gyrocompass.rate_hz));
  k.number("sigma_deg", kDeg, closed(0.0, 10.0), 0.1, "heading 1-sigma white noise", SHIPNAV_CFG(gyrocompass.sigma_rad));
  k.number("quantization_deg", kDeg, closed(0.0, 10.0), 0.0, "resolution of the output (e.g. 0.1); 0: off",
           SHIPNAV_CFG(gyrocompass.quantization_rad));
  k.number("latency_ms", kMilliSec, closed(0.0, 1000.0), 0.0, "output lags the true heading by this much (the filter compensates up to 1 s)",
           SHIPNAV_CFG(gyrocompass.latency_s));
  k.enumeration<HeadingSource>("sentence", {{"HDT", HeadingSource::kGyrocompassHdt}, {"THS", HeadingSource::kGyrocompassThs}},
                               HeadingSource::kGyrocompassHdt, "NMEA sentence of the heading: HDT or THS",
                               SHIPNAV_CFG(gyrocompass.sentence));
  add_outages(k, "heading", SHIPNAV_CFG(gyrocompass.outages));
}

void speed_log_keys(Keys& k) {
  k.boolean("enabled", false, "simulate (and later fuse) a speed log", SHIPNAV_CFG(speed_log.enabled));
  k.number("rate_hz", kHz, closed(0.1, 50.0), 1.0, "output rate", SHIPNAV_CFG(speed_log.rate_hz));
  k.number("sigma_mps", kMps, closed(0.0, 10.0), 0.05, "per-axis 1-sigma white noise", SHIPNAV_CFG(speed_log.sigma_mps));
  k.boolean("ground_referenced", true, "true: speed over ground (bottom track); false: through the water",
            SHIPNAV_CFG(speed_log.ground_referenced));
  k.vector<2>("current_ne_mps", kMps, closed(-10.0, 10.0), Eigen::Vector2d::Zero(), false,
              "water current [north, east], used when not ground_referenced", SHIPNAV_CFG(speed_log.current_ne_mps));
  add_outages(k, "speed-log", SHIPNAV_CFG(speed_log.outages));
}

void simulation_keys(Keys& k) {
  k.unsigned64("seed", 1, "seed of every random draw of the simulation", SHIPNAV_CFG(simulation.seed));
  k.number("duration_s", kSec, open_closed(0.0, 30.0 * 86400.0), 1800.0, "length of the simulated voyage",
           SHIPNAV_CFG(simulation.duration_s));
  KeyInfo& t = k.timestamp("start_time_utc", 1767225600LL * kNsPerSecond,
                           "UTC time of the first sample (ISO-8601, e.g. 2026-01-01T00:00:00Z)",
                           SHIPNAV_CFG(simulation.start_time_ns));
  t.check = [](const Value& v) -> std::string {
    // NOTE: 1980 (GPS epoch) .. 2200: a voyage outside this span is a typo, not a scenario.
    static const TimeNs lo = *parse_iso8601_utc("1980-01-06T00:00:00Z");
    static const TimeNs hi = *parse_iso8601_utc("2200-01-01T00:00:00Z");
    const auto ns = std::get<std::int64_t>(v);
    if (ns < lo || ns >= hi) {
      return format_iso8601_utc(ns) + " is out of range [1980-01-06T00:00:00Z, 2200-01-01T00:00:00Z)";
    }
    return {};
  };
  k.number("truth_rate_hz", kHz, closed(0.1, 1000.0), 10.0,
           "rate of the recorded truth trajectory (must divide imu.rate_hz)", SHIPNAV_CFG(simulation.truth_rate_hz));

  Keys s = k.sub("start");
  s.number("lat_deg", kDeg, closed(-89.0, 89.0), 35.6, "start latitude (WGS-84)", SHIPNAV_CFG(simulation.voyage.start.lat_rad));
  s.number("lon_deg", kDeg, closed(-180.0, 180.0), 139.9, "start longitude (WGS-84)",
           SHIPNAV_CFG(simulation.voyage.start.lon_rad));
  s.number("h_m", kMeter, closed(-1000.0, 10000.0), 0.0, "start ellipsoidal height of the IMU",
           SHIPNAV_CFG(simulation.voyage.start.h_m));
  s.number("heading_deg", kDeg, closed_open(0.0, 360.0), 0.0, "start heading, clockwise from true north",
           SHIPNAV_CFG(simulation.voyage.start_heading_rad));
  s.number("speed_mps", kMps, closed(0.0, 50.0), 0.0, "start speed (0: departure from rest)",
           SHIPNAV_CFG(simulation.voyage.start_speed_mps));

  Keys v = k.sub("voyage");
  // NOTE: without legs the voyage is default_voyage_profile(duration_s) as a whole: its legs and the limits
  // and ramps it sizes so that every manoeuvre fits its leg (it raises the limits for voyages shorter than
  // ~1170 s). Limits given explicitly are kept; with explicit legs the plain VoyageProfile defaults apply.
  auto profile_default = [](double VoyageProfile::*member, const char* path) {
    return [member, path](Config& c, const std::function<bool(const std::string&)>& given) {
      if (given(path)) return;
      double value = given("simulation.voyage.legs") ? VoyageProfile{}.*member
                                                     : default_voyage_profile(c.simulation.duration_s).*member;
      // NOTE: VoyageProfile's 1 deg/s default is written as 0.0174532925199 (12 digits); the config default
      // is exactly 1 deg/s, so that it prints as 1 and not as 0.9999999999975193.
      if (member == &VoyageProfile::max_turn_rate_radps && value == VoyageProfile{}.max_turn_rate_radps) {
        value = 1.0 * kDegToRad;
      }
      c.simulation.voyage.*member = value;
    };
  };
  const std::string profile_text = " without legs: as sized by default_voyage_profile(duration_s)";
  KeyInfo* key = &v.number("max_accel_mps2", kMps2, open_closed(0.0, 2.0), 0.05, "longitudinal acceleration limit",
                           SHIPNAV_CFG(simulation.voyage.max_accel_mps2));
  key->default_value.reset();
  key->default_text = "`0.05`;" + profile_text;
  key->default_action = profile_default(&VoyageProfile::max_accel_mps2, "simulation.voyage.max_accel_mps2");
  key = &v.number("max_turn_rate_dps", kDegPerSec, open_closed(0.0, 10.0), 1.0, "turn-rate limit",
                  SHIPNAV_CFG(simulation.voyage.max_turn_rate_radps));
  key->default_value.reset();
  key->default_text = "`1`;" + profile_text;
  key->default_action = profile_default(&VoyageProfile::max_turn_rate_radps, "simulation.voyage.max_turn_rate_dps");
  key = &v.number("accel_ramp_s", kSec, open_closed(0.0, 600.0), 20.0,
                  "time over which the acceleration ramps (raised cosine) between 0 and max_accel_mps2",
                  SHIPNAV_CFG(simulation.voyage.accel_ramp_s));
  key->default_value.reset();
  key->default_text = "`20`;" + profile_text;
  key->default_action = profile_default(&VoyageProfile::accel_ramp_s, "simulation.voyage.accel_ramp_s");
  key = &v.number("turn_ramp_s", kSec, open_closed(0.0, 600.0), 10.0,
                  "time over which the turn rate ramps (raised cosine) between 0 and max_turn_rate_dps",
                  SHIPNAV_CFG(simulation.voyage.turn_ramp_s));
  key->default_value.reset();
  key->default_text = "`10`;" + profile_text;
  key->default_action = profile_default(&VoyageProfile::turn_ramp_s, "simulation.voyage.turn_ramp_s");
  auto legs = v.list<VoyageLeg>(
      "legs", "legs in order: each turns by heading_change_deg and changes speed to speed_mps, then holds",
      SHIPNAV_CFG(simulation.voyage.legs));
  legs.number("duration_s", kSec, open_closed(0.0, 1e6), std::nullopt, "length of the leg (required)",
              SHIPNAV_ELEM(VoyageLeg, duration_s))
      .number("speed_mps", kMps, closed(0.0, 50.0), std::nullopt, "speed to reach during the leg (required)",
              SHIPNAV_ELEM(VoyageLeg, speed_mps))
      .number("heading_change_deg", kDeg, closed(-3600.0, 3600.0), 0.0,
              "heading change during the leg, + clockwise (starboard)", SHIPNAV_ELEM(VoyageLeg, heading_change_rad));
  KeyInfo& lk = legs.list_key();
  lk.default_value.reset();
  lk.default_text = "default_voyage_profile(duration_s) (departure, cruise, turns, a speed change)";
  lk.default_action = [](Config& c, const std::function<bool(const std::string&)>&) {
    c.simulation.voyage.legs = default_voyage_profile(c.simulation.duration_s).legs;
  };

  Keys sea = k.sub("sea_state");
  sea.integer("components", closed(0, 64), 3, "sinusoids per axis (0: calm sea)",
              SHIPNAV_CFG(simulation.sea.components));
  sea.number("period_min_s", kSec, closed(0.5, 100.0), 5.0, "shortest wave period (drawn uniformly)",
             SHIPNAV_CFG(simulation.sea.period_min_s));
  sea.number("period_max_s", kSec, closed(0.5, 100.0), 15.0, "longest wave period",
             SHIPNAV_CFG(simulation.sea.period_max_s));
  sea.number("roll_amplitude_deg", kDeg, closed(0.0, 45.0), 3.0, "roll amplitude (envelope of the sum)",
             SHIPNAV_CFG(simulation.sea.roll_amplitude_rad));
  sea.number("pitch_amplitude_deg", kDeg, closed(0.0, 30.0), 1.0, "pitch amplitude",
             SHIPNAV_CFG(simulation.sea.pitch_amplitude_rad));
  sea.number("yaw_amplitude_deg", kDeg, closed(0.0, 30.0), 0.5, "yaw amplitude",
             SHIPNAV_CFG(simulation.sea.yaw_amplitude_rad));
  sea.number("heave_amplitude_m", kMeter, closed(0.0, 20.0), 0.5, "heave amplitude",
             SHIPNAV_CFG(simulation.sea.heave_amplitude_m));

  Keys hull = k.sub("hull");
  hull.number("turn_heel_factor", kNoUnit, closed(0.0, 20.0), 0.0,
              "heel in turns: roll = -factor * speed * turn rate / g, outward (the steady-turn balance; the factor is "
              "(KG - T/2) / GM, about 3 for a small ship: 1.8 deg in a 1 deg/s turn at 6 m/s); 0: rigid hull",
              SHIPNAV_CFG(simulation.hull.turn_heel_factor));
  hull.number("speed_trim_deg_per_mps2", kDegPerMps2, closed(-0.5, 0.5), 0.0,
              "running trim: pitch += k * speed^2, bow up (0.011: 0.4 deg at 6 m/s); 0: none",
              SHIPNAV_CFG(simulation.hull.speed_trim_rad_per_mps2));

  Keys tg = k.sub("tg");
  tg.boolean("earth_rate", true, "the ideal IMU includes the earth rate (false: paper-parity tests)",
             SHIPNAV_CFG(simulation.tg.earth_rate));
  tg.boolean("transport_rate", true, "the ideal IMU includes the transport rate", SHIPNAV_CFG(simulation.tg.transport_rate));

  Keys b = k.sub("injected_bias");
  b.vector<3>("gyro_dps", kDegPerSec, closed(-10.0, 10.0), Eigen::Vector3d(-0.0913, 0.102, 0.003585), true,
              "constant gyro bias added to the simulated IMU; default: paper Sim A",
              SHIPNAV_CFG(simulation.imu.errors.gyro_bias_radps));
  b.vector<3>("accel_mps2", kMps2, closed(-5.0, 5.0), Eigen::Vector3d(0.039, 0.016, -0.01033), true,
              "constant accelerometer bias added to the simulated IMU; default: paper Sim A",
              SHIPNAV_CFG(simulation.imu.errors.accel_bias_mps2));
}

}  // namespace schema

namespace {

using namespace schema;  // NOLINT: the section table below names the builders

/// One row per section, in document order: its path, doc, and the function adding its keys. Adding a section
/// (filter, init, dds, output) is one struct member in io::Config, one file io/config_section_<name>.cpp with
/// its `<name>_keys` (declared in io/config_keys.hpp) and one row here.
struct SectionRow {
  const char* path;
  const char* doc;
  void (*add_keys)(Keys&);
};

const SectionRow kSectionRows[] = {
    {"", "top level", top_level_keys},
    {"imu", "the IMU: rate, output kind, error model (the simulator draws from it, the EKF will take its noise "
            "model from it)",
     imu_keys},
    {"gnss", "the GNSS receiver: rate, mode, noise, antenna lever arm, outages", gnss_keys},
    {"gyrocompass", "the gyrocompass: rate, noise, resolution, latency, sentence, outages", gyrocompass_keys},
    {"speed_log", "the speed log (off by default)", speed_log_keys},
    {"simulation", "the simulated voyage: seed, duration, start, manoeuvres, sea state, injected biases",
     simulation_keys},
    {"filter", "the navigation filter (error-state EKF): states, bias model, aids, gates, recovery, health; the "
               "sensor noise, lever arm and latencies come from the sensor sections",
     filter_keys},
    {"init", "the bias initialization: strategy and its parameters, plugins, window, motion check, attitude source, "
             "trajectory generator, IMU resampling, time alignment, EKF seed",
     init_keys},
    {"init.xy", "X/Y accelerometer refinement by altitude-drift minimisation: method, residual, Ceres, grid, guard",
     init_xy_keys},
    {"input", "what `shipnav run` reads: recorded IMU CSV and NMEA files, a truth file, a live UDP port", input_keys},
    {"output", "files and NMEA output of a run: directory, navigation CSV, KML/GPX tracks, NMEA log and UDP", output_keys},
    {"dds", "the Fast DDS sink: domain, transport, topics with rate limits and QoS, ROS 2 topics, security", dds_keys},
};

// Docs of sub-sections (mappings inside a section).
const std::pair<const char*, const char*> kSubSectionDocs[] = {
    {"imu.noise", "IMU errors; per-axis keys take one number (all axes) or [x, y, z] in body FRD"},
    {"filter.bias_model", "stochastic model of the bias (and scale-factor) states"},
    {"filter.initial_sigma", "1-sigma of the initial state (before initialization seeds the biases)"},
    {"filter.alignment", "initial attitude and velocity from the data on a moving ship"},
    {"filter.gnss", "GNSS position / velocity aiding, gates, recovery and spoofing hold"},
    {"filter.heading", "gyrocompass heading aiding"},
    {"filter.speed_log", "speed log aiding (when speed_log.enabled)"},
    {"filter.hull", "zero lateral / vertical hull velocity pseudo-measurements"},
    {"filter.height", "external height aiding"},
    {"filter.sanity", "plausibility limits of the inputs"},
    {"filter.health", "mode timeouts and missing-aid alerts"},
    {"filter.mechanization", "strapdown mechanization switches"},
    {"input.imu", "the IMU CSV layout: columns, units, axis mapping, mounting, clock offset"},
    {"input.udp", "live NMEA over UDP (plain or IEC 61162-450)"},
    {"output.nmea", "NMEA 0183 output of the navigation solution"},
    {"output.nmea.udp", "NMEA output over UDP"},
    {"output.nmea.rates", "output rate of each sentence (0: off)"},
    {"gnss.ppp", "PPP mode only: the slowly varying position error and the reported quality"},
    {"simulation.start", "where and how the voyage starts"},
    {"simulation.voyage", "manoeuvre limits and the legs of the voyage"},
    {"simulation.sea_state", "sea-state motion: sums of sinusoids with periods drawn from the seed"},
    {"simulation.hull", "attitude response of the hull to the manoeuvres (heel in turns, running trim); 0: rigid hull"},
    {"simulation.tg", "physics of the ideal IMU (trajectory generator)"},
    {"simulation.injected_bias", "the truth biases of the simulated IMU (per axis, body FRD)"},
};

struct Tables {
  std::vector<KeyInfo> keys;
  std::vector<SectionInfo> sections;
  std::vector<CrossCheck> cross;
  std::map<std::string, std::size_t, std::less<>> by_path;
};

Tables build_tables() {
  Tables t;
  for (const SectionRow& row : kSectionRows) {
    const std::string path = row.path;
    if (!path.empty()) t.sections.push_back(SectionInfo{path, row.doc});
    Keys keys(&t.keys, path.empty() ? std::string() : path + ".");
    const std::size_t first = t.keys.size();
    row.add_keys(keys);
    // Sub-sections in order of first appearance.
    for (std::size_t i = first; i < t.keys.size(); ++i) {
      std::string parent = t.keys[i].list_path.empty() ? t.keys[i].parent() : std::string();
      if (parent.empty() || parent == path) continue;
      bool known = false;
      for (const auto& s : t.sections) known = known || s.path == parent;
      if (known) continue;
      std::string doc;
      for (const auto& [p, d] : kSubSectionDocs) {
        if (parent == p) doc = d;
      }
      t.sections.push_back(SectionInfo{parent, doc});
    }
  }
  for (std::size_t i = 0; i < t.keys.size(); ++i) t.by_path.emplace(t.keys[i].path, i);

  t.cross.push_back(CrossCheck{
      "simulation.sea_state.period_max_s",
      {"simulation.sea_state.period_min_s", "simulation.sea_state.period_max_s"},
      [](const Config& c) -> std::string {
        if (c.simulation.sea.period_max_s < c.simulation.sea.period_min_s) {
          return "must be >= period_min_s (" + config_text::format_number(c.simulation.sea.period_min_s) + " s)";
        }
        return {};
      }});
  return t;
}

const Tables& tables() {
  static const Tables t = build_tables();
  return t;
}

}  // namespace

const std::vector<KeyInfo>& config_schema() { return tables().keys; }
const std::vector<SectionInfo>& config_sections() { return tables().sections; }
const std::vector<CrossCheck>& config_cross_checks() { return tables().cross; }

const KeyInfo* find_key(std::string_view path) {
  const auto& t = tables();
  const auto it = t.by_path.find(path);
  return it == t.by_path.end() ? nullptr : &t.keys[it->second];
}

std::string schema_markdown() {
  std::ostringstream md;
  const auto& keys = config_schema();
  auto table_header = [&md]() {
    md << "| key | type | unit | default | range | description |\n";
    md << "|---|---|---|---|---|---|\n";
  };
  auto row = [&md](const KeyInfo& k, const std::string& shown) {
    std::string def;
    if (k.default_value) {
      def = "`" + format_value(k, *k.default_value) + "`";
    } else if (!k.default_text.empty()) {
      def = k.default_text;
    } else if (k.required) {
      def = "required";
    } else if (!k.one_of.empty()) {
      def = "unset";
    }
    std::string range = k.range ? "`" + k.range->to_string() + "`" : "";
    std::string doc = k.doc;
    if (!k.one_of.empty()) doc += " (one-of group `" + k.one_of + "`: set at most one)";
    md << "| `" << shown << "` | " << k.type_text() << " | " << k.unit.symbol << " | " << def << " | " << range
       << " | " << doc << " |\n";
  };
  // Top-level keys first, then one table per section (record fields listed under their list).
  md << "### Top level\n\n";
  table_header();
  for (const auto& k : keys) {
    if (k.parent().empty()) row(k, k.path);
  }
  for (const auto& s : config_sections()) {
    md << "\n### `" << s.path << "`\n\n" << s.doc << "\n\n";
    table_header();
    for (const auto& k : keys) {
      const std::string owner = config_text::parent_path(k.list_path.empty() ? k.path : k.list_path);
      if (owner != s.path) continue;
      const std::string shown = k.path.substr(s.path.size() + 1);
      row(k, shown);
    }
  }
  return md.str();
}

}  // namespace shipnav::io

#pragma once
// The fuzz entry points shared by the libFuzzer targets (tests/fuzz/*_fuzz.cpp, clang -fsanitize=fuzzer) and the
// corpus replay in the normal test suite (tests/io/fuzz_corpus_test.cpp, runs under ASan + UBSan in CI).
// Each takes arbitrary bytes, runs them through every public entry point of one parser with several option
// sets, and checks invariants (accounting closes, every accepted value finite and in range, times ordered).
// They return an empty string, or a description of the first invariant that failed.
// config_one_input needs the config loader (io/config*.cpp and what it validates against); the NMEA and CSV
// targets do not call it, so they link without it (an unused inline function is never emitted).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "io/config.hpp"
#include "io/imu_csv_reader.hpp"
#include "io/nmea_parse.hpp"
#include "io/nmea_stream.hpp"

namespace shipnav::fuzz {

namespace detail {

constexpr double kPi = 3.141592653589793;

inline bool fin(double v) { return std::isfinite(v); }

inline std::string check_message(const io::NmeaMessage& m) {
  using namespace io;
  constexpr TimeNs kDay = 86'400LL * 1'000'000'000LL;
  auto tod_ok = [kDay](TimeNs t) { return t >= 0 && t < kDay; };
  auto opt_fin = [](const std::optional<double>& v) { return !v || std::isfinite(*v); };
  if (const auto* g = std::get_if<ParsedGga>(&m.data)) {
    if (!tod_ok(g->time_of_day_ns)) return "GGA time of day out of range";
    if (g->has_position && !(std::fabs(g->lat_rad) <= kPi / 2 && std::fabs(g->lon_rad) <= kPi)) return "GGA position";
    if (!opt_fin(g->hdop) || !opt_fin(g->altitude_msl_m) || !opt_fin(g->geoid_separation_m)) return "GGA non-finite";
    if (g->quality < 0 || g->quality > 9) return "GGA quality";
  } else if (const auto* r = std::get_if<ParsedRmc>(&m.data)) {
    if (!tod_ok(r->time_of_day_ns)) return "RMC time of day";
    if (r->cog_rad && !(*r->cog_rad >= 0 && *r->cog_rad < 2 * kPi)) return "RMC COG";
    if (r->sog_mps && !(*r->sog_mps >= 0 && fin(*r->sog_mps))) return "RMC SOG";
    if (r->valid && !r->has_position) return "RMC valid without position";
  } else if (const auto* h = std::get_if<ParsedHdt>(&m.data)) {
    if (h->heading_rad && !(*h->heading_rad >= 0 && *h->heading_rad < 2 * kPi)) return "HDT heading";
  } else if (const auto* t = std::get_if<ParsedThs>(&m.data)) {
    if (t->heading_rad && !(*t->heading_rad >= 0 && *t->heading_rad < 2 * kPi)) return "THS heading";
  } else if (const auto* p = std::get_if<ParsedPashr>(&m.data)) {
    if (!tod_ok(p->time_of_day_ns) || !fin(p->roll_rad) || !fin(p->pitch_rad) || !opt_fin(p->heave_m)) return "PASHR";
  } else if (const auto* z = std::get_if<ParsedZda>(&m.data)) {
    if (!tod_ok(z->time_of_day_ns) || z->date.month < 1 || z->date.month > 12 || z->date.day < 1) return "ZDA";
  } else if (const auto* o = std::get_if<ParsedRot>(&m.data)) {
    if (!opt_fin(o->rate_radps)) return "ROT";
  }
  return {};
}

template <class T>
std::string check_order(const std::vector<T>& v, const char* what) {
  for (std::size_t i = 1; i < v.size(); ++i) {
    if (v[i].t_ns < v[i - 1].t_ns) return std::string(what) + " time goes back";
  }
  return {};
}

inline std::string check_stream(const io::NmeaStreamDecoder& d) {
  const io::NmeaStreamReport& r = d.report();
  if (r.lines != r.accepted + r.rejected) return "accounting: lines != accepted + rejected after finish()";
  std::uint64_t sum = 0;
  for (auto n : r.rejected_by_reason) sum += n;
  if (sum != r.rejected) return "accounting: reasons do not sum to rejected";
  if (r.issues.size() + r.issues_not_listed != r.rejected) return "accounting: issues";
  if (r.rejected_for(io::NmeaReject::kNone) != 0) return "accounting: rejected with reason none";
  const io::NmeaSamples& s = d.samples();
  for (const auto& f : s.gnss) {
    if (!(std::fabs(f.lat_rad) <= kPi / 2 && std::fabs(f.lon_rad) <= kPi && fin(f.h_m) && f.v_n_mps.allFinite())) {
      return "GnssFix value";
    }
  }
  for (const auto& h : s.heading) {
    if (!(h.heading_rad >= 0 && h.heading_rad < 2 * kPi)) return "HeadingSample value";
  }
  for (const auto& v : s.speed_log) {
    if (!fin(v.v_longitudinal_mps) || !fin(v.v_transverse_mps)) return "SpeedLogSample value";
  }
  for (const auto& a : s.attitude) {
    if (!fin(a.roll_rad) || !fin(a.pitch_rad) || !fin(a.heading_rad) || !fin(a.heave_m)) return "Attitude value";
  }
  for (const auto& o : s.rate_of_turn) {
    if (!fin(o.rate_radps)) return "ROT value";
  }
  std::string e = check_order(s.gnss, "gnss");
  if (e.empty()) e = check_order(s.heading, "heading");
  if (e.empty()) e = check_order(s.speed_log, "speed_log");
  if (e.empty()) e = check_order(s.rate_of_turn, "rate_of_turn");
  if (e.empty()) e = check_order(s.attitude, "attitude");
  if (e.empty() && s.size() > 2 * r.accepted) return "more samples than accepted lines allow";
  return e;
}

}  // namespace detail

/// NMEA: parse_nmea per line (strict and lenient), the stream decoder over the text (default options; lenient
/// with an initial date, no early flush, both speed-log pairs), and the bytes as one datagram.
inline std::string nmea_one_input(const std::uint8_t* data, std::size_t size) {
  using namespace io;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  NmeaParseOptions lenient;
  lenient.checksum = ChecksumPolicy::kIgnoreMismatch;
  lenient.accept_lowercase_checksum = true;
  lenient.max_sentence_length = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(pos, end - pos);
    const NmeaParseOptions* const option_sets[] = {nullptr, &lenient};
    for (const NmeaParseOptions* o : option_sets) {
      const auto r = o ? parse_nmea(line, *o) : parse_nmea(line);
      if (r.ok()) {
        if (std::string e = detail::check_message(r.value()); !e.empty()) return e;
      } else if (r.reason() == NmeaReject::kNone || r.reason() >= NmeaReject::kCount) {
        return "failed parse without a reason";
      }
    }
    pos = end + 1;
  }
  {
    NmeaStreamDecoder d("fuzz");
    d.feed_text(text);
    d.finish();
    if (std::string e = detail::check_stream(d); !e.empty()) return "default: " + e;
  }
  {
    NmeaStreamOptions o;
    o.parse = lenient;
    o.initial_date = NmeaDate{2026, 1, 1};
    o.early_epoch_flush = false;
    o.speed_log_reference = SpeedLogReference::kBoth;
    o.max_undated_samples = 8;
    o.max_issues = 4;
    NmeaStreamDecoder d("fuzz-lenient", o);
    d.feed_text(text);
    d.flush_epoch();
    d.feed_line(text, 99, 1767225600LL * 1'000'000'000LL);
    d.finish();
    if (std::string e = detail::check_stream(d); !e.empty()) return "lenient: " + e;
  }
  {
    NmeaStreamDecoder d("fuzz-udp");
    d.feed_datagram(text, 1, 1767225600LL * 1'000'000'000LL);
    d.feed_datagram(std::string("UdPbC\0", 6) + std::string(text), 2);
    d.finish();
    if (std::string e = detail::check_stream(d); !e.empty()) return "datagram: " + e;
  }
  return {};
}

/// IMU CSV: the simulator layout (auto), a custom layout (seconds, deg/s, g, semicolons off), and increments
/// without an interval column; plus the number parsers on the raw input.
inline std::string csv_one_input(const std::uint8_t* data, std::size_t size) {
  using namespace io;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto check = [](const ImuCsvResult& r) -> std::string {
    const ImuCsvReport& rep = r.report;
    if (rep.accepted + rep.rejected != rep.data_rows) return "accounting: accepted + rejected != rows";
    if (r.samples.size() != rep.accepted) return "accounting: samples != accepted";
    if (rep.issues.size() + rep.issues_not_listed != rep.rejected) return "accounting: issues";
    for (std::size_t i = 0; i < r.samples.size(); ++i) {
      const ImuSample& s = r.samples[i];
      if (!s.gyro.allFinite() || !s.accel.allFinite()) return "non-finite sample";
      if (i > 0 && s.t_ns <= r.samples[i - 1].t_ns) return "time not increasing";
      if (s.kind == ImuKind::kIncrement && s.dt_ns <= 0) return "non-positive interval";
    }
    return {};
  };
  ImuCsvOptions custom;
  custom.simulator_layout = false;
  custom.time_column = "t";
  custom.time_unit = ImuTimeUnit::kSeconds;
  custom.gyro_columns = {"wx", "wy", "wz"};
  custom.accel_columns = {"ax", "ay", "az"};
  custom.gyro_unit = ImuGyroUnit::kDegPerSecond;
  custom.accel_unit = ImuAccelUnit::kStandardGravity;
  custom.axis_map = {2, 0, 1};
  custom.axis_sign = {-1, 1, -1};
  custom.mounting.roll_rad = 0.1;
  custom.max_issues = 3;
  ImuCsvOptions inc = custom;
  inc.kind = ImuKind::kIncrement;
  inc.gyro_unit = ImuGyroUnit::kDegree;
  inc.accel_unit = ImuAccelUnit::kMetrePerSecond;
  inc.dt_column = "";
  inc.first_interval_ns = 1000;
  inc.time_unit = ImuTimeUnit::kMicroseconds;
  const ImuCsvOptions* const option_sets[] = {nullptr, &custom, &inc};
  for (const ImuCsvOptions* o : option_sets) {
    try {
      const ImuCsvResult r = o ? read_imu_csv_text(text, "fuzz.csv", *o) : read_imu_csv_text(text, "fuzz.csv");
      if (std::string e = check(r); !e.empty()) return e;
    } catch (const ImuCsvFormatError&) {
      // a missing header / column is a whole-file error: allowed
    }
  }
  TimeNs t = 0;
  double v = 0.0;
  const std::string_view head = text.substr(0, std::min<std::size_t>(text.size(), 64));
  for (ImuTimeUnit u : {ImuTimeUnit::kNanoseconds, ImuTimeUnit::kSeconds}) {
    if (parse_csv_time(head, u, &t) == CsvReject::kCount) return "bad reason";
  }
  if (parse_csv_double(head, &v) == CsvReject::kNone && !std::isfinite(v)) return "parse_csv_double accepted non-finite";
  return {};
}

/// YAML config: the bytes as a config file, and each of their first three lines as a `--set` override on top
/// of the defaults. The documented contract of load_config_string is: a valid Config, or io::ConfigError (with
/// at least one issue and a message); any other exception is a finding. A Config that loads must survive the
/// documented round trip: load_config_string(to_yaml(c)) loads and prints the same text again.
inline std::string config_one_input(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  auto load = [](const std::string& yaml, const std::vector<std::string>& overrides, const char* what) -> std::string {
    try {
      const io::Config c = io::load_config_string(yaml, "fuzz.yaml", overrides);
      const std::string printed = io::to_yaml(c);
      try {
        const io::Config back = io::load_config_string(printed, "fuzz-roundtrip.yaml");
        if (io::to_yaml(back) != printed) return std::string(what) + ": to_yaml round trip changed the config";
      } catch (const io::ConfigError& e) {
        return std::string(what) + ": to_yaml output does not load: " + e.what();
      }
      return {};
    } catch (const io::ConfigError& e) {
      if (e.issues().empty()) return std::string(what) + ": ConfigError without issues";
      // (what() is a C string: an override echoed with a NUL byte in it reads short there; the issues hold it.)
      for (const io::ConfigIssue& i : e.issues()) {
        if (i.message.empty()) return std::string(what) + ": ConfigError issue without a message";
      }
      return {};
    } catch (const std::exception& e) {
      return std::string(what) + ": undocumented exception: " + e.what();
    } catch (...) {
      return std::string(what) + ": non-standard exception";
    }
  };
  if (std::string e = load(text, {}, "file"); !e.empty()) return e;
  std::size_t pos = 0;
  for (int i = 0; i < 3 && pos < text.size(); ++i) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(pos, end - pos);
    if (std::string e = load("", {line}, "override"); !e.empty()) return e + " (override '" + line + "')";
    pos = end + 1;
  }
  return {};
}

}  // namespace shipnav::fuzz

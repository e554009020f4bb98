#include "io/nmea_parse.hpp"

#include <charconv>
#include <cmath>
#include <limits>
#include <system_error>

#include "io/utc_time.hpp"

namespace shipnav::io {
namespace {

constexpr double kDegToRad = 0.017453292519943295;
constexpr double kMpsPerKnot = 1852.0 / 3600.0;
constexpr double kMpsPerKmh = 1000.0 / 3600.0;

using R = NmeaReject;

// Returns the failure from the enclosing decoder when `expr` (an NmeaReject) is not kNone.
#define NMEA_TRY(field_no, expr)                                  \
  do {                                                            \
    const NmeaReject nmea_try_r_ = (expr);                        \
    if (nmea_try_r_ != NmeaReject::kNone) {                       \
      return NmeaFailure{nmea_try_r_, (field_no)};                \
    }                                                             \
  } while (0)

constexpr bool is_digit(char c) noexcept { return c >= '0' && c <= '9'; }
constexpr bool is_upper_alnum(char c) noexcept { return (c >= 'A' && c <= 'Z') || is_digit(c); }

int hex_value(char c, bool lowercase_ok) noexcept {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (lowercase_ok && c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

bool all_digits(std::string_view s) noexcept {
  for (char c : s) {
    if (!is_digit(c)) return false;
  }
  return !s.empty();
}

/// Unsigned digit run -> integer (caller guarantees digits only and a length that fits).
std::int64_t digits_value(std::string_view s) noexcept {
  std::int64_t v = 0;
  for (char c : s) v = v * 10 + (c - '0');
  return v;
}

/// Checks "*hh" (hh = two hex digits) at the end of `text` and the XOR of text[from, star). Returns the
/// position of '*' through star_out (npos when there is none).
R check_checksum(std::string_view text, std::size_t from, const NmeaParseOptions& o, R missing_reason,
                 R mismatch_reason, std::size_t* star_out) noexcept {
  const std::size_t star = text.find('*', from);
  *star_out = star;
  if (star == std::string_view::npos) {
    return o.checksum == ChecksumPolicy::kRequired ? missing_reason : R::kNone;
  }
  if (text.size() - star != 3) return mismatch_reason == R::kTagBlockChecksum ? R::kTagBlockChecksum
                                                                               : R::kBadChecksumFormat;
  const int hi = hex_value(text[star + 1], o.accept_lowercase_checksum);
  const int lo = hex_value(text[star + 2], o.accept_lowercase_checksum);
  if (hi < 0 || lo < 0) {
    return mismatch_reason == R::kTagBlockChecksum ? R::kTagBlockChecksum : R::kBadChecksumFormat;
  }
  const auto expected = static_cast<std::uint8_t>(hi * 16 + lo);
  if (nmea_xor(text.substr(from, star - from)) != expected && o.checksum != ChecksumPolicy::kIgnoreMismatch) {
    return mismatch_reason;
  }
  return R::kNone;
}

/// TAG block "c:" value -> ns since 1970.
R parse_unix_time(std::string_view v, TagTimeUnit unit, TimeNs* out) noexcept {
  const std::size_t dot = v.find('.');
  const std::string_view ip = v.substr(0, dot);
  const std::string_view fp = dot == std::string_view::npos ? std::string_view{} : v.substr(dot + 1);
  if (!all_digits(ip) || ip.size() > 15) return R::kBadTagBlock;
  if (dot != std::string_view::npos && (fp.empty() || fp.size() > 9 || !all_digits(fp))) return R::kBadTagBlock;
  const bool ms = unit == TagTimeUnit::kMilliseconds || (unit == TagTimeUnit::kAuto && ip.size() >= 12);
  const std::int64_t whole = digits_value(ip);
  std::int64_t frac_ns = 0;  // fraction of the unit, scaled to 1e9
  if (!fp.empty()) {
    frac_ns = digits_value(fp);
    for (std::size_t i = fp.size(); i < 9; ++i) frac_ns *= 10;
  }
  const std::int64_t unit_ns = ms ? 1'000'000 : kNsPerSecond;
  // Keep two days of headroom below the int64 ns limit (April 2262) for the day arithmetic of the stream.
  constexpr std::int64_t kMax = std::numeric_limits<std::int64_t>::max() - 2 * 86'400 * kNsPerSecond;
  if (whole > kMax / unit_ns) return R::kBadTagBlock;
  const std::int64_t t = whole * unit_ns + (ms ? frac_ns / 1000 : frac_ns);
  if (t > kMax) return R::kBadTagBlock;
  *out = t;
  return R::kNone;
}

// ---- field helpers ---------------------------------------------------------------------------------------

R opt_decimal(std::string_view f, std::optional<double>* out) noexcept {
  out->reset();
  if (f.empty()) return R::kNone;
  double v = 0.0;
  const R r = parse_nmea_decimal(f, &v);
  if (r != R::kNone) return r;
  *out = v;
  return R::kNone;
}

R opt_range(std::string_view f, double lo, double hi, std::optional<double>* out) noexcept {
  const R r = opt_decimal(f, out);
  if (r != R::kNone) return r;
  if (*out && (**out < lo || **out > hi)) return R::kOutOfRange;
  return R::kNone;
}

R opt_nonneg(std::string_view f, std::optional<double>* out) noexcept {
  return opt_range(f, 0.0, std::numeric_limits<double>::max(), out);
}

/// An angle in [0, 360) deg -> rad.
R opt_angle360(std::string_view f, std::optional<double>* out_rad) noexcept {
  const R r = opt_decimal(f, out_rad);
  if (r != R::kNone) return r;
  if (*out_rad) {
    if (**out_rad < 0.0 || **out_rad >= 360.0) return R::kOutOfRange;
    **out_rad *= kDegToRad;
  }
  return R::kNone;
}

/// Sigma in degrees (>= 0) -> rad.
R opt_sigma_deg(std::string_view f, std::optional<double>* out_rad) noexcept {
  const R r = opt_nonneg(f, out_rad);
  if (r == R::kNone && *out_rad) **out_rad *= kDegToRad;
  return r;
}

/// A speed in `unit_mps` per unit -> m/s, |v| <= max_speed_mps, negative only when allowed.
R opt_speed(std::string_view f, double unit_mps, bool allow_negative, const NmeaParseOptions& o,
            std::optional<double>* out) noexcept {
  const R r = opt_decimal(f, out);
  if (r != R::kNone) return r;
  if (*out) {
    const double v = **out * unit_mps;
    // The limit is inclusive; the relative slack absorbs the unit conversion's rounding (100.000 kn is
    // 100 * 1852 / 3600 m/s computed two ways).
    if ((!allow_negative && v < 0.0) || std::fabs(v) > o.max_speed_mps * (1.0 + 1e-12)) return R::kOutOfRange;
    *out = v;
  }
  return R::kNone;
}

R opt_int(std::string_view f, std::int64_t lo, std::int64_t hi, std::optional<int>* out) noexcept {
  out->reset();
  if (f.empty()) return R::kNone;
  std::int64_t v = 0;
  const R r = parse_nmea_integer(f, &v);
  if (r != R::kNone) return r;
  if (v < lo || v > hi) return R::kOutOfRange;
  *out = static_cast<int>(v);
  return R::kNone;
}

/// A one-letter field from `allowed`; empty -> nullopt.
R opt_indicator(std::string_view f, std::string_view allowed, std::optional<char>* out) noexcept {
  out->reset();
  if (f.empty()) return R::kNone;
  if (f.size() != 1 || allowed.find(f[0]) == std::string_view::npos) return R::kBadIndicator;
  *out = f[0];
  return R::kNone;
}

/// A unit letter that must be `unit` or empty.
R unit_letter(std::string_view f, char unit) noexcept {
  if (f.empty() || (f.size() == 1 && f[0] == unit)) return R::kNone;
  return R::kBadIndicator;
}

/// A required A/V status -> true for A.
R req_status(std::string_view f, bool* valid) noexcept {
  if (f.empty()) return R::kMissingField;
  if (f == "A") {
    *valid = true;
    return R::kNone;
  }
  if (f == "V") {
    *valid = false;
    return R::kNone;
  }
  return R::kBadIndicator;
}

/// Latitude (fields i, i+1) and longitude (fields i+2, i+3); all four empty -> no position.
NmeaFailure position(const NmeaSentence& s, int i, bool* has, double* lat, double* lon) noexcept {
  *has = false;
  if (s.field(i).empty() && s.field(i + 1).empty() && s.field(i + 2).empty() && s.field(i + 3).empty()) {
    return {};
  }
  int off = 0;
  R r = parse_nmea_angle_dm(s.field(i), s.field(i + 1), true, lat, &off);
  if (r != R::kNone) return {r, i + off};
  r = parse_nmea_angle_dm(s.field(i + 2), s.field(i + 3), false, lon, &off);
  if (r != R::kNone) return {r, i + 2 + off};
  *has = true;
  return {};
}

NmeaFailure field_count(const NmeaSentence& s, int lo, int hi) noexcept {
  if (s.field_count < lo || s.field_count > hi) return {R::kWrongFieldCount, 0};
  return {};
}

}  // namespace

// ---- names ---------------------------------------------------------------------------------------------------

const char* to_string(NmeaReject reason) noexcept {
  switch (reason) {
    case R::kNone: return "none";
    case R::kEmptyLine: return "empty_line";
    case R::kNoStartDelimiter: return "no_start_delimiter";
    case R::kTooLong: return "too_long";
    case R::kBadCharacter: return "bad_character";
    case R::kMissingChecksum: return "missing_checksum";
    case R::kBadChecksumFormat: return "bad_checksum_format";
    case R::kChecksumMismatch: return "checksum_mismatch";
    case R::kBadAddress: return "bad_address";
    case R::kUnsupportedSentence: return "unsupported_sentence";
    case R::kBadTagBlock: return "bad_tag_block";
    case R::kTagBlockChecksum: return "tag_block_checksum";
    case R::kWrongFieldCount: return "wrong_field_count";
    case R::kMissingField: return "missing_field";
    case R::kBadNumber: return "bad_number";
    case R::kNonFinite: return "non_finite";
    case R::kOutOfRange: return "out_of_range";
    case R::kBadTime: return "bad_time";
    case R::kBadDate: return "bad_date";
    case R::kBadIndicator: return "bad_indicator";
    case R::kNoFix: return "no_fix";
    case R::kExcludedByOptions: return "excluded_by_options";
    case R::kNoTimeReference: return "no_time_reference";
    case R::kNoDate: return "no_date";
    case R::kTimeWentBack: return "time_went_back";
    case R::kDuplicateEpoch: return "duplicate_epoch";
    case R::kLateForEpoch: return "late_for_epoch";
    case R::kEpochWithoutPosition: return "epoch_without_position";
    case R::kBadDatagram: return "bad_datagram";
    case R::kCount: break;
  }
  return "unknown";
}

const char* to_string(NmeaSentenceType type) noexcept {
  static constexpr const char* kNames[] = {"GGA", "RMC", "VTG", "GST", "ZDA", "HDT",
                                           "THS", "ROT", "VBW", "VHW", "PASHR"};
  const auto i = static_cast<std::size_t>(type);
  return i < sizeof(kNames) / sizeof(kNames[0]) ? kNames[i] : "unknown";
}

// ---- field-level helpers -------------------------------------------------------------------------------------

NmeaReject parse_nmea_decimal(std::string_view text, double* out) noexcept {
  if (text.empty()) return R::kMissingField;
  std::size_t i = 0;
  if (text[0] == '+' || text[0] == '-') i = 1;
  std::size_t digits = 0;
  bool dot = false;
  bool strict = true;
  for (std::size_t k = i; k < text.size(); ++k) {
    const char c = text[k];
    if (is_digit(c)) {
      ++digits;
    } else if (c == '.' && !dot) {
      dot = true;
    } else {
      strict = false;
      break;
    }
  }
  // std::from_chars accepts a leading '-' but not '+'.
  const char* first = text.data() + (text[0] == '+' ? 1 : 0);
  const char* last = text.data() + text.size();
  if (strict && digits > 0) {
    double v = 0.0;
    const auto res = std::from_chars(first, last, v, std::chars_format::fixed);
    if (res.ec == std::errc::result_out_of_range) return R::kNonFinite;
    if (res.ec != std::errc() || res.ptr != last) return R::kBadNumber;
    if (!std::isfinite(v)) return R::kNonFinite;
    *out = v;
    return R::kNone;
  }
  // Not a plain decimal: tell "nan" / "inf" / "1e999" (non-finite) apart from other junk.
  if (text[0] == '+' && text.size() > 1 && (text[1] == '+' || text[1] == '-')) return R::kBadNumber;
  double v = 0.0;
  const auto res = std::from_chars(first, last, v, std::chars_format::general);
  if (res.ptr == last && (res.ec == std::errc::result_out_of_range || (res.ec == std::errc() && !std::isfinite(v)))) {
    return R::kNonFinite;
  }
  return R::kBadNumber;
}

NmeaReject parse_nmea_integer(std::string_view text, std::int64_t* out) noexcept {
  if (text.empty()) return R::kMissingField;
  const std::size_t i = (text[0] == '+' || text[0] == '-') ? 1 : 0;
  if (!all_digits(text.substr(i))) return R::kBadNumber;
  const char* first = text.data() + (text[0] == '+' ? 1 : 0);
  const char* last = text.data() + text.size();
  std::int64_t v = 0;
  const auto res = std::from_chars(first, last, v);
  if (res.ec == std::errc::result_out_of_range) return R::kOutOfRange;
  if (res.ec != std::errc() || res.ptr != last) return R::kBadNumber;
  *out = v;
  return R::kNone;
}

NmeaReject parse_nmea_time_of_day(std::string_view text, TimeNs* out) noexcept {
  if (text.empty()) return R::kMissingField;
  if (text.size() < 6 || !all_digits(text.substr(0, 6))) return R::kBadTime;
  std::int64_t frac_ns = 0;
  if (text.size() > 6) {
    if (text[6] != '.') return R::kBadTime;
    const std::string_view fp = text.substr(7);
    if (fp.size() > 9 || (!fp.empty() && !all_digits(fp))) return R::kBadTime;
    frac_ns = fp.empty() ? 0 : digits_value(fp);
    for (std::size_t i = fp.size(); i < 9; ++i) frac_ns *= 10;
  }
  const std::int64_t hh = digits_value(text.substr(0, 2));
  const std::int64_t mm = digits_value(text.substr(2, 2));
  const std::int64_t ss = digits_value(text.substr(4, 2));
  // NOTE: a leap second (ss = 60) is refused: TimeNs is leap-second-free POSIX time and has no name for it.
  if (hh >= 24 || mm >= 60 || ss >= 60) return R::kBadTime;
  *out = ((hh * 60 + mm) * 60 + ss) * kNsPerSecond + frac_ns;
  return R::kNone;
}

NmeaReject parse_nmea_angle_dm(std::string_view value, std::string_view hemisphere, bool latitude,
                               double* out_rad, int* bad_field_offset) noexcept {
  *bad_field_offset = 0;
  if (value.empty()) return R::kMissingField;
  const std::size_t dot = value.find('.');
  const std::string_view ip = value.substr(0, dot);
  const std::string_view fp = dot == std::string_view::npos ? std::string_view{} : value.substr(dot + 1);
  const std::size_t max_int_digits = latitude ? 4 : 5;
  // NOTE: at least "dmm": decimal degrees sent by mistake ("48.1173") are refused instead of being read as
  // 0 deg 48.1173 min.
  if (!all_digits(ip) || (!fp.empty() && !all_digits(fp))) {
    double tmp = 0.0;
    const R r = parse_nmea_decimal(value, &tmp);
    return r == R::kNonFinite ? R::kNonFinite : R::kBadNumber;
  }
  if (ip.size() < 3 || ip.size() > max_int_digits) return R::kBadNumber;
  const std::int64_t degrees = digits_value(ip.substr(0, ip.size() - 2));
  double minutes = 0.0;
  const std::string_view mtext = value.substr(ip.size() - 2);
  const auto res = std::from_chars(mtext.data(), mtext.data() + mtext.size(), minutes, std::chars_format::fixed);
  if (res.ec != std::errc() || res.ptr != mtext.data() + mtext.size()) return R::kBadNumber;
  if (minutes >= 60.0) return R::kOutOfRange;
  const double deg = static_cast<double>(degrees) + minutes / 60.0;
  if (deg > (latitude ? 90.0 : 180.0)) return R::kOutOfRange;
  *bad_field_offset = 1;
  if (hemisphere.empty()) return R::kMissingField;
  if (hemisphere.size() != 1) return R::kBadIndicator;
  const char h = hemisphere[0];
  double sign = 0.0;
  if (latitude) {
    sign = h == 'N' ? 1.0 : (h == 'S' ? -1.0 : 0.0);
  } else {
    sign = h == 'E' ? 1.0 : (h == 'W' ? -1.0 : 0.0);
  }
  if (sign == 0.0) return R::kBadIndicator;
  *bad_field_offset = 0;
  *out_rad = sign * deg * kDegToRad;
  return R::kNone;
}

bool faa_mode_is_valid(char mode) noexcept {
  return mode == 'A' || mode == 'D' || mode == 'P' || mode == 'R' || mode == 'F';
}

// ---- framing ------------------------------------------------------------------------------------------------

std::uint8_t nmea_xor(std::string_view payload) noexcept {
  std::uint8_t x = 0;
  for (char c : payload) x = static_cast<std::uint8_t>(x ^ static_cast<std::uint8_t>(c));
  return x;
}

NmeaFailure parse_tag_block(std::string_view body, const NmeaParseOptions& o, NmeaTagBlock* out) noexcept {
  *out = NmeaTagBlock{};
  out->present = true;
  for (char c : body) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u > 0x7E || c == '$' || c == '!' || c == '\\' || c == '~') return {R::kBadCharacter, 0};
  }
  std::size_t star = std::string_view::npos;
  const R r = check_checksum(body, 0, o, R::kTagBlockChecksum, R::kTagBlockChecksum, &star);
  if (r != R::kNone) return {r, 0};
  std::string_view params = body.substr(0, star);
  if (params.empty()) return {R::kBadTagBlock, 0};
  while (true) {
    const std::size_t comma = params.find(',');
    const std::string_view p = params.substr(0, comma);
    if (p.size() < 2 || p[1] != ':' || p[0] < 'a' || p[0] > 'z') return {R::kBadTagBlock, 0};
    const std::string_view v = p.substr(2);
    switch (p[0]) {
      case 'c': {
        TimeNs t = 0;
        if (parse_unix_time(v, o.tag_time_unit, &t) != R::kNone) return {R::kBadTagBlock, 0};
        out->unix_time_ns = t;
        break;
      }
      case 'n': {
        std::int64_t n = 0;
        if (!all_digits(v) || parse_nmea_integer(v, &n) != R::kNone) return {R::kBadTagBlock, 0};
        out->line_count = n;
        break;
      }
      case 's': out->source = v; break;
      case 'd': out->destination = v; break;
      case 'g': out->group = v; break;
      case 't': out->text = v; break;
      default: break;  // other parameters (r: relative time, ...) are allowed and ignored
    }
    if (comma == std::string_view::npos) break;
    params.remove_prefix(comma + 1);
  }
  return {};
}

NmeaFailure tokenize_nmea(std::string_view line, const NmeaParseOptions& o, NmeaSentence* out) noexcept {
  while (!line.empty()) {
    const char c = line.back();
    if (c != '\r' && c != '\n' && c != ' ' && c != '\t') break;
    line.remove_suffix(1);
  }
  if (line.empty()) return {R::kEmptyLine, 0};
  if (line.size() > kNmeaHardMaxLength) return {R::kTooLong, 0};
  out->tag = NmeaTagBlock{};
  // TAG blocks; consecutive ones (e.g. a logger's "\c:...\" after a 61162-450 "\s:...,n:...\") are merged,
  // later parameters overriding earlier ones.
  for (int blocks = 0; !line.empty() && line[0] == '\\'; ++blocks) {
    if (blocks == 4) return {R::kBadTagBlock, 0};
    const std::size_t end = line.find('\\', 1);
    if (end == std::string_view::npos) return {R::kBadTagBlock, 0};
    NmeaTagBlock tb;
    const NmeaFailure f = parse_tag_block(line.substr(1, end - 1), o, &tb);
    if (f.reason != R::kNone) return f;
    NmeaTagBlock& t = out->tag;
    t.present = true;
    if (tb.unix_time_ns) t.unix_time_ns = tb.unix_time_ns;
    if (!tb.source.empty()) t.source = tb.source;
    if (!tb.destination.empty()) t.destination = tb.destination;
    if (tb.line_count) t.line_count = tb.line_count;
    if (!tb.group.empty()) t.group = tb.group;
    if (!tb.text.empty()) t.text = tb.text;
    line.remove_prefix(end + 1);
  }
  if (line.empty()) return {R::kNoStartDelimiter, 0};
  const char start = line[0];
  if (start != '$' && start != '!') return {R::kNoStartDelimiter, 0};
  // Length including '$' and the CR LF that ends every sentence on the wire.
  if (o.max_sentence_length != 0 && line.size() + 2 > o.max_sentence_length) return {R::kTooLong, 0};
  std::size_t star = std::string_view::npos;
  for (std::size_t i = 1; i < line.size(); ++i) {
    const char c = line[i];
    const auto u = static_cast<unsigned char>(c);
    if (c == '*' && star == std::string_view::npos) {
      star = i;
      continue;
    }
    if (u < 0x20 || u > 0x7E || c == '$' || c == '!' || c == '\\' || c == '^' || c == '~') {
      return {R::kBadCharacter, 0};
    }
    if (c == '*') return {R::kBadChecksumFormat, 0};  // a second '*'
  }
  const R cr = check_checksum(line, 1, o, R::kMissingChecksum, R::kChecksumMismatch, &star);
  if (cr != R::kNone) return {cr, 0};
  out->checksum_present = star != std::string_view::npos;
  const std::string_view payload = line.substr(1, star == std::string_view::npos ? std::string_view::npos : star - 1);

  const std::size_t comma = payload.find(',');
  const std::string_view address = payload.substr(0, comma);
  for (char c : address) {
    if (!is_upper_alnum(c)) return {R::kBadAddress, 0};
  }
  out->address = address;
  if (!address.empty() && address[0] == 'P') {
    if (address.size() < 2 || address.size() > 9) return {R::kBadAddress, 0};
    out->proprietary = true;
    out->talker = address.substr(0, 1);
    out->formatter = address.substr(1);
  } else {
    if (address.size() != 5) return {R::kBadAddress, 0};
    out->proprietary = false;
    out->talker = address.substr(0, 2);
    out->formatter = address.substr(2);
  }
  if (start == '!') return {R::kUnsupportedSentence, 0};

  out->field_count = 0;
  if (comma != std::string_view::npos) {
    std::string_view rest = payload.substr(comma + 1);
    while (true) {
      if (out->field_count >= kNmeaMaxFields) return {R::kWrongFieldCount, 0};
      const std::size_t next = rest.find(',');
      out->fields[static_cast<std::size_t>(out->field_count++)] = rest.substr(0, next);
      if (next == std::string_view::npos) break;
      rest.remove_prefix(next + 1);
    }
  }
  return {};
}

// ---- decoders -----------------------------------------------------------------------------------------------

NmeaResult<ParsedGga> decode_gga(const NmeaSentence& s, const NmeaParseOptions& o) {
  // NOTE: 12 or 13 fields accepted: old receivers drop the trailing (null) DGPS age / station fields.
  if (const auto f = field_count(s, 12, 14); f.reason != R::kNone) return f;
  ParsedGga g;
  NMEA_TRY(1, parse_nmea_time_of_day(s.field(1), &g.time_of_day_ns));
  std::optional<int> q;
  NMEA_TRY(6, opt_int(s.field(6), 0, 9, &q));
  if (!q) return NmeaFailure{R::kMissingField, 6};
  g.quality = *q;
  if (const auto f = position(s, 2, &g.has_position, &g.lat_rad, &g.lon_rad); f.reason != R::kNone) return f;
  if (g.quality > 0 && !g.has_position) return NmeaFailure{R::kMissingField, 2};
  NMEA_TRY(7, opt_int(s.field(7), 0, 99, &g.num_satellites));
  NMEA_TRY(8, opt_range(s.field(8), 0.0, 100.0, &g.hdop));
  NMEA_TRY(9, opt_range(s.field(9), o.min_altitude_m, o.max_altitude_m, &g.altitude_msl_m));
  NMEA_TRY(10, unit_letter(s.field(10), 'M'));
  NMEA_TRY(11, opt_range(s.field(11), -o.max_abs_geoid_separation_m, o.max_abs_geoid_separation_m,
                         &g.geoid_separation_m));
  NMEA_TRY(12, unit_letter(s.field(12), 'M'));
  NMEA_TRY(13, opt_nonneg(s.field(13), &g.dgps_age_s));
  NMEA_TRY(14, opt_int(s.field(14), 0, 1023, &g.dgps_station_id));
  return g;
}

NmeaResult<ParsedRmc> decode_rmc(const NmeaSentence& s, const NmeaParseOptions& o) {
  if (const auto f = field_count(s, 11, 13); f.reason != R::kNone) return f;
  ParsedRmc m;
  NMEA_TRY(1, parse_nmea_time_of_day(s.field(1), &m.time_of_day_ns));
  std::optional<char> status;
  NMEA_TRY(2, opt_indicator(s.field(2), "AV", &status));
  if (!status) return NmeaFailure{R::kMissingField, 2};
  m.status = *status;
  if (const auto f = position(s, 3, &m.has_position, &m.lat_rad, &m.lon_rad); f.reason != R::kNone) return f;
  NMEA_TRY(7, opt_speed(s.field(7), kMpsPerKnot, false, o, &m.sog_mps));
  NMEA_TRY(8, opt_angle360(s.field(8), &m.cog_rad));
  if (!s.field(9).empty()) {
    const std::string_view d = s.field(9);
    if (d.size() != 6 || !all_digits(d)) return NmeaFailure{R::kBadDate, 9};
    const int dd = static_cast<int>(digits_value(d.substr(0, 2)));
    const int mo = static_cast<int>(digits_value(d.substr(2, 2)));
    const int yy = static_cast<int>(digits_value(d.substr(4, 2)));
    const int year = yy < o.rmc_century_pivot ? 2000 + yy : 1900 + yy;
    if (dd < 1 || dd > days_in_month(year, mo)) return NmeaFailure{R::kBadDate, 9};
    m.date = NmeaDate{year, mo, dd};
  }
  std::optional<double> var;
  NMEA_TRY(10, opt_range(s.field(10), 0.0, 180.0, &var));
  std::optional<char> var_dir;
  NMEA_TRY(11, opt_indicator(s.field(11), "EW", &var_dir));
  if (var && !var_dir) return NmeaFailure{R::kMissingField, 11};
  if (var) m.magnetic_variation_rad = (*var_dir == 'E' ? 1.0 : -1.0) * *var * kDegToRad;
  NMEA_TRY(12, opt_indicator(s.field(12), "ADEFMNPRS", &m.mode));
  NMEA_TRY(13, opt_indicator(s.field(13), "SCUV", &m.nav_status));
  m.valid = m.mode ? faa_mode_is_valid(*m.mode) : m.status == 'A';
  if (m.valid && !m.has_position) return NmeaFailure{R::kMissingField, 3};
  return m;
}

NmeaResult<ParsedVtg> decode_vtg(const NmeaSentence& s, const NmeaParseOptions& o) {
  ParsedVtg v;
  std::optional<double> kn;
  std::optional<double> kmh;
  if (s.field_count == 4) {
    // Pre-NMEA-2.0 form without unit letters: COG true, COG magnetic, SOG kn, SOG km/h (gpsd "NMEA Revealed").
    NMEA_TRY(1, opt_angle360(s.field(1), &v.cog_true_rad));
    NMEA_TRY(2, opt_angle360(s.field(2), &v.cog_magnetic_rad));
    NMEA_TRY(3, opt_speed(s.field(3), kMpsPerKnot, false, o, &kn));
    NMEA_TRY(4, opt_speed(s.field(4), kMpsPerKmh, false, o, &kmh));
  } else {
    if (const auto f = field_count(s, 8, 9); f.reason != R::kNone) return f;
    NMEA_TRY(1, opt_angle360(s.field(1), &v.cog_true_rad));
    NMEA_TRY(2, unit_letter(s.field(2), 'T'));
    NMEA_TRY(3, opt_angle360(s.field(3), &v.cog_magnetic_rad));
    NMEA_TRY(4, unit_letter(s.field(4), 'M'));
    NMEA_TRY(5, opt_speed(s.field(5), kMpsPerKnot, false, o, &kn));
    NMEA_TRY(6, unit_letter(s.field(6), 'N'));
    NMEA_TRY(7, opt_speed(s.field(7), kMpsPerKmh, false, o, &kmh));
    NMEA_TRY(8, unit_letter(s.field(8), 'K'));
    NMEA_TRY(9, opt_indicator(s.field(9), "ADEFMNPRS", &v.mode));
  }
  v.sog_mps = kn ? kn : kmh;
  v.valid = v.mode ? faa_mode_is_valid(*v.mode) : v.sog_mps.has_value();
  return v;
}

NmeaResult<ParsedGst> decode_gst(const NmeaSentence& s, const NmeaParseOptions& /*o*/) {
  if (const auto f = field_count(s, 8, 8); f.reason != R::kNone) return f;
  ParsedGst g;
  NMEA_TRY(1, parse_nmea_time_of_day(s.field(1), &g.time_of_day_ns));
  NMEA_TRY(2, opt_nonneg(s.field(2), &g.rms_m));
  NMEA_TRY(3, opt_nonneg(s.field(3), &g.sigma_major_m));
  NMEA_TRY(4, opt_nonneg(s.field(4), &g.sigma_minor_m));
  NMEA_TRY(5, opt_angle360(s.field(5), &g.orientation_rad));
  NMEA_TRY(6, opt_nonneg(s.field(6), &g.sigma_lat_m));
  NMEA_TRY(7, opt_nonneg(s.field(7), &g.sigma_lon_m));
  NMEA_TRY(8, opt_nonneg(s.field(8), &g.sigma_alt_m));
  return g;
}

NmeaResult<ParsedZda> decode_zda(const NmeaSentence& s, const NmeaParseOptions& /*o*/) {
  if (const auto f = field_count(s, 6, 6); f.reason != R::kNone) return f;
  ParsedZda z;
  NMEA_TRY(1, parse_nmea_time_of_day(s.field(1), &z.time_of_day_ns));
  for (int i = 2; i <= 4; ++i) {
    if (s.field(i).empty()) return NmeaFailure{R::kMissingField, i};
    if (!all_digits(s.field(i)) || s.field(i).size() > (i == 4 ? 4u : 2u)) return NmeaFailure{R::kBadDate, i};
  }
  z.date.day = static_cast<int>(digits_value(s.field(2)));
  z.date.month = static_cast<int>(digits_value(s.field(3)));
  z.date.year = static_cast<int>(digits_value(s.field(4)));
  // NOTE: 1980 (GPS epoch) .. 2261: TimeNs (int64 ns since 1970) ends in April 2262.
  if (s.field(4).size() != 4 || z.date.year < 1980 || z.date.year > 2261) return NmeaFailure{R::kBadDate, 4};
  if (z.date.month < 1 || z.date.month > 12) return NmeaFailure{R::kBadDate, 3};
  if (z.date.day < 1 || z.date.day > days_in_month(z.date.year, z.date.month)) return NmeaFailure{R::kBadDate, 2};
  NMEA_TRY(5, opt_int(s.field(5), -13, 13, &z.zone_hours));
  NMEA_TRY(6, opt_int(s.field(6), 0, 59, &z.zone_minutes));
  return z;
}

NmeaResult<ParsedHdt> decode_hdt(const NmeaSentence& s, const NmeaParseOptions& /*o*/) {
  if (const auto f = field_count(s, 2, 2); f.reason != R::kNone) return f;
  ParsedHdt h;
  NMEA_TRY(1, opt_angle360(s.field(1), &h.heading_rad));
  NMEA_TRY(2, unit_letter(s.field(2), 'T'));
  return h;
}

NmeaResult<ParsedThs> decode_ths(const NmeaSentence& s, const NmeaParseOptions& /*o*/) {
  if (const auto f = field_count(s, 2, 2); f.reason != R::kNone) return f;
  ParsedThs h;
  NMEA_TRY(1, opt_angle360(s.field(1), &h.heading_rad));
  std::optional<char> mode;
  NMEA_TRY(2, opt_indicator(s.field(2), "AEMSV", &mode));
  if (!mode) return NmeaFailure{R::kMissingField, 2};
  h.mode = *mode;
  return h;
}

NmeaResult<ParsedRot> decode_rot(const NmeaSentence& s, const NmeaParseOptions& o) {
  if (const auto f = field_count(s, 2, 2); f.reason != R::kNone) return f;
  ParsedRot r;
  NMEA_TRY(1, opt_decimal(s.field(1), &r.rate_radps));
  if (r.rate_radps) {
    *r.rate_radps *= kDegToRad / 60.0;  // deg/min -> rad/s
    if (std::fabs(*r.rate_radps) > o.max_rate_of_turn_radps) return NmeaFailure{R::kOutOfRange, 1};
  }
  NMEA_TRY(2, req_status(s.field(2), &r.valid));
  return r;
}

NmeaResult<ParsedVbw> decode_vbw(const NmeaSentence& s, const NmeaParseOptions& o) {
  if (s.field_count != 6 && s.field_count != 10) return NmeaFailure{R::kWrongFieldCount, 0};
  ParsedVbw v;
  // A status may only be empty when its speeds are.
  auto status = [&s](int i, bool speeds_present, bool* valid) -> NmeaReject {
    if (s.field(i).empty() && !speeds_present) {
      *valid = false;
      return R::kNone;
    }
    return req_status(s.field(i), valid);
  };
  NMEA_TRY(1, opt_speed(s.field(1), kMpsPerKnot, true, o, &v.water_longitudinal_mps));
  NMEA_TRY(2, opt_speed(s.field(2), kMpsPerKnot, true, o, &v.water_transverse_mps));
  NMEA_TRY(3, status(3, v.water_longitudinal_mps || v.water_transverse_mps, &v.water_valid));
  NMEA_TRY(4, opt_speed(s.field(4), kMpsPerKnot, true, o, &v.ground_longitudinal_mps));
  NMEA_TRY(5, opt_speed(s.field(5), kMpsPerKnot, true, o, &v.ground_transverse_mps));
  NMEA_TRY(6, status(6, v.ground_longitudinal_mps || v.ground_transverse_mps, &v.ground_valid));
  if (s.field_count == 10) {
    bool valid = false;
    NMEA_TRY(7, opt_speed(s.field(7), kMpsPerKnot, true, o, &v.stern_water_transverse_mps));
    NMEA_TRY(8, status(8, v.stern_water_transverse_mps.has_value(), &valid));
    if (!s.field(8).empty()) v.stern_water_valid = valid;
    NMEA_TRY(9, opt_speed(s.field(9), kMpsPerKnot, true, o, &v.stern_ground_transverse_mps));
    NMEA_TRY(10, status(10, v.stern_ground_transverse_mps.has_value(), &valid));
    if (!s.field(10).empty()) v.stern_ground_valid = valid;
  }
  return v;
}

NmeaResult<ParsedVhw> decode_vhw(const NmeaSentence& s, const NmeaParseOptions& o) {
  if (const auto f = field_count(s, 8, 8); f.reason != R::kNone) return f;
  ParsedVhw v;
  std::optional<double> kn;
  std::optional<double> kmh;
  NMEA_TRY(1, opt_angle360(s.field(1), &v.heading_true_rad));
  NMEA_TRY(2, unit_letter(s.field(2), 'T'));
  NMEA_TRY(3, opt_angle360(s.field(3), &v.heading_magnetic_rad));
  NMEA_TRY(4, unit_letter(s.field(4), 'M'));
  NMEA_TRY(5, opt_speed(s.field(5), kMpsPerKnot, true, o, &kn));
  NMEA_TRY(6, unit_letter(s.field(6), 'N'));
  NMEA_TRY(7, opt_speed(s.field(7), kMpsPerKmh, true, o, &kmh));
  NMEA_TRY(8, unit_letter(s.field(8), 'K'));
  v.water_speed_mps = kn ? kn : kmh;
  return v;
}

NmeaResult<ParsedPashr> decode_pashr(const NmeaSentence& s, const NmeaParseOptions& o) {
  // Ashtech's older $PASHR,POS / ATT / ... messages share the address; their first field is an uppercase word.
  const std::string_view f1 = s.field(1);
  bool word = !f1.empty();
  for (char c : f1) word = word && c >= 'A' && c <= 'Z';
  if (word) return NmeaFailure{R::kUnsupportedSentence, 1};
  if (const auto f = field_count(s, 10, 11); f.reason != R::kNone) return f;
  ParsedPashr p;
  NMEA_TRY(1, parse_nmea_time_of_day(f1, &p.time_of_day_ns));
  std::optional<double> v;
  NMEA_TRY(2, opt_angle360(s.field(2), &v));
  if (!v) return NmeaFailure{R::kMissingField, 2};
  p.heading_rad = *v;
  NMEA_TRY(3, unit_letter(s.field(3), 'T'));
  p.heading_true = s.field(3) == "T";
  NMEA_TRY(4, opt_range(s.field(4), -180.0, 180.0, &v));
  if (!v) return NmeaFailure{R::kMissingField, 4};
  p.roll_rad = *v * kDegToRad;
  NMEA_TRY(5, opt_range(s.field(5), -90.0, 90.0, &v));
  if (!v) return NmeaFailure{R::kMissingField, 5};
  p.pitch_rad = *v * kDegToRad;
  NMEA_TRY(6, opt_range(s.field(6), -o.max_abs_heave_m, o.max_abs_heave_m, &p.heave_m));
  NMEA_TRY(7, opt_sigma_deg(s.field(7), &p.sigma_roll_rad));
  NMEA_TRY(8, opt_sigma_deg(s.field(8), &p.sigma_pitch_rad));
  NMEA_TRY(9, opt_sigma_deg(s.field(9), &p.sigma_heading_rad));
  NMEA_TRY(10, opt_int(s.field(10), 0, 9, &p.gnss_quality));
  NMEA_TRY(11, opt_int(s.field(11), 0, 99, &p.ins_status));
  return p;
}

std::optional<NmeaSentenceType> nmea_sentence_type(const NmeaSentence& s) noexcept {
  using T = NmeaSentenceType;
  if (s.proprietary) {
    if (s.formatter == "ASHR") return T::kPashr;
    return std::nullopt;
  }
  const std::string_view f = s.formatter;
  if (f == "GGA") return T::kGga;
  if (f == "RMC") return T::kRmc;
  if (f == "VTG") return T::kVtg;
  if (f == "GST") return T::kGst;
  if (f == "ZDA") return T::kZda;
  if (f == "HDT") return T::kHdt;
  if (f == "THS") return T::kThs;
  if (f == "ROT") return T::kRot;
  if (f == "VBW") return T::kVbw;
  if (f == "VHW") return T::kVhw;
  return std::nullopt;
}

namespace {
template <class T>
NmeaResult<NmeaData> widen(NmeaResult<T>&& r) {
  if (!r.ok()) return r.failure();
  return NmeaData{std::move(r.value())};
}
}  // namespace

NmeaResult<NmeaData> decode_nmea(const NmeaSentence& s, const NmeaParseOptions& o) {
  const auto type = nmea_sentence_type(s);
  if (!type) return NmeaFailure{R::kUnsupportedSentence, 0};
  switch (*type) {
    case NmeaSentenceType::kGga: return widen(decode_gga(s, o));
    case NmeaSentenceType::kRmc: return widen(decode_rmc(s, o));
    case NmeaSentenceType::kVtg: return widen(decode_vtg(s, o));
    case NmeaSentenceType::kGst: return widen(decode_gst(s, o));
    case NmeaSentenceType::kZda: return widen(decode_zda(s, o));
    case NmeaSentenceType::kHdt: return widen(decode_hdt(s, o));
    case NmeaSentenceType::kThs: return widen(decode_ths(s, o));
    case NmeaSentenceType::kRot: return widen(decode_rot(s, o));
    case NmeaSentenceType::kVbw: return widen(decode_vbw(s, o));
    case NmeaSentenceType::kVhw: return widen(decode_vhw(s, o));
    case NmeaSentenceType::kPashr: return widen(decode_pashr(s, o));
    case NmeaSentenceType::kCount: break;
  }
  return NmeaFailure{R::kUnsupportedSentence, 0};
}

NmeaResult<NmeaMessage> parse_nmea(std::string_view line, const NmeaParseOptions& o) {
  NmeaSentence s;
  const NmeaFailure f = tokenize_nmea(line, o, &s);
  if (f.reason != R::kNone) return f;
  auto data = decode_nmea(s, o);
  if (!data.ok()) return data.failure();
  NmeaMessage m;
  m.type = static_cast<NmeaSentenceType>(data.value().index());
  m.talker = std::string(s.talker);
  m.tag_unix_time_ns = s.tag.unix_time_ns;
  m.tag_source = std::string(s.tag.source);
  m.data = std::move(data.value());
  return m;
}

#undef NMEA_TRY

}  // namespace shipnav::io

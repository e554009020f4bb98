#include "io/imu_csv_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <system_error>

#include "io/nmea_stream.hpp"  // read_text_file, nmea_excerpt
#include "nav/rotation.hpp"

namespace shipnav::io {
namespace {

constexpr double kDegToRad = 0.017453292519943295;

std::string_view trim(std::string_view s) noexcept {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  if (s.size() >= 2 && s.front() == '"' && s.back() == '"') {
    s.remove_prefix(1);
    s.remove_suffix(1);
  }
  return s;
}

constexpr bool is_digit(char c) noexcept { return c >= '0' && c <= '9'; }

/// Syntax of a decimal number with optional exponent. Fills the pieces for exact conversions.
struct DecimalParts {
  bool negative = false;
  std::string_view int_digits;
  std::string_view frac_digits;
  bool has_exponent = false;
  bool exp_negative = false;
  std::string_view exp_digits;
};

bool split_decimal(std::string_view s, DecimalParts* p) noexcept {
  std::size_t i = 0;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) {
    p->negative = s[i] == '-';
    ++i;
  }
  const std::size_t int_begin = i;
  while (i < s.size() && is_digit(s[i])) ++i;
  p->int_digits = s.substr(int_begin, i - int_begin);
  if (i < s.size() && s[i] == '.') {
    ++i;
    const std::size_t frac_begin = i;
    while (i < s.size() && is_digit(s[i])) ++i;
    p->frac_digits = s.substr(frac_begin, i - frac_begin);
  }
  if (p->int_digits.empty() && p->frac_digits.empty()) return false;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    p->has_exponent = true;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) {
      p->exp_negative = s[i] == '-';
      ++i;
    }
    const std::size_t exp_begin = i;
    while (i < s.size() && is_digit(s[i])) ++i;
    p->exp_digits = s.substr(exp_begin, i - exp_begin);
    if (p->exp_digits.empty()) return false;
  }
  return i == s.size();
}

bool looks_non_finite(std::string_view s) noexcept {
  if (!s.empty() && (s[0] == '+' || s[0] == '-')) s.remove_prefix(1);
  double v = 0.0;
  const auto res = std::from_chars(s.data(), s.data() + s.size(), v, std::chars_format::general);
  return res.ptr == s.data() + s.size() && res.ec == std::errc() && !std::isfinite(v);
}

bool mul10(std::int64_t* v, int times) noexcept {
  for (int k = 0; k < times; ++k) {
    if (__builtin_mul_overflow(*v, 10, v)) return false;
  }
  return true;
}

Eigen::Matrix3d axis_matrix(const std::array<int, 3>& map, const std::array<int, 3>& sign) {
  Eigen::Matrix3d P = Eigen::Matrix3d::Zero();
  for (int i = 0; i < 3; ++i) P(i, map[static_cast<std::size_t>(i)]) = sign[static_cast<std::size_t>(i)];
  return P;
}

constexpr std::int64_t unit_exponent(ImuTimeUnit u) noexcept {
  switch (u) {
    case ImuTimeUnit::kNanoseconds: return 0;
    case ImuTimeUnit::kMicroseconds: return 3;
    case ImuTimeUnit::kMilliseconds: return 6;
    case ImuTimeUnit::kSeconds: return 9;
  }
  return 0;
}

}  // namespace

const char* to_string(CsvReject reason) noexcept {
  switch (reason) {
    case CsvReject::kNone: return "none";
    case CsvReject::kWrongColumnCount: return "wrong_column_count";
    case CsvReject::kEmptyField: return "empty_field";
    case CsvReject::kBadNumber: return "bad_number";
    case CsvReject::kNonFinite: return "non_finite";
    case CsvReject::kOutOfRange: return "out_of_range";
    case CsvReject::kTimeNotIncreasing: return "time_not_increasing";
    case CsvReject::kBadInterval: return "bad_interval";
    case CsvReject::kBadCharacter: return "bad_character";
    case CsvReject::kCount: break;
  }
  return "unknown";
}

// ---- numbers ------------------------------------------------------------------------------------------------

CsvReject parse_csv_double(std::string_view text, double* out) noexcept {
  text = trim(text);
  if (text.empty()) return CsvReject::kEmptyField;
  DecimalParts p;
  if (!split_decimal(text, &p)) return looks_non_finite(text) ? CsvReject::kNonFinite : CsvReject::kBadNumber;
  const char* first = text.data() + (text[0] == '+' ? 1 : 0);
  const char* last = text.data() + text.size();
  double v = 0.0;
  const auto res = std::from_chars(first, last, v, std::chars_format::general);
  if (res.ptr != last) return CsvReject::kBadNumber;
  if (res.ec == std::errc::result_out_of_range) {
    if (p.has_exponent && p.exp_negative) {  // underflow: the value is 0 to double precision
      *out = p.negative ? -0.0 : 0.0;
      return CsvReject::kNone;
    }
    return CsvReject::kNonFinite;
  }
  if (res.ec != std::errc()) return CsvReject::kBadNumber;
  if (!std::isfinite(v)) return CsvReject::kNonFinite;
  *out = v;
  return CsvReject::kNone;
}

CsvReject parse_csv_time(std::string_view text, ImuTimeUnit unit, TimeNs* out) noexcept {
  text = trim(text);
  if (text.empty()) return CsvReject::kEmptyField;
  DecimalParts p;
  if (!split_decimal(text, &p)) return looks_non_finite(text) ? CsvReject::kNonFinite : CsvReject::kBadNumber;
  // Exact decimal: significand digits D (integer and fraction digits) times 10^E.
  std::int64_t exp10 = 0;
  if (p.has_exponent) {
    if (p.exp_digits.size() > 4) return CsvReject::kOutOfRange;
    for (char c : p.exp_digits) exp10 = exp10 * 10 + (c - '0');
    if (p.exp_negative) exp10 = -exp10;
  }
  exp10 += unit_exponent(unit) - static_cast<std::int64_t>(p.frac_digits.size());
  // Concatenated digits without leading zeros.
  std::string_view digits_a = p.int_digits;
  std::string_view digits_b = p.frac_digits;
  while (!digits_a.empty() && digits_a.front() == '0') digits_a.remove_prefix(1);
  if (digits_a.empty()) {
    while (!digits_b.empty() && digits_b.front() == '0') digits_b.remove_prefix(1);
  }
  const std::size_t n = digits_a.size() + digits_b.size();
  auto digit = [&](std::size_t i) { return i < digits_a.size() ? digits_a[i] : digits_b[i - digits_a.size()]; };
  std::int64_t keep = static_cast<std::int64_t>(n) + std::min<std::int64_t>(exp10, 0);  // digits kept
  std::int64_t v = 0;
  for (std::int64_t i = 0; i < keep; ++i) {
    if (__builtin_mul_overflow(v, 10, &v) || __builtin_add_overflow(v, digit(static_cast<std::size_t>(i)) - '0', &v)) {
      return CsvReject::kOutOfRange;
    }
  }
  if (exp10 < 0 && keep >= 0 && static_cast<std::size_t>(keep) < n && digit(static_cast<std::size_t>(keep)) >= '5') {
    if (__builtin_add_overflow(v, 1, &v)) return CsvReject::kOutOfRange;  // half away from zero
  }
  if (exp10 > 0 && v != 0) {
    if (exp10 > 19 || !mul10(&v, static_cast<int>(exp10))) return CsvReject::kOutOfRange;
  }
  *out = p.negative ? -v : v;
  return CsvReject::kNone;
}

// ---- options ------------------------------------------------------------------------------------------------

Eigen::Matrix3d ImuMounting::matrix() const {
  if (C_bs) return *C_bs;
  return rot::euler_to_dcm(rot::Euler{roll_rad, pitch_rad, yaw_rad});
}

ImuCsvOptions ImuCsvOptions::simulator(ImuKind kind) {
  ImuCsvOptions o;
  o.simulator_layout = false;
  o.kind = kind;
  if (kind == ImuKind::kIncrement) {
    o.gyro_columns = {"dtheta_x_rad", "dtheta_y_rad", "dtheta_z_rad"};
    o.accel_columns = {"dv_x_mps", "dv_y_mps", "dv_z_mps"};
    o.gyro_unit = ImuGyroUnit::kRadian;
    o.accel_unit = ImuAccelUnit::kMetrePerSecond;
  }
  return o;
}

std::string ImuCsvOptions::validate() const {
  std::string err;
  auto add = [&err](const std::string& e) { err += (err.empty() ? "" : "; ") + e; };
  if (!simulator_layout) {
    const bool rate = kind == ImuKind::kRate;
    const bool gyro_rate = gyro_unit == ImuGyroUnit::kRadPerSecond || gyro_unit == ImuGyroUnit::kDegPerSecond;
    const bool accel_rate = accel_unit != ImuAccelUnit::kMetrePerSecond;
    if (rate != gyro_rate) add(std::string("gyro_unit is ") + (gyro_rate ? "a rate" : "an angle") +
                               " but kind is " + (rate ? "rate" : "increment"));
    if (rate != accel_rate) add(std::string("accel_unit is ") + (accel_rate ? "an acceleration" : "a velocity") +
                                " but kind is " + (rate ? "rate" : "increment"));
    if (time_column.empty()) add("time_column is empty");
    for (const auto& c : gyro_columns) {
      if (c.empty()) add("a gyro column name is empty");
    }
    for (const auto& c : accel_columns) {
      if (c.empty()) add("an accel column name is empty");
    }
  }
  std::array<int, 3> seen{};
  for (int i = 0; i < 3; ++i) {
    const int m = axis_map[static_cast<std::size_t>(i)];
    if (m < 0 || m > 2) {
      add("axis_map[" + std::to_string(i) + "] = " + std::to_string(m) + " must be 0, 1 or 2");
    } else {
      ++seen[static_cast<std::size_t>(m)];
    }
    const int s = axis_sign[static_cast<std::size_t>(i)];
    if (s != 1 && s != -1) add("axis_sign[" + std::to_string(i) + "] = " + std::to_string(s) + " must be +1 or -1");
  }
  if (seen[0] > 1 || seen[1] > 1 || seen[2] > 1) add("axis_map must use each axis 0, 1, 2 once");
  if (mounting.C_bs) {
    const Eigen::Matrix3d& C = *mounting.C_bs;
    if (!C.allFinite() || (C * C.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-6 ||
        std::fabs(C.determinant() - 1.0) > 1e-6) {
      add("mounting.C_bs is not a rotation matrix (orthonormal, determinant +1, to 1e-6)");
    }
  } else if (!std::isfinite(mounting.roll_rad) || !std::isfinite(mounting.pitch_rad) ||
             !std::isfinite(mounting.yaw_rad)) {
    add("mounting roll/pitch/yaw must be finite");
  }
  if (!(g0_mps2 > 0.0) || !std::isfinite(g0_mps2)) add("g0_mps2 must be > 0");
  if (!(max_abs_rate_radps > 0.0)) add("max_abs_rate_radps must be > 0");
  if (!(max_abs_accel_mps2 > 0.0)) add("max_abs_accel_mps2 must be > 0");
  if (max_interval_ns <= 0) add("max_interval_ns must be > 0");
  if (first_interval_ns < 0) add("first_interval_ns must be >= 0");
  if (delimiter == '"' || delimiter == '\n' || delimiter == '\r' || delimiter == '.' || delimiter == '-' ||
      delimiter == '+' || is_digit(delimiter)) {
    add("delimiter must not be a quote, line break, digit, sign or '.'");
  }
  return err;
}

// ---- report ---------------------------------------------------------------------------------------------------

std::string ImuCsvReport::format(const CsvIssue& issue) const {
  std::string s = source + ":" + std::to_string(issue.line) + ": " + to_string(issue.reason);
  if (issue.column > 0) s += " (column " + std::to_string(issue.column) + ")";
  return s + ": " + issue.excerpt;
}

std::string ImuCsvReport::summary() const {
  std::string s = source + ": " + std::to_string(data_rows) + " rows, " + std::to_string(accepted) + " accepted, " +
                  std::to_string(rejected) + " rejected";
  if (rejected > 0) {
    s += " (";
    bool first = true;
    for (std::size_t i = 0; i < rejected_by_reason.size(); ++i) {
      if (rejected_by_reason[i] == 0) continue;
      s += (first ? "" : ", ") + std::string(to_string(static_cast<CsvReject>(i))) + " " +
           std::to_string(rejected_by_reason[i]);
      first = false;
    }
    s += ")";
  }
  return s;
}

// ---- parser -------------------------------------------------------------------------------------------------

ImuCsvParser::ImuCsvParser(ImuCsvOptions options, std::string source)
    : opt_(std::move(options)), source_(std::move(source)) {
  const std::string err = opt_.validate();
  if (!err.empty()) throw ImuCsvFormatError(source_ + ": invalid IMU CSV options: " + err);
  M_bc_ = opt_.mounting.matrix() * axis_matrix(opt_.axis_map, opt_.axis_sign);
}

void ImuCsvParser::set_header(std::string_view line) {
  columns_.clear();
  std::size_t pos = 0;
  while (true) {
    const std::size_t d = line.find(opt_.delimiter, pos);
    columns_.emplace_back(trim(line.substr(pos, d == std::string_view::npos ? std::string_view::npos : d - pos)));
    if (d == std::string_view::npos) break;
    pos = d + 1;
  }
  auto has = [this](const std::string& name) {
    return std::find(columns_.begin(), columns_.end(), name) != columns_.end();
  };
  ImuCsvOptions eff = opt_;
  if (opt_.simulator_layout) {
    if (has("dtheta_x_rad")) {
      eff = ImuCsvOptions::simulator(ImuKind::kIncrement);
    } else if (has("gyro_x_radps")) {
      eff = ImuCsvOptions::simulator(ImuKind::kRate);
    } else {
      const std::vector<std::string> cols = columns_;
      columns_.clear();
      std::string h;
      for (const auto& c : cols) h += (h.empty() ? "" : ",") + c;
      throw ImuCsvFormatError(source_ + ": header '" + h +
                              "' is neither simulator IMU layout (t_ns,gyro_x_radps,... or t_ns,dt_ns,dtheta_x_rad,...)");
    }
  }
  kind_ = eff.kind;
  gyro_scale_ = (eff.gyro_unit == ImuGyroUnit::kDegPerSecond || eff.gyro_unit == ImuGyroUnit::kDegree) ? kDegToRad : 1.0;
  accel_scale_ = eff.accel_unit == ImuAccelUnit::kStandardGravity ? opt_.g0_mps2 : 1.0;
  opt_.time_unit = eff.time_unit;
  opt_.dt_unit = eff.dt_unit;
  auto index = [this](const std::string& name) {
    const auto first = std::find(columns_.begin(), columns_.end(), name);
    if (first == columns_.end()) {
      std::string h;
      for (const auto& c : columns_) h += (h.empty() ? "" : ",") + c;
      columns_.clear();
      throw ImuCsvFormatError(source_ + ": header has no column '" + name + "' (header: " + h + ")");
    }
    if (std::find(first + 1, columns_.end(), name) != columns_.end()) {
      columns_.clear();
      throw ImuCsvFormatError(source_ + ": header has column '" + name + "' more than once");
    }
    return static_cast<int>(first - columns_.begin());
  };
  idx_t_ = index(eff.time_column);
  idx_dt_ = (kind_ == ImuKind::kIncrement && !eff.dt_column.empty()) ? index(eff.dt_column) : -1;
  for (std::size_t i = 0; i < 3; ++i) {
    idx_gyro_[i] = index(eff.gyro_columns[i]);
    idx_accel_[i] = index(eff.accel_columns[i]);
  }
  needed_ = columns_.size();
  last_t_.reset();
  interval_ref_.reset();
}

CsvReject ImuCsvParser::parse_row(std::string_view line, ImuSample* out, int* column) {
  *column = 0;
  for (char c : line) {
    const auto u = static_cast<unsigned char>(c);
    if ((u < 0x20 && c != '\t') || u == 0x7F) return CsvReject::kBadCharacter;
  }
  fields_.clear();
  std::size_t pos = 0;
  while (true) {
    const std::size_t d = line.find(opt_.delimiter, pos);
    fields_.push_back(line.substr(pos, d == std::string_view::npos ? std::string_view::npos : d - pos));
    if (d == std::string_view::npos) break;
    pos = d + 1;
    if (fields_.size() > needed_) break;
  }
  if (fields_.size() != needed_) return CsvReject::kWrongColumnCount;

  auto field = [this](int i) { return fields_[static_cast<std::size_t>(i)]; };
  TimeNs t = 0;
  if (const CsvReject r = parse_csv_time(field(idx_t_), opt_.time_unit, &t); r != CsvReject::kNone) {
    *column = idx_t_ + 1;
    return r;
  }
  TimeNs dt = 0;
  if (kind_ == ImuKind::kIncrement) {
    if (idx_dt_ >= 0) {
      if (const CsvReject r = parse_csv_time(field(idx_dt_), opt_.dt_unit, &dt); r != CsvReject::kNone) {
        *column = idx_dt_ + 1;
        return r;
      }
    } else if (interval_ref_) {
      // The interval ends at this row and starts at the previous row with a readable time, accepted or not:
      // the increments of a skipped row are lost, they do not stretch this row's interval.
      dt = t - *interval_ref_;
    } else {
      dt = opt_.first_interval_ns;
    }
    if (!interval_ref_ || t > *interval_ref_) interval_ref_ = t;
    if (dt <= 0 || dt > opt_.max_interval_ns) {
      *column = idx_dt_ + 1;
      return CsvReject::kBadInterval;
    }
  }
  Eigen::Vector3d g_col;
  Eigen::Vector3d a_col;
  for (int i = 0; i < 3; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    double v = 0.0;
    if (const CsvReject r = parse_csv_double(field(idx_gyro_[k]), &v); r != CsvReject::kNone) {
      *column = idx_gyro_[k] + 1;
      return r;
    }
    g_col[i] = v * gyro_scale_;
    if (const CsvReject r = parse_csv_double(field(idx_accel_[k]), &v); r != CsvReject::kNone) {
      *column = idx_accel_[k] + 1;
      return r;
    }
    a_col[i] = v * accel_scale_;
  }
  // Plausibility on the rate-equivalent values (increments / dt).
  const double per_s = kind_ == ImuKind::kIncrement ? 1.0 / to_seconds(dt) : 1.0;
  for (int i = 0; i < 3; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    if (!(std::fabs(g_col[i] * per_s) <= opt_.max_abs_rate_radps)) {
      *column = idx_gyro_[k] + 1;
      return CsvReject::kOutOfRange;
    }
    if (!(std::fabs(a_col[i] * per_s) <= opt_.max_abs_accel_mps2)) {
      *column = idx_accel_[k] + 1;
      return CsvReject::kOutOfRange;
    }
  }
  if (last_t_ && t <= *last_t_) {
    *column = idx_t_ + 1;
    return CsvReject::kTimeNotIncreasing;
  }
  last_t_ = t;
  out->t_ns = t;
  out->kind = kind_;
  out->dt_ns = kind_ == ImuKind::kIncrement ? dt : 0;
  out->gyro = M_bc_ * g_col;
  out->accel = M_bc_ * a_col;
  return CsvReject::kNone;
}

// ---- whole files --------------------------------------------------------------------------------------------

ImuCsvLineReader::ImuCsvLineReader(const ImuCsvOptions& options, const std::string& source)
    : parser_(options, source), max_issues_(options.max_issues), comment_(options.comment) {
  report_.source = source;
}

bool ImuCsvLineReader::feed(std::string_view line, ImuSample* out) {
  ++line_no_;
  if (line_no_ == 1 && line.size() >= 3 && line.substr(0, 3) == "\xEF\xBB\xBF") line.remove_prefix(3);  // UTF-8 BOM
  const std::string_view content = trim(line);
  if (content.empty() || (comment_ != '\0' && content.front() == comment_)) {
    ++report_.skipped_lines;
    return false;
  }
  if (!parser_.has_header()) {
    parser_.set_header(line);
    report_.header = parser_.header();
    report_.kind = parser_.kind();
    return false;
  }
  ++report_.data_rows;
  int column = 0;
  const CsvReject r = parser_.parse_row(line, out, &column);
  if (r == CsvReject::kNone) {
    ++report_.accepted;
    return true;
  }
  ++report_.rejected;
  ++report_.rejected_by_reason[static_cast<std::size_t>(r)];
  if (report_.issues.size() < max_issues_) {
    report_.issues.push_back(CsvIssue{line_no_, r, column, nmea_excerpt(line)});
  } else {
    ++report_.issues_not_listed;
  }
  return false;
}

void ImuCsvLineReader::finish() const {
  if (!parser_.has_header()) throw ImuCsvFormatError(report_.source + ": no header row");
}

ImuCsvResult read_imu_csv_text(std::string_view text, const std::string& source, const ImuCsvOptions& options) {
  ImuCsvLineReader reader(options, source);
  ImuCsvResult res;
  res.samples.reserve(text.size() / 64 + 1);
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = pos;
    while (end < text.size() && text[end] != '\n' && text[end] != '\r') ++end;
    const std::string_view line = text.substr(pos, end - pos);
    if (end < text.size() && text[end] == '\r' && end + 1 < text.size() && text[end + 1] == '\n') ++end;
    pos = end + 1;
    ImuSample s;
    if (reader.feed(line, &s)) res.samples.push_back(s);
  }
  reader.finish();
  res.report = reader.report();
  return res;
}

ImuCsvResult read_imu_csv_file(const std::string& path, const ImuCsvOptions& options) {
  return read_imu_csv_text(read_text_file(path), path, options);
}

}  // namespace shipnav::io

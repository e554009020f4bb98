#pragma once
/// @file
/// @brief IMU CSV reader: a header row naming the columns, rates or increments, declared units and axis mapping,
/// and a mounting rotation from the IMU case to the body frame FRD. The simulator's files (io/csv_writer.hpp)
/// are read with the default options:
///   rates       t_ns,gyro_x_radps,gyro_y_radps,gyro_z_radps,accel_x_mps2,accel_y_mps2,accel_z_mps2
///   increments  t_ns,dt_ns,dtheta_x_rad,dtheta_y_rad,dtheta_z_rad,dv_x_mps,dv_y_mps,dv_z_mps
///
/// Per row, in this order: the fields are parsed (std::from_chars; no locale) and converted to SI (units below),
/// the axis mapping picks and signs the three case axes from the three columns, then the mounting rotation
/// gives the body-frame vector: gyro_b = C_bs * gyro_s (likewise accel). Timestamps are on the IMU's own clock;
/// io/clock_map maps them to UTC.
///
/// Bad rows are skipped and counted by reason with their line number; the rest are kept. A file whose header
/// lacks a required column is unusable as a whole: ImuCsvFormatError.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "nav/samples.hpp"
#include "nav/time.hpp"

namespace shipnav::io {

/// The file cannot be read as configured (missing column, no header, inconsistent options). what() names the
/// source and the column / option.
class ImuCsvFormatError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class ImuTimeUnit : std::uint8_t { kNanoseconds, kMicroseconds, kMilliseconds, kSeconds };
/// Gyro column unit: rates (kRadPerSecond, kDegPerSecond) or increments (kRadian, kDegree).
enum class ImuGyroUnit : std::uint8_t { kRadPerSecond, kDegPerSecond, kRadian, kDegree };
/// Accelerometer column unit: rates (kMetrePerSecond2, kStandardGravity) or increments (kMetrePerSecond).
enum class ImuAccelUnit : std::uint8_t { kMetrePerSecond2, kStandardGravity, kMetrePerSecond };

/// How the IMU case is mounted in the body frame FRD.
struct ImuMounting {
  /// Roll, pitch, yaw [rad] of the IMU case relative to FRD (z-y-x, as nav/rotation.hpp):
  /// C_bs = Rz(yaw) Ry(pitch) Rx(roll), v_b = C_bs v_s. Used when C_bs is not given.
  double roll_rad = 0.0;
  double pitch_rad = 0.0;
  double yaw_rad = 0.0;
  /// Case-to-body rotation matrix; must be orthonormal with determinant +1 (checked to 1e-6).
  std::optional<Eigen::Matrix3d> C_bs;
  /// The effective C_bs.
  Eigen::Matrix3d matrix() const;
};

/// Reasons a data row is skipped.
enum class CsvReject : std::uint8_t {
  kNone = 0,
  kWrongColumnCount,   ///< more or fewer fields than the header
  kEmptyField,         ///< a field the sample needs is empty
  kBadNumber,          ///< not a number (text, hex, spaces inside, a decimal comma splitting a field ...)
  kNonFinite,          ///< "nan", "inf", beyond the double range ("1e999")
  kOutOfRange,         ///< beyond the plausibility limits, or a time beyond the int64 ns range
  kTimeNotIncreasing,  ///< timestamp equal to or before the previous accepted row's
  kBadInterval,        ///< increments: dt <= 0, larger than max_interval_ns, or no interval for the first row
  kBadCharacter,       ///< NUL or another control character in the row
  kCount               ///< number of reasons (array size), not a reason
};
const char* to_string(CsvReject reason) noexcept;

struct ImuCsvOptions {
  /// true (default): the simulator layout, detected from the header (the rate or the increment column set,
  /// SI units); column names, units and `kind` below are then ignored. false: the columns below.
  bool simulator_layout = true;
  ImuKind kind = ImuKind::kRate;
  std::string time_column = "t_ns";
  ImuTimeUnit time_unit = ImuTimeUnit::kNanoseconds;
  /// Increments only: the interval column; empty: dt = t - t(previous row with a readable time, accepted
  /// or not), the first row then uses first_interval_ns (kBadInterval when that is 0).
  std::string dt_column = "dt_ns";
  ImuTimeUnit dt_unit = ImuTimeUnit::kNanoseconds;
  TimeNs first_interval_ns = 0;
  std::array<std::string, 3> gyro_columns = {"gyro_x_radps", "gyro_y_radps", "gyro_z_radps"};
  std::array<std::string, 3> accel_columns = {"accel_x_mps2", "accel_y_mps2", "accel_z_mps2"};
  ImuGyroUnit gyro_unit = ImuGyroUnit::kRadPerSecond;
  ImuAccelUnit accel_unit = ImuAccelUnit::kMetrePerSecond2;
  /// Standard gravity for kStandardGravity [m/s^2].
  double g0_mps2 = 9.80665;
  /// Axis mapping, applied to the gyro and the accelerometer alike: case axis i = axis_sign[i] *
  /// column axis_map[i]. The default is the identity. Each of 0, 1, 2 must appear once; signs are +-1.
  std::array<int, 3> axis_map = {0, 1, 2};
  std::array<int, 3> axis_sign = {1, 1, 1};
  ImuMounting mounting;
  /// Field separator.
  char delimiter = ',';
  /// Lines starting with this character (after spaces) are comments; '\0' disables comments.
  char comment = '#';
  /// Plausibility limits on the body rates (for increments: increment / dt) [rad/s], [m/s^2].
  double max_abs_rate_radps = 50.0;
  double max_abs_accel_mps2 = 1000.0;
  /// Increments: the largest interval accepted [ns] (default 1 s).
  TimeNs max_interval_ns = kNsPerSecond;
  /// Issues kept in the report (all are counted).
  std::size_t max_issues = 1000;

  /// The simulator's layout of the given kind with explicit column names (simulator_layout = false).
  static ImuCsvOptions simulator(ImuKind kind);
  /// Empty when valid, else every problem, each naming the option.
  std::string validate() const;
};

struct CsvIssue {
  std::uint64_t line = 0;  ///< 1-based line number in the file
  CsvReject reason = CsvReject::kNone;
  int column = 0;          ///< 1-based column the reason concerns; 0 = the row
  std::string excerpt;     ///< start of the row, non-printable bytes as \xHH
};

struct ImuCsvReport {
  std::string source;
  std::vector<std::string> header;      ///< column names as read
  ImuKind kind = ImuKind::kRate;        ///< the kind read (detected for the simulator layout)
  std::uint64_t data_rows = 0;          ///< non-blank, non-comment rows after the header
  std::uint64_t skipped_lines = 0;      ///< blank and comment lines
  std::uint64_t accepted = 0;
  std::uint64_t rejected = 0;
  std::array<std::uint64_t, static_cast<std::size_t>(CsvReject::kCount)> rejected_by_reason{};
  std::vector<CsvIssue> issues;
  std::uint64_t issues_not_listed = 0;

  std::uint64_t rejected_for(CsvReject r) const { return rejected_by_reason[static_cast<std::size_t>(r)]; }
  /// "imu.csv:17: non_finite (column 3): 1767225600000000000,nan,..."
  std::string format(const CsvIssue& issue) const;
  std::string summary() const;
};

/// Row-by-row parser (the reader and the fuzz target use it). Not thread-safe.
class ImuCsvParser {
 public:
  /// Throws ImuCsvFormatError when the options are invalid.
  explicit ImuCsvParser(ImuCsvOptions options, std::string source = "imu.csv");
  /// Reads the header row; throws ImuCsvFormatError when a required column is missing or duplicated.
  void set_header(std::string_view line);
  bool has_header() const noexcept { return !columns_.empty(); }
  /// Parses one data row. On success fills *out and returns kNone; the time-order check uses the previous
  /// accepted row. Sets *column to the 1-based offending column on failure.
  CsvReject parse_row(std::string_view line, ImuSample* out, int* column);
  ImuKind kind() const noexcept { return kind_; }
  const std::vector<std::string>& header() const noexcept { return columns_; }

 private:
  ImuCsvOptions opt_;
  std::string source_;
  ImuKind kind_ = ImuKind::kRate;
  std::vector<std::string> columns_;
  int idx_t_ = -1;
  int idx_dt_ = -1;
  std::array<int, 3> idx_gyro_{};
  std::array<int, 3> idx_accel_{};
  std::size_t needed_ = 0;        ///< highest needed column index + 1
  Eigen::Matrix3d M_bc_;          ///< body <- columns: C_bs * axis mapping
  double gyro_scale_ = 1.0;       ///< to rad/s or rad
  double accel_scale_ = 1.0;      ///< to m/s^2 or m/s
  std::optional<TimeNs> last_t_;        ///< time of the last accepted row
  std::optional<TimeNs> interval_ref_;  ///< time of the last row with a readable, increasing time
  std::vector<std::string_view> fields_;  // scratch
};

/// Line-fed reader with the report bookkeeping (skipped lines, header, per-reason rejections with line
/// numbers): the whole-text reader and the streaming file source (io/recorded_sources.hpp) both use it.
class ImuCsvLineReader {
 public:
  /// Throws ImuCsvFormatError when the options are invalid.
  ImuCsvLineReader(const ImuCsvOptions& options, const std::string& source);
  /// One line (without its break; the first line may carry a UTF-8 BOM). Returns true and fills *out for an
  /// accepted sample; blank / comment / header / rejected lines return false (and are counted). Throws
  /// ImuCsvFormatError for a header lacking a required column.
  bool feed(std::string_view line, ImuSample* out);
  /// End of input: throws ImuCsvFormatError when no header row was seen.
  void finish() const;
  const ImuCsvReport& report() const noexcept { return report_; }

 private:
  ImuCsvParser parser_;
  ImuCsvReport report_;
  std::size_t max_issues_;
  char comment_;
  std::uint64_t line_no_ = 0;
};

struct ImuCsvResult {
  std::vector<ImuSample> samples;
  ImuCsvReport report;
};

/// Reads a whole CSV text. The first non-blank, non-comment line is the header (a UTF-8 BOM is ignored).
/// Throws ImuCsvFormatError (no header, missing column, bad options).
ImuCsvResult read_imu_csv_text(std::string_view text, const std::string& source, const ImuCsvOptions& options = {});
/// Reads a file; throws IoError when it cannot be read, ImuCsvFormatError as above.
ImuCsvResult read_imu_csv_file(const std::string& path, const ImuCsvOptions& options = {});

/// CSV number: [+-]digits[.digits][e[+-]digits], surrounding spaces and double quotes ignored.
/// kNone, kEmptyField, kBadNumber, kNonFinite.
CsvReject parse_csv_double(std::string_view text, double* out) noexcept;
/// A time in `unit` -> integer ns, exact for decimal text (no double rounding; digits beyond 1 ns are
/// rounded half up). kNone, kEmptyField, kBadNumber, kNonFinite ("nan"), kOutOfRange (beyond int64 ns).
CsvReject parse_csv_time(std::string_view text, ImuTimeUnit unit, TimeNs* out) noexcept;

}  // namespace shipnav::io

#pragma once
/// @file
/// @brief The navigation CSV of `shipnav run` (a stream: one row per output solution, flushed at least once a
/// second of wall time and at close). Columns, units in the names:
///   t_ns, utc, lat_deg, lon_deg, h_m, vn_mps, ve_mps, vd_mps, roll_deg, pitch_deg, heading_deg,
///   sigma_n_m, sigma_e_m, sigma_d_m, sigma_vn_mps, sigma_ve_mps, sigma_vd_mps,
///   sigma_roll_deg, sigma_pitch_deg, sigma_heading_deg,
///   gyro_bias_{x,y,z}_dps, accel_bias_{x,y,z}_mps2, sigma_gyro_bias_{x,y,z}_dps, sigma_accel_bias_{x,y,z}_mps2,
///   mode, valid, alerts (names joined by '|'), gnss_fused, gnss_rejected, heading_fused, heading_rejected,
///   speed_log_fused, speed_log_rejected, imu_rejected, gnss_test_ratio, heading_test_ratio
/// and with a truth trajectory (estimate - truth; position in metres NED at the truth):
///   err_n_m, err_e_m, err_d_m, err_vn_mps, err_ve_mps, err_vd_mps, err_roll_deg, err_pitch_deg, err_heading_deg
/// A write error (disk full, ...) is kept in error() and the writer stops writing; the caller reports it and
/// keeps navigating; everything written before stays on disk, and the file ends after its last complete row
/// (a row cut by the failing write is removed; rows_lost() counts every row that is not on disk).
#include <Eigen/Core>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>

#include "filters/nav_solution.hpp"
#include "io/csv_writer.hpp"

namespace shipnav::io {

class NavCsvWriter {
 public:
  /// Opens (truncates) the file and writes the header. Throws IoError when it cannot be created.
  NavCsvWriter(const std::string& path, bool with_truth_errors);
  ~NavCsvWriter();
  NavCsvWriter(const NavCsvWriter&) = delete;
  NavCsvWriter& operator=(const NavCsvWriter&) = delete;

  /// One row; `error` is the 9-vector of filters::solution_error (required when constructed with truth
  /// errors; empty fields when nullopt).
  void write(const filters::NavSolution& s, const std::optional<Eigen::Matrix<double, 9, 1>>& error = std::nullopt);
  /// Writes the buffer out when a second of wall time passed since the last flush.
  void maybe_flush();
  void flush();
  /// Flushes and closes; further writes are ignored.
  void close();

  std::uint64_t rows() const noexcept { return rows_; }
  std::uint64_t rows_lost() const noexcept { return lost_; }
  const std::string& error() const noexcept { return error_; }
  const std::string& path() const noexcept { return path_; }

 private:
  std::string path_;
  bool truth_;
  std::FILE* f_ = nullptr;
  CsvWriter w_;
  std::uint64_t rows_ = 0;
  std::uint64_t lost_ = 0;
  std::uint64_t buffered_rows_ = 0;
  std::uint64_t committed_bytes_ = 0;  ///< bytes of the file known to be on disk (whole rows and the header)
  /// Writes n bytes; on failure sets error_, keeps the complete rows that reached the file and truncates it
  /// after the last of them.
  void write_out(const char* data, std::size_t n);
  std::string error_;
  std::chrono::steady_clock::time_point last_flush_;
};

}  // namespace shipnav::io

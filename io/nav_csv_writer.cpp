#include "io/nav_csv_writer.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <string_view>

#include <unistd.h>

#include "io/atomic_file.hpp"
#include "io/utc_time.hpp"
#include "nav/rotation.hpp"

namespace shipnav::io {

namespace {

constexpr double kR2D = rot::kRadToDeg;
constexpr std::size_t kBufferBytes = 1 << 20;  // write out at least every MiB, whatever the clock says

void fixed3(CsvWriter& w, const Eigen::Vector3d& v, double scale, int decimals) {
  for (int i = 0; i < 3; ++i) w.add_fixed(v[i] * scale, decimals);
}

void ratio(CsvWriter& w, double r) {
  if (std::isfinite(r)) {
    w.add_fixed(r, 4);
  } else {
    w.add_empty();
  }
}

}  // namespace

NavCsvWriter::NavCsvWriter(const std::string& path, bool with_truth_errors)
    : path_(path), truth_(with_truth_errors), last_flush_(std::chrono::steady_clock::now()) {
  f_ = std::fopen(path.c_str(), "wb");
  if (!f_) throw IoError("create", path, errno);
  // Unbuffered: w_ is the buffer. A failed write then leaves nothing in stdio that fclose() would append
  // after write_out() cut the file back to its last complete row.
  std::setvbuf(f_, nullptr, _IONBF, 0);
  w_.header({"t_ns", "utc", "lat_deg", "lon_deg", "h_m", "vn_mps", "ve_mps", "vd_mps", "roll_deg", "pitch_deg",
             "heading_deg", "sigma_n_m", "sigma_e_m", "sigma_d_m", "sigma_vn_mps", "sigma_ve_mps", "sigma_vd_mps",
             "sigma_roll_deg", "sigma_pitch_deg", "sigma_heading_deg", "gyro_bias_x_dps", "gyro_bias_y_dps",
             "gyro_bias_z_dps", "accel_bias_x_mps2", "accel_bias_y_mps2", "accel_bias_z_mps2",
             "sigma_gyro_bias_x_dps", "sigma_gyro_bias_y_dps", "sigma_gyro_bias_z_dps", "sigma_accel_bias_x_mps2",
             "sigma_accel_bias_y_mps2", "sigma_accel_bias_z_mps2", "mode", "valid", "alerts", "gnss_fused",
             "gnss_rejected", "heading_fused", "heading_rejected", "speed_log_fused", "speed_log_rejected",
             "imu_rejected", "gnss_test_ratio", "heading_test_ratio"});
  if (truth_) {
    // The header is one row: reopen it by appending the extra names before the line break.
    std::string h = w_.data();
    h.pop_back();
    h += ",err_n_m,err_e_m,err_d_m,err_vn_mps,err_ve_mps,err_vd_mps,err_roll_deg,err_pitch_deg,err_heading_deg\n";
    w_.clear_buffer();
    write_out(h.data(), h.size());
  }
  flush();
}

NavCsvWriter::~NavCsvWriter() { close(); }

void NavCsvWriter::write(const filters::NavSolution& s, const std::optional<Eigen::Matrix<double, 9, 1>>& error) {
  if (!f_ || !error_.empty()) {
    ++lost_;
    return;
  }
  const Geodetic& p = s.state.kin.pos;
  w_.add_int(s.t_ns);
  w_.add_text(format_iso8601_utc(s.t_ns));
  // 1e-9 deg = 0.1 mm; 1e-4 m; 1e-4 m/s; 1e-5 deg of attitude.
  w_.add_fixed(p.lat_rad * kR2D, 9).add_fixed(p.lon_rad * kR2D, 9).add_fixed(p.h_m, 4);
  fixed3(w_, s.state.kin.v_n, 1.0, 4);
  w_.add_fixed(s.rpy.roll_rad * kR2D, 5).add_fixed(s.rpy.pitch_rad * kR2D, 5);
  w_.add_fixed(rot::wrap_two_pi(s.rpy.yaw_rad) * kR2D, 5);
  fixed3(w_, s.sigma_pos_ned_m, 1.0, 4);
  fixed3(w_, s.sigma_vel_ned_mps, 1.0, 5);
  fixed3(w_, s.sigma_rpy_rad, kR2D, 5);
  for (int i = 0; i < 3; ++i) w_.add_double(s.state.gyro_bias_b[i] * kR2D);
  for (int i = 0; i < 3; ++i) w_.add_double(s.state.accel_bias_b[i]);
  for (int i = 0; i < 3; ++i) w_.add_double(s.sigma_gyro_bias_radps[i] * kR2D);
  for (int i = 0; i < 3; ++i) w_.add_double(s.sigma_accel_bias_mps2[i]);
  w_.add_text(filters::to_string(s.mode));
  w_.add_int(s.valid ? 1 : 0);
  std::string alerts = filters::alerts_to_string(s.alerts);
  for (char& c : alerts) {
    if (c == ',') c = '|';
  }
  w_.add_text(alerts);
  const filters::HealthReport& h = s.health;
  w_.add_int(static_cast<std::int64_t>(h.gnss_position.fused));
  w_.add_int(static_cast<std::int64_t>(h.gnss_position.rejected_total()));
  w_.add_int(static_cast<std::int64_t>(h.heading.fused));
  w_.add_int(static_cast<std::int64_t>(h.heading.rejected_total()));
  w_.add_int(static_cast<std::int64_t>(h.speed_log.fused));
  w_.add_int(static_cast<std::int64_t>(h.speed_log.rejected_total()));
  w_.add_int(static_cast<std::int64_t>(h.imu.rejected_total()));
  ratio(w_, h.gnss_position.last_test_ratio);
  ratio(w_, h.heading.last_test_ratio);
  if (truth_) {
    for (int i = 0; i < 9; ++i) {
      if (!error) {
        w_.add_empty();
      } else {
        const double scale = i < 6 ? 1.0 : kR2D;
        w_.add_fixed((*error)[i] * scale, i < 6 ? 4 : 5);
      }
    }
  }
  w_.end_row();
  ++rows_;
  ++buffered_rows_;
  if (w_.size() >= kBufferBytes) {
    flush();
  } else {
    maybe_flush();
  }
}

void NavCsvWriter::maybe_flush() {
  if (std::chrono::steady_clock::now() - last_flush_ >= std::chrono::seconds(1)) flush();
}

void NavCsvWriter::flush() {
  last_flush_ = std::chrono::steady_clock::now();
  if (!f_) return;
  if (error_.empty() && w_.size() > 0) {
    write_out(w_.data().data(), w_.size());
  } else if (error_.empty() && std::fflush(f_) != 0) {
    error_ = "write '" + path_ + "': " + std::strerror(errno);
  }
  w_.clear_buffer();
  buffered_rows_ = 0;
}

void NavCsvWriter::write_out(const char* data, std::size_t n) {
  const std::size_t written = std::fwrite(data, 1, n, f_);
  if (written == n) {
    committed_bytes_ += n;
    return;
  }
  error_ = "write '" + path_ + "': " + std::strerror(errno);
  // Part of the buffer may be on disk (a full disk takes what fits). Keep its complete rows and cut the file
  // back after the last one, so the file stays a valid CSV: every row on disk is whole, none is torn.
  const std::string_view part(data, written);
  const std::size_t last_break = part.rfind('\n');
  const std::size_t keep = last_break == std::string_view::npos ? 0 : last_break + 1;
  const auto rows_kept = static_cast<std::uint64_t>(std::count(part.begin(), part.begin() + static_cast<std::ptrdiff_t>(keep), '\n'));
  committed_bytes_ += keep;
  if (::ftruncate(::fileno(f_), static_cast<off_t>(committed_bytes_)) != 0) {
    error_ += std::string("; cutting the partial row failed: ") + std::strerror(errno);
  }
  // The header is written alone (constructor), so the kept breaks of a later buffer are rows of it.
  lost_ += buffered_rows_ - std::min(rows_kept, buffered_rows_);
}

void NavCsvWriter::close() {
  if (!f_) return;
  flush();
  if (std::fclose(f_) != 0 && error_.empty()) error_ = "close '" + path_ + "': " + std::strerror(errno);
  f_ = nullptr;
}

}  // namespace shipnav::io

#pragma once
/// @file
/// @brief The initialization window's IMU - TG difference series d_i (METHOD.md section 5) as CSV, for the
/// report's residual histograms (tools/plot_demo.py forms r_i = d_i - b_hat per strategy).
/// Columns: t_s (since the series' first sample), then d for gyro x / y / z [rad/s] and accel x / y / z [m/s^2].
/// Written atomically (io::AtomicFileWriter): a failure leaves no partial file.
#include <string>

#include "init/bias_initializer.hpp"

namespace shipnav::io {

/// The CSV text of `series` (a header row, then one row per sample, 9 significant digits). Throws
/// std::invalid_argument when an axis' length differs from the time column's.
std::string render_difference_csv(const init::DifferenceSeries& series);

/// Writes render_difference_csv(series) to `path`. Throws IoError.
void write_difference_csv(const init::DifferenceSeries& series, const std::string& path);

}  // namespace shipnav::io

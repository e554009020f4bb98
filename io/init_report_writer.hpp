#pragma once
/// @file
/// @brief The initialization report as text tables like the paper's (T2-T10), Markdown and JSON, and the truth
/// file reader of `shipnav init --truth`. Units: gyro values in deg/s everywhere (biases, residuals, errors),
/// accelerometer values in m/s^2; the JSON carries SI values (rad/s) with the unit in the key name as well.
#include <string>
#include <vector>

#include "filters/navigator.hpp"
#include "init/init_report.hpp"

namespace shipnav::io {

/// Paper-style text tables: estimated biases, residual mean / median / RMS, correlation (uncentered and
/// Pearson), with a truth the estimate-vs-truth errors; then window, motion, lags, warnings, timings, seed.
std::string render_init_text(const init::InitReport& report);
/// The same content as GitHub Markdown tables.
std::string render_init_markdown(const init::InitReport& report);
/// JSON (format "shipnav-init-report", version 1), 2-space indented, trailing newline.
std::string render_init_json(const init::InitReport& report);

struct InitReportFiles {
  std::vector<std::string> paths;  ///< init_report.txt, init_report.md, init_report.json in `dir`
};

/// Writes the three renderings into `dir` (created if missing), each atomically (io/atomic_file.hpp). Throws
/// io::IoError.
InitReportFiles write_init_report(const init::InitReport& report, const std::string& dir);

/// Reads truth biases: the simulator's injected.json (format "shipnav-injected-errors": the realised mean
/// bias, with the configured constant bias as the second reference), or a JSON object
/// {"gyro_bias_dps": [x, y, z], "accel_bias_mps2": [x, y, z]}. Throws std::invalid_argument naming the file and
/// the problem.
init::TruthBiases read_truth_file(const std::string& path);

/// Reads the EKF seed (biases and their sigmas) of an init report written by render_init_json
/// (`shipnav init --out DIR` -> DIR/init_report.json), for `shipnav run --bias-seed`. The covariance is
/// diagonal (the report carries sigmas). Throws std::invalid_argument naming the file and the problem.
filters::BiasSeed read_bias_seed_file(const std::string& path);

}  // namespace shipnav::io

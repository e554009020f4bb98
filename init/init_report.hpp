#pragma once
/// @file
/// @brief The numbers of the initialization report (METHOD.md section 9, the paper's tables T2-T10): per
/// strategy and axis the estimated bias, the residual r = d - b mean / median / RMS, the correlation between
/// the bias-corrected IMU x' = x - b and the TG output y, uncentered sum(x' y) / sqrt(sum x'^2 sum y^2) (what
/// the paper appears to report) and Pearson (offset-invariant), and with a truth the error |b - b_true|.
/// SI inside; the writers (io/init_report_writer.hpp) print gyros in deg/s throughout (the paper's residual
/// tables are in rad/s although labelled deg/s, METHOD.md section 9; we do not mix).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "init/initializer.hpp"
#include "init/xy_landscape.hpp"

namespace shipnav::init {

/// Residual statistics of one axis for a bias b (METHOD.md section 9 formulas).
struct AxisStats {
  double bias = 0.0;             ///< b [SI]
  double sigma = 0.0;            ///< the strategy's 1-sigma, 0 when it has none [SI]
  bool observable = true;
  bool has_residuals = false;    ///< a difference series was available
  double residual_mean = 0.0;    ///< mean(d) - b
  double residual_median = 0.0;  ///< median(d) - b
  double residual_rms = 0.0;     ///< sqrt(mean((d - b)^2))
  double corr_uncentered = 0.0;  ///< sum((x - b) y) / sqrt(sum (x - b)^2 sum y^2)
  double corr_pearson = 0.0;     ///< Pearson of x and y (independent of b)
  bool has_truth = false;
  double truth = 0.0;            ///< b_true [SI]
  double error = 0.0;            ///< |b - b_true| [SI]
};

/// Statistics of axis `axis` of `d` for the bias `bias`. Throws std::invalid_argument on an empty series.
AxisStats residual_stats(const DifferenceSeries& d, std::size_t axis, double bias);

struct StrategyReport {
  std::string name;
  bool ok = false;
  std::string error;
  bool selected = false;
  std::array<AxisStats, kAxes> axes;
  std::vector<std::string> warnings;
  std::vector<std::pair<std::string, double>> diagnostics;
};

/// Truth biases for scoring (simulation: the realised mean bias of the run).
struct TruthBiases {
  Vector6d bias = Vector6d::Zero();   ///< SI, axis order gyro x y z, accel x y z
  std::string source;                 ///< "simulation (realised mean bias)", a file name, ...
  /// Optional second reference (e.g. the configured constant bias, without the random-walk / Gauss-Markov part).
  std::optional<Vector6d> constant;
};

struct InitReport {
  std::string selected;
  std::vector<StrategyReport> strategies;   ///< the selected first, then the compared ones in name order
  std::optional<TruthBiases> truth;
  /// The final (after X/Y refinement) estimate and the EKF seed.
  std::array<AxisStats, kAxes> final_axes;
  filters::BiasSeed seed;
  std::string xy_method;
  std::optional<XyRefinement> xy;
  std::vector<std::pair<std::string, XyRefinement>> xy_compared;  ///< refiners run beside, for comparison
  std::optional<XyLandscape> xy_landscape;
  // Window and pipeline summary.
  double window_start_s = 0.0;   ///< since 1970 (UTC ns / 1e9)
  double window_length_s = 0.0;
  bool has_pipeline = false;
  std::size_t grid_points = 0;
  double grid_rate_hz = 0.0;
  std::string attitude_source;
  LagEstimate gnss_lag;
  LagEstimate heading_lag;
  MotionReport motion;
  std::vector<std::string> warnings;
  std::vector<StageTiming> timings;
};

/// Builds the report from a run. With a truth, every axis gets its error.
InitReport make_init_report(const InitResult& result, const std::optional<TruthBiases>& truth = std::nullopt);

/// Horizontal accelerometer bias expressed as the equivalent tilt b / g [rad] (METHOD.md Q18).
double equivalent_tilt_rad(double accel_bias_mps2);

}  // namespace shipnav::init

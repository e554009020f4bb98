#pragma once
/// @file
/// @brief The initialization framework's contracts: the window of data an initializer sees, the IMU - TG
/// difference series the paper's estimators work on (METHOD.md sections 3-5), what a strategy returns, and the
/// two plugin interfaces: a `BiasInitializer` (six-axis biases; the paper's mean / median / ncc /
/// least_squares / fft / butterworth and the none / static / ekf baselines) and an `XyRefiner` (the horizontal
/// accelerometer biases by altitude-drift minimisation, METHOD.md section 6: xy_ceres, xy_grid).
///
/// Axis order everywhere: gyro x, y, z [rad/s], accel x, y, z [m/s^2], body FRD, SI inside (deg/s only in
/// reports).
#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "filters/ekf_config.hpp"
#include "filters/navigator.hpp"
#include "filters/replay.hpp"
#include "init/strategy_params.hpp"
#include "nav/samples.hpp"
#include "nav/tg_sampled.hpp"

namespace shipnav::init {

inline constexpr std::size_t kAxes = 6;
using Vector6d = Eigen::Matrix<double, 6, 1>;

/// Index of an axis in the six-axis vectors.
enum class Axis : std::uint8_t { kGyroX = 0, kGyroY, kGyroZ, kAccelX, kAccelY, kAccelZ };
/// "gyro_x", ..., "accel_z".
const char* axis_name(std::size_t axis);
/// "rad/s" for gyro axes, "m/s^2" for accelerometer axes.
const char* axis_si_unit(std::size_t axis);

/// The data of the initialization window (views; the caller keeps the storage alive). Times on the IMU time
/// base; streams in time order.
struct InitWindow {
  filters::Span<ImuSample> imu;
  filters::Span<GnssFix> gnss;          ///< antenna fixes
  filters::Span<HeadingSample> heading; ///< gyrocompass
  filters::Span<SpeedLogSample> speed_log;
  /// External roll / pitch (e.g. PASHR from an MRU), for the attitude source "external"; may be empty.
  filters::Span<RollPitchSample> external_attitude;
  TimeNs start_ns = 0;  ///< window [start_ns, end_ns)
  TimeNs end_ns = 0;
};

/// The IMU - TG difference on the common grid (METHOD.md section 5 notation): x_i = IMU (resampled to the
/// grid), y_i = TG output, d_i = x_i - y_i, per axis, SI.
struct DifferenceSeries {
  std::vector<TimeNs> t_ns;
  double rate_hz = 0.0;
  std::array<std::vector<double>, kAxes> imu;   ///< x_i
  std::array<std::vector<double>, kAxes> tg;    ///< y_i
  std::array<std::vector<double>, kAxes> diff;  ///< d_i
  std::size_t size() const { return t_ns.size(); }
};

/// What a strategy is given. `difference` is null for strategies that do not need it (needs_difference()
/// false); `prior` holds the biases from config with their covariance (the `none` strategy returns them).
struct StrategyContext {
  const InitWindow* window = nullptr;
  const DifferenceSeries* difference = nullptr;
  const filters::EkfConfig* ekf = nullptr;  ///< the filter configuration (lever arms, noise)
  filters::BiasSeed prior;
};

/// A six-axis bias estimate.
struct BiasEstimate {
  Vector6d bias = Vector6d::Zero();   ///< SI
  Vector6d sigma = Vector6d::Zero();  ///< 1-sigma, SI; 0 when the strategy has no uncertainty model
  /// false for axes the strategy cannot observe (accel x / y from the TG difference: METHOD.md section 3).
  std::array<bool, kAxes> observable{true, true, true, true, true, true};
  std::vector<std::string> warnings;             ///< human-readable, e.g. an NCC boundary hit
  std::map<std::string, double> diagnostics;     ///< numbers worth reporting ("ncc.offset_steps", ...)
};

/// A six-axis bias initialization strategy. Implementations are stateless after construction (parameters
/// only) and estimate() is const and thread-safe.
class BiasInitializer {
 public:
  virtual ~BiasInitializer() = default;
  /// The registry name ("butterworth").
  virtual std::string name() const = 0;
  /// True (default) when estimate() needs context.difference.
  virtual bool needs_difference() const { return true; }
  /// Throws std::invalid_argument with a clear message when the data do not allow an estimate.
  virtual BiasEstimate estimate(const StrategyContext& context) const = 0;
};

/// What an X/Y refiner is given: the window, the filter configuration to re-run, and the six-axis estimate of
/// the selected strategy, whose gyro biases and accel z (and accel x / y as the starting point) are held.
struct RefineContext {
  const InitWindow* window = nullptr;
  const filters::EkfConfig* ekf = nullptr;
  filters::NavigatorOptions navigator;  ///< alignment / initial state used for every re-run
  BiasEstimate strategy_estimate;
};

/// Result of an X/Y refinement.
struct XyRefinement {
  Eigen::Vector3d accel_bias_mps2 = Eigen::Vector3d::Zero();  ///< x, y refined; z refined only when joint
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();       ///< of the refined components [m^2/s^4]
  bool refined_z = false;
  bool observable = true;      ///< false: the guard kept the prior (see message)
  int iterations = 0;
  int objective_evaluations = 0;  ///< EKF re-runs
  double initial_cost = 0.0;
  double final_cost = 0.0;
  std::string termination;     ///< e.g. Ceres' termination type, or "grid: loop unchanged"
  std::string message;         ///< why the guard fired, or a summary
  /// The search path, as drawn over the objective landscape (tools/plot_demo.py):
  ///   xy_ceres: the start (loop 0), then the point after every successful trust-region step (Ceres'
  ///     IterationCallback with update_state_every_iteration; loop is Ceres' iteration number);
  ///   xy_grid: the start (0, 0), then the point after every 1-D scan (the loop table, METHOD.md T11) and every
  ///     golden-section refinement (loops after grid_max_loops continue the count).
  struct PathPoint {
    int loop = 0;
    char axis = '-';  ///< xy_grid: the axis just scanned ('x', 'y', 'z'); '-' for the start and for Ceres
    Eigen::Vector3d accel_bias_mps2 = Eigen::Vector3d::Zero();
    double cost = 0.0;  ///< 0.5 sum r^2 [m^2] (Ceres: with the robust loss applied)
  };
  std::vector<PathPoint> path;
};

/// The horizontal accelerometer refinement. Stateless after construction; refine() is const.
class XyRefiner {
 public:
  virtual ~XyRefiner() = default;
  virtual std::string name() const = 0;
  virtual XyRefinement refine(const RefineContext& context) const = 0;
};

}  // namespace shipnav::init

#pragma once
/// @file
/// @brief The altitude-drift objective of the X/Y accelerometer refinement (METHOD.md 6.3-6.4, Q12, Q13, Q15):
/// for a candidate accel bias (bx, by[, bz]), with the gyro biases (and accel z when not refined) of the
/// strategy estimate held, the INS/GNSS/gyrocompass EKF is re-run over the window with both bias states
/// frozen at the candidate (filters::run_replay, EkfConfig::freeze_gyro_bias / freeze_accel_bias,
/// NavigatorOptions::bias_seed) and its antenna altitude is compared with the GNSS altitude at the GNSS epochs.
///
/// Each evaluation is a full, independent run_replay (no shared mutable state; the objective itself is
/// immutable after construction except for an atomic evaluation counter), so evaluate() is thread-safe and
/// deterministic: the same candidate gives bit-identical residuals in any thread.
#include <Eigen/Core>
#include <atomic>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "filters/ekf_config.hpp"
#include "filters/replay.hpp"
#include "init/bias_initializer.hpp"
#include "init/xy_config.hpp"

namespace shipnav::init {

/// One evaluation of the objective.
struct XyEvaluation {
  std::vector<double> residuals_m;  ///< one per comparison epoch, fixed order and count [m]
  double cost = 0.0;                ///< 0.5 * sum r^2 [m^2] (Ceres' convention, no loss)
  double mean_square_m2 = 0.0;      ///< J = mean(r^2) (METHOD.md Q13 default) [m^2]
  std::size_t missing = 0;          ///< epochs the run did not reach (residual set to 0)
};

class XyObjective {
 public:
  /// Prepares the filter configuration (biases frozen, height aiding per the residual variant) and the
  /// comparison epochs: the valid GNSS fixes of the window after the filter's initialisation (+ skip) and, for
  /// kIncrement, those with a partner epoch increment_interval_s earlier. Runs the filter once at the
  /// strategy estimate to find the initialisation time (the alignment does not depend on the biases).
  /// Throws std::invalid_argument when the context is incomplete, the filter never initialises, or fewer
  /// than 10 comparison epochs remain.
  XyObjective(const RefineContext& context, const XyRefineConfig& config);

  /// Residuals for the accel bias `accel_bias_mps2` (all three components; z is whatever the caller holds).
  /// Thread-safe; counts one evaluation.
  XyEvaluation evaluate(const Eigen::Vector3d& accel_bias_mps2) const;

  /// Evaluates several candidates, concurrently on config.threads threads when config.parallel (results in
  /// input order; identical to sequential evaluation).
  std::vector<XyEvaluation> evaluate_many(const std::vector<Eigen::Vector3d>& candidates) const;

  std::size_t num_residuals() const { return epochs_.size(); }
  /// EKF re-runs so far (including the construction run).
  int evaluations() const { return evaluations_.load(); }
  /// The accel bias of the strategy estimate (the starting point / prior).
  const Eigen::Vector3d& prior_accel_bias() const { return prior_accel_; }
  TimeNs init_time_ns() const { return init_time_ns_; }
  const XyRefineConfig& config() const { return config_; }
  /// The filter configuration used for every re-run.
  const filters::EkfConfig& ekf_config() const { return ekf_; }

 private:
  struct Epoch {
    TimeNs t_ns = 0;
    double h_gnss_m = 0.0;
    std::ptrdiff_t partner = -1;  ///< kIncrement: index of the epoch T earlier in heights_ order
  };
  /// Antenna heights of the EKF at every valid GNSS epoch (post-update for kDifference / kIncrement, the
  /// pre-update prediction for kInnovation); NaN where not reached.
  std::vector<double> run_heights(const Eigen::Vector3d& accel_bias_mps2, TimeNs* init_time_ns) const;

  XyRefineConfig config_;
  filters::EkfConfig ekf_;
  std::vector<GnssFix> gnss_copy_;  ///< the window's fixes with the vertical velocity de-weighted
  filters::ReplayInputs inputs_;
  filters::ReplayOptions options_;
  Eigen::Vector3d gyro_bias_;
  Eigen::Vector3d prior_accel_;
  TimeNs init_time_ns_ = 0;
  std::vector<TimeNs> fix_times_;    ///< all valid fixes of the window, in time order
  std::vector<double> fix_heights_;  ///< their heights [m]
  std::vector<std::size_t> epoch_fix_;  ///< index into fix_times_ of each comparison epoch
  std::vector<Epoch> epochs_;
  mutable std::atomic<int> evaluations_{0};
};

/// Runs `tasks` on up to `threads` threads (sequentially when threads <= 1); rethrows the first exception.
void run_parallel(std::vector<std::function<void()>>& tasks, int threads);

}  // namespace shipnav::init

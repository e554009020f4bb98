#pragma once
/// @file
/// @brief The built-in six-axis bias strategies (one .cpp each): the paper's estimators on the IMU - TG
/// difference (METHOD.md section 5: mean, median, ncc, least_squares, fft, butterworth) and the baselines
/// (none, static, ekf). Each class has plain options (SI inside) and `from_params`, which reads the YAML
/// `init.params` (human units in the key names), validates them, and rejects unknown (misspelt) keys.
///
/// Axis order: gyro x, y, z [rad/s], accel x, y, z [m/s^2]. The difference strategies mark accel x / y as not
/// observable with a warning (the TG difference absorbs a horizontal bias as tilt, METHOD.md section 3).
#include <Eigen/Core>
#include <memory>
#include <string>

#include "init/bias_initializer.hpp"
#include "init/strategy_params.hpp"

namespace shipnav::plugins {

// ---------------------------------------------------------------------------------------------------------
// Estimators on the difference series (METHOD.md section 5)
// ---------------------------------------------------------------------------------------------------------

/// b = mean(d) (Neumaier-compensated sum). Sigma: batch means (strategy_common.hpp).
class MeanStrategy final : public init::BiasInitializer {
 public:
  static std::unique_ptr<init::BiasInitializer> from_params(const init::StrategyParams& params);
  std::string name() const override { return "mean"; }
  init::BiasEstimate estimate(const init::StrategyContext& context) const override;
};

/// b = median(d), robust to outlier bursts. Sigma: robust spread of batch medians.
class MedianStrategy final : public init::BiasInitializer {
 public:
  static std::unique_ptr<init::BiasInitializer> from_params(const init::StrategyParams& params);
  std::string name() const override { return "median"; }
  init::BiasEstimate estimate(const init::StrategyContext& context) const override;
};

/// Least squares b = argmin sum (d_i - A_i theta)^2, solved by Householder QR (Eigen), Groves 2nd ed. eq.
/// (7.11) with a unit weight. Model `constant`: A_i = [1] (the paper's LS, identical to the mean, METHOD.md
/// Q9); `linear`: A_i = [1, t_i - mean(t)], offset + drift, whose offset is still the mean because the
/// columns are orthogonal, and whose drift is reported as a diagnostic ("least_squares.<axis>.drift_per_s").
struct LeastSquaresOptions {
  enum class Model { kConstant, kLinear };
  Model model = Model::kConstant;
};
class LeastSquaresStrategy final : public init::BiasInitializer {
 public:
  explicit LeastSquaresStrategy(LeastSquaresOptions options = {}) : opt_(options) {}
  static std::unique_ptr<init::BiasInitializer> from_params(const init::StrategyParams& params);
  std::string name() const override { return "least_squares"; }
  init::BiasEstimate estimate(const init::StrategyContext& context) const override;

 private:
  LeastSquaresOptions opt_;
};

/// b = Re(DFT(d)[0]) / N through a real FFT (Eigen's unsupported FFT module, kissfft back end). The series
/// is zero-padded to the next power of two, which leaves the DC bin (the plain sum) unchanged and keeps the
/// transform O(N log N) for any N (a prime N would make kissfft's generic butterfly O(N^2)).
class FftStrategy final : public init::BiasInitializer {
 public:
  static std::unique_ptr<init::BiasInitializer> from_params(const init::StrategyParams& params);
  std::string name() const override { return "fft"; }
  init::BiasEstimate estimate(const init::StrategyContext& context) const override;
};

/// Low-pass Butterworth on d, the steady-state component is the bias (METHOD.md section 5.2 and Q7).
struct ButterworthOptions {
  enum class SteadyState {
    kTrimmedMean,  ///< zero-phase (forward-backward) filter, mean over [k0, N - k0)
    kCausalLast,   ///< causal filter started at steady state on d[0], last output (parity mode)
  };
  int order = 2;                 ///< 1..8
  double cutoff_hz = 0.1;        ///< -3 dB cutoff of one pass, the paper's 0.1 .. 0.5 Hz
  SteadyState steady_state = SteadyState::kTrimmedMean;
  /// k0 = ceil(max(trim_time_constants / cutoff_hz * fs, trim_fraction * N)) samples trimmed at each end.
  double trim_time_constants = 5.0;
  double trim_fraction = 0.05;
  /// Odd-extension length of the zero-phase filter [samples]; < 0: ceil(3 fs / cutoff_hz) (three time
  /// constants of the filter, METHOD.md 5.2), capped at N - 1.
  int padlen = -1;
};
class ButterworthStrategy final : public init::BiasInitializer {
 public:
  explicit ButterworthStrategy(ButterworthOptions options = {});
  static std::unique_ptr<init::BiasInitializer> from_params(const init::StrategyParams& params);
  std::string name() const override { return "butterworth"; }
  init::BiasEstimate estimate(const init::StrategyContext& context) const override;
  const ButterworthOptions& options() const { return opt_; }

 private:
  ButterworthOptions opt_;
};

/// Normalized cross-correlation offset search (METHOD.md section 5.3, Q8): b = argmax over the grid
/// {lo, lo + step, ..., <= hi} of the uncentered score s(b) = sum (x_i - b) y_i / sqrt(sum (x_i - b)^2 sum
/// y_i^2). An argmax on the first or last grid point is a boundary hit: a warning and the diagnostic
/// "ncc.<axis>.boundary_hit" = 1. Implemented for parity with the paper only; its estimates are erratic.
struct NccOptions {
  double gyro_min_radps = -0.3 * 0.017453292519943295;
  double gyro_max_radps = 0.3 * 0.017453292519943295;
  double gyro_step_radps = 0.0005 * 0.017453292519943295;
  double accel_min_mps2 = -0.2;
  double accel_max_mps2 = 0.2;
  double accel_step_mps2 = 1e-4;
  /// Throws std::invalid_argument naming the field when a range is empty or has more than 1e6 points.
  void validate() const;
};
class NccStrategy final : public init::BiasInitializer {
 public:
  explicit NccStrategy(NccOptions options = {});
  static std::unique_ptr<init::BiasInitializer> from_params(const init::StrategyParams& params);
  std::string name() const override { return "ncc"; }
  init::BiasEstimate estimate(const init::StrategyContext& context) const override;

 private:
  NccOptions opt_;
};

// ---------------------------------------------------------------------------------------------------------
// Baselines
// ---------------------------------------------------------------------------------------------------------

/// The biases from config: returns context.prior (sigma = sqrt of the diagonal of its covariance).
class NoneStrategy final : public init::BiasInitializer {
 public:
  static std::unique_ptr<init::BiasInitializer> from_params(const init::StrategyParams& params);
  std::string name() const override { return "none"; }
  bool needs_difference() const override { return false; }
  init::BiasEstimate estimate(const init::StrategyContext& context) const override;
};

/// Averaging while moored: stationary coarse alignment (Groves 2nd ed. section 5.6). Roll / pitch by
/// levelling the mean specific force (eq. 5.101), heading from the gyrocompass (the circular mean over the
/// window), position from GNSS (the IMU height through the lever arm). Then, with C_bn from that attitude,
/// b_g = mean(omega_ib_b) - C_bn omega_ie_n (eq. 5.41) and b_a = mean(f_b) - C_bn (-g_n). Levelling absorbs
/// the horizontal accelerometer biases (they come out ~0 and are marked not observable).
struct StaticOptions {
  double block_s = 1.0;                      ///< motion is judged on block means of this length [s]
  /// Stillness limits on the standard deviation of the block means (noise averaged down, motion not).
  double max_gyro_std_radps = 0.05 * 0.017453292519943295;
  double max_accel_std_mps2 = 0.05;
  double max_gnss_speed_mps = 0.3;           ///< GNSS speed (or fix-to-fix speed) limit [m/s]
  double max_gnss_spread_m = 10.0;           ///< horizontal spread of the fixes about their mean [m]
  double min_duration_s = 60.0;              ///< the window must cover at least this much IMU data [s]
  /// Assumed 1-sigma of the levelled tilt (horizontal accel bias / g) for the Earth-rate part of the gyro
  /// sigma [rad]; 0.05 m/s^2 / g by default (EkfConfig::initial accel bias sigma).
  double tilt_sigma_rad = 0.05 / 9.80665;
  double heading_sigma_rad = 0.1 * 0.017453292519943295;  ///< gyrocompass 1-sigma for the same purpose
};
class StaticStrategy final : public init::BiasInitializer {
 public:
  explicit StaticStrategy(StaticOptions options = {}) : opt_(options) {}
  static std::unique_ptr<init::BiasInitializer> from_params(const init::StrategyParams& params);
  std::string name() const override { return "static"; }
  bool needs_difference() const override { return false; }
  init::BiasEstimate estimate(const init::StrategyContext& context) const override;

 private:
  StaticOptions opt_;
};

/// The conventional method: the biases the EKF converges to over the window (filters::run_replay with bias
/// estimation on, started from the prior biases), with the filter's own 1-sigma.
struct EkfBaselineOptions {
  bool start_from_prior = true;  ///< start from context.prior's biases (else zero biases)
  /// Use context.prior.covariance as the initial bias covariance; else (default) EkfConfig::initial's sigmas.
  bool use_prior_covariance = false;
  /// 0: the final estimate; > 0: the mean of the emitted estimates over the last average_last_s seconds
  /// (smooths the bias wander; sigma is then the final filter sigma) [s].
  double average_last_s = 0.0;
};
class EkfBaselineStrategy final : public init::BiasInitializer {
 public:
  explicit EkfBaselineStrategy(EkfBaselineOptions options = {}) : opt_(options) {}
  static std::unique_ptr<init::BiasInitializer> from_params(const init::StrategyParams& params);
  std::string name() const override { return "ekf"; }
  bool needs_difference() const override { return false; }
  init::BiasEstimate estimate(const init::StrategyContext& context) const override;

 private:
  EkfBaselineOptions opt_;
};

}  // namespace shipnav::plugins

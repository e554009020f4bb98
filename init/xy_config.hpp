#pragma once
/// @file
/// @brief Options of the horizontal (X/Y) accelerometer-bias refinement by altitude-drift minimisation
/// (METHOD.md section 6, open questions Q12-Q15): which refiner, the objective's residual variant, the Ceres
/// problem (bounds, robust loss, difference step, tolerances), the paper's grid loop, parallel evaluation and
/// the observability guard. YAML section `init.xy` (io/config_section_init_xy.cpp); SI inside.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "init/strategy_params.hpp"

namespace shipnav::init {

/// Which refiner runs (registry names "xy_ceres", "xy_grid"; "none" keeps the strategy's X/Y).
enum class XyMethod : std::uint8_t { kNone, kCeres, kGrid };
const char* to_string(XyMethod m);

/// How the EKF altitude is compared with the GNSS altitude at the GNSS epochs (METHOD.md 6.3 / Q12). All
/// variants compare at the antenna: h_ant_EKF = h of (r_imu + C_nb lever_b) against the fix height, which
/// is the GNSS height measurement model of the filter itself.
enum class XyResidual : std::uint8_t {
  /// r_k = h_ant_EKF(t_k) - h_GNSS(t_k), EKF without height aiding (the paper's "altitude difference").
  kDifference,
  /// r_k = predicted - measured antenna height before the update (the height innovation), EKF with height
  /// aiding on (METHOD.md 6.4 variant B).
  kInnovation,
  /// r_k = [h_EKF(t_k) - h_EKF(t_k - T)] - [h_GNSS(t_k) - h_GNSS(t_k - T)], increments over
  /// increment_interval_s, EKF without height aiding ("correlation of the increment series").
  kIncrement,
};
const char* to_string(XyResidual r);

/// Robust loss on the per-epoch residuals (Ceres' HuberLoss / CauchyLoss with loss_scale_m).
enum class XyLoss : std::uint8_t { kNone, kHuber, kCauchy };
const char* to_string(XyLoss l);

/// All options of the X/Y refinement.
struct XyRefineConfig {
  XyMethod method = XyMethod::kCeres;
  /// Refine accel z jointly with x and y (the three-parameter problem). NOTE: on by default: the accel z of
  /// the TG-difference strategies is good to ~1.5e-4 m/s^2 (METHOD.md T8), and that error alone drifts the
  /// unaided vertical channel by hundreds of metres in 30 min (x cosh(t sqrt(2 g / R)) growth), which the
  /// two-parameter fit would otherwise absorb into x / y.
  bool joint_z = true;

  /// NOTE: innovation by default (measured, tests/init/xy_refine_test.cpp): without height aiding the vertical
  /// channel diverges (x cosh(t sqrt(2 g / R))), the plain difference reaches hundreds of metres to kilometres
  /// within 30 min, is dominated by the accel-z wander and the quadratic tilt term |b_h|^2 / (2 g), and
  /// Ceres then needs 20-30 iterations to land 0.02-0.05 m/s^2 off; the height-aided innovations are
  /// linear in the candidate and converge in ~5 iterations.
  XyResidual residual = XyResidual::kInnovation;
  double increment_interval_s = 10.0;  ///< kIncrement: increment span T [s]
  /// Fuse the vertical component of the GNSS velocity in the re-runs. NOTE: off by default: the filter's
  /// velocity update is 3-D, and a 2 cm/s vertical velocity at 5 Hz pins the vertical channel as firmly as a
  /// height update would, hiding the altitude drift the objective measures (METHOD.md 6.3: "the IGG must not be
  /// aided in altitude"). Off = the fixes are copied with the down-velocity sigma set to 1e4 m/s (the
  /// filter has no horizontal-only velocity switch).
  bool vertical_velocity = false;
  /// GNSS epochs in the first skip_initial_s after the filter's initialisation are not compared [s].
  double skip_initial_s = 0.0;

  /// Covariance propagation interval of the re-runs (EkfConfig::covariance_interval_s); 0 keeps the filter's.
  /// NOTE: the re-runs only need the gains to be close to the operational filter's; 0.2 s is still five
  /// samples per shortest wave period and cuts the cost of a re-run about 3x (measured: 0.27 -> 0.08 s for
  /// 30 min at 20 Hz); the test and the benchmark report both.
  double rerun_covariance_interval_s = 0.0;

  /// Box bounds on the refined accel bias (x, y, z) [m/s^2] (Ceres; the grid uses grid_min / grid_max).
  Eigen::Vector3d lower_mps2{-0.3, -0.3, -0.5};
  Eigen::Vector3d upper_mps2{0.3, 0.3, 0.5};

  XyLoss loss = XyLoss::kNone;
  double loss_scale_m = 1.0;  ///< scale of the robust loss (residuals are metres of altitude) [m]

  /// Central-difference step on the accel bias [m/s^2]. NOTE: chosen from the measured numerical noise of
  /// the EKF re-run and the curvature of the objective (tests/init/xy_objective_test.cpp,
  /// DifferenceStepStudy): flat from 1e-5 to 1e-2 for x / y.
  double diff_step_mps2 = 1e-4;
  /// Central-difference step on accel z (joint_z) [m/s^2]. NOTE: the innovations are ~270x more sensitive
  /// to z than to x / y. With the re-runs' gates open (rerun_open_gates) the derivative is constant to 1e-6
  /// relative from 1e-6 to 1e-3 and far off at 1e-2; with the filter's gates it moved by 1 % at 1e-4 and 7 %
  /// at 1e-3. z takes its own step.
  double diff_step_z_mps2 = 1e-6;
  int max_iterations = 30;
  double function_tolerance = 1e-10;   ///< Ceres: relative cost decrease
  double gradient_tolerance = 1e-12;   ///< Ceres: max-norm of the projected gradient
  double parameter_tolerance = 1e-6;   ///< Ceres: relative step size
  /// Ceres' coarse global stage: the start is the best of the strategy's estimate and a coarse_points x
  /// coarse_points grid over [grid_min, grid_max]^2 (one concurrent batch of EKF re-runs); 0: start at the
  /// strategy's estimate. A local method from the unobservable x / y ~ 0 ends in the wrong basin for large
  /// biases (the real-data pair 0.0405 / 0.1615: 6 of 10 seeds 0.13-0.16 m/s^2 off without it).
  int coarse_points = 5;
  /// The re-runs fuse every GNSS fix and heading (gates at p = 1 - 1e-12) and never reset, so that the
  /// objective is smooth in the candidate (see XyObjective); false: the filter's own gates and resets.
  /// Outliers of the window then reach the residuals: use loss huber / cauchy against them.
  bool rerun_open_gates = true;

  /// The paper's coordinate-descent loop (METHOD.md 6.2 / Q14).
  double grid_min_mps2 = -0.2;
  double grid_max_mps2 = 0.2;
  double grid_step_mps2 = 0.01;
  int grid_max_loops = 10;
  /// The grid result is refined by golden-section line searches (x, then y, [then z]) in
  /// [value - step, value + step] down to this interval, looped until nothing moves by more than it [m/s^2].
  double refine_tolerance_mps2 = 1e-4;

  /// Evaluate independent EKF re-runs (difference pairs, grid points) concurrently.
  bool parallel = true;
  int threads = 2;  ///< worker threads when parallel [-]

  /// Observability guard: the refinement is rejected (the prior is kept) when the 1-sigma of x or y from the
  /// covariance exceeds guard_max_sigma_mps2, or when the condition number of the Gauss-Newton Hessian J'J
  /// (in m/s^2 units) exceeds guard_max_condition.
  /// NOTE: 1e-2 separates the measured cases: 3e-3 .. 5.2e-3 (x, y) on the 30-min zig-zag, 3e-2 .. 1e-1 on the
  /// calm straight voyage (tests/init/xy_refine_test.cpp).
  double guard_max_sigma_mps2 = 1e-2;
  double guard_max_condition = 1e8;

  /// Empty when valid, else a message naming the first bad field (e.g. "init.xy.grid_step_mps2 ...").
  std::string validate() const;
};

/// The options as StrategyParams text (keys = the YAML key names of `init.xy`), so the registry's factories
/// can receive them; and back. from_params reads every key it knows and leaves the rest to the caller's
/// require_all_used; a bad value throws std::invalid_argument naming the key.
StrategyParams to_params(const XyRefineConfig& cfg, const std::string& prefix = "init.xy");
XyRefineConfig xy_config_from_params(const StrategyParams& params, const XyRefineConfig& defaults = {});
/// Keys read by xy_config_from_params.
const std::vector<std::string>& xy_param_keys();

}  // namespace shipnav::init

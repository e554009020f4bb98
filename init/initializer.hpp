#pragma once
/// @file
/// @brief One initialization run: window selection, the difference pipeline (when a strategy needs it), the
/// selected strategy (and, for --compare-all, every other), the optional X/Y refiner, the warnings, per-stage
/// timings, and the filters::BiasSeed that seeds the EKF.
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "filters/ekf_config.hpp"
#include "filters/navigator.hpp"
#include "init/bias_initializer.hpp"
#include "init/difference_pipeline.hpp"
#include "init/init_config.hpp"
#include "init/registry.hpp"
#include "init/xy_landscape.hpp"

namespace shipnav::init {

/// The mandatory warning of every TG-difference estimate (METHOD.md section 3).
inline constexpr const char* kAccelXyNotObservable =
    "accel x/y are not observable from the TG difference (METHOD.md section 3): a horizontal accelerometer bias "
    "b is absorbed as a tilt error of about b/g by the attitude source, so the estimates of these two axes are "
    "not to be used (refine them with init.xy, or keep the prior)";

/// What one strategy produced.
struct StrategyOutcome {
  std::string name;
  bool ok = false;
  std::string error;        ///< why it failed (ok == false)
  bool used_difference = false;
  BiasEstimate estimate;
  double seconds = 0.0;
};

struct InitRunOptions {
  bool compare_all = false;                 ///< run every strategy of config.compare (or every registered one)
  filters::NavigatorOptions navigator;      ///< alignment / initial state of the EKF pass and of the X/Y re-runs
  /// Refiners run beside init.xy.method on the same window and objective, for the report and the landscape
  /// plot (e.g. xy_grid beside xy_ceres); they do not seed the filter. Unknown names throw; the selected
  /// refiner's own name is skipped. Needs init.xy.method.
  std::vector<std::string> xy_compare;
  /// > 0: the objective's landscape on xy_landscape_points^2 (bx, by) points (as many EKF re-runs) over the
  /// box of every refiner's path, bz at the selected refiner's result (init/xy_landscape.hpp).
  int xy_landscape_points = 0;
};

struct InitResult {
  std::string strategy;                      ///< the selected one
  StrategyOutcome selected;                  ///< always ok (a failure of the selected strategy throws)
  std::vector<StrategyOutcome> compared;     ///< compare_all: every strategy run, in name order (incl. the selected)
  /// The selected estimate after the X/Y refinement (accel x / y, and z when the refiner did it jointly).
  BiasEstimate final_estimate;
  std::string xy_method;                     ///< empty: no refinement configured
  std::optional<XyRefinement> xy;
  std::vector<std::pair<std::string, XyRefinement>> xy_compared;  ///< InitRunOptions::xy_compare, in order
  std::optional<XyLandscape> xy_landscape;                         ///< InitRunOptions::xy_landscape_points
  filters::BiasSeed seed;                    ///< for NavigatorOptions::bias_seed
  /// The pipeline (difference series, TG, lags, motion report); null when no strategy needed it.
  std::shared_ptr<const DifferencePipelineResult> pipeline;
  TimeNs window_start_ns = 0;
  TimeNs window_end_ns = 0;
  double window_length_s = 0.0;
  std::vector<std::string> warnings;
  std::vector<StageTiming> timings;          ///< window, pipeline stages, strategies, refinement, total
};

/// Runs the initialization over `data` (all available streams; see select_window). Throws std::invalid_argument
/// for an invalid config, an unknown strategy / refiner (the message lists the registered names), bad data, or
/// a failure of the selected strategy; a failing compared strategy is recorded in its outcome instead.
InitResult run_initialization(const InitConfig& config, const filters::EkfConfig& ekf, const InitWindow& data,
                              const StrategyRegistry& registry, const InitRunOptions& options = {});

/// The prior of config.seed as a BiasSeed (diagonal covariance of the prior sigmas).
filters::BiasSeed prior_seed(const SeedOptions& seed);

/// The EKF seed of an estimate: observable axes take the estimate with sigma max(estimate sigma, floor);
/// unobservable axes keep the prior bias and sigma. Diagonal covariance.
filters::BiasSeed to_bias_seed(const BiasEstimate& estimate, const SeedOptions& seed);

}  // namespace shipnav::init

#pragma once
/// @file
/// @brief The payoff of `shipnav demo`: a simulated voyage with GNSS for the initialization window, then a
/// GNSS outage; the bias initialization runs on the aided part, and the outage is navigated (IMU + gyrocompass,
/// and with a speed log as a second case) from three ways of starting it. Every case navigates the aided part
/// the same way (the EKF from its prior, converging its biases); when GNSS is lost, which is also when the
/// initialization window ends and an engine re-seeds from it, the bias states are replaced:
///   initialization   by the initialization's biases and sigmas on the axes it observed (the others, accel
///                    x / y when the X/Y guard kept the prior, keep the filter's own);
///   ekf_convergence  not at all: the conventional method, the biases the EKF converged to;
///   zero             by zero biases with the prior's sigmas (filter.initial.*): an INS never initialized.
/// For each, the horizontal drift against the truth at fixed times into the outage and whether it stays inside
/// one nautical mile after an hour (the paper group's criterion for a useful backup).
/// Computation only (no printing); app/demo.cpp prints it. Deterministic for a config.
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "filters/nav_solution.hpp"
#include "filters/truth_compare.hpp"
#include "init/init_report.hpp"
#include "init/initializer.hpp"
#include "io/config.hpp"
#include "nav/simulator.hpp"

namespace shipnav::app {

inline constexpr double kNauticalMileM = 1852.0;

enum class BiasStart : std::uint8_t { kInitialization, kEkfConvergence, kZero };
const char* to_string(BiasStart s);
inline constexpr std::array<BiasStart, 3> kBiasStarts = {BiasStart::kInitialization, BiasStart::kEkfConvergence,
                                                         BiasStart::kZero};

struct OutageDemoSettings {
  /// Outage length [s] after the GNSS-aided part (simulation.duration_s); 0: no outage (the demo then only
  /// initializes and navigates the aided part).
  double outage_s = 3600.0;
  /// Outage times [s] at which the drift is read (those beyond outage_s are left out).
  std::vector<double> checkpoints_s = {600.0, 1800.0, 3600.0};
  /// Run the initialization; false skips it (aided part shorter than init.window.min_length_s, or asked for).
  bool initialize = true;
  /// Threads for the navigation cases (they are independent); 0: std::thread::hardware_concurrency.
  unsigned threads = 0;
  /// Run every strategy beside the selected one (their estimates and residuals go into the report; only the
  /// selected one is used).
  bool compare_strategies = false;
  /// X/Y refiners run beside init.xy.method, and the objective landscape's points per axis (0: none); see
  /// init::InitRunOptions.
  std::vector<std::string> xy_compare;
  int xy_landscape_points = 0;
};

/// Progress: fraction done in [0, 1] and the stage being worked on.
using ProgressCallback = std::function<void(double fraction, const std::string& stage)>;

/// One solution of a case's track, at 1 Hz, for the report's plots.
struct TrackPoint {
  double t_s = 0.0;            ///< since the first IMU sample
  double lat_deg = 0.0, lon_deg = 0.0;
  double truth_lat_deg = 0.0, truth_lon_deg = 0.0;
  double error_h_m = 0.0;      ///< horizontal error against the truth
  double sigma_h_m = 0.0;      ///< reported 1-sigma horizontal (sqrt(sN^2 + sE^2))
};

/// One way of starting the outage, with or without the speed log.
struct OutageCase {
  BiasStart start = BiasStart::kInitialization;
  bool speed_log = false;
  bool initialized = false;                 ///< the filter aligned
  /// Horizontal position error at each checkpoint (OutageDemoSettings::checkpoints_s within the outage) [m].
  std::vector<double> drift_m;
  double max_drift_m = 0.0;                 ///< over the whole outage
  double final_drift_m = 0.0;               ///< at the end of the outage
  /// The reported 1-sigma horizontal position (sqrt(sN^2 + sE^2)) at the end of the outage [m].
  double final_sigma_h_m = 0.0;
  /// The filter's biases when GNSS was lost, and their error against the truth (realised mean) [SI].
  init::Vector6d bias_at_outage = init::Vector6d::Zero();
  init::Vector6d bias_error_at_outage = init::Vector6d::Zero();
  filters::FilterMode mode_in_outage = filters::FilterMode::kUninitialized;  ///< at the end of the outage
  filters::FilterMode final_mode = filters::FilterMode::kUninitialized;      ///< of the last solution
  double aligned_after_s = 0.0;            ///< alignment time after the first IMU sample [s]
  filters::TruthErrorStats aided;          ///< accuracy over the aided part
  std::vector<TrackPoint> track;           ///< 1 Hz
  bool inside_1nm() const { return final_drift_m <= kNauticalMileM; }
};

struct OutageDemoResult {
  std::uint64_t seed = 0;
  double aided_s = 0.0;
  double outage_s = 0.0;
  std::vector<double> checkpoints_s;        ///< those inside the outage
  std::size_t imu_samples = 0, gnss_fixes = 0, headings = 0, speed_log_samples = 0;
  init::TruthBiases truth;
  std::optional<init::InitResult> init;     ///< when settings.initialize
  /// kBiasStarts x {gyrocompass only, + speed log}, in that order; without an outage only initialization
  /// (seeded from the start, when it ran) and ekf_convergence, gyrocompass only.
  std::vector<OutageCase> cases;
  double simulate_wall_s = 0.0, init_wall_s = 0.0, navigate_wall_s = 0.0;
  std::shared_ptr<const SimulatedVoyage> voyage;  ///< the simulated voyage (GNSS fixes of the outage removed)
  const OutageCase* find(BiasStart s, bool speed_log) const;
};

/// Simulates the voyage (simulation.duration_s of GNSS, then settings.outage_s without it; the speed log is
/// simulated for the second case), runs the initialization on the aided part (init.window.length_s is clipped
/// to it) and the navigation cases. `on_solution` receives every solution of the first case (initialization,
/// gyrocompass only) as it is computed, e.g. for DDS; it runs on the calling thread. Throws
/// std::invalid_argument for an unusable configuration (an aided part shorter than init.window.min_length_s
/// with initialize set, the message naming the key).
OutageDemoResult run_outage_demo(const io::Config& cfg, const OutageDemoSettings& settings,
                                 const ProgressCallback& progress = {},
                                 const std::function<void(const filters::NavSolution&)>& on_solution = {});

}  // namespace shipnav::app

#pragma once
/// @file
/// @brief shipnav::Engine: the embeddable navigation engine and the composition root of the library (the one
/// place that knows the filter, the initialization and its strategies). Samples are pushed in; the EKF
/// navigates from the first IMU sample on (alignment, then INS/GNSS/gyrocompass); in parallel the engine
/// collects the initialization window (init.window.*: [first IMU sample + start_s, + length_s], both ends
/// included) and, when a later sample shows it complete, runs the bias initialization
/// (init.strategy, init.xy.method, plugins of init.plugin_paths) and re-seeds the running filter with the
/// biases it observed (filters::Navigator::reseed_biases; accel x / y that the X/Y guard left at the prior keep
/// the filter's own estimate).
///
/// Threads: push() and finish() are called from one thread (the IMU thread); every callback runs on that thread,
/// inside push() / finish(). With InitExecution::kBackground (the default) the initialization runs on a worker
/// thread of its own: the IMU path never waits for it; the re-seed and on_init_report happen in the first push()
/// after the worker finished. kInline runs it inside the push() that completes the window (blocking that
/// push for the initialization's duration; deterministic, for replay and tests). latest_solution() and
/// init_status() may be called from any thread.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "filters/health.hpp"
#include "filters/nav_solution.hpp"
#include "init/init_report.hpp"
#include "init/registry.hpp"
#include "io/config.hpp"
#include "nav/samples.hpp"

namespace shipnav {

enum class InitExecution : std::uint8_t {
  kOff,         ///< no initialization: the filter keeps the biases it converges to (as `shipnav run`)
  kInline,      ///< in the push() that completes the window
  kBackground,  ///< on a worker thread (default)
};

enum class InitPhase : std::uint8_t {
  kOff,         ///< InitExecution::kOff
  kCollecting,  ///< filling the window
  kRunning,     ///< the initialization is computing
  kApplied,     ///< done; the filter was re-seeded
  kFailed,      ///< the initialization threw (InitStatus::error); the filter goes on with its own biases
};
const char* to_string(InitPhase p);

struct InitStatus {
  InitPhase phase = InitPhase::kOff;
  std::string strategy;     ///< init.strategy
  std::string xy_method;    ///< init.xy.method ("" when none)
  std::string error;        ///< kFailed: what went wrong
  TimeNs window_start_ns = 0, window_end_ns = 0;  ///< once collecting
  TimeNs applied_at_ns = 0;  ///< kApplied: the sample time at which the filter was re-seeded
  double seconds = 0.0;      ///< wall time of the initialization
};

struct EngineCallbacks {
  /// Every solution, at filter.output_interval_s.
  std::function<void(const filters::NavSolution&)> on_state;
  /// The health when it changes (mode or alert bits), and with the first solution.
  std::function<void(const filters::HealthReport&)> on_health;
  /// The initialization's report, once, when the filter has been re-seeded from it.
  std::function<void(const init::InitReport&)> on_init_report;
};

struct EngineOptions {
  InitExecution init = InitExecution::kBackground;
  /// Called with the registry after the built-in strategies and refiners and the configured plugins are in:
  /// an embedder's own strategies, selectable by name in init.strategy like any other.
  std::function<void(init::StrategyRegistry&)> register_strategies;
};

class Engine {
 public:
  /// Throws io::ConfigError / std::invalid_argument for an unusable configuration (bad filter or init
  /// settings, an unknown strategy or refiner: the message lists the registered names, a plugin that does not
  /// load), before any sample is taken.
  explicit Engine(const io::Config& config, EngineCallbacks callbacks = {}, EngineOptions options = {});
  /// Loads and validates a YAML config file (io::load_config_file), then as above.
  static std::unique_ptr<Engine> from_file(const std::string& config_path, EngineCallbacks callbacks = {},
                                           EngineOptions options = {});
  ~Engine();  ///< waits for a running initialization to end
  Engine(const Engine&) = delete;
  Engine& operator=(const Engine&) = delete;

  void push(const ImuSample& s);
  void push(const GnssFix& f);
  void push(const HeadingSample& h);
  void push(const SpeedLogSample& s);
  /// End of data: waits for a running initialization and applies it, then flushes the filter (a due
  /// solution is emitted). Further pushes are ignored.
  void finish();

  bool initialized() const;                          ///< the filter has aligned
  std::optional<filters::NavSolution> latest_solution() const;
  InitStatus init_status() const;
  const io::Config& config() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace shipnav

#pragma once
/// @file
/// @brief `shipnav run`: recorded files (and a live UDP port) -> time-ordered merge -> alignment + EKF
/// (filters::Navigator) -> navigation CSV, NMEA output (log file, UDP), KML / GPX tracks, and a summary with
/// the accuracy against a truth trajectory when one is given. Streams: memory does not grow with the voyage
/// (the inputs are read on demand, solutions are written as they come).
#include <atomic>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "filters/navigator.hpp"
#include "filters/nav_solution.hpp"
#include "filters/truth_compare.hpp"
#include "io/config.hpp"

namespace shipnav::app {

struct RunOptions {
  io::Config config;
  /// Pace the replay at real time (times `speed`); needed for UDP input, where samples arrive live.
  bool realtime = false;
  double speed = 1.0;
  /// Set asynchronously (SIGINT / SIGTERM): the run stops at the next sample, flushes and returns.
  const std::atomic<bool>* stop = nullptr;
  /// Biases (and covariance) from the initialization, applied right after alignment.
  std::optional<filters::BiasSeed> bias_seed;
  /// Called with each emitted solution (after the outputs got it), e.g. for a DDS sink or a test.
  std::function<void(const filters::NavSolution&)> on_solution;
  /// Write output files (CSV, NMEA log, tracks, summary); false keeps the run in memory (tests, Monte Carlo).
  bool write_outputs = true;
};

/// Accepted / rejected counts of one input.
struct InputStats {
  std::string name;
  std::uint64_t accepted = 0;
  std::uint64_t rejected = 0;
  std::string detail;  ///< the reader's one-line summary (reasons)
};

struct RunSummary {
  bool initialized = false;
  TimeNs first_sample_ns = 0;
  TimeNs last_sample_ns = 0;
  TimeNs init_time_ns = 0;
  std::string alignment_status;
  std::uint64_t imu_samples = 0;
  std::uint64_t gnss_fixes = 0;
  std::uint64_t headings = 0;
  std::uint64_t speed_log_samples = 0;
  std::uint64_t unused_samples = 0;  ///< rate-of-turn and attitude sentences (not fused by the filter)
  std::uint64_t udp_datagrams = 0;
  std::uint64_t solutions = 0;
  filters::NavSolution final_solution;
  std::optional<filters::TruthErrorStats> truth;  ///< when a truth file was given
  std::vector<InputStats> inputs;
  std::vector<std::string> outputs;   ///< files written
  std::vector<std::string> problems;  ///< output errors (disk full, ...) reported, the run went on
  std::string dds;                    ///< what the DDS sink published and dropped (dds.enabled), else ""
  double wall_s = 0.0;
  bool interrupted = false;
  double data_span_s() const { return 1e-9 * static_cast<double>(last_sample_ns - first_sample_ns); }
};

/// Runs. Throws io::ConfigError / std::invalid_argument for an unusable input configuration (no IMU, a file
/// lacking a column, UDP without realtime), IoError when an input cannot be opened or the output directory
/// cannot be created.
RunSummary run_navigation(const RunOptions& options);

/// Human-readable summary (inputs, mode, health counters, accuracy table with a truth file).
void print_run_summary(std::ostream& out, const RunSummary& s);

/// The EKF configuration a run uses (the filter section, with the alignment and output period).
filters::NavigatorOptions navigator_options(const io::Config& cfg);

}  // namespace shipnav::app

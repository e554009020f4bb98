#pragma once
/// @file
/// @brief Run the filter over in-memory sensor streams merged in time order. This is the entry point for
/// `shipnav run` / `shipnav demo` (after the files are read) and for the initialization framework, whose X/Y
/// refinement re-runs the filter over a window many times, possibly in parallel threads: run_replay has no
/// shared mutable state and is deterministic (same inputs -> bit-identical outputs).
///
/// Merge rule: the smallest timestamp first; at equal timestamps IMU, then GNSS, heading, speed log (so a
/// measurement stamped at an IMU instant is fused at that instant). Each stream is expected in time order;
/// an out-of-order sample is delivered where it stands and rejected (and counted) by the filter.
#include <array>
#include <cstddef>
#include <functional>
#include <limits>
#include <optional>
#include <vector>

#include "filters/alignment.hpp"
#include "filters/ekf_config.hpp"
#include "filters/error_state_ekf.hpp"
#include "filters/navigator.hpp"
#include "filters/nav_solution.hpp"
#include "nav/samples.hpp"

namespace shipnav::filters {

/// A read-only view of contiguous samples (C++17 stand-in for std::span).
template <class T>
struct Span {
  const T* data = nullptr;
  std::size_t size = 0;
  Span() = default;
  Span(const std::vector<T>& v) : data(v.data()), size(v.size()) {}  // NOLINT: implicit on purpose
  Span(const T* d, std::size_t n) : data(d), size(n) {}
  const T& operator[](std::size_t i) const { return data[i]; }
};

struct ReplayInputs {
  Span<ImuSample> imu;
  Span<GnssFix> gnss;
  Span<HeadingSample> heading;
  Span<SpeedLogSample> speed_log;
};

/// Navigator options (output period, initial state or alignment, bias seed) plus the replay window.
/// A bias re-seed applied before the first sample stamped at or after t_ns (Navigator::reseed_biases).
struct ScheduledReseed {
  TimeNs t_ns = 0;
  BiasSeed seed;
  std::array<bool, 6> axes{true, true, true, true, true, true};
};

struct ReplayOptions : NavigatorOptions {
  bool collect_solutions = true;  ///< also store the emitted solutions in ReplayResult::solutions
  TimeNs start_ns = std::numeric_limits<TimeNs>::min();  ///< samples before this are skipped
  TimeNs end_ns = std::numeric_limits<TimeNs>::max();    ///< samples after this are skipped
  std::optional<ScheduledReseed> reseed;
};

struct ReplayResult {
  bool initialized = false;
  TimeNs init_time_ns = 0;
  NavState initial_state;                 ///< what the filter started from
  std::size_t imu_used_for_alignment = 0; ///< IMU samples consumed before initialisation
  std::vector<NavSolution> solutions;     ///< emitted solutions (collect_solutions)
  NavSolution final_solution;             ///< after the last sample and flush()
  HealthReport health;                    ///< = final_solution.health
};


/// Runs alignment (unless options.initial_state) and the filter over the merged streams. Throws
/// std::invalid_argument for an invalid EkfConfig or AlignmentConfig. If the data never allow an alignment,
/// the result has initialized == false.
ReplayResult run_replay(const EkfConfig& cfg, const ReplayInputs& in, const ReplayOptions& options = {},
                        const SolutionCallback& on_solution = {}, const FilterObserver& observer = {});

}  // namespace shipnav::filters

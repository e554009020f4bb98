#pragma once
/// @file
/// @brief Push-based navigation: alignment from the data (or a given initial state), then the EKF, with
/// solutions emitted at a fixed output period. This is what a live engine (UDP / API push) and a streaming
/// file replay use; filters::run_replay is a time-ordered merge of in-memory streams on top of it.
///
/// Output rule: a solution is due at the first IMU sample at or after each multiple of output_interval_s from
/// the initialisation time; it is emitted when the next sample with a later timestamp arrives (or at finish()),
/// so it includes the measurements stamped at that same instant. Samples must be pushed in time order
/// (per source; across sources as merged by time). Deterministic; no shared state between instances.
///
/// Without IMU: when an aiding sample (GNSS, heading, speed log, height) is stamped more than
/// health.imu_missing_publish_s after the filter time (no IMU sample accepted: the IMU is silent, or its
/// stamps are behind, e.g. after a backward IMU-to-UTC clock step whose samples the filter rejects as going
/// back), the output instants up to that stamp are published anyway, as NavFilter::coasted_solution (flagged
/// imu_missing, invalid). The filter is not changed by it; the output instants stay increasing.
#include <array>
#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "filters/alignment.hpp"
#include "filters/ekf_config.hpp"
#include "filters/error_state_ekf.hpp"
#include "filters/nav_solution.hpp"
#include "nav/samples.hpp"

namespace shipnav::filters {

/// Biases and their covariance from an initializer (order gyro x y z, accel x y z).
struct BiasSeed {
  Eigen::Vector3d gyro_bias_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_bias_mps2 = Eigen::Vector3d::Zero();
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Identity() * 1e-8;
};

struct NavigatorOptions {
  /// Output period [s]; 0 emits after every IMU sample.
  double output_interval_s = 0.1;
  /// Start from this state (at its t_ns) instead of aligning from the data; with initial_sigmas or
  /// EkfConfig::initial.
  std::optional<NavState> initial_state;
  std::optional<InitialSigmas> initial_sigmas;
  AlignmentConfig alignment;          ///< used when initial_state is empty
  std::optional<BiasSeed> bias_seed;  ///< applied right after initialisation
};

using SolutionCallback = std::function<void(const NavSolution&)>;
/// Called at each output instant with the filter itself (full covariance, nominal state), e.g. for NEES.
using FilterObserver = std::function<void(const NavFilter&)>;

class Navigator {
 public:
  /// Throws std::invalid_argument for an invalid EkfConfig or AlignmentConfig (message names the field).
  Navigator(const EkfConfig& cfg, const NavigatorOptions& opt, SolutionCallback on_solution = {},
            FilterObserver observer = {});

  void push(const ImuSample& s);
  void push(const GnssFix& f);
  void push(const HeadingSample& h);
  void push(const SpeedLogSample& s);
  void push(const HeightSample& s);
  /// Re-seeds the biases of a running filter, e.g. when an initialization that ran on the incoming data
  /// completes: the axes set in `axes` (order gyro x y z, accel x y z) take the seed's bias and (co)variance,
  /// the others keep the filter's own estimate and (co)variance; the covariance between the two groups and
  /// between the bias block and the other states is cleared (as NavFilter::seed_biases does: the seed is
  /// independent information). Before initialisation the seed is stored and applied at initialisation instead
  /// (all axes). Throws std::invalid_argument for a non-finite seed or a covariance that is not positive
  /// semi-definite on the seeded axes.
  void reseed_biases(const BiasSeed& seed, const std::array<bool, 6>& axes = {true, true, true, true, true, true});
  /// End of data: fuses what is still queued (within sanity.late_tolerance_s) and emits a due solution.
  void finish();

  bool initialized() const { return initialized_; }
  TimeNs init_time_ns() const { return init_time_ns_; }
  const NavState& initial_state() const { return initial_state_; }
  std::size_t imu_used_for_alignment() const { return imu_used_for_alignment_; }
  /// "ready" once initialised, else what the alignment waits for.
  std::string alignment_status() const;
  const NavFilter& filter() const { return *filter_; }
  NavFilter& filter() { return *filter_; }
  NavSolution solution() const { return filter_->solution(); }

 private:
  void initialize(const NavState& x0, const InitialSigmas& sig);
  void emit_if_due_before(TimeNs t);
  /// The "without IMU" rule above, for an aiding sample stamped t.
  void publish_coasted_up_to(TimeNs t);
  /// Advances next_output_ns_ past t (the first output instant after it).
  void advance_output_past(TimeNs t);

  EkfConfig cfg_;
  NavigatorOptions opt_;
  SolutionCallback on_solution_;
  FilterObserver observer_;
  std::unique_ptr<NavFilter> filter_;
  std::optional<MovingAligner> aligner_;
  bool initialized_ = false;
  TimeNs init_time_ns_ = 0;
  NavState initial_state_;
  std::size_t imu_used_for_alignment_ = 0;
  TimeNs interval_ns_ = 0;
  TimeNs next_output_ns_ = 0;
  bool emit_due_ = false;
};

}  // namespace shipnav::filters

#pragma once
/// @file
/// @brief Health of the navigation filter: the navigation mode, the per-aid status (PX4's
/// `estimator_aid_source` idea: fused / rejected counts, last test ratio, last innovation), the IMU input
/// counters and the alert flags that are published with every solution.
#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <string>

#include "nav/time.hpp"

namespace shipnav::filters {

/// Navigation mode, from which aids were fused recently (HealthConfig timeouts).
enum class FilterMode : std::uint8_t {
  kUninitialized,    ///< no initial state yet
  kGnssAided,        ///< a GNSS position was fused within gnss_aided_timeout_s
  kHeadingCoasting,  ///< no GNSS, but heading fused within heading_aided_timeout_s (speed log may help too)
  kFreeInertial,     ///< neither GNSS nor heading: pure inertial (plus any speed log / hull pseudo-measurements)
};
const char* to_string(FilterMode m);

/// Alert bits. "Event" alerts stay raised for kAlertEventHoldS after the event.
namespace alert {
inline constexpr std::uint32_t kGnssMissing = 1u << 0;         ///< no valid fix for gnss_missing_alert_s
inline constexpr std::uint32_t kHeadingMissing = 1u << 1;      ///< no valid heading for heading_missing_alert_s
inline constexpr std::uint32_t kSpeedLogMissing = 1u << 2;     ///< speed log seen before, silent since
inline constexpr std::uint32_t kGnssRejected = 1u << 3;        ///< the last GNSS position was rejected by the gate
inline constexpr std::uint32_t kGnssInconsistent = 1u << 4;    ///< N consecutive rejections over T seconds
inline constexpr std::uint32_t kGnssReset = 1u << 5;           ///< event: position reset to GNSS
inline constexpr std::uint32_t kGnssSpoofSuspected = 1u << 6;  ///< inconsistent and drifting: not followed
inline constexpr std::uint32_t kHeadingRejected = 1u << 7;     ///< the last heading was rejected by the gate
inline constexpr std::uint32_t kHeadingStale = 1u << 8;        ///< gyrocompass output frozen
inline constexpr std::uint32_t kImuRejected = 1u << 9;         ///< event: an IMU sample was rejected
inline constexpr std::uint32_t kImuGap = 1u << 10;             ///< event: IMU interval > imu_gap_warn_s
inline constexpr std::uint32_t kImuFailure = 1u << 11;         ///< event: IMU interval > imu_gap_fail_s
inline constexpr std::uint32_t kCovarianceRepaired = 1u << 12; ///< event: P lost positive definiteness
inline constexpr std::uint32_t kMeasurementRejected = 1u << 13;///< event: a measurement failed input sanity
inline constexpr std::uint32_t kImuSaturated = 1u << 14;       ///< event: an IMU sample at full scale (clipped), not used
inline constexpr std::uint32_t kImuMissing = 1u << 15;         ///< solution extrapolated without IMU (Navigator)
}  // namespace alert

/// Comma-separated names of the set alert bits ("" when none), e.g. "gnss_missing,heading_rejected".
std::string alerts_to_string(std::uint32_t mask);

inline constexpr TimeNs kNever = std::numeric_limits<TimeNs>::min();

/// How long an event alert (reset, IMU gap, repair, ...) stays raised after the event [s].
inline constexpr double kAlertEventHoldS = 10.0;

/// Status of one aiding source.
struct AidStatus {
  std::uint64_t received = 0;          ///< samples pushed
  std::uint64_t fused = 0;             ///< accepted by the gate and applied
  std::uint64_t rejected_gate = 0;     ///< chi-square gate failures
  std::uint64_t rejected_invalid = 0;  ///< failed input sanity (NaN/Inf, out of range, invalid flag / quality)
  std::uint64_t rejected_time = 0;     ///< timestamp repeated, going back, or too late to fuse
  std::uint64_t rejected_other = 0;    ///< not usable: disabled in config, before init, stale, numerical failure
  int consecutive_rejections = 0;      ///< gate rejections since the last fused sample
  int last_dof = 0;                    ///< dimension of the last gated innovation
  double last_test_ratio = std::numeric_limits<double>::quiet_NaN();  ///< NIS / threshold of the last gate
  double last_nis = std::numeric_limits<double>::quiet_NaN();
  Eigen::Vector3d last_innovation = Eigen::Vector3d::Zero();        ///< first last_dof entries used
  Eigen::Vector3d last_innovation_sigma = Eigen::Vector3d::Zero();  ///< sqrt(diag(S))
  TimeNs last_received_ns = kNever;    ///< last sample that passed input sanity
  TimeNs last_fused_ns = kNever;
  TimeNs last_rejected_ns = kNever;

  std::uint64_t rejected_total() const { return rejected_gate + rejected_invalid + rejected_time + rejected_other; }
};

/// IMU input counters.
struct ImuStatus {
  std::uint64_t received = 0;
  std::uint64_t accepted = 0;
  std::uint64_t rejected_nonfinite = 0;  ///< NaN / Inf component
  std::uint64_t rejected_range = 0;      ///< |omega| or |f| beyond the configured limits, bad dt_ns
  std::uint64_t rejected_time = 0;       ///< timestamp repeated or going back
  std::uint64_t rejected_before_init = 0;
  std::uint64_t rejected_saturated = 0;  ///< a component at full scale (clipped); not in the DDS message yet
  std::uint64_t gaps = 0;                ///< intervals > imu_gap_warn_s
  std::uint64_t failures = 0;            ///< intervals > imu_gap_fail_s (integration restarted)
  TimeNs last_ns = kNever;
  std::uint64_t rejected_total() const {
    return rejected_nonfinite + rejected_range + rejected_time + rejected_before_init + rejected_saturated;
  }
};

/// Filter-internal counters.
struct FilterCounters {
  std::uint64_t covariance_propagations = 0;
  std::uint64_t updates = 0;                ///< applied measurement updates
  std::uint64_t covariance_repairs = 0;     ///< P restored or eigenvalue-clamped after losing definiteness
  std::uint64_t numerical_rejections = 0;   ///< S not positive definite: measurement skipped
  std::uint64_t gnss_resets = 0;
  std::uint64_t spoof_detections = 0;       ///< inconsistency streaks classified as drifting (not followed)
  std::uint64_t pending_overflow = 0;       ///< measurements dropped (counted) because the queue was full
};

/// Everything health-related, as published.
struct HealthReport {
  FilterMode mode = FilterMode::kUninitialized;
  std::uint32_t alerts = 0;
  AidStatus gnss_position;
  AidStatus gnss_velocity;
  AidStatus heading;
  AidStatus speed_log;
  AidStatus hull;    ///< zero lateral / vertical velocity pseudo-measurements
  AidStatus height;  ///< external height aiding (fuse_height)
  ImuStatus imu;
  FilterCounters counters;
};

}  // namespace shipnav::filters

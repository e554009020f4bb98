#include "filters/health.hpp"

namespace shipnav::filters {

const char* to_string(FilterMode m) {
  switch (m) {
    case FilterMode::kUninitialized: return "uninitialized";
    case FilterMode::kGnssAided: return "gnss_aided";
    case FilterMode::kHeadingCoasting: return "heading_coasting";
    case FilterMode::kFreeInertial: return "free_inertial";
  }
  return "unknown";
}

std::string alerts_to_string(std::uint32_t mask) {
  static constexpr struct {
    std::uint32_t bit;
    const char* name;
  } kNames[] = {
      {alert::kGnssMissing, "gnss_missing"},
      {alert::kHeadingMissing, "heading_missing"},
      {alert::kSpeedLogMissing, "speed_log_missing"},
      {alert::kGnssRejected, "gnss_rejected"},
      {alert::kGnssInconsistent, "gnss_inconsistent"},
      {alert::kGnssReset, "gnss_reset"},
      {alert::kGnssSpoofSuspected, "gnss_spoof_suspected"},
      {alert::kHeadingRejected, "heading_rejected"},
      {alert::kHeadingStale, "heading_stale"},
      {alert::kImuRejected, "imu_rejected"},
      {alert::kImuGap, "imu_gap"},
      {alert::kImuFailure, "imu_failure"},
      {alert::kCovarianceRepaired, "covariance_repaired"},
      {alert::kMeasurementRejected, "measurement_rejected"},
      {alert::kImuSaturated, "imu_saturated"},
      {alert::kImuMissing, "imu_missing"},
  };
  std::string s;
  for (const auto& n : kNames) {
    if (mask & n.bit) {
      if (!s.empty()) s += ',';
      s += n.name;
    }
  }
  return s;
}

}  // namespace shipnav::filters

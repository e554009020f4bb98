#include "filters/imu_saturation.hpp"

namespace shipnav::filters {

bool imu_saturated(const ImuSample& s, const InputSanityConfig& sanity) {
  const double scale = s.kind == ImuKind::kIncrement && s.dt_ns > 0 ? 1.0 / to_seconds(s.dt_ns) : 1.0;
  const double fa = sanity.accel_full_scale_mps2;
  const double fg = sanity.gyro_full_scale_radps;
  if (fa > 0.0 && s.accel.cwiseAbs().maxCoeff() * scale >= kSaturationFraction * fa) return true;
  if (fg > 0.0 && s.gyro.cwiseAbs().maxCoeff() * scale >= kSaturationFraction * fg) return true;
  return false;
}

}  // namespace shipnav::filters

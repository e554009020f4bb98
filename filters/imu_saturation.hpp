#pragma once
/// @file
/// @brief Saturation (clipping) detection of IMU samples: a component at the sensor's full scale.
///
/// A clipped accelerometer or gyro reads its full-scale value while the true input is larger: the reading is
/// plausible in magnitude (16 g is below any absurdity limit) but wrong by an unknown amount, so integrating it
/// leaves a velocity / attitude error the covariance does not contain (0.1 s at 16 g: 15 m/s). The sample is
/// therefore not used at all; the filter bridges the interval to the next good sample as it does for any
/// rejected sample (filters/error_state_ekf_impl.hpp, push(ImuSample)).
#include "filters/ekf_config.hpp"
#include "nav/samples.hpp"

namespace shipnav::filters {

/// A component at or beyond this fraction of the full scale is taken as clipped.
/// NOTE(ekf): 0.995 rather than 1: the full scale of a digital IMU is 2^(n-1) - 1 LSB (a 16-bit +-16 g part
/// clips at 15.9995 g) and the output may carry a calibrated scale factor of a few 1e-3.
inline constexpr double kSaturationFraction = 0.995;

/// True when any accelerometer component is at kSaturationFraction of sanity.accel_full_scale_mps2 or any gyro
/// component at that fraction of sanity.gyro_full_scale_radps (a full scale of 0 disables that sensor's check).
/// Increment samples are compared as mean rates over their dt_ns (the caller has checked dt_ns > 0).
bool imu_saturated(const ImuSample& s, const InputSanityConfig& sanity);

}  // namespace shipnav::filters

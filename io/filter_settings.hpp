#pragma once
/// @file
/// @brief The YAML `filter` section as typed settings: the EKF's own choices (filters::EkfConfig), the
/// alignment, the output period and the bias model. What describes a sensor is NOT repeated here: the IMU
/// noise, the antenna lever arm, the gyrocompass sigma / resolution / latency and the speed log's sigma and
/// presence come from the sensor sections (imu, gnss, gyrocompass, speed_log), so a config describes each
/// sensor once. assemble_filter() derives those fields after load.
#include "filters/alignment.hpp"
#include "filters/ekf_config.hpp"

namespace shipnav::io {

struct Config;

struct FilterSettings {
  /// The filter options. After load, the sensor-derived members (imu noise, gnss.lever_arm_b_m,
  /// heading.sigma_rad / latency_s, speed_log.enabled / sigma_mps) hold what assemble_filter() derived.
  filters::EkfConfig ekf;
  filters::AlignmentConfig alignment;
  /// Navigation output period (solutions, CSV, sinks) [s].
  double output_interval_s = 0.1;
};

/// Fills the sensor-derived members of cfg.filter.ekf from the sensor sections (Groves 2nd ed. 14.2.7 for the
/// process-noise reading):
///   gyro_arw / accel_vrw          = imu.noise densities
///   bias (random-walk model)      q = sqrt(2 / tau) * bias_instability  (+) imu bias random walk
///                                 (in quadrature; the RW that matches the Gauss-Markov short-term growth)
///   bias (Gauss-Markov model)     sigma = bias_instability, tau = imu.noise.bias_correlation_time_s
///   heading sigma                 sqrt(sigma^2 + q^2 / 12) with the gyrocompass resolution q (uniform
///                                 quantisation noise)
///   heading latency, speed log    from gyrocompass.latency_ms, speed_log.enabled / sigma_mps
///   GNSS lever arm                gnss.lever_arm_m
void assemble_filter(Config& cfg);

}  // namespace shipnav::io

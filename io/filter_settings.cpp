#include "io/filter_settings.hpp"

#include <cmath>

#include "io/config.hpp"

namespace shipnav::io {

void assemble_filter(Config& cfg) {
  filters::EkfConfig& ekf = cfg.filter.ekf;
  const ImuErrorModel& e = cfg.imu.errors;
  filters::ImuNoiseConfig& n = ekf.imu;
  n.gyro_arw_rad_rts = e.gyro_arw_radps_rthz;
  n.accel_vrw_mps_rts = e.accel_vrw_mps2_rthz;
  n.gyro_bias_sigma_radps = e.gyro_bias_instability_radps;
  n.accel_bias_sigma_mps2 = e.accel_bias_instability_mps2;
  n.gyro_bias_tau_s = e.bias_correlation_time_s;
  n.accel_bias_tau_s = e.bias_correlation_time_s;
  // Random-walk density with the Gauss-Markov short-term growth, q = 2 sigma^2 / tau (Groves 2nd ed. 14.83
  // with the exponential correlation), plus the sensor's own bias random walk, in quadrature.
  const double k = std::sqrt(2.0 / e.bias_correlation_time_s);
  n.gyro_bias_rw_radps_rts =
      ((k * e.gyro_bias_instability_radps).array().square() + e.gyro_bias_rw_radps_rts.array().square()).sqrt().matrix();
  n.accel_bias_rw_mps2_rts =
      ((k * e.accel_bias_instability_mps2).array().square() + e.accel_bias_rw_mps2_rts.array().square()).sqrt().matrix();

  ekf.gnss.lever_arm_b_m = cfg.gnss.lever_arm_b_m;
  // A uniform quantiser of step q adds white noise of variance q^2 / 12 (Widrow).
  const double q = cfg.gyrocompass.quantization_rad;
  ekf.heading.sigma_rad = std::sqrt(cfg.gyrocompass.sigma_rad * cfg.gyrocompass.sigma_rad + q * q / 12.0);
  ekf.heading.latency_s = cfg.gyrocompass.latency_s;
  ekf.speed_log.enabled = cfg.speed_log.enabled;
  ekf.speed_log.sigma_mps = cfg.speed_log.sigma_mps;
}

}  // namespace shipnav::io

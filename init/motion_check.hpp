#pragma once
/// @file
/// @brief "Did the ship move enough?" (P3: the TG method is for a constantly moving vessel) and, per axis, how
/// much of the IMU signal the TG explains (motion) versus what is left in the difference (noise and TG error).
#include <array>
#include <string>
#include <vector>

#include "init/bias_initializer.hpp"
#include "init/init_config.hpp"
#include "nav/tg_sampled.hpp"

namespace shipnav::init {

/// One axis: motion = the TG output's variation, noise = the difference's variation (both about their means).
struct AxisMotion {
  double motion_rms = 0.0;       ///< std of y (TG) [SI]
  double noise_rms = 0.0;        ///< std of d = x - y [SI]
  double motion_fraction = 0.0;  ///< var(y) / (var(y) + var(d)) [-]
};

struct MotionReport {
  double duration_s = 0.0;          ///< span of the TG grid [s]
  double mean_speed_mps = 0.0;      ///< mean horizontal speed over ground [m/s]
  double track_length_m = 0.0;      ///< horizontal distance travelled [m]
  double heading_change_rad = 0.0;  ///< max - min of the unwrapped TG heading [rad]
  double rate_rms_radps = 0.0;      ///< RMS of |omega_nb_b| [rad/s]
  std::array<AxisMotion, kAxes> axes;
  bool passed = true;
  std::vector<std::string> failures;  ///< one per threshold not met, naming the key
};

/// Computes the report and applies the thresholds (policy not applied here: see enforce_motion()).
MotionReport assess_motion(const TgSampledResult& tg, const DifferenceSeries& d, const MotionThresholds& thresholds);

/// kError: throws std::invalid_argument listing the failures; kWarn: appends them to `warnings`; kOff: nothing.
void enforce_motion(const MotionReport& report, const MotionThresholds& thresholds, std::vector<std::string>& warnings);

}  // namespace shipnav::init

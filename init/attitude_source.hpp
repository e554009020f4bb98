#pragma once
/// @file
/// @brief Roll / pitch for the trajectory generator from the configured source (METHOD.md Q1): an EKF pass
/// over the window with the biases frozen at the prior (default; the paper's IGG attitude), an external
/// attitude stream (e.g. PASHR), or accelerometer levelling of the IMU itself.
///
/// NOTE: the frozen-bias EKF absorbs a horizontal accelerometer bias b as a tilt error of ~ b / g; the TG then
/// reproduces the bias through its gravity projection and the difference cannot show it (METHOD.md section
/// 3). Levelling has the same property by construction. Only an independent attitude (external MRU) could
/// make accel x / y observable, and then only if it is aligned to the IMU axes.
#include <string>
#include <vector>

#include "filters/ekf_config.hpp"
#include "filters/navigator.hpp"
#include "init/bias_initializer.hpp"
#include "init/init_config.hpp"

namespace shipnav::init {

struct AttitudeSeries {
  std::vector<RollPitchSample> samples;  ///< in time order, on the IMU time base
  AttitudeSource source = AttitudeSource::kEkfFrozenBias;
  std::size_t rejected = 0;              ///< invalid solutions / non-finite samples left out
  TimeNs ekf_init_time_ns = 0;           ///< kEkfFrozenBias: when the filter finished its alignment
  std::size_t ekf_gnss_rejected = 0;     ///< kEkfFrozenBias: GNSS updates the gate rejected
};

/// Builds the roll / pitch series over `window`. `navigator` gives the alignment / initial state of the EKF pass
/// (its bias_seed is replaced by `prior`). `gnss` / `heading` are the window's streams with the given time
/// offsets applied. Throws std::invalid_argument when the source yields fewer than 4 samples (e.g. no
/// external attitude in the window, or the EKF never aligned), naming the source.
AttitudeSeries attitude_for_tg(const InitConfig& config, const filters::EkfConfig& ekf,
                               const filters::NavigatorOptions& navigator, const InitWindow& window,
                               const filters::BiasSeed& prior);

}  // namespace shipnav::init

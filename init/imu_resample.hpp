#pragma once
/// @file
/// @brief The IMU on the TG's grid (the x_i of METHOD.md section 5), smoothed consistently with the TG.
///
/// NOTE: why the TG's own smoother (ImuResampling::kMatchTg, the default). The TG differentiates heading,
/// roll, pitch and position after a zero-phase low-pass H (|H|^2 overall, Butterworth order 4 at 1 Hz by
/// default). Ship motion (waves 0.07-0.2 Hz, manoeuvres) lies far below the transition band, so to first order
/// the TG output is the ideal IMU signal filtered by |H|^2. Filtering the IMU with the same |H|^2 (designed at
/// the IMU rate with the same -3 dB cutoff; identical in the pass band) makes d = x - y free of the motion at
/// every frequency, not only at DC, so the residual statistics measure sensor noise and TG modelling errors
/// rather than a filter mismatch. A grid-cell average (a one-period boxcar) keeps the 1-5 Hz band the TG
/// removed (noise variance in d, no bias); plain interpolation aliases the IMU noise into the grid band.
/// Gyro channels use tg.attitude_smoothing, accelerometer channels tg.position_smoothing (identical by
/// default). Every mode has unity DC gain, so none changes the mean of d, i.e. the bias estimates of mean /
/// least_squares / fft, beyond edge effects.
#include <array>
#include <cstddef>
#include <vector>

#include "filters/replay.hpp"
#include "init/bias_initializer.hpp"
#include "init/init_config.hpp"

namespace shipnav::init {

struct ImuOnGrid {
  std::array<std::vector<double>, kAxes> x;  ///< gyro x y z [rad/s], accel x y z [m/s^2], one per grid instant
  std::size_t rejected = 0;                  ///< non-finite samples or bad increment intervals left out
  double imu_rate_hz = 0.0;                  ///< median native rate
};

/// Rate samples of the IMU (kRate as is; kIncrement as increment / dt at the interval midpoint): t_ns and the
/// six channels. Throws std::invalid_argument when the times are not strictly increasing.
struct ImuRates {
  std::vector<TimeNs> t_ns;
  std::array<std::vector<double>, kAxes> v;
  std::size_t rejected = 0;
};
ImuRates imu_rates(filters::Span<ImuSample> imu);

/// Brings the IMU onto `grid_ns` (every grid instant must lie within the IMU samples' time span). Throws
/// std::invalid_argument for fewer than 8 usable samples, a gap above max_gap_s, a grid instant outside the
/// data, or an empty grid cell (kCellAverage).
ImuOnGrid resample_imu(filters::Span<ImuSample> imu, const std::vector<TimeNs>& grid_ns, ImuResampling mode,
                       const TgSampledOptions& tg, double max_gap_s = 1.0);

}  // namespace shipnav::init

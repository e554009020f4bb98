#pragma once
/// @file
/// @brief Lag between the IMU and a TG input stream by Pearson cross-correlation over lag (METHOD.md 4.4, Q5):
/// the IMU signal x and the TG signal y of the same quantity on the common grid; y is derived from the stream
/// whose lag is wanted. The peak over integer shifts is refined by a parabola through the three neighbouring
/// correlations (sub-sample resolution).
///
/// Sign: lag_s > 0 means the stream's time stamps are late by lag_s (its features appear in y lag_s after they
/// appear in x); the stream then needs the time offset -lag_s (t = stamp + offset, as TgSampledOptions).
///
/// Signals used by the difference pipeline:
///   heading    gyro z (IMU) vs the TG's omega_ib_b z (mostly the heading rate; roll / pitch come from the
///              IMU-timed attitude source, so only the heading timing moves it)
///   GNSS       the vertical component of C_nb f_b (IMU) vs the same from the TG: heave acceleration, which
///              the GNSS position / velocity alone carries (the lever-arm terms are horizontal to first order)
#include <string>
#include <vector>

namespace shipnav::init {

struct LagEstimate {
  std::string stream;              ///< "gnss", "heading"
  bool attempted = false;          ///< false: not estimated (mode given, or disabled)
  bool trusted = false;            ///< peak >= min_correlation and not at the search boundary
  bool at_boundary = false;        ///< the peak is at +-max_lag_s: the true lag may be larger
  double lag_s = 0.0;              ///< estimated lag [s] (sign: see the file comment)
  double peak_correlation = 0.0;   ///< Pearson coefficient at the peak [-]
  double zero_lag_correlation = 0.0;
  double applied_offset_s = 0.0;   ///< total offset finally applied to the stream (given + correction) [s]
};

/// Pearson correlation of x[k] and y[k + shift] over their overlap (0 when either is constant).
double shifted_pearson(const std::vector<double>& x, const std::vector<double>& y, long shift);

/// Estimates the lag of y relative to x (same grid, spacing 1 / rate_hz). Throws std::invalid_argument if the
/// sizes differ, rate or max lag is not positive, or the series are shorter than 4 max lags.
LagEstimate estimate_lag(const std::vector<double>& x, const std::vector<double>& y, double rate_hz, double max_lag_s,
                         double min_correlation, const std::string& stream);

}  // namespace shipnav::init

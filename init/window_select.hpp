#pragma once
/// @file
/// @brief Selection of the initialization window (METHOD.md Q16): [first IMU sample + start_s, + length_s),
/// inside the caller's bounds, clipped to the data when allowed, never shorter than the minimum.
#include <string>
#include <vector>

#include "init/bias_initializer.hpp"
#include "init/init_config.hpp"

namespace shipnav::init {

struct SelectedWindow {
  InitWindow window;            ///< views into the caller's data, restricted to [start_ns, end_ns)
  double requested_length_s = 0.0;
  double length_s = 0.0;        ///< end_ns - start_ns [s]
  bool clipped = false;         ///< shortened to the data
  std::vector<std::string> warnings;
};

/// The samples of `s` with t in [t0, t1) (streams in time order; binary search on t_ns).
template <class T>
filters::Span<T> slice(filters::Span<T> s, TimeNs t0, TimeNs t1);

/// Selects the window from `data` (all streams; data.start_ns / end_ns, when end_ns > start_ns, bound the usable
/// data further). Throws std::invalid_argument naming init.window.* when there is no IMU data, the start lies
/// past the data, or the window would be shorter than min_length_s (or needs clipping with clip_to_data off).
SelectedWindow select_window(const WindowOptions& options, const InitWindow& data);

}  // namespace shipnav::init

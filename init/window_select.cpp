#include "init/window_select.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace shipnav::init {

template <class T>
filters::Span<T> slice(filters::Span<T> s, TimeNs t0, TimeNs t1) {
  if (s.size == 0 || t1 <= t0) return {};
  const T* begin = s.data;
  const T* end = s.data + s.size;
  const T* lo = std::lower_bound(begin, end, t0, [](const T& x, TimeNs t) { return x.t_ns < t; });
  const T* hi = std::lower_bound(lo, end, t1, [](const T& x, TimeNs t) { return x.t_ns < t; });
  return filters::Span<T>(lo, static_cast<std::size_t>(hi - lo));
}

template filters::Span<ImuSample> slice(filters::Span<ImuSample>, TimeNs, TimeNs);
template filters::Span<GnssFix> slice(filters::Span<GnssFix>, TimeNs, TimeNs);
template filters::Span<HeadingSample> slice(filters::Span<HeadingSample>, TimeNs, TimeNs);
template filters::Span<SpeedLogSample> slice(filters::Span<SpeedLogSample>, TimeNs, TimeNs);
template filters::Span<RollPitchSample> slice(filters::Span<RollPitchSample>, TimeNs, TimeNs);

namespace {

std::string num(double v) {
  std::ostringstream o;
  o.precision(6);
  o << v;
  return o.str();
}

}  // namespace

SelectedWindow select_window(const WindowOptions& options, const InitWindow& data) {
  if (data.imu.size == 0) throw std::invalid_argument("init.window: no IMU data");
  TimeNs data_begin = data.imu[0].t_ns;
  TimeNs data_end = data.imu[data.imu.size - 1].t_ns + 1;  // exclusive
  if (data.end_ns > data.start_ns) {
    data_begin = std::max(data_begin, data.start_ns);
    data_end = std::min(data_end, data.end_ns);
  }
  SelectedWindow sel;
  sel.requested_length_s = options.length_s;
  const TimeNs start = data.imu[0].t_ns + from_seconds(options.start_s);
  const TimeNs t0 = std::max(start, data_begin);
  TimeNs t1 = start + from_seconds(options.length_s);
  const double available_s = to_seconds(data_end - t0);
  if (t0 >= data_end) {
    throw std::invalid_argument("init.window.start_s: the window starts " + num(options.start_s) +
                                " s after the first IMU sample, past the end of the data (" +
                                num(to_seconds(data_end - data.imu[0].t_ns)) + " s)");
  }
  if (t1 > data_end) {
    if (!options.clip_to_data) {
      throw std::invalid_argument("init.window.length_s: " + num(options.length_s) + " s requested but only " +
                                  num(available_s) + " s of data from the window start (init.window.clip_to_data "
                                  "is off)");
    }
    t1 = data_end;
    sel.clipped = true;
  }
  sel.length_s = to_seconds(t1 - t0);
  if (sel.length_s < options.min_length_s) {
    throw std::invalid_argument("init.window.length_s: only " + num(sel.length_s) + " s of data in the window, the " +
                                "minimum is " + num(options.min_length_s) +
                                " s (init.window.min_length_s; METHOD.md Q16: bias windows >= 400 s)");
  }
  if (sel.clipped) {
    sel.warnings.push_back("init window shortened to the data: " + num(sel.length_s) + " s instead of " +
                           num(options.length_s) + " s");
  }
  if (sel.length_s < 400.0) {
    sel.warnings.push_back("init window of " + num(sel.length_s) +
                           " s is shorter than the 400 s METHOD.md Q16 recommends for gyro / accel z biases");
  }
  InitWindow& w = sel.window;
  w.start_ns = t0;
  w.end_ns = t1;
  w.imu = slice(data.imu, t0, t1);
  w.gnss = slice(data.gnss, t0, t1);
  w.heading = slice(data.heading, t0, t1);
  w.speed_log = slice(data.speed_log, t0, t1);
  w.external_attitude = slice(data.external_attitude, t0, t1);
  return sel;
}

}  // namespace shipnav::init

#include "init/imu_resample.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "nav/signal.hpp"

namespace shipnav::init {

namespace {

[[noreturn]] void fail(const std::string& what) { throw std::invalid_argument("init: IMU resampling: " + what); }

std::string num(double v) {
  std::ostringstream o;
  o.precision(9);
  o << v;
  return o.str();
}

/// The channel smoothed like the TG smooths its inputs (see the NOTE in the header), on a uniform grid of
/// spacing h [s].
std::vector<double> smooth_like_tg(const std::vector<double>& x, double h, const TgSmoothingOptions& so) {
  switch (so.method) {
    case TgSmoothingMethod::kButterworth: {
      const double fs = 1.0 / h;
      if (!(so.cutoff_hz < 0.5 * fs)) fail("the TG cutoff " + num(so.cutoff_hz) + " Hz is above the IMU Nyquist rate");
      const dsp::SosFilter sos = dsp::butterworth_lowpass(so.butterworth_order, so.cutoff_hz, fs);
      if (x.size() <= static_cast<std::size_t>(dsp::default_padlen(sos))) fail("too few samples for the smoother");
      return dsp::sosfiltfilt(sos, x);
    }
    case TgSmoothingMethod::kSavitzkyGolay: {
      int w = static_cast<int>(std::max(5.0, 2.0 * std::floor(so.savgol_window_s / h / 2.0) + 1));
      if (static_cast<std::size_t>(w) > x.size()) fail("too few samples for the Savitzky-Golay window");
      const int p = std::min(so.savgol_polyorder, w - 1);
      return dsp::savgol_filter(x, w, p, 0, h);
    }
    case TgSmoothingMethod::kNone:
      return x;
  }
  return x;
}

}  // namespace

ImuRates imu_rates(filters::Span<ImuSample> imu) {
  ImuRates r;
  r.t_ns.reserve(imu.size);
  for (auto& c : r.v) c.reserve(imu.size);
  for (std::size_t i = 0; i < imu.size; ++i) {
    const ImuSample& s = imu[i];
    TimeNs t = s.t_ns;
    Eigen::Vector3d g = s.gyro;
    Eigen::Vector3d a = s.accel;
    if (s.kind == ImuKind::kIncrement) {
      if (s.dt_ns <= 0) {
        ++r.rejected;
        continue;
      }
      const double dt = to_seconds(s.dt_ns);
      g /= dt;
      a /= dt;
      t -= s.dt_ns / 2;  // the increment's mean rate belongs to the interval midpoint
    }
    if (!g.allFinite() || !a.allFinite()) {
      ++r.rejected;
      continue;
    }
    if (!r.t_ns.empty() && t <= r.t_ns.back()) {
      fail("IMU times not strictly increasing at t = " + num(to_seconds(s.t_ns)) + " s");
    }
    r.t_ns.push_back(t);
    for (int k = 0; k < 3; ++k) {
      r.v[static_cast<std::size_t>(k)].push_back(g[k]);
      r.v[static_cast<std::size_t>(k + 3)].push_back(a[k]);
    }
  }
  return r;
}

ImuOnGrid resample_imu(filters::Span<ImuSample> imu, const std::vector<TimeNs>& grid_ns, ImuResampling mode,
                       const TgSampledOptions& tg, double max_gap_s) {
  ImuRates r = imu_rates(imu);
  ImuOnGrid out;
  out.rejected = r.rejected;
  const std::size_t n = r.t_ns.size();
  if (n < 8) fail(std::to_string(n) + " usable IMU samples, at least 8 needed");
  std::vector<TimeNs> dts(n - 1);
  for (std::size_t i = 1; i < n; ++i) {
    dts[i - 1] = r.t_ns[i] - r.t_ns[i - 1];
    if (to_seconds(dts[i - 1]) > max_gap_s) {
      fail("gap of " + num(to_seconds(dts[i - 1])) + " s in the IMU stream at t = " + num(to_seconds(r.t_ns[i - 1])) +
           " s (maximum " + num(max_gap_s) + " s)");
    }
  }
  std::nth_element(dts.begin(), dts.begin() + static_cast<std::ptrdiff_t>(dts.size() / 2), dts.end());
  const double h = to_seconds(dts[dts.size() / 2]);
  out.imu_rate_hz = 1.0 / h;
  if (grid_ns.empty()) return out;
  if (grid_ns.front() < r.t_ns.front() || grid_ns.back() > r.t_ns.back()) {
    fail("the grid [" + num(to_seconds(grid_ns.front())) + ", " + num(to_seconds(grid_ns.back())) +
         "] s is not inside the IMU data [" + num(to_seconds(r.t_ns.front())) + ", " +
         num(to_seconds(r.t_ns.back())) + "] s");
  }
  const TimeNs t0 = r.t_ns.front();
  std::vector<double> tq(grid_ns.size());
  for (std::size_t k = 0; k < grid_ns.size(); ++k) tq[k] = to_seconds(grid_ns[k] - t0);

  if (mode == ImuResampling::kCellAverage) {
    const double period = grid_ns.size() > 1 ? to_seconds(grid_ns[1] - grid_ns[0]) : 1.0 / tg.output_rate_hz;
    const TimeNs half = from_seconds(0.5 * period);
    for (auto& c : out.x) c.resize(grid_ns.size());
    std::size_t lo = 0;
    for (std::size_t k = 0; k < grid_ns.size(); ++k) {
      while (lo < n && r.t_ns[lo] < grid_ns[k] - half) ++lo;
      std::size_t hi = lo;
      while (hi < n && r.t_ns[hi] < grid_ns[k] + half) ++hi;
      if (hi == lo) fail("no IMU sample in the grid cell at t = " + num(to_seconds(grid_ns[k])) + " s");
      for (std::size_t a = 0; a < kAxes; ++a) {
        double s = 0.0;
        for (std::size_t i = lo; i < hi; ++i) s += r.v[a][i];
        out.x[a][k] = s / static_cast<double>(hi - lo);
      }
    }
    return out;
  }

  // Uniform working grid at the median IMU rate (absorbs clock jitter and single dropped samples), then the
  // smoother, then linear interpolation at the grid instants.
  std::vector<double> ts(n);
  for (std::size_t i = 0; i < n; ++i) ts[i] = to_seconds(r.t_ns[i] - t0);
  const auto nu = static_cast<std::size_t>(std::floor(ts.back() / h)) + 1;
  std::vector<double> tu(nu);
  for (std::size_t k = 0; k < nu; ++k) tu[k] = std::min(static_cast<double>(k) * h, ts.back());
  for (std::size_t a = 0; a < kAxes; ++a) {
    std::vector<double> u = dsp::interp_linear(ts, r.v[a], tu);
    if (mode == ImuResampling::kMatchTg) {
      u = smooth_like_tg(u, h, a < 3 ? tg.attitude_smoothing : tg.position_smoothing);
    }
    std::vector<double> q = tq;
    for (double& t : q) t = std::min(t, tu.back());  // the last grid instant may fall inside the final step
    out.x[a] = dsp::interp_linear(tu, u, q);
  }
  return out;
}

}  // namespace shipnav::init

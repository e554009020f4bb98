#pragma once
// Shared helpers of the plugins tests: difference series built from given per-axis values.
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "init/bias_initializer.hpp"
#include "init/strategy_params.hpp"

namespace shipnav::plugins::testing {

/// A series of n samples at rate_hz whose difference on axis a is d(a, i); the TG output is a smooth
/// signal tg(a, i) and the IMU is tg + d, so imu - tg = d up to rounding.
inline init::DifferenceSeries make_series(std::size_t n, double rate_hz,
                                          const std::function<double(std::size_t, std::size_t)>& d,
                                          const std::function<double(std::size_t, std::size_t)>& tg = {}) {
  init::DifferenceSeries s;
  s.rate_hz = rate_hz;
  s.t_ns.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    s.t_ns[i] = 1'700'000'000'000'000'000LL + static_cast<TimeNs>(std::llround(static_cast<double>(i) * 1e9 / rate_hz));
  }
  for (std::size_t a = 0; a < init::kAxes; ++a) {
    s.diff[a].resize(n);
    s.tg[a].resize(n);
    s.imu[a].resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      s.diff[a][i] = d(a, i);
      s.tg[a][i] = tg ? tg(a, i) : 0.0;
      s.imu[a][i] = s.tg[a][i] + s.diff[a][i];
    }
  }
  return s;
}

/// StrategyParams from key / value pairs (a braced single pair would be ambiguous with the constructor).
inline init::StrategyParams params(std::map<std::string, std::string> values) {
  return init::StrategyParams(std::move(values));
}

inline init::StrategyContext context_for(const init::DifferenceSeries& s) {
  init::StrategyContext c;
  c.difference = &s;
  return c;
}

}  // namespace shipnav::plugins::testing

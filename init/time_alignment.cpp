#include "init/time_alignment.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace shipnav::init {

double shifted_pearson(const std::vector<double>& x, const std::vector<double>& y, long shift) {
  const long n = static_cast<long>(x.size());
  const long k0 = std::max(0L, -shift);
  const long k1 = std::min(n, n - shift);  // exclusive
  if (k1 - k0 < 2) return 0.0;
  double mx = 0.0, my = 0.0;
  for (long k = k0; k < k1; ++k) {
    mx += x[static_cast<std::size_t>(k)];
    my += y[static_cast<std::size_t>(k + shift)];
  }
  const double m = static_cast<double>(k1 - k0);
  mx /= m;
  my /= m;
  double sxy = 0.0, sxx = 0.0, syy = 0.0;
  for (long k = k0; k < k1; ++k) {
    const double a = x[static_cast<std::size_t>(k)] - mx;
    const double b = y[static_cast<std::size_t>(k + shift)] - my;
    sxy += a * b;
    sxx += a * a;
    syy += b * b;
  }
  if (!(sxx > 0.0) || !(syy > 0.0)) return 0.0;
  return sxy / std::sqrt(sxx * syy);
}

LagEstimate estimate_lag(const std::vector<double>& x, const std::vector<double>& y, double rate_hz, double max_lag_s,
                         double min_correlation, const std::string& stream) {
  if (x.size() != y.size()) throw std::invalid_argument("estimate_lag: series of different length");
  if (!(rate_hz > 0.0) || !(max_lag_s > 0.0)) throw std::invalid_argument("estimate_lag: rate and max lag must be > 0");
  const long m = std::max(1L, static_cast<long>(std::ceil(max_lag_s * rate_hz - 1e-9)));
  if (static_cast<long>(x.size()) < 4 * m) {
    throw std::invalid_argument("estimate_lag: " + std::to_string(x.size()) + " samples are too few for a search of +-" +
                                std::to_string(m) + " samples");
  }
  LagEstimate e;
  e.stream = stream;
  e.attempted = true;
  std::vector<double> c(static_cast<std::size_t>(2 * m + 1));
  long best = -m;
  for (long s = -m; s <= m; ++s) {
    c[static_cast<std::size_t>(s + m)] = shifted_pearson(x, y, s);
    if (c[static_cast<std::size_t>(s + m)] > c[static_cast<std::size_t>(best + m)]) best = s;
  }
  e.zero_lag_correlation = c[static_cast<std::size_t>(m)];
  e.peak_correlation = c[static_cast<std::size_t>(best + m)];
  double frac = 0.0;
  if (best > -m && best < m) {
    // Parabola through the three correlations around the peak: vertex at -(c+ - c-) / (2 (c+ - 2 c0 + c-)).
    const double cm = c[static_cast<std::size_t>(best - 1 + m)];
    const double c0 = c[static_cast<std::size_t>(best + m)];
    const double cp = c[static_cast<std::size_t>(best + 1 + m)];
    const double den = cp - 2.0 * c0 + cm;
    if (den < 0.0) frac = std::clamp(-0.5 * (cp - cm) / den, -0.5, 0.5);
  } else {
    e.at_boundary = true;
  }
  e.lag_s = (static_cast<double>(best) + frac) / rate_hz;
  e.trusted = !e.at_boundary && e.peak_correlation >= min_correlation;
  return e;
}

}  // namespace shipnav::init

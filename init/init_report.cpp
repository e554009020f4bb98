#include "init/init_report.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace shipnav::init {

namespace {

constexpr double kG0 = 9.80665;  ///< standard gravity for the equivalent tilt [m/s^2]

double median_of(std::vector<double> v) {
  const std::size_t n = v.size();
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(n / 2);
  std::nth_element(v.begin(), mid, v.end());
  const double hi = *mid;
  if (n % 2 == 1) return hi;
  return 0.5 * (hi + *std::max_element(v.begin(), mid));
}

void fill_truth(AxisStats& s, const std::optional<TruthBiases>& truth, std::size_t a) {
  if (!truth) return;
  s.has_truth = true;
  s.truth = truth->bias[static_cast<Eigen::Index>(a)];
  s.error = std::abs(s.bias - s.truth);
}

std::array<AxisStats, kAxes> axes_of(const BiasEstimate& e, const DifferenceSeries* d,
                                     const std::optional<TruthBiases>& truth) {
  std::array<AxisStats, kAxes> out;
  for (std::size_t a = 0; a < kAxes; ++a) {
    const double b = e.bias[static_cast<Eigen::Index>(a)];
    AxisStats s = d != nullptr && d->size() > 0 ? residual_stats(*d, a, b) : AxisStats{};
    s.bias = b;
    s.sigma = e.sigma[static_cast<Eigen::Index>(a)];
    s.observable = e.observable[a];
    fill_truth(s, truth, a);
    out[a] = s;
  }
  return out;
}

StrategyReport report_of(const StrategyOutcome& o, const DifferenceSeries* d, const std::optional<TruthBiases>& truth,
                         bool selected) {
  StrategyReport r;
  r.name = o.name;
  r.ok = o.ok;
  r.error = o.error;
  r.selected = selected;
  if (!o.ok) return r;
  r.axes = axes_of(o.estimate, d, truth);
  r.warnings = o.estimate.warnings;
  for (const auto& [k, v] : o.estimate.diagnostics) r.diagnostics.emplace_back(k, v);
  return r;
}

}  // namespace

double equivalent_tilt_rad(double accel_bias_mps2) { return std::asin(std::clamp(accel_bias_mps2 / kG0, -1.0, 1.0)); }

AxisStats residual_stats(const DifferenceSeries& d, std::size_t axis, double bias) {
  if (axis >= kAxes) throw std::invalid_argument("residual_stats: axis out of range");
  const std::vector<double>& x = d.imu[axis];
  const std::vector<double>& y = d.tg[axis];
  const std::vector<double>& diff = d.diff[axis];
  const std::size_t n = diff.size();
  if (n == 0 || x.size() != n || y.size() != n) throw std::invalid_argument("residual_stats: empty or ragged series");
  AxisStats s;
  s.bias = bias;
  s.has_residuals = true;
  double sum_r = 0.0, sum_r2 = 0.0, sxy = 0.0, sxx = 0.0, syy = 0.0, mx = 0.0, my = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = diff[i] - bias;
    sum_r += r;
    sum_r2 += r * r;
    const double xc = x[i] - bias;  // bias-corrected IMU
    sxy += xc * y[i];
    sxx += xc * xc;
    syy += y[i] * y[i];
    mx += x[i];
    my += y[i];
  }
  const double nn = static_cast<double>(n);
  s.residual_mean = sum_r / nn;
  s.residual_rms = std::sqrt(sum_r2 / nn);
  s.residual_median = median_of(diff) - bias;
  s.corr_uncentered = sxx > 0.0 && syy > 0.0 ? sxy / std::sqrt(sxx * syy) : 0.0;
  mx /= nn;
  my /= nn;
  double cxy = 0.0, cxx = 0.0, cyy = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    cxy += (x[i] - mx) * (y[i] - my);
    cxx += (x[i] - mx) * (x[i] - mx);
    cyy += (y[i] - my) * (y[i] - my);
  }
  s.corr_pearson = cxx > 0.0 && cyy > 0.0 ? cxy / std::sqrt(cxx * cyy) : 0.0;
  return s;
}

InitReport make_init_report(const InitResult& result, const std::optional<TruthBiases>& truth) {
  InitReport rep;
  rep.selected = result.strategy;
  rep.truth = truth;
  const DifferenceSeries* d = result.pipeline ? &result.pipeline->series : nullptr;
  rep.strategies.push_back(report_of(result.selected, d, truth, true));
  for (const StrategyOutcome& o : result.compared) {
    if (o.name == result.strategy) continue;
    rep.strategies.push_back(report_of(o, d, truth, false));
  }
  rep.final_axes = axes_of(result.final_estimate, d, truth);
  rep.seed = result.seed;
  rep.xy_method = result.xy_method;
  rep.xy = result.xy;
  rep.xy_compared = result.xy_compared;
  rep.xy_landscape = result.xy_landscape;
  rep.window_start_s = to_seconds(result.window_start_ns);
  rep.window_length_s = result.window_length_s;
  if (result.pipeline) {
    const DifferencePipelineResult& p = *result.pipeline;
    rep.has_pipeline = true;
    rep.grid_points = p.series.size();
    rep.grid_rate_hz = p.series.rate_hz;
    rep.attitude_source = to_string(p.attitude.source);
    rep.gnss_lag = p.gnss_lag;
    rep.heading_lag = p.heading_lag;
    rep.motion = p.motion;
  }
  rep.warnings = result.warnings;
  rep.timings = result.timings;
  return rep;
}

}  // namespace shipnav::init

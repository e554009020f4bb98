#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "nav/signal.hpp"
#include "plugins/strategies.hpp"
#include "plugins/strategy_common.hpp"

namespace shipnav::plugins {

ButterworthStrategy::ButterworthStrategy(ButterworthOptions options) : opt_(options) {
  if (opt_.order < 1 || opt_.order > 8) throw std::invalid_argument("butterworth: order must be in [1, 8]");
  if (!(opt_.cutoff_hz >= 0.1 && opt_.cutoff_hz <= 0.5)) {
    throw std::invalid_argument("butterworth: cutoff_hz must be in [0.1, 0.5] Hz (the paper's range)");
  }
  if (!(opt_.trim_time_constants >= 0.0) || !(opt_.trim_fraction >= 0.0 && opt_.trim_fraction < 0.5)) {
    throw std::invalid_argument("butterworth: trim_time_constants must be >= 0 and trim_fraction in [0, 0.5)");
  }
}

std::unique_ptr<init::BiasInitializer> ButterworthStrategy::from_params(const init::StrategyParams& params) {
  ButterworthOptions o;
  o.order = static_cast<int>(params.integer("order", o.order, 1, 8));
  o.cutoff_hz = params.number("cutoff_hz", o.cutoff_hz, 0.1, 0.5);
  const std::string ss = params.choice("steady_state", "trimmed_mean", {"trimmed_mean", "causal_last"});
  o.steady_state = ss == "causal_last" ? ButterworthOptions::SteadyState::kCausalLast
                                       : ButterworthOptions::SteadyState::kTrimmedMean;
  o.trim_time_constants = params.number("trim_time_constants", o.trim_time_constants, 0.0, 1000.0);
  o.trim_fraction = params.number("trim_fraction", o.trim_fraction, 0.0, 0.49);
  o.padlen = static_cast<int>(params.integer("padlen", o.padlen, -1, 100000000));
  params.require_all_used("butterworth",
                          {"order", "cutoff_hz", "steady_state", "trim_time_constants", "trim_fraction", "padlen"});
  return std::make_unique<ButterworthStrategy>(o);
}

namespace {

/// Sum of the squared impulse response of the causal cascade (noise gain for white input), to ~1e-12.
double noise_gain(const dsp::SosFilter& sos, double fs, double fc) {
  const auto len = static_cast<std::size_t>(std::ceil(40.0 * fs / fc)) + 64;  // >> the filter's decay time
  std::vector<double> impulse(len, 0.0);
  impulse[0] = 1.0;
  const std::vector<double> h = dsp::sosfilt(sos, impulse, false);
  double s = 0.0;
  for (double v : h) s += v * v;
  return s;
}

}  // namespace

init::BiasEstimate ButterworthStrategy::estimate(const init::StrategyContext& context) const {
  const init::DifferenceSeries& d = require_difference(context, "butterworth", 8);
  const std::size_t n = d.size();
  const double fs = d.rate_hz;
  if (!(fs > 2.0 * opt_.cutoff_hz)) {
    throw std::invalid_argument("butterworth: the difference rate " + std::to_string(fs) +
                                " Hz must exceed twice the cutoff " + std::to_string(opt_.cutoff_hz) + " Hz");
  }
  const dsp::SosFilter sos = dsp::butterworth_lowpass(opt_.order, opt_.cutoff_hz, fs);
  init::BiasEstimate e;
  const bool trimmed = opt_.steady_state == ButterworthOptions::SteadyState::kTrimmedMean;
  // k0 = ceil(max(c / f_c * f_s, q N)) (METHOD.md 5.2): c time constants of the filter and a fraction q of
  // the record, so the start-up and end transients of both passes are excluded.
  const auto k0 = static_cast<std::size_t>(
      std::ceil(std::max(opt_.trim_time_constants / opt_.cutoff_hz * fs, opt_.trim_fraction * static_cast<double>(n))));
  if (trimmed && 2 * k0 + 2 > n) {
    throw std::invalid_argument("butterworth: the series has " + std::to_string(n) + " samples; trimming " +
                                std::to_string(k0) + " at each end leaves too few (lengthen the window or lower "
                                "init.params.trim_time_constants / trim_fraction)");
  }
  int padlen = opt_.padlen;
  if (padlen < 0) padlen = static_cast<int>(std::ceil(3.0 * fs / opt_.cutoff_hz));
  padlen = std::min<int>(padlen, static_cast<int>(n) - 1);
  const double gain = trimmed ? 0.0 : noise_gain(sos, fs, opt_.cutoff_hz);
  for (std::size_t a = 0; a < init::kAxes; ++a) {
    const auto ia = static_cast<Eigen::Index>(a);
    if (trimmed) {
      // Zero-phase: |H|^2, DC gain 1, no phase lag; the mean of the filtered series over the trimmed window.
      const std::vector<double> y = dsp::sosfiltfilt(sos, d.diff[a], padlen);
      e.bias[ia] = accurate_mean(y.data() + k0, n - 2 * k0);
      // NOTE(plugins): batch means of the filtered series over the same window. The filter has unit DC gain
      // and the batches (window / 20) are long against its time constant, so for noise this is the
      // zero-frequency sigma of the input's mean; what the filter removed (wave-period TG errors) no longer
      // inflates it, what it passed (or leaks per batch) does, conservatively (a tone's batch leakage exceeds
      // its leakage into the whole-window mean).
      e.sigma[ia] = batch_mean_sigma(y.data() + k0, n - 2 * k0);
    } else {
      const std::vector<double> y = dsp::sosfilt(sos, d.diff[a], true);
      e.bias[ia] = y.back();
      // NOTE(plugins): one causal output sample has the variance S_eff(0) sum h_k^2, with S_eff(0) = n
      // sigma_mean^2 (the per-sample variance equivalent of the zero-frequency spectrum, batch means), valid
      // when the residual spectrum is flat across the pass band (optimistic with wave-period TG errors).
      const double s_mean = batch_mean_sigma(d.diff[a]);
      e.sigma[ia] = std::sqrt(static_cast<double>(n) * gain) * s_mean;
    }
  }
  e.diagnostics["butterworth.order"] = opt_.order;
  e.diagnostics["butterworth.cutoff_hz"] = opt_.cutoff_hz;
  e.diagnostics["butterworth.trim_samples"] = trimmed ? static_cast<double>(k0) : 0.0;
  e.diagnostics["butterworth.padlen"] = padlen;
  mark_horizontal_accel_unobservable(e, "butterworth");
  return e;
}

}  // namespace shipnav::plugins

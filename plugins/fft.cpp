#include <unsupported/Eigen/FFT>

#include <complex>
#include <string>
#include <vector>

#include "plugins/strategies.hpp"
#include "plugins/strategy_common.hpp"

namespace shipnav::plugins {

std::unique_ptr<init::BiasInitializer> FftStrategy::from_params(const init::StrategyParams& params) {
  params.require_all_used("fft", {});
  return std::make_unique<FftStrategy>();
}

init::BiasEstimate FftStrategy::estimate(const init::StrategyContext& context) const {
  const init::DifferenceSeries& d = require_difference(context, "fft", 1);
  const std::size_t n = d.size();
  std::size_t m = 1;
  while (m < n) m <<= 1;  // zero padding: X_m[0] = sum_{i<n} d_i is unchanged (all other bins are not used)
  Eigen::FFT<double> fft;
  std::vector<double> x(m, 0.0);
  std::vector<std::complex<double>> spectrum;
  init::BiasEstimate e;
  for (std::size_t a = 0; a < init::kAxes; ++a) {
    std::copy(d.diff[a].begin(), d.diff[a].end(), x.begin());
    fft.fwd(spectrum, x);  // real-input FFT, X[k] = sum_i x_i exp(-2 pi j i k / m)
    // METHOD.md section 5 #5 / Q10: b = Re(X[0]) / N (N = the real sample count, not the padded length).
    e.bias[static_cast<Eigen::Index>(a)] = spectrum[0].real() / static_cast<double>(n);
    e.sigma[static_cast<Eigen::Index>(a)] = batch_mean_sigma(d.diff[a]);
    e.diagnostics[std::string("fft.") + init::axis_name(a) + ".dc_imag"] = spectrum[0].imag();
  }
  e.diagnostics["fft.samples"] = static_cast<double>(n);
  e.diagnostics["fft.length"] = static_cast<double>(m);
  mark_horizontal_accel_unobservable(e, "fft");
  return e;
}

}  // namespace shipnav::plugins

// The paper's six estimators on synthetic difference series (METHOD.md section 5): identities, robustness,
// the Butterworth steady state against its analytic value, the NCC boundary flag, and the registry.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "init/registry.hpp"
#include "nav/signal.hpp"
#include "plugins/register_builtin.hpp"
#include "plugins/strategies.hpp"
#include "plugins/strategy_common.hpp"
#include "tests/plugins/plugin_test_util.hpp"

namespace shipnav::plugins {
namespace {

using ::testing::HasSubstr;
using testing::context_for;
using testing::make_series;

constexpr double kPi = 3.14159265358979323846;

init::StrategyRegistry builtin_registry() {
  init::StrategyRegistry r;
  register_builtin_strategies(r);
  return r;
}

init::BiasEstimate run(const std::string& name, const init::DifferenceSeries& s,
                       const std::map<std::string, std::string>& params = {}) {
  const auto reg = builtin_registry();
  return reg.create_strategy(name, testing::params(params))->estimate(context_for(s));
}

// ---------------------------------------------------------------------------------------------------------

TEST(Estimators, MeanLeastSquaresAndFftAgreeToRounding) {
  // Three implementations of the same estimator (METHOD.md 5.1): compensated mean, Householder QR of the
  // constant model, DC bin of a zero-padded FFT. Random series with a different offset and scale per axis
  // (AccZ-like -9.8 offset included) and lengths that are a power of two, odd, and prime.
  std::mt19937_64 rng(20261213);
  std::normal_distribution<double> n01(0.0, 1.0);
  const double offsets[6] = {-1.6e-3, 1.8e-3, 6e-5, 0.039, -0.016, -9.80665};
  const double scales[6] = {2e-3, 2e-3, 5e-4, 0.03, 0.04, 0.02};
  for (const std::size_t n : {std::size_t{4096}, std::size_t{18001}, std::size_t{7919}}) {
    const auto s = make_series(n, 10.0, [&](std::size_t a, std::size_t) { return offsets[a] + scales[a] * n01(rng); });
    const auto mean = run("mean", s), ls = run("least_squares", s), fft = run("fft", s);
    for (std::size_t a = 0; a < 6; ++a) {
      const auto ia = static_cast<Eigen::Index>(a);
      // Reference in long double (64-bit mantissa here): independent of all three.
      long double ref = 0.0L;
      double data_scale = 0.0;
      for (double v : s.diff[a]) {
        ref += static_cast<long double>(v);
        data_scale = std::max(data_scale, std::fabs(v));
      }
      ref /= static_cast<long double>(n);
      // 1e-12 of the data scale (the tolerance). Rounding of a sum of n terms in double is bounded by
      // ~n eps max|d| in the worst case (4e-12 at n = 18001) but the compensated sum is ~2 eps, QR's
      // Householder reflector ~sqrt(n) eps, and the FFT's butterfly tree ~log2(n) eps: all far below 1e-12.
      const double tol = 1e-12 * data_scale;
      EXPECT_NEAR(ls.bias[ia], mean.bias[ia], tol) << "n " << n << " axis " << a;
      EXPECT_NEAR(fft.bias[ia], mean.bias[ia], tol) << "n " << n << " axis " << a;
      EXPECT_NEAR(mean.bias[ia], static_cast<double>(ref), tol) << "n " << n << " axis " << a;
      // Same uncertainty model for the same estimator.
      EXPECT_DOUBLE_EQ(ls.sigma[ia], mean.sigma[ia]);
      EXPECT_DOUBLE_EQ(fft.sigma[ia], mean.sigma[ia]);
    }
    // The padded transform is a power of two at least n.
    EXPECT_GE(fft.diagnostics.at("fft.length"), static_cast<double>(n));
  }
}

TEST(Estimators, BatchMeanSigmaMatchesWhiteAndCorrelatedNoise) {
  // White noise: sigma of the mean = s / sqrt(n). The batch-means value has 19 degrees of freedom, so it is
  // within +-50 % of the truth with probability > 99.9 % (chi-square_19 quantiles 5.4 and 43.8 -> factors
  // 0.53 .. 1.52 on the variance... use the sigma: 0.53 .. 1.52).
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n01(0.0, 1.0);
  const std::size_t n = 20000;
  std::vector<double> w(n);
  for (double& v : w) v = n01(rng);
  const double s_white = 1.0 / std::sqrt(static_cast<double>(n));
  EXPECT_GT(batch_mean_sigma(w), 0.53 * s_white);
  EXPECT_LT(batch_mean_sigma(w), 1.52 * s_white);
  // AR(1) with phi = 0.95 (correlation length ~20 samples, << the 1000-sample batches): the sigma of the
  // mean is sqrt((1 + phi) / (1 - phi)) = 6.24 times the white formula; batch means must see that.
  std::vector<double> ar(n);
  double state = 0.0;
  const double phi = 0.95;
  for (double& v : ar) {
    state = phi * state + std::sqrt(1.0 - phi * phi) * n01(rng);
    v = state;
  }
  const double s_ar = std::sqrt((1.0 + phi) / (1.0 - phi)) / std::sqrt(static_cast<double>(n));
  EXPECT_GT(batch_mean_sigma(ar), 0.53 * s_ar);
  EXPECT_LT(batch_mean_sigma(ar), 1.52 * s_ar);
}

TEST(Estimators, LinearLeastSquaresReportsTheDriftAndKeepsTheMeanOffset) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n01(0.0, 1.0);
  const std::size_t n = 6000;
  const double rate = 10.0, sigma = 1e-3, drift = 2e-6;  // per second
  const auto s = make_series(n, rate, [&](std::size_t a, std::size_t i) {
    return 0.01 * static_cast<double>(a) + drift * static_cast<double>(i) / rate + sigma * n01(rng);
  });
  const auto lin = run("least_squares", s, {{"model", "linear"}});
  const auto mean = run("mean", s);
  // Centred time column: the offset is the mean exactly (orthogonal columns), to rounding.
  EXPECT_NEAR(lin.bias[2], mean.bias[2], 1e-14);
  // Slope sigma of LS: sigma / sqrt(sum (t - t_bar)^2) = sigma / (T sqrt(n / 12)); 4.5 sigma bound.
  const double T = static_cast<double>(n) / rate;
  const double s_slope = sigma / (T * std::sqrt(static_cast<double>(n) / 12.0));
  EXPECT_NEAR(lin.diagnostics.at("least_squares.gyro_z.drift_per_s"), drift, 4.5 * s_slope);
}

TEST(Estimators, MedianIgnoresAFivePercentBurstOfOutliers) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> n01(0.0, 1.0);
  const std::size_t n = 12000;
  const double sigma = 0.02, truth = -0.01033, outlier = 50.0 * sigma;
  // A contiguous burst (5 % of the samples, e.g. a TG glitch during a GNSS dropout) at +50 sigma.
  const std::size_t burst0 = 4000, burst1 = burst0 + n / 20;
  const auto s = make_series(n, 10.0, [&](std::size_t, std::size_t i) {
    return truth + sigma * n01(rng) + (i >= burst0 && i < burst1 ? outlier : 0.0);
  });
  const auto med = run("median", s);
  const auto mean = run("mean", s);
  // Bound: with a fraction eps = 0.05 of the data moved far to one side, the median is the quantile q of the
  // clean distribution with (1 - eps) Phi(q) = 1/2, q = Phi^-1(0.5 / 0.95) = 0.0660 sigma (Huber's maximum
  // bias of the median), plus sampling noise of the median, 1.2533 sigma / sqrt(n), taken at 4.5 sigma.
  const double bound = 0.0660 * sigma + 4.5 * 1.2533 * sigma / std::sqrt(static_cast<double>(n));
  for (Eigen::Index a = 0; a < 6; ++a) {
    EXPECT_NEAR(med.bias[a], truth, bound) << a;
    // The mean is pulled by eps * 50 sigma = 2.5 sigma: the test would catch a non-robust estimator.
    EXPECT_GT(std::fabs(mean.bias[a] - truth), 2.0 * sigma) << a;
    // The robust sigma (1.4826 MAD of the 20 batch medians) is not blown up by the burst, which spoils two
    // batch medians: 2 of 20 outlying values move the MAD from the 50th to the ~56th percentile of the clean
    // deviations (x1.13), and the MAD of 20 values has ~26 % relative sampling sd (37 % efficiency), so a
    // factor of two over the clean value 1.2533 sigma / sqrt(n) is > 3 sd of margin. The non-robust spread
    // (sample sd of the batch medians) would be ~200 x the clean value here.
    EXPECT_LT(med.sigma[a], 2.0 * 1.2533 * sigma / std::sqrt(static_cast<double>(n))) << a;
  }
}

// ---------------------------------------------------------------------------------------------------------
// Butterworth

struct Tone {
  double f_hz, amplitude, phase;
};

/// Largest |mean| of L consecutive samples of a unit sinusoid at f: |sum sin| <= 1 / sin(pi f / fs).
double window_leak(double f_hz, double fs, std::size_t L) {
  return 1.0 / (static_cast<double>(L) * std::sin(kPi * f_hz / fs));
}

TEST(Estimators, ButterworthZeroPhaseSteadyStateMatchesTheAnalyticValue) {
  // d(t) = c + sum A_k sin(2 pi f_k t + phi_k), tones above the cutoff, noise-free. The zero-phase filter
  // passes each tone with gain |H(f_k)|^2 and no phase shift; away from the edges (transients decay like
  // exp(-zeta omega_c t), zeta omega_c = 0.44 /s at 0.1 Hz, so e^-40 after the 90 s trim) its output is
  // c + sum A_k |H(f_k)|^2 sin(...). The strategy's bias is the mean of that over [k0, N - k0).
  const double fs = 10.0, fc = 0.1, c = 0.003585;
  const std::size_t n = 18000;  // 30 min
  const std::vector<Tone> tones = {{0.3, 0.05, 0.4}, {0.7, 0.03, 1.9}, {1.3, 0.08, -2.2}};
  const auto s = make_series(n, fs, [&](std::size_t, std::size_t i) {
    double v = c;
    for (const Tone& t : tones) v += t.amplitude * std::sin(2.0 * kPi * t.f_hz * static_cast<double>(i) / fs + t.phase);
    return v;
  });
  const auto est = run("butterworth", s);  // defaults: order 2, 0.1 Hz, trimmed mean
  const auto k0 = static_cast<std::size_t>(std::ceil(std::max(5.0 / fc * fs, 0.05 * static_cast<double>(n))));
  ASSERT_EQ(est.diagnostics.at("butterworth.trim_samples"), static_cast<double>(k0));
  const dsp::SosFilter sos = dsp::butterworth_lowpass(2, fc, fs);
  double analytic = c;
  for (const Tone& t : tones) {
    const double h2 = std::norm(dsp::frequency_response(sos, t.f_hz, fs));
    double m = 0.0;
    for (std::size_t i = k0; i < n - k0; ++i) m += std::sin(2.0 * kPi * t.f_hz * static_cast<double>(i) / fs + t.phase);
    analytic += t.amplitude * h2 * m / static_cast<double>(n - 2 * k0);
  }
  // Exact up to rounding and the decayed transients: 1e-12 (the tone terms themselves are ~1e-6).
  for (Eigen::Index a = 0; a < 6; ++a) EXPECT_NEAR(est.bias[a], analytic, 1e-12) << a;
  // And that differs from c only by the filtered, windowed tones: |mean of L samples of a tone| <=
  // 1 / (L sin(pi f / fs)) (geometric sum; ~1 / (pi f T) for f << fs).
  double tone_bound = 0.0;
  for (const Tone& t : tones) {
    tone_bound += t.amplitude * std::norm(dsp::frequency_response(sos, t.f_hz, fs)) * window_leak(t.f_hz, fs, n - 2 * k0);
  }
  EXPECT_NEAR(est.bias[0], c, tone_bound);
}

TEST(Estimators, ButterworthWithNoiseStaysWithinTheDerivedBound) {
  // Same signal plus white noise sigma. Bound on |b - c|: the windowed tones (1 / (pi f T) |H|^2 A each)
  // plus the noise of the trimmed mean of the filtered series. The filter has unit DC gain and the window
  // (1620 s) is ~10^4 filter time constants long, so that noise is the zero-frequency noise of the trimmed
  // mean of the input, sigma / sqrt(L), taken at 4.5 sigma (fixed seed; two-sided 7e-6 per axis).
  std::mt19937_64 rng(5);
  std::normal_distribution<double> n01(0.0, 1.0);
  const double fs = 10.0, fc = 0.1, c = -0.01033, sigma = 0.0025;
  const std::size_t n = 18000;
  const std::vector<Tone> tones = {{0.25, 0.3, 0.1}, {0.9, 0.1, 2.0}};
  const auto s = make_series(n, fs, [&](std::size_t, std::size_t i) {
    double v = c + sigma * n01(rng);
    for (const Tone& t : tones) v += t.amplitude * std::sin(2.0 * kPi * t.f_hz * static_cast<double>(i) / fs + t.phase);
    return v;
  });
  const dsp::SosFilter sos = dsp::butterworth_lowpass(2, fc, fs);
  const std::size_t k0 = 900, L = n - 2 * k0, B = kSigmaBatches, Lb = L / B;
  const double noise = sigma / std::sqrt(static_cast<double>(L));
  double bound = 4.5 * noise, batch_leak = 0.0;
  for (const Tone& t : tones) {
    const double h2 = std::norm(dsp::frequency_response(sos, t.f_hz, fs));
    bound += t.amplitude * h2 * window_leak(t.f_hz, fs, L);
    batch_leak += t.amplitude * h2 * window_leak(t.f_hz, fs, Lb);
  }
  const auto est = run("butterworth", s);
  for (Eigen::Index a = 0; a < 6; ++a) {
    EXPECT_NEAR(est.bias[a], c, bound) << a;
    // The reported sigma (batch means of the filtered series) is the zero-frequency noise sigma / sqrt(L)
    // within the 19-dof band (0.53 .. 1.52), plus at most the filtered tones' leakage into the batch means
    // (each batch mean moves by <= batch_leak, so their spread over sqrt(B) is <= batch_leak sqrt(B/(B-1)) /
    // sqrt(B)).
    EXPECT_GT(est.sigma[a], 0.53 * noise);
    EXPECT_LT(est.sigma[a], 1.52 * noise + batch_leak / std::sqrt(static_cast<double>(B - 1)));
  }
  // Causal "last value" mode (parity with a steady-state reading of a causal filter): the output at the end
  // is c + sum A_k |H(f_k)| sin(...) + filtered noise, so |b - c| <= sum A_k |H(f_k)| + 4.5 sigma sqrt(sum h^2)
  // (the noise gain of one output sample). sum h^2 for order 2 at fc / fs = 0.01 is ~0.011.
  const auto causal = run("butterworth", s, {{"steady_state", "causal_last"}, {"order", "4"}});
  const dsp::SosFilter sos4 = dsp::butterworth_lowpass(4, fc, fs);
  std::vector<double> imp(4000, 0.0);
  imp[0] = 1.0;
  double h2 = 0.0;
  for (double v : dsp::sosfilt(sos4, imp)) h2 += v * v;
  double causal_bound = 4.5 * sigma * std::sqrt(h2);
  for (const Tone& t : tones) causal_bound += t.amplitude * std::abs(dsp::frequency_response(sos4, t.f_hz, fs));
  EXPECT_NEAR(causal.bias[5], c, causal_bound);
  EXPECT_EQ(causal.diagnostics.at("butterworth.order"), 4.0);
}

TEST(Estimators, ButterworthRejectsBadParametersAndShortSeries) {
  const auto reg = builtin_registry();
  EXPECT_THROW(reg.create_strategy("butterworth", testing::params({{"cutoff_hz", "0.05"}})),
               std::invalid_argument);  // below the paper's 0.1 .. 0.5 Hz
  try {
    reg.create_strategy("butterworth", testing::params({{"cutof_hz", "0.2"}}));
    ADD_FAILURE() << "a misspelt parameter must be an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("init.params.cutof_hz"));
    EXPECT_THAT(e.what(), HasSubstr("cutoff_hz"));  // the known keys are listed
  }
  // 100 s at 10 Hz: trimming 5 / 0.1 Hz * 10 Hz = 500 samples at each end leaves nothing.
  const auto s = make_series(1000, 10.0, [](std::size_t, std::size_t) { return 1.0; });
  try {
    run("butterworth", s);
    ADD_FAILURE() << "too short";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("trim"));
  }
}

// ---------------------------------------------------------------------------------------------------------
// NCC

TEST(Estimators, NccRecoversAnInRangeOffsetAndFlagsABoundaryHit) {
  // x = y + c exactly: the uncentered score is 1 at b = c (x - b parallel to y), so the grid argmax is the
  // grid point nearest to c. The TG output has a large mean on accel z (gravity), as in the paper.
  const std::size_t n = 3000;
  const double fs = 10.0;
  const double inside[6] = {0.001, -0.0015, 5e-5, 0.05, -0.03, 0.11};   // within the default ranges
  const auto tg = [&](std::size_t a, std::size_t i) {
    const double t = static_cast<double>(i) / fs;
    return (a == 5 ? -9.8 : 0.0) + 0.2 * std::sin(2.0 * kPi * 0.1 * t + static_cast<double>(a)) +
           0.05 * std::sin(2.0 * kPi * 0.013 * t);
  };
  const auto s_in = make_series(n, fs, [&](std::size_t a, std::size_t) { return inside[a]; }, tg);
  const auto e_in = run("ncc", s_in);
  const NccOptions o;
  for (std::size_t a = 0; a < 6; ++a) {
    const double step = a < 3 ? o.gyro_step_radps : o.accel_step_mps2;
    // Within half a grid step (+ rounding of the grid points).
    EXPECT_NEAR(e_in.bias[static_cast<Eigen::Index>(a)], inside[a], 0.5 * step + 1e-12) << a;
    EXPECT_EQ(e_in.diagnostics.at(std::string("ncc.") + init::axis_name(a) + ".boundary_hit"), 0.0) << a;
  }
  // Offsets beyond the range: the argmax is on the bound, flagged and warned.
  const double outside[6] = {0.01, -0.01, 0.0, 0.5, 0.0, -0.35};  // gyro x/y > 0.3 deg/s = 5.2e-3 rad/s
  const auto s_out = make_series(n, fs, [&](std::size_t a, std::size_t) { return outside[a]; }, tg);
  const auto e_out = run("ncc", s_out);
  const auto hit = [&](std::size_t a) { return e_out.diagnostics.at(std::string("ncc.") + init::axis_name(a) + ".boundary_hit"); };
  EXPECT_EQ(hit(0), 1.0);
  EXPECT_EQ(hit(1), 1.0);
  EXPECT_EQ(hit(2), 0.0);
  EXPECT_EQ(hit(3), 1.0);
  EXPECT_EQ(hit(5), 1.0);
  EXPECT_NEAR(e_out.bias[0], o.gyro_max_radps, 1e-12);
  EXPECT_NEAR(e_out.bias[3], o.accel_max_mps2, 1e-9);
  EXPECT_NEAR(e_out.bias[5], o.accel_min_mps2, 1e-9);
  int boundary_warnings = 0;
  for (const auto& w : e_out.warnings) boundary_warnings += w.find("bound of the search range") != std::string::npos;
  EXPECT_EQ(boundary_warnings, 4);
  // On a boundary hit the sigma is the uniform spread of the range (uninformative).
  EXPECT_NEAR(e_out.sigma[3], (o.accel_max_mps2 - o.accel_min_mps2) / std::sqrt(12.0), 1e-12);
  // A narrower configured range in deg/s moves the bound.
  const auto e_narrow = run("ncc", s_in, {{"gyro_min_dps", "-0.01"}, {"gyro_max_dps", "0.01"}, {"gyro_step_dps", "0.001"}});
  EXPECT_NEAR(e_narrow.bias[0], 0.01 * kPi / 180.0, 1e-12);  // 0.001 rad/s = 0.057 deg/s > 0.01
}

// ---------------------------------------------------------------------------------------------------------
// Common behaviour and the registry

TEST(Estimators, EveryDifferenceStrategyMarksHorizontalAccelUnobservable) {
  std::mt19937_64 rng(1);
  std::normal_distribution<double> n01(0.0, 1.0);
  const auto s = make_series(20000, 10.0, [&](std::size_t, std::size_t) { return 1e-3 * n01(rng); },
                             [](std::size_t a, std::size_t) { return a == 5 ? -9.8 : 0.1; });
  for (const char* name : {"mean", "median", "ncc", "least_squares", "fft", "butterworth"}) {
    const auto e = run(name, s);
    EXPECT_FALSE(e.observable[3]) << name;
    EXPECT_FALSE(e.observable[4]) << name;
    EXPECT_TRUE(e.observable[0] && e.observable[1] && e.observable[2] && e.observable[5]) << name;
    EXPECT_FALSE(e.warnings.empty()) << name;
    EXPECT_TRUE(e.bias.allFinite() && e.sigma.allFinite()) << name;
    EXPECT_GT(e.sigma.minCoeff(), 0.0) << name;
  }
}

TEST(Estimators, BadSeriesGiveClearErrors) {
  const auto reg = builtin_registry();
  const auto mean = reg.create_strategy("mean");
  init::StrategyContext none;
  try {
    mean->estimate(none);
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("no IMU - TG difference"));
  }
  auto s = make_series(100, 10.0, [](std::size_t, std::size_t) { return 0.0; });
  s.diff[4][17] = std::nan("");
  try {
    mean->estimate(context_for(s));
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("accel_y has a non-finite value at sample 17"));
  }
}

TEST(Registry, UnknownNameListsTheRegisteredStrategies) {
  const auto reg = builtin_registry();
  EXPECT_EQ(reg.strategy_names(), (std::vector<std::string>{"butterworth", "ekf", "fft", "least_squares", "mean",
                                                           "median", "ncc", "none", "static"}));
  for (const auto& n : reg.strategy_names()) EXPECT_FALSE(reg.strategy_description(n).empty()) << n;
  try {
    reg.create_strategy("butterworht");
    ADD_FAILURE() << "an unregistered name must be an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("unknown init strategy 'butterworht'"));
    EXPECT_THAT(e.what(), HasSubstr("registered: butterworth, ekf, fft, least_squares, mean, median, ncc, none, static"));
  }
  // Registering the built-ins twice is an error, not a silent overwrite.
  init::StrategyRegistry twice;
  register_builtin_strategies(twice);
  EXPECT_THROW(register_builtin_strategies(twice), std::invalid_argument);
  // Every strategy rejects an unknown parameter.
  for (const auto& n : reg.strategy_names()) {
    EXPECT_THROW(reg.create_strategy(n, testing::params({{"no_such_key", "1"}})), std::invalid_argument) << n;
  }
}

}  // namespace
}  // namespace shipnav::plugins

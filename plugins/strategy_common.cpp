#include "plugins/strategy_common.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace shipnav::plugins {

const init::DifferenceSeries& require_difference(const init::StrategyContext& context, const std::string& strategy,
                                                 std::size_t min_samples) {
  if (context.difference == nullptr) {
    throw std::invalid_argument(strategy + ": no IMU - TG difference series was given (the strategy needs one)");
  }
  const init::DifferenceSeries& d = *context.difference;
  const std::size_t n = d.size();
  if (n < min_samples) {
    throw std::invalid_argument(strategy + ": the difference series has " + std::to_string(n) +
                                " samples; at least " + std::to_string(min_samples) + " are needed");
  }
  for (std::size_t a = 0; a < init::kAxes; ++a) {
    if (d.diff[a].size() != n) {
      throw std::invalid_argument(strategy + ": difference series " + init::axis_name(a) + " has " +
                                  std::to_string(d.diff[a].size()) + " values for " + std::to_string(n) +
                                  " time stamps");
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(d.diff[a][i])) {
        throw std::invalid_argument(strategy + ": difference series " + init::axis_name(a) +
                                    " has a non-finite value at sample " + std::to_string(i));
      }
    }
  }
  return d;
}

double accurate_sum(const double* x, std::size_t n) {
  // Neumaier's improved Kahan summation (Neumaier 1974): the compensation also covers |x_i| > |sum|.
  double s = 0.0, c = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = s + x[i];
    if (std::fabs(s) >= std::fabs(x[i])) {
      c += (s - t) + x[i];
    } else {
      c += (x[i] - t) + s;
    }
    s = t;
  }
  return s + c;
}

double accurate_mean(const double* x, std::size_t n) {
  if (n == 0) throw std::invalid_argument("mean of an empty series");
  return accurate_sum(x, n) / static_cast<double>(n);
}

double median_of(std::vector<double> x) {
  if (x.empty()) throw std::invalid_argument("median of an empty series");
  const std::size_t n = x.size();
  const std::size_t mid = n / 2;
  std::nth_element(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(mid), x.end());
  const double upper = x[mid];
  if (n % 2 == 1) return upper;
  const double lower = *std::max_element(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(mid));
  return 0.5 * (lower + upper);
}

namespace {

double sample_std(const double* x, std::size_t n) {
  if (n < 2) return 0.0;
  const double m = accurate_mean(x, n);
  double ss = 0.0;
  for (std::size_t i = 0; i < n; ++i) ss += (x[i] - m) * (x[i] - m);
  return std::sqrt(ss / static_cast<double>(n - 1));
}

double mad_sigma(std::vector<double> x) {
  const double med = median_of(x);
  for (double& v : x) v = std::fabs(v - med);
  return 1.4826 * median_of(std::move(x));  // consistent with the Gaussian sigma
}

}  // namespace

double batch_mean_sigma(const double* x, std::size_t n) {
  if (n < 2) return 0.0;
  if (n < 2 * kSigmaBatches) return sample_std(x, n) / std::sqrt(static_cast<double>(n));
  const std::size_t len = n / kSigmaBatches;
  std::vector<double> means(kSigmaBatches);
  for (std::size_t b = 0; b < kSigmaBatches; ++b) means[b] = accurate_mean(x + b * len, len);
  return sample_std(means.data(), means.size()) / std::sqrt(static_cast<double>(kSigmaBatches));
}

double batch_median_sigma(const double* x, std::size_t n) {
  if (n < 2) return 0.0;
  if (n < 2 * kSigmaBatches) {
    // Asymptotic sd of the median of a Gaussian sample: sqrt(pi / 2) sigma / sqrt(n).
    return 1.2533 * mad_sigma(std::vector<double>(x, x + n)) / std::sqrt(static_cast<double>(n));
  }
  const std::size_t len = n / kSigmaBatches;
  std::vector<double> medians(kSigmaBatches);
  for (std::size_t b = 0; b < kSigmaBatches; ++b) medians[b] = median_of(std::vector<double>(x + b * len, x + (b + 1) * len));
  return mad_sigma(std::move(medians)) / std::sqrt(static_cast<double>(kSigmaBatches));
}

void mark_horizontal_accel_unobservable(init::BiasEstimate& estimate, const std::string& strategy) {
  estimate.observable[static_cast<std::size_t>(init::Axis::kAccelX)] = false;
  estimate.observable[static_cast<std::size_t>(init::Axis::kAccelY)] = false;
  estimate.warnings.push_back(
      strategy +
      ": accel_x / accel_y are not observable from the IMU - TG difference (a horizontal bias is absorbed as a "
      "tilt error of the TG attitude, METHOD.md section 3); the values are reported, refine them with the X/Y "
      "altitude method");
}

}  // namespace shipnav::plugins

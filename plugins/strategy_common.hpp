#pragma once
/// @file
/// @brief Helpers shared by the built-in bias strategies: validation of the IMU - TG difference series,
/// accurate sums, order statistics, the 1-sigma model of a (weighted) mean of a serially correlated series,
/// and the common handling of the horizontal accelerometer axes, which the TG difference cannot observe
/// (METHOD.md section 3).
#include <cstddef>
#include <string>
#include <vector>

#include "init/bias_initializer.hpp"

namespace shipnav::plugins {

/// The difference series of the context, checked: non-null, at least `min_samples` samples, every axis of
/// the same length as t_ns, all values finite. Throws std::invalid_argument naming `strategy` and the
/// problem ("mean: difference series gyro_y has a non-finite value at sample 17").
const init::DifferenceSeries& require_difference(const init::StrategyContext& context, const std::string& strategy,
                                                 std::size_t min_samples = 2);

/// Sum with Neumaier's compensation (error ~ 2 eps sum|x|, independent of n); used by every mean so that the
/// estimators that are mathematically the mean agree to rounding.
double accurate_sum(const double* x, std::size_t n);
inline double accurate_sum(const std::vector<double>& x) { return accurate_sum(x.data(), x.size()); }
double accurate_mean(const double* x, std::size_t n);
inline double accurate_mean(const std::vector<double>& x) { return accurate_mean(x.data(), x.size()); }

/// Median (mean of the two middle order statistics for even n); throws for n == 0.
double median_of(std::vector<double> x);

/// Number of batches used by the batch-means sigma.
inline constexpr std::size_t kSigmaBatches = 20;

/// 1-sigma of the sample mean of x[first, first + n) for a serially correlated series, by non-overlapping
/// batch means (Law & Kelton; equivalently the residual spectrum at zero frequency, S(0) ~ L var(batch mean),
/// divided by the sample count): sigma^2 = var(batch means) / B with B = kSigmaBatches batches of L = n / B
/// samples. With fewer than 2 B samples it falls back to the white-noise formula s / sqrt(n).
///
/// NOTE(plugins): the IMU - TG difference is far from white (TG modelling errors at wave periods, bias
/// wander), so s / sqrt(n) would be optimistic by the square root of the correlation length; batch means of
/// ~90 s (30 min / 20) capture correlations shorter than a batch. 20 batches give the variance with 19
/// degrees of freedom (~16 % relative uncertainty of sigma).
double batch_mean_sigma(const double* x, std::size_t n);
inline double batch_mean_sigma(const std::vector<double>& x) { return batch_mean_sigma(x.data(), x.size()); }

/// Same idea for the sample median: the robust spread (1.4826 MAD) of the batch medians over sqrt(B), so
/// that an outlier burst confined to one batch does not inflate it. White fallback: 1.2533 * 1.4826 MAD /
/// sqrt(n) (the median's asymptotic efficiency for a Gaussian).
double batch_median_sigma(const double* x, std::size_t n);

/// Marks accel x / y as not observable (observable[3], [4] = false) and adds the warning once. The estimate
/// for those axes is kept (the paper reports it, tables T8 / T10) but must not seed the filter unrefined.
void mark_horizontal_accel_unobservable(init::BiasEstimate& estimate, const std::string& strategy);

/// "init.params" keys accepted by a strategy, for require_all_used messages.
using KnownKeys = std::vector<std::string>;

}  // namespace shipnav::plugins

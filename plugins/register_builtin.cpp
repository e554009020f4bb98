#include "plugins/register_builtin.hpp"

#include "plugins/strategies.hpp"

namespace shipnav::plugins {

void register_builtin_strategies(init::StrategyRegistry& registry) {
  registry.add_strategy("mean", "mean of the IMU - TG difference (METHOD.md 5 #1)", &MeanStrategy::from_params);
  registry.add_strategy("median", "median of the IMU - TG difference, robust to outliers (METHOD.md 5 #2)",
                        &MedianStrategy::from_params);
  registry.add_strategy("least_squares",
                        "least-squares offset (optionally + drift) of the difference by QR (METHOD.md 5 #4)",
                        &LeastSquaresStrategy::from_params);
  registry.add_strategy("fft", "DC bin / N of the real FFT of the difference (METHOD.md 5 #5)",
                        &FftStrategy::from_params);
  registry.add_strategy("ncc",
                        "offset maximising the uncentered normalized cross-correlation on a bounded grid "
                        "(METHOD.md 5.3; parity only)",
                        &NccStrategy::from_params);
  registry.add_strategy("butterworth",
                        "steady state of a 0.1-0.5 Hz Butterworth low-pass of the difference, zero-phase "
                        "(METHOD.md 5.2; the paper's best)",
                        &ButterworthStrategy::from_params);
  registry.add_strategy("static", "averaging while moored: stationary coarse alignment (Groves 5.6) minus gravity "
                        "and Earth rate",
                        &StaticStrategy::from_params);
  registry.add_strategy("ekf", "the conventional method: the biases the EKF converges to over the window",
                        &EkfBaselineStrategy::from_params);
  registry.add_strategy("none", "the biases from config (init prior), no estimation", &NoneStrategy::from_params);
}

}  // namespace shipnav::plugins

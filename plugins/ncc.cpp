#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "plugins/strategies.hpp"
#include "plugins/strategy_common.hpp"

namespace shipnav::plugins {

namespace {

constexpr double kDegToRad = 0.017453292519943295;
constexpr double kMaxGridPoints = 1e6;

void check_range(const char* what, double lo, double hi, double step) {
  if (!(std::isfinite(lo) && std::isfinite(hi) && std::isfinite(step))) {
    throw std::invalid_argument(std::string("ncc: ") + what + " range is not finite");
  }
  if (!(hi > lo)) throw std::invalid_argument(std::string("ncc: ") + what + " max must be > min");
  if (!(step > 0.0)) throw std::invalid_argument(std::string("ncc: ") + what + " step must be > 0");
  if ((hi - lo) / step + 1.0 > kMaxGridPoints) {
    throw std::invalid_argument(std::string("ncc: ") + what + " grid has more than 1e6 points (raise the step)");
  }
}

}  // namespace

void NccOptions::validate() const {
  check_range("gyro", gyro_min_radps, gyro_max_radps, gyro_step_radps);
  check_range("accel", accel_min_mps2, accel_max_mps2, accel_step_mps2);
}

NccStrategy::NccStrategy(NccOptions options) : opt_(options) { opt_.validate(); }

std::unique_ptr<init::BiasInitializer> NccStrategy::from_params(const init::StrategyParams& params) {
  NccOptions o;
  o.gyro_min_radps = params.number("gyro_min_dps", o.gyro_min_radps / kDegToRad, -100.0, 100.0) * kDegToRad;
  o.gyro_max_radps = params.number("gyro_max_dps", o.gyro_max_radps / kDegToRad, -100.0, 100.0) * kDegToRad;
  o.gyro_step_radps = params.number("gyro_step_dps", o.gyro_step_radps / kDegToRad, 1e-9, 100.0) * kDegToRad;
  o.accel_min_mps2 = params.number("accel_min_mps2", o.accel_min_mps2, -100.0, 100.0);
  o.accel_max_mps2 = params.number("accel_max_mps2", o.accel_max_mps2, -100.0, 100.0);
  o.accel_step_mps2 = params.number("accel_step_mps2", o.accel_step_mps2, 1e-9, 100.0);
  params.require_all_used("ncc", {"gyro_min_dps", "gyro_max_dps", "gyro_step_dps", "accel_min_mps2",
                                  "accel_max_mps2", "accel_step_mps2"});
  return std::make_unique<NccStrategy>(o);
}

init::BiasEstimate NccStrategy::estimate(const init::StrategyContext& context) const {
  const init::DifferenceSeries& d = require_difference(context, "ncc", 2);
  const std::size_t n = d.size();
  init::BiasEstimate e;
  for (std::size_t a = 0; a < init::kAxes; ++a) {
    const std::vector<double>& x = d.imu[a];
    const std::vector<double>& y = d.tg[a];
    if (x.size() != n || y.size() != n) {
      throw std::invalid_argument(std::string("ncc: the IMU / TG series of ") + init::axis_name(a) +
                                  " do not have one value per time stamp (ncc needs both, not only d)");
    }
    const bool gyro = a < 3;
    const double lo = gyro ? opt_.gyro_min_radps : opt_.accel_min_mps2;
    const double hi = gyro ? opt_.gyro_max_radps : opt_.accel_max_mps2;
    const double step = gyro ? opt_.gyro_step_radps : opt_.accel_step_mps2;
    // Sufficient statistics, so each grid point costs O(1): with x_bar the mean of x,
    //   sum (x - b) y   = Sxy_c + (x_bar - b) Sy   (Sxy_c = sum (x - x_bar) y),
    //   sum (x - b)^2   = Sxx_c + n (x_bar - b)^2   (Sxx_c centred: no cancellation for AccZ ~ -g),
    // s(b) = (Sxy_c + (x_bar - b) Sy) / sqrt(sum (x - b)^2 * Syy)  (METHOD.md 5.3, uncentered score).
    const double x_bar = accurate_mean(x);
    double sxy = 0.0, sy = 0.0, syy = 0.0, sxxc = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(x[i]) || !std::isfinite(y[i])) {
        throw std::invalid_argument(std::string("ncc: non-finite IMU / TG value of ") + init::axis_name(a) +
                                    " at sample " + std::to_string(i));
      }
      sxy += (x[i] - x_bar) * y[i];
      sy += y[i];
      syy += y[i] * y[i];
      sxxc += (x[i] - x_bar) * (x[i] - x_bar);
    }
    const auto points = static_cast<std::size_t>(std::floor((hi - lo) / step + 1e-9)) + 1;
    const std::string key = std::string("ncc.") + init::axis_name(a);
    const auto ia = static_cast<Eigen::Index>(a);
    if (!(syy > 0.0)) {
      // The score is undefined for a zero TG output; nothing to maximise.
      e.bias[ia] = x_bar - accurate_mean(y);
      e.sigma[ia] = (hi - lo) / std::sqrt(12.0);
      e.warnings.push_back(std::string("ncc: the TG output of ") + init::axis_name(a) +
                           " is identically zero, the score is undefined; the mean difference is reported");
      e.diagnostics[key + ".score_undefined"] = 1.0;
      continue;
    }
    double best_score = -std::numeric_limits<double>::infinity();
    std::size_t best = 0;
    for (std::size_t k = 0; k < points; ++k) {
      const double b = lo + static_cast<double>(k) * step;
      const double sxx_b = sxxc + static_cast<double>(n) * (x_bar - b) * (x_bar - b);
      const double s = sxx_b > 0.0 ? (sxy + (x_bar - b) * sy) / std::sqrt(sxx_b * syy) : 0.0;
      if (s > best_score) {  // first maximum wins on ties (flat score: the lower bound, as a grid search does)
        best_score = s;
        best = k;
      }
    }
    const double b_hat = lo + static_cast<double>(best) * step;
    const bool boundary = best == 0 || best + 1 == points;
    e.bias[ia] = b_hat;
    // NOTE(plugins): the NCC argmax has no noise model (its objective is not a likelihood of the bias). The
    // sigma is the mean's zero-frequency sigma plus the grid quantisation (step / sqrt(12)), and on a
    // boundary hit the uniform spread of the whole search range: the estimate is then uninformative.
    const double s_mean = batch_mean_sigma(d.diff[a]);
    e.sigma[ia] = boundary ? (hi - lo) / std::sqrt(12.0) : std::hypot(s_mean, step / std::sqrt(12.0));
    e.diagnostics[key + ".score"] = best_score;
    e.diagnostics[key + ".offset_steps"] = static_cast<double>(best);
    e.diagnostics[key + ".grid_points"] = static_cast<double>(points);
    e.diagnostics[key + ".boundary_hit"] = boundary ? 1.0 : 0.0;
    if (boundary) {
      e.warnings.push_back(std::string("ncc: ") + init::axis_name(a) + " hit the " + (best == 0 ? "lower" : "upper") +
                           " bound of the search range (" + std::to_string(b_hat) + " " + init::axis_si_unit(a) +
                           "); the estimate is a grid boundary, not a maximum");
    }
  }
  e.diagnostics["ncc.samples"] = static_cast<double>(n);
  mark_horizontal_accel_unobservable(e, "ncc");
  return e;
}

}  // namespace shipnav::plugins

#include "init/xy_objective.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <thread>

namespace shipnav::init {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool usable_fix(const GnssFix& f) {
  return f.quality != GnssQuality::kInvalid && f.quality != GnssQuality::kDeadReckoning && std::isfinite(f.h_m);
}

/// Height of the antenna of the nominal state [m]: h_ant = h_imu - (C_nb l_b)_D (NED down is minus height;
/// Groves 2nd ed. eq. (14.107) projected on the vertical).
double antenna_height(const filters::NominalState& x, const Eigen::Vector3d& lever_b_m) {
  return x.kin.pos.h_m - (x.kin.q_nb * lever_b_m).z();
}

}  // namespace

void run_parallel(std::vector<std::function<void()>>& tasks, int threads) {
  if (threads <= 1 || tasks.size() <= 1) {
    for (auto& t : tasks) t();
    return;
  }
  const std::size_t n_threads = std::min<std::size_t>(static_cast<std::size_t>(threads), tasks.size());
  std::atomic<std::size_t> next{0};
  std::exception_ptr first_error;
  std::mutex error_mutex;
  auto worker = [&]() {
    while (true) {
      const std::size_t i = next.fetch_add(1);
      if (i >= tasks.size()) return;
      try {
        tasks[i]();
      } catch (...) {
        const std::lock_guard<std::mutex> lock(error_mutex);
        if (!first_error) first_error = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(n_threads - 1);
  for (std::size_t i = 1; i < n_threads; ++i) pool.emplace_back(worker);
  worker();  // the calling thread is one of the workers
  for (auto& t : pool) t.join();
  if (first_error) std::rethrow_exception(first_error);
}

XyObjective::XyObjective(const RefineContext& context, const XyRefineConfig& config) : config_(config) {
  if (context.window == nullptr) throw std::invalid_argument("X/Y refinement: RefineContext::window is null");
  if (context.ekf == nullptr) throw std::invalid_argument("X/Y refinement: RefineContext::ekf is null");
  if (const std::string err = config.validate(); !err.empty()) throw std::invalid_argument(err);
  const InitWindow& w = *context.window;

  // NOTE: both bias states frozen (METHOD.md Q15 / 6.3: an online accel bias estimate would wash the
  // candidate out); height aiding only for the innovation variant.
  ekf_ = *context.ekf;
  ekf_.freeze_gyro_bias = true;
  ekf_.freeze_accel_bias = true;
  ekf_.gnss.use_height = config.residual == XyResidual::kInnovation;
  if (config.rerun_covariance_interval_s > 0.0) ekf_.covariance_interval_s = config.rerun_covariance_interval_s;
  if (config.rerun_open_gates) {
    // NOTE: with the filter's gates, a candidate far from the truth gets GNSS / heading updates rejected and
    // position resets, each a jump in the residuals: on the default demo voyage the cost had cliffs and
    // local minima away from the truth (the landscape plot of `shipnav demo --xy-landscape`), and both
    // refiners ended on the guard. With the gates at p = 1 - 1e-12 (chi-square ~55 / 60 for 2 / 3 dof) and
    // no resets the re-run is a smooth function of the candidate and the cost a single smooth basin.
    constexpr double kOpen = 1.0 - 1e-12;
    ekf_.gnss.gate_probability_pos = ekf_.gnss.gate_probability_vel = kOpen;
    ekf_.heading.gate_probability = ekf_.speed_log.gate_probability = kOpen;
    ekf_.gnss.reset_enabled = false;
  }
  if (const std::string err = ekf_.validate(); !err.empty()) {
    throw std::invalid_argument("X/Y refinement: invalid filter configuration: " + err);
  }

  inputs_ = filters::ReplayInputs{w.imu, w.gnss, w.heading, w.speed_log};
  if (!config.vertical_velocity && ekf_.gnss.use_velocity) {
    // The filter's GNSS velocity update is 3-D: de-weight the down component (sigma 1e4 m/s, i.e. a gain of
    // ~1e-12 of the 2 cm/s horizontal one) so that only the horizontal velocity aids the re-runs.
    constexpr double kUnusedSigma_mps = 1e4;
    gnss_copy_.assign(w.gnss.data, w.gnss.data + w.gnss.size);
    for (GnssFix& f : gnss_copy_) {
      if (!f.has_velocity) continue;
      Eigen::Vector3d s = f.sigma_vel_ned_mps;
      if (!(s.array() > 0.0).all()) s.setConstant(ekf_.gnss.sigma_velocity_mps);
      s.z() = kUnusedSigma_mps;
      f.sigma_vel_ned_mps = s;
    }
    inputs_.gnss = gnss_copy_;
  }
  static_cast<filters::NavigatorOptions&>(options_) = context.navigator;
  options_.output_interval_s = 0.0;  // the observer sees the state after every IMU sample
  options_.collect_solutions = false;
  if (w.end_ns > w.start_ns) {
    options_.start_ns = w.start_ns;
    options_.end_ns = w.end_ns - 1;  // the window is [start, end); run_replay's end is inclusive
  }
  gyro_bias_ = context.strategy_estimate.bias.head<3>();
  prior_accel_ = context.strategy_estimate.bias.tail<3>();
  if (!gyro_bias_.allFinite() || !prior_accel_.allFinite()) {
    throw std::invalid_argument("X/Y refinement: the strategy estimate is not finite");
  }

  for (std::size_t i = 0; i < w.gnss.size; ++i) {
    const GnssFix& f = w.gnss[i];
    if (!usable_fix(f) || f.t_ns < options_.start_ns || f.t_ns > options_.end_ns) continue;
    if (!fix_times_.empty() && f.t_ns <= fix_times_.back()) continue;  // out of order / repeated: the filter rejects it
    fix_times_.push_back(f.t_ns);
    fix_heights_.push_back(f.h_m);
  }

  TimeNs t0 = 0;
  const std::vector<double> h0 = run_heights(prior_accel_, &t0);
  if (t0 == std::numeric_limits<TimeNs>::min()) {
    throw std::invalid_argument("X/Y refinement: the filter never initialised over the window");
  }
  init_time_ns_ = t0;
  const TimeNs first_ns = t0 + from_seconds(config.skip_initial_s);
  const TimeNs span_ns = from_seconds(config.increment_interval_s);
  std::ptrdiff_t partner = 0;  // walks the fixes for kIncrement
  for (std::size_t i = 0; i < fix_times_.size(); ++i) {
    if (fix_times_[i] < first_ns || !std::isfinite(h0[i])) continue;
    Epoch e;
    e.t_ns = fix_times_[i];
    e.h_gnss_m = fix_heights_[i];
    if (config.residual == XyResidual::kIncrement) {
      // The latest fix at or before t - T that the filter reached.
      while (static_cast<std::size_t>(partner + 1) < i && fix_times_[static_cast<std::size_t>(partner + 1)] <= e.t_ns - span_ns) {
        ++partner;
      }
      const auto p = static_cast<std::size_t>(partner);
      if (fix_times_[p] > e.t_ns - span_ns || fix_times_[p] < first_ns || !std::isfinite(h0[p])) continue;
      // Accept a partner only within 20 % of the span (gaps in the fixes are not papered over).
      if (static_cast<double>(e.t_ns - fix_times_[p]) > 1.2 * static_cast<double>(span_ns)) continue;
      e.partner = partner;
    }
    epochs_.push_back(e);
    epoch_fix_.push_back(i);
  }
  if (epochs_.size() < 10) {
    throw std::invalid_argument("X/Y refinement: only " + std::to_string(epochs_.size()) +
                                " GNSS epochs to compare after the filter's initialisation (need >= 10)");
  }
}

std::vector<double> XyObjective::run_heights(const Eigen::Vector3d& accel_bias_mps2, TimeNs* init_time_ns) const {
  evaluations_.fetch_add(1);
  filters::ReplayOptions opt = options_;
  filters::BiasSeed seed;
  seed.gyro_bias_radps = gyro_bias_;
  seed.accel_bias_mps2 = accel_bias_mps2;
  seed.covariance.setZero();  // frozen: the filter zeroes it anyway
  opt.bias_seed = seed;

  std::vector<double> h(fix_times_.size(), kNaN);
  std::size_t next = 0;
  const Eigen::Vector3d lever = ekf_.gnss.lever_arm_b_m;
  const bool innovation = config_.residual == XyResidual::kInnovation;
  const filters::FilterObserver observer = [&](const filters::NavFilter& f) {
    const TimeNs t = f.time_ns();
    while (next < fix_times_.size() && fix_times_[next] <= t) {
      const TimeNs t_fix = fix_times_[next];
      if (innovation) {
        // The gated height innovation of this fix: predicted - measured antenna height (NED down component
        // of z - h(x) = h_ant_pred - h_fix).
        const filters::AidStatus a = f.health().gnss_position;
        const bool this_fix = a.last_dof == 3 && (a.last_fused_ns == t_fix || a.last_rejected_ns == t_fix);
        if (this_fix) h[next] = fix_heights_[next] + a.last_innovation.z();
      } else {
        // Post-update state at the first IMU instant at or after the fix, moved back to the fix time with the
        // vertical velocity (first order; on the simulator's grid the instants coincide).
        const filters::NominalState& x = f.nominal();
        h[next] = antenna_height(x, lever) + to_seconds(t - t_fix) * x.kin.v_n.z();
      }
      ++next;
    }
  };
  const filters::ReplayResult r = filters::run_replay(ekf_, inputs_, opt, {}, observer);
  if (init_time_ns != nullptr) *init_time_ns = r.initialized ? r.init_time_ns : std::numeric_limits<TimeNs>::min();
  return h;
}

XyEvaluation XyObjective::evaluate(const Eigen::Vector3d& accel_bias_mps2) const {
  const std::vector<double> h = run_heights(accel_bias_mps2, nullptr);
  XyEvaluation ev;
  ev.residuals_m.resize(epochs_.size());
  for (std::size_t k = 0; k < epochs_.size(); ++k) {
    const Epoch& e = epochs_[k];
    const double hk = h[epoch_fix_[k]];
    double r = kNaN;
    if (e.partner >= 0) {
      const auto p = static_cast<std::size_t>(e.partner);
      r = (hk - h[p]) - (e.h_gnss_m - fix_heights_[p]);
    } else {
      r = hk - e.h_gnss_m;
    }
    if (!std::isfinite(r)) {
      r = 0.0;
      ++ev.missing;
    }
    ev.residuals_m[k] = r;
    ev.cost += 0.5 * r * r;
  }
  ev.mean_square_m2 = 2.0 * ev.cost / static_cast<double>(epochs_.size());
  return ev;
}

std::vector<XyEvaluation> XyObjective::evaluate_many(const std::vector<Eigen::Vector3d>& candidates) const {
  std::vector<XyEvaluation> out(candidates.size());
  std::vector<std::function<void()>> tasks;
  tasks.reserve(candidates.size());
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    tasks.emplace_back([this, &out, &candidates, i]() { out[i] = evaluate(candidates[i]); });
  }
  run_parallel(tasks, config_.parallel ? config_.threads : 1);
  return out;
}

}  // namespace shipnav::init

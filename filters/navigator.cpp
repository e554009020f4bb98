#include "filters/navigator.hpp"

#include <Eigen/Eigenvalues>
#include <limits>
#include <stdexcept>

#include "filters/state_layout.hpp"

namespace shipnav::filters {

Navigator::Navigator(const EkfConfig& cfg, const NavigatorOptions& opt, SolutionCallback on_solution,
                     FilterObserver observer)
    : cfg_(cfg),
      opt_(opt),
      on_solution_(std::move(on_solution)),
      observer_(std::move(observer)),
      filter_(make_nav_filter(cfg)) {
  interval_ns_ = opt.output_interval_s > 0.0 ? from_seconds(opt.output_interval_s) : 0;
  if (opt.initial_state) {
    initialize(*opt.initial_state, opt.initial_sigmas.value_or(cfg.initial));
  } else {
    aligner_.emplace(cfg, opt.alignment);
  }
}

void Navigator::initialize(const NavState& x0, const InitialSigmas& sig) {
  filter_->initialize(x0, sig);
  if (opt_.bias_seed) {
    filter_->seed_biases(opt_.bias_seed->gyro_bias_radps, opt_.bias_seed->accel_bias_mps2, opt_.bias_seed->covariance);
  }
  initialized_ = true;
  init_time_ns_ = x0.kin.t_ns;
  initial_state_ = filter_->nominal().nav_state();
  next_output_ns_ = x0.kin.t_ns;
}

void Navigator::reseed_biases(const BiasSeed& seed, const std::array<bool, 6>& axes) {
  if (!seed.gyro_bias_radps.allFinite() || !seed.accel_bias_mps2.allFinite() || !seed.covariance.allFinite()) {
    throw std::invalid_argument("Navigator::reseed_biases: the seed is not finite");
  }
  Eigen::Matrix<double, 6, 1> b_seed;
  b_seed << seed.gyro_bias_radps, seed.accel_bias_mps2;
  Eigen::Matrix<double, 6, 6> Ps = 0.5 * (seed.covariance + seed.covariance.transpose());
  for (int i = 0; i < 6; ++i) {
    if (axes[static_cast<std::size_t>(i)]) continue;
    Ps.row(i).setZero();
    Ps.col(i).setZero();
  }
  if (Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>>(Ps, Eigen::EigenvaluesOnly).eigenvalues().minCoeff() <
      -1e-12 * std::max(1e-30, Ps.diagonal().maxCoeff())) {
    throw std::invalid_argument("Navigator::reseed_biases: the seed covariance is not positive semi-definite");
  }
  if (!initialized_) {
    opt_.bias_seed = seed;
    return;
  }
  const NominalState& x = filter_->nominal();
  Eigen::Matrix<double, 6, 1> b;
  b << x.gyro_bias_b, x.accel_bias_b;
  const Eigen::MatrixXd P = filter_->covariance_copy();
  Eigen::Matrix<double, 6, 6> Pb = Ps;
  for (int i = 0; i < 6; ++i) {
    const bool si = axes[static_cast<std::size_t>(i)];
    if (si) b[i] = b_seed[i];
    for (int j = 0; j < 6; ++j) {
      const bool sj = axes[static_cast<std::size_t>(j)];
      if (!si && !sj) Pb(i, j) = P(blocks::kGyroBias.idx + i, blocks::kGyroBias.idx + j);  // kept: the filter's
    }
  }
  filter_->seed_biases(b.head<3>(), b.tail<3>(), Pb);
}

std::string Navigator::alignment_status() const {
  if (initialized_) return "ready";
  return aligner_ ? aligner_->status() : "waiting";
}

void Navigator::emit_if_due_before(TimeNs t) {
  if (!emit_due_ || t <= filter_->time_ns()) return;
  emit_due_ = false;
  if (observer_) observer_(*filter_);
  if (on_solution_) on_solution_(filter_->solution());
}

void Navigator::push(const ImuSample& s) {
  emit_if_due_before(s.t_ns);
  if (!initialized_) {
    aligner_->push(s);
    ++imu_used_for_alignment_;
    if (const std::optional<AlignmentResult> a = aligner_->result()) {
      initialize(a->state, opt_.initial_sigmas.value_or(a->sigmas));
      filter_->push(s);  // primes the integration at the alignment instant
    }
    return;
  }
  filter_->push(s);
  if (filter_->time_ns() >= next_output_ns_) {
    emit_due_ = true;
    advance_output_past(filter_->time_ns());
  }
}

void Navigator::advance_output_past(TimeNs t) {
  next_output_ns_ = interval_ns_ > 0 ? next_output_ns_ + interval_ns_ * ((t - next_output_ns_) / interval_ns_ + 1) : t + 1;
}

void Navigator::publish_coasted_up_to(TimeNs t) {
  const double lag_s = cfg_.health.imu_missing_publish_s;
  if (!initialized_ || !(lag_s > 0.0) || !on_solution_ || interval_ns_ <= 0) return;
  if (t - filter_->time_ns() <= from_seconds(lag_s)) return;
  // NOTE(ekf): in time-ordered input an aiding sample this far ahead of the filter means no usable IMU sample
  // exists up to it (tests/reliability 6/clock-step-30s: a -30 s IMU clock step left 20 s without a solution).
  // Each due output instant up to t is published as an extrapolation; a due regular solution went out first
  // (emit_if_due_before).
  while (next_output_ns_ <= t) {
    if (next_output_ns_ > filter_->time_ns()) on_solution_(filter_->coasted_solution(next_output_ns_));
    next_output_ns_ += interval_ns_;
  }
}

void Navigator::push(const GnssFix& f) {
  emit_if_due_before(f.t_ns);
  publish_coasted_up_to(f.t_ns);
  if (initialized_) {
    filter_->push(f);
  } else {
    aligner_->push(f);
  }
}

void Navigator::push(const HeadingSample& h) {
  emit_if_due_before(h.t_ns);
  publish_coasted_up_to(h.t_ns);
  if (initialized_) {
    filter_->push(h);
  } else {
    aligner_->push(h);
  }
}

void Navigator::push(const SpeedLogSample& s) {
  emit_if_due_before(s.t_ns);
  publish_coasted_up_to(s.t_ns);
  filter_->push(s);  // before initialisation: counted by the filter as not usable
}

void Navigator::push(const HeightSample& s) {
  emit_if_due_before(s.t_ns);
  publish_coasted_up_to(s.t_ns);
  filter_->push(s);
}

void Navigator::finish() {
  if (initialized_) filter_->flush();
  emit_if_due_before(std::numeric_limits<TimeNs>::max());
}

}  // namespace shipnav::filters

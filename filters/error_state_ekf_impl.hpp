// The member definitions of ErrorStateEkf<N>. Included only by the one .cpp per explicit instantiation
// (error_state_ekf_15.cpp, error_state_ekf_21.cpp), so the two state layouts compile in parallel; private to
// filters/ (its namespace-scope using-declarations are meant for those two files only).
#pragma once

#include "filters/error_state_ekf.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "filters/gating.hpp"
#include "filters/imu_saturation.hpp"
#include "filters/innovation_rate.hpp"
#include "filters/measurements/gnss_position.hpp"
#include "filters/measurements/gnss_velocity.hpp"
#include "filters/measurements/heading.hpp"
#include "filters/measurements/speed_log.hpp"
#include "nav/earth.hpp"
#include "nav/rotation.hpp"

namespace shipnav::filters {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using namespace blocks;

namespace ekf_impl {

inline constexpr std::size_t kMaxPending = 512;     // queued measurements waiting for the IMU to reach them
inline constexpr double kImuFailureInvalidS = 1.0;  // solution flagged invalid this long after an IMU failure

inline bool finite3(const Vector3d& v) { return v.allFinite(); }

inline TimeNs ns(double s) { return from_seconds(s); }

}  // namespace ekf_impl

using ekf_impl::finite3;
using ekf_impl::kImuFailureInvalidS;
using ekf_impl::kMaxPending;
using ekf_impl::ns;

// -------------------------------------------------------------------------------------------------------------
// Construction and initialisation
// -------------------------------------------------------------------------------------------------------------

template <int N>
ErrorStateEkf<N>::ErrorStateEkf(const EkfConfig& cfg) : cfg_(cfg), builder_(cfg.strapdown) {
  const std::string err = cfg.validate();
  if (!err.empty()) throw std::invalid_argument("EkfConfig: " + err);
  if (cfg.estimate_scale_factors != Layout::kHasScaleFactors) {
    throw std::invalid_argument("EkfConfig: estimate_scale_factors does not match the filter's state count");
  }
  gate_pos2_ = chi2_quantile(cfg.gnss.gate_probability_pos, 2);
  gate_pos3_ = chi2_quantile(cfg.gnss.gate_probability_pos, 3);
  gate_vel2_ = chi2_quantile(cfg.gnss.gate_probability_vel, 2);
  gate_vel3_ = chi2_quantile(cfg.gnss.gate_probability_vel, 3);
  gate_heading_ = chi2_quantile(cfg.heading.gate_probability, 1);
  gate_log1_ = chi2_quantile(cfg.speed_log.gate_probability, 1);
  gate_log2_ = chi2_quantile(cfg.speed_log.gate_probability, 2);
  gate_hull1_ = chi2_quantile(cfg.hull.gate_probability, 1);
  gate_hull2_ = chi2_quantile(cfg.hull.gate_probability, 2);
  gate_height_ = chi2_quantile(cfg.height.gate_probability, 1);
  freeze_gyro_ = cfg.freeze_gyro_bias;
  freeze_accel_ = cfg.freeze_accel_bias;
  pending_.reserve(64);
}

template <int N>
void ErrorStateEkf<N>::reset_runtime_state() {
  builder_.reset();
  acc_.clear();
  have_last_lp_ = false;
  have_prev_ = false;
  last_gyro_raw_.setZero();
  yaw_history_.clear();
  pending_.clear();
  init_time_ns_ = x_.kin.t_ns;
  next_pd_check_ns_ = init_time_ns_ + ns(cfg_.health.pd_check_interval_s);
  next_hull_ns_ = init_time_ns_ + ns(cfg_.hull.interval_s);
  gnss_inconsistent_ = false;
  gnss_spoof_suspected_ = false;
  gnss_aided_since_ns_ = kNever;
  heading_stale_ = false;
  heading_same_since_ns_ = kNever;
  streak_size_ = 0;
  streak_head_ = 0;
  streak_start_ns_ = kNever;
  streak_spoof_counted_ = false;
  spoof_latch_until_ns_ = kNever;
  last_push_gnss_ns_ = last_push_heading_ns_ = last_push_log_ns_ = last_push_height_ns_ = kNever;
  // Counters are cumulative over re-initialisations; the time order restarts at the new state time.
  health_.imu.last_ns = kNever;
  initialized_ = true;
}

template <int N>
void ErrorStateEkf<N>::initialize(const NavState& x0) {
  initialize(x0, cfg_.initial);
}

template <int N>
void ErrorStateEkf<N>::initialize(const NavState& x0, const InitialSigmas& s) {
  Vec d = Vec::Zero();
  d.template segment<3>(kPos.idx) = s.pos_ned_m.cwiseAbs2();
  d.template segment<3>(kVel.idx) = s.vel_ned_mps.cwiseAbs2();
  d.template segment<3>(kAtt.idx) = s.att_ned_rad.cwiseAbs2();
  d.template segment<3>(kGyroBias.idx) = s.gyro_bias_radps.cwiseAbs2();
  d.template segment<3>(kAccelBias.idx) = s.accel_bias_mps2.cwiseAbs2();
  if constexpr (Layout::kHasScaleFactors) {
    d.template segment<3>(kGyroScale.idx) = s.gyro_scale.cwiseAbs2();
    d.template segment<3>(kAccelScale.idx) = s.accel_scale.cwiseAbs2();
  }
  Mat P0 = d.asDiagonal();
  if (s.antenna_lever_b_m.squaredNorm() > 0.0) {
    // r = r_ant - Exp(psi) C l  =>  dr = dr_ant + [(C l) x] psi
    const Matrix3d L = rot::skew(x0.kin.q_nb * s.antenna_lever_b_m);
    const Matrix3d Paa = P0.template block<3, 3>(kAtt.idx, kAtt.idx);
    P0.template block<3, 3>(kPos.idx, kPos.idx) += L * Paa * L.transpose();
    P0.template block<3, 3>(kPos.idx, kAtt.idx) = L * Paa;
    P0.template block<3, 3>(kAtt.idx, kPos.idx) = (L * Paa).transpose();
  }
  initialize(x0, P0);
}

template <int N>
void ErrorStateEkf<N>::initialize(const NavState& x0, const Mat& P0) {
  x_ = NominalState::from(x0);
  x_.kin.q_nb.normalize();
  P_ = 0.5 * (P0 + P0.transpose());
  reset_runtime_state();
  apply_freeze();
}

template <int N>
void ErrorStateEkf<N>::seed_biases(const Vector3d& bg, const Vector3d& ba, const Eigen::Matrix<double, 6, 6>& Pb) {
  x_.gyro_bias_b = bg;
  x_.accel_bias_b = ba;
  static_assert(kAccelBias.idx == kGyroBias.idx + 3, "the bias blocks are adjacent");
  P_.template middleRows<6>(kGyroBias.idx).setZero();
  P_.template middleCols<6>(kGyroBias.idx).setZero();
  P_.template block<6, 6>(kGyroBias.idx, kGyroBias.idx) = 0.5 * (Pb + Pb.transpose());
  apply_freeze();
}

template <int N>
void ErrorStateEkf<N>::set_bias_freeze(bool freeze_gyro, bool freeze_accel) {
  freeze_gyro_ = freeze_gyro;
  freeze_accel_ = freeze_accel;
  apply_freeze();
}

template <int N>
void ErrorStateEkf<N>::apply_freeze() {
  if (freeze_gyro_) {
    P_.template middleRows<3>(kGyroBias.idx).setZero();
    P_.template middleCols<3>(kGyroBias.idx).setZero();
  }
  if (freeze_accel_) {
    P_.template middleRows<3>(kAccelBias.idx).setZero();
    P_.template middleCols<3>(kAccelBias.idx).setZero();
  }
}

template <int N>
void ErrorStateEkf<N>::set_covariance(const Mat& P) {
  P_ = 0.5 * (P + P.transpose());
  apply_freeze();
}

// -------------------------------------------------------------------------------------------------------------
// IMU input and propagation
// -------------------------------------------------------------------------------------------------------------

template <int N>
void ErrorStateEkf<N>::push(const ImuSample& s) {
  ImuStatus& st = health_.imu;
  ++st.received;
  if (!finite3(s.gyro) || !finite3(s.accel)) {
    ++st.rejected_nonfinite;
    mark_event(ev_imu_rejected_);
    return;
  }
  double scale = 1.0;  // converts increments to rates
  if (s.kind == ImuKind::kIncrement) {
    if (s.dt_ns <= 0 || to_seconds(s.dt_ns) > cfg_.sanity.imu_gap_fail_s) {
      ++st.rejected_range;
      mark_event(ev_imu_rejected_);
      return;
    }
    scale = 1.0 / to_seconds(s.dt_ns);
  }
  if (s.gyro.norm() * scale > cfg_.sanity.max_gyro_radps || s.accel.norm() * scale > cfg_.sanity.max_accel_mps2) {
    ++st.rejected_range;
    mark_event(ev_imu_rejected_);
    return;
  }
  // After the absurdity check: a value beyond it is no reading of this IMU at all (rejected_range), one at its
  // full scale is a real reading that clipped.
  if (imu_saturated(s, cfg_.sanity)) {
    // A clipped sample (PERF-RELIABILITY F8) is dropped like any rejected one: the next good sample bridges the
    // interval (rate samples are interpolated across it, an IMU gap beyond imu_gap_warn_s is flagged as such).
    ++st.rejected_saturated;
    mark_event(ev_imu_saturated_);
    return;
  }
  if (!initialized_) {
    ++st.rejected_before_init;
    return;
  }
  if ((st.last_ns != kNever && s.t_ns <= st.last_ns) || s.t_ns < x_.kin.t_ns) {
    ++st.rejected_time;
    mark_event(ev_imu_rejected_);
    return;
  }
  ++st.accepted;
  st.last_ns = s.t_ns;

  if (!have_prev_) {
    prime(s);
    process_pending_up_to(x_.kin.t_ns);
    return;
  }

  const double gap_s = to_seconds(s.t_ns - prev_.t_ns);
  if (gap_s > cfg_.sanity.imu_gap_warn_s) {
    ++st.gaps;
    mark_event(ev_imu_gap_);
  }
  if (gap_s > cfg_.sanity.imu_gap_fail_s) {
    // NOTE(ekf): an IMU failure (PERF-RELIABILITY F6): the interval is not integrated. The nominal state coasts
    // at constant velocity, P is propagated over the gap with the last linearisation, and integration restarts
    // at this sample; the solution is flagged invalid for kImuFailureInvalidS.
    ++st.failures;
    propagate_covariance();
    // Measurements stamped inside the gap have no integrated state to be fused at, and fusing them at the end
    // of the gap would apply a stale fix to a ship that moved on (a -30 s IMU clock step queued 20 s of fixes
    // and pulled the solution by hundreds of metres, tests/reliability 6/clock-step-30s): dropped, counted as
    // late and flagged.
    while (!pending_.empty() && pending_time(pending_.front()) < s.t_ns) {
      const Pending m = pending_.front();
      pending_.erase(pending_.begin());
      AidStatus* ast = &health_.gnss_position;
      if (std::holds_alternative<HeadingSample>(m)) ast = &health_.heading;
      if (std::holds_alternative<SpeedLogSample>(m)) ast = &health_.speed_log;
      if (std::holds_alternative<HeightSample>(m)) ast = &health_.height;
      ++ast->received;
      ++ast->rejected_time;
      mark_event(ev_meas_invalid_);
    }
    coast_over_gap(s.t_ns);
    mark_event(ev_imu_failure_);
    prime(s);
    process_pending_up_to(x_.kin.t_ns);
    return;
  }

  // Measurements inside (prev, s): split the IMU interval at each of them.
  ImuSample rest = s;
  while (!pending_.empty() && pending_time(pending_.front()) < s.t_ns) {
    const Pending m = pending_.front();
    pending_.erase(pending_.begin());
    const TimeNs tm = pending_time(m);
    if (tm > x_.kin.t_ns) {
      ImuSample part1 = rest;
      ImuSample part2 = rest;
      bool split = false;
      if (rest.kind == ImuKind::kRate) {
        const double a = static_cast<double>(tm - prev_.t_ns) / static_cast<double>(rest.t_ns - prev_.t_ns);
        part1.t_ns = tm;
        part1.gyro = prev_.gyro + a * (rest.gyro - prev_.gyro);
        part1.accel = prev_.accel + a * (rest.accel - prev_.accel);
        split = true;
      } else {
        const TimeNs start = rest.t_ns - rest.dt_ns;
        if (tm > start) {
          const double a = static_cast<double>(tm - start) / static_cast<double>(rest.dt_ns);
          part1.t_ns = tm;
          part1.dt_ns = tm - start;
          part1.gyro = a * rest.gyro;
          part1.accel = a * rest.accel;
          part2.dt_ns = rest.t_ns - tm;
          part2.gyro = (1.0 - a) * rest.gyro;
          part2.accel = (1.0 - a) * rest.accel;
          split = true;
        }
      }
      if (split) {
        mechanize(part1);
        prev_ = part1;
        rest = part2;
      }
    }
    propagate_covariance();
    fuse_pending(m);
  }
  mechanize(rest);
  prev_ = rest;
  process_pending_up_to(x_.kin.t_ns);

  const HullConstraintConfig& hc = cfg_.hull;
  if ((hc.lateral || hc.vertical) && x_.kin.t_ns >= next_hull_ns_) {
    next_hull_ns_ = x_.kin.t_ns + ns(hc.interval_s);
    if (!hc.only_without_gnss || current_mode() != FilterMode::kGnssAided) {
      propagate_covariance();
      fuse_hull_constraints_now();
    }
  }
  if (x_.kin.t_ns >= next_pd_check_ns_) {
    next_pd_check_ns_ = x_.kin.t_ns + ns(cfg_.health.pd_check_interval_s);
    periodic_pd_check();
  }
}

template <int N>
void ErrorStateEkf<N>::prime(const ImuSample& s) {
  // NOTE(ekf): the first sample after initialisation (or an IMU failure) only starts the integration: when it
  // is later than the state time, the position is dead-reckoned with the velocity to it.
  builder_.reset();
  if (s.t_ns > x_.kin.t_ns) {
    const double dt = to_seconds(s.t_ns - x_.kin.t_ns);
    x_.kin.pos = position_inject(x_.kin.pos, x_.kin.v_n * dt);
    x_.kin.t_ns = s.t_ns;
  }
  (void)builder_.push(s);  // a rate sample is stored; an increment ending here is before the state: discarded
  prev_ = s;
  have_prev_ = true;
  if (s.kind == ImuKind::kRate) {
    last_gyro_raw_ = s.gyro;
  } else {
    last_gyro_raw_ = s.gyro / to_seconds(s.dt_ns);
  }
}

template <int N>
void ErrorStateEkf<N>::mechanize(const ImuSample& s) {
  const std::optional<ImuIncrement> inc = builder_.push(s);
  if (!inc) return;
  const double dt = inc->dt_s;
  ImuIncrement c = *inc;
  c.dtheta_b = correct_gyro(inc->dtheta_b, x_, dt);
  c.dv_b = correct_accel(inc->dv_b, x_, dt);
  acc_.add(x_.kin, c.dtheta_b, c.dv_b, dt);
  strapdown_step(x_.kin, c, cfg_.strapdown);  // the nominal mechanization is nav/strapdown's, nothing else
  // NOTE(ekf): rate input: the lever-arm models use the instantaneous rate at the state time (the interval
  // average lags by half a sample, 4 mm/s on a 10 m lever in waves); increment input: the interval average.
  last_gyro_raw_ = s.kind == ImuKind::kRate ? s.gyro : Eigen::Vector3d(inc->dtheta_b / dt);
  if (cfg_.heading.latency_s > 0.0) yaw_history_.push(x_.kin.t_ns, predict_heading(x_));
  if (acc_.duration_s() >= cfg_.covariance_interval_s - 1e-9) propagate_covariance();
}

template <int N>
const Matrix3d& ErrorStateEkf<N>::gravity_gradient() {
  // The gravity gradient changes by ~1e-3 relative over 600 m of latitude: recompute on that scale.
  if (std::fabs(x_.kin.pos.lat_rad - grav_grad_pos_.lat_rad) > 1e-4 ||
      std::fabs(x_.kin.pos.h_m - grav_grad_pos_.h_m) > 50.0) {
    grav_grad_ = gravity_gradient_ned(x_.kin.pos);
    grav_grad_pos_ = x_.kin.pos;
  }
  return grav_grad_;
}

template <int N>
void ErrorStateEkf<N>::propagate_covariance() {
  if (acc_.empty()) return;
  const double T = acc_.duration_s();
  const LinearizationPoint lp = acc_.average(x_.gyro_scale_b, x_.accel_scale_b, gravity_gradient());
  build_system_matrix<N>(lp, cfg_.imu, F_);
  build_noise_density<N>(x_.kin.q_nb.toRotationMatrix(), x_.gyro_scale_b, x_.accel_scale_b, cfg_.imu, Qc_);
  // P = Phi P Phi' + Qd   (Groves (3.46)), exploiting the block structure of F and Qc.
  propagate_covariance_structured<N>(F_, Qc_, T, P_);
  apply_freeze();
  acc_.clear();
  last_lp_ = lp;
  have_last_lp_ = true;
  ++health_.counters.covariance_propagations;
}

template <int N>
void ErrorStateEkf<N>::coast_transition(double T, Mat& F, Mat& Qc, Mat& Phi, Mat& Qd, int& steps) const {
  LinearizationPoint lp;
  lp.pos = x_.kin.pos;
  lp.v_n = x_.kin.v_n;
  lp.C_nb = x_.kin.q_nb.toRotationMatrix();
  lp.f_n = -wgs84::gravity_n(x_.kin.pos.lat_rad, x_.kin.pos.h_m);  // unaccelerated: f = -g
  lp.C_diag_f = lp.C_nb * (lp.C_nb.transpose() * lp.f_n).asDiagonal();
  lp.gyro_scale_b = x_.gyro_scale_b;
  lp.accel_scale_b = x_.accel_scale_b;
  lp.gravity_gradient = grav_grad_;
  build_system_matrix<N>(lp, cfg_.imu, F);
  build_noise_density<N>(lp.C_nb, x_.gyro_scale_b, x_.accel_scale_b, cfg_.imu, Qc);
  steps = std::max(1, static_cast<int>(std::ceil(T / 1.0)));
  discretize<N>(F, Qc, T / steps, Phi, Qd);
}

template <int N>
void ErrorStateEkf<N>::coast_over_gap(TimeNs t_end) {
  const double T = to_seconds(t_end - x_.kin.t_ns);
  if (!(T > 0.0)) return;
  (void)gravity_gradient();  // refreshes the cache coast_transition reads
  int steps = 1;
  coast_transition(T, F_, Qc_, Phi_, Qd_, steps);
  for (int i = 0; i < steps; ++i) {
    tmp_.noalias() = Phi_ * P_;
    P_.noalias() = tmp_ * Phi_.transpose();
    P_ += Qd_;
  }
  tmp_ = P_.transpose();
  P_ = 0.5 * (P_ + tmp_);
  apply_freeze();
  x_.kin.pos = position_inject(x_.kin.pos, x_.kin.v_n * T);
  x_.kin.t_ns = t_end;
  ++health_.counters.covariance_propagations;
}

// -------------------------------------------------------------------------------------------------------------
// Measurement queue
// -------------------------------------------------------------------------------------------------------------

template <int N>
TimeNs ErrorStateEkf<N>::pending_time(const Pending& p) {
  return std::visit([](const auto& m) { return m.t_ns; }, p);
}

template <int N>
bool ErrorStateEkf<N>::push_time_ok(TimeNs t_ns, TimeNs& last_ns, AidStatus& st) {
  if (!initialized_) {
    ++st.received;
    ++st.rejected_other;
    return false;
  }
  if (last_ns != kNever && t_ns <= last_ns) {  // repeated or going back (F7)
    ++st.received;
    ++st.rejected_time;
    mark_event(ev_meas_invalid_);
    return false;
  }
  last_ns = t_ns;
  return true;
}

template <int N>
void ErrorStateEkf<N>::enqueue(const Pending& p, AidStatus& st) {
  const TimeNs t = pending_time(p);
  if (t <= x_.kin.t_ns) {
    if (static_cast<double>(x_.kin.t_ns - t) <= cfg_.sanity.late_tolerance_s * 1e9) {
      propagate_covariance();
      fuse_pending(p);
    } else {
      ++st.received;
      ++st.rejected_time;  // too late to fuse (the filter cannot go back in time)
      // Flagged like a timestamp going back (push_time_ok): e.g. the IMU clock stepped ahead of UTC, and
      // every fix is now "late"; without the flag it would look like a silent receiver (gnss_missing only).
      mark_event(ev_meas_invalid_);
    }
    return;
  }
  if (pending_.size() >= kMaxPending) {
    ++st.received;
    ++st.rejected_other;
    ++health_.counters.pending_overflow;
    return;
  }
  // Keep the queue in time order (stable for equal times).
  auto it = std::upper_bound(pending_.begin(), pending_.end(), t,
                             [](TimeNs tv, const Pending& q) { return tv < pending_time(q); });
  pending_.insert(it, p);
}

template <int N>
void ErrorStateEkf<N>::process_pending_up_to(TimeNs t_ns) {
  while (!pending_.empty() && pending_time(pending_.front()) <= t_ns) {
    const Pending m = pending_.front();
    pending_.erase(pending_.begin());
    propagate_covariance();
    fuse_pending(m);
  }
}

template <int N>
void ErrorStateEkf<N>::fuse_pending(const Pending& p) {
  if (const auto* g = std::get_if<GnssFix>(&p)) {
    fuse_gnss_now(*g);
  } else if (const auto* h = std::get_if<HeadingSample>(&p)) {
    fuse_heading_now(*h);
  } else if (const auto* l = std::get_if<SpeedLogSample>(&p)) {
    fuse_speed_log_now(*l);
  } else if (const auto* z = std::get_if<HeightSample>(&p)) {
    fuse_height_now(*z);
  }
}

template <int N>
void ErrorStateEkf<N>::flush() {
  propagate_covariance();
  while (!pending_.empty()) {
    const Pending m = pending_.front();
    pending_.erase(pending_.begin());
    const TimeNs t = pending_time(m);
    const double dt = std::fabs(static_cast<double>(t - x_.kin.t_ns)) * 1e-9;
    if (dt <= cfg_.sanity.late_tolerance_s) {
      fuse_pending(m);
    } else {
      AidStatus* st = &health_.gnss_position;
      if (std::holds_alternative<HeadingSample>(m)) st = &health_.heading;
      if (std::holds_alternative<SpeedLogSample>(m)) st = &health_.speed_log;
      if (std::holds_alternative<HeightSample>(m)) st = &health_.height;
      ++st->received;
      ++st->rejected_time;  // beyond the last IMU sample: never reached
    }
  }
}

template <int N>
void ErrorStateEkf<N>::push(const GnssFix& fix) {
  if (push_time_ok(fix.t_ns, last_push_gnss_ns_, health_.gnss_position)) enqueue(fix, health_.gnss_position);
}
template <int N>
void ErrorStateEkf<N>::push(const HeadingSample& h) {
  if (push_time_ok(h.t_ns, last_push_heading_ns_, health_.heading)) enqueue(h, health_.heading);
}
template <int N>
void ErrorStateEkf<N>::push(const SpeedLogSample& s) {
  if (push_time_ok(s.t_ns, last_push_log_ns_, health_.speed_log)) enqueue(s, health_.speed_log);
}
template <int N>
void ErrorStateEkf<N>::push(const HeightSample& s) {
  if (push_time_ok(s.t_ns, last_push_height_ns_, health_.height)) enqueue(s, health_.height);
}

// -------------------------------------------------------------------------------------------------------------
// The update
// -------------------------------------------------------------------------------------------------------------

template <int N>
bool ErrorStateEkf<N>::covariance_diagonal_ok() const {
  for (int i = 0; i < N; ++i) {
    const double d = P_(i, i);
    if (!std::isfinite(d) || d < 0.0) return false;
  }
  return true;
}

template <int N>
template <int M>
UpdateResult ErrorStateEkf<N>::update(const MeasurementModel<M>& m, double gate_threshold, AidStatus& st,
                                      TimeNs t_ns) {
  using HM = Eigen::Matrix<double, M, N>;
  using KM = Eigen::Matrix<double, N, M>;
  using SM = Eigen::Matrix<double, M, M>;
  const HM H = m.H.template leftCols<N>();
  // NOTE(ekf): H is sparse (identity / 3x3 blocks): U = P H' and S = H U + R as column axpys over the non-zero
  // entries of H (Eigen's generic product for these shapes goes through its blocked GEMM path, 4x slower).
  KM U = KM::Zero();  // U = P H'
  for (int k = 0; k < N; ++k) {
    for (int i = 0; i < M; ++i) {
      const double h = H(i, k);
      if (h != 0.0) U.col(i) += h * P_.col(k);
    }
  }
  SM S = m.R;  // S = H U + R
  for (int k = 0; k < N; ++k) {
    for (int i = 0; i < M; ++i) {
      const double h = H(i, k);
      if (h != 0.0) S.row(i) += h * U.row(k);
    }
  }
  const Eigen::LLT<SM> llt(S);
  if (!S.allFinite() || !m.innovation.allFinite() || llt.info() != Eigen::Success) {
    ++st.rejected_other;
    ++health_.counters.numerical_rejections;
    return UpdateResult::kRejectedNumerical;
  }
  const double nis = m.innovation.dot(llt.solve(m.innovation));
  const GateResult g = gate(nis, gate_threshold);
  st.last_dof = M;
  st.last_nis = nis;
  st.last_test_ratio = g.test_ratio;
  st.last_innovation.setZero();
  st.last_innovation.template head<M>() = m.innovation;
  st.last_innovation_sigma.setZero();
  st.last_innovation_sigma.template head<M>() = S.diagonal().cwiseSqrt();
  if (!g.accepted) {
    ++st.rejected_gate;
    ++st.consecutive_rejections;
    st.last_rejected_ns = t_ns;
    return UpdateResult::kRejectedGate;
  }
  // K = U S^-1 (Groves (3.21))
  KM K = llt.solve(U.transpose()).transpose();
  if (freeze_gyro_) K.template middleRows<3>(kGyroBias.idx).setZero();
  if (freeze_accel_) K.template middleRows<3>(kAccelBias.idx).setZero();
  const Vec dx = K * m.innovation;
  P_prior_ = P_;
  // Joseph form (Groves (3.58)) expanded: (I-KH)P(I-KH)' + KRK' = P - K U' - U K' + K S K'.
  // As rank-M column updates: P(:, j) += sum_i [ -K(:, i) U(j, i) + D(:, i) K(j, i) ],  D = K S - U.
  const KM D = K * S - U;
  for (int j = 0; j < N; ++j) {
    for (int i = 0; i < M; ++i) P_.col(j) += D.col(i) * K(j, i) - K.col(i) * U(j, i);
  }
  for (int j = 0; j < N; ++j) {  // symmetrise
    for (int i = j + 1; i < N; ++i) {
      const double a = 0.5 * (P_(i, j) + P_(j, i));
      P_(i, j) = a;
      P_(j, i) = a;
    }
  }
  if (!covariance_diagonal_ok() || !dx.allFinite()) {
    P_ = P_prior_;
    ++health_.counters.covariance_repairs;
    ++health_.counters.numerical_rejections;
    mark_event(ev_cov_repair_);
    ++st.rejected_other;
    return UpdateResult::kRejectedNumerical;
  }
  if (cfg_.heading.latency_s > 0.0) {
    const double yaw_before = predict_heading(x_);
    inject<N>(x_, dx);
    yaw_history_.add_correction(rot::wrap_pi(predict_heading(x_) - yaw_before));
  } else {
    inject<N>(x_, dx);
  }
  ++st.fused;
  st.consecutive_rejections = 0;
  st.last_fused_ns = t_ns;
  ++health_.counters.updates;
  return UpdateResult::kFused;
}

template <int N>
void ErrorStateEkf<N>::periodic_pd_check() {
  Mat Pc = P_;
  if (freeze_gyro_) Pc.template block<3, 3>(kGyroBias.idx, kGyroBias.idx).setIdentity();
  if (freeze_accel_) Pc.template block<3, 3>(kAccelBias.idx, kAccelBias.idx).setIdentity();
  if (Pc.allFinite()) {
    const Eigen::LLT<Mat> llt(Pc);
    if (llt.info() == Eigen::Success) return;
  }
  // Repair: clamp the eigenvalues of the correlation matrix (scale-free) to a small floor, or restart P
  // from the initial sigmas if it is not even finite.
  ++health_.counters.covariance_repairs;
  mark_event(ev_cov_repair_);
  if (!Pc.allFinite()) {
    Vec d = Vec::Zero();
    d.template segment<3>(kPos.idx) = cfg_.initial.pos_ned_m.cwiseAbs2();
    d.template segment<3>(kVel.idx) = cfg_.initial.vel_ned_mps.cwiseAbs2();
    d.template segment<3>(kAtt.idx) = cfg_.initial.att_ned_rad.cwiseAbs2();
    d.template segment<3>(kGyroBias.idx) = cfg_.initial.gyro_bias_radps.cwiseAbs2();
    d.template segment<3>(kAccelBias.idx) = cfg_.initial.accel_bias_mps2.cwiseAbs2();
    if constexpr (Layout::kHasScaleFactors) {
      d.template segment<3>(kGyroScale.idx) = cfg_.initial.gyro_scale.cwiseAbs2();
      d.template segment<3>(kAccelScale.idx) = cfg_.initial.accel_scale.cwiseAbs2();
    }
    P_ = d.asDiagonal();
    apply_freeze();
    return;
  }
  const Vec sd = Pc.diagonal().cwiseMax(1e-300).cwiseSqrt();
  const Mat Dinv = sd.cwiseInverse().asDiagonal();
  const Mat Cr = Dinv * Pc * Dinv;
  const Eigen::SelfAdjointEigenSolver<Mat> es(Cr);
  const Vec lam = es.eigenvalues().cwiseMax(1e-9);
  const Mat Crep = es.eigenvectors() * lam.asDiagonal() * es.eigenvectors().transpose();
  P_ = sd.asDiagonal() * Crep * sd.asDiagonal();
  tmp_ = P_.transpose();
  P_ = 0.5 * (P_ + tmp_);
  apply_freeze();
}

// -------------------------------------------------------------------------------------------------------------
// GNSS
// -------------------------------------------------------------------------------------------------------------

template <int N>
bool ErrorStateEkf<N>::gnss_fix_sane(const GnssFix& f) const {
  if (!std::isfinite(f.lat_rad) || !std::isfinite(f.lon_rad) || !std::isfinite(f.h_m)) return false;
  if (std::fabs(f.lat_rad) > 0.5 * M_PI || std::fabs(f.lon_rad) > 2.0 * M_PI) return false;
  if (f.h_m < cfg_.sanity.min_height_m || f.h_m > cfg_.sanity.max_height_m) return false;
  if (f.quality == GnssQuality::kInvalid || f.quality == GnssQuality::kDeadReckoning ||
      f.quality == GnssQuality::kManual) {
    return false;
  }
  if (!finite3(f.sigma_pos_ned_m)) return false;
  if (f.has_velocity) {
    if (!finite3(f.v_n_mps) || !finite3(f.sigma_vel_ned_mps)) return false;
    if (f.v_n_mps.norm() > cfg_.sanity.max_speed_mps) return false;
  }
  return true;
}

template <int N>
Vector3d ErrorStateEkf<N>::gnss_sigma(const GnssFix& f) const {
  const GnssAidConfig& g = cfg_.gnss;
  Vector3d s;
  if (g.use_reported_sigma && (f.sigma_pos_ned_m.array() > 0.0).all()) {
    s = f.sigma_pos_ned_m * g.reported_sigma_scale;
  } else {
    GnssSigma t = g.sigma_other;
    switch (f.quality) {
      case GnssQuality::kRtkFixed: t = g.sigma_rtk_fixed; break;
      case GnssQuality::kRtkFloat: t = g.sigma_rtk_float; break;
      case GnssQuality::kPpp: t = g.sigma_ppp; break;
      case GnssQuality::kDifferential: t = g.sigma_differential; break;
      case GnssQuality::kAutonomous: t = g.sigma_autonomous; break;
      default: break;
    }
    s = Vector3d(t.horizontal_m, t.horizontal_m, t.vertical_m);
  }
  return s.cwiseMax(g.min_sigma_m);
}

template <int N>
UpdateResult ErrorStateEkf<N>::fuse_gnss_now(const GnssFix& fix) {
  AidStatus& st = health_.gnss_position;
  ++st.received;
  if (!cfg_.gnss.enabled) {
    ++st.rejected_other;
    return UpdateResult::kNotUsed;
  }
  if (!gnss_fix_sane(fix)) {
    ++st.rejected_invalid;
    mark_event(ev_meas_invalid_);
    return UpdateResult::kRejectedInvalid;
  }
  st.last_received_ns = fix.t_ns;
  if (spoof_latch_until_ns_ != kNever) {
    // NOTE(ekf): the hold trusts the INS to coast; after a new IMU anomaly it cannot, and holding GNSS out
    // would only prolong coasting on a corrupted INS: the hold ends early (tests/reliability 6/clock-step).
    if (fix.t_ns < spoof_latch_until_ns_ && !ins_suspect()) {
      // Suspected spoofing: coast, do not fuse (counted), keep the alert (PERF-RELIABILITY F3).
      ++st.rejected_other;
      st.last_rejected_ns = fix.t_ns;
      return UpdateResult::kNotUsed;
    }
    // Hold over: GNSS is re-admitted through the gate, with a fresh streak.
    // NOTE(ekf): and, like after initialization, the drag rule is not applied again before GNSS has been fused
    // for spoof_min_aided_s: after coasting through the hold the INS is no referee (its velocity error can be
    // > 1 m/s with a P that does not contain it, e.g. after a clipped accelerometer), and a second spoofing
    // classification would latch again, and again (no recovery, tests/reliability 5/imu-clip-accel-16g). A
    // streak right after the hold is therefore handled by the policy: with a drag that outlasts the hold the
    // engine follows GNSS again with the gnss_reset alert, as ArduPilot's EKF does after its glitch timeout.
    gnss_aided_since_ns_ = kNever;
    spoof_latch_until_ns_ = kNever;
    gnss_spoof_suspected_ = false;
    gnss_inconsistent_ = false;
    streak_size_ = 0;
    streak_start_ns_ = kNever;
    streak_spoof_counted_ = false;
    st.consecutive_rejections = 0;
  }
  const UpdateResult r = fuse_gnss_position(fix);
  if (fix.has_velocity && cfg_.gnss.use_velocity && r != UpdateResult::kRejectedGate) fuse_gnss_velocity(fix);
  return r;
}

template <int N>
UpdateResult ErrorStateEkf<N>::fuse_gnss_position(const GnssFix& fix) {
  AidStatus& st = health_.gnss_position;
  const Vector3d sigma = gnss_sigma(fix);
  const MeasurementModel<3> m3 = gnss_position_model(x_, fix, cfg_.gnss.lever_arm_b_m, sigma);
  UpdateResult r;
  if (cfg_.gnss.use_height) {
    r = update<3>(m3, gate_pos3_, st, fix.t_ns);
  } else {
    r = update<2>(select_rows<2>(m3, std::array<int, 2>{0, 1}), gate_pos2_, st, fix.t_ns);
  }
  if (r == UpdateResult::kFused) {
    if (gnss_aided_since_ns_ == kNever) gnss_aided_since_ns_ = fix.t_ns;
    streak_size_ = 0;
    streak_start_ns_ = kNever;
    streak_spoof_counted_ = false;
    gnss_inconsistent_ = false;
    gnss_spoof_suspected_ = false;
  } else if (r == UpdateResult::kRejectedGate) {
    gnss_rejection_streak(fix, m3.innovation);
  }
  return r;
}

template <int N>
UpdateResult ErrorStateEkf<N>::fuse_gnss_velocity(const GnssFix& fix) {
  AidStatus& st = health_.gnss_velocity;
  ++st.received;
  st.last_received_ns = fix.t_ns;
  Vector3d sigma = Vector3d::Constant(cfg_.gnss.sigma_velocity_mps);
  if ((fix.sigma_vel_ned_mps.array() > 0.0).all()) sigma = fix.sigma_vel_ned_mps;
  sigma = sigma.cwiseMax(cfg_.gnss.min_sigma_velocity_mps);
  const MeasurementModel<3> m =
      gnss_velocity_model(x_, fix.v_n_mps, cfg_.gnss.lever_arm_b_m, last_gyro_raw_, sigma);
  if (!fix.has_vertical_velocity) return update<2>(select_rows<2>(m, std::array<int, 2>{0, 1}), gate_vel2_, st, fix.t_ns);
  return update<3>(m, gate_vel3_, st, fix.t_ns);
}

template <int N>
void ErrorStateEkf<N>::gnss_rejection_streak(const GnssFix& fix, const Vector3d& innovation) {
  const GnssAidConfig& g = cfg_.gnss;
  if (streak_size_ == 0) {
    streak_start_ns_ = fix.t_ns;
    streak_head_ = 0;
  }
  const Vector3d fix_sigma = gnss_sigma(fix);
  streak_[streak_head_] = StreakEntry{fix.t_ns, innovation.head<2>(), fix_sigma.head<2>()};
  streak_head_ = (streak_head_ + 1) % kStreakCapacity;
  streak_size_ = std::min(streak_size_ + 1, kStreakCapacity);
  const int n = health_.gnss_position.consecutive_rejections;
  const double dur = to_seconds(fix.t_ns - streak_start_ns_);
  if (n < g.reset_min_rejections || dur < g.reset_min_duration_s) return;
  gnss_inconsistent_ = true;
  // Rate of change of the innovation over the last reset_min_duration_s of the streak: a jump or an INS drift
  // after an outage changes slowly (<= the filter's velocity uncertainty); a spoofer dragging the fix does not.
  const int newest = (streak_head_ - 1 + kStreakCapacity) % kStreakCapacity;
  const int oldest = (streak_head_ - streak_size_ + kStreakCapacity) % kStreakCapacity;
  int ref = oldest;
  for (int i = 0; i < streak_size_; ++i) {
    const int idx = (oldest + i) % kStreakCapacity;
    if (to_seconds(fix.t_ns - streak_[idx].t_ns) >= g.reset_min_duration_s) ref = idx;
  }
  // The jump-or-drag test, filters/innovation_rate.hpp (equations (1), (2) there).
  const StreakEntry& e0 = streak_[ref];
  const StreakEntry& e1 = streak_[newest];
  const InnovationRateTest rt = innovation_rate_test(
      e0.innovation_ne, e0.sigma_ne, e0.t_ns, e1.innovation_ne, e1.sigma_ne, e1.t_ns,
      P_(kVel.idx, kVel.idx) + P_(kVel.idx + 1, kVel.idx + 1), g.reset_max_innovation_rate_floor_mps,
      g.reset_innovation_rate_sigma_factor);
  // NOTE(ekf): the drag rule trusts the INS; right after an IMU anomaly (a gap integrated blind, rejected
  // samples, e.g. a clock step) the INS is the likely culprit: a 2 s gap on a rolling ship leaves ~0.1 deg of
  // heading and more of tilt error with a P that does not know it, the GNSS innovation then grows at > 1 m/s,
  // and a spoofing classification would hold GNSS out for spoof_hold_s, coast on the corrupted INS, and latch
  // again at the next streak (no recovery; tests/reliability 5/imu-gap-2s, 6/clock-step). Such a streak is
  // handled by the policy (reset), like the early phase below.
  if (rt.drag && gnss_established(fix.t_ns) && !ins_suspect()) {
    gnss_spoof_suspected_ = true;
    if (!streak_spoof_counted_) {
      ++health_.counters.spoof_detections;
      streak_spoof_counted_ = true;
    }
    spoof_latch_until_ns_ = fix.t_ns + ns(g.spoof_hold_s);
    return;
  }
  if (g.reset_enabled && g.inconsistency_policy == GnssInconsistencyPolicy::kReset) reset_to_gnss(fix);
}

template <int N>
bool ErrorStateEkf<N>::gnss_established(TimeNs t_ns) const {
  return gnss_aided_since_ns_ != kNever && to_seconds(t_ns - gnss_aided_since_ns_) >= cfg_.gnss.spoof_min_aided_s;
}

template <int N>
bool ErrorStateEkf<N>::ins_suspect() const {
  return recent(ev_imu_rejected_) || recent(ev_imu_gap_) || recent(ev_imu_failure_) || recent(ev_imu_saturated_);
}

template <int N>
void ErrorStateEkf<N>::reset_to_gnss(const GnssFix& fix) {
  const GnssAidConfig& g = cfg_.gnss;
  // The attitude error components whose variance is raised (to at least early_reset_tilt_sigma_rad) and
  // decorrelated, so that the GNSS velocity (and the gyrocompass) after the reset can pull them in instead of
  // being gated out again:
  //  * after an IMU anomaly the whole attitude is suspect (the heading too: a blind gap in a turn): all three;
  //  * an early inconsistency: the alignment's tilt is the likely culprit (levelling on a moving ship): roll and
  //    pitch (psi_N, psi_E).
  const int raised = ins_suspect() ? 3 : (!gnss_established(fix.t_ns) ? 2 : 0);
  const double att_var = g.early_reset_tilt_sigma_rad * g.early_reset_tilt_sigma_rad;
  for (int i = 0; i < raised; ++i) {
    const double v = std::max(P_(kAtt.idx + i, kAtt.idx + i), att_var);
    P_.row(kAtt.idx + i).setZero();
    P_.col(kAtt.idx + i).setZero();
    P_(kAtt.idx + i, kAtt.idx + i) = v;
  }
  const Matrix3d C = x_.kin.q_nb.toRotationMatrix();
  const Geodetic antenna{fix.lat_rad, fix.lon_rad, fix.h_m};
  const Geodetic pos = position_inject(antenna, -(C * g.lever_arm_b_m));
  const Vector3d sigma = gnss_sigma(fix) * g.reset_sigma_inflation;
  if (g.use_height) {
    x_.kin.pos = pos;
  } else {
    x_.kin.pos.lat_rad = pos.lat_rad;
    x_.kin.pos.lon_rad = pos.lon_rad;
  }
  const int np = g.use_height ? 3 : 2;
  for (int i = 0; i < np; ++i) {
    P_.row(kPos.idx + i).setZero();
    P_.col(kPos.idx + i).setZero();
    P_(kPos.idx + i, kPos.idx + i) = sigma[i] * sigma[i];
  }
  if (fix.has_velocity && g.use_velocity) {
    const Vector3d w = correct_gyro(last_gyro_raw_, x_, 1.0);
    const Vector3d w_ie = wgs84::earth_rate_n(x_.kin.pos.lat_rad);
    const double vd_before = x_.kin.v_n.z();
    x_.kin.v_n = fix.v_n_mps - (C * w.cross(g.lever_arm_b_m) - w_ie.cross(C * g.lever_arm_b_m));
    Vector3d sv = Vector3d::Constant(g.sigma_velocity_mps);
    if ((fix.sigma_vel_ned_mps.array() > 0.0).all()) sv = fix.sigma_vel_ned_mps;
    sv = sv.cwiseMax(g.min_sigma_velocity_mps) * g.reset_sigma_inflation;
    const int nv = fix.has_vertical_velocity ? 3 : 2;  // without a measured v_D keep the INS's and its variance
    if (nv == 2) x_.kin.v_n.z() = vd_before;
    for (int i = 0; i < nv; ++i) {
      P_.row(kVel.idx + i).setZero();
      P_.col(kVel.idx + i).setZero();
      P_(kVel.idx + i, kVel.idx + i) = sv[i] * sv[i];
    }
  } else {
    for (int i = 0; i < 3; ++i) {
      const double var = std::max(P_(kVel.idx + i, kVel.idx + i), g.reset_velocity_sigma_mps * g.reset_velocity_sigma_mps);
      P_.row(kVel.idx + i).setZero();
      P_.col(kVel.idx + i).setZero();
      P_(kVel.idx + i, kVel.idx + i) = var;
    }
  }
  ++health_.counters.gnss_resets;
  mark_event(ev_gnss_reset_);
  AidStatus& st = health_.gnss_position;
  st.consecutive_rejections = 0;
  st.last_fused_ns = fix.t_ns;
  streak_size_ = 0;
  streak_start_ns_ = kNever;
  streak_spoof_counted_ = false;
  gnss_inconsistent_ = false;
  gnss_spoof_suspected_ = false;
}

// -------------------------------------------------------------------------------------------------------------
// Heading, speed log, hull, height
// -------------------------------------------------------------------------------------------------------------

template <int N>
UpdateResult ErrorStateEkf<N>::fuse_heading_now(const HeadingSample& h) {
  AidStatus& st = health_.heading;
  const HeadingAidConfig& hc = cfg_.heading;
  ++st.received;
  if (!hc.enabled || (h.source == HeadingSource::kMagnetic && !hc.accept_magnetic)) {
    ++st.rejected_other;
    return UpdateResult::kNotUsed;
  }
  if (!h.valid || !std::isfinite(h.heading_rad) || std::fabs(h.heading_rad) > 4.0 * M_PI) {
    ++st.rejected_invalid;
    mark_event(ev_meas_invalid_);
    return UpdateResult::kRejectedInvalid;
  }
  st.last_received_ns = h.t_ns;
  // Stale (frozen) output, PERF-RELIABILITY F5.
  if (hc.stale_after_s > 0.0) {
    if (heading_same_since_ns_ != kNever && h.heading_rad == last_heading_value_) {
      if (to_seconds(h.t_ns - heading_same_since_ns_) > hc.stale_after_s) {
        heading_stale_ = true;
        ++st.rejected_other;
        return UpdateResult::kNotUsed;
      }
    } else {
      heading_same_since_ns_ = h.t_ns;
      last_heading_value_ = h.heading_rad;
      heading_stale_ = false;
    }
  }
  double predicted = 0.0;
  if (hc.latency_s > 0.0) {
    // NOTE(ekf): latency: the measurement is compared with the filter's yaw at t - latency (history), while
    // H is taken at the current attitude; the attitude error changes negligibly over <= 1 s.
    if (!yaw_history_.at(h.t_ns - ns(hc.latency_s), predicted)) {
      ++st.rejected_other;
      return UpdateResult::kNotUsed;
    }
  } else {
    predicted = predict_heading(x_);
  }
  return update<1>(heading_model(x_, h.heading_rad, predicted, hc.sigma_rad), gate_heading_, st, h.t_ns);
}

template <int N>
UpdateResult ErrorStateEkf<N>::fuse_speed_log_now(const SpeedLogSample& s) {
  AidStatus& st = health_.speed_log;
  const SpeedLogAidConfig& lc = cfg_.speed_log;
  ++st.received;
  if (!lc.enabled || (!s.ground_referenced && !lc.use_water_referenced)) {
    ++st.rejected_other;
    return UpdateResult::kNotUsed;
  }
  if (!s.valid || !std::isfinite(s.v_longitudinal_mps) || !std::isfinite(s.v_transverse_mps) ||
      std::hypot(s.v_longitudinal_mps, s.v_transverse_mps) > cfg_.sanity.max_speed_mps) {
    ++st.rejected_invalid;
    mark_event(ev_meas_invalid_);
    return UpdateResult::kRejectedInvalid;
  }
  st.last_received_ns = s.t_ns;
  const double sigma = s.ground_referenced ? lc.sigma_mps : lc.sigma_water_mps;
  const MeasurementModel<3> m =
      body_velocity_model(x_, Vector3d(s.v_longitudinal_mps, s.v_transverse_mps, 0.0), lc.lever_arm_b_m,
                          last_gyro_raw_, Vector3d::Constant(sigma));
  if (lc.use_transverse) return update<2>(select_rows<2>(m, std::array<int, 2>{0, 1}), gate_log2_, st, s.t_ns);
  return update<1>(select_rows<1>(m, std::array<int, 1>{0}), gate_log1_, st, s.t_ns);
}

template <int N>
UpdateResult ErrorStateEkf<N>::fuse_hull_constraints_now() {
  const HullConstraintConfig& hc = cfg_.hull;
  AidStatus& st = health_.hull;
  ++st.received;
  st.last_received_ns = x_.kin.t_ns;
  const MeasurementModel<3> m =
      body_velocity_model(x_, Vector3d::Zero(), hc.reference_point_b_m, last_gyro_raw_,
                          Vector3d(1.0, hc.sigma_lateral_mps, hc.sigma_vertical_mps));
  if (hc.lateral && hc.vertical) {
    return update<2>(select_rows<2>(m, std::array<int, 2>{1, 2}), gate_hull2_, st, x_.kin.t_ns);
  }
  if (hc.lateral) return update<1>(select_rows<1>(m, std::array<int, 1>{1}), gate_hull1_, st, x_.kin.t_ns);
  if (hc.vertical) return update<1>(select_rows<1>(m, std::array<int, 1>{2}), gate_hull1_, st, x_.kin.t_ns);
  ++st.rejected_other;
  return UpdateResult::kNotUsed;
}

template <int N>
UpdateResult ErrorStateEkf<N>::fuse_height_now(const HeightSample& s) {
  AidStatus& st = health_.height;
  ++st.received;
  if (!cfg_.height.enabled) {
    ++st.rejected_other;
    return UpdateResult::kNotUsed;
  }
  if (!std::isfinite(s.h_m) || !(s.sigma_m > 0.0) || !std::isfinite(s.sigma_m) || !finite3(s.lever_b_m) ||
      s.h_m < cfg_.sanity.min_height_m || s.h_m > cfg_.sanity.max_height_m) {
    ++st.rejected_invalid;
    mark_event(ev_meas_invalid_);
    return UpdateResult::kRejectedInvalid;
  }
  st.last_received_ns = s.t_ns;
  return update<1>(height_model(x_, s.h_m, s.lever_b_m, s.sigma_m), gate_height_, st, s.t_ns);
}

// -------------------------------------------------------------------------------------------------------------
// Output
// -------------------------------------------------------------------------------------------------------------

template <int N>
bool ErrorStateEkf<N>::recent(TimeNs when) const {
  return when != kNever && static_cast<double>(x_.kin.t_ns - when) <= kAlertEventHoldS * 1e9;
}

template <int N>
FilterMode ErrorStateEkf<N>::current_mode() const {
  if (!initialized_) return FilterMode::kUninitialized;
  const TimeNs now = x_.kin.t_ns;
  auto within = [now](TimeNs t, double s) { return t != kNever && static_cast<double>(now - t) <= s * 1e9; };
  if (within(health_.gnss_position.last_fused_ns, cfg_.health.gnss_aided_timeout_s)) return FilterMode::kGnssAided;
  if (within(health_.heading.last_fused_ns, cfg_.health.heading_aided_timeout_s)) return FilterMode::kHeadingCoasting;
  return FilterMode::kFreeInertial;
}

template <int N>
std::uint32_t ErrorStateEkf<N>::current_alerts() const {
  if (!initialized_) return 0;
  std::uint32_t a = 0;
  const TimeNs now = x_.kin.t_ns;
  auto silent_for = [&](TimeNs last, double s) {
    const TimeNs ref = last == kNever ? init_time_ns_ : last;
    return static_cast<double>(now - ref) > s * 1e9;
  };
  const HealthConfig& hc = cfg_.health;
  if (cfg_.gnss.enabled && silent_for(health_.gnss_position.last_received_ns, hc.gnss_missing_alert_s)) {
    a |= alert::kGnssMissing;
  }
  if (cfg_.heading.enabled && silent_for(health_.heading.last_received_ns, hc.heading_missing_alert_s)) {
    a |= alert::kHeadingMissing;
  }
  if (cfg_.speed_log.enabled && health_.speed_log.last_received_ns != kNever &&
      silent_for(health_.speed_log.last_received_ns, hc.speed_log_missing_alert_s)) {
    a |= alert::kSpeedLogMissing;
  }
  if (health_.gnss_position.consecutive_rejections > 0) a |= alert::kGnssRejected;
  if (gnss_inconsistent_) a |= alert::kGnssInconsistent;
  if (gnss_spoof_suspected_) a |= alert::kGnssSpoofSuspected;
  if (recent(ev_gnss_reset_)) a |= alert::kGnssReset;
  if (health_.heading.consecutive_rejections > 0) a |= alert::kHeadingRejected;
  if (heading_stale_) a |= alert::kHeadingStale;
  if (recent(ev_imu_rejected_)) a |= alert::kImuRejected;
  if (recent(ev_imu_gap_)) a |= alert::kImuGap;
  if (recent(ev_imu_failure_)) a |= alert::kImuFailure;
  if (recent(ev_cov_repair_)) a |= alert::kCovarianceRepaired;
  if (recent(ev_meas_invalid_)) a |= alert::kMeasurementRejected;
  if (recent(ev_imu_saturated_)) a |= alert::kImuSaturated;
  return a;
}

template <int N>
HealthReport ErrorStateEkf<N>::health() const {
  HealthReport h = health_;
  h.mode = current_mode();
  h.alerts = current_alerts();
  return h;
}

template <int N>
NavSolution ErrorStateEkf<N>::coasted_solution(TimeNs t_ns) const {
  NavSolution s = solution();
  const double T = to_seconds(t_ns - x_.kin.t_ns);
  s.alerts |= alert::kImuMissing;
  s.health.alerts = s.alerts;
  s.valid = false;
  if (!initialized_ || !(T > 0.0)) return s;
  // NOTE(ekf): what coast_over_gap does at the end of an IMU failure, on copies: the position moves on at the
  // last velocity, P is coasted with the IMU noise model. That P does not contain the ship's own acceleration
  // over the interval (a turn at 5 m/s and 1 deg/s: 0.09 m/s^2, 4 m after 10 s), which is one reason the
  // solution is published invalid; it is the best position there is, and a display sees the engine alive and
  // why it has no IMU solution.
  Mat F = Mat::Zero(), Qc = Mat::Zero(), Phi = Mat::Zero(), Qd = Mat::Zero();
  int steps = 1;
  coast_transition(T, F, Qc, Phi, Qd, steps);
  Mat P = P_;
  for (int i = 0; i < steps; ++i) P = (Phi * P * Phi.transpose() + Qd).eval();
  s.t_ns = t_ns;
  s.state.kin.t_ns = t_ns;
  s.state.kin.pos = position_inject(x_.kin.pos, x_.kin.v_n * T);
  const Vec sd = P.diagonal().cwiseMax(0.0).cwiseSqrt();
  s.sigma_pos_ned_m = sd.template segment<3>(kPos.idx);
  s.sigma_vel_ned_mps = sd.template segment<3>(kVel.idx);
  s.sigma_att_ned_rad = sd.template segment<3>(kAtt.idx);
  const Matrix3d J = euler_jacobian(x_.kin.q_nb.toRotationMatrix());
  const Matrix3d Prpy = J * P.template block<3, 3>(kAtt.idx, kAtt.idx) * J.transpose();
  s.sigma_rpy_rad = Prpy.diagonal().cwiseMax(0.0).cwiseSqrt();
  return s;
}

template <int N>
NavSolution ErrorStateEkf<N>::solution() const {
  NavSolution s;
  s.t_ns = x_.kin.t_ns;
  s.state = x_.nav_state();
  s.rpy = rot::quat_to_euler(x_.kin.q_nb);
  const Vec sd = P_.diagonal().cwiseMax(0.0).cwiseSqrt();
  s.sigma_pos_ned_m = sd.template segment<3>(kPos.idx);
  s.sigma_vel_ned_mps = sd.template segment<3>(kVel.idx);
  s.sigma_att_ned_rad = sd.template segment<3>(kAtt.idx);
  s.sigma_gyro_bias_radps = sd.template segment<3>(kGyroBias.idx);
  s.sigma_accel_bias_mps2 = sd.template segment<3>(kAccelBias.idx);
  const Matrix3d J = euler_jacobian(x_.kin.q_nb.toRotationMatrix());
  const Matrix3d Prpy = J * P_.template block<3, 3>(kAtt.idx, kAtt.idx) * J.transpose();
  s.sigma_rpy_rad = Prpy.diagonal().cwiseMax(0.0).cwiseSqrt();
  if constexpr (Layout::kHasScaleFactors) {
    s.has_scale_factors = true;
    s.gyro_scale = x_.gyro_scale_b;
    s.accel_scale = x_.accel_scale_b;
    s.sigma_gyro_scale = sd.template segment<3>(kGyroScale.idx);
    s.sigma_accel_scale = sd.template segment<3>(kAccelScale.idx);
  }
  s.health = health();
  s.mode = s.health.mode;
  s.alerts = s.health.alerts;
  const bool imu_failed_recently =
      ev_imu_failure_ != kNever && static_cast<double>(x_.kin.t_ns - ev_imu_failure_) < kImuFailureInvalidS * 1e9;
  s.valid = initialized_ && P_.allFinite() && !imu_failed_recently;
  return s;
}

}  // namespace shipnav::filters

#include "filters/alignment.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "filters/error_state.hpp"
#include "filters/imu_saturation.hpp"
#include "nav/earth.hpp"
#include "nav/rotation.hpp"

namespace shipnav::filters {

namespace {
constexpr double kMaxLevellingGapS = 0.5;  // an IMU gap longer than this restarts the levelling average [s]
}  // namespace

const char* to_string(RollPitchSource s) {
  switch (s) {
    case RollPitchSource::kLevel: return "level";
    case RollPitchSource::kGiven: return "given";
    case RollPitchSource::kAveragedSpecificForce: return "averaged_specific_force";
  }
  return "unknown";
}

std::string AlignmentConfig::validate() const {
  if (!std::isfinite(roll_rad) || std::fabs(roll_rad) > 0.5 * M_PI) return "alignment.roll_rad must be in [-pi/2, pi/2]";
  if (!std::isfinite(pitch_rad) || std::fabs(pitch_rad) > 0.5 * M_PI) {
    return "alignment.pitch_rad must be in [-pi/2, pi/2]";
  }
  if (!(averaging_window_s >= 0.0) || !std::isfinite(averaging_window_s)) {
    return "alignment.averaging_window_s must be >= 0";
  }
  if (!(max_aid_age_s > 0.0) || !std::isfinite(max_aid_age_s)) return "alignment.max_aid_age_s must be > 0";
  if (!(velocity_from_fixes_max_dt_s > 0.0)) return "alignment.velocity_from_fixes_max_dt_s must be > 0";
  if (!gyro_bias_b.allFinite()) return "alignment.gyro_bias_b must be finite";
  if (!accel_bias_b.allFinite()) return "alignment.accel_bias_b must be finite";
  if (!(leveling_sigma_rad > 0.0)) return "alignment.leveling_sigma_rad must be > 0";
  if (!(unknown_velocity_sigma_mps > 0.0)) return "alignment.unknown_velocity_sigma_mps must be > 0";
  if (!(differenced_velocity_sigma_mps > 0.0)) return "alignment.differenced_velocity_sigma_mps must be > 0";
  return {};
}

MovingAligner::MovingAligner(const EkfConfig& ekf, const AlignmentConfig& cfg) : ekf_(ekf), cfg_(cfg) {
  std::string e = ekf.validate();
  if (!e.empty()) throw std::invalid_argument("EkfConfig: " + e);
  e = cfg.validate();
  if (!e.empty()) throw std::invalid_argument(e);
}

void MovingAligner::push(const ImuSample& s) {
  if (!s.gyro.allFinite() || !s.accel.allFinite()) return;
  if (have_imu_ && s.t_ns <= last_imu_ns_) return;
  Eigen::Vector3d f = s.accel;
  Eigen::Vector3d w = s.gyro;
  if (s.kind == ImuKind::kIncrement) {
    if (s.dt_ns <= 0) return;
    f /= to_seconds(s.dt_ns);
    w /= to_seconds(s.dt_ns);
  }
  if (f.norm() > ekf_.sanity.max_accel_mps2 || s.gyro.norm() > ekf_.sanity.max_gyro_radps * 10.0) return;
  if (imu_saturated(s, ekf_.sanity)) return;  // clipped: as the filter does (filters/imu_saturation.hpp)
  if (!have_imu_) {
    first_imu_ns_ = s.t_ns;
  } else {
    // C_rb(t) = C_rb(t-dt) exp(omega dt): the rate over the interval ending at this sample (trapezoid not
    // needed: 1/2 omega^2 dt^2 terms are far below the wave error being removed).
    const double dt = to_seconds(s.t_ns - last_imu_ns_);
    q_rb_ = (q_rb_ * rot::rotvec_to_quat((w - cfg_.gyro_bias_b) * dt)).normalized();
    if (dt > kMaxLevellingGapS) {
      // The rotation over a gap is unknown: what was averaged before it is in another frame. Start again.
      forces_.clear();
      force_sum_r_.setZero();
      velocities_.clear();
      first_imu_ns_ = s.t_ns;
    }
  }
  have_imu_ = true;
  last_gyro_radps_ = w;
  last_imu_ns_ = s.t_ns;
  const Eigen::Vector3d f_r = q_rb_ * f;
  forces_.push_back({s.t_ns, f_r});
  force_sum_r_ += f_r;
  while (!forces_.empty() && to_seconds(s.t_ns - forces_.front().t_ns) > cfg_.averaging_window_s) {
    force_sum_r_ -= forces_.front().f_r;
    forces_.pop_front();
  }
  while (!velocities_.empty() && to_seconds(s.t_ns - velocities_.front().t_ns) > cfg_.averaging_window_s) {
    velocities_.pop_front();
  }
}

void MovingAligner::push(const GnssFix& fix) {
  if (!std::isfinite(fix.lat_rad) || !std::isfinite(fix.lon_rad) || !std::isfinite(fix.h_m)) return;
  if (std::fabs(fix.lat_rad) > 0.5 * M_PI || fix.quality == GnssQuality::kInvalid ||
      fix.quality == GnssQuality::kDeadReckoning || fix.quality == GnssQuality::kManual) {
    return;
  }
  if (fix_ && fix.t_ns <= fix_->t_ns) return;
  prev_fix_ = fix_;
  fix_ = fix;
  gyro_at_fix_radps_ = last_gyro_radps_;
  if (fix.has_velocity && fix.v_n_mps.allFinite()) {
    velocities_.push_back(
        {fix.t_ns, fix.v_n_mps, (last_gyro_radps_ - cfg_.gyro_bias_b).cross(ekf_.gnss.lever_arm_b_m), q_rb_});
  }
}

void MovingAligner::push(const HeadingSample& h) {
  if (!h.valid || !std::isfinite(h.heading_rad)) return;
  if (h.source == HeadingSource::kMagnetic && !ekf_.heading.accept_magnetic) return;
  if (heading_ && h.t_ns <= heading_->t_ns) return;
  heading_ = h;
}

bool MovingAligner::ready() const { return result().has_value(); }

std::string MovingAligner::status() const {
  if (!have_imu_) return "waiting for IMU";
  if (cfg_.roll_pitch == RollPitchSource::kAveragedSpecificForce &&
      to_seconds(last_imu_ns_ - first_imu_ns_) < cfg_.averaging_window_s) {
    return "averaging specific force";
  }
  const double max_age = cfg_.max_aid_age_s;
  if (!fix_ || std::fabs(to_seconds(last_imu_ns_ - fix_->t_ns)) > max_age) return "waiting for GNSS";
  if (ekf_.heading.enabled && (!heading_ || std::fabs(to_seconds(last_imu_ns_ - heading_->t_ns)) > max_age)) {
    return "waiting for heading";
  }
  return "ready";
}

std::optional<AlignmentResult> MovingAligner::result() const {
  if (status() != "ready") return std::nullopt;
  AlignmentResult r;
  r.sigmas = ekf_.initial;
  // Roll and pitch.
  rot::Euler e;
  if (cfg_.roll_pitch == RollPitchSource::kGiven) {
    e.roll_rad = cfg_.roll_rad;
    e.pitch_rad = cfg_.pitch_rad;
  } else if (cfg_.roll_pitch == RollPitchSource::kAveragedSpecificForce) {
    // f_b = C_bn (a_n - g_n): the window mean in the reference frame, rotated to the latest body frame, minus
    // the accelerometer bias estimate; roll = atan2(-f_y, -f_z), pitch = atan2(f_x, sqrt(f_y^2 + f_z^2))
    // (Groves (5.101)) of -C_bn g_n. The bias is constant in the body, so it is removed after the rotation back.
    const Eigen::Vector3d f_mean_b =
        q_rb_.conjugate() * (force_sum_r_ / static_cast<double>(forces_.size())) - cfg_.accel_bias_b;
    e.roll_rad = std::atan2(-f_mean_b.y(), -f_mean_b.z());
    e.pitch_rad = std::atan2(f_mean_b.x(), std::hypot(f_mean_b.y(), f_mean_b.z()));
    // The ship's mean acceleration over the window (turns: ~0.1 m/s^2 is 0.6 deg of tilt), from the first and
    // last GNSS velocity in it with the antenna's rotation velocity C_nb (omega x l) removed (Groves (14.110);
    // C_nb at each fix from this first attitude, the gyrocompass heading and the gyro rotation since), in the
    // body with the same attitude; one re-leveling with it removed is enough (its attitude error is second order).
    if (velocities_.size() >= 2) {
      const double span = to_seconds(velocities_.back().t_ns - velocities_.front().t_ns);
      if (span >= 0.5 * cfg_.averaging_window_s) {
        rot::Euler e1 = e;
        e1.yaw_rad = (ekf_.heading.enabled && heading_) ? heading_->heading_rad : 0.0;
        const Eigen::Quaterniond q_nb = rot::euler_to_quat(e1);
        const auto imu_velocity = [&](const VelocitySample& v) {
          const Eigen::Quaterniond q_nb_fix = q_nb * (q_rb_.conjugate() * v.q_rb);
          return Eigen::Vector3d(v.v_ant_n - q_nb_fix * v.lever_v_b);
        };
        const Eigen::Vector3d a_n = (imu_velocity(velocities_.back()) - imu_velocity(velocities_.front())) / span;
        const Eigen::Vector3d g_b = f_mean_b - q_nb.conjugate() * a_n;  // = -C_bn g_n
        e.roll_rad = std::atan2(-g_b.y(), -g_b.z());
        e.pitch_rad = std::atan2(g_b.x(), std::hypot(g_b.y(), g_b.z()));
      }
    }
    r.sigmas.att_ned_rad.x() = std::max(r.sigmas.att_ned_rad.x(), cfg_.leveling_sigma_rad);
    r.sigmas.att_ned_rad.y() = std::max(r.sigmas.att_ned_rad.y(), cfg_.leveling_sigma_rad);
  }
  // Heading from the gyrocompass (or 0 with a wide sigma when heading aiding is disabled).
  if (ekf_.heading.enabled && heading_) {
    e.yaw_rad = rot::wrap_pi(heading_->heading_rad);
    r.sigmas.att_ned_rad.z() = std::max(r.sigmas.att_ned_rad.z(), ekf_.heading.sigma_rad);
  } else {
    e.yaw_rad = 0.0;
    r.sigmas.att_ned_rad.z() = M_PI;
  }
  const Eigen::Quaterniond q = rot::euler_to_quat(e);
  const Eigen::Matrix3d C = q.toRotationMatrix();
  const Eigen::Vector3d lever = ekf_.gnss.lever_arm_b_m;

  // Velocity of the IMU: GNSS velocity minus the lever-arm rotation term (Groves (14.110) inverted:
  // v = v_ant - C (omega x l) + omega_ie x (C l), with the gyro rate when the fix arrived; a rolling ship with a
  // 10 m mast has ~0.5 m/s there), else the difference of the last two fixes (the rotation term then averages
  // over the interval: wider sigma), else unknown.
  Eigen::Vector3d v_n = Eigen::Vector3d::Zero();
  if (fix_->has_velocity && fix_->v_n_mps.allFinite()) {
    const Eigen::Vector3d w = gyro_at_fix_radps_ - cfg_.gyro_bias_b;
    const Eigen::Vector3d w_ie = wgs84::earth_rate_n(fix_->lat_rad);
    v_n = fix_->v_n_mps - C * w.cross(lever) + w_ie.cross(C * lever);
    r.velocity_from_gnss = true;
    // A fix without a vertical velocity (NMEA) says v_D = 0: the heave and the mast's rotation make it
    // wrong by up to a few dm/s.
    if (!fix_->has_vertical_velocity) {
      r.sigmas.vel_ned_mps.z() = std::max(r.sigmas.vel_ned_mps.z(), cfg_.differenced_velocity_sigma_mps);
    }
  } else if (prev_fix_ && to_seconds(fix_->t_ns - prev_fix_->t_ns) <= cfg_.velocity_from_fixes_max_dt_s) {
    const Geodetic a{prev_fix_->lat_rad, prev_fix_->lon_rad, prev_fix_->h_m};
    const Geodetic b{fix_->lat_rad, fix_->lon_rad, fix_->h_m};
    v_n = wgs84::geodetic_to_ned(b, a) / to_seconds(fix_->t_ns - prev_fix_->t_ns);
    r.velocity_from_gnss = true;
    r.sigmas.vel_ned_mps = r.sigmas.vel_ned_mps.cwiseMax(cfg_.differenced_velocity_sigma_mps);
  } else {
    r.sigmas.vel_ned_mps = r.sigmas.vel_ned_mps.cwiseMax(cfg_.unknown_velocity_sigma_mps);
  }
  // Position of the IMU at the alignment time: antenna - C l, moved with the velocity from the fix time.
  const Geodetic antenna{fix_->lat_rad, fix_->lon_rad, fix_->h_m};
  const double dt = to_seconds(last_imu_ns_ - fix_->t_ns);
  const Geodetic pos = position_inject(antenna, -(C * lever) + v_n * dt);
  if ((fix_->sigma_pos_ned_m.array() > 0.0).all()) {
    r.sigmas.pos_ned_m = r.sigmas.pos_ned_m.cwiseMax(fix_->sigma_pos_ned_m);
  }
  r.sigmas.antenna_lever_b_m = lever;  // position from the antenna: correlated with the attitude error
  r.state.kin.t_ns = last_imu_ns_;
  r.state.kin.pos = pos;
  r.state.kin.v_n = v_n;
  r.state.kin.q_nb = q;
  r.state.gyro_bias_b = cfg_.gyro_bias_b;
  r.state.accel_bias_b = cfg_.accel_bias_b;
  return r;
}

}  // namespace shipnav::filters

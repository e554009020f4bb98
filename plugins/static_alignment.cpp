#include <algorithm>
#include <array>
#include <cstdio>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "nav/earth.hpp"
#include "nav/rotation.hpp"
#include "plugins/strategies.hpp"
#include "plugins/strategy_common.hpp"

namespace shipnav::plugins {

namespace {

constexpr double kDegToRad = 0.017453292519943295;

bool in_window(TimeNs t, const init::InitWindow& w) {
  return w.end_ns > w.start_ns ? (t >= w.start_ns && t < w.end_ns) : true;
}

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

}  // namespace

std::unique_ptr<init::BiasInitializer> StaticStrategy::from_params(const init::StrategyParams& params) {
  StaticOptions o;
  o.block_s = params.number("block_s", o.block_s, 0.01, 600.0);
  o.max_gyro_std_radps = params.number("max_gyro_std_dps", o.max_gyro_std_radps / kDegToRad, 0.0, 100.0) * kDegToRad;
  o.max_accel_std_mps2 = params.number("max_accel_std_mps2", o.max_accel_std_mps2, 0.0, 100.0);
  o.max_gnss_speed_mps = params.number("max_gnss_speed_mps", o.max_gnss_speed_mps, 0.0, 100.0);
  o.max_gnss_spread_m = params.number("max_gnss_spread_m", o.max_gnss_spread_m, 0.0, 1e5);
  o.min_duration_s = params.number("min_duration_s", o.min_duration_s, 0.0, 1e6);
  o.tilt_sigma_rad = params.number("tilt_sigma_deg", o.tilt_sigma_rad / kDegToRad, 0.0, 90.0) * kDegToRad;
  o.heading_sigma_rad = params.number("heading_sigma_deg", o.heading_sigma_rad / kDegToRad, 0.0, 180.0) * kDegToRad;
  params.require_all_used("static", {"block_s", "max_gyro_std_dps", "max_accel_std_mps2", "max_gnss_speed_mps",
                                     "max_gnss_spread_m", "min_duration_s", "tilt_sigma_deg", "heading_sigma_deg"});
  return std::make_unique<StaticStrategy>(o);
}

init::BiasEstimate StaticStrategy::estimate(const init::StrategyContext& context) const {
  if (context.window == nullptr) throw std::invalid_argument("static: no initialization window was given");
  const init::InitWindow& w = *context.window;

  // IMU as rates (increments divided by their interval).
  std::vector<TimeNs> t;
  std::array<std::vector<double>, 6> x;  // gyro x y z, accel x y z
  for (std::size_t i = 0; i < w.imu.size; ++i) {
    const ImuSample& s = w.imu[i];
    if (!in_window(s.t_ns, w)) continue;
    Eigen::Vector3d g = s.gyro, f = s.accel;
    if (s.kind == ImuKind::kIncrement) {
      if (s.dt_ns <= 0) {
        throw std::invalid_argument("static: IMU increment sample " + std::to_string(i) + " has dt_ns <= 0");
      }
      g /= to_seconds(s.dt_ns);
      f /= to_seconds(s.dt_ns);
    }
    if (!g.allFinite() || !f.allFinite()) {
      throw std::invalid_argument("static: IMU sample " + std::to_string(i) + " is not finite");
    }
    if (!t.empty() && s.t_ns <= t.back()) {
      throw std::invalid_argument("static: IMU time stamps do not increase at sample " + std::to_string(i));
    }
    t.push_back(s.t_ns);
    for (int k = 0; k < 3; ++k) {
      x[static_cast<std::size_t>(k)].push_back(g[k]);
      x[static_cast<std::size_t>(k) + 3].push_back(f[k]);
    }
  }
  if (t.size() < 2) throw std::invalid_argument("static: fewer than two IMU samples in the window");
  const double duration_s = to_seconds(t.back() - t.front());
  if (duration_s < opt_.min_duration_s) {
    throw std::invalid_argument("static: the window has " + fmt(duration_s) + " s of IMU data; at least " +
                                fmt(opt_.min_duration_s) + " s (init.params.min_duration_s) are needed");
  }

  // Stillness: the spread of block means (white noise averaged down by the block, motion is not).
  const auto block_ns = from_seconds(opt_.block_s);
  std::array<std::vector<double>, 6> blocks;
  {
    std::size_t i0 = 0;
    for (;;) {
      std::size_t i1 = i0;
      while (i1 < t.size() && t[i1] - t[i0] < block_ns) ++i1;
      if (i1 == t.size()) break;  // the last, partial block is not used
      for (std::size_t k = 0; k < 6; ++k) blocks[k].push_back(accurate_mean(x[k].data() + i0, i1 - i0));
      i0 = i1;
    }
  }
  std::vector<std::string> moving;
  Eigen::Matrix<double, 6, 1> block_std = Eigen::Matrix<double, 6, 1>::Zero();
  if (blocks[0].size() >= 2) {
    for (std::size_t k = 0; k < 6; ++k) {
      const double m = accurate_mean(blocks[k]);
      double ss = 0.0;
      for (double v : blocks[k]) ss += (v - m) * (v - m);
      block_std[static_cast<Eigen::Index>(k)] = std::sqrt(ss / static_cast<double>(blocks[k].size() - 1));
    }
  }
  const double gyro_std = block_std.head<3>().maxCoeff(), accel_std = block_std.tail<3>().maxCoeff();
  if (gyro_std > opt_.max_gyro_std_radps) {
    moving.push_back("the " + fmt(opt_.block_s) + " s mean angular rate varies by " + fmt(gyro_std / kDegToRad) +
                     " deg/s (1-sigma) > max_gyro_std_dps " + fmt(opt_.max_gyro_std_radps / kDegToRad));
  }
  if (accel_std > opt_.max_accel_std_mps2) {
    moving.push_back("the " + fmt(opt_.block_s) + " s mean specific force varies by " + fmt(accel_std) +
                     " m/s^2 (1-sigma) > max_accel_std_mps2 " + fmt(opt_.max_accel_std_mps2));
  }

  // GNSS: position (mean of the fixes) and the stillness of the antenna.
  std::vector<const GnssFix*> fixes;
  for (std::size_t i = 0; i < w.gnss.size; ++i) {
    const GnssFix& f = w.gnss[i];
    if (f.quality == GnssQuality::kInvalid || f.quality == GnssQuality::kDeadReckoning) continue;
    if (!std::isfinite(f.lat_rad) || !std::isfinite(f.lon_rad) || !std::isfinite(f.h_m)) continue;
    if (in_window(f.t_ns, w)) fixes.push_back(&f);
  }
  if (fixes.empty()) throw std::invalid_argument("static: no valid GNSS fix in the window (needed for latitude / height)");
  Geodetic mean_pos{0.0, 0.0, 0.0};
  for (const GnssFix* f : fixes) {
    mean_pos.lat_rad += f->lat_rad;
    mean_pos.lon_rad += f->lon_rad;
    mean_pos.h_m += f->h_m;
  }
  const double nf = static_cast<double>(fixes.size());
  mean_pos.lat_rad /= nf;
  mean_pos.lon_rad /= nf;
  mean_pos.h_m /= nf;
  double max_speed = 0.0, max_spread = 0.0;
  for (std::size_t i = 0; i < fixes.size(); ++i) {
    const GnssFix& f = *fixes[i];
    Geodetic p{f.lat_rad, f.lon_rad, f.h_m};
    max_spread = std::max(max_spread, wgs84::geodetic_delta_ned_approx(p, mean_pos).head<2>().norm());
    if (f.has_velocity && f.v_n_mps.allFinite()) max_speed = std::max(max_speed, f.v_n_mps.head<2>().norm());
    if (!f.has_velocity && i > 0 && f.t_ns > fixes[i - 1]->t_ns) {
      const GnssFix& g = *fixes[i - 1];
      const double dt = to_seconds(f.t_ns - g.t_ns);
      const double d = wgs84::geodetic_delta_ned_approx(p, Geodetic{g.lat_rad, g.lon_rad, g.h_m}).head<2>().norm();
      if (dt >= 1.0) max_speed = std::max(max_speed, d / dt);  // >= 1 s: the fix noise does not dominate
    }
  }
  if (max_speed > opt_.max_gnss_speed_mps) {
    moving.push_back("GNSS speed reaches " + fmt(max_speed) + " m/s > max_gnss_speed_mps " +
                     fmt(opt_.max_gnss_speed_mps));
  }
  if (max_spread > opt_.max_gnss_spread_m) {
    moving.push_back("GNSS fixes spread " + fmt(max_spread) + " m from their mean > max_gnss_spread_m " +
                     fmt(opt_.max_gnss_spread_m));
  }
  if (!moving.empty()) {
    std::string msg = "static: the ship is not still in the window (";
    for (std::size_t i = 0; i < moving.size(); ++i) msg += (i ? "; " : "") + moving[i];
    throw std::invalid_argument(msg + "); use a moving-ship strategy (e.g. butterworth) or a moored window");
  }

  // Heading: circular mean of the valid true headings in the window.
  double hs = 0.0, hc = 0.0;
  std::size_t nh = 0;
  for (std::size_t i = 0; i < w.heading.size; ++i) {
    const HeadingSample& h = w.heading[i];
    if (!h.valid || h.source == HeadingSource::kMagnetic || !std::isfinite(h.heading_rad) || !in_window(h.t_ns, w)) {
      continue;
    }
    hs += std::sin(h.heading_rad);
    hc += std::cos(h.heading_rad);
    ++nh;
  }
  if (nh == 0) throw std::invalid_argument("static: no valid true heading (gyrocompass) in the window");
  const double heading = std::atan2(hs, hc);

  // Coarse alignment, Groves 2nd ed. section 5.6.2: levelling from the mean specific force, eq. (5.101).
  Eigen::Vector3d omega_mean, f_mean;
  for (int k = 0; k < 3; ++k) {
    omega_mean[k] = accurate_mean(x[static_cast<std::size_t>(k)]);
    f_mean[k] = accurate_mean(x[static_cast<std::size_t>(k) + 3]);
  }
  if (!(f_mean.norm() > 1.0)) {
    throw std::invalid_argument("static: the mean specific force is " + fmt(f_mean.norm()) +
                                " m/s^2; expected ~g (check the accelerometer units / axes)");
  }
  rot::Euler att;
  att.roll_rad = std::atan2(-f_mean.y(), -f_mean.z());
  att.pitch_rad = std::atan(f_mean.x() / std::hypot(f_mean.y(), f_mean.z()));
  att.yaw_rad = heading;
  const Eigen::Matrix3d C_nb = rot::euler_to_dcm(att);
  const Eigen::Matrix3d C_bn = C_nb.transpose();
  // IMU position from the antenna mean: r_imu = r_ant - C_nb l_b, so h_imu = h_ant + (C_nb l_b)_D.
  Geodetic imu_pos = mean_pos;
  if (context.ekf != nullptr) imu_pos.h_m += (C_nb * context.ekf->gnss.lever_arm_b_m).z();
  const Eigen::Vector3d g_n = wgs84::gravity_n(imu_pos.lat_rad, imu_pos.h_m);
  const Eigen::Vector3d omega_ie_n = wgs84::earth_rate_n(imu_pos.lat_rad);  // Groves eq. (5.41)

  init::BiasEstimate e;
  // At rest: omega_ib_b = C_bn omega_ie_n and f_b = -C_bn g_n (Groves eq. 5.100); the bias is the rest.
  e.bias.head<3>() = omega_mean - C_bn * omega_ie_n;
  e.bias.tail<3>() = f_mean - C_bn * (-g_n);
  // Sigma: zero-frequency noise of each mean (batch means), and for the gyros the Earth-rate projection
  // error of the attitude: |delta x omega_ie| <= omega_ie * delta for a tilt / heading error delta.
  const double we = wgs84::kEarthRate_radps;
  const double att_term = std::hypot(we * opt_.tilt_sigma_rad, we * std::cos(imu_pos.lat_rad) * opt_.heading_sigma_rad);
  for (std::size_t k = 0; k < 6; ++k) {
    const double s = batch_mean_sigma(x[k]);
    e.sigma[static_cast<Eigen::Index>(k)] = k < 3 ? std::hypot(s, att_term) : s;
  }
  e.observable[3] = false;
  e.observable[4] = false;
  e.warnings.push_back("static: accel_x / accel_y are absorbed by the levelling (tilt = b / g, Groves 5.6.2); "
                       "they are not observable while moored");
  e.diagnostics["static.duration_s"] = duration_s;
  e.diagnostics["static.roll_deg"] = att.roll_rad / kDegToRad;
  e.diagnostics["static.pitch_deg"] = att.pitch_rad / kDegToRad;
  e.diagnostics["static.heading_deg"] = heading / kDegToRad;
  e.diagnostics["static.gyro_block_std_dps"] = gyro_std / kDegToRad;
  e.diagnostics["static.accel_block_std_mps2"] = accel_std;
  e.diagnostics["static.gnss_max_speed_mps"] = max_speed;
  e.diagnostics["static.gnss_spread_m"] = max_spread;
  return e;
}

}  // namespace shipnav::plugins

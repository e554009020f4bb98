#pragma once
// Shared by the tests/dds tests: distinctive inputs, DDS configs that stay on this host (SHM or 127.0.0.1
// UDP, builtin transports off), and field-by-field checks of the JSON form of every message against the
// engine data it was made from.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <thread>

#include "filters/nav_solution.hpp"
#include "init/bias_initializer.hpp"
#include "io/dds/dds_sink.hpp"
#include "io/dds/ros_conventions.hpp"
#include "io/dds_config.hpp"
#include "nav/earth.hpp"

namespace shipnav::dds_test {

// Domain ids of the DDS tests (each test its own, ctest runs them in parallel):
//   pubsub_test 101-109, twoproc_test 110-119, security_test 120-129, run_publish_test 130-132,
//   dds_bench 140-149.

inline io::DdsConfig make_config(int domain, io::DdsTransport transport = io::DdsTransport::kShm) {
  io::DdsConfig c;
  c.enabled = true;
  c.domain_id = domain;
  c.transport = transport;
  c.interfaces = {"127.0.0.1"};
  c.initial_peers = {"127.0.0.1"};
  // Tests count samples: no rate limits unless a test sets one.
  for (auto* t : {&c.nav_state, &c.init_report, &c.health, &c.navsatfix, &c.imu, &c.odometry}) {
    t->max_rate_hz = 0.0;
    t->history_depth = std::max(t->history_depth, 1);
  }
  return c;
}

inline void fill_aid(filters::AidStatus& a, double k) {
  a.received = static_cast<std::uint64_t>(100 * k);
  a.fused = static_cast<std::uint64_t>(90 * k);
  a.rejected_gate = static_cast<std::uint64_t>(3 * k);
  a.rejected_invalid = static_cast<std::uint64_t>(2 * k);
  a.rejected_time = static_cast<std::uint64_t>(k);
  a.rejected_other = 7;
  a.consecutive_rejections = static_cast<int>(k);
  a.last_dof = 3;
  a.last_test_ratio = 0.25 * k;
  a.last_nis = 1.5 * k;
  a.last_innovation = Eigen::Vector3d(0.1, -0.2, 0.3) * k;
  a.last_innovation_sigma = Eigen::Vector3d(0.01, 0.02, 0.03) * k;
  a.last_received_ns = 1'700'000'000'000'000'000 + static_cast<TimeNs>(k);
  a.last_fused_ns = 1'700'000'000'000'000'001;
  a.last_rejected_ns = filters::kNever;
}

/// A solution whose every field has a distinct, non-round value (so a swapped or dropped field shows).
inline filters::NavSolution make_solution(TimeNs t_ns, double k = 1.0) {
  filters::NavSolution s;
  s.t_ns = t_ns;
  s.valid = true;
  s.state.kin.t_ns = t_ns;
  s.state.kin.pos = {0.6123456789012345 + 1e-7 * k, 2.4123456789012345, 12.345678};
  s.state.kin.v_n = Eigen::Vector3d(5.1 * k, -2.3, 0.07);
  s.state.kin.q_nb = Eigen::Quaterniond(Eigen::AngleAxisd(0.7 * k, Eigen::Vector3d::UnitZ()) *
                                        Eigen::AngleAxisd(0.03, Eigen::Vector3d::UnitY()) *
                                        Eigen::AngleAxisd(-0.05, Eigen::Vector3d::UnitX()));
  s.rpy = {-0.05, 0.03, 0.7 * k};
  s.state.gyro_bias_b = Eigen::Vector3d(1e-5, -2e-5, 3e-6);
  s.state.accel_bias_b = Eigen::Vector3d(2e-3, -1e-3, 4e-4);
  s.sigma_pos_ned_m = Eigen::Vector3d(0.11, 0.12, 0.31);
  s.sigma_vel_ned_mps = Eigen::Vector3d(0.021, 0.022, 0.041);
  s.sigma_att_ned_rad = Eigen::Vector3d(1.1e-3, 1.2e-3, 4.4e-3);
  s.sigma_rpy_rad = Eigen::Vector3d(1.15e-3, 1.16e-3, 4.5e-3);
  s.sigma_gyro_bias_radps = Eigen::Vector3d(1e-6, 2e-6, 3e-6);
  s.sigma_accel_bias_mps2 = Eigen::Vector3d(1e-4, 2e-4, 3e-4);
  s.has_scale_factors = true;
  s.gyro_scale = Eigen::Vector3d(1e-4, -2e-4, 3e-4);
  s.accel_scale = Eigen::Vector3d(-1e-4, 2e-4, -3e-4);
  s.sigma_gyro_scale = Eigen::Vector3d(1e-5, 2e-5, 3e-5);
  s.sigma_accel_scale = Eigen::Vector3d(4e-5, 5e-5, 6e-5);
  s.mode = filters::FilterMode::kHeadingCoasting;
  s.alerts = filters::alert::kGnssMissing | filters::alert::kImuGap;
  s.health.mode = s.mode;
  s.health.alerts = s.alerts;
  fill_aid(s.health.gnss_position, 1.0);
  fill_aid(s.health.gnss_velocity, 2.0);
  fill_aid(s.health.heading, 3.0);
  fill_aid(s.health.speed_log, 4.0);
  fill_aid(s.health.hull, 5.0);
  fill_aid(s.health.height, 6.0);
  s.health.imu.received = 1000;
  s.health.imu.accepted = 990;
  s.health.imu.rejected_nonfinite = 1;
  s.health.imu.rejected_range = 2;
  s.health.imu.rejected_time = 3;
  s.health.imu.rejected_before_init = 4;
  s.health.imu.gaps = 5;
  s.health.imu.failures = 6;
  s.health.imu.last_ns = t_ns - 5;
  s.health.counters = {11, 12, 13, 14, 15, 16, 17};
  return s;
}

inline io::dds::ImuKinematics make_imu() {
  return {Eigen::Vector3d(0.01, -0.02, 0.05), Eigen::Vector3d(0.3, -0.2, -9.79)};
}

inline init::BiasEstimate make_estimate() {
  init::BiasEstimate e;
  e.bias << 1.1e-5, -2.2e-5, 3.3e-6, 4.4e-3, -5.5e-3, 6.6e-4;
  e.sigma << 1e-6, 2e-6, 3e-6, 0.0, 0.0, 6e-5;
  e.observable = {true, true, true, false, false, true};
  e.warnings = {"ncc: boundary hit on gyro_z", "short window"};
  e.diagnostics = {{"ncc.offset_steps", 3.0}, {"window_s", 600.5}};
  return e;
}

/// JSON null (how NaN / Inf travel) as NaN.
inline double num(const nlohmann::json& j) {
  return j.is_null() ? std::numeric_limits<double>::quiet_NaN() : j.get<double>();
}

/// EXPECT equality of doubles where NaN == NaN.
#define SHIPNAV_EXPECT_SAME(a, b)                                              \
  do {                                                                         \
    const double sa_ = (a), sb_ = (b);                                         \
    if (!(std::isnan(sa_) && std::isnan(sb_))) {                               \
      EXPECT_EQ(sa_, sb_) << #a;                                               \
    }                                                                          \
  } while (0)

inline void expect_vec(const nlohmann::json& j, const Eigen::Vector3d& v, const char* what) {
  ASSERT_TRUE(j.is_array()) << what;
  ASSERT_EQ(j.size(), 3u) << what;
  for (int i = 0; i < 3; ++i) EXPECT_EQ(num(j[static_cast<std::size_t>(i)]), v[i]) << what << "[" << i << "]";
}

inline void expect_aid(const nlohmann::json& j, const filters::AidStatus& a, const char* what) {
  SCOPED_TRACE(what);
  EXPECT_EQ(j.at("received").get<std::uint64_t>(), a.received);
  EXPECT_EQ(j.at("fused").get<std::uint64_t>(), a.fused);
  EXPECT_EQ(j.at("rejected_gate").get<std::uint64_t>(), a.rejected_gate);
  EXPECT_EQ(j.at("rejected_invalid").get<std::uint64_t>(), a.rejected_invalid);
  EXPECT_EQ(j.at("rejected_time").get<std::uint64_t>(), a.rejected_time);
  EXPECT_EQ(j.at("rejected_other").get<std::uint64_t>(), a.rejected_other);
  EXPECT_EQ(j.at("consecutive_rejections").get<int>(), a.consecutive_rejections);
  EXPECT_EQ(j.at("last_dof").get<int>(), a.last_dof);
  SHIPNAV_EXPECT_SAME(num(j.at("last_test_ratio")), a.last_test_ratio);
  SHIPNAV_EXPECT_SAME(num(j.at("last_nis")), a.last_nis);
  expect_vec(j.at("last_innovation"), a.last_innovation, "last_innovation");
  expect_vec(j.at("last_innovation_sigma"), a.last_innovation_sigma, "last_innovation_sigma");
  EXPECT_EQ(j.at("last_received_ns").get<std::int64_t>(), a.last_received_ns);
  EXPECT_EQ(j.at("last_fused_ns").get<std::int64_t>(), a.last_fused_ns);
  EXPECT_EQ(j.at("last_rejected_ns").get<std::int64_t>(), a.last_rejected_ns);
}

inline void expect_stamp(const nlohmann::json& stamp, TimeNs t_ns) {
  EXPECT_EQ(stamp.at("sec").get<std::int64_t>(), t_ns / 1000000000);
  EXPECT_EQ(stamp.at("nanosec").get<std::int64_t>(), t_ns % 1000000000);
}

inline void expect_nav_state(const nlohmann::json& d, const filters::NavSolution& s,
                             const io::dds::ImuKinematics* imu, std::uint64_t seq) {
  SCOPED_TRACE("NavState");
  expect_stamp(d.at("stamp"), s.t_ns);
  EXPECT_EQ(d.at("t_ns").get<TimeNs>(), s.t_ns);
  EXPECT_EQ(d.at("seq").get<std::uint64_t>(), seq);
  EXPECT_EQ(d.at("valid").get<bool>(), s.valid);
  EXPECT_EQ(d.at("mode").get<int>(), static_cast<int>(s.mode));
  EXPECT_EQ(d.at("mode_name").get<std::string>(), filters::to_string(s.mode));
  EXPECT_EQ(d.at("alerts").get<std::uint32_t>(), s.alerts);
  EXPECT_EQ(num(d.at("lat_rad")), s.state.kin.pos.lat_rad);
  EXPECT_EQ(num(d.at("lon_rad")), s.state.kin.pos.lon_rad);
  EXPECT_EQ(num(d.at("h_m")), s.state.kin.pos.h_m);
  expect_vec(d.at("v_ned_mps"), s.state.kin.v_n, "v_ned_mps");
  const auto& q = d.at("q_nb_wxyz");
  EXPECT_EQ(num(q[0]), s.state.kin.q_nb.w());
  EXPECT_EQ(num(q[1]), s.state.kin.q_nb.x());
  EXPECT_EQ(num(q[2]), s.state.kin.q_nb.y());
  EXPECT_EQ(num(q[3]), s.state.kin.q_nb.z());
  expect_vec(d.at("rpy_rad"), Eigen::Vector3d(s.rpy.roll_rad, s.rpy.pitch_rad, s.rpy.yaw_rad), "rpy_rad");
  EXPECT_EQ(d.at("imu_valid").get<bool>(), imu != nullptr);
  expect_vec(d.at("omega_ib_b_radps"), imu ? imu->omega_ib_b_radps : Eigen::Vector3d::Zero(), "omega");
  expect_vec(d.at("f_b_mps2"), imu ? imu->f_b_mps2 : Eigen::Vector3d::Zero(), "f_b");
  expect_vec(d.at("sigma_pos_ned_m"), s.sigma_pos_ned_m, "sigma_pos");
  expect_vec(d.at("sigma_vel_ned_mps"), s.sigma_vel_ned_mps, "sigma_vel");
  expect_vec(d.at("sigma_att_ned_rad"), s.sigma_att_ned_rad, "sigma_att");
  expect_vec(d.at("sigma_rpy_rad"), s.sigma_rpy_rad, "sigma_rpy");
  expect_vec(d.at("gyro_bias_radps"), s.state.gyro_bias_b, "gyro_bias");
  expect_vec(d.at("accel_bias_mps2"), s.state.accel_bias_b, "accel_bias");
  expect_vec(d.at("sigma_gyro_bias_radps"), s.sigma_gyro_bias_radps, "sigma_gyro_bias");
  expect_vec(d.at("sigma_accel_bias_mps2"), s.sigma_accel_bias_mps2, "sigma_accel_bias");
  EXPECT_EQ(d.at("has_scale_factors").get<bool>(), s.has_scale_factors);
  expect_vec(d.at("gyro_scale"), s.gyro_scale, "gyro_scale");
  expect_vec(d.at("accel_scale"), s.accel_scale, "accel_scale");
  expect_vec(d.at("sigma_gyro_scale"), s.sigma_gyro_scale, "sigma_gyro_scale");
  expect_vec(d.at("sigma_accel_scale"), s.sigma_accel_scale, "sigma_accel_scale");
  expect_aid(d.at("gnss_position"), s.health.gnss_position, "gnss_position");
  expect_aid(d.at("gnss_velocity"), s.health.gnss_velocity, "gnss_velocity");
  expect_aid(d.at("heading"), s.health.heading, "heading");
  expect_aid(d.at("speed_log"), s.health.speed_log, "speed_log");
}

inline void expect_init_report(const nlohmann::json& d, const std::string& strategy, const init::BiasEstimate& e,
                               TimeNs t_ns, std::uint64_t seq) {
  SCOPED_TRACE("InitReport");
  expect_stamp(d.at("stamp"), t_ns);
  EXPECT_EQ(d.at("t_ns").get<TimeNs>(), t_ns);
  EXPECT_EQ(d.at("seq").get<std::uint64_t>(), seq);
  EXPECT_EQ(d.at("strategy").get<std::string>(), strategy);
  std::uint32_t flags = 0;
  for (std::size_t i = 0; i < init::kAxes; ++i) {
    EXPECT_EQ(num(d.at("bias")[i]), e.bias[static_cast<Eigen::Index>(i)]) << i;
    EXPECT_EQ(num(d.at("sigma")[i]), e.sigma[static_cast<Eigen::Index>(i)]) << i;
    EXPECT_EQ(d.at("observable")[i].get<bool>(), e.observable[i]) << i;
    if (!e.observable[i]) flags |= io::dds::kInitUnobservableAxis;
    if (e.sigma[static_cast<Eigen::Index>(i)] == 0.0) flags |= io::dds::kInitNoUncertainty;
  }
  if (!e.warnings.empty()) flags |= io::dds::kInitWarnings;
  EXPECT_EQ(d.at("quality_flags").get<std::uint32_t>(), flags);
  ASSERT_EQ(d.at("warnings").size(), e.warnings.size());
  for (std::size_t i = 0; i < e.warnings.size(); ++i) EXPECT_EQ(d.at("warnings")[i].get<std::string>(), e.warnings[i]);
  ASSERT_EQ(d.at("diagnostics").size(), e.diagnostics.size());
  for (const auto& [k, v] : e.diagnostics) EXPECT_EQ(num(d.at("diagnostics").at(k)), v) << k;
}

inline void expect_health(const nlohmann::json& d, const filters::HealthReport& h, TimeNs t_ns, std::uint64_t seq,
                          std::uint64_t dropped) {
  SCOPED_TRACE("Health");
  expect_stamp(d.at("stamp"), t_ns);
  EXPECT_EQ(d.at("t_ns").get<TimeNs>(), t_ns);
  EXPECT_EQ(d.at("seq").get<std::uint64_t>(), seq);
  EXPECT_EQ(d.at("mode").get<int>(), static_cast<int>(h.mode));
  EXPECT_EQ(d.at("alerts").get<std::uint32_t>(), h.alerts);
  EXPECT_EQ(d.at("alert_names").get<std::string>(), filters::alerts_to_string(h.alerts));
  expect_aid(d.at("gnss_position"), h.gnss_position, "gnss_position");
  expect_aid(d.at("gnss_velocity"), h.gnss_velocity, "gnss_velocity");
  expect_aid(d.at("heading"), h.heading, "heading");
  expect_aid(d.at("speed_log"), h.speed_log, "speed_log");
  expect_aid(d.at("hull"), h.hull, "hull");
  expect_aid(d.at("height"), h.height, "height");
  const auto& i = d.at("imu");
  EXPECT_EQ(i.at("received").get<std::uint64_t>(), h.imu.received);
  EXPECT_EQ(i.at("accepted").get<std::uint64_t>(), h.imu.accepted);
  EXPECT_EQ(i.at("rejected_nonfinite").get<std::uint64_t>(), h.imu.rejected_nonfinite);
  EXPECT_EQ(i.at("rejected_range").get<std::uint64_t>(), h.imu.rejected_range);
  EXPECT_EQ(i.at("rejected_time").get<std::uint64_t>(), h.imu.rejected_time);
  EXPECT_EQ(i.at("rejected_before_init").get<std::uint64_t>(), h.imu.rejected_before_init);
  EXPECT_EQ(i.at("gaps").get<std::uint64_t>(), h.imu.gaps);
  EXPECT_EQ(i.at("failures").get<std::uint64_t>(), h.imu.failures);
  EXPECT_EQ(i.at("last_ns").get<TimeNs>(), h.imu.last_ns);
  const auto& c = d.at("counters");
  EXPECT_EQ(c.at("covariance_propagations").get<std::uint64_t>(), h.counters.covariance_propagations);
  EXPECT_EQ(c.at("updates").get<std::uint64_t>(), h.counters.updates);
  EXPECT_EQ(c.at("covariance_repairs").get<std::uint64_t>(), h.counters.covariance_repairs);
  EXPECT_EQ(c.at("numerical_rejections").get<std::uint64_t>(), h.counters.numerical_rejections);
  EXPECT_EQ(c.at("gnss_resets").get<std::uint64_t>(), h.counters.gnss_resets);
  EXPECT_EQ(c.at("spoof_detections").get<std::uint64_t>(), h.counters.spoof_detections);
  EXPECT_EQ(c.at("pending_overflow").get<std::uint64_t>(), h.counters.pending_overflow);
  EXPECT_EQ(d.at("dropped_samples").get<std::uint64_t>(), dropped);
}

inline void expect_quat(const nlohmann::json& j, const Eigen::Quaterniond& q) {
  EXPECT_EQ(num(j.at("w")), q.w());
  EXPECT_EQ(num(j.at("x")), q.x());
  EXPECT_EQ(num(j.at("y")), q.y());
  EXPECT_EQ(num(j.at("z")), q.z());
}

inline void expect_xyz(const nlohmann::json& j, const Eigen::Vector3d& v, double tol = 0.0) {
  EXPECT_NEAR(num(j.at("x")), v.x(), tol);
  EXPECT_NEAR(num(j.at("y")), v.y(), tol);
  EXPECT_NEAR(num(j.at("z")), v.z(), tol);
}

/// NavSatFix / Imu / Odometry, against the ROS conventions computed here from the solution with the
/// (separately tested) conversion functions.
inline void expect_navsatfix(const nlohmann::json& d, const filters::NavSolution& s, const std::string& frame) {
  SCOPED_TRACE("NavSatFix");
  expect_stamp(d.at("header").at("stamp"), s.t_ns);
  EXPECT_EQ(d.at("header").at("frame_id").get<std::string>(), frame);
  EXPECT_EQ(d.at("status").at("status").get<int>(), s.valid ? 0 : -1);
  EXPECT_EQ(d.at("status").at("service").get<int>(), 1);
  const double k = 180.0 / 3.14159265358979323846;
  EXPECT_EQ(num(d.at("latitude")), s.state.kin.pos.lat_rad * k);
  EXPECT_EQ(num(d.at("longitude")), s.state.kin.pos.lon_rad * k);
  EXPECT_EQ(num(d.at("altitude")), s.state.kin.pos.h_m);
  const auto& c = d.at("position_covariance");
  ASSERT_EQ(c.size(), 9u);
  // ENU diagonal: east (NED index 1), north (0), up (2); off-diagonals 0.
  const double expect[9] = {s.sigma_pos_ned_m[1] * s.sigma_pos_ned_m[1], 0, 0, 0,
                            s.sigma_pos_ned_m[0] * s.sigma_pos_ned_m[0], 0, 0, 0,
                            s.sigma_pos_ned_m[2] * s.sigma_pos_ned_m[2]};
  for (std::size_t i = 0; i < 9; ++i) EXPECT_EQ(num(c[i]), expect[i]) << i;
  EXPECT_EQ(d.at("position_covariance_type").get<int>(), 2);
}

inline void expect_imu(const nlohmann::json& d, const filters::NavSolution& s, const io::dds::ImuKinematics* imu,
                       const std::string& frame) {
  SCOPED_TRACE("Imu");
  expect_stamp(d.at("header").at("stamp"), s.t_ns);
  EXPECT_EQ(d.at("header").at("frame_id").get<std::string>(), frame);
  expect_quat(d.at("orientation"), io::dds::q_enu_flu_from_q_ned_frd(s.state.kin.q_nb));
  const auto& oc = d.at("orientation_covariance");
  EXPECT_EQ(num(oc[0]), s.sigma_att_ned_rad[1] * s.sigma_att_ned_rad[1]);
  EXPECT_EQ(num(oc[4]), s.sigma_att_ned_rad[0] * s.sigma_att_ned_rad[0]);
  EXPECT_EQ(num(oc[8]), s.sigma_att_ned_rad[2] * s.sigma_att_ned_rad[2]);
  if (imu) {
    expect_xyz(d.at("angular_velocity"), io::dds::flu_from_frd(imu->omega_ib_b_radps));
    expect_xyz(d.at("linear_acceleration"), io::dds::flu_from_frd(imu->f_b_mps2));
    EXPECT_EQ(num(d.at("angular_velocity_covariance")[0]), 0.0);
  } else {
    EXPECT_EQ(num(d.at("angular_velocity_covariance")[0]), -1.0);
    EXPECT_EQ(num(d.at("linear_acceleration_covariance")[0]), -1.0);
  }
}

inline void expect_odometry(const nlohmann::json& d, const filters::NavSolution& s, const Geodetic& origin,
                            const io::dds::ImuKinematics* imu, const io::DdsConfig& cfg) {
  SCOPED_TRACE("Odometry");
  expect_stamp(d.at("header").at("stamp"), s.t_ns);
  EXPECT_EQ(d.at("header").at("frame_id").get<std::string>(), cfg.map_frame);
  EXPECT_EQ(d.at("child_frame_id").get<std::string>(), cfg.body_frame);
  const auto& p = d.at("pose").at("pose").at("position");
  expect_xyz(p, io::dds::enu_from_ned(wgs84::geodetic_to_ned(s.state.kin.pos, origin)), 1e-9);
  expect_quat(d.at("pose").at("pose").at("orientation"), io::dds::q_enu_flu_from_q_ned_frd(s.state.kin.q_nb));
  const Eigen::Matrix3d C_bn = s.state.kin.q_nb.toRotationMatrix().transpose();
  expect_xyz(d.at("twist").at("twist").at("linear"), io::dds::flu_from_frd(C_bn * s.state.kin.v_n), 1e-12);
  if (imu) expect_xyz(d.at("twist").at("twist").at("angular"), io::dds::flu_from_frd(imu->omega_ib_b_radps));
  const auto& pc = d.at("pose").at("covariance");
  ASSERT_EQ(pc.size(), 36u);
  EXPECT_EQ(num(pc[0]), s.sigma_pos_ned_m[1] * s.sigma_pos_ned_m[1]);
  EXPECT_EQ(num(pc[7]), s.sigma_pos_ned_m[0] * s.sigma_pos_ned_m[0]);
  EXPECT_EQ(num(pc[35]), s.sigma_att_ned_rad[2] * s.sigma_att_ned_rad[2]);
}

/// Polls `pred` every 5 ms up to timeout_s.
template <class Pred>
bool wait_until(Pred pred, double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!pred()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

}  // namespace shipnav::dds_test

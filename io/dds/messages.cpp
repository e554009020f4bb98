#include "io/dds/messages.hpp"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "filters/health.hpp"
#include "io/dds/ros_conventions.hpp"
#include "nav/earth.hpp"
#include "nav/rotation.hpp"

namespace shipnav::io::dds::msg {

namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

template <class Array>
void put3(Array& a, const Eigen::Vector3d& v) {
  for (std::size_t i = 0; i < 3; ++i) a[i] = v[static_cast<Eigen::Index>(i)];
}

Eigen::Matrix3d diag_var(const Eigen::Vector3d& sigma) { return sigma.cwiseAbs2().asDiagonal(); }

void fill(shipnav_msgs::msg::AidStatus& m, const filters::AidStatus& a) {
  m.received(a.received);
  m.fused(a.fused);
  m.rejected_gate(a.rejected_gate);
  m.rejected_invalid(a.rejected_invalid);
  m.rejected_time(a.rejected_time);
  m.rejected_other(a.rejected_other);
  m.consecutive_rejections(a.consecutive_rejections);
  m.last_dof(a.last_dof);
  m.last_test_ratio(a.last_test_ratio);
  m.last_nis(a.last_nis);
  put3(m.last_innovation(), a.last_innovation);
  put3(m.last_innovation_sigma(), a.last_innovation_sigma);
  m.last_received_ns(a.last_received_ns);
  m.last_fused_ns(a.last_fused_ns);
  m.last_rejected_ns(a.last_rejected_ns);
}

/// Copies `s` into a bounded IDL string, marking a truncation explicitly ("..." at the end) instead of
/// silently cutting it.
template <std::size_t N>
eprosima::fastrtps::fixed_string<N> bounded(const std::string& s) {
  if (s.size() <= N) return eprosima::fastrtps::fixed_string<N>(s);
  return eprosima::fastrtps::fixed_string<N>(s.substr(0, N - 3) + "...");
}

nlohmann::json time_json(const builtin_interfaces::msg::Time& t) {
  return {{"sec", t.sec()}, {"nanosec", t.nanosec()}};
}

/// NaN / Inf are not JSON; they are written as null and read back as NaN by the tests' parser.
nlohmann::json num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

template <class Array>
nlohmann::json arr(const Array& a) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& v : a) j.push_back(num(v));
  return j;
}

nlohmann::json to_json(const shipnav_msgs::msg::AidStatus& a) {
  return {{"received", a.received()},
          {"fused", a.fused()},
          {"rejected_gate", a.rejected_gate()},
          {"rejected_invalid", a.rejected_invalid()},
          {"rejected_time", a.rejected_time()},
          {"rejected_other", a.rejected_other()},
          {"consecutive_rejections", a.consecutive_rejections()},
          {"last_dof", a.last_dof()},
          {"last_test_ratio", num(a.last_test_ratio())},
          {"last_nis", num(a.last_nis())},
          {"last_innovation", arr(a.last_innovation())},
          {"last_innovation_sigma", arr(a.last_innovation_sigma())},
          {"last_received_ns", a.last_received_ns()},
          {"last_fused_ns", a.last_fused_ns()},
          {"last_rejected_ns", a.last_rejected_ns()}};
}

nlohmann::json header_json(const std_msgs::msg::Header& h) {
  return {{"stamp", time_json(h.stamp())}, {"frame_id", h.frame_id()}};
}

nlohmann::json vec3_json(const geometry_msgs::msg::Vector3& v) { return {{"x", v.x()}, {"y", v.y()}, {"z", v.z()}}; }
nlohmann::json quat_json(const geometry_msgs::msg::Quaternion& q) {
  return {{"x", q.x()}, {"y", q.y()}, {"z", q.z()}, {"w", q.w()}};
}

std_msgs::msg::Header header(TimeNs t_ns, const std::string& frame) {
  std_msgs::msg::Header h;
  h.stamp(to_time(t_ns));
  h.frame_id(frame);
  return h;
}

geometry_msgs::msg::Vector3 vec3(const Eigen::Vector3d& v) {
  geometry_msgs::msg::Vector3 m;
  m.x(v.x());
  m.y(v.y());
  m.z(v.z());
  return m;
}

geometry_msgs::msg::Quaternion quat(const Eigen::Quaterniond& q) {
  geometry_msgs::msg::Quaternion m;
  m.x(q.x());
  m.y(q.y());
  m.z(q.z());
  m.w(q.w());
  return m;
}

}  // namespace

builtin_interfaces::msg::Time to_time(TimeNs t_ns) {
  constexpr TimeNs kNsPerS = 1000000000;
  TimeNs sec = t_ns / kNsPerS;
  TimeNs rem = t_ns % kNsPerS;
  if (rem < 0) {
    rem += kNsPerS;
    sec -= 1;
  }
  builtin_interfaces::msg::Time t;
  // NOTE: ROS Time has int32 seconds (year 2038); later instants saturate instead of wrapping.
  if (sec > std::numeric_limits<std::int32_t>::max()) {
    sec = std::numeric_limits<std::int32_t>::max();
    rem = kNsPerS - 1;
  } else if (sec < std::numeric_limits<std::int32_t>::min()) {
    sec = std::numeric_limits<std::int32_t>::min();
    rem = 0;
  }
  t.sec(static_cast<std::int32_t>(sec));
  t.nanosec(static_cast<std::uint32_t>(rem));
  return t;
}

TimeNs from_time(const builtin_interfaces::msg::Time& t) {
  return static_cast<TimeNs>(t.sec()) * 1000000000 + static_cast<TimeNs>(t.nanosec());
}

shipnav_msgs::msg::NavState make_nav_state(const filters::NavSolution& s, const std::optional<ImuKinematics>& imu,
                                           std::uint64_t seq) {
  shipnav_msgs::msg::NavState m;
  m.stamp(to_time(s.t_ns));
  m.t_ns(s.t_ns);
  m.seq(seq);
  m.valid(s.valid);
  m.mode(static_cast<std::uint8_t>(s.mode));
  m.alerts(s.alerts);
  m.lat_rad(s.state.kin.pos.lat_rad);
  m.lon_rad(s.state.kin.pos.lon_rad);
  m.h_m(s.state.kin.pos.h_m);
  put3(m.v_ned_mps(), s.state.kin.v_n);
  const Eigen::Quaterniond& q = s.state.kin.q_nb;
  m.q_nb_wxyz() = {q.w(), q.x(), q.y(), q.z()};
  m.rpy_rad() = {s.rpy.roll_rad, s.rpy.pitch_rad, s.rpy.yaw_rad};
  m.imu_valid(imu.has_value());
  if (imu) {
    put3(m.omega_ib_b_radps(), imu->omega_ib_b_radps);
    put3(m.f_b_mps2(), imu->f_b_mps2);
  }
  put3(m.sigma_pos_ned_m(), s.sigma_pos_ned_m);
  put3(m.sigma_vel_ned_mps(), s.sigma_vel_ned_mps);
  put3(m.sigma_att_ned_rad(), s.sigma_att_ned_rad);
  put3(m.sigma_rpy_rad(), s.sigma_rpy_rad);
  put3(m.gyro_bias_radps(), s.state.gyro_bias_b);
  put3(m.accel_bias_mps2(), s.state.accel_bias_b);
  put3(m.sigma_gyro_bias_radps(), s.sigma_gyro_bias_radps);
  put3(m.sigma_accel_bias_mps2(), s.sigma_accel_bias_mps2);
  m.has_scale_factors(s.has_scale_factors);
  put3(m.gyro_scale(), s.gyro_scale);
  put3(m.accel_scale(), s.accel_scale);
  put3(m.sigma_gyro_scale(), s.sigma_gyro_scale);
  put3(m.sigma_accel_scale(), s.sigma_accel_scale);
  fill(m.gnss_position(), s.health.gnss_position);
  fill(m.gnss_velocity(), s.health.gnss_velocity);
  fill(m.heading(), s.health.heading);
  fill(m.speed_log(), s.health.speed_log);
  return m;
}

shipnav_msgs::msg::InitReport make_init_report(TimeNs t_ns, const std::string& strategy,
                                               const init::BiasEstimate& e, std::uint64_t seq) {
  shipnav_msgs::msg::InitReport m;
  m.stamp(to_time(t_ns));
  m.t_ns(t_ns);
  m.seq(seq);
  m.strategy(bounded<64>(strategy));
  std::uint32_t flags = 0;
  for (std::size_t i = 0; i < init::kAxes; ++i) {
    const auto ei = static_cast<Eigen::Index>(i);
    m.bias()[i] = e.bias[ei];
    m.sigma()[i] = e.sigma[ei];
    m.observable()[i] = e.observable[i];
    if (!e.observable[i]) flags |= kInitUnobservableAxis;
    if (e.sigma[ei] == 0.0) flags |= kInitNoUncertainty;
    if (!std::isfinite(e.bias[ei]) || !std::isfinite(e.sigma[ei])) flags |= kInitNonFinite;
  }
  if (!e.warnings.empty()) flags |= kInitWarnings;
  constexpr std::size_t kMaxWarnings = 16;
  constexpr std::size_t kMaxDiagnostics = 32;
  for (std::size_t i = 0; i < e.warnings.size() && i < kMaxWarnings; ++i) {
    if (i + 1 == kMaxWarnings && e.warnings.size() > kMaxWarnings) {
      m.warnings().push_back(bounded<200>(std::to_string(e.warnings.size() - i) + " more warnings not shown"));
      flags |= kInitTruncated;
    } else {
      m.warnings().push_back(bounded<200>(e.warnings[i]));
      if (e.warnings[i].size() > 200) flags |= kInitTruncated;
    }
  }
  for (const auto& [name, value] : e.diagnostics) {
    if (m.diagnostic_names().size() == kMaxDiagnostics) {
      flags |= kInitTruncated;
      break;
    }
    m.diagnostic_names().push_back(bounded<64>(name));
    m.diagnostic_values().push_back(value);
    if (name.size() > 64) flags |= kInitTruncated;
  }
  m.quality_flags(flags);
  return m;
}

shipnav_msgs::msg::Health make_health(TimeNs t_ns, const filters::HealthReport& h, std::uint64_t dropped,
                                      std::uint64_t seq) {
  shipnav_msgs::msg::Health m;
  m.stamp(to_time(t_ns));
  m.t_ns(t_ns);
  m.seq(seq);
  m.mode(static_cast<std::uint8_t>(h.mode));
  m.alerts(h.alerts);
  m.alert_names(bounded<400>(filters::alerts_to_string(h.alerts)));
  fill(m.gnss_position(), h.gnss_position);
  fill(m.gnss_velocity(), h.gnss_velocity);
  fill(m.heading(), h.heading);
  fill(m.speed_log(), h.speed_log);
  fill(m.hull(), h.hull);
  fill(m.height(), h.height);
  auto& i = m.imu();
  i.received(h.imu.received);
  i.accepted(h.imu.accepted);
  i.rejected_nonfinite(h.imu.rejected_nonfinite);
  i.rejected_range(h.imu.rejected_range);
  i.rejected_time(h.imu.rejected_time);
  i.rejected_before_init(h.imu.rejected_before_init);
  i.gaps(h.imu.gaps);
  i.failures(h.imu.failures);
  i.last_ns(h.imu.last_ns);
  auto& c = m.counters();
  c.covariance_propagations(h.counters.covariance_propagations);
  c.updates(h.counters.updates);
  c.covariance_repairs(h.counters.covariance_repairs);
  c.numerical_rejections(h.counters.numerical_rejections);
  c.gnss_resets(h.counters.gnss_resets);
  c.spoof_detections(h.counters.spoof_detections);
  c.pending_overflow(h.counters.pending_overflow);
  m.dropped_samples(dropped);
  return m;
}

sensor_msgs::msg::NavSatFix make_navsatfix(const filters::NavSolution& s, const std::string& frame_id) {
  sensor_msgs::msg::NavSatFix m;
  m.header(header(s.t_ns, frame_id));
  // NOTE: this is the INS solution at the IMU, not a raw receiver fix: status FIX while the solution is valid
  // (also when coasting; the mode is on our NavState topic), NO_FIX (-1) otherwise; service GPS (1) because
  // the ROS field cannot say "unknown".
  m.status().status(static_cast<std::int8_t>(s.valid ? 0 : -1));
  m.status().service(1);
  m.latitude(s.state.kin.pos.lat_rad * kRadToDeg);
  m.longitude(s.state.kin.pos.lon_rad * kRadToDeg);
  m.altitude(s.state.kin.pos.h_m);
  to_row_major(cov_enu_from_ned(diag_var(s.sigma_pos_ned_m)), m.position_covariance());
  m.position_covariance_type(2);  // COVARIANCE_TYPE_DIAGONAL_KNOWN: only the sigmas are published
  return m;
}

sensor_msgs::msg::Imu make_imu(const filters::NavSolution& s, const std::optional<ImuKinematics>& imu,
                               const std::string& frame_id) {
  sensor_msgs::msg::Imu m;
  m.header(header(s.t_ns, frame_id));
  m.orientation(quat(q_enu_flu_from_q_ned_frd(s.state.kin.q_nb)));
  to_row_major(cov_enu_from_ned(diag_var(s.sigma_att_ned_rad)), m.orientation_covariance());
  if (imu) {
    m.angular_velocity(vec3(flu_from_frd(imu->omega_ib_b_radps)));
    m.linear_acceleration(vec3(flu_from_frd(imu->f_b_mps2)));
    // NOTE: the IMU noise is not part of the solution; covariance 0 means "unknown" in sensor_msgs/Imu.
  } else {
    // sensor_msgs/Imu: element 0 = -1 means "no estimate of this field".
    m.angular_velocity_covariance()[0] = -1.0;
    m.linear_acceleration_covariance()[0] = -1.0;
  }
  return m;
}

nav_msgs::msg::Odometry make_odometry(const filters::NavSolution& s, const std::optional<ImuKinematics>& imu,
                                      const Geodetic& origin, const std::string& frame_id,
                                      const std::string& child_frame_id) {
  nav_msgs::msg::Odometry m;
  m.header(header(s.t_ns, frame_id));
  m.child_frame_id(child_frame_id);
  const Eigen::Vector3d r_ned = wgs84::geodetic_to_ned(s.state.kin.pos, origin);
  auto& pose = m.pose();
  const Eigen::Vector3d r_enu = enu_from_ned(r_ned);
  pose.pose().position().x(r_enu.x());
  pose.pose().position().y(r_enu.y());
  pose.pose().position().z(r_enu.z());
  pose.pose().orientation(quat(q_enu_flu_from_q_ned_frd(s.state.kin.q_nb)));
  const Eigen::Matrix<double, 6, 6> P_pose =
      pose_cov_enu_from_ned(diag_var(s.sigma_pos_ned_m), diag_var(s.sigma_att_ned_rad));
  to_row_major(P_pose, pose.covariance());
  // REP-105 / nav_msgs: the twist is resolved in child_frame_id (the FLU body).
  auto& twist = m.twist();
  const Eigen::Matrix3d C_bn = s.state.kin.q_nb.normalized().toRotationMatrix().transpose();
  twist.twist().linear(vec3(flu_from_frd(C_bn * s.state.kin.v_n)));
  Eigen::Matrix<double, 6, 6> P_twist = Eigen::Matrix<double, 6, 6>::Zero();
  P_twist.topLeftCorner<3, 3>() = cov_flu_from_ned(diag_var(s.sigma_vel_ned_mps), s.state.kin.q_nb);
  if (imu) {
    twist.twist().angular(vec3(flu_from_frd(imu->omega_ib_b_radps)));
  } else {
    // NOTE: no rate given: angular twist 0 with a variance of -1 on the diagonal marks it unknown.
    P_twist.bottomRightCorner<3, 3>() = -Eigen::Matrix3d::Identity();
  }
  to_row_major(P_twist, twist.covariance());
  return m;
}

nlohmann::json to_json(const shipnav_msgs::msg::NavState& m) {
  return {{"stamp", time_json(m.stamp())},
          {"t_ns", m.t_ns()},
          {"seq", m.seq()},
          {"valid", m.valid()},
          {"mode", m.mode()},
          {"mode_name", filters::to_string(static_cast<filters::FilterMode>(m.mode()))},
          {"alerts", m.alerts()},
          {"lat_rad", m.lat_rad()},
          {"lon_rad", m.lon_rad()},
          {"h_m", m.h_m()},
          {"v_ned_mps", arr(m.v_ned_mps())},
          {"q_nb_wxyz", arr(m.q_nb_wxyz())},
          {"rpy_rad", arr(m.rpy_rad())},
          {"imu_valid", m.imu_valid()},
          {"omega_ib_b_radps", arr(m.omega_ib_b_radps())},
          {"f_b_mps2", arr(m.f_b_mps2())},
          {"sigma_pos_ned_m", arr(m.sigma_pos_ned_m())},
          {"sigma_vel_ned_mps", arr(m.sigma_vel_ned_mps())},
          {"sigma_att_ned_rad", arr(m.sigma_att_ned_rad())},
          {"sigma_rpy_rad", arr(m.sigma_rpy_rad())},
          {"gyro_bias_radps", arr(m.gyro_bias_radps())},
          {"accel_bias_mps2", arr(m.accel_bias_mps2())},
          {"sigma_gyro_bias_radps", arr(m.sigma_gyro_bias_radps())},
          {"sigma_accel_bias_mps2", arr(m.sigma_accel_bias_mps2())},
          {"has_scale_factors", m.has_scale_factors()},
          {"gyro_scale", arr(m.gyro_scale())},
          {"accel_scale", arr(m.accel_scale())},
          {"sigma_gyro_scale", arr(m.sigma_gyro_scale())},
          {"sigma_accel_scale", arr(m.sigma_accel_scale())},
          {"gnss_position", to_json(m.gnss_position())},
          {"gnss_velocity", to_json(m.gnss_velocity())},
          {"heading", to_json(m.heading())},
          {"speed_log", to_json(m.speed_log())}};
}

nlohmann::json to_json(const shipnav_msgs::msg::InitReport& m) {
  nlohmann::json warnings = nlohmann::json::array();
  for (const auto& w : m.warnings()) warnings.push_back(w.to_string());
  nlohmann::json diagnostics = nlohmann::json::object();
  for (std::size_t i = 0; i < m.diagnostic_names().size() && i < m.diagnostic_values().size(); ++i) {
    diagnostics[m.diagnostic_names()[i].to_string()] = num(m.diagnostic_values()[i]);
  }
  nlohmann::json observable = nlohmann::json::array();
  for (bool b : m.observable()) observable.push_back(b);
  return {{"stamp", time_json(m.stamp())},
          {"t_ns", m.t_ns()},
          {"seq", m.seq()},
          {"strategy", m.strategy().to_string()},
          {"bias", arr(m.bias())},
          {"sigma", arr(m.sigma())},
          {"observable", observable},
          {"quality_flags", m.quality_flags()},
          {"warnings", warnings},
          {"diagnostics", diagnostics}};
}

nlohmann::json to_json(const shipnav_msgs::msg::Health& m) {
  const auto& i = m.imu();
  const auto& c = m.counters();
  return {{"stamp", time_json(m.stamp())},
          {"t_ns", m.t_ns()},
          {"seq", m.seq()},
          {"mode", m.mode()},
          {"mode_name", filters::to_string(static_cast<filters::FilterMode>(m.mode()))},
          {"alerts", m.alerts()},
          {"alert_names", m.alert_names().to_string()},
          {"gnss_position", to_json(m.gnss_position())},
          {"gnss_velocity", to_json(m.gnss_velocity())},
          {"heading", to_json(m.heading())},
          {"speed_log", to_json(m.speed_log())},
          {"hull", to_json(m.hull())},
          {"height", to_json(m.height())},
          {"imu",
           {{"received", i.received()},
            {"accepted", i.accepted()},
            {"rejected_nonfinite", i.rejected_nonfinite()},
            {"rejected_range", i.rejected_range()},
            {"rejected_time", i.rejected_time()},
            {"rejected_before_init", i.rejected_before_init()},
            {"gaps", i.gaps()},
            {"failures", i.failures()},
            {"last_ns", i.last_ns()}}},
          {"counters",
           {{"covariance_propagations", c.covariance_propagations()},
            {"updates", c.updates()},
            {"covariance_repairs", c.covariance_repairs()},
            {"numerical_rejections", c.numerical_rejections()},
            {"gnss_resets", c.gnss_resets()},
            {"spoof_detections", c.spoof_detections()},
            {"pending_overflow", c.pending_overflow()}}},
          {"dropped_samples", m.dropped_samples()}};
}

nlohmann::json to_json(const sensor_msgs::msg::NavSatFix& m) {
  return {{"header", header_json(m.header())},
          {"status", {{"status", m.status().status()}, {"service", m.status().service()}}},
          {"latitude", m.latitude()},
          {"longitude", m.longitude()},
          {"altitude", m.altitude()},
          {"position_covariance", arr(m.position_covariance())},
          {"position_covariance_type", m.position_covariance_type()}};
}

nlohmann::json to_json(const sensor_msgs::msg::Imu& m) {
  return {{"header", header_json(m.header())},
          {"orientation", quat_json(m.orientation())},
          {"orientation_covariance", arr(m.orientation_covariance())},
          {"angular_velocity", vec3_json(m.angular_velocity())},
          {"angular_velocity_covariance", arr(m.angular_velocity_covariance())},
          {"linear_acceleration", vec3_json(m.linear_acceleration())},
          {"linear_acceleration_covariance", arr(m.linear_acceleration_covariance())}};
}

nlohmann::json to_json(const nav_msgs::msg::Odometry& m) {
  const auto& p = m.pose().pose();
  const auto& t = m.twist().twist();
  return {{"header", header_json(m.header())},
          {"child_frame_id", m.child_frame_id()},
          {"pose",
           {{"pose",
             {{"position", {{"x", p.position().x()}, {"y", p.position().y()}, {"z", p.position().z()}}},
              {"orientation", quat_json(p.orientation())}}},
            {"covariance", arr(m.pose().covariance())}}},
          {"twist",
           {{"twist", {{"linear", vec3_json(t.linear())}, {"angular", vec3_json(t.angular())}}},
            {"covariance", arr(m.twist().covariance())}}}};
}

}  // namespace shipnav::io::dds::msg

#pragma once
/// @file
/// @brief Internal to io/dds: filling the generated IDL types from shipnav's data, and the JSON form of every
/// received message (what `shipnav echo --json` prints). Includes the fastddsgen output; never included by a
/// public header.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>

#include "filters/nav_solution.hpp"
#include "init/bias_initializer.hpp"
#include "io/dds/dds_sink.hpp"
#include "nav_msgs/msg/Odometry.h"
#include "sensor_msgs/msg/Imu.h"
#include "sensor_msgs/msg/NavSatFix.h"
#include "shipnav_msgs/msg/Shipnav.h"

namespace shipnav::io::dds::msg {

/// ROS builtin_interfaces/Time from int64 ns (floor division: nanosec in [0, 1e9)).
builtin_interfaces::msg::Time to_time(TimeNs t_ns);
/// The inverse.
TimeNs from_time(const builtin_interfaces::msg::Time& t);

shipnav_msgs::msg::NavState make_nav_state(const filters::NavSolution& s, const std::optional<ImuKinematics>& imu,
                                           std::uint64_t seq);
shipnav_msgs::msg::InitReport make_init_report(TimeNs t_ns, const std::string& strategy,
                                               const init::BiasEstimate& e, std::uint64_t seq);
shipnav_msgs::msg::Health make_health(TimeNs t_ns, const filters::HealthReport& h, std::uint64_t dropped,
                                      std::uint64_t seq);
sensor_msgs::msg::NavSatFix make_navsatfix(const filters::NavSolution& s, const std::string& frame_id);
sensor_msgs::msg::Imu make_imu(const filters::NavSolution& s, const std::optional<ImuKinematics>& imu,
                               const std::string& frame_id);
/// Odometry in the local ENU tangent plane at `origin` (REP-105 "map"), child frame FLU.
nav_msgs::msg::Odometry make_odometry(const filters::NavSolution& s, const std::optional<ImuKinematics>& imu,
                                      const Geodetic& origin, const std::string& frame_id,
                                      const std::string& child_frame_id);

/// JSON with the IDL member names, every member present; doubles printed by nlohmann round-trip exactly.
nlohmann::json to_json(const shipnav_msgs::msg::NavState& m);
nlohmann::json to_json(const shipnav_msgs::msg::InitReport& m);
nlohmann::json to_json(const shipnav_msgs::msg::Health& m);
nlohmann::json to_json(const sensor_msgs::msg::NavSatFix& m);
nlohmann::json to_json(const sensor_msgs::msg::Imu& m);
nlohmann::json to_json(const nav_msgs::msg::Odometry& m);

}  // namespace shipnav::io::dds::msg

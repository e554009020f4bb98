// YAML section `dds`: the Fast DDS sink (io/dds_config.hpp).
#include <arpa/inet.h>

#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "io/config_keys.hpp"
#include "io/dds_config.hpp"

namespace shipnav::io::schema {

namespace {

using TopicRef = Ref<DdsTopicConfig>;

bool is_ipv4(const std::string& s) {
  in_addr a{};
  return ::inet_pton(AF_INET, s.c_str(), &a) == 1;
}

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto b = item.find_first_not_of(" \t");
    const auto e = item.find_last_not_of(" \t");
    if (b != std::string::npos) out.push_back(item.substr(b, e - b + 1));
  }
  return out;
}

std::string join_list(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : ",") + s;
  return out;
}

/// A comma-separated list of IPv4 addresses stored as a vector (a text key in YAML).
void ipv4_list_key(Keys& k, const std::string& name, const std::vector<std::string>& def, const std::string& doc,
                   Ref<std::vector<std::string>> ref) {
  KeyInfo& key = k.add(name, KeyType::kString, doc);
  key.default_value = Value{join_list(def)};
  key.set = [ref](Config& c, std::size_t, const Value& v) { ref(c) = split_list(std::get<std::string>(v)); };
  key.get = [ref](const Config& c, std::size_t) -> Value { return join_list(ref(const_cast<Config&>(c))); };
  key.check = [](const Value& v) -> std::string {
    for (const auto& a : split_list(std::get<std::string>(v))) {
      if (!is_ipv4(a)) return "not an IPv4 address: '" + a + "' (comma-separated list of IPv4 addresses)";
    }
    return "";
  };
}

std::string nonempty(const Value& v) { return std::get<std::string>(v).empty() ? "must not be empty" : ""; }

void topic_keys(Keys& k, const std::string& name, const std::string& what, const TopicRef& topic,
                const DdsTopicConfig& def) {
  Keys t = k.sub(name);
  t.boolean("enabled", def.enabled, "publish " + what, [topic](Config& c) -> bool& { return topic(c).enabled; });
  const bool ros = def.name.rfind("rt/", 0) == 0;
  t.text("name", def.name,
         ros ? "DDS topic name: \"rt/\" + the ROS 2 topic without its leading slash" : "DDS topic name",
         [topic](Config& c) -> std::string& { return topic(c).name; })
      .check = nonempty;
  t.number("max_rate_hz", kHz, closed(0.0, 1000.0), def.max_rate_hz,
           "rate limit: at most this many samples per second are published; 0: every sample",
           [topic](Config& c) -> double& { return topic(c).max_rate_hz; });
  t.enumeration<DdsReliability>(
      "reliability", {{"reliable", DdsReliability::kReliable}, {"best_effort", DdsReliability::kBestEffort}},
      def.reliability,
      "writer reliability; a reliable writer also serves best-effort readers (ROS 2 default: reliable)",
      [topic](Config& c) -> DdsReliability& { return topic(c).reliability; });
  t.enumeration<DdsDurability>(
      "durability",
      {{"volatile", DdsDurability::kVolatile}, {"transient_local", DdsDurability::kTransientLocal}},
      def.durability, "transient_local: late-joining readers receive the last history_depth samples",
      [topic](Config& c) -> DdsDurability& { return topic(c).durability; });
  t.integer("history_depth", closed(1.0, 10000.0), def.history_depth, "KEEP_LAST depth of the writer",
            [topic](Config& c) -> int& { return topic(c).history_depth; });
  t.number("deadline_ms", kMilliSec, closed(0.0, 3.6e6), def.deadline_s * 1000.0,
           "offered deadline: the writer promises a sample at least this often; 0: none",
           [topic](Config& c) -> double& { return topic(c).deadline_s; });
}

}  // namespace

void dds_keys(Keys& k) {
  const DdsConfig def;
  k.boolean("enabled", def.enabled, "publish the navigation state over Fast DDS", SHIPNAV_CFG(dds.enabled));
  k.integer("domain_id", closed(0.0, 232.0), def.domain_id, "DDS domain (ROS_DOMAIN_ID of the ROS 2 side)",
            SHIPNAV_CFG(dds.domain_id));
  k.enumeration<DdsTransport>("transport",
                              {{"shm", DdsTransport::kShm},
                               {"udp", DdsTransport::kUdp},
                               {"shm_udp", DdsTransport::kShmUdp},
                               {"discovery_server", DdsTransport::kDiscoveryServer}},
                              def.transport,
                              "shm: this host only; udp: unicast on the allow-listed interfaces; discovery_server: "
                              "udp with discovery through a Fast DDS discovery server (builtin transports are "
                              "always off)",
                              SHIPNAV_CFG(dds.transport));
  ipv4_list_key(k, "interfaces", def.interfaces,
                "udp transports: comma-separated IPv4 addresses of the interfaces DDS may use (allow-list)",
                SHIPNAV_CFG(dds.interfaces));
  ipv4_list_key(k, "initial_peers", def.initial_peers,
                "udp transports: comma-separated IPv4 addresses of the hosts to discover (unicast, no multicast)",
                SHIPNAV_CFG(dds.initial_peers));
  k.text("discovery_server", def.discovery_server,
         "discovery_server transport: \"ipv4:port\" of the Fast DDS discovery server with id 0",
         SHIPNAV_CFG(dds.discovery_server));
  k.text("participant_name", def.participant_name, "DDS participant name", SHIPNAV_CFG(dds.participant_name))
      .check = nonempty;
  k.text("map_frame", def.map_frame, "ROS frame_id of Odometry (local ENU plane at the first valid solution)",
         SHIPNAV_CFG(dds.map_frame))
      .check = nonempty;
  k.text("body_frame", def.body_frame, "ROS child_frame_id of Odometry and frame_id of Imu (FLU body)",
         SHIPNAV_CFG(dds.body_frame))
      .check = nonempty;
  k.text("gnss_frame", def.gnss_frame, "ROS frame_id of NavSatFix", SHIPNAV_CFG(dds.gnss_frame)).check = nonempty;
  k.boolean("shipnav_topics", def.shipnav_topics, "publish shipnav's own NavState, InitReport and Health topics",
            SHIPNAV_CFG(dds.shipnav_topics));
  k.boolean("ros2_topics", def.ros2_topics,
            "publish ROS 2 sensor_msgs/NavSatFix, sensor_msgs/Imu and nav_msgs/Odometry (ENU / FLU, rt/ prefix)",
            SHIPNAV_CFG(dds.ros2_topics));
  k.integer("queue_depth", closed(1.0, 100000.0), def.queue_depth,
            "samples buffered between the navigation loop and the publisher thread; when full the oldest is "
            "dropped and counted (publish never blocks)",
            SHIPNAV_CFG(dds.queue_depth));
  topic_keys(k, "nav_state", "shipnav_msgs/NavState", SHIPNAV_CFG(dds.nav_state), def.nav_state);
  topic_keys(k, "init_report", "shipnav_msgs/InitReport", SHIPNAV_CFG(dds.init_report), def.init_report);
  topic_keys(k, "health", "shipnav_msgs/Health", SHIPNAV_CFG(dds.health), def.health);
  topic_keys(k, "navsatfix", "sensor_msgs/NavSatFix", SHIPNAV_CFG(dds.navsatfix), def.navsatfix);
  topic_keys(k, "imu", "sensor_msgs/Imu", SHIPNAV_CFG(dds.imu), def.imu);
  topic_keys(k, "odometry", "nav_msgs/Odometry", SHIPNAV_CFG(dds.odometry), def.odometry);
  Keys s = k.sub("security");
  s.boolean("enabled", def.security.enabled,
            "DDS Security (PKI-DH authentication, access control, AES-GCM encryption); needs every file below",
            SHIPNAV_CFG(dds.security.enabled));
  s.text("identity_ca", "", "CA certificate that signed the identities (PEM file)",
         SHIPNAV_CFG(dds.security.identity_ca));
  s.text("permissions_ca", "", "CA certificate that signed governance and permissions (PEM file)",
         SHIPNAV_CFG(dds.security.permissions_ca));
  s.text("identity_cert", "", "this participant's certificate (PEM file)", SHIPNAV_CFG(dds.security.identity_cert));
  s.text("private_key", "", "this participant's private key (PEM file)", SHIPNAV_CFG(dds.security.private_key));
  s.text("governance", "", "signed governance document (S/MIME .p7s)", SHIPNAV_CFG(dds.security.governance));
  s.text("permissions", "", "signed permissions document of this identity (S/MIME .p7s)",
         SHIPNAV_CFG(dds.security.permissions));
}

}  // namespace shipnav::io::schema

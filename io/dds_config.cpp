#include "io/dds_config.hpp"

#include <arpa/inet.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace shipnav::io {

const char* to_string(DdsTransport t) {
  switch (t) {
    case DdsTransport::kShm: return "shm";
    case DdsTransport::kUdp: return "udp";
    case DdsTransport::kShmUdp: return "shm_udp";
    case DdsTransport::kDiscoveryServer: return "discovery_server";
  }
  return "?";
}

namespace {

[[noreturn]] void fail(const std::string& field, const std::string& message) {
  throw std::invalid_argument("dds." + field + ": " + message);
}

bool is_ipv4(const std::string& s) {
  in_addr a{};
  return ::inet_pton(AF_INET, s.c_str(), &a) == 1;
}

void check_topic(const DdsTopicConfig& t, const std::string& field, bool ros) {
  if (t.name.empty()) fail(field + ".name", "empty topic name");
  if (ros && t.name.rfind("rt/", 0) != 0) fail(field + ".name", "a ROS 2 topic must start with \"rt/\": " + t.name);
  // ROS 2 maps /a/b to rt/a/b; no slash right after the prefix (Fast-DDS #232), none at the end.
  if (ros && t.name.size() > 3 && t.name[3] == '/') fail(field + ".name", "no '/' after \"rt\": " + t.name);
  if (t.name.back() == '/') fail(field + ".name", "must not end with '/': " + t.name);
  if (!std::isfinite(t.max_rate_hz) || t.max_rate_hz < 0.0) fail(field + ".max_rate_hz", "must be >= 0");
  if (t.history_depth < 1 || t.history_depth > 10000) fail(field + ".history_depth", "must be in [1, 10000]");
  if (!std::isfinite(t.deadline_s) || t.deadline_s < 0.0) fail(field + ".deadline_s", "must be >= 0");
}

}  // namespace

void DdsConfig::validate() const {
  if (domain_id < 0 || domain_id > 232) fail("domain_id", std::to_string(domain_id) + " is out of range [0, 232]");
  if (queue_depth < 1 || queue_depth > 100000) fail("queue_depth", "must be in [1, 100000]");
  if (participant_name.empty()) fail("participant_name", "empty");
  const bool udp = transport != DdsTransport::kShm;
  if (udp && interfaces.empty()) fail("interfaces", "UDP needs at least one allow-listed interface address");
  for (const auto& i : interfaces) {
    if (!is_ipv4(i)) fail("interfaces", "not an IPv4 address: '" + i + "'");
  }
  for (const auto& p : initial_peers) {
    if (!is_ipv4(p)) fail("initial_peers", "not an IPv4 address: '" + p + "'");
  }
  if (transport == DdsTransport::kDiscoveryServer) {
    const auto colon = discovery_server.rfind(':');
    if (colon == std::string::npos || !is_ipv4(discovery_server.substr(0, colon))) {
      fail("discovery_server", "expected \"ipv4:port\", got '" + discovery_server + "'");
    }
    const std::string port = discovery_server.substr(colon + 1);
    if (port.empty() || port.size() > 5 || port.find_first_not_of("0123456789") != std::string::npos ||
        std::stoi(port) < 1 || std::stoi(port) > 65535) {
      fail("discovery_server", "bad port in '" + discovery_server + "'");
    }
  }
  for (const auto* f : {&map_frame, &body_frame, &gnss_frame}) {
    // The generated sizing assumes at most 255 characters per unbounded string (ECOSYSTEM.md 2a).
    if (f->empty() || f->size() > 255) fail("frames", "frame ids must have 1..255 characters");
  }
  check_topic(nav_state, "nav_state", false);
  check_topic(init_report, "init_report", false);
  check_topic(health, "health", false);
  check_topic(navsatfix, "navsatfix", true);
  check_topic(imu, "imu", true);
  check_topic(odometry, "odometry", true);
  if (security.enabled) {
    const std::pair<const char*, const std::string*> files[] = {
        {"identity_ca", &security.identity_ca},   {"permissions_ca", &security.permissions_ca},
        {"identity_cert", &security.identity_cert}, {"private_key", &security.private_key},
        {"governance", &security.governance},     {"permissions", &security.permissions}};
    for (const auto& [name, path] : files) {
      if (path->empty()) fail(std::string("security.") + name, "required when dds.security.enabled is true");
    }
  }
}

}  // namespace shipnav::io

namespace shipnav::io {

DdsSecurityConfig security_from_directory(const std::string& dir, const std::string& identity) {
  if (dir.empty()) throw std::invalid_argument("dds security: empty certificate directory");
  if (identity.empty()) throw std::invalid_argument("dds security: empty identity name");
  DdsSecurityConfig s;
  s.enabled = true;
  s.identity_ca = dir + "/identity_ca.pem";
  s.permissions_ca = dir + "/permissions_ca.pem";
  s.governance = dir + "/governance.p7s";
  s.identity_cert = dir + "/" + identity + "/cert.pem";
  s.private_key = dir + "/" + identity + "/key.pem";
  s.permissions = dir + "/" + identity + "/permissions.p7s";
  return s;
}

}  // namespace shipnav::io

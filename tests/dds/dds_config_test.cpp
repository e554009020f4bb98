// The `dds` config section: defaults, keys, validation messages naming the key.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "io/config.hpp"
#include "io/dds_config.hpp"

namespace shipnav::io {
namespace {

TEST(DdsConfig, DefaultsAreOffShmAndTransientLocalInitReport) {
  const Config c = load_config_string("");
  EXPECT_FALSE(c.dds.enabled);
  EXPECT_EQ(c.dds.transport, DdsTransport::kShm);
  EXPECT_EQ(c.dds.domain_id, 0);
  EXPECT_EQ(c.dds.init_report.durability, DdsDurability::kTransientLocal);
  EXPECT_EQ(c.dds.init_report.history_depth, 1);
  EXPECT_EQ(c.dds.nav_state.reliability, DdsReliability::kReliable);
  EXPECT_EQ(c.dds.navsatfix.name, "rt/shipnav/fix");
  EXPECT_FALSE(c.dds.security.enabled);
  EXPECT_NO_THROW(c.dds.validate());
}

TEST(DdsConfig, KeysAreApplied) {
  const Config c = load_config_string(R"(
dds:
  enabled: true
  domain_id: 17
  transport: udp
  ros2_topics: false
  queue_depth: 8
  nav_state: {max_rate_hz: 50, reliability: best_effort, history_depth: 3, deadline_ms: 40}
  init_report: {durability: volatile}
  odometry: {enabled: false}
  security: {enabled: false}
)");
  EXPECT_TRUE(c.dds.enabled);
  EXPECT_EQ(c.dds.domain_id, 17);
  EXPECT_EQ(c.dds.transport, DdsTransport::kUdp);
  EXPECT_FALSE(c.dds.ros2_topics);
  EXPECT_EQ(c.dds.queue_depth, 8);
  EXPECT_EQ(c.dds.nav_state.max_rate_hz, 50.0);
  EXPECT_EQ(c.dds.nav_state.reliability, DdsReliability::kBestEffort);
  EXPECT_EQ(c.dds.nav_state.history_depth, 3);
  EXPECT_DOUBLE_EQ(c.dds.nav_state.deadline_s, 0.040);
  EXPECT_EQ(c.dds.init_report.durability, DdsDurability::kVolatile);
  EXPECT_FALSE(c.dds.odometry.enabled);
}

TEST(DdsConfig, StringKeysInterfacesAndSecurityFiles) {
  const Config c = load_config_string(R"(
dds:
  transport: discovery_server
  interfaces: "10.1.2.3, 127.0.0.1"
  initial_peers: "10.1.2.4"
  discovery_server: "10.1.2.1:11811"
  navsatfix: {name: "rt/bridge/gnss/fix"}
  map_frame: odom
  security:
    enabled: true
    identity_ca: /etc/shipnav/dds/identity_ca.pem
    permissions_ca: /etc/shipnav/dds/permissions_ca.pem
    identity_cert: /etc/shipnav/dds/engine/cert.pem
    private_key: /etc/shipnav/dds/engine/key.pem
    governance: /etc/shipnav/dds/governance.p7s
    permissions: /etc/shipnav/dds/engine/permissions.p7s
)");
  EXPECT_EQ(c.dds.interfaces, (std::vector<std::string>{"10.1.2.3", "127.0.0.1"}));
  EXPECT_EQ(c.dds.initial_peers, (std::vector<std::string>{"10.1.2.4"}));
  EXPECT_EQ(c.dds.discovery_server, "10.1.2.1:11811");
  EXPECT_EQ(c.dds.navsatfix.name, "rt/bridge/gnss/fix");
  EXPECT_EQ(c.dds.map_frame, "odom");
  EXPECT_TRUE(c.dds.security.enabled);
  EXPECT_EQ(c.dds.security.permissions, "/etc/shipnav/dds/engine/permissions.p7s");
  EXPECT_NO_THROW(c.dds.validate());
  // Round trip through the printed YAML.
  const Config back = load_config_string(to_yaml(c));
  EXPECT_EQ(back.dds.interfaces, c.dds.interfaces);
  EXPECT_EQ(back.dds.security.identity_ca, c.dds.security.identity_ca);
}

TEST(DdsConfig, BadValuesNameTheKey) {
  auto message = [](const std::string& yaml) {
    try {
      load_config_string(yaml);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("dds: {domain_id: 233}").find("dds.domain_id"), std::string::npos);
  EXPECT_NE(message("dds: {transport: tcp}").find("dds.transport"), std::string::npos);
  EXPECT_NE(message("dds: {nav_state: {history_depth: 0}}").find("dds.nav_state.history_depth"), std::string::npos);
  EXPECT_NE(message("dds: {imu: {reliability: sometimes}}").find("dds.imu.reliability"), std::string::npos);
  EXPECT_NE(message("dds: {bogus: 1}").find("dds.bogus"), std::string::npos);
  EXPECT_NE(message("dds: {interfaces: \"127.0.0.1,eth0\"}").find("dds.interfaces"), std::string::npos);
  EXPECT_NE(message("dds: {participant_name: \"\"}").find("dds.participant_name"), std::string::npos);
}

TEST(DdsConfig, ValidateNamesTheField) {
  auto message = [](const DdsConfig& c) {
    try {
      c.validate();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  DdsConfig c;
  c.navsatfix.name = "shipnav/fix";
  EXPECT_NE(message(c).find("dds.navsatfix.name"), std::string::npos);
  c = DdsConfig{};
  c.imu.name = "rt//imu";
  EXPECT_NE(message(c).find("dds.imu.name"), std::string::npos);
  c = DdsConfig{};
  c.transport = DdsTransport::kUdp;
  c.interfaces = {"eth0"};
  EXPECT_NE(message(c).find("dds.interfaces"), std::string::npos);
  c = DdsConfig{};
  c.transport = DdsTransport::kDiscoveryServer;
  c.discovery_server = "127.0.0.1";
  EXPECT_NE(message(c).find("dds.discovery_server"), std::string::npos);
  c.discovery_server = "127.0.0.1:70000";
  EXPECT_NE(message(c).find("dds.discovery_server"), std::string::npos);
  c.discovery_server = "127.0.0.1:11811";
  EXPECT_EQ(message(c), "no error");
  c = DdsConfig{};
  c.security.enabled = true;
  EXPECT_NE(message(c).find("dds.security.identity_ca"), std::string::npos);
  c.security = security_from_directory("/etc/shipnav/dds", "engine");
  EXPECT_EQ(c.security.identity_cert, "/etc/shipnav/dds/engine/cert.pem");
  EXPECT_EQ(c.security.permissions, "/etc/shipnav/dds/engine/permissions.p7s");
  EXPECT_EQ(message(c), "no error");
  c = DdsConfig{};
  c.domain_id = 300;
  EXPECT_NE(message(c).find("dds.domain_id"), std::string::npos);
}

}  // namespace
}  // namespace shipnav::io

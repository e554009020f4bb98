#pragma once
/// @file
/// @brief Options of the Fast DDS sink (YAML section `dds`): domain, transports, topics with their QoS and
/// rate limits, ROS 2 topics, DDS Security. Plain data, no Fast DDS types: compiled into shipnav_io so the
/// config loader knows it even when the DDS adapter (io/dds, SHIPNAV_WITH_DDS) is not built.
/// Every field is a YAML key (io/config_section_dds.cpp); `interfaces` / `initial_peers` are written as
/// comma-separated text ("127.0.0.1,10.0.0.5").
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace shipnav::io {

/// Which transports the DDS participant uses. The Fast DDS builtin transports are always disabled (they
/// would announce over multicast on every interface of the host).
enum class DdsTransport : std::uint8_t {
  kShm,              ///< shared memory only: processes on this host
  kUdp,              ///< UDPv4 unicast on the allow-listed interfaces (`interfaces`), peers in `initial_peers`
  kShmUdp,           ///< both (SHM preferred by Fast DDS between processes of one host)
  kDiscoveryServer,  ///< UDPv4 as kUdp, discovery through the server at `discovery_server` (no multicast)
};
const char* to_string(DdsTransport t);

enum class DdsReliability : std::uint8_t { kReliable, kBestEffort };
enum class DdsDurability : std::uint8_t { kVolatile, kTransientLocal };

/// One topic: whether it is published, its name, the publish rate limit and its QoS.
struct DdsTopicConfig {
  bool enabled = true;
  std::string name;                  ///< DDS topic name (ROS 2 topics carry the "rt/" prefix)
  double max_rate_hz = 0.0;          ///< publish at most this often (samples in between are skipped); 0: all
  DdsReliability reliability = DdsReliability::kReliable;
  DdsDurability durability = DdsDurability::kVolatile;
  int history_depth = 10;            ///< KEEP_LAST depth of the writer (and of echo's reader)
  double deadline_s = 0.0;           ///< offered deadline period; 0: none (infinite)
};

/// DDS Security (DDS-Security 1.1 builtin plugins: PKI-DH, access control, AES-GCM-GMAC). All files PEM /
/// S/MIME as written by scripts/dds_certs.sh.
struct DdsSecurityConfig {
  bool enabled = false;
  std::string identity_ca;       ///< CA certificate that signed the identities (file path)
  std::string permissions_ca;    ///< CA certificate that signed governance and permissions (file path)
  std::string identity_cert;     ///< this participant's certificate (file path)
  std::string private_key;       ///< this participant's private key (file path)
  std::string governance;        ///< signed governance document (file path, .p7s)
  std::string permissions;       ///< signed permissions document for identity_cert's subject (file path, .p7s)
};

/// The `dds` section.
struct DdsConfig {
  bool enabled = false;                        ///< the engine creates a DdsSink only when true
  int domain_id = 0;                           ///< 0..232 (RTPS port arithmetic for UDP)
  DdsTransport transport = DdsTransport::kShm;
  std::vector<std::string> interfaces{"127.0.0.1"};     ///< UDP: IPv4 addresses allowed to send / receive
  std::vector<std::string> initial_peers{"127.0.0.1"};  ///< UDP: unicast discovery peers
  std::string discovery_server = "127.0.0.1:11811";     ///< kDiscoveryServer: "ipv4:port" of server id 0
  std::string participant_name = "shipnav";
  bool shipnav_topics = true;                  ///< NavState, InitReport, Health
  bool ros2_topics = true;                     ///< NavSatFix, Imu, Odometry (ROS 2 names and types)
  std::string map_frame = "map";               ///< ROS header.frame_id of Odometry (local ENU at the origin)
  std::string body_frame = "base_link";        ///< ROS child_frame_id / Imu frame (FLU)
  std::string gnss_frame = "gnss";             ///< ROS frame_id of NavSatFix
  /// Samples buffered between publish() and the publisher thread; when full the oldest is dropped (counted).
  int queue_depth = 64;

  DdsTopicConfig nav_state{true, "shipnav/nav_state", 0.0, DdsReliability::kReliable, DdsDurability::kVolatile,
                           10, 0.0};
  /// Transient-local with depth 1: a display that starts late still receives the last report.
  DdsTopicConfig init_report{true, "shipnav/init_report", 0.0, DdsReliability::kReliable,
                             DdsDurability::kTransientLocal, 1, 0.0};
  DdsTopicConfig health{true, "shipnav/health", 1.0, DdsReliability::kReliable, DdsDurability::kVolatile, 10, 0.0};
  DdsTopicConfig navsatfix{true, "rt/shipnav/fix", 10.0, DdsReliability::kReliable, DdsDurability::kVolatile, 10,
                           0.0};
  DdsTopicConfig imu{true, "rt/shipnav/imu", 0.0, DdsReliability::kReliable, DdsDurability::kVolatile, 10, 0.0};
  DdsTopicConfig odometry{true, "rt/shipnav/odom", 0.0, DdsReliability::kReliable, DdsDurability::kVolatile, 10,
                          0.0};

  DdsSecurityConfig security;

  /// Throws std::invalid_argument naming the field ("dds.domain_id: ...").
  void validate() const;
};

}  // namespace shipnav::io

namespace shipnav::io {

/// The security files of `identity` in a directory written by scripts/dds_certs.sh:
/// DIR/identity_ca.pem, DIR/permissions_ca.pem, DIR/governance.p7s, DIR/<identity>/cert.pem,
/// DIR/<identity>/key.pem, DIR/<identity>/permissions.p7s (enabled = true).
DdsSecurityConfig security_from_directory(const std::string& dir, const std::string& identity);

}  // namespace shipnav::io

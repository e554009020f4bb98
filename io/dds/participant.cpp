#include "io/dds/participant.hpp"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/rtps/attributes/ServerAttributes.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include <memory>
#include <string>

#include "nav_msgs/msg/OdometryPubSubTypes.h"
#include "sensor_msgs/msg/ImuPubSubTypes.h"
#include "sensor_msgs/msg/NavSatFixPubSubTypes.h"
#include "shipnav_msgs/msg/ShipnavPubSubTypes.h"

namespace shipnav::io::dds::detail {

namespace {

using eprosima::fastrtps::rtps::IPLocator;
using eprosima::fastrtps::rtps::Locator_t;

Locator_t udp_locator(const std::string& ip, std::uint32_t port) {
  Locator_t l;
  l.kind = LOCATOR_KIND_UDPv4;
  IPLocator::setIPv4(l, ip);
  l.port = port;
  return l;
}

void add_property(fdds::DomainParticipantQos& q, const std::string& name, const std::string& value) {
  q.properties().properties().emplace_back(name, value);
}

}  // namespace

fdds::DomainParticipantQos participant_qos(const DdsConfig& cfg, const std::string& name) {
  fdds::DomainParticipantQos q;
  q.name(name);
  // Builtin transports would announce over multicast on every interface of the host (ECOSYSTEM.md 2a).
  q.transport().use_builtin_transports = false;
  const bool shm = cfg.transport == DdsTransport::kShm || cfg.transport == DdsTransport::kShmUdp;
  const bool udp = cfg.transport != DdsTransport::kShm;
  if (shm) q.transport().user_transports.push_back(std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>());
  auto& builtin = q.wire_protocol().builtin;
  if (udp) {
    auto t = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
    t->interfaceWhiteList = cfg.interfaces;
    q.transport().user_transports.push_back(t);
    // Unicast only: metatraffic and user data on the allow-listed addresses (port 0: the RTPS well-known
    // port of this participant id), discovery to the configured peers; no multicast locator at all.
    for (const auto& ip : cfg.interfaces) {
      builtin.metatrafficUnicastLocatorList.push_back(udp_locator(ip, 0));
      q.wire_protocol().default_unicast_locator_list.push_back(udp_locator(ip, 0));
    }
    if (cfg.transport != DdsTransport::kDiscoveryServer) {
      for (const auto& ip : cfg.initial_peers) builtin.initialPeersList.push_back(udp_locator(ip, 0));
    }
  }
  if (cfg.transport == DdsTransport::kDiscoveryServer) {
    const auto colon = cfg.discovery_server.rfind(':');
    eprosima::fastdds::rtps::RemoteServerAttributes server;
    // Server id 0 with the default prefix, as `fastdds discovery -i 0` and ROS_DISCOVERY_SERVER use it.
    eprosima::fastdds::rtps::get_server_client_default_guidPrefix(0, server.guidPrefix);
    server.metatrafficUnicastLocatorList.push_back(udp_locator(
        cfg.discovery_server.substr(0, colon), static_cast<std::uint32_t>(std::stoul(cfg.discovery_server.substr(colon + 1)))));
    builtin.discovery_config.discoveryProtocol = eprosima::fastrtps::rtps::DiscoveryProtocol_t::CLIENT;
    builtin.discovery_config.m_DiscoveryServers.push_back(server);
  }
  if (cfg.security.enabled) {
    const auto& s = cfg.security;
    add_property(q, "dds.sec.auth.plugin", "builtin.PKI-DH");
    add_property(q, "dds.sec.auth.builtin.PKI-DH.identity_ca", "file://" + s.identity_ca);
    add_property(q, "dds.sec.auth.builtin.PKI-DH.identity_certificate", "file://" + s.identity_cert);
    add_property(q, "dds.sec.auth.builtin.PKI-DH.private_key", "file://" + s.private_key);
    add_property(q, "dds.sec.access.plugin", "builtin.Access-Permissions");
    add_property(q, "dds.sec.access.builtin.Access-Permissions.permissions_ca", "file://" + s.permissions_ca);
    add_property(q, "dds.sec.access.builtin.Access-Permissions.governance", "file://" + s.governance);
    add_property(q, "dds.sec.access.builtin.Access-Permissions.permissions", "file://" + s.permissions);
    add_property(q, "dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
  }
  return q;
}

fdds::DomainParticipant* create_participant(const DdsConfig& cfg, const std::string& name) {
  cfg.validate();
  fdds::DomainParticipant* p = fdds::DomainParticipantFactory::get_instance()->create_participant(
      static_cast<fdds::DomainId_t>(cfg.domain_id), participant_qos(cfg, name));
  if (p == nullptr) {
    throw DdsError("dds: cannot create the participant on domain " + std::to_string(cfg.domain_id) +
                   (cfg.security.enabled ? " (security on: check the certificate, key and signed documents)" : ""));
  }
  return p;
}

void destroy_participant(fdds::DomainParticipant* p) {
  if (p == nullptr) return;
  p->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(p);
}

fdds::TypeSupport make_type_support(DdsTopic t) {
  switch (t) {
    case DdsTopic::kNavState: return fdds::TypeSupport(new shipnav_msgs::msg::NavStatePubSubType());
    case DdsTopic::kInitReport: return fdds::TypeSupport(new shipnav_msgs::msg::InitReportPubSubType());
    case DdsTopic::kHealth: return fdds::TypeSupport(new shipnav_msgs::msg::HealthPubSubType());
    case DdsTopic::kNavSatFix: return fdds::TypeSupport(new sensor_msgs::msg::NavSatFixPubSubType());
    case DdsTopic::kImu: return fdds::TypeSupport(new sensor_msgs::msg::ImuPubSubType());
    case DdsTopic::kOdometry: return fdds::TypeSupport(new nav_msgs::msg::OdometryPubSubType());
  }
  throw std::logic_error("dds: unknown topic");
}

fdds::Topic* create_topic(fdds::DomainParticipant* p, DdsTopic t, const std::string& name) {
  fdds::TypeSupport type = make_type_support(t);
  if (p->find_type(type.get_type_name()).empty()) {
    if (type.register_type(p) != ReturnCode_t::RETCODE_OK) {
      throw DdsError("dds: cannot register type " + type.get_type_name());
    }
  }
  fdds::Topic* topic = p->create_topic(name, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  if (topic == nullptr) throw DdsError("dds: cannot create topic " + name);
  return topic;
}

namespace {

template <class Qos>
void common_qos(Qos& q, DdsReliability rel, DdsDurability dur, int depth, double deadline_s) {
  q.reliability().kind =
      rel == DdsReliability::kReliable ? fdds::RELIABLE_RELIABILITY_QOS : fdds::BEST_EFFORT_RELIABILITY_QOS;
  q.durability().kind =
      dur == DdsDurability::kTransientLocal ? fdds::TRANSIENT_LOCAL_DURABILITY_QOS : fdds::VOLATILE_DURABILITY_QOS;
  q.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  q.history().depth = depth;
  q.resource_limits().max_samples = depth;
  q.resource_limits().max_instances = 1;
  q.resource_limits().max_samples_per_instance = depth;
  if (deadline_s > 0.0) q.deadline().period = eprosima::fastrtps::Duration_t(deadline_s);
}

}  // namespace

fdds::DataWriterQos writer_qos(const DdsTopicConfig& t) {
  fdds::DataWriterQos q = fdds::DATAWRITER_QOS_DEFAULT;
  common_qos(q, t.reliability, t.durability, t.history_depth, t.deadline_s);
  // Bounded: write() may wait at most 10 ms for history space (it never has to with KEEP_LAST).
  q.reliability().max_blocking_time = eprosima::fastrtps::Duration_t(0, 10000000);
  // Publisher thread and reader both on this host: data sharing off keeps SHM / UDP the only data paths and
  // makes a dead reader unable to hold writer-side loans.
  q.data_sharing().off();
  return q;
}

fdds::DataReaderQos reader_qos(const DdsTopicConfig& t, const DdsReaderOptions& o) {
  fdds::DataReaderQos q = fdds::DATAREADER_QOS_DEFAULT;
  common_qos(q, o.reliability.value_or(t.reliability), o.durability.value_or(t.durability), o.history_depth,
             o.deadline_s);
  q.data_sharing().off();
  return q;
}

TimeNs to_ns(const eprosima::fastrtps::rtps::Time_t& t) { return t.to_ns(); }

}  // namespace shipnav::io::dds::detail

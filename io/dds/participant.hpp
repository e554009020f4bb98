#pragma once
/// @file
/// @brief Internal to io/dds: participant QoS from a DdsConfig (transports, discovery, security), type
/// support per topic, and the QoS of writers / readers. Includes Fast DDS headers.
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <string>

#include "io/dds/dds_sink.hpp"
#include "io/dds/dds_subscriber.hpp"
#include "io/dds_config.hpp"

namespace shipnav::io::dds::detail {

// NOTE: not `namespace dds = ...` at global scope: Fast DDS 2.9 declares a global ::dds (ECOSYSTEM.md 2f).
namespace fdds = eprosima::fastdds::dds;

/// Participant QoS: builtin transports off; SHM and / or UDPv4 on the allow-listed interfaces with unicast
/// initial peers; discovery-server client; DDS Security properties when enabled.
fdds::DomainParticipantQos participant_qos(const DdsConfig& cfg, const std::string& name);

/// Creates the participant (validates cfg first). Throws std::invalid_argument / DdsError.
fdds::DomainParticipant* create_participant(const DdsConfig& cfg, const std::string& name);
/// Deletes every entity of the participant and the participant itself (null is fine).
void destroy_participant(fdds::DomainParticipant* p);

/// A new type support for the topic's generated type.
fdds::TypeSupport make_type_support(DdsTopic t);
/// Registers the type (if needed) and creates the topic. Throws DdsError.
fdds::Topic* create_topic(fdds::DomainParticipant* p, DdsTopic t, const std::string& name);

fdds::DataWriterQos writer_qos(const DdsTopicConfig& t);
fdds::DataReaderQos reader_qos(const DdsTopicConfig& t, const DdsReaderOptions& o);

/// "ns since 1970" of a Fast DDS time.
TimeNs to_ns(const eprosima::fastrtps::rtps::Time_t& t);

}  // namespace shipnav::io::dds::detail

#pragma once
/// @file
/// @brief A subscriber to the sink's topics that hands every received sample over as JSON (the IDL member
/// names, every member present): what `shipnav echo` uses, and the reference for writing a display. No Fast
/// DDS type appears here (pimpl).
#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "io/dds/dds_sink.hpp"
#include "io/dds_config.hpp"
#include "nav/time.hpp"

namespace shipnav::io::dds {

/// One received sample.
struct DdsSample {
  DdsTopic topic = DdsTopic::kNavState;
  std::string topic_name;
  std::string type_name;
  /// The message as JSON; empty (null) when DdsReaderOptions::decode_json is false.
  nlohmann::json data;
  std::uint64_t seq = 0;      ///< shipnav topics: the sink's per-topic counter; ROS topics: 0
  TimeNs t_ns = 0;            ///< the sample's own time (header stamp / t_ns)
  TimeNs source_timestamp_ns = 0;     ///< writer's clock at write() (DDS SampleInfo), ns since 1970
  TimeNs reception_timestamp_ns = 0;  ///< this reader's clock at reception, ns since 1970
};

struct DdsReaderOptions {
  std::vector<DdsTopic> topics;  ///< empty: every topic the config enables
  /// Reader QoS; nullopt: the same as the writer's in the config (the matching choice).
  std::optional<DdsReliability> reliability;
  std::optional<DdsDurability> durability;
  int history_depth = 100;       ///< KEEP_LAST depth of the reader
  double deadline_s = 0.0;       ///< requested deadline; 0: none. Misses are counted (deadline_missed()).
  bool decode_json = true;       ///< false: only seq / times are filled (cheap, for latency measurements)
};

class DdsSubscriber {
 public:
  using Callback = std::function<void(const DdsSample&)>;
  /// Creates a participant with the transports / security of `cfg` and one reader per topic. `on_sample` runs
  /// on a Fast DDS listener thread (one sample at a time per topic). Throws std::invalid_argument (bad config)
  /// or DdsError.
  DdsSubscriber(const DdsConfig& cfg, DdsReaderOptions options, Callback on_sample);
  ~DdsSubscriber();
  DdsSubscriber(const DdsSubscriber&) = delete;
  DdsSubscriber& operator=(const DdsSubscriber&) = delete;

  /// Writers currently matched with the topic's reader (0 when the topic is not subscribed).
  std::size_t matched_writers(DdsTopic t) const;
  bool wait_for_writers(DdsTopic t, std::size_t n, double timeout_s) const;
  /// Requested-deadline misses of the topic's reader so far.
  std::uint64_t deadline_missed(DdsTopic t) const;
  /// Samples received on the topic so far.
  std::uint64_t received(DdsTopic t) const;
  /// Samples Fast DDS reported lost (sequence gaps) on the topic so far.
  std::uint64_t lost(DdsTopic t) const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace shipnav::io::dds

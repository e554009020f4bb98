#pragma once
/// @file
/// @brief The DDS sink of the engine: publishes the navigation solution, the initialization report and the
/// health report on Fast DDS topics (shipnav's own types and, switchable, ROS 2 sensor_msgs/NavSatFix,
/// sensor_msgs/Imu and nav_msgs/Odometry in ENU / FLU). No Fast DDS type appears here (pimpl): this header
/// can be included anywhere; only io/dds/*.cpp include Fast DDS.
///
/// Threading and timing contract (non-blocking):
/// - publish(), publish_init_report() and publish_health() never block on DDS. They apply the per-topic rate
///   limit, copy the data into a bounded queue (DdsConfig::queue_depth) and return; a publisher thread owned
///   by the sink converts the data and calls DataWriter::write().
/// - When the queue is full the OLDEST queued item is dropped and counted (DdsSinkStats::dropped, and the
///   Health topic's dropped_samples), so the newest state always goes out. The only lock publish() takes is
///   the queue mutex, held for a copy; the writer side never holds it while writing.
/// - The writers use KEEP_LAST history with a bounded max_blocking_time (10 ms), so even the publisher thread
///   cannot be stalled for long by a slow or dead reliable reader; KEEP_LAST drops the oldest unacknowledged
///   sample for that reader instead.
/// - Rate limits are applied on the sample time (t_ns), not the wall clock, so replays are limited the same
///   way as live runs: a sample is published when at least 1/max_rate_hz has passed since the last
///   published one of that topic (with 1 % slack for jittery timestamps).
/// - All methods are thread-safe.
#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "filters/nav_solution.hpp"
#include "init/bias_initializer.hpp"
#include "io/dds_config.hpp"

namespace shipnav::io::dds {

/// The topics of the sink.
enum class DdsTopic : std::uint8_t { kNavState = 0, kInitReport, kHealth, kNavSatFix, kImu, kOdometry };
inline constexpr std::size_t kDdsTopicCount = 6;
inline constexpr std::array<DdsTopic, kDdsTopicCount> kAllDdsTopics{DdsTopic::kNavState,  DdsTopic::kInitReport,
                                                                    DdsTopic::kHealth,    DdsTopic::kNavSatFix,
                                                                    DdsTopic::kImu,       DdsTopic::kOdometry};
/// The config key of the topic ("nav_state", "init_report", "health", "navsatfix", "imu", "odometry").
const char* topic_key(DdsTopic t);
/// The topic from its config key; nullopt when unknown.
std::optional<DdsTopic> topic_from_key(const std::string& key);
/// The topic's settings in a config.
const DdsTopicConfig& topic_config(const DdsConfig& cfg, DdsTopic t);
/// Whether the config publishes this topic (shipnav_topics / ros2_topics and the topic's own enabled flag).
bool topic_enabled(const DdsConfig& cfg, DdsTopic t);
/// The DDS type name registered for the topic, as ROS 2 spells it ("sensor_msgs::msg::dds_::NavSatFix_").
std::string dds_type_name(DdsTopic t);

/// Process-wide: whether Fast DDS delivers data between participants of the same process directly (on by
/// default). Benchmarks and tests that measure a transport turn it off before creating their participants.
void set_intraprocess_delivery(bool enabled);

/// InitReport quality_flags bits.
inline constexpr std::uint32_t kInitUnobservableAxis = 1u << 0;  ///< some axis not observable
inline constexpr std::uint32_t kInitWarnings = 1u << 1;          ///< the strategy reported warnings
inline constexpr std::uint32_t kInitNoUncertainty = 1u << 2;     ///< some sigma is 0 (no uncertainty model)
inline constexpr std::uint32_t kInitNonFinite = 1u << 3;         ///< some bias or sigma is NaN / Inf
inline constexpr std::uint32_t kInitTruncated = 1u << 4;         ///< warnings / diagnostics did not all fit

/// IMU output at the solution time, already corrected by the caller (biases, scale factors removed).
struct ImuKinematics {
  Eigen::Vector3d omega_ib_b_radps = Eigen::Vector3d::Zero();  ///< angular rate, body FRD [rad/s]
  Eigen::Vector3d f_b_mps2 = Eigen::Vector3d::Zero();          ///< specific force, body FRD [m/s^2]
};

/// Counters of one topic.
struct DdsTopicStats {
  std::uint64_t offered = 0;       ///< samples handed to the sink for this topic
  std::uint64_t rate_limited = 0;  ///< skipped by the rate limit
  std::uint64_t dropped = 0;       ///< dropped from the full queue (oldest first)
  std::uint64_t published = 0;     ///< DataWriter::write() returned OK
  std::uint64_t write_failures = 0;
  std::uint64_t not_ready = 0;        ///< odometry before the first valid solution (no local ENU origin yet)
  std::uint64_t deadline_missed = 0;  ///< offered-deadline misses reported by the writer
};

struct DdsSinkStats {
  std::array<DdsTopicStats, kDdsTopicCount> topics{};
  std::uint64_t dropped_total = 0;   ///< queue items dropped (one item may carry several topics)
  std::size_t queue_high_water = 0;  ///< largest queue length seen
  const DdsTopicStats& operator[](DdsTopic t) const { return topics[static_cast<std::size_t>(t)]; }
};

/// Errors creating the DDS entities (participant, security plugins, topics, writers).
class DdsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class DdsSink {
 public:
  /// Creates the participant, topics and writers (disabled topics get none) and starts the publisher thread.
  /// Throws std::invalid_argument when cfg.validate() fails and DdsError when Fast DDS refuses (e.g. bad
  /// security files).
  explicit DdsSink(const DdsConfig& cfg);
  /// Publishes what is queued (up to 2 s), waits up to 1 s for reliable readers to acknowledge, then deletes
  /// the DDS entities.
  ~DdsSink();
  DdsSink(const DdsSink&) = delete;
  DdsSink& operator=(const DdsSink&) = delete;

  /// NavState, NavSatFix, Imu and Odometry (each subject to its rate limit). Without `imu` the rate fields are
  /// marked unknown (NavState.imu_valid false; sensor_msgs/Imu covariance[0] = -1).
  void publish(const filters::NavSolution& solution);
  void publish(const filters::NavSolution& solution, const ImuKinematics& imu);
  /// InitReport (transient-local by default: late joiners receive the last one).
  void publish_init_report(const std::string& strategy, const init::BiasEstimate& estimate, TimeNs t_ns);
  /// Health.
  void publish_health(const filters::HealthReport& health, TimeNs t_ns);

  /// Waits until the queue is empty and every reliable reader acknowledged what was written, up to
  /// timeout_s; true when both happened.
  bool flush(double timeout_s);

  DdsSinkStats stats() const;
  /// The DDS topic name of a topic ("" when the topic is disabled).
  std::string topic_name(DdsTopic t) const;
  /// Readers currently matched with the topic's writer.
  std::size_t matched_readers(DdsTopic t) const;
  /// Waits until at least `n` readers are matched with the topic's writer, up to timeout_s.
  bool wait_for_readers(DdsTopic t, std::size_t n, double timeout_s) const;

  struct Impl;

 private:
  void enqueue_solution(const filters::NavSolution& solution, const std::optional<ImuKinematics>& imu);
  std::unique_ptr<Impl> impl_;
};

}  // namespace shipnav::io::dds

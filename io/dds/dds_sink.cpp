#include "io/dds/dds_sink.hpp"

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastrtps/attributes/LibrarySettingsAttributes.h>
#include <fastrtps/xmlparser/XMLProfileManager.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>
#include <variant>

#include "io/dds/messages.hpp"
#include "io/dds/participant.hpp"

namespace shipnav::io::dds {

const char* topic_key(DdsTopic t) {
  switch (t) {
    case DdsTopic::kNavState: return "nav_state";
    case DdsTopic::kInitReport: return "init_report";
    case DdsTopic::kHealth: return "health";
    case DdsTopic::kNavSatFix: return "navsatfix";
    case DdsTopic::kImu: return "imu";
    case DdsTopic::kOdometry: return "odometry";
  }
  return "?";
}

std::optional<DdsTopic> topic_from_key(const std::string& key) {
  for (DdsTopic t : kAllDdsTopics) {
    if (key == topic_key(t)) return t;
  }
  return std::nullopt;
}

const DdsTopicConfig& topic_config(const DdsConfig& cfg, DdsTopic t) {
  switch (t) {
    case DdsTopic::kNavState: return cfg.nav_state;
    case DdsTopic::kInitReport: return cfg.init_report;
    case DdsTopic::kHealth: return cfg.health;
    case DdsTopic::kNavSatFix: return cfg.navsatfix;
    case DdsTopic::kImu: return cfg.imu;
    case DdsTopic::kOdometry: return cfg.odometry;
  }
  return cfg.nav_state;
}

bool topic_enabled(const DdsConfig& cfg, DdsTopic t) {
  const bool ros = t == DdsTopic::kNavSatFix || t == DdsTopic::kImu || t == DdsTopic::kOdometry;
  return (ros ? cfg.ros2_topics : cfg.shipnav_topics) && topic_config(cfg, t).enabled;
}

std::string dds_type_name(DdsTopic t) { return detail::make_type_support(t).get_type_name(); }

void set_intraprocess_delivery(bool enabled) {
  eprosima::fastrtps::LibrarySettingsAttributes att;
  att.intraprocess_delivery = enabled ? eprosima::fastrtps::INTRAPROCESS_FULL : eprosima::fastrtps::INTRAPROCESS_OFF;
  eprosima::fastrtps::xmlparser::XMLProfileManager::library_settings(att);
}

namespace {

namespace fdds = detail::fdds;

constexpr std::size_t idx(DdsTopic t) { return static_cast<std::size_t>(t); }
constexpr std::uint8_t bit(DdsTopic t) { return static_cast<std::uint8_t>(1u << idx(t)); }

struct SolutionItem {
  filters::NavSolution solution;
  std::optional<ImuKinematics> imu;
  std::uint8_t topics = 0;  ///< bit(topic) for every topic to write
  std::array<std::uint64_t, kDdsTopicCount> seq{};
};
struct InitItem {
  std::string strategy;
  init::BiasEstimate estimate;
  TimeNs t_ns = 0;
  std::uint64_t seq = 0;
};
struct HealthItem {
  filters::HealthReport health;
  TimeNs t_ns = 0;
  std::uint64_t seq = 0;
};
using Item = std::variant<SolutionItem, InitItem, HealthItem>;

std::uint8_t topics_of(const Item& item) {
  if (const auto* s = std::get_if<SolutionItem>(&item)) return s->topics;
  if (std::holds_alternative<InitItem>(item)) return bit(DdsTopic::kInitReport);
  return bit(DdsTopic::kHealth);
}

class WriterListener : public fdds::DataWriterListener {
 public:
  std::atomic<std::uint64_t> deadline_missed{0};
  void on_offered_deadline_missed(fdds::DataWriter*, const fdds::OfferedDeadlineMissedStatus&) override {
    deadline_missed.fetch_add(1, std::memory_order_relaxed);
  }
};

}  // namespace

struct DdsSink::Impl {
  DdsConfig cfg;
  fdds::DomainParticipant* participant = nullptr;
  fdds::Publisher* publisher = nullptr;
  std::array<fdds::DataWriter*, kDdsTopicCount> writers{};
  std::array<WriterListener, kDdsTopicCount> listeners;

  mutable std::mutex mutex;  ///< queue, rate limiter, stats
  std::condition_variable wake;
  std::condition_variable idle;
  std::deque<Item> queue;
  bool busy = false;
  bool stop = false;
  DdsSinkStats stats;
  std::array<std::optional<TimeNs>, kDdsTopicCount> last_accepted_ns{};
  std::array<std::uint64_t, kDdsTopicCount> next_seq{};
  std::optional<Geodetic> odom_origin;  ///< publisher thread only
  std::thread thread;

  /// Under `mutex`: the rate limit of topic t for a sample at t_ns (accepts and records, or counts a skip).
  bool accept(DdsTopic t, TimeNs t_ns) {
    if (writers[idx(t)] == nullptr) return false;
    DdsTopicStats& st = stats.topics[idx(t)];
    ++st.offered;
    const double rate = topic_config(cfg, t).max_rate_hz;
    auto& last = last_accepted_ns[idx(t)];
    if (rate > 0.0 && last) {
      // 1 % slack so that a 10 Hz limit on a 10 Hz stream with timestamp jitter keeps every sample.
      const double min_gap_ns = 0.99e9 / rate;
      if (static_cast<double>(t_ns - *last) < min_gap_ns && t_ns >= *last) {
        ++st.rate_limited;
        return false;
      }
    }
    last = t_ns;
    return true;
  }

  /// Under `mutex`.
  void push(Item item) {
    if (queue.size() >= static_cast<std::size_t>(cfg.queue_depth)) {
      const std::uint8_t mask = topics_of(queue.front());
      for (DdsTopic t : kAllDdsTopics) {
        if (mask & bit(t)) ++stats.topics[idx(t)].dropped;
      }
      ++stats.dropped_total;
      queue.pop_front();
    }
    queue.push_back(std::move(item));
    stats.queue_high_water = std::max(stats.queue_high_water, queue.size());
    wake.notify_one();
  }

  template <class Msg>
  void write(DdsTopic t, Msg& m) {
    const bool ok = writers[idx(t)]->write(&m);
    std::lock_guard<std::mutex> lock(mutex);
    ++(ok ? stats.topics[idx(t)].published : stats.topics[idx(t)].write_failures);
  }

  void process(Item& item) {
    if (auto* s = std::get_if<SolutionItem>(&item)) {
      if (s->topics & bit(DdsTopic::kNavState)) {
        auto m = msg::make_nav_state(s->solution, s->imu, s->seq[idx(DdsTopic::kNavState)]);
        write(DdsTopic::kNavState, m);
      }
      if (s->topics & bit(DdsTopic::kNavSatFix)) {
        auto m = msg::make_navsatfix(s->solution, cfg.gnss_frame);
        write(DdsTopic::kNavSatFix, m);
      }
      if (s->topics & bit(DdsTopic::kImu)) {
        auto m = msg::make_imu(s->solution, s->imu, cfg.body_frame);
        write(DdsTopic::kImu, m);
      }
      if (s->topics & bit(DdsTopic::kOdometry)) {
        if (!odom_origin && s->solution.valid) odom_origin = s->solution.state.kin.pos;
        if (odom_origin) {
          auto m = msg::make_odometry(s->solution, s->imu, *odom_origin, cfg.map_frame, cfg.body_frame);
          write(DdsTopic::kOdometry, m);
        } else {
          // NOTE: the local ENU origin is the first valid solution; before it there is no odometry.
          std::lock_guard<std::mutex> lock(mutex);
          ++stats.topics[idx(DdsTopic::kOdometry)].not_ready;
        }
      }
    } else if (auto* i = std::get_if<InitItem>(&item)) {
      auto m = msg::make_init_report(i->t_ns, i->strategy, i->estimate, i->seq);
      write(DdsTopic::kInitReport, m);
    } else if (auto* h = std::get_if<HealthItem>(&item)) {
      std::uint64_t dropped = 0;
      {
        std::lock_guard<std::mutex> lock(mutex);
        dropped = stats.dropped_total;
      }
      auto m = msg::make_health(h->t_ns, h->health, dropped, h->seq);
      write(DdsTopic::kHealth, m);
    }
  }

  void run() {
    std::unique_lock<std::mutex> lock(mutex);
    for (;;) {
      wake.wait(lock, [this] { return stop || !queue.empty(); });
      if (queue.empty()) break;  // stop requested and nothing left
      Item item = std::move(queue.front());
      queue.pop_front();
      busy = true;
      lock.unlock();
      process(item);
      lock.lock();
      busy = false;
      if (queue.empty()) idle.notify_all();
    }
    idle.notify_all();
  }
};

DdsSink::DdsSink(const DdsConfig& cfg) : impl_(std::make_unique<Impl>()) {
  impl_->cfg = cfg;
  impl_->participant = detail::create_participant(cfg, cfg.participant_name);
  try {
    impl_->publisher = impl_->participant->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
    if (impl_->publisher == nullptr) throw DdsError("dds: cannot create the publisher");
    for (DdsTopic t : kAllDdsTopics) {
      if (!topic_enabled(cfg, t)) continue;
      const DdsTopicConfig& tc = topic_config(cfg, t);
      fdds::Topic* topic = detail::create_topic(impl_->participant, t, tc.name);
      fdds::DataWriter* w = impl_->publisher->create_datawriter(topic, detail::writer_qos(tc),
                                                                &impl_->listeners[idx(t)],
                                                                fdds::StatusMask::offered_deadline_missed());
      if (w == nullptr) throw DdsError(std::string("dds: cannot create the writer of ") + tc.name);
      impl_->writers[idx(t)] = w;
    }
  } catch (...) {
    detail::destroy_participant(impl_->participant);
    throw;
  }
  impl_->thread = std::thread([impl = impl_.get()] { impl->run(); });
}

DdsSink::~DdsSink() {
  flush(2.0);
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->stop = true;
    impl_->queue.clear();
  }
  impl_->wake.notify_all();
  if (impl_->thread.joinable()) impl_->thread.join();
  detail::destroy_participant(impl_->participant);
}

void DdsSink::enqueue_solution(const filters::NavSolution& solution, const std::optional<ImuKinematics>& imu) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  SolutionItem item;
  for (DdsTopic t : {DdsTopic::kNavState, DdsTopic::kNavSatFix, DdsTopic::kImu, DdsTopic::kOdometry}) {
    if (impl_->accept(t, solution.t_ns)) {
      item.topics |= bit(t);
      item.seq[idx(t)] = impl_->next_seq[idx(t)]++;
    }
  }
  if (item.topics == 0) return;
  item.solution = solution;
  item.imu = imu;
  impl_->push(std::move(item));
}

void DdsSink::publish(const filters::NavSolution& solution) { enqueue_solution(solution, std::nullopt); }

void DdsSink::publish(const filters::NavSolution& solution, const ImuKinematics& imu) {
  enqueue_solution(solution, imu);
}

void DdsSink::publish_init_report(const std::string& strategy, const init::BiasEstimate& estimate, TimeNs t_ns) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  if (!impl_->accept(DdsTopic::kInitReport, t_ns)) return;
  impl_->push(InitItem{strategy, estimate, t_ns, impl_->next_seq[idx(DdsTopic::kInitReport)]++});
}

void DdsSink::publish_health(const filters::HealthReport& health, TimeNs t_ns) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  if (!impl_->accept(DdsTopic::kHealth, t_ns)) return;
  impl_->push(HealthItem{health, t_ns, impl_->next_seq[idx(DdsTopic::kHealth)]++});
}

bool DdsSink::flush(double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  {
    std::unique_lock<std::mutex> lock(impl_->mutex);
    if (!impl_->idle.wait_until(lock, deadline, [this] { return impl_->queue.empty() && !impl_->busy; })) {
      return false;
    }
  }
  bool acked = true;
  for (fdds::DataWriter* w : impl_->writers) {
    if (w == nullptr) continue;
    const double left = std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
    if (w->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(std::max(left, 0.0))) !=
        ReturnCode_t::RETCODE_OK) {
      acked = false;
    }
  }
  return acked;
}

DdsSinkStats DdsSink::stats() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  DdsSinkStats s = impl_->stats;
  for (DdsTopic t : kAllDdsTopics) {
    s.topics[idx(t)].deadline_missed = impl_->listeners[idx(t)].deadline_missed.load(std::memory_order_relaxed);
  }
  return s;
}

std::string DdsSink::topic_name(DdsTopic t) const {
  return impl_->writers[idx(t)] == nullptr ? std::string() : topic_config(impl_->cfg, t).name;
}

std::size_t DdsSink::matched_readers(DdsTopic t) const {
  fdds::DataWriter* w = impl_->writers[idx(t)];
  if (w == nullptr) return 0;
  fdds::PublicationMatchedStatus st;
  w->get_publication_matched_status(st);
  return static_cast<std::size_t>(st.current_count);
}

bool DdsSink::wait_for_readers(DdsTopic t, std::size_t n, double timeout_s) const {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (matched_readers(t) < n) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

}  // namespace shipnav::io::dds

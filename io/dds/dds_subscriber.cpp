#include "io/dds/dds_subscriber.hpp"

#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>

#include <atomic>
#include <chrono>
#include <thread>

#include "io/dds/messages.hpp"
#include "io/dds/participant.hpp"

namespace shipnav::io::dds {

namespace {

namespace fdds = detail::fdds;

constexpr std::size_t idx(DdsTopic t) { return static_cast<std::size_t>(t); }

/// Takes every available sample of one topic and hands it over.
template <class Msg>
class Reader : public fdds::DataReaderListener {
 public:
  Reader(DdsTopic topic, std::string topic_name, std::string type_name, bool decode,
         const DdsSubscriber::Callback* cb)
      : topic_(topic), topic_name_(std::move(topic_name)), type_name_(std::move(type_name)), decode_(decode), cb_(cb) {}

  std::atomic<std::uint64_t> received{0};
  std::atomic<std::uint64_t> deadline_missed{0};
  std::atomic<std::uint64_t> lost{0};

  void on_data_available(fdds::DataReader* reader) override {
    Msg m;
    fdds::SampleInfo info;
    while (reader->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      received.fetch_add(1, std::memory_order_relaxed);
      DdsSample s;
      s.topic = topic_;
      s.topic_name = topic_name_;
      s.type_name = type_name_;
      fill_ids(m, s);
      s.source_timestamp_ns = detail::to_ns(info.source_timestamp);
      s.reception_timestamp_ns = detail::to_ns(info.reception_timestamp);
      if (decode_) s.data = msg::to_json(m);
      if (*cb_) (*cb_)(s);
    }
  }
  void on_requested_deadline_missed(fdds::DataReader*, const fdds::RequestedDeadlineMissedStatus&) override {
    deadline_missed.fetch_add(1, std::memory_order_relaxed);
  }
  void on_sample_lost(fdds::DataReader*, const fdds::SampleLostStatus&) override {
    lost.fetch_add(1, std::memory_order_relaxed);
  }

 private:
  template <class M>
  static void fill_ids(const M& m, DdsSample& s) {
    if constexpr (std::is_same_v<M, shipnav_msgs::msg::NavState> || std::is_same_v<M, shipnav_msgs::msg::InitReport> ||
                  std::is_same_v<M, shipnav_msgs::msg::Health>) {
      s.seq = m.seq();
      s.t_ns = m.t_ns();
    } else {
      s.t_ns = msg::from_time(m.header().stamp());
    }
  }

  DdsTopic topic_;
  std::string topic_name_;
  std::string type_name_;
  bool decode_;
  const DdsSubscriber::Callback* cb_;
};

}  // namespace

struct DdsSubscriber::Impl {
  Callback callback;
  fdds::DomainParticipant* participant = nullptr;
  fdds::Subscriber* subscriber = nullptr;
  std::array<fdds::DataReader*, kDdsTopicCount> readers{};
  std::array<std::unique_ptr<fdds::DataReaderListener>, kDdsTopicCount> listeners;

  template <class F>
  auto with_listener(DdsTopic t, F&& f) const {
    fdds::DataReaderListener* l = listeners[idx(t)].get();
    switch (t) {
      case DdsTopic::kNavState: return f(static_cast<Reader<shipnav_msgs::msg::NavState>*>(l));
      case DdsTopic::kInitReport: return f(static_cast<Reader<shipnav_msgs::msg::InitReport>*>(l));
      case DdsTopic::kHealth: return f(static_cast<Reader<shipnav_msgs::msg::Health>*>(l));
      case DdsTopic::kNavSatFix: return f(static_cast<Reader<sensor_msgs::msg::NavSatFix>*>(l));
      case DdsTopic::kImu: return f(static_cast<Reader<sensor_msgs::msg::Imu>*>(l));
      case DdsTopic::kOdometry: return f(static_cast<Reader<nav_msgs::msg::Odometry>*>(l));
    }
    return f(static_cast<Reader<shipnav_msgs::msg::NavState>*>(l));
  }
};

namespace {

std::unique_ptr<fdds::DataReaderListener> make_reader(DdsTopic t, const std::string& name, bool decode,
                                                      const DdsSubscriber::Callback* cb) {
  const std::string type = dds_type_name(t);
  switch (t) {
    case DdsTopic::kNavState: return std::make_unique<Reader<shipnav_msgs::msg::NavState>>(t, name, type, decode, cb);
    case DdsTopic::kInitReport:
      return std::make_unique<Reader<shipnav_msgs::msg::InitReport>>(t, name, type, decode, cb);
    case DdsTopic::kHealth: return std::make_unique<Reader<shipnav_msgs::msg::Health>>(t, name, type, decode, cb);
    case DdsTopic::kNavSatFix:
      return std::make_unique<Reader<sensor_msgs::msg::NavSatFix>>(t, name, type, decode, cb);
    case DdsTopic::kImu: return std::make_unique<Reader<sensor_msgs::msg::Imu>>(t, name, type, decode, cb);
    case DdsTopic::kOdometry: return std::make_unique<Reader<nav_msgs::msg::Odometry>>(t, name, type, decode, cb);
  }
  throw std::logic_error("dds: unknown topic");
}

}  // namespace

DdsSubscriber::DdsSubscriber(const DdsConfig& cfg, DdsReaderOptions options, Callback on_sample)
    : impl_(std::make_unique<Impl>()) {
  impl_->callback = std::move(on_sample);
  if (options.history_depth < 1) throw std::invalid_argument("dds reader: history_depth must be >= 1");
  if (!(options.deadline_s >= 0.0)) throw std::invalid_argument("dds reader: deadline_s must be >= 0");
  std::vector<DdsTopic> topics = options.topics;
  if (topics.empty()) {
    for (DdsTopic t : kAllDdsTopics) {
      if (topic_enabled(cfg, t)) topics.push_back(t);
    }
  }
  impl_->participant = detail::create_participant(cfg, cfg.participant_name + "_reader");
  try {
    impl_->subscriber = impl_->participant->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
    if (impl_->subscriber == nullptr) throw DdsError("dds: cannot create the subscriber");
    for (DdsTopic t : topics) {
      if (impl_->readers[idx(t)] != nullptr) continue;
      const DdsTopicConfig& tc = topic_config(cfg, t);
      fdds::Topic* topic = detail::create_topic(impl_->participant, t, tc.name);
      impl_->listeners[idx(t)] = make_reader(t, tc.name, options.decode_json, &impl_->callback);
      fdds::DataReader* r =
          impl_->subscriber->create_datareader(topic, detail::reader_qos(tc, options), impl_->listeners[idx(t)].get());
      if (r == nullptr) throw DdsError("dds: cannot create the reader of " + tc.name);
      impl_->readers[idx(t)] = r;
    }
  } catch (...) {
    detail::destroy_participant(impl_->participant);
    throw;
  }
}

DdsSubscriber::~DdsSubscriber() {
  // Readers first (no callback may run once the listeners go away).
  for (auto*& r : impl_->readers) {
    if (r != nullptr) {
      r->set_listener(nullptr);
      impl_->subscriber->delete_datareader(r);
      r = nullptr;
    }
  }
  detail::destroy_participant(impl_->participant);
}

std::size_t DdsSubscriber::matched_writers(DdsTopic t) const {
  fdds::DataReader* r = impl_->readers[idx(t)];
  if (r == nullptr) return 0;
  fdds::SubscriptionMatchedStatus st;
  r->get_subscription_matched_status(st);
  return static_cast<std::size_t>(st.current_count);
}

bool DdsSubscriber::wait_for_writers(DdsTopic t, std::size_t n, double timeout_s) const {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (matched_writers(t) < n) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

std::uint64_t DdsSubscriber::deadline_missed(DdsTopic t) const {
  if (!impl_->listeners[idx(t)]) return 0;
  return impl_->with_listener(t, [](auto* r) { return r->deadline_missed.load(); });
}

std::uint64_t DdsSubscriber::received(DdsTopic t) const {
  if (!impl_->listeners[idx(t)]) return 0;
  return impl_->with_listener(t, [](auto* r) { return r->received.load(); });
}

std::uint64_t DdsSubscriber::lost(DdsTopic t) const {
  if (!impl_->listeners[idx(t)]) return 0;
  return impl_->with_listener(t, [](auto* r) { return r->lost.load(); });
}

}  // namespace shipnav::io::dds

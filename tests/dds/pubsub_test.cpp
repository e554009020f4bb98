// In-process publish / subscribe through the DdsSink and DdsSubscriber over shared memory (discovery over
// SHM; data between two participants of one process may take Fast DDS's intraprocess path). Each test has
// its own domain id (101-109).
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <map>
#include <mutex>
#include <thread>
#include <vector>

#include "dds_test_util.hpp"
#include "io/dds/dds_sink.hpp"
#include "io/dds/dds_subscriber.hpp"

namespace shipnav::io::dds {
namespace {

using dds_test::make_config;
using dds_test::wait_until;

constexpr double kMatchTimeoutS = 10.0;  // SHM discovery takes ~0.1 s here; generous for a loaded CI machine

/// Collects the samples per topic.
struct Collector {
  std::mutex m;
  std::map<DdsTopic, std::vector<DdsSample>> samples;
  DdsSubscriber::Callback callback() {
    return [this](const DdsSample& s) {
      std::lock_guard<std::mutex> lock(m);
      samples[s.topic].push_back(s);
    };
  }
  std::size_t count(DdsTopic t) {
    std::lock_guard<std::mutex> lock(m);
    return samples[t].size();
  }
  std::vector<DdsSample> get(DdsTopic t) {
    std::lock_guard<std::mutex> lock(m);
    return samples[t];
  }
};

TEST(DdsPubSub, EveryTypeRoundTripsFieldByField) {
  const DdsConfig cfg = make_config(101);
  DdsSink sink(cfg);
  Collector c;
  DdsSubscriber sub(cfg, {}, c.callback());
  for (DdsTopic t : kAllDdsTopics) ASSERT_TRUE(sink.wait_for_readers(t, 1, kMatchTimeoutS)) << topic_key(t);

  const TimeNs t0 = 1'760'000'000'123'456'789;
  const filters::NavSolution s0 = dds_test::make_solution(t0, 1.0);
  const filters::NavSolution s1 = dds_test::make_solution(t0 + 10'000'000, 1.001);
  const ImuKinematics imu = dds_test::make_imu();
  sink.publish(s0);       // without IMU rates
  sink.publish(s1, imu);  // with
  const init::BiasEstimate e = dds_test::make_estimate();
  sink.publish_init_report("butterworth", e, t0 + 5);
  sink.publish_health(s1.health, t0 + 7);
  ASSERT_TRUE(sink.flush(5.0));

  ASSERT_TRUE(wait_until([&] { return c.count(DdsTopic::kNavState) == 2 && c.count(DdsTopic::kImu) == 2 &&
                                      c.count(DdsTopic::kNavSatFix) == 2 && c.count(DdsTopic::kOdometry) == 2 &&
                                      c.count(DdsTopic::kInitReport) == 1 && c.count(DdsTopic::kHealth) == 1; },
                         5.0));
  const auto nav = c.get(DdsTopic::kNavState);
  dds_test::expect_nav_state(nav[0].data, s0, nullptr, 0);
  dds_test::expect_nav_state(nav[1].data, s1, &imu, 1);
  EXPECT_EQ(nav[1].seq, 1u);
  EXPECT_EQ(nav[1].t_ns, s1.t_ns);
  EXPECT_GT(nav[1].source_timestamp_ns, 0);
  dds_test::expect_init_report(c.get(DdsTopic::kInitReport)[0].data, "butterworth", e, t0 + 5, 0);
  dds_test::expect_health(c.get(DdsTopic::kHealth)[0].data, s1.health, t0 + 7, 0, 0);
  const auto fix = c.get(DdsTopic::kNavSatFix);
  dds_test::expect_navsatfix(fix[0].data, s0, cfg.gnss_frame);
  dds_test::expect_navsatfix(fix[1].data, s1, cfg.gnss_frame);
  const auto imu_msgs = c.get(DdsTopic::kImu);
  dds_test::expect_imu(imu_msgs[0].data, s0, nullptr, cfg.body_frame);
  dds_test::expect_imu(imu_msgs[1].data, s1, &imu, cfg.body_frame);
  const auto odom = c.get(DdsTopic::kOdometry);
  // The ENU origin is the first valid solution: s0 sits at the origin.
  dds_test::expect_odometry(odom[0].data, s0, s0.state.kin.pos, nullptr, cfg);
  dds_test::expect_odometry(odom[1].data, s1, s0.state.kin.pos, &imu, cfg);

  const DdsSinkStats st = sink.stats();
  EXPECT_EQ(st[DdsTopic::kNavState].published, 2u);
  EXPECT_EQ(st[DdsTopic::kInitReport].published, 1u);
  EXPECT_EQ(st.dropped_total, 0u);
}

TEST(DdsPubSub, TypeAndTopicNamesAreWhatRos2Expects) {
  // rosidl's DDS IDL: <pkg>::msg::dds_::<Msg>_ ; ROS topic /x/y is the DDS topic rt/x/y.
  EXPECT_EQ(dds_type_name(DdsTopic::kNavSatFix), "sensor_msgs::msg::dds_::NavSatFix_");
  EXPECT_EQ(dds_type_name(DdsTopic::kImu), "sensor_msgs::msg::dds_::Imu_");
  EXPECT_EQ(dds_type_name(DdsTopic::kOdometry), "nav_msgs::msg::dds_::Odometry_");
  EXPECT_EQ(dds_type_name(DdsTopic::kNavState), "shipnav_msgs::msg::dds_::NavState_");
  EXPECT_EQ(dds_type_name(DdsTopic::kInitReport), "shipnav_msgs::msg::dds_::InitReport_");
  EXPECT_EQ(dds_type_name(DdsTopic::kHealth), "shipnav_msgs::msg::dds_::Health_");
  DdsConfig cfg = make_config(102);
  DdsSink sink(cfg);
  EXPECT_EQ(sink.topic_name(DdsTopic::kNavSatFix), "rt/shipnav/fix");
  EXPECT_EQ(sink.topic_name(DdsTopic::kImu), "rt/shipnav/imu");
  EXPECT_EQ(sink.topic_name(DdsTopic::kOdometry), "rt/shipnav/odom");
  EXPECT_EQ(sink.topic_name(DdsTopic::kNavState), "shipnav/nav_state");
  // A reader matches only when topic name and type name agree; it receives what the sink writes.
  Collector c;
  DdsSubscriber sub(cfg, {{DdsTopic::kNavSatFix}, {}, {}, 10, 0.0, true}, c.callback());
  ASSERT_TRUE(sink.wait_for_readers(DdsTopic::kNavSatFix, 1, kMatchTimeoutS));
  sink.publish(dds_test::make_solution(1'000'000'000));
  ASSERT_TRUE(wait_until([&] { return c.count(DdsTopic::kNavSatFix) == 1; }, 5.0));
  EXPECT_EQ(c.get(DdsTopic::kNavSatFix)[0].type_name, "sensor_msgs::msg::dds_::NavSatFix_");
  EXPECT_EQ(c.get(DdsTopic::kNavSatFix)[0].topic_name, "rt/shipnav/fix");
  // ROS topics switched off: no ROS writers at all.
  cfg.ros2_topics = false;
  cfg.domain_id = 109;
  DdsSink no_ros(cfg);
  EXPECT_EQ(no_ros.topic_name(DdsTopic::kNavSatFix), "");
  EXPECT_EQ(no_ros.topic_name(DdsTopic::kNavState), "shipnav/nav_state");
}

TEST(DdsPubSub, BestEffortReaderReceivesFromReliableWriter) {
  const DdsConfig cfg = make_config(103);
  ASSERT_EQ(cfg.nav_state.reliability, DdsReliability::kReliable);
  DdsSink sink(cfg);
  Collector c;
  DdsReaderOptions o;
  o.topics = {DdsTopic::kNavState};
  o.reliability = DdsReliability::kBestEffort;
  DdsSubscriber sub(cfg, o, c.callback());
  // Discovery is matched on each side separately: a best-effort reader drops what a writer sends before the
  // reader itself has matched that writer (nothing is resent), so wait for both sides.
  ASSERT_TRUE(sink.wait_for_readers(DdsTopic::kNavState, 1, kMatchTimeoutS));
  ASSERT_TRUE(sub.wait_for_writers(DdsTopic::kNavState, 1, kMatchTimeoutS));
  constexpr int kN = 20;
  for (int i = 0; i < kN; ++i) {
    sink.publish(dds_test::make_solution(1'000'000'000 + TimeNs{i} * 10'000'000));
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  // Best effort on a local transport loses nothing in practice; at least most must arrive (and the reader
  // matched at all, which a best-effort writer / reliable reader pair would not).
  ASSERT_TRUE(wait_until([&] { return c.count(DdsTopic::kNavState) >= kN / 2; }, 5.0))
      << c.count(DdsTopic::kNavState) << " received, " << sink.stats()[DdsTopic::kNavState].published << " written";
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_LE(c.count(DdsTopic::kNavState), static_cast<std::size_t>(kN));
}

TEST(DdsPubSub, LateJoiningReaderGetsTheLastInitReport) {
  const DdsConfig cfg = make_config(104);
  DdsSink sink(cfg);
  init::BiasEstimate e = dds_test::make_estimate();
  sink.publish_init_report("mean", e, 1'000);
  e.bias[0] = 9e-6;
  sink.publish_init_report("butterworth", e, 2'000);
  ASSERT_TRUE(sink.flush(5.0));
  // The reader starts after the reports were written (nobody was listening then).
  Collector c;
  DdsSubscriber sub(cfg, {{DdsTopic::kInitReport}, {}, {}, 10, 0.0, true}, c.callback());
  ASSERT_TRUE(wait_until([&] { return c.count(DdsTopic::kInitReport) >= 1; }, kMatchTimeoutS));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const auto got = c.get(DdsTopic::kInitReport);
  ASSERT_EQ(got.size(), 1u);  // history depth 1: the last report only
  dds_test::expect_init_report(got[0].data, "butterworth", e, 2'000, 1);
  // A volatile topic gives a late joiner nothing.
  Collector v;
  sink.publish(dds_test::make_solution(3'000));
  ASSERT_TRUE(sink.flush(5.0));
  DdsSubscriber late(cfg, {{DdsTopic::kNavState}, {}, {}, 10, 0.0, true}, v.callback());
  ASSERT_TRUE(late.wait_for_writers(DdsTopic::kNavState, 1, kMatchTimeoutS));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_EQ(v.count(DdsTopic::kNavState), 0u);
}

TEST(DdsPubSub, DeadlineMissIsReportedOnBothSides) {
  DdsConfig cfg = make_config(105);
  cfg.nav_state.deadline_s = 0.05;
  DdsSink sink(cfg);
  Collector c;
  DdsReaderOptions o;
  o.topics = {DdsTopic::kNavState};
  o.deadline_s = 0.05;
  DdsSubscriber sub(cfg, o, c.callback());
  ASSERT_TRUE(sink.wait_for_readers(DdsTopic::kNavState, 1, kMatchTimeoutS));
  for (int i = 0; i < 10; ++i) {
    sink.publish(dds_test::make_solution(1'000'000'000 + TimeNs{i} * 10'000'000));
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_TRUE(wait_until([&] { return c.count(DdsTopic::kNavState) == 10; }, 5.0));
  // Then silence for 6 deadline periods.
  ASSERT_TRUE(wait_until([&] { return sub.deadline_missed(DdsTopic::kNavState) >= 1; }, 2.0));
  ASSERT_TRUE(wait_until([&] { return sink.stats()[DdsTopic::kNavState].deadline_missed >= 1; }, 2.0));
}

TEST(DdsPubSub, RateLimitOnSampleTime) {
  DdsConfig cfg = make_config(106);
  cfg.queue_depth = 1000;  // no reader and a tight loop: nothing may be dropped from the queue here
  cfg.navsatfix.max_rate_hz = 10.0;
  cfg.nav_state.max_rate_hz = 0.0;
  DdsSink sink(cfg);
  // 100 samples at 100 Hz of sample time: NavSatFix at 10 Hz keeps t = 0, 0.1, ..., 0.9 s.
  for (int i = 0; i < 100; ++i) sink.publish(dds_test::make_solution(5'000'000'000 + TimeNs{i} * 10'000'000));
  ASSERT_TRUE(sink.flush(5.0));
  const DdsSinkStats st = sink.stats();
  EXPECT_EQ(st[DdsTopic::kNavSatFix].offered, 100u);
  EXPECT_EQ(st[DdsTopic::kNavSatFix].published, 10u);
  EXPECT_EQ(st[DdsTopic::kNavSatFix].rate_limited, 90u);
  EXPECT_EQ(st[DdsTopic::kNavState].published, 100u);
}

TEST(DdsPubSub, StuckReaderNeverSlowsPublishAndTheOldestIsDropped) {
  DdsConfig cfg = make_config(107);
  cfg.queue_depth = 8;
  cfg.ros2_topics = false;
  DdsSink sink(cfg);
  // A reader whose callback blocks: it stops taking samples from the second one on.
  std::atomic<bool> release{false};
  std::atomic<int> got{0};
  DdsSubscriber sub(cfg, {{DdsTopic::kNavState}, {}, {}, 1, 0.0, false}, [&](const DdsSample&) {
    ++got;
    while (!release) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  });
  ASSERT_TRUE(sink.wait_for_readers(DdsTopic::kNavState, 1, kMatchTimeoutS));
  constexpr int kN = 5000;
  double max_call_s = 0.0;
  const auto t_start = std::chrono::steady_clock::now();
  for (int i = 0; i < kN; ++i) {
    const auto a = std::chrono::steady_clock::now();
    sink.publish(dds_test::make_solution(1'000'000'000 + TimeNs{i} * 5'000'000));
    max_call_s = std::max(max_call_s, std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count());
  }
  const double total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  // A publish() is a copy of ~2 kB under a mutex (~1 us). 50 ms allows for descheduling on a loaded 2-core
  // machine; a blocking publish behind a stuck reliable reader would take the writer's 10 ms blocking time or
  // more on every call, i.e. >= 50 s for 5000 calls, far beyond the 5 s total bound.
  EXPECT_LT(max_call_s, 0.05);
  EXPECT_LT(total_s, 5.0);
  const DdsSinkStats st = sink.stats();
  EXPECT_EQ(st[DdsTopic::kNavState].offered, static_cast<std::uint64_t>(kN));
  EXPECT_LE(st.queue_high_water, 8u);
  release = true;
  ASSERT_TRUE(wait_until([&] {
    const DdsSinkStats s = sink.stats();
    return s[DdsTopic::kNavState].published + s[DdsTopic::kNavState].write_failures +
               s[DdsTopic::kNavState].dropped == static_cast<std::uint64_t>(kN);
  }, 10.0));
  // Delivery to the released reader is asynchronous (its listener thread): wait for it, do not sample once.
  EXPECT_TRUE(wait_until([&] { return got.load() >= 1; }, 5.0));
}

}  // namespace
}  // namespace shipnav::io::dds

// Two processes: this test publishes through a DdsSink, the built `shipnav echo --json` subscribes in a
// child process (fork + exec). Covers SHM and UDP on 127.0.0.1, and a subscriber killed with SIGKILL
// mid-stream. Domains 110-119.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "dds_test_util.hpp"
#include "io/dds/dds_sink.hpp"

namespace shipnav::io::dds {
namespace {

using dds_test::make_config;

/// `shipnav echo` in a child process with its stdout in a pipe.
class Echo {
 public:
  explicit Echo(const std::vector<std::string>& args) {
    // Everything the child needs is prepared before fork(): between fork and exec only async-signal-safe
    // calls (this process has DDS threads that may hold the allocator lock).
    const std::string bin = std::string(SHIPNAV_BINARY_DIR) + "/app/shipnav";
    std::vector<std::string> all{bin, "echo"};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    int fds[2];
    if (::pipe(fds) != 0) throw std::runtime_error("pipe");
    pid_ = ::fork();
    if (pid_ < 0) throw std::runtime_error("fork");
    if (pid_ == 0) {
      ::dup2(fds[1], STDOUT_FILENO);
      ::close(fds[0]);
      ::close(fds[1]);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
    ::close(fds[1]);
    out_ = ::fdopen(fds[0], "r");
  }
  ~Echo() {
    if (pid_ > 0 && !reaped_) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
    if (out_) std::fclose(out_);
  }
  /// Reads stdout to EOF; returns the lines.
  std::vector<std::string> read_all() {
    std::vector<std::string> lines;
    std::string cur;
    int ch;
    while ((ch = std::fgetc(out_)) != EOF) {
      if (ch == '\n') {
        lines.push_back(cur);
        cur.clear();
      } else {
        cur.push_back(static_cast<char>(ch));
      }
    }
    return lines;
  }
  int wait() {
    int status = 0;
    ::waitpid(pid_, &status, 0);
    reaped_ = true;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
  }
  void kill9() {
    ::kill(pid_, SIGKILL);
    wait();
  }

 private:
  pid_t pid_ = -1;
  bool reaped_ = false;
  FILE* out_ = nullptr;
};

constexpr double kMatchTimeoutS = 20.0;  // the child has to start (dynamic loading) and discover

void every_type_two_processes(DdsTransport transport, int domain, const std::string& transport_arg) {
  const DdsConfig cfg = make_config(domain, transport);
  DdsSink sink(cfg);
  Echo echo({"--domain", std::to_string(domain), "--json", "--count", "6", "--timeout-s", "30", "--transport",
             transport_arg});
  for (DdsTopic t : kAllDdsTopics) ASSERT_TRUE(sink.wait_for_readers(t, 1, kMatchTimeoutS)) << topic_key(t);
  const TimeNs t0 = 1'760'000'100'000'000'000;
  const filters::NavSolution s = dds_test::make_solution(t0, 1.0);
  const ImuKinematics imu = dds_test::make_imu();
  const init::BiasEstimate e = dds_test::make_estimate();
  sink.publish(s, imu);
  sink.publish_init_report("ncc", e, t0 + 1);
  sink.publish_health(s.health, t0 + 2);
  ASSERT_TRUE(sink.flush(10.0));
  const std::vector<std::string> lines = echo.read_all();
  ASSERT_EQ(echo.wait(), 0);
  ASSERT_EQ(lines.size(), 6u);
  std::map<std::string, nlohmann::json> by_topic;
  for (const auto& l : lines) {
    const nlohmann::json j = nlohmann::json::parse(l);
    by_topic[j.at("topic").get<std::string>()] = j;
  }
  ASSERT_EQ(by_topic.size(), 6u);
  const auto& nav = by_topic.at("shipnav/nav_state");
  EXPECT_EQ(nav.at("type").get<std::string>(), "shipnav_msgs::msg::dds_::NavState_");
  dds_test::expect_nav_state(nav.at("data"), s, &imu, 0);
  dds_test::expect_init_report(by_topic.at("shipnav/init_report").at("data"), "ncc", e, t0 + 1, 0);
  dds_test::expect_health(by_topic.at("shipnav/health").at("data"), s.health, t0 + 2, 0, 0);
  EXPECT_EQ(by_topic.at("rt/shipnav/fix").at("type").get<std::string>(), "sensor_msgs::msg::dds_::NavSatFix_");
  dds_test::expect_navsatfix(by_topic.at("rt/shipnav/fix").at("data"), s, cfg.gnss_frame);
  EXPECT_EQ(by_topic.at("rt/shipnav/imu").at("type").get<std::string>(), "sensor_msgs::msg::dds_::Imu_");
  dds_test::expect_imu(by_topic.at("rt/shipnav/imu").at("data"), s, &imu, cfg.body_frame);
  EXPECT_EQ(by_topic.at("rt/shipnav/odom").at("type").get<std::string>(), "nav_msgs::msg::dds_::Odometry_");
  dds_test::expect_odometry(by_topic.at("rt/shipnav/odom").at("data"), s, s.state.kin.pos, &imu, cfg);
}

TEST(DdsTwoProcess, EveryTypeOverSharedMemory) { every_type_two_processes(DdsTransport::kShm, 110, "shm"); }

TEST(DdsTwoProcess, EveryTypeOverUdpLoopback) { every_type_two_processes(DdsTransport::kUdp, 111, "udp"); }

TEST(DdsTwoProcess, SigkilledSubscriberDoesNotDisturbThePublishingCadence) {
  DdsConfig cfg = make_config(112);
  cfg.ros2_topics = false;
  DdsSink sink(cfg);
  Echo echo({"--domain", "112", "--json", "--topic", "nav_state", "--timeout-s", "60"});
  ASSERT_TRUE(sink.wait_for_readers(DdsTopic::kNavState, 1, kMatchTimeoutS));
  // 200 Hz for 1.5 s; the subscriber is killed after 0.5 s.
  constexpr int kN = 300;
  constexpr auto kPeriod = std::chrono::microseconds(5000);
  std::vector<double> call_s;
  std::vector<double> late_s;
  auto next = std::chrono::steady_clock::now();
  for (int i = 0; i < kN; ++i) {
    if (i == 100) echo.kill9();
    std::this_thread::sleep_until(next);
    late_s.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - next).count());
    const auto a = std::chrono::steady_clock::now();
    sink.publish(dds_test::make_solution(2'000'000'000 + TimeNs{i} * 5'000'000));
    call_s.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count());
    next += kPeriod;
  }
  std::vector<double> after(call_s.begin() + 100, call_s.end());
  std::sort(after.begin(), after.end());
  // publish() only queues: its median is microseconds. Bounds: median < 1 ms, max < 50 ms (a descheduled
  // thread on a loaded 2-core machine); a stall behind the dead reader would show up as the writer's blocking
  // time (10 ms) on most calls, or as published samples stopping.
  EXPECT_LT(after[after.size() / 2], 1e-3);
  EXPECT_LT(after.back(), 0.05);
  // The loop kept its 200 Hz schedule: total lateness of the last tick stays below one period + slack.
  EXPECT_LT(late_s.back(), 0.05);
  // Everything offered after the kill was handed to DDS (the dead reader does not stop the writer).
  ASSERT_TRUE(dds_test::wait_until([&] {
    const DdsSinkStats s = sink.stats();
    return s[DdsTopic::kNavState].published + s[DdsTopic::kNavState].dropped ==
           static_cast<std::uint64_t>(kN);
  }, 10.0));
  EXPECT_EQ(sink.stats()[DdsTopic::kNavState].write_failures, 0u);
  EXPECT_EQ(sink.stats()[DdsTopic::kNavState].dropped, 0u);
}

}  // namespace
}  // namespace shipnav::io::dds

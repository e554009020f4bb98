// DDS Security (PKI-DH authentication, access control, AES-GCM) with the test CA of scripts/dds_certs.sh.
// Domains 120-129, SHM transport.
#include <gtest/gtest.h>

#include <memory>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "dds_test_util.hpp"
#include "io/dds/dds_sink.hpp"
#include "io/dds/dds_subscriber.hpp"

namespace shipnav::io::dds {
namespace {

using dds_test::make_config;
using dds_test::wait_until;

class DdsSecurity : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = std::string(SHIPNAV_BINARY_DIR) + "/tests/dds_certs_" + std::to_string(::getpid());
    std::filesystem::remove_all(dir_);
    const std::string cmd =
        "bash " + std::string(SHIPNAV_SOURCE_DIR) + "/scripts/dds_certs.sh " + dir_ + " >/dev/null 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  }
  static void TearDownTestSuite() { std::filesystem::remove_all(dir_); }

  static DdsConfig secure(int domain, const std::string& identity) {
    DdsConfig c = make_config(domain);
    c.ros2_topics = false;
    c.security = security_from_directory(dir_, identity);
    return c;
  }
  /// The outsider: its own CA, identity and permissions (all self-consistent, none trusted by the ship).
  static DdsConfig rogue(int domain) {
    DdsConfig c = secure(domain, "rogue");
    c.security.identity_ca = dir_ + "/rogue_ca.pem";
    c.security.permissions_ca = dir_ + "/rogue_ca.pem";
    c.participant_name = "rogue";
    return c;
  }

  static inline std::string dir_;
};

struct Received {
  std::mutex m;
  std::vector<TimeNs> t_ns;
  DdsSubscriber::Callback callback() {
    return [this](const DdsSample& s) {
      std::lock_guard<std::mutex> lock(m);
      t_ns.push_back(s.t_ns);
    };
  }
  std::size_t size() {
    std::lock_guard<std::mutex> lock(m);
    return t_ns.size();
  }
  std::size_t count(TimeNs t) {
    std::lock_guard<std::mutex> lock(m);
    return static_cast<std::size_t>(std::count(t_ns.begin(), t_ns.end(), t));
  }
};

constexpr double kMatchTimeoutS = 15.0;  // authentication handshakes add ~0.1-0.5 s per pair
const DdsReaderOptions kNavOnly{{DdsTopic::kNavState}, {}, {}, 100, 0.0, true};

TEST_F(DdsSecurity, AuthorizedSubscriberReceives) {
  DdsSink sink(secure(120, "engine"));
  Received r;
  DdsSubscriber display(secure(120, "display"), kNavOnly, r.callback());
  ASSERT_TRUE(sink.wait_for_readers(DdsTopic::kNavState, 1, kMatchTimeoutS));
  const filters::NavSolution s = dds_test::make_solution(1'000'000'000);
  sink.publish(s);
  ASSERT_TRUE(sink.flush(5.0));
  ASSERT_TRUE(wait_until([&] { return r.size() == 1; }, 5.0));
}

TEST_F(DdsSecurity, ParticipantWithoutIdentityReceivesNothing) {
  DdsSink sink(secure(121, "engine"));
  Received authorized, anonymous;
  DdsConfig plain = make_config(121);
  plain.ros2_topics = false;
  DdsSubscriber nobody(plain, kNavOnly, anonymous.callback());
  DdsSubscriber display(secure(121, "display"), kNavOnly, authorized.callback());
  ASSERT_TRUE(sink.wait_for_readers(DdsTopic::kNavState, 1, kMatchTimeoutS));
  for (int i = 0; i < 50; ++i) {
    sink.publish(dds_test::make_solution(1'000'000'000 + TimeNs{i} * 10'000'000));
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_TRUE(wait_until([&] { return authorized.size() == 50; }, 5.0));
  // 1 s of publishing after the authorized reader matched: the unauthenticated one never matched.
  EXPECT_EQ(anonymous.size(), 0u);
  EXPECT_EQ(nobody.matched_writers(DdsTopic::kNavState), 0u);
  EXPECT_EQ(sink.matched_readers(DdsTopic::kNavState), 1u);
  // The rogue identity (untrusted CA) does not get in either. Fast DDS 2.9 may already refuse to create its
  // participant (its permissions are signed by the ship's CA, which does not sign its identity); either way it
  // receives nothing.
  Received rogue_rx;
  try {
    DdsSubscriber outsider(rogue(121), kNavOnly, rogue_rx.callback());
    for (int i = 0; i < 25; ++i) {
      sink.publish(dds_test::make_solution(2'000'000'000 + TimeNs{i} * 10'000'000));
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  } catch (const DdsError&) {
    // refused locally: cannot participate at all
  }
  EXPECT_EQ(rogue_rx.size(), 0u);
  EXPECT_EQ(sink.matched_readers(DdsTopic::kNavState), 1u);
}

TEST_F(DdsSecurity, NoPublishPermissionMeansNoInjectedNavState) {
  DdsSink engine(secure(122, "engine"));
  Received r;
  DdsSubscriber display(secure(122, "display"), kNavOnly, r.callback());
  ASSERT_TRUE(engine.wait_for_readers(DdsTopic::kNavState, 1, kMatchTimeoutS));
  // A valid identity without publish permission: access control refuses its writers.
  EXPECT_THROW(DdsSink intruder(secure(122, "intruder")), DdsError);
  // An outsider whose own (untrusted) CA grants it everything: either Fast DDS refuses its participant
  // locally, or its writer exists but the display never authenticates it; its spoofed samples (marked by
  // their time) never arrive.
  constexpr TimeNs kSpoof = 4'242'424'242;
  std::unique_ptr<DdsSink> spoofer;
  try {
    spoofer = std::make_unique<DdsSink>(rogue(122));
  } catch (const DdsError&) {
    // refused locally
  }
  const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(1500);
  int i = 0;
  while (std::chrono::steady_clock::now() < end) {
    if (spoofer) spoofer->publish(dds_test::make_solution(kSpoof));
    engine.publish(dds_test::make_solution(1'000'000'000 + TimeNs{i++} * 10'000'000));
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_TRUE(engine.flush(5.0));
  ASSERT_TRUE(wait_until([&] { return r.size() >= static_cast<std::size_t>(i); }, 5.0));
  EXPECT_EQ(r.count(kSpoof), 0u);
  EXPECT_EQ(display.matched_writers(DdsTopic::kNavState), 1u);
  if (spoofer) {
    EXPECT_EQ(spoofer->matched_readers(DdsTopic::kNavState), 0u);
  }
}

}  // namespace
}  // namespace shipnav::io::dds

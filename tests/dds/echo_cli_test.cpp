// `shipnav echo` through run_cli: usage errors, the timeout exit code, JSON lines and the table of a live
// sink in this process. Domains 108 and 113.
#include <gtest/gtest.h>

#include <future>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli.hpp"
#include "dds_test_util.hpp"
#include "io/dds/dds_sink.hpp"

namespace shipnav::app {
namespace {

int run(const std::vector<std::string>& args, std::string* out_text = nullptr, std::string* err_text = nullptr) {
  std::vector<const char*> argv{"shipnav"};
  for (const auto& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  const int rc = run_cli(static_cast<int>(argv.size()), argv.data(), out, err);
  if (out_text) *out_text = out.str();
  if (err_text) *err_text = err.str();
  return rc;
}

TEST(EchoCli, UsageErrorsExitTwo) {
  std::string err;
  EXPECT_EQ(run({"echo", "--domain", "300"}, nullptr, &err), kExitUsage);
  EXPECT_EQ(run({"echo", "--topic", "bogus", "--timeout-s", "0.1"}, nullptr, &err), kExitUsage);
  EXPECT_NE(err.find("--topic"), std::string::npos);
  EXPECT_EQ(run({"echo", "--transport", "tcp", "--timeout-s", "0.1"}, nullptr, &err), kExitUsage);
}

TEST(EchoCli, CountNotReachedBeforeTimeoutExitsOne) {
  std::string err;
  EXPECT_EQ(run({"echo", "--domain", "113", "--count", "1", "--timeout-s", "0.5"}, nullptr, &err), kExitRuntime);
  EXPECT_NE(err.find("received 0 of 1"), std::string::npos);
}

TEST(EchoCli, JsonLinesAndTableFromALiveSink) {
  io::DdsConfig cfg = dds_test::make_config(108);
  cfg.ros2_topics = false;
  io::dds::DdsSink sink(cfg);
  for (const bool json : {true, false}) {
    // The previous round's reader must be gone, or the next wait_for_readers would see it.
    ASSERT_TRUE(dds_test::wait_until([&] { return sink.matched_readers(io::dds::DdsTopic::kNavState) == 0; }, 10.0));
    std::vector<std::string> args{"echo", "--domain", "108", "--topic", "nav_state", "--count", "2", "--timeout-s", "20"};
    if (json) args.push_back("--json");
    std::string out;
    auto done = std::async(std::launch::async, [&] { return run(args, &out); });
    ASSERT_TRUE(sink.wait_for_readers(io::dds::DdsTopic::kNavState, 1, 10.0));
    const filters::NavSolution s = dds_test::make_solution(1'000'000'000);
    sink.publish(s);
    sink.publish(dds_test::make_solution(1'010'000'000));
    ASSERT_EQ(done.get(), kExitOk);
    std::istringstream lines(out);
    std::string line;
    std::vector<std::string> all;
    while (std::getline(lines, line)) all.push_back(line);
    if (json) {
      ASSERT_EQ(all.size(), 2u);
      const nlohmann::json j = nlohmann::json::parse(all[0]);
      EXPECT_EQ(j.at("topic").get<std::string>(), "shipnav/nav_state");
      EXPECT_EQ(j.at("type").get<std::string>(), "shipnav_msgs::msg::dds_::NavState_");
      dds_test::expect_nav_state(j.at("data"), s, nullptr, j.at("data").at("seq").get<std::uint64_t>());
    } else {
      ASSERT_EQ(all.size(), 3u);  // header + 2 rows
      EXPECT_NE(all[0].find("lat [deg]"), std::string::npos);
      EXPECT_NE(all[1].find("nav_state"), std::string::npos);
      EXPECT_NE(all[1].find("heading_coasting"), std::string::npos);
    }
  }
}

}  // namespace
}  // namespace shipnav::app

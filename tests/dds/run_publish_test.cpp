// `shipnav run` with dds.enabled: every solution goes to the DdsSink (NavState, Health, the ROS 2 topics), a
// display subscribed on this host receives them, the last one is the run's final solution, and the summary
// says what was published; `shipnav demo` publishes the moving ship. Domain ids 130-132 (see dds_test_util.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <mutex>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "app/demo.hpp"
#include "app/run.hpp"
#include "dds_test_util.hpp"
#include "io/config.hpp"
#include "io/dds/dds_subscriber.hpp"
#include "io/voyage_writer.hpp"
#include "nav/simulator.hpp"

namespace shipnav::app {
namespace {

namespace fs = std::filesystem;
using io::dds::DdsTopic;

struct Received {
  std::mutex m;
  std::map<DdsTopic, std::vector<io::dds::DdsSample>> by_topic;
  io::dds::DdsSubscriber::Callback callback() {
    return [this](const io::dds::DdsSample& s) {
      std::lock_guard<std::mutex> lock(m);
      by_topic[s.topic].push_back(s);
    };
  }
  std::vector<io::dds::DdsSample> get(DdsTopic t) {
    std::lock_guard<std::mutex> lock(m);
    return by_topic[t];
  }
};

/// A 2-minute voyage at 50 Hz, written as files, and a run config that publishes on `domain` over SHM.
io::Config voyage_config(const fs::path& dir, int domain) {
  fs::remove_all(dir);
  io::Config cfg = io::load_config_string(
      "", "test",
      {"simulation.duration_s=120", "simulation.seed=3", "imu.rate_hz=50", "gnss.rate_hz=5",
       "input.voyage_dir=" + (dir / "voyage").string(), "output.directory=" + (dir / "out").string(),
       "dds.enabled=true", "dds.domain_id=" + std::to_string(domain), "dds.transport=shm"});
  io::write_voyage(simulate_voyage(cfg.simulation), (dir / "voyage").string());
  return cfg;
}

TEST(DdsRun, RunPublishesEverySolutionTopicAndEndsWithTheFinalSolution) {
  const fs::path dir = fs::temp_directory_path() / ("shipnav_dds_run_" + std::to_string(::getpid()));
  RunOptions o;
  o.config = voyage_config(dir, 130);
  // Paced at 40x real time (3 s for 120 s of data): the display below is matched long before the end.
  o.realtime = true;
  o.speed = 40.0;
  o.write_outputs = false;
  Received rx;
  io::dds::DdsSubscriber display(o.config.dds, {{DdsTopic::kNavState, DdsTopic::kHealth, DdsTopic::kImu}, {}, {},
                                               1000, 0.0, true},
                                 rx.callback());
  const RunSummary sum = run_navigation(o);
  ASSERT_TRUE(sum.initialized);
  ASSERT_TRUE(dds_test::wait_until([&] { return !rx.get(DdsTopic::kNavState).empty(); }, 5.0));
  // finish() flushed and waited for the acknowledgements: the last solution has arrived.
  const auto nav = rx.get(DdsTopic::kNavState);
  EXPECT_EQ(nav.back().t_ns, sum.final_solution.t_ns);
  EXPECT_EQ(nav.back().data.at("mode").get<int>(), static_cast<int>(sum.final_solution.mode));
  EXPECT_TRUE(nav.back().data.at("imu_valid").get<bool>());
  EXPECT_EQ(nav.back().data.at("lat_rad").get<double>(), sum.final_solution.state.kin.pos.lat_rad);
  // Most of the 2 Hz-or-faster solution stream arrives (the sink drops only when its queue is full).
  EXPECT_GT(nav.size(), sum.solutions / 2) << nav.size() << " of " << sum.solutions;
  EXPECT_FALSE(rx.get(DdsTopic::kHealth).empty());
  EXPECT_FALSE(rx.get(DdsTopic::kImu).empty());
  EXPECT_NE(sum.dds.find("nav_state"), std::string::npos) << sum.dds;
  EXPECT_NE(sum.dds.find("health"), std::string::npos) << sum.dds;
  fs::remove_all(dir);
}

TEST(DdsRun, UnusableDdsSettingsStopTheRunBeforeItStarts) {
  const fs::path dir = fs::temp_directory_path() / ("shipnav_dds_run_bad_" + std::to_string(::getpid()));
  RunOptions o;
  o.config = voyage_config(dir, 131);
  o.write_outputs = false;
  o.config.dds.security.enabled = true;
  o.config.dds.security.identity_ca = (dir / "missing_ca.pem").string();
  EXPECT_ANY_THROW(run_navigation(o));
  fs::remove_all(dir);
}

TEST(DdsRun, DemoPublishesTheShipMovingWhenPaced) {
  // `shipnav demo --speed 30 --set dds.enabled=true` with a display subscribed: the positions it receives move
  // as the simulated ship does (60 s voyage at 30x: 2 s).
  DemoOptions d;
  d.config = io::load_config_string("", "test",
                                    {"simulation.duration_s=60", "imu.rate_hz=50", "dds.enabled=true",
                                     "dds.domain_id=132", "dds.transport=shm"});
  d.speed = 30.0;
  d.outage_s = 0.0;  // the aided part only (60 s: too short to initialize)
  Received rx;
  io::dds::DdsSubscriber display(d.config.dds, {{DdsTopic::kNavState}, {}, {}, 1000, 0.0, true}, rx.callback());
  std::ostringstream out, err;
  ASSERT_EQ(run_demo(d, out, err), 0) << out.str() << err.str();
  EXPECT_NE(out.str().find("DDS published: nav_state"), std::string::npos) << out.str();
  const auto nav = rx.get(DdsTopic::kNavState);
  ASSERT_GE(nav.size(), 100u);  // 10 Hz output for ~50 s after alignment, paced: nothing dropped
  const double dlat = nav.back().data.at("lat_rad").get<double>() - nav.front().data.at("lat_rad").get<double>();
  const double dlon = nav.back().data.at("lon_rad").get<double>() - nav.front().data.at("lon_rad").get<double>();
  EXPECT_GT(std::hypot(dlat, dlon) * 6.37e6, 100.0);  // the ship made ~ 300 m in 50 s
  EXPECT_GT(nav.back().t_ns, nav.front().t_ns);
}

}  // namespace
}  // namespace shipnav::app

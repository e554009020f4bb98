// shipnav::Engine: push API, callbacks, the initialization inline (deterministic: equal to a replay re-seeded
// at the window's end) and on a worker thread (the IMU path never waits for it), failures, config errors.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <future>
#include <algorithm>
#include <thread>
#include <vector>

#include <unistd.h>

#include "app/engine.hpp"
#include "app/init_setup.hpp"
#include "app/run.hpp"
#include "filters/replay.hpp"
#include "init/initializer.hpp"
#include "io/config.hpp"
#include "nav/simulator.hpp"

namespace shipnav {
namespace {

io::Config short_config(std::vector<std::string> extra = {}) {
  std::vector<std::string> o = {"simulation.duration_s=600", "imu.rate_hz=50", "init.window.length_s=400",
                                "init.xy.method=none", "simulation.seed=11"};
  o.insert(o.end(), extra.begin(), extra.end());
  return io::load_config_string("", "test", o);
}

/// Pushes a voyage in time order (IMU first at equal times, then GNSS, heading, speed log: run_replay's rule).
void push_all(Engine& e, const SimulatedVoyage& v) {
  std::size_t i = 0, g = 0, h = 0;
  constexpr TimeNs kEnd = INT64_MAX;
  while (true) {
    const TimeNs ti = i < v.imu.size() ? v.imu[i].t_ns : kEnd;
    const TimeNs tg = g < v.gnss.size() ? v.gnss[g].t_ns : kEnd;
    const TimeNs th = h < v.heading.size() ? v.heading[h].t_ns : kEnd;
    const TimeNs t = std::min({ti, tg, th});
    if (t == kEnd) break;
    if (ti == t) {
      e.push(v.imu[i++]);
    } else if (tg == t) {
      e.push(v.gnss[g++]);
    } else {
      e.push(v.heading[h++]);
    }
  }
}

TEST(Engine, InlineInitializationEqualsAReplayReseededAtTheEndOfTheWindow) {
  const io::Config cfg = short_config();
  const SimulatedVoyage v = simulate_voyage(cfg.simulation);
  std::vector<filters::NavSolution> got;
  int reports = 0;
  std::string reported_strategy;
  EngineCallbacks cb;
  cb.on_state = [&](const filters::NavSolution& s) { got.push_back(s); };
  cb.on_init_report = [&](const init::InitReport& r) {
    ++reports;
    reported_strategy = r.selected;
  };
  Engine engine(cfg, cb, {InitExecution::kInline, {}});
  push_all(engine, v);
  engine.finish();
  const InitStatus st = engine.init_status();
  ASSERT_EQ(st.phase, InitPhase::kApplied) << st.error;
  EXPECT_EQ(reports, 1);
  EXPECT_EQ(reported_strategy, "butterworth");
  const TimeNs t0 = v.imu.front().t_ns;
  EXPECT_EQ(st.window_start_ns, t0);
  EXPECT_EQ(st.window_end_ns, t0 + from_seconds(400.0));

  // The same by hand: the initialization over [t0, t0 + 400 s], then a replay re-seeded before the first sample
  // after t0 + 400 s.
  const init::StrategyRegistry reg = app::make_strategy_registry(cfg);
  init::InitWindow data;
  data.imu = v.imu;
  data.gnss = v.gnss;
  data.heading = v.heading;
  data.start_ns = t0;
  data.end_ns = t0 + from_seconds(400.0) + 1;
  init::InitRunOptions iro;
  iro.navigator.alignment = cfg.filter.alignment;
  const init::InitResult ir = init::run_initialization(app::init_config_of(cfg), cfg.filter.ekf, data, reg, iro);
  filters::ReplayInputs in;
  in.imu = v.imu;
  in.gnss = v.gnss;
  in.heading = v.heading;
  filters::ReplayOptions ro;
  static_cast<filters::NavigatorOptions&>(ro) = app::navigator_options(cfg);
  ro.reseed = filters::ScheduledReseed{data.end_ns, ir.seed, ir.final_estimate.observable};
  const filters::ReplayResult want = filters::run_replay(cfg.filter.ekf, in, ro);
  ASSERT_EQ(got.size(), want.solutions.size());
  for (std::size_t k = 0; k < got.size(); ++k) {
    ASSERT_EQ(got[k].t_ns, want.solutions[k].t_ns) << k;
    ASSERT_EQ(got[k].state.kin.pos.lat_rad, want.solutions[k].state.kin.pos.lat_rad) << k;
    ASSERT_EQ(got[k].state.gyro_bias_b, want.solutions[k].state.gyro_bias_b) << k;
    ASSERT_EQ(got[k].state.accel_bias_b, want.solutions[k].state.accel_bias_b) << k;
  }
  // And the re-seed did something: right after it the gyro biases are the initialization's.
  for (const filters::NavSolution& s : got) {
    if (s.t_ns <= t0 + from_seconds(400.0)) continue;
    EXPECT_LT((s.state.gyro_bias_b - ir.seed.gyro_bias_radps).norm(), 2e-5);
    break;
  }
}

/// A strategy that blocks until the test opens its gate (bounded by a timeout so a failing test cannot hang).
class GatedStrategy final : public init::BiasInitializer {
 public:
  explicit GatedStrategy(std::shared_future<void> gate) : gate_(std::move(gate)) {}
  std::string name() const override { return "gated"; }
  bool needs_difference() const override { return false; }
  init::BiasEstimate estimate(const init::StrategyContext&) const override {
    thread_id = std::this_thread::get_id();
    gate_.wait_for(std::chrono::seconds(60));
    init::BiasEstimate e;
    e.bias << 0.3e-3, -0.2e-3, 0.05e-3, 0.0, 0.0, -0.01;
    e.sigma.setConstant(1e-5);
    return e;
  }
  static inline std::thread::id thread_id;

 private:
  std::shared_future<void> gate_;
};

TEST(Engine, BackgroundInitializationNeverBlocksTheImuPathAndReseedsOnTheImuThread) {
  const io::Config cfg = short_config({"init.strategy=gated"});
  const SimulatedVoyage v = simulate_voyage(cfg.simulation);
  std::promise<void> open;
  std::shared_future<void> gate = open.get_future().share();
  EngineOptions opt;
  opt.init = InitExecution::kBackground;
  opt.register_strategies = [gate](init::StrategyRegistry& r) {
    r.add_strategy("gated", "test: waits for a gate",
                   [gate](const init::StrategyParams&) { return std::make_unique<GatedStrategy>(gate); });
  };
  std::size_t states = 0;
  std::thread::id report_thread;
  int reports = 0;
  EngineCallbacks cb;
  cb.on_state = [&](const filters::NavSolution&) { ++states; };
  cb.on_init_report = [&](const init::InitReport&) {
    ++reports;
    report_thread = std::this_thread::get_id();
  };
  Engine engine(cfg, cb, opt);
  // All 600 s go in while the initialization (window complete at 400 s) is held at its gate: every solution
  // still comes out, so the IMU path did not wait.
  push_all(engine, v);
  EXPECT_EQ(engine.init_status().phase, InitPhase::kRunning);
  EXPECT_EQ(reports, 0);
  EXPECT_GT(states, 5800u);  // 10 Hz from the alignment (~10 s) to 600 s
  EXPECT_NE(GatedStrategy::thread_id, std::this_thread::get_id());  // it runs on the worker
  open.set_value();
  engine.finish();  // waits for the worker, re-seeds, reports
  const InitStatus st = engine.init_status();
  EXPECT_EQ(st.phase, InitPhase::kApplied) << st.error;
  EXPECT_EQ(st.strategy, "gated");
  EXPECT_EQ(reports, 1);
  EXPECT_EQ(report_thread, std::this_thread::get_id());  // callbacks on the pushing thread
  const auto last = engine.latest_solution();
  ASSERT_TRUE(last.has_value());
  EXPECT_NEAR(last->state.gyro_bias_b.x(), 0.3e-3, 1e-6);  // the final solution carries the re-seed
}

TEST(Engine, AWindowTheDataDoNotFillIsAFailureAndNavigationGoesOn) {
  // 300 s of data, a 400 s minimum window: the initialization fails, says why, and the filter navigated.
  const io::Config cfg = short_config({"simulation.duration_s=300", "init.window.min_length_s=400"});
  const SimulatedVoyage v = simulate_voyage(cfg.simulation);
  std::size_t states = 0;
  EngineCallbacks cb;
  cb.on_state = [&](const filters::NavSolution&) { ++states; };
  Engine engine(cfg, cb, {InitExecution::kBackground, {}});
  push_all(engine, v);
  engine.finish();
  const InitStatus st = engine.init_status();
  EXPECT_EQ(st.phase, InitPhase::kFailed);
  EXPECT_NE(st.error.find("init.window"), std::string::npos) << st.error;
  EXPECT_GT(states, 2800u);
  EXPECT_TRUE(engine.initialized());
}

TEST(Engine, UnknownStrategyFailsAtConstructionListingTheRegisteredNames) {
  try {
    Engine engine(short_config({"init.strategy=bogus"}));
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("butterworth"), std::string::npos) << e.what();
  }
}

TEST(Engine, FromFileAndHealthCallbacksOnChange) {
  const auto dir = std::filesystem::temp_directory_path() / ("shipnav_engine_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto path = (dir / "c.yaml").string();
  std::ofstream(path) << "simulation:\n  duration_s: 120\n  seed: 4\nimu:\n  rate_hz: 50\n";
  int health_calls = 0;
  std::size_t states = 0;
  EngineCallbacks cb;
  cb.on_state = [&](const filters::NavSolution&) { ++states; };
  cb.on_health = [&](const filters::HealthReport&) { ++health_calls; };
  auto engine = Engine::from_file(path, cb, {InitExecution::kOff, {}});
  EXPECT_EQ(engine->init_status().phase, InitPhase::kOff);
  push_all(*engine, simulate_voyage(engine->config().simulation));
  engine->finish();
  EXPECT_GT(states, 1000u);
  EXPECT_GE(health_calls, 1);
  EXPECT_LT(static_cast<std::size_t>(health_calls), states / 10);  // on change, not with every solution
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace shipnav

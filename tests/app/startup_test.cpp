// Start-up on short, manoeuvring voyages with 1 Hz GNSS and a 50 Hz IMU (the configuration where levelling on
// the moving ship leaves a tilt error above its claimed sigma): the first fixes are gated out and the innovation
// grows quickly. That early inconsistency is the alignment's, not a spoofer's: the filter must reset to GNSS
// (raising the tilt sigma) and follow it, never latch "spoofing suspected" and coast away (it did, by 140 to
// 700 m RMS, on seeds 1, 5 and 8, before gnss.spoof_min_aided_s).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "app/run.hpp"
#include "filters/replay.hpp"
#include "filters/truth_compare.hpp"
#include "io/config.hpp"
#include "nav/rotation.hpp"
#include "nav/simulator.hpp"

namespace shipnav::app {
namespace {

struct Outcome {
  filters::NavSolution final_solution;
  double tilt_error_deg = 0.0;  ///< |roll, pitch| error of the alignment
  filters::TruthErrorStats after_60s;  ///< epochs from 60 s after the start on
  bool initialized = false;
};

Outcome navigate(std::uint64_t seed, const std::vector<std::string>& extra = {}) {
  std::vector<std::string> sets{"simulation.duration_s=120", "simulation.seed=" + std::to_string(seed),
                                "imu.rate_hz=50", "gnss.rate_hz=1"};
  sets.insert(sets.end(), extra.begin(), extra.end());
  const io::Config cfg = io::load_config_string("", "test", sets);
  const SimulatedVoyage v = simulate_voyage(cfg.simulation);
  filters::ReplayOptions ro;
  static_cast<filters::NavigatorOptions&>(ro) = navigator_options(cfg);
  ro.collect_solutions = false;
  filters::TruthComparator late;
  const TimeNs t_late = v.imu.front().t_ns + from_seconds(60.0);
  const filters::ReplayResult r = filters::run_replay(
      cfg.filter.ekf, filters::ReplayInputs{v.imu, v.gnss, v.heading, v.speed_log}, ro,
      [&](const filters::NavSolution& s) {
        if (!s.valid || s.t_ns < t_late) return;
        if (const auto tp = filters::truth_at(v.truth, s.t_ns)) late.add(s, *tp);
      });
  Outcome o{r.final_solution, 0.0, late.stats(), r.initialized};
  if (r.initialized) {
    if (const auto tp = filters::truth_at(v.truth, r.init_time_ns)) {
      const rot::Euler a = rot::quat_to_euler(r.initial_state.kin.q_nb);
      const rot::Euler b = rot::quat_to_euler(tp->q_nb);
      o.tilt_error_deg = std::hypot(a.roll_rad - b.roll_rad, a.pitch_rad - b.pitch_rad) * rot::kRadToDeg;
    }
  }
  return o;
}

TEST(Startup, EarlyInconsistencyResetsAndFollowsGnssOnEverySeed) {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const Outcome o = navigate(seed);
    ASSERT_TRUE(o.initialized) << "seed " << seed;
    const filters::NavSolution& f = o.final_solution;
    std::printf("[startup] seed %2llu  alignment tilt error %.2f deg  mode %-16s resets %llu  spoof %llu  horizontal RMS after 60 s %.3f m (max %.3f)\n",
                static_cast<unsigned long long>(seed), o.tilt_error_deg, filters::to_string(f.mode),
                static_cast<unsigned long long>(f.health.counters.gnss_resets),
                static_cast<unsigned long long>(f.health.counters.spoof_detections), o.after_60s.horizontal_rms_m,
                o.after_60s.horizontal_max_m);
    // The levelling removes the gyro-measured rotation and the GNSS-measured acceleration over its window
    // (3.3 deg of tilt error on every seed here without, the ship accelerating): inside its claimed sigma.
    EXPECT_LT(o.tilt_error_deg, 1.5) << "seed " << seed;
    EXPECT_EQ(f.mode, filters::FilterMode::kGnssAided) << "seed " << seed;
    EXPECT_EQ(f.health.counters.spoof_detections, 0u) << "seed " << seed;
    EXPECT_LT(o.after_60s.horizontal_max_m, 1.0) << "seed " << seed;
  }
}

TEST(Startup, WithoutTheGuardTheOldFailureComesBack) {
  // spoof_min_aided_s = 0 is the behaviour before the fix: seed 1 latches spoofing and coasts away. Keeps the
  // test above honest (the voyage really is the hard case).
  const Outcome o = navigate(1, {"filter.gnss.spoof_min_aided_s=0"});
  ASSERT_TRUE(o.initialized);
  EXPECT_GT(o.final_solution.health.counters.spoof_detections, 0u);
  EXPECT_GT(o.after_60s.horizontal_rms_m, 10.0);
}

}  // namespace
}  // namespace shipnav::app

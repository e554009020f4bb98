// The three roll / pitch sources for the trajectory generator (init.attitude_source, METHOD.md Q1) on a
// simulated voyage: the frozen-bias EKF pass (default), an external attitude stream (PASHR from an MRU) with its
// time offset, and accelerometer levelling. Each is scored against the simulator's truth; the external one also
// for the offset, the invalid samples it leaves out and the error when the stream is missing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/run.hpp"
#include "filters/truth_compare.hpp"
#include "init/attitude_source.hpp"
#include "init/initializer.hpp"
#include "io/config.hpp"
#include "nav/rotation.hpp"
#include "nav/simulator.hpp"

namespace shipnav::init {
namespace {

struct Voyage {
  io::Config cfg;
  SimulatedVoyage v;
  std::vector<RollPitchSample> mru;  ///< the truth attitude at 10 Hz, as an ideal external MRU would give it
  InitWindow window() const {
    InitWindow w;
    w.imu = v.imu;
    w.gnss = v.gnss;
    w.heading = v.heading;
    w.speed_log = v.speed_log;
    w.external_attitude = mru;
    w.start_ns = v.imu.front().t_ns;
    w.end_ns = v.imu.back().t_ns + 1;
    return w;
  }
};

const Voyage& voyage() {
  static const Voyage out = [] {
    Voyage x;
    x.cfg = io::load_config_string("", "test", {"simulation.duration_s=300", "simulation.seed=4", "imu.rate_hz=50"});
    x.v = simulate_voyage(x.cfg.simulation);
    for (std::size_t i = 0; i < x.v.truth.size(); i += 10) {
      const rot::Euler e = rot::quat_to_euler(x.v.truth[i].q_nb);
      x.mru.push_back(RollPitchSample{x.v.truth[i].t_ns, e.roll_rad, e.pitch_rad});
    }
    return x;
  }();
  return out;
}

/// RMS of the roll and pitch errors against the truth, over the samples after `skip_s` (alignment transients).
double rms_error_deg(const AttitudeSeries& s, double skip_s) {
  const Voyage& x = voyage();
  const TimeNs t0 = x.v.imu.front().t_ns + from_seconds(skip_s);
  double sum2 = 0.0;
  std::size_t n = 0;
  for (const RollPitchSample& r : s.samples) {
    if (r.t_ns < t0) continue;
    const auto tp = filters::truth_at(x.v.truth, r.t_ns);
    if (!tp) continue;
    const rot::Euler e = rot::quat_to_euler(tp->q_nb);
    sum2 += std::pow(r.roll_rad - e.roll_rad, 2) + std::pow(r.pitch_rad - e.pitch_rad, 2);
    ++n;
  }
  return n ? std::sqrt(sum2 / (2.0 * static_cast<double>(n))) * rot::kRadToDeg : std::numeric_limits<double>::infinity();
}

AttitudeSeries series(AttitudeSource src, const InitWindow& w, double external_offset_s = 0.0) {
  const Voyage& x = voyage();
  InitConfig c = x.cfg.init;
  c.attitude_source = src;
  c.time_alignment.external_attitude_offset_s = external_offset_s;
  // The prior of the configured init.seed (zero biases with their configured sigmas), as the pipeline uses.
  return attitude_for_tg(c, x.cfg.filter.ekf, app::navigator_options(x.cfg), w, prior_seed(c.seed));
}

TEST(AttitudeSource, FrozenBiasEkfPassFollowsTheTruth) {
  const AttitudeSeries s = series(AttitudeSource::kEkfFrozenBias, voyage().window());
  EXPECT_EQ(s.source, AttitudeSource::kEkfFrozenBias);
  EXPECT_GT(s.ekf_init_time_ns, voyage().v.imu.front().t_ns);
  EXPECT_GT(s.samples.size(), 1000u);
  const double rms = rms_error_deg(s, 60.0);
  std::printf("[attitude] ekf_frozen_bias: %zu samples, roll/pitch RMS error %.3f deg\n", s.samples.size(), rms);
  // Biases frozen at zero against the paper's (0.1 deg/s gyro, 0.039 m/s^2 accel): the tilt absorbs accel x / y
  // (b / g = 0.23 deg); the gyro bias is fought by the GNSS velocity.
  EXPECT_LT(rms, 0.35);  // 0.19 deg seen: sqrt((0.23^2 + 0.09^2) / 2) = 0.18 deg from the frozen accel x / y
}

TEST(AttitudeSource, LevellingFollowsTheTruthWithinItsWaveError) {
  const AttitudeSeries s = series(AttitudeSource::kLevelling, voyage().window());
  EXPECT_EQ(s.source, AttitudeSource::kLevelling);
  EXPECT_GT(s.samples.size(), 1000u);
  const double rms = rms_error_deg(s, 10.0);
  std::printf("[attitude] levelling: %zu samples, roll/pitch RMS error %.3f deg\n", s.samples.size(), rms);
  EXPECT_LT(rms, 2.0);  // 0.99 deg seen: the 10 s window mean of a rolling, manoeuvring ship
}

TEST(AttitudeSource, ExternalStreamIsTakenWithItsOffsetAndInvalidSamplesAreCounted) {
  std::vector<RollPitchSample> mru = voyage().mru;
  mru[5].roll_rad = std::numeric_limits<double>::quiet_NaN();
  mru[9].pitch_rad = std::numeric_limits<double>::infinity();
  InitWindow w = voyage().window();
  w.external_attitude = mru;
  const AttitudeSeries s = series(AttitudeSource::kExternal, w, 0.25);
  EXPECT_EQ(s.source, AttitudeSource::kExternal);
  EXPECT_EQ(s.rejected, 2u);
  ASSERT_EQ(s.samples.size(), mru.size() - 2);
  EXPECT_EQ(s.samples[0].t_ns, mru[0].t_ns + from_seconds(0.25));  // offset applied
  EXPECT_EQ(s.samples[0].roll_rad, mru[0].roll_rad);
  // Without the offset, the ideal MRU is the truth.
  EXPECT_LT(rms_error_deg(series(AttitudeSource::kExternal, voyage().window()), 0.0), 1e-9);
}

TEST(AttitudeSource, MissingExternalStreamNamesTheSourceAndPashr) {
  InitWindow w = voyage().window();
  w.external_attitude = filters::Span<RollPitchSample>();
  try {
    series(AttitudeSource::kExternal, w);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("init.attitude_source = external"), std::string::npos) << m;
    EXPECT_NE(m.find("PASHR"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace shipnav::init

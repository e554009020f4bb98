// Tests of the ship-voyage simulator (nav/simulator.hpp and its sim_* building blocks).
//
// Statistical checks use fixed seeds and confidence intervals written next to each assertion. "k sigma"
// bounds use k = 4 or 5 (two-sided normal tail 6e-5 / 6e-7), so that the ~60 statistical assertions of this
// file have a negligible chance to fail by bad luck even if the seeds are changed; with the fixed seeds the
// outcome is deterministic anyway.
//
// Runtime: the scenarios are short or run the IMU at low rate where the IMU is not the subject (the
// simulator allows 1-1000 Hz); the whole file runs in well under a second in Release.
#include <gtest/gtest.h>

#include <GeographicLib/Rhumb.hpp>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "nav/earth.hpp"
#include "nav/rotation.hpp"
#include "nav/sim_random.hpp"
#include "nav/sim_sensors.hpp"
#include "nav/sim_ship_motion.hpp"
#include "nav/simulator.hpp"

namespace shipnav {
namespace {

constexpr double kDeg = rot::kDegToRad;

// ---------------------------------------------------------------------------------------------------------
// Helpers

/// A stationary ship in a calm sea (constant true kinematics), no aiding noise.
SimulatorConfig calm_stationary(double duration_s, double imu_rate_hz) {
  SimulatorConfig c;
  c.seed = 7;
  c.duration_s = duration_s;
  c.imu.rate_hz = imu_rate_hz;
  c.truth_rate_hz = imu_rate_hz;
  c.sea.components = 0;
  c.voyage.legs.clear();
  return c;
}

/// The moving default voyage with waves.
SimulatorConfig moving(double duration_s, double imu_rate_hz, double truth_rate_hz) {
  SimulatorConfig c;
  c.seed = 11;
  c.duration_s = duration_s;
  c.imu.rate_hz = imu_rate_hz;
  c.truth_rate_hz = truth_rate_hz;
  c.voyage = default_voyage_profile(duration_s);
  return c;
}

struct Stats {
  double mean = 0.0;
  double var = 0.0;  ///< unbiased sample variance
  std::size_t n = 0;
};

Stats stats(const std::vector<double>& x) {
  Stats s;
  s.n = x.size();
  for (double v : x) s.mean += v;
  s.mean /= static_cast<double>(s.n);
  for (double v : x) s.var += (v - s.mean) * (v - s.mean);
  s.var /= static_cast<double>(s.n - 1);
  return s;
}

/// Chi-square interval for a sample variance of n normal samples: s^2 / sigma^2 ~ chi2(n-1) / (n-1), which for
/// large n is N(1, 2 / (n - 1)); returns the half width of the k-sigma interval of s^2 / sigma^2.
double var_ratio_halfwidth(std::size_t n, double k) { return k * std::sqrt(2.0 / static_cast<double>(n - 1)); }

/// FNV-1a over the exact bytes of each value (field by field, so struct padding never enters).
class Hasher {
 public:
  void add_bytes(const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) h_ = (h_ ^ b[i]) * 1099511628211ULL;
  }
  void add(double v) { add_bytes(&v, sizeof v); }
  void add(std::int64_t v) { add_bytes(&v, sizeof v); }
  void add(int v) { add_bytes(&v, sizeof v); }
  void add(bool v) { add(static_cast<int>(v)); }
  void add(const Eigen::Vector3d& v) {
    for (int i = 0; i < 3; ++i) add(v[i]);
  }
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 1469598103934665603ULL;
};

std::uint64_t hash_imu(const std::vector<ImuSample>& v) {
  Hasher h;
  for (const ImuSample& s : v) {
    h.add(s.t_ns);
    h.add(static_cast<int>(s.kind));
    h.add(s.dt_ns);
    h.add(s.gyro);
    h.add(s.accel);
  }
  return h.value();
}

std::uint64_t hash_voyage(const SimulatedVoyage& v) {
  Hasher h;
  h.add(static_cast<std::int64_t>(hash_imu(v.imu)));
  for (const TrajectoryPoint& p : v.truth) {
    h.add(p.t_ns);
    h.add(p.pos.lat_rad);
    h.add(p.pos.lon_rad);
    h.add(p.pos.h_m);
    h.add(p.v_n);
    h.add(p.a_n);
    h.add(p.q_nb.w());
    h.add(p.q_nb.vec().eval());
    h.add(p.omega_nb_b);
  }
  for (const GnssFix& f : v.gnss) {
    h.add(f.t_ns);
    h.add(f.lat_rad);
    h.add(f.lon_rad);
    h.add(f.h_m);
    h.add(f.sigma_pos_ned_m);
    h.add(f.has_velocity);
    h.add(f.v_n_mps);
    h.add(f.sigma_vel_ned_mps);
    h.add(static_cast<int>(f.quality));
    h.add(f.num_satellites);
    h.add(f.hdop);
  }
  for (const HeadingSample& s : v.heading) {
    h.add(s.t_ns);
    h.add(s.heading_rad);
    h.add(static_cast<int>(s.source));
    h.add(s.valid);
  }
  for (const SpeedLogSample& s : v.speed_log) {
    h.add(s.t_ns);
    h.add(s.v_longitudinal_mps);
    h.add(s.v_transverse_mps);
    h.add(s.ground_referenced);
    h.add(s.valid);
  }
  for (double p : v.injected.wave_periods_s) h.add(p);
  return h.value();
}

double seconds_since_start(const SimulatedVoyage& v, TimeNs t_ns) { return to_seconds(t_ns - v.config.start_time_ns); }

// ---------------------------------------------------------------------------------------------------------
// Random numbers

TEST(SimRandom, StreamsAreReproducibleAndIndependent) {
  sim::Rng a(42, sim::Stream::kGyroWhite);
  sim::Rng b(42, sim::Stream::kGyroWhite);
  sim::Rng c(42, sim::Stream::kAccelWhite);
  sim::Rng d(43, sim::Stream::kGyroWhite);
  int equal_ac = 0;
  int equal_ad = 0;
  for (int i = 0; i < 1000; ++i) {
    const double x = a.normal();
    EXPECT_EQ(x, b.normal());
    equal_ac += x == c.normal();
    equal_ad += x == d.normal();
  }
  EXPECT_EQ(equal_ac, 0);
  EXPECT_EQ(equal_ad, 0);
}

TEST(SimRandom, NormalHasUnitMomentsAndUniformIsInRange) {
  sim::Rng r(5);
  std::vector<double> z(200000);
  for (double& v : z) v = r.normal();
  const Stats s = stats(z);
  // mean of N unit normals: sd 1/sqrt(N) = 2.2e-3 -> 5 sigma 0.011; variance: chi-square half width 5 sqrt(2/N)
  EXPECT_NEAR(s.mean, 0.0, 5.0 / std::sqrt(200000.0));
  EXPECT_NEAR(s.var, 1.0, var_ratio_halfwidth(z.size(), 5.0));
  double m4 = 0.0;
  for (double v : z) m4 += v * v * v * v;
  m4 /= static_cast<double>(z.size());
  // E z^4 = 3, var(z^4) = 105 - 9 = 96 -> sd of the mean sqrt(96/N) = 0.022; 5 sigma 0.11
  EXPECT_NEAR(m4, 3.0, 0.11);
  for (int i = 0; i < 100000; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
  }
}

// ---------------------------------------------------------------------------------------------------------
// Smooth manoeuvres and kinematics

TEST(SimMotion, SmoothStepReachesDeltaWithinLimitsAndIsConsistent) {
  for (const double delta : {6.0, -1.5, 0.2}) {
    const double max_rate = 0.05;
    const double ramp = 20.0;
    const sim::SmoothStep s = sim::SmoothStep::make(100.0, delta, max_rate, ramp);
    const double end = 100.0 + s.duration_s();
    EXPECT_EQ(s.eval(99.0).value, 0.0);
    EXPECT_DOUBLE_EQ(s.eval(end + 1.0).value, delta);
    // small changes: no plateau, duration 2 ramp; large: ramp + |delta| / max_rate
    const double expected = std::abs(delta) >= max_rate * ramp ? ramp + std::abs(delta) / max_rate : 2.0 * ramp;
    EXPECT_NEAR(s.duration_s(), expected, 1e-12);
    const double h = 1e-3;
    for (double t = 99.0; t < end + 1.0; t += 0.37) {
      const sim::SmoothStep::Value v = s.eval(t);
      EXPECT_LE(std::abs(v.rate), max_rate * (1.0 + 1e-12));
      EXPECT_LE(std::abs(v.rate_dot), max_rate * M_PI / (2.0 * ramp) * (1.0 + 1e-12));
      // central differences, truncation h^2/6 * third derivative (<= p (pi/T)^2 / 2 * h^2/6 ~ 1e-10) plus
      // rounding eps*|value|/h ~ 1e-12
      const double d_value = (s.eval(t + h).value - s.eval(t - h).value) / (2.0 * h);
      const double d_rate = (s.eval(t + h).rate - s.eval(t - h).rate) / (2.0 * h);
      EXPECT_NEAR(d_value, v.rate, 1e-9);
      EXPECT_NEAR(d_rate, v.rate_dot, 1e-7);
    }
  }
}

TEST(SimMotion, AnalyticDerivativesMatchFiniteDifferences) {
  const SimulatorConfig c = moving(1800.0, 100.0, 10.0);
  const sim::ShipMotion motion(c.voyage, sim::draw_sea_motion(c.sea, c.seed));
  const double h = 1e-3;
  double max_da = 0.0;
  double max_dw = 0.0;
  for (double t = 0.5; t < 1800.0; t += 7.3) {
    const sim::MotionState m = motion.at(t);
    const sim::MotionState mp = motion.at(t + h);
    const sim::MotionState mm = motion.at(t - h);
    // a_n = d(v_n)/dt
    const Eigen::Vector3d a_fd = (mp.v_n - mm.v_n) / (2.0 * h);
    max_da = std::max(max_da, (a_fd - m.a_n).norm());
    // omega_nb_b: q(t+h) = q(t-h) (x) exp(omega 2h) to O(h^3); angular-acceleration terms cancel in the centred
    // difference, leaving O(h^2 |omega_dot x omega|, h^2 |omega_ddot|) ~ 1e-8 rad/s
    const Eigen::Vector3d w_fd = rot::quat_to_rotvec(mm.q_nb.conjugate() * mp.q_nb) / (2.0 * h);
    max_dw = std::max(max_dw, (w_fd - m.omega_nb_b).norm());
    // velocity from speed and course, vertical from heave
    EXPECT_NEAR(m.v_n.head<2>().norm(), m.speed_mps, 1e-12);
  }
  // truncation h^2/6 |v'''| with |v'''| <= heave A w^3 ~ 0.5 * (2 pi/5)^3 = 1 m/s^3 -> 2e-7; rounding 1e-13/h
  EXPECT_LT(max_da, 1e-6);
  EXPECT_LT(max_dw, 1e-6);
}

TEST(SimMotion, HullHeelsOutwardInTurnsAndTrimsWithSpeed) {
  // One starboard turn of 90 deg at 1 deg/s and 6 m/s (plateau from 10 to 90 s), then a slow-down to 3 m/s;
  // calm sea so that the hull response is the only roll / pitch.
  VoyageProfile p;
  p.start_speed_mps = 6.0;
  p.legs = {{200.0, 6.0, 90.0 * M_PI / 180.0}, {300.0, 3.0, 0.0}};
  SeaState calm;
  calm.components = 0;
  HullResponse hull;
  hull.turn_heel_factor = 3.0;
  hull.speed_trim_rad_per_mps2 = 1.9e-4;
  const sim::ShipMotion rigid(p, sim::draw_sea_motion(calm, 1));
  const sim::ShipMotion heeled(p, sim::draw_sea_motion(calm, 1), hull);

  // Steady turn: phi = -k s chi' / g = -3 * 6 * (pi / 180) / 9.80665 = -0.03204 rad (-1.84 deg), to port.
  const sim::MotionState turn = heeled.at(50.0);
  EXPECT_NEAR(turn.euler.roll_rad, -3.0 * 6.0 * (M_PI / 180.0) / 9.80665, 1e-12);
  EXPECT_NEAR(turn.euler.roll_rad * 180.0 / M_PI, -1.835, 1e-3);
  EXPECT_NEAR(turn.euler.pitch_rad, 1.9e-4 * 36.0, 1e-12);  // 0.39 deg bow up at 6 m/s
  // After the slow-down: no heel, the trim of 3 m/s.
  const sim::MotionState slow = heeled.at(480.0);
  EXPECT_NEAR(slow.euler.roll_rad, 0.0, 1e-15);
  EXPECT_NEAR(slow.euler.pitch_rad, 1.9e-4 * 9.0, 1e-12);
  // Horizontal motion (speed, course, position rates) is the rigid hull's; only the attitude differs.
  for (const double t : {5.0, 50.0, 95.0, 250.0}) {
    EXPECT_EQ(heeled.at(t).v_n, rigid.at(t).v_n) << t;
    EXPECT_EQ(heeled.at(t).euler.yaw_rad, rigid.at(t).euler.yaw_rad) << t;
  }
  // A zero hull response is the two-argument (rigid) motion, bit for bit.
  const sim::ShipMotion zero(p, sim::draw_sea_motion(calm, 1), HullResponse{});
  EXPECT_EQ(zero.at(50.0).q_nb.coeffs(), rigid.at(50.0).q_nb.coeffs());
  // euler() (the gyrocompass's and the TG's source) agrees with at().
  EXPECT_EQ(heeled.euler(50.0).roll_rad, turn.euler.roll_rad);
  EXPECT_EQ(heeled.euler(480.0).pitch_rad, slow.euler.pitch_rad);

  // simulate_voyage takes the hull from its config: the truth attitude in the turn is heeled.
  SimulatorConfig sc;
  sc.duration_s = 100.0;
  sc.imu.rate_hz = 10.0;
  sc.voyage = p;
  sc.sea = calm;
  sc.hull = hull;
  const SimulatedVoyage v = simulate_voyage(sc);
  const TrajectoryPoint& at50 = v.truth[500];
  ASSERT_EQ(at50.t_ns, sc.start_time_ns + 50 * kNsPerSecond);
  EXPECT_NEAR(rot::quat_to_euler(at50.q_nb).roll_rad, turn.euler.roll_rad, 1e-9);
}

TEST(SimMotion, HullResponseRatesMatchFiniteDifferences) {
  // The added roll / pitch rates enter omega_nb_b (the IMU's gyros): check them, and the body rate, against
  // centred differences over a voyage with turns, speed changes and waves, at the entry / exit of the ramps.
  SimulatorConfig c = moving(1800.0, 100.0, 10.0);
  c.hull.turn_heel_factor = 3.0;
  c.hull.speed_trim_rad_per_mps2 = 1.9e-4;
  const sim::ShipMotion motion(c.voyage, sim::draw_sea_motion(c.sea, c.seed), c.hull);
  const double h = 1e-3;
  double max_de = 0.0, max_dw = 0.0;
  for (double t = 0.5; t < 1800.0; t += 1.7) {
    const sim::MotionState m = motion.at(t);
    const sim::MotionState mp = motion.at(t + h);
    const sim::MotionState mm = motion.at(t - h);
    const Eigen::Vector3d e_fd((mp.euler.roll_rad - mm.euler.roll_rad) / (2.0 * h),
                               (mp.euler.pitch_rad - mm.euler.pitch_rad) / (2.0 * h),
                               (mp.euler.yaw_rad - mm.euler.yaw_rad) / (2.0 * h));
    max_de = std::max(max_de, (e_fd - m.euler_rates_radps).norm());
    const Eigen::Vector3d w_fd = rot::quat_to_rotvec(mm.q_nb.conjugate() * mp.q_nb) / (2.0 * h);
    max_dw = std::max(max_dw, (w_fd - m.omega_nb_b).norm());
  }
  EXPECT_LT(max_de, 1e-6);
  EXPECT_LT(max_dw, 1e-6);
}

TEST(SimMotion, DefaultVoyageHasTheAdvertisedShape) {
  for (const double duration : {1800.0, 3600.0, 300.0}) {
    SimulatorConfig c = moving(duration, 10.0, 10.0);
    ASSERT_EQ(validate(c), "") << duration;
    c.sea.components = 0;
    const sim::ShipMotion motion(c.voyage, sim::draw_sea_motion(c.sea, c.seed));
    EXPECT_EQ(motion.at(0.0).speed_mps, 0.0);  // departure from rest
    EXPECT_NEAR(motion.at(0.15 * duration).speed_mps, 6.0, 1e-12);
    EXPECT_NEAR(motion.at(duration).speed_mps, 4.5, 1e-12);
    EXPECT_NEAR(motion.at(duration).course_rad - motion.at(0.0).course_rad, 15.0 * kDeg, 1e-12);
    EXPECT_EQ(c.voyage.legs.size(), 5U);
    int turns = 0;
    for (const sim::SmoothStep& s : motion.course_steps()) turns += s.delta != 0.0;
    EXPECT_EQ(turns, 3);
    double max_accel = 0.0;
    double max_turn = 0.0;
    for (double t = 0.0; t <= duration; t += duration / 5000.0) {
      const sim::MotionState m = motion.at(t);
      max_accel = std::max(max_accel, std::abs(m.a_n.head<2>().dot(m.v_n.head<2>().normalized())));
      max_turn = std::max(max_turn, std::abs(m.euler_rates_radps.z()));
    }
    EXPECT_LE(max_accel, c.voyage.max_accel_mps2 * (1.0 + 1e-9));
    EXPECT_LE(max_turn, c.voyage.max_turn_rate_radps * (1.0 + 1e-9));
  }
  EXPECT_THROW(default_voyage_profile(0.0), std::invalid_argument);
  // At 30 min the nominal limits (0.05 m/s^2, 1 deg/s) are kept.
  const VoyageProfile p = default_voyage_profile(1800.0);
  EXPECT_DOUBLE_EQ(p.max_accel_mps2, 0.05);
  EXPECT_DOUBLE_EQ(p.max_turn_rate_radps, VoyageProfile{}.max_turn_rate_radps);
}

TEST(SimMotion, TruthPositionMatchesTheRhumbLineToMicrometres) {
  // Constant speed and course on the ellipsoid (h = 0, no waves) is a rhumb line; GeographicLib's Rhumb::Direct
  // solves it in closed form. RK4 at the IMU rate (50 Hz here) has a global error O(h^4), ~1e-12 m for this ODE,
  // and the Kahan-compensated sum keeps rounding at the same level; GeographicLib's rhumb solution is good to
  // ~1e-9 m. Bound 1e-7 m (<< 1 mm).
  SimulatorConfig c;
  c.seed = 3;
  c.duration_s = 1800.0;
  c.imu.rate_hz = 50.0;
  c.truth_rate_hz = 1.0;
  c.sea.components = 0;
  c.voyage.start = {0.6213372, 2.4417328, 0.0};
  c.voyage.start_heading_rad = 37.0 * kDeg;
  c.voyage.start_speed_mps = 6.0;
  c.gnss.rate_hz = 0.1;
  c.heading.rate_hz = 0.1;
  const SimulatedVoyage v = simulate_voyage(c);
  const GeographicLib::Rhumb& rhumb = GeographicLib::Rhumb::WGS84();
  double max_err = 0.0;
  for (const TrajectoryPoint& p : v.truth) {
    const double t = seconds_since_start(v, p.t_ns);
    double lat2 = 0.0;
    double lon2 = 0.0;
    rhumb.Direct(c.voyage.start.lat_rad * rot::kRadToDeg, c.voyage.start.lon_rad * rot::kRadToDeg, 37.0,
                 6.0 * t, lat2, lon2);
    const Geodetic exact{lat2 * kDeg, lon2 * kDeg, 0.0};
    max_err = std::max(max_err, wgs84::geodetic_to_ned(p.pos, exact).norm());
  }
  EXPECT_LT(max_err, 1e-7) << "max truth position error vs rhumb line [m]";
  // And the rhumb-line distance and azimuth of the end point are those of the voyage.
  double s12 = 0.0;
  double azi12 = 0.0;
  rhumb.Inverse(v.truth.front().pos.lat_rad * rot::kRadToDeg, v.truth.front().pos.lon_rad * rot::kRadToDeg,
                v.truth.back().pos.lat_rad * rot::kRadToDeg, v.truth.back().pos.lon_rad * rot::kRadToDeg, s12, azi12);
  EXPECT_NEAR(s12, 6.0 * 1800.0, 1e-6);
  EXPECT_NEAR(azi12, 37.0, 1e-9);
}

TEST(SimMotion, TruthPositionConvergesAtFourthOrderWithWavesAndManoeuvres) {
  // Richardson check of the RK4 truth with heave and manoeuvres over 30 min: the 50 Hz and 100 Hz solutions
  // differ by (1 - 1/16) of the 50 Hz error, and the 100 Hz error is 16 times smaller again. The global RK4
  // error is dominated by heave (A 0.5 m, T >= 5 s): ~T_run h^4 |y^(5)| / 2880 ~ 1800 * 1.6e-7 * 1.6 / 2880
  // ~ 2e-10 m at h = 20 ms; plus Kahan-compensated rounding, ~1e-12 m. Bounds: 1e-8 m on the difference and
  // on the analytic height h(t) = h0 + heave(t) - heave(0) (dh/dt = -v_D = heave rate), i.e. the 100 Hz
  // truth is good to << 1 mm.
  const SimulatorConfig c = moving(1800.0, 100.0, 10.0);
  const sim::ShipMotion motion(c.voyage, sim::draw_sea_motion(c.sea, c.seed));
  sim::PositionIntegrator coarse(motion, c.voyage.start, 0.0);
  sim::PositionIntegrator fine(motion, c.voyage.start, 0.0);
  double max_diff = 0.0;
  double max_dh_analytic = 0.0;
  double h0 = 0.0;
  for (const sim::WaveComponent& w : motion.sea().heave) h0 += w.amplitude * std::sin(w.phase_rad);
  for (int k = 1; k <= 90000; ++k) {
    coarse.step_to(k * 0.02);
    fine.step_to((2 * k - 1) * 0.01);
    fine.step_to(k * 0.02);
    if (k % 500 == 0) {
      max_diff = std::max(max_diff, wgs84::geodetic_to_ned(coarse.current(), fine.current()).norm());
      double heave = 0.0;
      for (const sim::WaveComponent& w : motion.sea().heave) {
        heave += w.amplitude * std::sin(w.omega_radps * k * 0.02 + w.phase_rad);
      }
      max_dh_analytic = std::max(max_dh_analytic, std::abs(fine.current().h_m - (heave - h0)));
    }
  }
  EXPECT_LT(max_diff, 1e-8) << "RK4 50 Hz vs 100 Hz [m]";
  EXPECT_LT(max_dh_analytic, 1e-8);
  // Hermite interpolation inside a step agrees with a direct RK4 step to the same instant: O(h^4) ~ 1e-11 m;
  // the comparison through ECEF (coordinates ~6e6 m) resolves ~1e-9 m, hence the bound 1e-8 m.
  sim::PositionIntegrator direct(motion, c.voyage.start, 0.0);
  sim::PositionIntegrator interp(motion, c.voyage.start, 0.0);
  for (int k = 1; k <= 500; ++k) {
    interp.step_to(k * 0.01);
    direct.step_to(k * 0.01);
  }
  interp.step_to(5.01);
  direct.step_to(5.0037);
  EXPECT_LT(wgs84::geodetic_to_ned(interp.at(5.0037), direct.current()).norm(), 1e-8);
}

TEST(SimMotion, SeaStatePeriodsAreDrawnInRangeAndDriveTheAttitude) {
  SimulatorConfig c = calm_stationary(120.0, 10.0);
  c.sea = SeaState{};
  c.sea.components = 4;
  const SimulatedVoyage v = simulate_voyage(c);
  const InjectedErrors& inj = v.injected;
  ASSERT_EQ(inj.wave_periods_s.size(), 16U);
  ASSERT_EQ(inj.wave_phases_rad.size(), 16U);
  ASSERT_EQ(inj.wave_amplitudes.size(), 16U);
  for (double p : inj.wave_periods_s) {
    EXPECT_GE(p, 5.0);
    EXPECT_LE(p, 15.0);
  }
  EXPECT_NE(inj.wave_periods_s[0], inj.wave_periods_s[1]);
  EXPECT_NEAR(inj.wave_amplitudes[0], c.sea.roll_amplitude_rad / 4.0, 1e-15);
  // Roll and pitch of the truth are exactly the injected sums of sinusoids (yaw: start heading 0 + waves).
  double max_err = 0.0;
  for (const TrajectoryPoint& p : v.truth) {
    const double t = seconds_since_start(v, p.t_ns);
    double roll = 0.0;
    double pitch = 0.0;
    double heave = 0.0;
    for (int i = 0; i < 4; ++i) {
      roll += inj.wave_amplitudes[i] * std::sin(2.0 * M_PI * t / inj.wave_periods_s[i] + inj.wave_phases_rad[i]);
      pitch += inj.wave_amplitudes[4 + i] *
               std::sin(2.0 * M_PI * t / inj.wave_periods_s[4 + i] + inj.wave_phases_rad[4 + i]);
      heave -= inj.wave_amplitudes[12 + i] * 2.0 * M_PI / inj.wave_periods_s[12 + i] *
               std::cos(2.0 * M_PI * t / inj.wave_periods_s[12 + i] + inj.wave_phases_rad[12 + i]);
    }
    const rot::Euler e = rot::quat_to_euler(p.q_nb);
    max_err = std::max({max_err, std::abs(e.roll_rad - roll), std::abs(e.pitch_rad - pitch),
                        std::abs(p.v_n.z() - heave)});
  }
  // quaternion -> Euler round trip and period/omega round trip: ~1e-15 relative
  EXPECT_LT(max_err, 1e-12);
  // A narrower band is honoured too.
  c.sea.period_min_s = 8.0;
  c.sea.period_max_s = 9.0;
  for (double p : simulate_voyage(c).injected.wave_periods_s) {
    EXPECT_GE(p, 8.0);
    EXPECT_LE(p, 9.0);
  }
}

// ---------------------------------------------------------------------------------------------------------
// Time grid and truth

TEST(Simulator, TimeGridOfImuTruthAndAids) {
  SimulatorConfig c = moving(60.0, 100.0, 10.0);
  c.gnss.rate_hz = 5.0;
  c.heading.rate_hz = 10.0;
  c.speed_log.enabled = true;
  c.speed_log.rate_hz = 2.0;
  SimulatedVoyage v = simulate_voyage(c);
  const TimeNs t0 = c.start_time_ns;
  ASSERT_EQ(v.imu.size(), 6001U);  // rate mode: samples at 0, 10 ms, ..., 60 s
  for (std::size_t k = 0; k < v.imu.size(); ++k) {
    ASSERT_EQ(v.imu[k].t_ns, t0 + static_cast<TimeNs>(k) * 10'000'000);
    ASSERT_EQ(v.imu[k].kind, ImuKind::kRate);
  }
  ASSERT_EQ(v.truth.size(), 601U);
  for (std::size_t j = 0; j < v.truth.size(); ++j) ASSERT_EQ(v.truth[j].t_ns, v.imu[10 * j].t_ns);
  EXPECT_EQ(v.gnss.size(), 301U);
  EXPECT_EQ(v.heading.size(), 601U);
  EXPECT_EQ(v.speed_log.size(), 121U);
  EXPECT_EQ(v.gnss.back().t_ns, t0 + 60 * kNsPerSecond);

  c.imu.kind = ImuKind::kIncrement;
  v = simulate_voyage(c);
  ASSERT_EQ(v.imu.size(), 6000U);  // increment mode: intervals ending at 10 ms, ..., 60 s
  for (std::size_t k = 0; k < v.imu.size(); ++k) {
    ASSERT_EQ(v.imu[k].t_ns, t0 + static_cast<TimeNs>(k + 1) * 10'000'000);
    ASSERT_EQ(v.imu[k].dt_ns, 10'000'000);
    ASSERT_EQ(v.imu[k].kind, ImuKind::kIncrement);
  }
  // A rate with a non-integer nanosecond period: times are rounded, dt_ns follows them exactly.
  c.imu.rate_hz = 300.0;
  c.truth_rate_hz = 100.0;
  c.duration_s = 1.0;
  v = simulate_voyage(c);
  ASSERT_EQ(v.imu.size(), 300U);
  TimeNs prev = t0;
  for (const ImuSample& s : v.imu) {
    EXPECT_EQ(s.dt_ns, s.t_ns - prev);
    EXPECT_NEAR(static_cast<double>(s.dt_ns), 1e9 / 300.0, 1.0);
    prev = s.t_ns;
  }
  EXPECT_EQ(v.imu.back().t_ns, t0 + kNsPerSecond);
}

TEST(Simulator, RateModeImuIsTheIdealImuOfTheTruthWhenErrorFree) {
  const SimulatorConfig c = moving(60.0, 50.0, 50.0);
  const SimulatedVoyage v = simulate_voyage(c);
  ASSERT_EQ(v.truth.size(), v.imu.size());
  for (std::size_t k = 0; k < v.imu.size(); ++k) {
    const IdealImu ideal = ideal_imu(v.truth[k], c.tg);
    ASSERT_EQ(v.imu[k].gyro, ideal.omega_ib_b) << k;
    ASSERT_EQ(v.imu[k].accel, ideal.f_b) << k;
  }
  EXPECT_EQ(v.injected.gyro_bias_mean_radps, Eigen::Vector3d::Zero());
}

TEST(Simulator, IncrementModeIntegratesTheIdealImu) {
  // The increments are quadratures of the ideal rates. Cross-checks: against the substep-refined quadrature
  // (3-point Gauss-Legendre, error O(dt^7), split at the manoeuvre breakpoints), and against an independent
  // quadrature: composite Simpson on the rate-mode samples of the same voyage at 8x the rate. Simpson assumes
  // a smooth integrand, so the intervals containing a manoeuvre breakpoint (where d^2 omega / dt^2 jumps;
  // Simpson then errs by O(h^3 * jump) ~ 1e-8) are compared separately with a looser bound.
  // The 60 s default voyage has compressed, lively manoeuvres (ramps 0.9 s, turn rates ~10 deg/s).
  SimulatorConfig c = moving(60.0, 25.0, 25.0);
  const sim::ShipMotion motion(c.voyage, sim::draw_sea_motion(c.sea, c.seed));
  const std::vector<double>& breaks = motion.breakpoints();
  c.imu.kind = ImuKind::kIncrement;
  const SimulatedVoyage inc = simulate_voyage(c);
  c.imu.increment_substeps = 4;
  const SimulatedVoyage inc4 = simulate_voyage(c);
  SimulatorConfig r = c;
  r.imu.kind = ImuKind::kRate;
  r.imu.rate_hz = 200.0;
  r.truth_rate_hz = 25.0;
  const SimulatedVoyage rate = simulate_voyage(r);
  ASSERT_EQ(inc.imu.size(), 1500U);
  double max_gl_w = 0.0;
  double max_gl_v = 0.0;
  double max_simpson_w = 0.0;
  double max_simpson_v = 0.0;
  double max_dtheta = 0.0;
  double max_kink_w = 0.0;
  int kinked = 0;
  for (std::size_t k = 0; k < inc.imu.size(); ++k) {
    const double ta = 0.04 * static_cast<double>(k);
    bool has_break = false;
    for (double b : breaks) has_break |= b > ta && b < ta + 0.04;
    max_gl_w = std::max(max_gl_w, (inc.imu[k].gyro - inc4.imu[k].gyro).norm());
    max_gl_v = std::max(max_gl_v, (inc.imu[k].accel - inc4.imu[k].accel).norm());
    // Composite Simpson over the 8 rate samples of the interval (h = 5 ms)
    Eigen::Vector3d w = Eigen::Vector3d::Zero();
    Eigen::Vector3d f = Eigen::Vector3d::Zero();
    for (int j = 0; j <= 8; ++j) {
      const double wt = (j == 0 || j == 8) ? 1.0 : (j % 2 ? 4.0 : 2.0);
      w += wt * rate.imu[8 * k + j].gyro;
      f += wt * rate.imu[8 * k + j].accel;
    }
    w *= 0.005 / 3.0;
    f *= 0.005 / 3.0;
    if (has_break) {
      ++kinked;
      max_kink_w = std::max(max_kink_w, (inc.imu[k].gyro - w).norm());
    } else {
      max_simpson_w = std::max(max_simpson_w, (inc.imu[k].gyro - w).norm());
      max_simpson_v = std::max(max_simpson_v, (inc.imu[k].accel - f).norm());
    }
    max_dtheta = std::max(max_dtheta, inc.imu[k].gyro.norm());
  }
  // GL-3 error on [a, b]: (b-a)^7 / 2016000 |w^(6)|. The fastest pieces are the turn-rate ramps,
  // w = p (1 - cos(k t)) / 2 with p ~ 0.19 rad/s, k = pi / 0.9 s: |w^(6)| ~ p k^6 / 2 ~ 170 rad/s^7, so over
  // 40 ms: 1.6e-10 * 170 / 2e6 ~ 1.4e-14 rad (observed 1.4e-14). Bound 1e-13. f_b: the same ramps times the
  // speed (6 m/s) -> 1e-13 m/s; bound 1e-12.
  EXPECT_LT(max_gl_w, 1e-13);
  EXPECT_LT(max_gl_v, 1e-12);
  // Composite Simpson, h = 5 ms over 40 ms: (b-a) h^4 |w''''| / 180 with |w''''| ~ p k^4 / 2 ~ 14 rad/s^5
  // -> 0.04 * 6.25e-10 * 14 / 180 ~ 2e-12 rad (observed 1.9e-12). Bound 1e-11 rad; f_b (x 6 m/s, plus
  // gravity rotated by the waves) 1e-10 m/s.
  EXPECT_LT(max_simpson_w, 1e-11);
  EXPECT_LT(max_simpson_v, 1e-10);
  EXPECT_GT(kinked, 10);
  EXPECT_LT(max_kink_w, 1e-6);
  EXPECT_GT(max_dtheta, 1e-4);  // the test is not vacuous: waves make rates of ~0.05 rad/s
}

// ---------------------------------------------------------------------------------------------------------
// IMU errors

TEST(SimulatorImu, ConstantBiasAndWhiteNoiseAreRecoveredRateMode) {
  // Gently moving (default voyage with waves), rate mode, constant bias + white noise only. The error
  // e = imu - ideal_imu(truth) is bias + density sqrt(rate) n. Over N samples:
  //   mean(e) - bias ~ N(0, sigma^2 / N)            -> |.| < 5 sigma / sqrt(N)
  //   s^2 / sigma^2 ~ chi2(N-1)/(N-1) ~ N(1, 2/(N-1)) -> |. - 1| < 5 sqrt(2/(N-1))
  SimulatorConfig c = moving(600.0, 100.0, 100.0);
  ImuErrorModel& e = c.imu.errors;
  e.gyro_bias_radps = Eigen::Vector3d(-0.0913, 0.102, 0.003585) * kDeg;  // paper Sim A
  e.accel_bias_mps2 = Eigen::Vector3d(0.039, 0.016, -0.01033);
  e.gyro_arw_radps_rthz = Eigen::Vector3d(6.4e-3, 6.0e-3, 1.9e-4) * kDeg;  // paper T1 "RW" as density (Q6)
  e.accel_vrw_mps2_rthz = Eigen::Vector3d(2.1e-4, 3.0e-4, 3.0e-4);
  const SimulatedVoyage v = simulate_voyage(c);
  ASSERT_EQ(v.imu.size(), v.truth.size());
  const std::size_t n = v.imu.size();
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<double> eg(n);
    std::vector<double> ea(n);
    for (std::size_t k = 0; k < n; ++k) {
      const IdealImu ideal = ideal_imu(v.truth[k], c.tg);
      eg[k] = v.imu[k].gyro[axis] - ideal.omega_ib_b[axis];
      ea[k] = v.imu[k].accel[axis] - ideal.f_b[axis];
    }
    const Stats sg = stats(eg);
    const Stats sa = stats(ea);
    const double sig_g = e.gyro_arw_radps_rthz[axis] * std::sqrt(c.imu.rate_hz);
    const double sig_a = e.accel_vrw_mps2_rthz[axis] * std::sqrt(c.imu.rate_hz);
    EXPECT_NEAR(sg.mean, e.gyro_bias_radps[axis], 5.0 * sig_g / std::sqrt(static_cast<double>(n))) << axis;
    EXPECT_NEAR(sa.mean, e.accel_bias_mps2[axis], 5.0 * sig_a / std::sqrt(static_cast<double>(n))) << axis;
    EXPECT_NEAR(sg.var / (sig_g * sig_g), 1.0, var_ratio_halfwidth(n, 5.0)) << axis;
    EXPECT_NEAR(sa.var / (sig_a * sig_a), 1.0, var_ratio_halfwidth(n, 5.0)) << axis;
  }
  // The realised mean of the total bias is the constant bias when no RW / GM is enabled.
  EXPECT_EQ(v.injected.gyro_bias_mean_radps, e.gyro_bias_radps);
  EXPECT_EQ(v.injected.accel_bias_mean_mps2, e.accel_bias_mps2);
  EXPECT_EQ(v.injected.seed, c.seed);
  EXPECT_EQ(v.injected.imu.gyro_arw_radps_rthz, e.gyro_arw_radps_rthz);
}

TEST(SimulatorImu, ConstantBiasAndWhiteNoiseAreRecoveredIncrementMode) {
  // Stationary calm ship: the ideal rates are constant, so the ideal increment is ideal_imu * dt exactly (to
  // rounding). e = increment - ideal dt = bias dt + density sqrt(dt) n: same intervals as above per increment.
  SimulatorConfig c = calm_stationary(600.0, 100.0);
  c.imu.kind = ImuKind::kIncrement;
  ImuErrorModel& e = c.imu.errors;
  e.gyro_bias_radps = Eigen::Vector3d(1e-3, -2e-3, 5e-5);
  e.accel_bias_mps2 = Eigen::Vector3d(0.02, -0.01, 0.005);
  e.gyro_arw_radps_rthz = Eigen::Vector3d(1e-4, 2e-4, 3e-6);
  e.accel_vrw_mps2_rthz = Eigen::Vector3d(2e-4, 3e-4, 1e-3);
  const SimulatedVoyage v = simulate_voyage(c);
  const IdealImu ideal = ideal_imu(v.truth.front(), c.tg);
  const double dt = 0.01;
  const std::size_t n = v.imu.size();
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<double> eg(n);
    std::vector<double> ea(n);
    for (std::size_t k = 0; k < n; ++k) {
      eg[k] = v.imu[k].gyro[axis] - ideal.omega_ib_b[axis] * dt;
      ea[k] = v.imu[k].accel[axis] - ideal.f_b[axis] * dt;
    }
    const Stats sg = stats(eg);
    const Stats sa = stats(ea);
    const double sig_g = e.gyro_arw_radps_rthz[axis] * std::sqrt(dt);
    const double sig_a = e.accel_vrw_mps2_rthz[axis] * std::sqrt(dt);
    EXPECT_NEAR(sg.mean, e.gyro_bias_radps[axis] * dt, 5.0 * sig_g / std::sqrt(static_cast<double>(n))) << axis;
    EXPECT_NEAR(sa.mean, e.accel_bias_mps2[axis] * dt, 5.0 * sig_a / std::sqrt(static_cast<double>(n))) << axis;
    EXPECT_NEAR(sg.var / (sig_g * sig_g), 1.0, var_ratio_halfwidth(n, 5.0)) << axis;
    EXPECT_NEAR(sa.var / (sig_a * sig_a), 1.0, var_ratio_halfwidth(n, 5.0)) << axis;
  }
}

TEST(SimulatorImu, GaussMarkovInstabilityHasTheConfiguredSigmaAndCorrelationTime) {
  // GM only (no white noise), rate mode, stationary calm ship: e_k = b_gm(t_k) exactly.
  // tau = 2 s at 50 Hz over 2000 s: N = 100001, phi = exp(-dt/tau).
  //  (1) Exact discretization: u_k = e_k - phi e_{k-1} ~ N(0, sigma^2 (1 - phi^2)) iid -> chi-square interval.
  //  (2) Autocorrelation at lag tau (L = 100 samples) ~ e^-1. Bartlett's variance for an AR(1):
  //      var(rho_L) ~ [(1 + phi^2)(1 - phi^2L)/(1 - phi^2) - 2 L phi^2L] / N  -> sd ~ 0.024; bound 5 sd.
  //  (3) Sample variance ~ sigma^2 with relative sd sqrt(2 (1 + phi^2) / (N (1 - phi^2))) ~ 0.045; bound 5 sd.
  SimulatorConfig c = calm_stationary(2000.0, 50.0);
  const double tau = 2.0;
  c.imu.errors.bias_correlation_time_s = tau;
  c.imu.errors.gyro_bias_instability_radps = Eigen::Vector3d(5.3e-3, 4.9e-3, 2.2e-5) * kDeg;  // paper T1 BI
  c.imu.errors.accel_bias_instability_mps2 = Eigen::Vector3d(2.5e-5, 3.1e-5, 7.8e-5);
  const SimulatedVoyage v = simulate_voyage(c);
  const IdealImu ideal = ideal_imu(v.truth.front(), c.tg);
  const std::size_t n = v.imu.size();
  const double dt = 1.0 / c.imu.rate_hz;
  const double phi = std::exp(-dt / tau);
  const std::size_t lag = 100;
  const double l = static_cast<double>(lag);
  const double bartlett_var = ((1.0 + phi * phi) * (1.0 - std::pow(phi, 2.0 * l)) / (1.0 - phi * phi) -
                               2.0 * l * std::pow(phi, 2.0 * l)) /
                              static_cast<double>(n);
  const double var_rel_sd = std::sqrt(2.0 * (1.0 + phi * phi) / (static_cast<double>(n) * (1.0 - phi * phi)));
  for (int sensor = 0; sensor < 2; ++sensor) {
    for (int axis = 0; axis < 3; ++axis) {
      const double sigma = sensor == 0 ? c.imu.errors.gyro_bias_instability_radps[axis]
                                       : c.imu.errors.accel_bias_instability_mps2[axis];
      std::vector<double> e(n);
      for (std::size_t k = 0; k < n; ++k) {
        e[k] = sensor == 0 ? v.imu[k].gyro[axis] - ideal.omega_ib_b[axis] : v.imu[k].accel[axis] - ideal.f_b[axis];
      }
      std::vector<double> u(n - 1);
      for (std::size_t k = 1; k < n; ++k) u[k - 1] = e[k] - phi * e[k - 1];
      const Stats su = stats(u);
      const double sig_u2 = sigma * sigma * (1.0 - phi * phi);
      EXPECT_NEAR(su.var / sig_u2, 1.0, var_ratio_halfwidth(u.size(), 5.0)) << sensor << axis;
      const Stats se = stats(e);
      double c0 = 0.0;
      double cl = 0.0;
      for (std::size_t k = 0; k < n; ++k) c0 += (e[k] - se.mean) * (e[k] - se.mean);
      for (std::size_t k = lag; k < n; ++k) cl += (e[k] - se.mean) * (e[k - lag] - se.mean);
      EXPECT_NEAR(cl / c0, std::exp(-1.0), 5.0 * std::sqrt(bartlett_var)) << sensor << axis;
      EXPECT_NEAR(se.var / (sigma * sigma), 1.0, 5.0 * var_rel_sd) << sensor << axis;
      // The injected realised mean is the mean of the process over the run.
      const double injected =
          sensor == 0 ? v.injected.gyro_bias_mean_radps[axis] : v.injected.accel_bias_mean_mps2[axis];
      EXPECT_NEAR(injected, se.mean, 1e-12 * sigma + 1e-18) << sensor << axis;
    }
  }
}

TEST(SimulatorImu, BiasRandomWalkIncrementsHaveTheConfiguredDensity) {
  // RW only, increment mode, stationary: e_k = (b_{k-1} + b_k)/2 dt (trapezoid of the sampled walk), so
  // (e_{k+1} - e_{k-1}) / dt = (b_{k+1} - b_{k-1}) / 2 + ... ; simpler: 2 e_k / dt - (previous sample value)
  // recovers b_k recursively from b_0 = 0. Its steps b_k - b_{k-1} ~ N(0, q^2 dt) -> chi-square interval.
  SimulatorConfig c = calm_stationary(600.0, 100.0);
  c.imu.kind = ImuKind::kIncrement;
  c.imu.errors.gyro_bias_rw_radps_rts = Eigen::Vector3d(1e-5, 2e-5, 3e-7);
  c.imu.errors.accel_bias_rw_mps2_rts = Eigen::Vector3d(3e-4, 2e-4, 1e-4);
  const SimulatedVoyage v = simulate_voyage(c);
  const IdealImu ideal = ideal_imu(v.truth.front(), c.tg);
  const double dt = 0.01;
  for (int sensor = 0; sensor < 2; ++sensor) {
    for (int axis = 0; axis < 3; ++axis) {
      const double q = sensor == 0 ? c.imu.errors.gyro_bias_rw_radps_rts[axis]
                                   : c.imu.errors.accel_bias_rw_mps2_rts[axis];
      double b_prev = 0.0;
      std::vector<double> steps;
      double mean_b = 0.0;
      for (const ImuSample& s : v.imu) {
        const double e = sensor == 0 ? s.gyro[axis] - ideal.omega_ib_b[axis] * dt : s.accel[axis] - ideal.f_b[axis] * dt;
        const double b = 2.0 * e / dt - b_prev;
        steps.push_back(b - b_prev);
        mean_b += 0.5 * (b + b_prev);
        b_prev = b;
      }
      const Stats st = stats(steps);
      // Rounding: e carries ~1e-16 |ideal dt| absolute error, amplified by 2/dt and accumulated over the
      // recursion (a random walk of rounding errors): ~sqrt(6e4) * 2e-16 * 10 * 200 ~ 1e-10, << q sqrt(dt).
      EXPECT_NEAR(st.var / (q * q * dt), 1.0, var_ratio_halfwidth(steps.size(), 5.0)) << sensor << axis;
      const double injected =
          sensor == 0 ? v.injected.gyro_bias_mean_radps[axis] : v.injected.accel_bias_mean_mps2[axis];
      EXPECT_NEAR(injected, mean_b / static_cast<double>(v.imu.size()), 1e-8 * q) << sensor << axis;
    }
  }
}

TEST(SimulatorImu, QuantizationGivesLsbMultiplesWithoutBias) {
  // Same seed with and without quantization: the quantizer draws no random numbers, so the difference is the
  // quantization error alone. With residual carry the running sum of the error stays within LSB / 2, so
  // every sample is a multiple of the LSB and the mean error over N samples is <= LSB / (2 N).
  for (const ImuKind kind : {ImuKind::kRate, ImuKind::kIncrement}) {
    SimulatorConfig c = moving(120.0, 100.0, 10.0);
    c.imu.kind = kind;
    c.imu.errors.gyro_arw_radps_rthz.setConstant(1e-4);
    c.imu.errors.accel_vrw_mps2_rthz.setConstant(1e-3);
    const SimulatedVoyage raw = simulate_voyage(c);
    c.imu.errors.gyro_quantization_rad = 1e-6;  // rate-mode LSB: 1e-4 rad/s at 100 Hz
    c.imu.errors.accel_quantization_mps = 1e-4;
    const SimulatedVoyage q = simulate_voyage(c);
    const double scale = kind == ImuKind::kRate ? c.imu.rate_hz : 1.0;
    const double lsb_g = c.imu.errors.gyro_quantization_rad * scale;
    const double lsb_a = c.imu.errors.accel_quantization_mps * scale;
    ASSERT_EQ(raw.imu.size(), q.imu.size());
    Eigen::Vector3d sum_g = Eigen::Vector3d::Zero();
    Eigen::Vector3d sum_a = Eigen::Vector3d::Zero();
    double max_run_g = 0.0;
    double max_err_g = 0.0;
    int not_on_grid = 0;
    for (std::size_t k = 0; k < q.imu.size(); ++k) {
      for (int i = 0; i < 3; ++i) {
        const double ng = q.imu[k].gyro[i] / lsb_g;
        const double na = q.imu[k].accel[i] / lsb_a;
        // multiples of the LSB (the product lsb * integer is rounded, hence the relative tolerance)
        not_on_grid += std::abs(ng - std::round(ng)) > 1e-9 * std::max(1.0, std::abs(ng));
        not_on_grid += std::abs(na - std::round(na)) > 1e-9 * std::max(1.0, std::abs(na));
      }
      sum_g += q.imu[k].gyro - raw.imu[k].gyro;
      sum_a += q.imu[k].accel - raw.imu[k].accel;
      max_run_g = std::max(max_run_g, sum_g.cwiseAbs().maxCoeff());
      max_err_g = std::max(max_err_g, (q.imu[k].gyro - raw.imu[k].gyro).cwiseAbs().maxCoeff());
    }
    EXPECT_EQ(not_on_grid, 0);
    const double n = static_cast<double>(q.imu.size());
    // running-sum bound LSB/2 (+ accumulated rounding of the sums, ~N eps |x| ~ 1e-11 LSB-relative)
    EXPECT_LE(max_run_g, 0.5 * lsb_g * (1.0 + 1e-6));
    EXPECT_LE(sum_g.cwiseAbs().maxCoeff() / n, 0.5 * lsb_g / n * (1.0 + 1e-6));
    EXPECT_LE(sum_a.cwiseAbs().maxCoeff() / n, 0.5 * lsb_a / n * (1.0 + 1e-6));
    // each error is at most one LSB (carry in (-LSB/2, LSB/2] on both sides) and is actually used
    EXPECT_LE(max_err_g, lsb_g * (1.0 + 1e-9));
    EXPECT_GT(max_err_g, 0.25 * lsb_g);
  }
}

TEST(SimulatorImu, ErrorStreamsAreIndependentOfOtherSensors) {
  SimulatorConfig c = moving(60.0, 100.0, 10.0);
  c.imu.errors.gyro_arw_radps_rthz.setConstant(1e-4);
  c.imu.errors.accel_vrw_mps2_rthz.setConstant(1e-3);
  c.imu.errors.gyro_bias_instability_radps.setConstant(1e-5);
  const std::uint64_t base = hash_imu(simulate_voyage(c).imu);
  SimulatorConfig d = c;
  d.speed_log.enabled = true;
  d.gnss.rate_hz = 10.0;
  d.gnss.mode = GnssMode::kPpp;
  d.heading.rate_hz = 1.0;
  d.heading.sigma_rad = 0.01;
  EXPECT_EQ(hash_imu(simulate_voyage(d).imu), base);
  // Enabling the accelerometer random walk changes the accelerometers but not the gyros.
  d = c;
  d.imu.errors.accel_bias_rw_mps2_rts.setConstant(1e-4);
  const SimulatedVoyage a = simulate_voyage(c);
  const SimulatedVoyage b = simulate_voyage(d);
  int gyro_diff = 0;
  int accel_diff = 0;
  for (std::size_t k = 0; k < a.imu.size(); ++k) {
    gyro_diff += a.imu[k].gyro != b.imu[k].gyro;
    accel_diff += a.imu[k].accel != b.imu[k].accel;
  }
  EXPECT_EQ(gyro_diff, 0);
  EXPECT_GT(accel_diff, 0);
}

// ---------------------------------------------------------------------------------------------------------
// GNSS

/// Antenna truth at a truth point (independent route: ECEF lever arm), and its NED velocity (without the
/// ~1e-5 m/s transport-rate term).
struct AntennaTruth {
  Geodetic pos;
  Eigen::Vector3d v_n;
};
AntennaTruth antenna_truth(const TrajectoryPoint& p, const Eigen::Vector3d& l_b) {
  const Eigen::Matrix3d C_nb = p.q_nb.toRotationMatrix();
  const Eigen::Vector3d r_e =
      wgs84::geodetic_to_ecef(p.pos) + wgs84::C_ne(p.pos.lat_rad, p.pos.lon_rad).transpose() * (C_nb * l_b);
  return {wgs84::ecef_to_geodetic(r_e), p.v_n + C_nb * p.omega_nb_b.cross(l_b)};
}

TEST(SimulatorGnss, RtkNoiseAndLeverArmAreAsConfigured) {
  // Moving voyage with waves, 10 Hz RTK, lever arm 10 m up and 2 m forward: the lever moves the antenna by up
  // to ~0.5 m (roll 3 deg) and its velocity by ~0.6 m/s, far outside the noise intervals below.
  SimulatorConfig c = moving(600.0, 10.0, 10.0);
  c.gnss.rate_hz = 10.0;
  c.gnss.lever_arm_b_m = Eigen::Vector3d(2.0, 0.0, -10.0);
  const SimulatedVoyage v = simulate_voyage(c);
  ASSERT_EQ(v.gnss.size(), v.truth.size());
  const std::size_t n = v.gnss.size();
  std::vector<std::vector<double>> ep(3, std::vector<double>(n));
  std::vector<std::vector<double>> ev(3, std::vector<double>(n));
  for (std::size_t k = 0; k < n; ++k) {
    const GnssFix& f = v.gnss[k];
    ASSERT_EQ(f.t_ns, v.truth[k].t_ns);
    const AntennaTruth a = antenna_truth(v.truth[k], c.gnss.lever_arm_b_m);
    const Eigen::Vector3d d = wgs84::geodetic_to_ned({f.lat_rad, f.lon_rad, f.h_m}, a.pos);
    for (int i = 0; i < 3; ++i) {
      ep[i][k] = d[i];
      ev[i][k] = f.v_n_mps[i] - a.v_n[i];
    }
    EXPECT_EQ(f.quality, GnssQuality::kRtkFixed);
    EXPECT_TRUE(f.has_velocity);
    EXPECT_GE(f.num_satellites, 12);
    EXPECT_LE(f.num_satellites, 16);
    EXPECT_NEAR(f.hdop, 2.8 / std::sqrt(f.num_satellites), 1e-12);
  }
  const Eigen::Vector3d sig_p(c.gnss.sigma_horizontal_m, c.gnss.sigma_horizontal_m, c.gnss.sigma_vertical_m);
  EXPECT_EQ(v.gnss[0].sigma_pos_ned_m, sig_p);
  EXPECT_EQ(v.gnss[0].sigma_vel_ned_mps, Eigen::Vector3d::Constant(c.gnss.sigma_velocity_mps));
  for (int i = 0; i < 3; ++i) {
    const Stats sp = stats(ep[i]);
    const Stats sv = stats(ev[i]);
    const double sn = std::sqrt(static_cast<double>(n));
    EXPECT_NEAR(sp.mean, 0.0, 5.0 * sig_p[i] / sn) << i;
    EXPECT_NEAR(sp.var / (sig_p[i] * sig_p[i]), 1.0, var_ratio_halfwidth(n, 5.0)) << i;
    // velocity: the omitted transport-rate lever term is ~1e-5 m/s, < 2 % of the 5-sigma mean bound
    EXPECT_NEAR(sv.mean, 0.0, 5.0 * c.gnss.sigma_velocity_mps / sn) << i;
    EXPECT_NEAR(sv.var / std::pow(c.gnss.sigma_velocity_mps, 2), 1.0, var_ratio_halfwidth(n, 5.0)) << i;
  }
}

TEST(SimulatorGnss, PppErrorIsGaussMarkovPlusWhite) {
  // PPP with white noise off: the error is a pure GM process; its AR(1) innovations
  // u_k = e_k - phi e_{k-1} are iid N(0, sigma^2 (1 - phi^2)) -> chi-square interval (N = 20000).
  SimulatorConfig c = moving(2000.0, 10.0, 10.0);
  c.gnss.rate_hz = 10.0;
  c.gnss.mode = GnssMode::kPpp;
  c.gnss.sigma_horizontal_m = 0.0;
  c.gnss.sigma_vertical_m = 0.0;
  c.gnss.ppp_correlation_time_s = 30.0;
  SimulatedVoyage v = simulate_voyage(c);
  const double phi = std::exp(-0.1 / 30.0);
  const Eigen::Vector3d sig(c.gnss.ppp_correlated_sigma_horizontal_m, c.gnss.ppp_correlated_sigma_horizontal_m,
                            c.gnss.ppp_correlated_sigma_vertical_m);
  std::vector<Eigen::Vector3d> e;
  for (std::size_t k = 0; k < v.gnss.size(); ++k) {
    const AntennaTruth a = antenna_truth(v.truth[k], c.gnss.lever_arm_b_m);
    e.push_back(wgs84::geodetic_to_ned({v.gnss[k].lat_rad, v.gnss[k].lon_rad, v.gnss[k].h_m}, a.pos));
  }
  for (int i = 0; i < 3; ++i) {
    std::vector<double> u;
    for (std::size_t k = 1; k < e.size(); ++k) u.push_back(e[k][i] - phi * e[k - 1][i]);
    EXPECT_NEAR(stats(u).var / (sig[i] * sig[i] * (1.0 - phi * phi)), 1.0, var_ratio_halfwidth(u.size(), 5.0)) << i;
  }
  EXPECT_EQ(v.gnss[0].quality, GnssQuality::kPpp);
  EXPECT_EQ(v.gnss[0].sigma_pos_ned_m, sig);
  // With white noise: first differences carry 2 sigma_w^2 + 2 sigma_gm^2 (1 - phi).
  c.gnss.sigma_horizontal_m = 0.1;
  c.gnss.sigma_vertical_m = 0.15;
  c.gnss.ppp_quality = GnssQuality::kDifferential;
  v = simulate_voyage(c);
  EXPECT_EQ(v.gnss[0].quality, GnssQuality::kDifferential);
  const Eigen::Vector3d sw(0.1, 0.1, 0.15);
  EXPECT_NEAR(v.gnss[0].sigma_pos_ned_m.z(), std::hypot(0.15, sig.z()), 1e-15);
  e.clear();
  for (std::size_t k = 0; k < v.gnss.size(); ++k) {
    const AntennaTruth a = antenna_truth(v.truth[k], c.gnss.lever_arm_b_m);
    e.push_back(wgs84::geodetic_to_ned({v.gnss[k].lat_rad, v.gnss[k].lon_rad, v.gnss[k].h_m}, a.pos));
  }
  for (int i = 0; i < 3; ++i) {
    std::vector<double> d;
    for (std::size_t k = 1; k < e.size(); ++k) d.push_back(e[k][i] - e[k - 1][i]);
    // d_k are MA(1)-correlated (lag-1 correlation -1/2 for the white part), so the variance of the sample
    // variance is ~ (1 + 2 * 0.25) * 2 / N: use sqrt(1.5) times the iid half width.
    const double expected = 2.0 * sw[i] * sw[i] + 2.0 * sig[i] * sig[i] * (1.0 - phi);
    EXPECT_NEAR(stats(d).var / expected, 1.0, std::sqrt(1.5) * var_ratio_halfwidth(d.size(), 5.0)) << i;
  }
}

// ---------------------------------------------------------------------------------------------------------
// Gyrocompass and speed log

double truth_heading(const TrajectoryPoint& p) { return rot::wrap_two_pi(rot::quat_to_euler(p.q_nb).yaw_rad); }

TEST(SimulatorHeading, LatencyIsTheConfiguredDelay) {
  // No noise; 10 Hz heading and truth; latency 0.3 s = 3 truth samples. The sample at t equals the truth at
  // t - 0.3 s (to rounding), and differs from the truth at t by up to the turn rate times 0.3 s.
  SimulatorConfig c = moving(600.0, 10.0, 10.0);
  c.heading.sigma_rad = 0.0;
  c.heading.latency_s = 0.3;
  c.heading.sentence = HeadingSource::kGyrocompassThs;
  const SimulatedVoyage v = simulate_voyage(c);
  ASSERT_EQ(v.heading.size(), v.truth.size());
  double max_delayed = 0.0;
  double max_now = 0.0;
  for (std::size_t k = 3; k < v.heading.size(); ++k) {
    const HeadingSample& h = v.heading[k];
    EXPECT_EQ(h.t_ns, v.truth[k].t_ns);
    EXPECT_EQ(h.source, HeadingSource::kGyrocompassThs);
    EXPECT_GE(h.heading_rad, 0.0);
    EXPECT_LT(h.heading_rad, 2.0 * M_PI);
    max_delayed = std::max(max_delayed, std::abs(rot::wrap_pi(h.heading_rad - truth_heading(v.truth[k - 3]))));
    max_now = std::max(max_now, std::abs(rot::wrap_pi(h.heading_rad - truth_heading(v.truth[k]))));
  }
  EXPECT_LT(max_delayed, 1e-12);
  // during the 1 deg/s turns (plus yaw waves) the 0.3 s lag is ~0.3 deg
  EXPECT_GT(max_now, 0.2 * kDeg);
}

TEST(SimulatorHeading, QuantizationAndNoise) {
  SimulatorConfig c = moving(600.0, 10.0, 10.0);
  c.heading.sigma_rad = 0.0;
  c.heading.quantization_rad = 0.1 * kDeg;
  SimulatedVoyage v = simulate_voyage(c);
  double max_err = 0.0;
  int off_grid = 0;
  for (std::size_t k = 0; k < v.heading.size(); ++k) {
    const double x = v.heading[k].heading_rad / c.heading.quantization_rad;
    off_grid += std::abs(x - std::round(x)) > 1e-9;
    EXPECT_LT(v.heading[k].heading_rad, 2.0 * M_PI);
    max_err = std::max(max_err, std::abs(rot::wrap_pi(v.heading[k].heading_rad - truth_heading(v.truth[k]))));
  }
  EXPECT_EQ(off_grid, 0);
  EXPECT_LE(max_err, 0.5 * c.heading.quantization_rad * (1.0 + 1e-9));
  EXPECT_GT(max_err, 0.4 * c.heading.quantization_rad);  // quantization is visible
  // White noise: sigma recovered from the wrapped differences (chi-square interval, N = 6001).
  c.heading.quantization_rad = 0.0;
  c.heading.sigma_rad = 0.2 * kDeg;
  v = simulate_voyage(c);
  std::vector<double> d;
  for (std::size_t k = 0; k < v.heading.size(); ++k) {
    d.push_back(rot::wrap_pi(v.heading[k].heading_rad - truth_heading(v.truth[k])));
  }
  const Stats s = stats(d);
  EXPECT_NEAR(s.mean, 0.0, 5.0 * c.heading.sigma_rad / std::sqrt(static_cast<double>(d.size())));
  EXPECT_NEAR(s.var / std::pow(c.heading.sigma_rad, 2), 1.0, var_ratio_halfwidth(d.size(), 5.0));
}

TEST(SimulatorHeading, WrapsAcrossNorth) {
  // Heading north with yaw waves: samples straddle 0 / 2 pi and are always in [0, 2 pi).
  SimulatorConfig c = calm_stationary(300.0, 10.0);
  c.sea = SeaState{};
  c.voyage.start_heading_rad = 0.0;
  c.heading.sigma_rad = 0.0;
  const SimulatedVoyage v = simulate_voyage(c);
  int low = 0;
  int high = 0;
  for (const HeadingSample& h : v.heading) {
    ASSERT_GE(h.heading_rad, 0.0);
    ASSERT_LT(h.heading_rad, 2.0 * M_PI);
    low += h.heading_rad < 0.1;
    high += h.heading_rad > 2.0 * M_PI - 0.1;
  }
  EXPECT_GT(low, 0);
  EXPECT_GT(high, 0);
}

TEST(SimulatorSpeedLog, BodyAxisSpeedsGroundAndWaterReferenced) {
  SimulatorConfig c = moving(600.0, 10.0, 10.0);
  c.speed_log.enabled = true;
  c.speed_log.rate_hz = 10.0;
  c.speed_log.sigma_mps = 0.0;
  c.speed_log.ground_referenced = true;
  SimulatedVoyage v = simulate_voyage(c);
  ASSERT_EQ(v.speed_log.size(), v.truth.size());
  double max_err = 0.0;
  for (std::size_t k = 0; k < v.speed_log.size(); ++k) {
    const Eigen::Vector3d v_b = v.truth[k].q_nb.toRotationMatrix().transpose() * v.truth[k].v_n;
    max_err = std::max({max_err, std::abs(v.speed_log[k].v_longitudinal_mps - v_b.x()),
                        std::abs(v.speed_log[k].v_transverse_mps - v_b.y())});
    EXPECT_TRUE(v.speed_log[k].ground_referenced);
  }
  EXPECT_LT(max_err, 1e-12);
  EXPECT_NEAR(v.speed_log.back().v_longitudinal_mps, 4.5, 0.1);  // cruising at 4.5 m/s at the end

  // Through the water with a 0.5 m/s current setting east, and noise.
  c.speed_log.ground_referenced = false;
  c.speed_log.current_ne_mps = Eigen::Vector2d(0.0, 0.5);
  c.speed_log.sigma_mps = 0.05;
  v = simulate_voyage(c);
  std::vector<double> el;
  std::vector<double> et;
  for (std::size_t k = 0; k < v.speed_log.size(); ++k) {
    Eigen::Vector3d v_w = v.truth[k].v_n;
    v_w.y() -= 0.5;
    const Eigen::Vector3d v_b = v.truth[k].q_nb.toRotationMatrix().transpose() * v_w;
    el.push_back(v.speed_log[k].v_longitudinal_mps - v_b.x());
    et.push_back(v.speed_log[k].v_transverse_mps - v_b.y());
    EXPECT_FALSE(v.speed_log[k].ground_referenced);
  }
  const double n = static_cast<double>(el.size());
  for (const auto* e : {&el, &et}) {
    const Stats s = stats(*e);
    EXPECT_NEAR(s.mean, 0.0, 5.0 * 0.05 / std::sqrt(n));
    EXPECT_NEAR(s.var / (0.05 * 0.05), 1.0, var_ratio_halfwidth(e->size(), 5.0));
  }
}

// ---------------------------------------------------------------------------------------------------------
// Determinism and outages

SimulatorConfig everything_on(std::uint64_t seed) {
  SimulatorConfig c = moving(120.0, 50.0, 10.0);
  c.seed = seed;
  ImuErrorModel& e = c.imu.errors;
  e.gyro_bias_radps.setConstant(1e-3);
  e.gyro_arw_radps_rthz.setConstant(1e-4);
  e.accel_vrw_mps2_rthz.setConstant(1e-3);
  e.gyro_bias_rw_radps_rts.setConstant(1e-6);
  e.accel_bias_rw_mps2_rts.setConstant(1e-5);
  e.gyro_bias_instability_radps.setConstant(1e-5);
  e.accel_bias_instability_mps2.setConstant(1e-4);
  e.gyro_quantization_rad = 1e-7;
  c.gnss.mode = GnssMode::kPpp;
  c.gnss.rate_hz = 5.0;
  c.heading.quantization_rad = 0.01 * kDeg;
  c.heading.latency_s = 0.2;
  c.speed_log.enabled = true;
  return c;
}

TEST(Simulator, SameSeedIsByteIdenticalAndDifferentSeedDiffers) {
  const SimulatedVoyage a = simulate_voyage(everything_on(99));
  const SimulatedVoyage b = simulate_voyage(everything_on(99));
  const SimulatedVoyage d = simulate_voyage(everything_on(100));
  EXPECT_EQ(hash_voyage(a), hash_voyage(b));
  EXPECT_NE(hash_voyage(a), hash_voyage(d));
  // Every stream changes with the seed.
  EXPECT_NE(hash_imu(a.imu), hash_imu(d.imu));
  EXPECT_NE(a.gnss[3].lat_rad, d.gnss[3].lat_rad);
  EXPECT_NE(a.heading[3].heading_rad, d.heading[3].heading_rad);
  EXPECT_NE(a.speed_log[3].v_longitudinal_mps, d.speed_log[3].v_longitudinal_mps);
  EXPECT_NE(a.injected.wave_periods_s, d.injected.wave_periods_s);
  // The truth is seed-dependent only through the sea state.
  SimulatorConfig calm_a = everything_on(99);
  SimulatorConfig calm_d = everything_on(100);
  calm_a.sea.components = calm_d.sea.components = 0;
  const SimulatedVoyage ca = simulate_voyage(calm_a);
  const SimulatedVoyage cd = simulate_voyage(calm_d);
  ASSERT_EQ(ca.truth.size(), cd.truth.size());
  for (std::size_t k = 0; k < ca.truth.size(); ++k) ASSERT_EQ(ca.truth[k].v_n, cd.truth[k].v_n);
}

TEST(Simulator, OutagesRemoveExactlyTheSamplesInTheWindow) {
  const SimulatorConfig base = everything_on(5);
  SimulatorConfig c = base;
  c.gnss.outages = {{10.0, 20.0}, {30.5, 31.0}};
  c.heading.outages = {{0.0, 5.0}};
  c.speed_log.outages = {{50.0, 120.0}};
  const SimulatedVoyage full = simulate_voyage(base);
  const SimulatedVoyage cut = simulate_voyage(c);
  auto in = [](const std::vector<OutageWindow>& w, double t) {
    for (const OutageWindow& o : w) {
      if (t >= o.start_s && t < o.end_s) return true;
    }
    return false;
  };
  // Expected survivors: the full run's samples outside the windows, bit for bit (the noise streams are drawn
  // inside outages too, so the other samples do not move).
  std::size_t j = 0;
  std::size_t removed = 0;
  for (const GnssFix& f : full.gnss) {
    if (in(c.gnss.outages, seconds_since_start(full, f.t_ns))) {
      ++removed;
      continue;
    }
    ASSERT_LT(j, cut.gnss.size());
    EXPECT_EQ(cut.gnss[j].t_ns, f.t_ns);
    EXPECT_EQ(cut.gnss[j].lat_rad, f.lat_rad);
    EXPECT_EQ(cut.gnss[j].h_m, f.h_m);
    EXPECT_EQ(cut.gnss[j].v_n_mps, f.v_n_mps);
    ++j;
  }
  EXPECT_EQ(j, cut.gnss.size());
  EXPECT_EQ(removed, 50U + 2U);  // 5 Hz: [10, 20) holds 50 instants, [30.5, 31) holds 30.6 and 30.8
  j = 0;
  removed = 0;
  for (const HeadingSample& h : full.heading) {
    if (in(c.heading.outages, seconds_since_start(full, h.t_ns))) {
      ++removed;
      continue;
    }
    ASSERT_LT(j, cut.heading.size());
    EXPECT_EQ(cut.heading[j].t_ns, h.t_ns);
    EXPECT_EQ(cut.heading[j].heading_rad, h.heading_rad);
    ++j;
  }
  EXPECT_EQ(j, cut.heading.size());
  EXPECT_EQ(removed, 50U);  // 10 Hz over [0, 5)
  j = 0;
  removed = 0;
  for (const SpeedLogSample& s : full.speed_log) {
    if (in(c.speed_log.outages, seconds_since_start(full, s.t_ns))) {
      ++removed;
      continue;
    }
    ASSERT_LT(j, cut.speed_log.size());
    EXPECT_EQ(cut.speed_log[j].v_longitudinal_mps, s.v_longitudinal_mps);
    ++j;
  }
  EXPECT_EQ(j, cut.speed_log.size());
  EXPECT_EQ(removed, 70U);  // 1 Hz over [50, 120): 50..119; the sample at 120 s survives
  EXPECT_EQ(hash_imu(cut.imu), hash_imu(full.imu));
}

// ---------------------------------------------------------------------------------------------------------
// Validation: one assertion per error path.

struct InvalidCase {
  const char* field;  ///< expected in the message
  std::function<void(SimulatorConfig&)> mutate;
};

TEST(SimulatorValidate, DefaultAndDemoConfigsAreValid) {
  EXPECT_EQ(validate(SimulatorConfig{}), "");
  SimulatorConfig c;
  c.voyage = default_voyage_profile(c.duration_s);
  EXPECT_EQ(validate(c), "");
  c.speed_log.enabled = true;
  c.gnss.mode = GnssMode::kPpp;
  c.imu.kind = ImuKind::kIncrement;
  EXPECT_EQ(validate(c), "");
}

TEST(SimulatorValidate, EveryInvalidFieldIsNamed) {
  const double nan = std::nan("");
  const std::vector<InvalidCase> cases = {
      {"duration_s", [](SimulatorConfig& c) { c.duration_s = 0.0; }},
      {"duration_s", [&](SimulatorConfig& c) { c.duration_s = nan; }},
      {"duration_s = 0.005 must cover at least one IMU interval", [](SimulatorConfig& c) { c.duration_s = 0.005; }},
      {"duration_s = 1000000 gives more than 5e7", [](SimulatorConfig& c) { c.duration_s = 1e6; }},
      {"imu.rate_hz", [](SimulatorConfig& c) { c.imu.rate_hz = 0.0; }},
      {"imu.rate_hz", [](SimulatorConfig& c) { c.imu.rate_hz = 2000.0; }},
      {"truth_rate_hz = 0 must be > 0", [](SimulatorConfig& c) { c.truth_rate_hz = 0.0; }},
      {"truth_rate_hz = 30 must divide imu.rate_hz", [](SimulatorConfig& c) { c.truth_rate_hz = 30.0; }},
      {"truth_rate_hz = 200 must divide imu.rate_hz", [](SimulatorConfig& c) { c.truth_rate_hz = 200.0; }},
      {"voyage.start.lat_rad", [](SimulatorConfig& c) { c.voyage.start.lat_rad = 1.56; }},
      {"voyage.start.lon_rad", [](SimulatorConfig& c) { c.voyage.start.lon_rad = INFINITY; }},
      {"voyage.start.h_m", [](SimulatorConfig& c) { c.voyage.start.h_m = 2e4; }},
      {"voyage.start_heading_rad", [&](SimulatorConfig& c) { c.voyage.start_heading_rad = nan; }},
      {"voyage.start_speed_mps", [](SimulatorConfig& c) { c.voyage.start_speed_mps = -1.0; }},
      {"voyage.max_accel_mps2", [](SimulatorConfig& c) { c.voyage.max_accel_mps2 = 0.0; }},
      {"voyage.max_turn_rate_radps", [](SimulatorConfig& c) { c.voyage.max_turn_rate_radps = -0.1; }},
      {"voyage.accel_ramp_s", [](SimulatorConfig& c) { c.voyage.accel_ramp_s = 0.0; }},
      {"voyage.turn_ramp_s", [](SimulatorConfig& c) { c.voyage.turn_ramp_s = 0.0; }},
      {"voyage.legs[1].duration_s = 0 must be > 0", [](SimulatorConfig& c) { c.voyage.legs[1].duration_s = 0.0; }},
      {"voyage.legs[2].speed_mps", [](SimulatorConfig& c) { c.voyage.legs[2].speed_mps = -2.0; }},
      {"voyage.legs[3].heading_change_rad", [&](SimulatorConfig& c) { c.voyage.legs[3].heading_change_rad = nan; }},
      {"voyage.legs[0].duration_s = 60 is too short (the speed change",
       [](SimulatorConfig& c) { c.voyage.legs[0].duration_s = 60.0; }},
      {"voyage.legs[4].duration_s = 100 is too short (the turn",
       [](SimulatorConfig& c) { c.voyage.legs[4].duration_s = 100.0; }},
      {"sea.components", [](SimulatorConfig& c) { c.sea.components = -1; }},
      {"sea.period_min_s", [](SimulatorConfig& c) { c.sea.period_min_s = 0.0; }},
      {"sea.period_max_s", [](SimulatorConfig& c) { c.sea.period_max_s = 4.0; }},
      {"sea.roll_amplitude_rad", [](SimulatorConfig& c) { c.sea.roll_amplitude_rad = -0.1; }},
      {"sea.pitch_amplitude_rad", [](SimulatorConfig& c) { c.sea.pitch_amplitude_rad = 1.0; }},
      {"sea.yaw_amplitude_rad", [](SimulatorConfig& c) { c.sea.yaw_amplitude_rad = 1.0; }},
      {"sea.heave_amplitude_m", [](SimulatorConfig& c) { c.sea.heave_amplitude_m = 50.0; }},
      {"hull.turn_heel_factor", [](SimulatorConfig& c) { c.hull.turn_heel_factor = -1.0; }},
      {"hull.turn_heel_factor", [&](SimulatorConfig& c) { c.hull.turn_heel_factor = nan; }},
      {"hull.speed_trim_rad_per_mps2", [](SimulatorConfig& c) { c.hull.speed_trim_rad_per_mps2 = 0.02; }},
      {"imu.kind", [](SimulatorConfig& c) { c.imu.kind = static_cast<ImuKind>(7); }},
      {"imu.increment_substeps", [](SimulatorConfig& c) { c.imu.increment_substeps = 0; }},
      {"imu.errors.gyro_bias_radps[1]", [](SimulatorConfig& c) { c.imu.errors.gyro_bias_radps.y() = INFINITY; }},
      {"imu.errors.accel_bias_mps2[2]", [&](SimulatorConfig& c) { c.imu.errors.accel_bias_mps2.z() = nan; }},
      {"imu.errors.gyro_arw_radps_rthz[0]", [](SimulatorConfig& c) { c.imu.errors.gyro_arw_radps_rthz.x() = -1.0; }},
      {"imu.errors.accel_vrw_mps2_rthz[1]", [](SimulatorConfig& c) { c.imu.errors.accel_vrw_mps2_rthz.y() = -1.0; }},
      {"imu.errors.gyro_bias_rw_radps_rts[2]",
       [](SimulatorConfig& c) { c.imu.errors.gyro_bias_rw_radps_rts.z() = -1.0; }},
      {"imu.errors.accel_bias_rw_mps2_rts[0]",
       [](SimulatorConfig& c) { c.imu.errors.accel_bias_rw_mps2_rts.x() = -1.0; }},
      {"imu.errors.gyro_bias_instability_radps[1]",
       [](SimulatorConfig& c) { c.imu.errors.gyro_bias_instability_radps.y() = -1.0; }},
      {"imu.errors.accel_bias_instability_mps2[2]",
       [](SimulatorConfig& c) { c.imu.errors.accel_bias_instability_mps2.z() = -1.0; }},
      {"imu.errors.bias_correlation_time_s", [](SimulatorConfig& c) { c.imu.errors.bias_correlation_time_s = 0.0; }},
      {"imu.errors.gyro_quantization_rad", [](SimulatorConfig& c) { c.imu.errors.gyro_quantization_rad = -1e-6; }},
      {"imu.errors.accel_quantization_mps", [](SimulatorConfig& c) { c.imu.errors.accel_quantization_mps = -1e-6; }},
      {"gnss.rate_hz", [](SimulatorConfig& c) { c.gnss.rate_hz = 0.05; }},
      {"gnss.rate_hz", [](SimulatorConfig& c) { c.gnss.rate_hz = 25.0; }},
      {"gnss.mode", [](SimulatorConfig& c) { c.gnss.mode = static_cast<GnssMode>(5); }},
      {"gnss.sigma_horizontal_m", [](SimulatorConfig& c) { c.gnss.sigma_horizontal_m = -0.1; }},
      {"gnss.sigma_vertical_m", [](SimulatorConfig& c) { c.gnss.sigma_vertical_m = -0.1; }},
      {"gnss.sigma_velocity_mps", [](SimulatorConfig& c) { c.gnss.sigma_velocity_mps = -0.1; }},
      {"gnss.lever_arm_b_m[2]", [&](SimulatorConfig& c) { c.gnss.lever_arm_b_m.z() = nan; }},
      {"gnss.geoid_separation_m", [](SimulatorConfig& c) { c.gnss.geoid_separation_m = INFINITY; }},
      {"gnss.outages[0].start_s", [](SimulatorConfig& c) { c.gnss.outages = {{-1.0, 10.0}}; }},
      {"gnss.outages[0].end_s = 10 must be > start_s", [](SimulatorConfig& c) { c.gnss.outages = {{20.0, 10.0}}; }},
      {"gnss.outages[0].end_s = 5000 must be <= duration_s",
       [](SimulatorConfig& c) { c.gnss.outages = {{20.0, 5000.0}}; }},
      {"gnss.outages[1].start_s = 50 must be >= the end of the previous window",
       [](SimulatorConfig& c) { c.gnss.outages = {{20.0, 100.0}, {50.0, 200.0}}; }},
      {"gnss.ppp_correlated_sigma_horizontal_m",
       [](SimulatorConfig& c) { c.gnss.ppp_correlated_sigma_horizontal_m = -1.0; }},
      {"gnss.ppp_correlated_sigma_vertical_m",
       [](SimulatorConfig& c) { c.gnss.ppp_correlated_sigma_vertical_m = -1.0; }},
      {"gnss.ppp_correlation_time_s", [](SimulatorConfig& c) { c.gnss.ppp_correlation_time_s = 0.0; }},
      {"gnss.ppp_quality", [](SimulatorConfig& c) { c.gnss.ppp_quality = static_cast<GnssQuality>(42); }},
      {"gnss.nominal_satellites", [](SimulatorConfig& c) { c.gnss.nominal_satellites = 2; }},
      {"heading.rate_hz", [](SimulatorConfig& c) { c.heading.rate_hz = 0.0; }},
      {"heading.sigma_rad", [](SimulatorConfig& c) { c.heading.sigma_rad = -1.0; }},
      {"heading.quantization_rad", [](SimulatorConfig& c) { c.heading.quantization_rad = -1.0; }},
      {"heading.latency_s", [](SimulatorConfig& c) { c.heading.latency_s = -0.1; }},
      {"heading.latency_s", [](SimulatorConfig& c) { c.heading.latency_s = 20.0; }},
      {"heading.sentence", [](SimulatorConfig& c) { c.heading.sentence = static_cast<HeadingSource>(9); }},
      {"heading.outages[0].end_s", [](SimulatorConfig& c) { c.heading.outages = {{5.0, 5.0}}; }},
      {"speed_log.rate_hz", [](SimulatorConfig& c) { c.speed_log.enabled = true; c.speed_log.rate_hz = 100.0; }},
      {"speed_log.sigma_mps", [](SimulatorConfig& c) { c.speed_log.enabled = true; c.speed_log.sigma_mps = -1.0; }},
      {"speed_log.current_ne_mps[1]",
       [&](SimulatorConfig& c) { c.speed_log.enabled = true; c.speed_log.current_ne_mps.y() = nan; }},
      {"speed_log.outages[0].start_s",
       [&](SimulatorConfig& c) { c.speed_log.enabled = true; c.speed_log.outages = {{nan, 3.0}}; }},
  };
  for (const InvalidCase& ic : cases) {
    SimulatorConfig c;
    c.voyage = default_voyage_profile(c.duration_s);
    ic.mutate(c);
    const std::string msg = validate(c);
    EXPECT_NE(msg.find(ic.field), std::string::npos) << "expected '" << ic.field << "' in: " << msg;
  }
  // Disabled speed log: its fields are not checked.
  SimulatorConfig off;
  off.speed_log.rate_hz = 0.0;
  EXPECT_EQ(validate(off), "");
  // simulate_voyage throws with the same message; several problems are all reported.
  SimulatorConfig bad;
  bad.imu.rate_hz = 0.0;
  bad.gnss.sigma_vertical_m = -1.0;
  const std::string msg = validate(bad);
  EXPECT_NE(msg.find("imu.rate_hz"), std::string::npos);
  EXPECT_NE(msg.find("gnss.sigma_vertical_m"), std::string::npos);
  try {
    simulate_voyage(bad);
    ADD_FAILURE() << "simulate_voyage accepted an invalid config";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "simulator config: " + msg);
  }
}

}  // namespace
}  // namespace shipnav

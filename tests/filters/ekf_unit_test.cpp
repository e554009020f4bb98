// Unit tests of the error-state EKF with synthetic inputs (no simulator): covariance propagation, updates and
// gating, fusion at the measurement's own timestamp, input sanity, gaps, freeze / seeding, heading latency and
// staleness, the definiteness guard, alignment, determinism across threads.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <thread>
#include <vector>

#include "filters/alignment.hpp"
#include "filters/error_state_ekf.hpp"
#include "filters/navigator.hpp"
#include "filters/measurements/gnss_position.hpp"
#include "filters/measurements/heading.hpp"
#include "filters/process_model.hpp"
#include "filters/replay.hpp"
#include "nav/earth.hpp"
#include "nav/rotation.hpp"
#include "nav/trajectory_generator.hpp"

namespace shipnav::filters {
namespace {

using Eigen::Vector3d;
constexpr double kD = M_PI / 180.0;
constexpr TimeNs kT0 = 1'000'000'000'000LL;  // arbitrary epoch [ns]

/// A ship at rest (or turning in place at yaw_rate) at a fixed position: exact ideal IMU samples.
struct SyntheticShip {
  Geodetic pos{35.6 * kD, 139.9 * kD, 0.0};
  rot::Euler e0{2.0 * kD, -1.0 * kD, 30.0 * kD};
  double yaw_rate_radps = 0.0;
  double rate_hz = 100.0;
  Vector3d lever_b{0.0, 0.0, -10.0};

  Eigen::Quaterniond q_at(double t) const {
    rot::Euler e = e0;
    e.yaw_rad += yaw_rate_radps * t;
    return rot::euler_to_quat(e);
  }
  TrajectoryPoint point(double t) const {
    TrajectoryPoint p;
    p.t_ns = kT0 + from_seconds(t);
    p.pos = pos;
    p.q_nb = q_at(t);
    rot::Euler e = e0;
    e.yaw_rad += yaw_rate_radps * t;
    p.omega_nb_b = rot::euler_rates_to_body_rate(e, Vector3d(0.0, 0.0, yaw_rate_radps));
    return p;
  }
  ImuSample imu(double t) const {
    const IdealImu id = ideal_imu(point(t));
    ImuSample s;
    s.t_ns = kT0 + from_seconds(t);
    s.kind = ImuKind::kRate;
    s.gyro = id.omega_ib_b;
    s.accel = id.f_b;
    return s;
  }
  std::vector<ImuSample> imu_stream(double t_end) const {
    std::vector<ImuSample> v;
    const int n = static_cast<int>(std::lround(t_end * rate_hz));
    for (int k = 0; k <= n; ++k) v.push_back(imu(k / rate_hz));
    return v;
  }
  GnssFix fix(double t, const Vector3d& offset_ned_m = Vector3d::Zero()) const {
    const Eigen::Vector3d l_n = q_at(t) * lever_b;
    const Geodetic ant = wgs84::ned_to_geodetic(l_n + offset_ned_m, pos);
    GnssFix f;
    f.t_ns = kT0 + from_seconds(t);
    f.lat_rad = ant.lat_rad;
    f.lon_rad = ant.lon_rad;
    f.h_m = ant.h_m;
    f.sigma_pos_ned_m = Vector3d(0.02, 0.02, 0.05);
    f.quality = GnssQuality::kRtkFixed;
    f.num_satellites = 12;
    return f;
  }
  HeadingSample heading(double t, double lag_s = 0.0) const {
    HeadingSample h;
    h.t_ns = kT0 + from_seconds(t);
    h.heading_rad = rot::wrap_two_pi(rot::quat_to_euler(q_at(t - lag_s)).yaw_rad);
    return h;
  }
  NavState truth(double t) const {
    NavState x;
    x.kin.t_ns = kT0 + from_seconds(t);
    x.kin.pos = pos;
    x.kin.q_nb = q_at(t);
    return x;
  }
};

EkfConfig base_config(const SyntheticShip& ship) {
  EkfConfig c;
  c.gnss.lever_arm_b_m = ship.lever_b;
  return c;
}

// ---------------------------------------------------------------------------------------------------------
// Covariance propagation
// ---------------------------------------------------------------------------------------------------------

template <int N>
void check_structured_equals_dense() {
  LinearizationPoint lp;
  lp.pos = Geodetic{0.62, 2.44, 10.0};
  lp.v_n = Vector3d(5.0, 3.0, 0.1);
  lp.C_nb = rot::euler_to_quat(rot::Euler{0.1, 0.05, 1.0}).toRotationMatrix();
  lp.f_n = Vector3d(0.1, 0.2, -9.8);
  lp.C_diag_omega = lp.C_nb * Vector3d(0.01, 0.02, 0.03).asDiagonal();
  lp.C_diag_f = lp.C_nb * Vector3d(0.1, 0.2, -9.8).asDiagonal();
  lp.gravity_gradient = gravity_gradient_ned(lp.pos);
  ImuNoiseConfig noise;
  noise.gyro_bias_model = BiasModel::kGaussMarkov;  // non-zero bias diagonal in F
  noise.scale_model = BiasModel::kRandomWalk;
  Eigen::Matrix<double, N, N> F, Qc, Phi, Qd;
  build_system_matrix<N>(lp, noise, F);
  build_noise_density<N>(lp.C_nb, Vector3d(1e-3, 0, 0), Vector3d::Zero(), noise, Qc);
  const Eigen::Matrix<double, N, N> A = Eigen::Matrix<double, N, N>::Random();
  const Eigen::Matrix<double, N, N> P0 = A * A.transpose() * 1e-3 + Eigen::Matrix<double, N, N>::Identity() * 1e-6;
  Eigen::Matrix<double, N, N> P = P0;
  propagate_covariance_structured<N>(F, Qc, 0.05, P);
  discretize<N>(F, Qc, 0.05, Phi, Qd);
  const Eigen::Matrix<double, N, N> Pd = Phi * P0 * Phi.transpose() + Qd;
  // Same arithmetic in a different order: equal to rounding (1e-13 relative).
  EXPECT_LT((P - Pd).norm() / Pd.norm(), 1e-13) << N;
  EXPECT_EQ((P - P.transpose()).cwiseAbs().maxCoeff(), 0.0);
}

TEST(Propagation, StructuredEqualsDensePhiPPhiTPlusQd) {
  check_structured_equals_dense<kNumBaseStates>();
  check_structured_equals_dense<kNumScaleStates>();
}

TEST(Propagation, AccumulatedIntervalMatchesPerSamplePropagation) {
  // 60 s free inertial on a turning ship: P propagated every 50 ms (F integrated over 5 IMU steps) against P
  // at every 10 ms IMU step. The interval average of F is exact to first order; the remaining difference is
  // the second-order term of the time-varying F (|dF/dt| T^2), well below 1 % of any variance here.
  SyntheticShip ship;
  ship.yaw_rate_radps = 1.0 * kD;
  EkfConfig c1 = base_config(ship);
  c1.gnss.enabled = false;
  c1.heading.enabled = false;
  EkfConfig c0 = c1;
  c1.covariance_interval_s = 0.05;
  c0.covariance_interval_s = 0.0;
  ErrorStateEkf<kNumBaseStates> a(c1), b(c0);
  a.initialize(ship.truth(0.0));
  b.initialize(ship.truth(0.0));
  for (const ImuSample& s : ship.imu_stream(60.0)) {
    a.push(s);
    b.push(s);
  }
  a.propagate_covariance();
  b.propagate_covariance();
  const auto da = a.covariance().diagonal();
  const auto db = b.covariance().diagonal();
  for (int i = 0; i < kNumBaseStates; ++i) EXPECT_NEAR(da[i] / db[i], 1.0, 1e-2) << i;
  EXPECT_GT(b.health().counters.covariance_propagations, 5 * a.health().counters.covariance_propagations - 10);
}

TEST(Propagation, FreeInertialUncertaintyGrowsAndStaysPositiveDefinite) {
  SyntheticShip ship;
  EkfConfig c = base_config(ship);
  ErrorStateEkf<kNumBaseStates> ekf(c);
  ekf.initialize(ship.truth(0.0));
  const double s0 = ekf.solution().sigma_pos_ned_m.x();
  for (const ImuSample& s : ship.imu_stream(30.0)) ekf.push(s);
  const NavSolution sol = ekf.solution();
  // Horizontal: initial velocity sigma 0.1 m/s over 30 s alone gives >= 3 m.
  EXPECT_GT(sol.sigma_pos_ned_m.x(), s0 + 2.0);
  EXPECT_EQ(sol.mode, FilterMode::kFreeInertial);
  EXPECT_TRUE(sol.alerts & alert::kGnssMissing);     // > 5 s without a fix
  EXPECT_TRUE(sol.alerts & alert::kHeadingMissing);  // > 3 s without a heading
  const Eigen::LLT<Eigen::Matrix<double, 15, 15>> llt(ekf.covariance());
  EXPECT_EQ(llt.info(), Eigen::Success);
  // The exact IMU of a ship at rest keeps the nominal at rest (mechanization closure): < 1 mm.
  EXPECT_LT(wgs84::horizontal_distance_m(sol.state.kin.pos, ship.pos), 1e-3);
}

// ---------------------------------------------------------------------------------------------------------
// Updates and gating
// ---------------------------------------------------------------------------------------------------------

TEST(Update, GnssFixShrinksSigmaAndIsCounted) {
  SyntheticShip ship;
  ErrorStateEkf<kNumBaseStates> ekf(base_config(ship));
  ekf.initialize(ship.truth(0.0));
  const std::vector<ImuSample> imu = ship.imu_stream(2.0);
  for (const ImuSample& s : imu) ekf.push(s);
  const double before = ekf.solution().sigma_pos_ned_m.x();
  ekf.push(ship.fix(2.0));
  const NavSolution sol = ekf.solution();
  EXPECT_LT(sol.sigma_pos_ned_m.x(), 0.5 * before);
  EXPECT_EQ(sol.health.gnss_position.fused, 1u);
  EXPECT_EQ(sol.mode, FilterMode::kGnssAided);
  EXPECT_LT(sol.health.gnss_position.last_test_ratio, 1.0);
}

TEST(Update, OutlierIsRejectedCountedAndDoesNotMoveTheState) {
  SyntheticShip ship;
  ErrorStateEkf<kNumBaseStates> ekf(base_config(ship));
  ekf.initialize(ship.truth(0.0));
  double t = 0.0;
  for (const ImuSample& s : ship.imu_stream(20.0)) {
    ekf.push(s);
    t = to_seconds(s.t_ns - kT0);
    if (std::fabs(t - std::round(t)) < 1e-9) ekf.push(ship.fix(t));  // 1 Hz fixes converge P
  }
  const Geodetic before = ekf.nominal().kin.pos;
  ekf.push(ImuSample(ship.imu(20.01)));
  const GnssFix bad = ship.fix(20.01, Vector3d(5.0, 0.0, 0.0));  // 5 m north with a 2 cm sigma
  ekf.push(bad);
  const NavSolution sol = ekf.solution();
  EXPECT_EQ(sol.health.gnss_position.rejected_gate, 1u);
  EXPECT_GT(sol.health.gnss_position.last_test_ratio, 1.0);
  EXPECT_TRUE(sol.alerts & alert::kGnssRejected);
  EXPECT_NEAR(sol.health.gnss_position.last_innovation.x(), 5.0, 0.05);
  EXPECT_LT(wgs84::horizontal_distance_m(ekf.nominal().kin.pos, before), 1e-3);
}

TEST(Update, MeasurementInsideAnImuIntervalIsFusedAtItsOwnTime) {
  // A fix at t = 1.003 s between the 100 Hz samples 1.00 and 1.01 must give the same result as a stream that
  // contains an IMU sample exactly at 1.003 s (the filter splits the interval with the interpolated rate).
  SyntheticShip ship;
  ship.yaw_rate_radps = 3.0 * kD;  // rates vary in time (linearly interpolable to first order)
  const EkfConfig c = base_config(ship);
  ErrorStateEkf<kNumBaseStates> a(c), b(c);
  a.initialize(ship.truth(0.0));
  b.initialize(ship.truth(0.0));
  const std::vector<ImuSample> imu = ship.imu_stream(2.0);
  const GnssFix fix = ship.fix(1.003, Vector3d(0.01, -0.01, 0.0));
  for (const ImuSample& s : imu) {
    if (s.t_ns == kT0 + from_seconds(1.01)) {
      // b gets an explicit sample at 1.003 s, interpolated the same way the filter does
      const ImuSample& p = imu[100];
      ImuSample mid = s;
      mid.t_ns = fix.t_ns;
      mid.gyro = p.gyro + 0.3 * (s.gyro - p.gyro);
      mid.accel = p.accel + 0.3 * (s.accel - p.accel);
      b.push(mid);
      b.push(fix);
    }
    a.push(s);
    if (s.t_ns == kT0 + from_seconds(1.0)) a.push(fix);  // queued: the IMU has not reached 1.003 s yet
    b.push(s);
  }
  EXPECT_EQ(a.health().gnss_position.fused, 1u);
  EXPECT_EQ(a.health().gnss_position.last_fused_ns, fix.t_ns);
  const FullErrorVector d = difference(NominalState::from(a.nominal().nav_state()), NominalState::from(b.nominal().nav_state()));
  EXPECT_LT(d.head<9>().cwiseAbs().maxCoeff(), 1e-9) << d.head<9>().transpose();
  EXPECT_LT((a.covariance() - b.covariance()).cwiseAbs().maxCoeff(), 1e-12 * a.covariance().cwiseAbs().maxCoeff());
}

TEST(Update, LateAndOutOfOrderMeasurementsAreCountedNotSilentlyDropped) {
  SyntheticShip ship;
  EkfConfig c = base_config(ship);
  c.sanity.late_tolerance_s = 0.02;
  ErrorStateEkf<kNumBaseStates> ekf(c);
  ekf.initialize(ship.truth(0.0));
  for (const ImuSample& s : ship.imu_stream(2.0)) ekf.push(s);
  ekf.push(ship.fix(1.99));  // 10 ms late: fused now
  ekf.push(ship.fix(1.50));  // going back: rejected (time)
  ekf.push(ship.fix(1.99));  // repeated timestamp: rejected (time)
  const AidStatus& g = ekf.health().gnss_position;
  EXPECT_EQ(g.fused, 1u);
  EXPECT_EQ(g.rejected_time, 2u);
  ekf.push(ship.heading(1.0));  // first heading, 1 s late: beyond the tolerance
  EXPECT_EQ(ekf.health().heading.rejected_time, 1u);
  EXPECT_EQ(ekf.health().heading.fused, 0u);
}

TEST(Update, HeadingAcrossNorthIsWrappedAndFused) {
  SyntheticShip ship;
  ship.e0.yaw_rad = 0.05 * kD;
  ErrorStateEkf<kNumBaseStates> ekf(base_config(ship));
  NavState x0 = ship.truth(0.0);
  x0.kin.q_nb = rot::euler_to_quat(rot::Euler{ship.e0.roll_rad, ship.e0.pitch_rad, 0.15 * kD});
  ekf.initialize(x0);
  ekf.push(ship.imu(0.0));
  HeadingSample h = ship.heading(0.0);  // 0.05 deg, sent as 359.95 + 360 wrap check below
  h.heading_rad = 2.0 * M_PI + rot::wrap_pi(h.heading_rad) - 0.1 * kD;  // 359.95 deg
  ekf.push(h);
  const AidStatus& st = ekf.health().heading;
  EXPECT_EQ(st.fused, 1u);
  EXPECT_NEAR(st.last_innovation.x(), -0.2 * kD, 1e-9);
}

TEST(Update, NonGroundReferencedLogAndMagneticHeadingAreNotUsedButCounted) {
  SyntheticShip ship;
  ErrorStateEkf<kNumBaseStates> ekf(base_config(ship));
  ekf.initialize(ship.truth(0.0));
  ekf.push(ship.imu(0.0));
  SpeedLogSample w;
  w.t_ns = kT0;
  w.ground_referenced = false;
  ekf.push(w);
  HeadingSample m = ship.heading(0.0);
  m.source = HeadingSource::kMagnetic;
  ekf.push(m);
  SpeedLogSample g;
  g.t_ns = kT0 + 1;  // later than w
  g.ground_referenced = true;
  ekf.push(ship.imu(0.01));
  g.t_ns = kT0 + from_seconds(0.01);
  ekf.push(g);
  const HealthReport h = ekf.health();
  EXPECT_EQ(h.speed_log.rejected_other, 1u);
  EXPECT_EQ(h.speed_log.fused, 1u);
  EXPECT_EQ(h.heading.rejected_other, 1u);
}

// ---------------------------------------------------------------------------------------------------------
// Input sanity
// ---------------------------------------------------------------------------------------------------------

TEST(InputSanity, BadImuSamplesAreRejectedByCategoryAndTheFilterKeepsRunning) {
  SyntheticShip ship;
  ErrorStateEkf<kNumBaseStates> ekf(base_config(ship));
  ekf.initialize(ship.truth(0.0));
  const std::vector<ImuSample> imu = ship.imu_stream(3.0);
  std::size_t k = 0;
  for (const ImuSample& s : imu) {
    ekf.push(s);
    if (++k % 50 == 0) {
      ImuSample bad = s;
      bad.t_ns += 1000;  // later than s, earlier than the next
      switch ((k / 50) % 6) {
        case 0: bad.gyro.x() = std::numeric_limits<double>::quiet_NaN(); break;
        case 1: bad.accel.z() = std::numeric_limits<double>::infinity(); break;
        case 2: bad.gyro.z() = 12.0; break;     // > 10 rad/s
        case 3: bad.accel.x() = 250.0; break;   // > 200 m/s^2
        case 4: bad.t_ns = s.t_ns - 5'000'000; break;  // going back
        case 5: bad.t_ns = s.t_ns; break;       // repeated
      }
      ekf.push(bad);
    }
  }
  const ImuStatus& st = ekf.health().imu;
  EXPECT_EQ(st.rejected_nonfinite, 2u);
  EXPECT_EQ(st.rejected_range, 2u);
  EXPECT_EQ(st.rejected_time, 2u);
  EXPECT_EQ(st.accepted, imu.size());
  EXPECT_EQ(ekf.time_ns(), imu.back().t_ns);
  const NavSolution sol = ekf.solution();
  EXPECT_TRUE(sol.state.kin.v_n.allFinite());
  EXPECT_TRUE(sol.valid);
  EXPECT_TRUE(sol.alerts & alert::kImuRejected);
  EXPECT_LT(wgs84::horizontal_distance_m(sol.state.kin.pos, ship.pos), 1e-3);  // nothing leaked in
}

TEST(InputSanity, BadFixesAreRejectedAsInvalid) {
  SyntheticShip ship;
  ErrorStateEkf<kNumBaseStates> ekf(base_config(ship));
  ekf.initialize(ship.truth(0.0));
  for (const ImuSample& s : ship.imu_stream(1.0)) ekf.push(s);
  GnssFix f = ship.fix(1.0);
  GnssFix a = f, b = f, c = f, d = f;
  a.lat_rad = std::numeric_limits<double>::quiet_NaN();
  b.lat_rad = 91.0 * kD;
  b.t_ns += 1;
  c.quality = GnssQuality::kInvalid;
  c.t_ns += 2;
  d.has_velocity = true;
  d.v_n_mps = Vector3d(80.0, 0.0, 0.0);  // 155 kn
  d.t_ns += 3;
  for (const GnssFix& x : {a, b, c, d}) ekf.push(x);
  ekf.flush();
  EXPECT_EQ(ekf.health().gnss_position.rejected_invalid, 4u);
  EXPECT_EQ(ekf.health().gnss_position.fused, 0u);
  EXPECT_TRUE(ekf.solution().alerts & alert::kMeasurementRejected);
}

TEST(InputSanity, ImuGapIsFlaggedAndALongGapIsAFailure) {
  SyntheticShip ship;
  ErrorStateEkf<kNumBaseStates> ekf(base_config(ship));
  ekf.initialize(ship.truth(0.0));
  for (double t : {0.0, 0.01, 0.02, 0.5, 0.51}) ekf.push(ship.imu(t));  // 0.48 s gap
  EXPECT_EQ(ekf.health().imu.gaps, 1u);
  EXPECT_TRUE(ekf.solution().alerts & alert::kImuGap);
  const double s_before = ekf.solution().sigma_pos_ned_m.x();
  ekf.push(ship.imu(20.51));  // 20 s gap: failure
  EXPECT_EQ(ekf.health().imu.failures, 1u);
  NavSolution sol = ekf.solution();
  EXPECT_FALSE(sol.valid);
  EXPECT_TRUE(sol.alerts & alert::kImuFailure);
  EXPECT_GT(sol.sigma_pos_ned_m.x(), s_before);  // P was propagated over the gap
  EXPECT_EQ(ekf.time_ns(), kT0 + from_seconds(20.51));
  for (int k = 1; k <= 200; ++k) ekf.push(ship.imu(20.51 + 0.01 * k));
  sol = ekf.solution();
  EXPECT_TRUE(sol.valid);  // integration restarted
  EXPECT_TRUE(sol.state.kin.v_n.allFinite());
}

// ---------------------------------------------------------------------------------------------------------
// Freeze, seeding, definiteness guard
// ---------------------------------------------------------------------------------------------------------

TEST(BiasFreeze, FrozenBiasesStayAtTheirValuesWithZeroCovariance) {
  SyntheticShip ship;
  EkfConfig c = base_config(ship);
  ErrorStateEkf<kNumBaseStates> ekf(c);
  ekf.initialize(ship.truth(0.0));
  const Vector3d bg(1e-4, -2e-4, 3e-5);
  const Vector3d ba(0.01, -0.02, 0.003);
  ekf.seed_biases(bg, ba, Eigen::Matrix<double, 6, 6>::Identity() * 1e-6);
  ekf.set_bias_freeze(true, true);
  for (const ImuSample& s : ship.imu_stream(10.0)) {
    ekf.push(s);
    const double t = to_seconds(s.t_ns - kT0);
    if (std::fabs(t * 5.0 - std::round(t * 5.0)) < 1e-9) ekf.push(ship.fix(t, Vector3d(0.03, -0.02, 0.01)));
    if (std::fabs(t * 10.0 - std::round(t * 10.0)) < 1e-9) ekf.push(ship.heading(t));
  }
  EXPECT_EQ(ekf.nominal().gyro_bias_b, bg);
  EXPECT_EQ(ekf.nominal().accel_bias_b, ba);
  EXPECT_EQ(ekf.covariance().middleRows<6>(blocks::kGyroBias.idx).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_GT(ekf.health().gnss_position.fused, 40u);
  // Unfrozen, the same data moves the biases.
  ErrorStateEkf<kNumBaseStates> free_ekf(c);
  free_ekf.initialize(ship.truth(0.0));
  free_ekf.seed_biases(bg, ba, Eigen::Matrix<double, 6, 6>::Identity() * 1e-6);
  for (const ImuSample& s : ship.imu_stream(10.0)) {
    free_ekf.push(s);
    const double t = to_seconds(s.t_ns - kT0);
    if (std::fabs(t * 5.0 - std::round(t * 5.0)) < 1e-9) free_ekf.push(ship.fix(t, Vector3d(0.03, -0.02, 0.01)));
  }
  EXPECT_NE(free_ekf.nominal().accel_bias_b, ba);
}

TEST(BiasSeed, SetsValuesAndCovarianceAndClearsCrossTerms) {
  SyntheticShip ship;
  ErrorStateEkf<kNumBaseStates> ekf(base_config(ship));
  ekf.initialize(ship.truth(0.0));
  for (const ImuSample& s : ship.imu_stream(5.0)) ekf.push(s);  // builds cross-covariances
  Eigen::Matrix<double, 6, 6> Pb = Eigen::Matrix<double, 6, 6>::Identity() * 4e-8;
  Pb(0, 3) = Pb(3, 0) = 1e-9;
  ekf.seed_biases(Vector3d(1e-3, 0, 0), Vector3d(0, 0.02, 0), Pb);
  EXPECT_EQ(ekf.nominal().gyro_bias_b.x(), 1e-3);
  EXPECT_EQ(ekf.nominal().accel_bias_b.y(), 0.02);
  const Eigen::Matrix<double, 6, 6> Pbb = ekf.covariance().block<6, 6>(9, 9);
  const Eigen::Matrix<double, 9, 6> Pcross = ekf.covariance().block<9, 6>(0, 9);
  EXPECT_EQ((Pbb - Pb).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(Pcross.cwiseAbs().maxCoeff(), 0.0);
}

TEST(DefinitenessGuard, ABrokenCovarianceIsRepairedAndReported) {
  SyntheticShip ship;
  ErrorStateEkf<kNumBaseStates> ekf(base_config(ship));
  ekf.initialize(ship.truth(0.0));
  for (const ImuSample& s : ship.imu_stream(0.5)) ekf.push(s);
  Eigen::Matrix<double, 15, 15> P = ekf.covariance();
  P(0, 1) = P(1, 0) = 2.0 * std::sqrt(P(0, 0) * P(1, 1));  // |correlation| = 2: indefinite
  ekf.set_covariance(P);
  for (int k = 1; k <= 150; ++k) ekf.push(ship.imu(0.5 + 0.01 * k));  // passes a 1 s periodic check
  EXPECT_GE(ekf.health().counters.covariance_repairs, 1u);
  EXPECT_TRUE(ekf.solution().alerts & alert::kCovarianceRepaired);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 15, 15>> es(ekf.covariance());
  EXPECT_GT(es.eigenvalues().minCoeff(), 0.0);
}

// ---------------------------------------------------------------------------------------------------------
// Heading: latency and staleness; yaw history
// ---------------------------------------------------------------------------------------------------------

TEST(YawHistory, InterpolatesAcrossTheWrapAndAppliesLaterCorrections) {
  YawHistory h;
  h.push(0, rot::wrap_pi(179.0 * kD));
  h.push(1000, rot::wrap_pi(181.0 * kD));
  double y = 0.0;
  ASSERT_TRUE(h.at(500, y));
  EXPECT_NEAR(std::fabs(y), M_PI, 1e-12);
  h.add_correction(0.5 * kD);
  ASSERT_TRUE(h.at(250, y));
  EXPECT_NEAR(y, rot::wrap_pi(180.0 * kD), 1e-12);
  EXPECT_FALSE(h.at(-1, y));
  EXPECT_FALSE(h.at(1001, y));
}

/// Final heading error [rad] of a ship turning at 3 deg/s whose gyrocompass lags by 0.3 s, with the given
/// configured latency (GNSS keeps position; heading is observable only through the gyrocompass here).
double final_heading_error(double configured_latency_s) {
  SyntheticShip ship;
  ship.yaw_rate_radps = 3.0 * kD;
  EkfConfig c = base_config(ship);
  c.heading.latency_s = configured_latency_s;
  c.heading.gate_probability = 0.999999;
  ErrorStateEkf<kNumBaseStates> ekf(c);
  ekf.initialize(ship.truth(0.0));
  for (const ImuSample& s : ship.imu_stream(30.0)) {
    ekf.push(s);
    const double t = to_seconds(s.t_ns - kT0);
    if (t > 0.5 && std::fabs(t * 10.0 - std::round(t * 10.0)) < 1e-9) ekf.push(ship.heading(t, 0.3));
  }
  return rot::wrap_pi(ekf.solution().rpy.yaw_rad - rot::quat_to_euler(ship.q_at(30.0)).yaw_rad);
}

TEST(HeadingLatency, ComparingWithTheDelayedAttitudeRemovesTheLag) {
  // Without compensation the filter follows the lagging gyrocompass: heading error ~ -3 deg/s * 0.3 s =
  // -0.9 deg. With it, what remains is the initial-heading error decay and the 100 Hz history interpolation
  // (< 0.02 deg after 30 s with a 0.1 deg measurement sigma).
  const double uncompensated = final_heading_error(0.0);
  const double compensated = final_heading_error(0.3);
  EXPECT_NEAR(uncompensated, -0.9 * kD, 0.1 * kD);
  EXPECT_LT(std::fabs(compensated), 0.02 * kD);
}

TEST(HeadingStale, AFrozenGyrocompassIsDetectedAndNotFused) {
  SyntheticShip ship;
  ErrorStateEkf<kNumBaseStates> ekf(base_config(ship));
  ekf.initialize(ship.truth(0.0));
  const HeadingSample frozen = ship.heading(0.0);
  for (const ImuSample& s : ship.imu_stream(6.0)) {
    ekf.push(s);
    const double t = to_seconds(s.t_ns - kT0);
    if (std::fabs(t * 10.0 - std::round(t * 10.0)) < 1e-9) {
      HeadingSample h = frozen;
      h.t_ns = s.t_ns;
      ekf.push(h);
    }
  }
  const HealthReport h = ekf.health();
  EXPECT_TRUE(h.alerts & alert::kHeadingStale);
  // Fused for the first 3 s (stale_after_s), then rejected: 31 + 30 samples at 10 Hz.
  EXPECT_NEAR(static_cast<double>(h.heading.fused), 31.0, 1.0);
  EXPECT_NEAR(static_cast<double>(h.heading.rejected_other), 30.0, 1.0);
}

// ---------------------------------------------------------------------------------------------------------
// Alignment, factory, replay determinism
// ---------------------------------------------------------------------------------------------------------

TEST(Alignment, LevelsFromSpecificForceAndTakesHeadingAndGnss) {
  SyntheticShip ship;
  EkfConfig c = base_config(ship);
  AlignmentConfig ac;
  ac.averaging_window_s = 2.0;
  MovingAligner al(c, ac);
  for (const ImuSample& s : ship.imu_stream(1.0)) al.push(s);
  al.push(ship.fix(1.0));
  al.push(ship.heading(1.0));
  EXPECT_FALSE(al.ready());  // window not filled yet
  EXPECT_EQ(al.status(), "averaging specific force");
  for (const ImuSample& s : ship.imu_stream(2.5)) al.push(s);
  al.push(ship.fix(2.5));
  al.push(ship.heading(2.5));
  ASSERT_TRUE(al.ready());
  const AlignmentResult r = *al.result();
  const rot::Euler e = rot::quat_to_euler(r.state.kin.q_nb);
  // Leveling of the exact specific force: exact up to the (tiny) north gravity component, the Earth-rate
  // Coriolis terms (~1e-6 rad) and the Earth rate the gyro integration over the window does not remove (the
  // reference frame is fixed in inertial space: omega_ie x window / 2 = 7.3e-5 rad for the 2 s window here).
  EXPECT_NEAR(e.roll_rad, ship.e0.roll_rad, 1e-4);
  EXPECT_NEAR(e.pitch_rad, ship.e0.pitch_rad, 1e-4);
  EXPECT_NEAR(e.yaw_rad, ship.e0.yaw_rad, 1e-9);
  EXPECT_LT(wgs84::horizontal_distance_m(r.state.kin.pos, ship.pos), 1e-3);  // lever arm removed
  EXPECT_NEAR(r.state.kin.pos.h_m, ship.pos.h_m, 1e-3);
  EXPECT_EQ(r.state.kin.t_ns, kT0 + from_seconds(2.5));
  EXPECT_TRUE(r.velocity_from_gnss);  // two fixes 1.5 s apart, differenced
  EXPECT_LT(r.state.kin.v_n.norm(), 1e-3);
  // A single fix without velocity: velocity unknown, wide sigma.
  MovingAligner one(c, ac);
  for (const ImuSample& s : ship.imu_stream(2.5)) one.push(s);
  one.push(ship.fix(2.5));
  one.push(ship.heading(2.5));
  ASSERT_TRUE(one.ready());
  EXPECT_FALSE(one.result()->velocity_from_gnss);
  EXPECT_GE(one.result()->sigmas.vel_ned_mps.x(), ac.unknown_velocity_sigma_mps);
}

TEST(Alignment, AnImuGapRestartsTheLevellingWindow) {
  // The gyro cannot say how the ship turned during a gap, so the specific force averaged before it is in an
  // unknown frame: the 2 s window starts again after a 1 s gap.
  SyntheticShip ship;
  EkfConfig c = base_config(ship);
  AlignmentConfig ac;
  ac.averaging_window_s = 2.0;
  MovingAligner al(c, ac);
  const std::vector<ImuSample> imu = ship.imu_stream(6.0);
  const TimeNs gap_from = kT0 + from_seconds(1.5), gap_to = kT0 + from_seconds(2.5);
  for (const ImuSample& s : imu) {
    if (s.t_ns > gap_from && s.t_ns < gap_to) continue;
    if (s.t_ns > kT0 + from_seconds(4.0)) break;
    al.push(s);
  }
  al.push(ship.fix(4.0));
  al.push(ship.heading(4.0));
  EXPECT_EQ(al.status(), "averaging specific force");  // 4 s of data, but only 1.5 s since the gap
  for (const ImuSample& s : imu) {
    if (s.t_ns > kT0 + from_seconds(4.0)) al.push(s);
  }
  al.push(ship.fix(6.0));
  al.push(ship.heading(6.0));
  ASSERT_TRUE(al.ready()) << al.status();
  const rot::Euler e = rot::quat_to_euler(al.result()->state.kin.q_nb);
  EXPECT_NEAR(e.roll_rad, ship.e0.roll_rad, 1e-4);
  EXPECT_NEAR(e.pitch_rad, ship.e0.pitch_rad, 1e-4);
}

TEST(Reinitialize, RestartsTheTimeBaseAndKeepsTheCounters) {
  SyntheticShip ship;
  ErrorStateEkf<kNumBaseStates> ekf(base_config(ship));
  const std::vector<ImuSample> imu = ship.imu_stream(2.0);
  ekf.initialize(ship.truth(0.0));
  for (const ImuSample& s : imu) ekf.push(s);
  ekf.initialize(ship.truth(0.0));  // back to an earlier time: a new run over the same window
  for (const ImuSample& s : imu) ekf.push(s);
  EXPECT_EQ(ekf.health().imu.accepted, 2 * imu.size());
  EXPECT_EQ(ekf.health().imu.rejected_time, 0u);
  EXPECT_EQ(ekf.time_ns(), imu.back().t_ns);
}

TEST(Factory, ChoosesTheLayoutAndRejectsBadConfigByName) {
  EkfConfig c;
  EXPECT_EQ(make_nav_filter(c)->num_states(), 15);
  c.estimate_scale_factors = true;
  EXPECT_EQ(make_nav_filter(c)->num_states(), 21);
  c.heading.sigma_rad = -1.0;
  try {
    make_nav_filter(c);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("heading.sigma_rad"), std::string::npos) << e.what();
  }
}

TEST(Replay, IsDeterministicAndThreadSafe) {
  SyntheticShip ship;
  ship.yaw_rate_radps = 0.5 * kD;
  const std::vector<ImuSample> imu = ship.imu_stream(60.0);
  std::vector<GnssFix> gnss;
  std::vector<HeadingSample> heading;
  for (int k = 0; k <= 60; ++k) gnss.push_back(ship.fix(k, Vector3d(0.01 * std::sin(k), 0.01 * std::cos(k), 0.0)));
  for (int k = 0; k <= 600; ++k) heading.push_back(ship.heading(0.1 * k));
  const EkfConfig c = base_config(ship);
  const ReplayInputs in{imu, gnss, heading, {}};
  ReplayOptions opt;
  opt.output_interval_s = 1.0;
  std::vector<ReplayResult> results(4);
  std::vector<std::thread> threads;
  for (int i = 0; i < 4; ++i) threads.emplace_back([&, i] { results[i] = run_replay(c, in, opt); });
  for (std::thread& t : threads) t.join();
  ASSERT_TRUE(results[0].initialized);
  EXPECT_GE(results[0].solutions.size(), 50u);  // aligned after the 10 s leveling window, then 1 Hz
  for (int i = 1; i < 4; ++i) {
    ASSERT_EQ(results[i].solutions.size(), results[0].solutions.size());
    EXPECT_EQ(results[i].final_solution.state.kin.pos.lat_rad, results[0].final_solution.state.kin.pos.lat_rad);
    EXPECT_EQ(results[i].final_solution.state.kin.v_n, results[0].final_solution.state.kin.v_n);
    EXPECT_EQ(results[i].final_solution.sigma_pos_ned_m, results[0].final_solution.sigma_pos_ned_m);
  }
  EXPECT_EQ(results[0].health.gnss_position.rejected_total(), 0u);
  EXPECT_LT(wgs84::horizontal_distance_m(results[0].final_solution.state.kin.pos, ship.pos), 0.05);
}

TEST(Navigator, StreamingPushGivesExactlyTheReplayResult) {
  SyntheticShip ship;
  ship.yaw_rate_radps = 0.5 * kD;
  const std::vector<ImuSample> imu = ship.imu_stream(30.0);
  std::vector<GnssFix> gnss;
  std::vector<HeadingSample> heading;
  for (int k = 0; k <= 30; ++k) gnss.push_back(ship.fix(k, Vector3d(0.01 * std::sin(k), 0.0, 0.0)));
  for (int k = 0; k <= 300; ++k) heading.push_back(ship.heading(0.1 * k));
  const EkfConfig c = base_config(ship);
  ReplayOptions ro;
  ro.output_interval_s = 1.0;
  const ReplayResult r = run_replay(c, ReplayInputs{imu, gnss, heading, {}}, ro);

  std::vector<NavSolution> streamed;
  Navigator nav(c, ro, [&](const NavSolution& s) { streamed.push_back(s); });
  EXPECT_EQ(nav.alignment_status(), "waiting for IMU");
  std::size_t ig = 0, ih = 0;
  for (const ImuSample& s : imu) {  // the merge order of run_replay: IMU first at equal times
    nav.push(s);
    while (ig < gnss.size() && gnss[ig].t_ns <= s.t_ns) nav.push(gnss[ig++]);
    while (ih < heading.size() && heading[ih].t_ns <= s.t_ns) nav.push(heading[ih++]);
  }
  nav.finish();
  ASSERT_TRUE(nav.initialized());
  ASSERT_EQ(streamed.size(), r.solutions.size());
  for (std::size_t i = 0; i < streamed.size(); ++i) {
    EXPECT_EQ(streamed[i].t_ns, r.solutions[i].t_ns);
    EXPECT_EQ(streamed[i].state.kin.pos.lat_rad, r.solutions[i].state.kin.pos.lat_rad);
  }
  // A solution due at a GNSS instant already contains that fix (emitted after the same-time measurements).
  for (const NavSolution& s : streamed) {
    if ((s.t_ns - kT0) % kNsPerSecond == 0 && s.t_ns > nav.init_time_ns()) {
      EXPECT_EQ(s.health.gnss_position.last_fused_ns, s.t_ns);
    }
  }
}

}  // namespace
}  // namespace shipnav::filters

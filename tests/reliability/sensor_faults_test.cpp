// Issue 9 fault-injection scenarios 4-6 on simulated voyages: gyrocompass freeze / spike / 180-degree and wrap
// glitches, IMU dropouts / duplicated / backward / non-finite / saturated samples, and steps in the IMU-to-UTC
// clock offset (io/clock_map). Each checks: no crash, bounded covariance / queues, the health flag and mode,
// the solution error against the truth, and recovery. Figures are printed as "[reliability] ..." lines.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "io/clock_map.hpp"
#include "tests/reliability/fault_fixture.hpp"

namespace shipnav::reliability {
namespace {

using Eigen::Vector3d;

// ---------------------------------------------------------------------------------------------------------
// Scenario 4: gyrocompass freeze, spike, step, 180-degree glitch and the 0/360 wrap
// ---------------------------------------------------------------------------------------------------------

double max_abs_yaw_err(const VoyageRun& r, double t0_s, double t1_s) {
  double m = 0.0;
  for (const Epoch& e : r.epochs) {
    if (e.t_s >= t0_s && e.t_s <= t1_s) m = std::max(m, std::fabs(e.err_yaw_rad));
  }
  return m;
}

TEST(Gyrocompass, FreezeDuringATurnIsFlaggedStaleWithin3sAndNotFused) {
  // PERF-RELIABILITY F5: stale within <= 3 s (heading.stale_after_s = 3 s), not fused while frozen. The freeze
  // is put in the port turn of the base voyage (the fourth leg ends at 450 s, the turn runs ~455-570 s), so
  // the frozen value departs from the true heading by ~1 deg/s.
  SimulatedVoyage v = base_voyage();
  constexpr double kT0 = 460.0, kDur = 60.0;
  double frozen = 0.0;
  bool have = false;
  int n_frozen = 0;
  for (HeadingSample& h : v.heading) {
    const double t = rel_s(v, h.t_ns);
    if (t < kT0 || t >= kT0 + kDur) continue;
    if (!have) {
      frozen = h.heading_rad;
      have = true;
    }
    h.heading_rad = frozen;
    ++n_frozen;
  }
  ASSERT_GT(n_frozen, 500);
  const EkfConfig cfg = ekf_config_for(v.config);
  const VoyageRun r = run_voyage(v, cfg);
  ASSERT_TRUE(r.all_finite());
  double t_stale = -1.0, t_cleared = -1.0;
  for (const Epoch& e : r.epochs) {
    if (e.t_s < kT0) continue;
    if (t_stale < 0.0 && (e.sol.alerts & alert::kHeadingStale)) t_stale = e.t_s - kT0;
    if (t_stale >= 0.0 && t_cleared < 0.0 && e.t_s >= kT0 + kDur && !(e.sol.alerts & alert::kHeadingStale)) {
      t_cleared = e.t_s - (kT0 + kDur);
    }
  }
  const Epoch& mid = r.at(kT0 + kDur / 2.0);
  const std::optional<TrajectoryPoint> truth_end = filters::truth_at(v.truth, v.truth.front().t_ns + from_seconds(kT0 + kDur));
  ASSERT_TRUE(truth_end.has_value());
  const double turned_deg = std::fabs(rot::wrap_pi(rot::quat_to_euler(truth_end->q_nb).yaw_rad - frozen)) / kD;
  const double yaw_max = max_abs_yaw_err(r, kT0, kT0 + kDur + 30.0);
  const filters::AidStatus& hs = r.final_solution.health.heading;
  report("4/gyro-freeze-60s",
         strf("gyrocompass repeats one value for %.0f s (%d samples) while the ship turns %.0f deg", kDur, n_frozen,
              turned_deg),
         strf("heading_stale after %.1f s (%s), cleared %.1f s after the freeze ends; %llu samples not fused (stale)",
              t_stale, describe(mid.sol).c_str(), t_cleared, static_cast<unsigned long long>(hs.rejected_other)),
         strf("max heading error during and 30 s after %.3f deg (nominal RMS ~0.005 deg)", yaw_max / kD));
  ASSERT_GE(t_stale, 0.0);
  EXPECT_LE(t_stale, cfg.heading.stale_after_s + 0.3);  // stale_after_s + one heading sample + one output period
  EXPECT_GE(t_cleared, 0.0);
  EXPECT_LE(t_cleared, 0.3);
  EXPECT_TRUE(mid.sol.alerts & alert::kHeadingStale);
  EXPECT_EQ(mid.sol.mode, FilterMode::kGnssAided);
  // The stale samples are not fused: GNSS (velocity in the turn) holds the heading meanwhile.
  EXPECT_GE(hs.rejected_other, static_cast<std::uint64_t>(n_frozen - 35));
  EXPECT_LT(yaw_max, 0.1 * kD);
  EXPECT_EQ(r.final_solution.health.counters.gnss_resets, 0u);
}

void check_heading_offset(const char* id, double t0_s, double dur_s, double offset_rad, const char* what) {
  SimulatedVoyage v = base_voyage();
  int hits = 0;
  for (HeadingSample& h : v.heading) {
    const double t = rel_s(v, h.t_ns);
    if (t >= t0_s - 1e-6 && t < t0_s + dur_s - 1e-6) {
      h.heading_rad = rot::wrap_two_pi(h.heading_rad + offset_rad);
      ++hits;
    }
  }
  ASSERT_GE(hits, 1);
  const VoyageRun r = run_voyage(v, ekf_config_for(v.config));
  ASSERT_TRUE(r.all_finite());
  const Epoch& e = r.at(t0_s);
  const double yaw_max = max_abs_yaw_err(r, t0_s, t0_s + dur_s + 10.0);
  const filters::AidStatus& hs = r.final_solution.health.heading;
  const bool fused_after = !(r.at(t0_s + dur_s + 0.3).sol.alerts & alert::kHeadingRejected);
  report(id, strf("%s: %d heading samples offset by %.0f deg from t=%.0f s", what, hits, offset_rad / kD, t0_s),
         strf("%s (test ratio %.3g); %llu rejected by the gate in the run; fused again after: %s", describe(e.sol).c_str(),
              e.sol.health.heading.last_test_ratio, static_cast<unsigned long long>(hs.rejected_gate),
              fused_after ? "yes" : "no"),
         strf("max heading error during and 10 s after %.4f deg", yaw_max / kD));
  EXPECT_TRUE(e.sol.alerts & alert::kHeadingRejected) << id;
  EXPECT_GT(e.sol.health.heading.last_test_ratio, 1.0) << id;
  EXPECT_GE(hs.rejected_gate, static_cast<std::uint64_t>(hits)) << id;
  EXPECT_LE(hs.rejected_gate, static_cast<std::uint64_t>(hits) + 3u) << id;  // ~0 on nominal data (0.1 % gate)
  EXPECT_TRUE(fused_after) << id;
  EXPECT_LT(yaw_max, 0.05 * kD) << id;  // untouched: the nominal heading error level
  EXPECT_EQ(e.sol.mode, FilterMode::kGnssAided) << id;
}

TEST(Gyrocompass, SpikeIsRejected) {
  check_heading_offset("4/gyro-spike-10deg", kFaultS, 0.1, 10.0 * kD, "spike");
}

TEST(Gyrocompass, HeldTenDegreeStepIsRejectedWhileGnssHoldsTheHeading) {
  // PERF-RELIABILITY F5's "then a 10 deg jump": rejected by the heading gate (2.6-4 SD); no heading reset.
  check_heading_offset("4/gyro-step-10deg-30s", kFaultS, 30.0, 10.0 * kD, "held step");
}

TEST(Gyrocompass, HundredEightyDegreeGlitchIsRejected) {
  check_heading_offset("4/gyro-glitch-180deg-1s", kFaultS, 1.0, M_PI, "reciprocal heading");
}

TEST(Gyrocompass, NorthCrossingWithEveryWrapConventionIsFusedWithoutError) {
  // A voyage whose turns cross north (start 250 deg: +90 -> 340, +45 -> 25 crosses 0, -120 -> 265 crosses
  // back). Around the crossing the gyrocompass samples are re-expressed as h - 2 pi (a (-180, 180] sender)
  // or h + 2 pi (an unwrapped sender): a 359.9 -> 0.1 step treated as -359.8 deg would be
  // rejected (or worse, fused as a 360 deg error).
  SimulatorConfig sc = voyage_config(600.0, 50.0, 21);
  sc.voyage.start_heading_rad = 250.0 * kD;
  SimulatedVoyage v = simulate_voyage(sc);
  int crossings = 0, rewritten = 0;
  double prev = v.heading.front().heading_rad;
  std::vector<double> crossing_t;
  for (std::size_t i = 0; i < v.heading.size(); ++i) {
    HeadingSample& h = v.heading[i];
    if (std::fabs(h.heading_rad - prev) > M_PI) {
      ++crossings;
      crossing_t.push_back(rel_s(v, h.t_ns));
    }
    prev = h.heading_rad;
    if (h.heading_rad > 359.0 * kD || h.heading_rad < 1.0 * kD) {
      // Alternately the (-pi, pi] convention of some senders and h + 2 pi (an unwrapped / "360.x" sender).
      if (i % 2 == 0) {
        h.heading_rad = rot::wrap_pi(h.heading_rad);
      } else {
        h.heading_rad += 2.0 * M_PI;
      }
      ++rewritten;
    }
  }
  ASSERT_GE(crossings, 2);
  ASSERT_GT(rewritten, 20);
  const VoyageRun r = run_voyage(v, ekf_config_for(sc));
  ASSERT_TRUE(r.all_finite());
  double yaw_max = 0.0;
  for (double tc : crossing_t) yaw_max = std::max(yaw_max, max_abs_yaw_err(r, tc - 10.0, tc + 10.0));
  const filters::AidStatus& hs = r.final_solution.health.heading;
  report("4/gyro-wrap-0-360",
         strf("%d north crossings; %d samples within 1 deg of north sent as h-360 or h+360", crossings, rewritten),
         strf("%s; heading rejected by the gate %llu, invalid %llu of %llu", describe(r.final_solution).c_str(),
              static_cast<unsigned long long>(hs.rejected_gate), static_cast<unsigned long long>(hs.rejected_invalid),
              static_cast<unsigned long long>(hs.received)),
         strf("max heading error within 10 s of a crossing %.4f deg", yaw_max / kD));
  EXPECT_EQ(hs.rejected_invalid, 0u);
  EXPECT_LE(hs.rejected_gate, 6u);  // the 0.1 % gate on ~5600 nominal samples
  EXPECT_LT(yaw_max, 0.05 * kD);
}

// ---------------------------------------------------------------------------------------------------------
// Scenario 5: IMU dropouts, duplicated and backward samples, NaN / Inf, saturated axes
// ---------------------------------------------------------------------------------------------------------

/// Removes the IMU samples in [t0_s, t0_s + gap_s): gap_s of data missing, so the interval from the last
/// sample before to the first one after is gap_s + one sample period (0.02 s).
SimulatedVoyage with_imu_gap(double t0_s, double gap_s) {
  SimulatedVoyage v = base_voyage();
  v.imu.erase(std::remove_if(v.imu.begin(), v.imu.end(),
                             [&](const ImuSample& s) {
                               const double t = rel_s(v, s.t_ns);
                               return t > t0_s - 1e-6 && t < t0_s + gap_s - 1e-6;
                             }),
              v.imu.end());
  return v;
}

void check_imu_gap(const char* id, double gap_s) {
  const SimulatedVoyage v = with_imu_gap(kFaultS, gap_s);
  const EkfConfig cfg = ekf_config_for(v.config);
  const VoyageRun r = run_voyage(v, cfg);
  ASSERT_TRUE(r.all_finite()) << id;
  const double nominal_m = r.max_h_err(kFaultS - 100.0, kFaultS);
  const Epoch& after = r.at(kFaultS + gap_s + 0.05);
  double recovery_s = -1.0;
  for (const Epoch& e : r.epochs) {
    if (e.t_s < kFaultS + gap_s) continue;
    if (e.sol.mode == FilterMode::kGnssAided && e.h_err_m() <= std::max(0.1, 2.0 * nominal_m) &&
        r.max_h_err(e.t_s, e.t_s + 20.0) <= std::max(0.1, 2.0 * nominal_m)) {
      recovery_s = e.t_s - (kFaultS + gap_s);
      break;
    }
  }
  const filters::FilterCounters& c = r.final_solution.health.counters;
  const filters::ImuStatus& imu = r.final_solution.health.imu;
  report(id, strf("no IMU samples for %.1f s at t=%.0f s", gap_s, kFaultS),
         strf("%s; imu gaps %llu, failures %llu, gnss resets %llu, spoof detections %llu", describe(after.sol).c_str(),
              static_cast<unsigned long long>(imu.gaps), static_cast<unsigned long long>(imu.failures),
              static_cast<unsigned long long>(c.gnss_resets), static_cast<unsigned long long>(c.spoof_detections)),
         strf("max horizontal error in the 30 s after %.3f m (nominal %.3f m), max heading error %.3f deg, back to "
              "GNSS-aided at the nominal error in %.1f s",
              r.max_h_err(kFaultS, kFaultS + gap_s + 30.0), nominal_m,
              max_abs_yaw_err(r, kFaultS, kFaultS + gap_s + 30.0) / kD, recovery_s));
  EXPECT_EQ(imu.gaps, 1u) << id;
  EXPECT_EQ(imu.failures, 0u) << id;  // all below sanity.imu_gap_fail_s = 10 s
  EXPECT_TRUE(after.sol.alerts & alert::kImuGap) << id;
  EXPECT_TRUE(after.sol.valid) << id;
  ASSERT_GE(recovery_s, 0.0) << id;
  EXPECT_LE(recovery_s, 30.0) << id;
  EXPECT_EQ(c.pending_overflow, 0u) << id;
  EXPECT_EQ(c.covariance_repairs, 0u) << id;
  EXPECT_EQ(r.final_solution.mode, FilterMode::kGnssAided) << id;
}

TEST(ImuFaults, Dropout100ms) { check_imu_gap("5/imu-gap-0.1s", 0.1); }
TEST(ImuFaults, Dropout500ms) { check_imu_gap("5/imu-gap-0.5s", 0.5); }
TEST(ImuFaults, Dropout1s) { check_imu_gap("5/imu-gap-1s", 1.0); }
TEST(ImuFaults, Dropout2s) { check_imu_gap("5/imu-gap-2s", 2.0); }
TEST(ImuFaults, Dropout5s) { check_imu_gap("5/imu-gap-5s", 5.0); }

TEST(ImuFaults, DuplicatedBackwardAndNonFiniteSamplesAreDroppedAndCounted) {
  // Injected after t = 100 s, one burst every ~10 s: a duplicated sample (same stamp and values), a replay of
  // the last 10 samples (stamps go back 0.2 s), a sample stamped 1 h in the past, and NaN / +Inf / -Inf in
  // each of the six channels in turn.
  SimulatedVoyage v = base_voyage();
  std::vector<ImuSample> imu;
  imu.reserve(v.imu.size() + 4000);
  std::uint64_t n_dup = 0, n_back = 0, n_nonfinite = 0;
  const double kNan = std::numeric_limits<double>::quiet_NaN(), kInf = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < v.imu.size(); ++i) {
    imu.push_back(v.imu[i]);
    if (i < 5000 || i % 500 != 0) continue;
    const int kind = static_cast<int>((i / 500) % 4);
    if (kind == 0) {
      imu.push_back(v.imu[i]);
      ++n_dup;
    } else if (kind == 1) {
      for (std::size_t k = i - 9; k <= i; ++k) imu.push_back(v.imu[k]);
      n_back += 10;
    } else if (kind == 2) {
      ImuSample old = v.imu[i];
      old.t_ns -= 3600 * kNsPerSecond;
      imu.push_back(old);
      ++n_back;
    } else {
      const int ch = static_cast<int>((i / 2000) % 6);
      const double bad = (i / 500) % 3 == 0 ? kNan : ((i / 500) % 3 == 1 ? kInf : -kInf);
      ImuSample s = v.imu[i];
      s.t_ns += 1000;  // between this sample and the next
      (ch < 3 ? s.gyro : s.accel)(ch % 3) = bad;
      imu.push_back(s);
      ++n_nonfinite;
    }
  }
  v.imu = imu;
  const VoyageRun r = run_voyage(v, ekf_config_for(v.config));
  ASSERT_TRUE(r.all_finite());
  const filters::ImuStatus& st = r.final_solution.health.imu;
  const double m = r.max_h_err(100.0, 600.0);
  bool alert_seen = false;
  for (const Epoch& e : r.epochs) alert_seen = alert_seen || (e.sol.alerts & alert::kImuRejected);
  report("5/imu-bad-samples",
         strf("%llu duplicated, %llu going back (0.2 s replays and 1 h old), %llu NaN/Inf samples",
              static_cast<unsigned long long>(n_dup), static_cast<unsigned long long>(n_back),
              static_cast<unsigned long long>(n_nonfinite)),
         strf("all dropped: rejected_time %llu, rejected_nonfinite %llu; imu_rejected alert; %s",
              static_cast<unsigned long long>(st.rejected_time), static_cast<unsigned long long>(st.rejected_nonfinite),
              describe(r.final_solution).c_str()),
         strf("max horizontal error 100-600 s %.4f m (unaffected)", m));
  EXPECT_EQ(st.rejected_time, n_dup + n_back);
  EXPECT_EQ(st.rejected_nonfinite, n_nonfinite);
  EXPECT_TRUE(alert_seen);
  EXPECT_LT(m, 0.1);
  EXPECT_TRUE(r.final_solution.valid);
  EXPECT_EQ(r.final_solution.mode, FilterMode::kGnssAided);
}

struct SaturationCase {
  const char* id;
  bool gyro;        ///< else accelerometer
  int axis;
  double value;     ///< the clipped reading [rad/s or m/s^2]
  double dur_s;
  const char* what;
  bool detector_on = true;      ///< false: sanity.accel_full_scale_mps2 = gyro_full_scale_radps = 0 (before the fix)
  double max_recovery_s = 10.0;
  double max_err_m = -1.0;      ///< > 0: bound on the max horizontal error in the 60 s after
  bool by_range = false;        ///< the value is beyond the absurdity limit (sanity.max_*): rejected_range instead
};

void check_saturation(const SaturationCase& c) {
  SimulatedVoyage v = base_voyage();
  int n = 0;
  for (ImuSample& s : v.imu) {
    const double t = rel_s(v, s.t_ns);
    if (t >= kFaultS - 1e-6 && t < kFaultS + c.dur_s - 1e-6) {
      (c.gyro ? s.gyro : s.accel)(c.axis) = c.value;
      ++n;
    }
  }
  ASSERT_GT(n, 0);
  EkfConfig cfg = ekf_config_for(v.config);
  if (!c.detector_on) {
    cfg.sanity.accel_full_scale_mps2 = 0.0;
    cfg.sanity.gyro_full_scale_radps = 0.0;
  }
  const VoyageRun r = run_voyage(v, cfg);
  ASSERT_TRUE(r.all_finite()) << c.id;
  const double nominal_m = r.max_h_err(kFaultS - 100.0, kFaultS);
  double recovery_s = -1.0;
  for (const Epoch& e : r.epochs) {
    if (e.t_s < kFaultS + c.dur_s) continue;
    if (e.sol.mode == FilterMode::kGnssAided && r.max_h_err(e.t_s, e.t_s + 20.0) <= std::max(0.1, 2.0 * nominal_m)) {
      recovery_s = e.t_s - (kFaultS + c.dur_s);
      break;
    }
  }
  double t_flag = -1.0;
  for (const Epoch& e : r.epochs) {
    if (e.t_s >= kFaultS - 1e-6 && (e.sol.alerts & alert::kImuSaturated)) {
      t_flag = e.t_s - kFaultS;
      break;
    }
  }
  const double max_err_m = r.max_h_err(kFaultS, kFaultS + 60.0);
  const filters::FilterCounters& k = r.final_solution.health.counters;
  const filters::ImuStatus& imu = r.final_solution.health.imu;
  report(c.id, strf("%s: %d samples (%.1f s) with %s axis %d clipped at %.1f %s%s", c.what, n, c.dur_s,
                    c.gyro ? "gyro" : "accel", c.axis, c.value, c.gyro ? "rad/s" : "m/s^2",
                    c.detector_on ? "" : ", saturation detector off (full scale 0)"),
         strf("%s; imu rejected_saturated %llu, rejected_range %llu, imu_saturated raised +%.2f s, gnss resets %llu, "
              "spoof detections %llu",
              describe(r.at(kFaultS + c.dur_s + 0.1).sol).c_str(), static_cast<unsigned long long>(imu.rejected_saturated),
              static_cast<unsigned long long>(imu.rejected_range), t_flag, static_cast<unsigned long long>(k.gnss_resets),
              static_cast<unsigned long long>(k.spoof_detections)),
         strf("max horizontal error in the 60 s after %.3f m (nominal %.3f m), back to GNSS-aided at the nominal "
              "error in %.1f s",
              max_err_m, nominal_m, recovery_s));
  if (c.by_range) {
    EXPECT_EQ(imu.rejected_range, static_cast<std::uint64_t>(n)) << c.id;
    EXPECT_TRUE(r.at(kFaultS + c.dur_s + 0.1).sol.alerts & alert::kImuRejected) << c.id;
  } else if (c.detector_on) {
    EXPECT_EQ(imu.rejected_saturated, static_cast<std::uint64_t>(n)) << c.id;  // every clipped sample, not fused
    ASSERT_GE(t_flag, 0.0) << c.id;
    EXPECT_LE(t_flag, 0.1 + 1e-6) << c.id;  // at the next output instant
    EXPECT_TRUE(r.at(kFaultS + c.dur_s + 0.1).sol.alerts & alert::kImuSaturated) << c.id;  // event held
    EXPECT_EQ(k.spoof_detections, 0u) << c.id;
    EXPECT_EQ(k.gnss_resets, 0u) << c.id;
  } else {
    EXPECT_EQ(imu.rejected_saturated, 0u) << c.id;
  }
  if (c.max_err_m > 0.0) {
    EXPECT_LT(max_err_m, c.max_err_m) << c.id;
  }
  ASSERT_GE(recovery_s, 0.0) << c.id;
  EXPECT_LE(recovery_s, c.max_recovery_s) << c.id;
  EXPECT_EQ(k.pending_overflow, 0u) << c.id;
  EXPECT_EQ(r.final_solution.mode, FilterMode::kGnssAided) << c.id;
}

// A MEMS IMU's full scale is typically +-2000 deg/s and +-16 g (PERF-RELIABILITY F8), the defaults of
// sanity.gyro_full_scale_dps / accel_full_scale_mps2 (filters/imu_saturation.hpp: a component at >= 99.5 % of
// it, and within the absurdity limits sanity.max_gyro_dps / max_accel_mps2, is clipped). A clipped sample is not integrated: the 0.1 s of clipping is bridged like a 0.12 s IMU gap
// (5/imu-gap-0.1s: <= 0.03 m), flagged imu_saturated. Before the detector, 16 g (157 m/s^2, below the
// 200 m/s^2 absurdity limit) was integrated: 0.1 s at 16 g is a 15 m/s velocity error that P does not contain;
// the engine saw GNSS run away at 15 m/s, classified it as a drag (gnss_spoof_suspected: the wrong culprit),
// coasted through spoof_hold_s (60 s) to an error of ~900 m and was brought back by the reset after the hold.
// The detector-off case keeps that measured, so a broken detector shows.
TEST(ImuFaults, GyroClippedAt2000DegPerSecondIsRejectedAsOutOfRange) {
  // 2000 deg/s is beyond the default absurdity limit sanity.max_gyro_dps = 500 deg/s, which comes first.
  check_saturation({"5/imu-clip-gyro-2000dps", true, 2, 2000.0 * kD, 0.1, "shock", true, 1.0, 0.1, true});
}
TEST(ImuFaults, AccelClippedAt16gIsFlaggedSaturatedAndNotUsed) {
  check_saturation({"5/imu-clip-accel-16g", false, 0, 16.0 * 9.80665, 0.1, "shock", true, 1.0, 0.1});
}
TEST(ImuFaults, AccelClippedAt16gWithoutTheDetectorRunsAway) {
  // Bound: detection (~5 s) + spoof_hold_s (60 s) + reset and re-convergence (~5 s) + 10 s margin.
  const SaturationCase c{"5/imu-clip-accel-16g-detector-off", false, 0, 16.0 * 9.80665, 0.1, "shock", false, 80.0};
  check_saturation(c);
}

// ---------------------------------------------------------------------------------------------------------
// Scenario 6: steps in the IMU-clock-to-UTC offset
// ---------------------------------------------------------------------------------------------------------
//
// The IMU stamps its samples with its own free-running clock; io/clock_map maps them to UTC (`input.imu.
// clock_offset_ms`, or a PPS fit). Injected: the IMU clock steps by delta at t_step (a counter glitch, a
// leap-second style re-sync) while the configured map stays, so the mapped IMU stamps are delta off UTC until
// the map is re-established at t_fix (e.g. a new PPS fit), when they step back by -delta. GNSS and heading
// keep true UTC stamps. Two delivery orders: "live" (samples reach the engine in real time, whatever their
// stamps, like UDP input) and "recorded" (a replay merges the streams by stamp, like `shipnav run` on files).
// The engine cannot know which clock is wrong; what it must do: never move its time back (samples stamped
// before it are dropped, imu_rejected), treat a forward step as an IMU gap (imu_gap, or imu_failure beyond
// sanity.imu_gap_fail_s = 10 s: integration restarts, fixes stamped inside the gap are dropped), flag fixes that
// arrive too late to fuse (measurement_rejected), flag the inconsistency the shifted IMU causes (gnss_rejected /
// gnss_reset / heading_rejected), never publish a wrong solution unflagged, and recover once the map is right.
// Pass criteria: filter time strictly increasing, an IMU flag raised, no unflagged GNSS-aided solution off by
// more than 0.25 m (~10x the nominal RTK-aided error), no queue overflow, and GNSS-aided at the nominal error
// again within 2 |delta| + 30 s of the re-fit (a forward step is followed by |delta| of backward stamps to
// wait out, then PERF-RELIABILITY F4's 30 s re-convergence).

constexpr TimeNs kImuBootOffsetNs = -1234567890123LL;  // utc = imu clock + this (the IMU counter started at boot)

/// The IMU stamps after the clock glitch, mapped through io::ClockMap: the configured map until t_fix, a
/// re-fitted one (offset - delta) afterwards.
std::vector<ImuSample> stamps_with_clock_step(const SimulatedVoyage& v, double t_step_s, double t_fix_s,
                                              double delta_s) {
  const io::ClockMap configured = io::ClockMap::offset(kImuBootOffsetNs);
  const TimeNs delta_ns = from_seconds(delta_s);
  const io::ClockMap refit = io::ClockMap::offset(kImuBootOffsetNs - delta_ns);
  std::vector<ImuSample> out = v.imu;
  for (ImuSample& s : out) {
    const double t = rel_s(v, s.t_ns);
    TimeNs imu_clock_ns = configured.to_sensor(s.t_ns);  // what the IMU's counter reads
    if (t >= t_step_s) imu_clock_ns += delta_ns;           // the counter steps
    std::vector<ImuSample> one{s};
    one.front().t_ns = imu_clock_ns;
    io::apply_clock_map(t >= t_fix_s ? refit : configured, &one);
    s.t_ns = one.front().t_ns;
  }
  return out;
}

/// Live delivery: every sample is pushed when it really happens (its simulated UTC instant), the IMU ones
/// carrying their (possibly wrong) stamps.
VoyageRun run_live(const SimulatedVoyage& v, const std::vector<ImuSample>& imu_stamped, const EkfConfig& cfg) {
  const Scorer scorer(v);
  VoyageRun r;
  filters::NavigatorOptions opt;
  opt.output_interval_s = 0.1;
  filters::Navigator nav(cfg, opt, [&](const NavSolution& s) { scorer.add(s, r); });
  std::size_t i = 0, g = 0, h = 0;
  constexpr TimeNs kEnd = std::numeric_limits<TimeNs>::max();
  while (true) {
    const TimeNs ti = i < v.imu.size() ? v.imu[i].t_ns : kEnd;
    const TimeNs tg = g < v.gnss.size() ? v.gnss[g].t_ns : kEnd;
    const TimeNs th = h < v.heading.size() ? v.heading[h].t_ns : kEnd;
    const TimeNs t = std::min(ti, std::min(tg, th));
    if (t == kEnd) break;
    if (ti == t) {
      nav.push(imu_stamped[i++]);
    } else if (tg == t) {
      nav.push(v.gnss[g++]);
    } else {
      nav.push(v.heading[h++]);
    }
  }
  nav.finish();
  r.final_solution = nav.solution();
  return r;
}

void check_clock_step(const char* id, double delta_s, bool live) {
  const SimulatedVoyage& base = base_voyage();
  constexpr double kStep = kFaultS, kFix = kFaultS + 20.0;
  const std::vector<ImuSample> imu = stamps_with_clock_step(base, kStep, kFix, delta_s);
  const EkfConfig cfg = ekf_config_for(base.config);
  VoyageRun r;
  if (live) {
    r = run_live(base, imu, cfg);
  } else {
    SimulatedVoyage v = base;
    v.imu = imu;
    r = run_voyage(v, cfg);
  }
  ASSERT_TRUE(r.all_finite()) << id;
  // The filter time never goes back.
  bool monotone = true;
  for (std::size_t k = 1; k < r.epochs.size(); ++k) monotone = monotone && r.epochs[k].sol.t_ns > r.epochs[k - 1].sol.t_ns;
  // Flags raised from the step on, and whether any solution was published unflagged while wrong.
  std::uint32_t flags = 0;
  double worst_unflagged_m = 0.0, worst_ratio = 0.0, max_err_m = 0.0, silent_s = 0.0, prev_t = kStep;
  int n_coasted = 0;
  double max_coasted_err_m = 0.0;
  const std::uint32_t kImuFlags = alert::kImuGap | alert::kImuFailure | alert::kImuRejected | alert::kImuMissing;
  const std::uint32_t kAnyFlag = kImuFlags | alert::kGnssMissing | alert::kGnssRejected | alert::kGnssInconsistent |
                                 alert::kGnssReset | alert::kGnssSpoofSuspected | alert::kHeadingRejected |
                                 alert::kHeadingMissing | alert::kMeasurementRejected;
  const double nominal_m = r.max_h_err(kStep - 100.0, kStep);
  for (const Epoch& e : r.epochs) {
    if (e.t_s < kStep) continue;
    silent_s = std::max(silent_s, e.t_s - prev_t);
    prev_t = e.t_s;
    if (e.sol.alerts & alert::kImuMissing) {
      ++n_coasted;
      max_coasted_err_m = std::max(max_coasted_err_m, e.h_err_m());
      EXPECT_FALSE(e.sol.valid) << id << " t " << e.t_s;  // an extrapolation without IMU is never "valid"
    }
    if (e.t_s > kFix + 60.0) continue;
    flags |= e.sol.alerts;
    max_err_m = std::max(max_err_m, e.h_err_m());
    worst_ratio = std::max(worst_ratio, e.h_err_m() / e.h_sigma_m());
    const bool flagged = (e.sol.alerts & kAnyFlag) || e.sol.mode != FilterMode::kGnssAided || !e.sol.valid;
    if (!flagged) worst_unflagged_m = std::max(worst_unflagged_m, e.h_err_m());
  }
  double recovery_s = -1.0;
  for (const Epoch& e : r.epochs) {
    if (e.t_s < kFix) continue;
    if (e.sol.mode == FilterMode::kGnssAided && r.max_h_err(e.t_s, e.t_s + 20.0) <= std::max(0.1, 2.0 * nominal_m)) {
      recovery_s = e.t_s - kFix;
      break;
    }
  }
  const filters::HealthReport& hr = r.final_solution.health;
  const std::string fl = filters::alerts_to_string(flags);
  report(id,
         strf("IMU clock steps %+.1f s at t=%.0f s, map re-fitted at t=%.0f s (%s delivery)", delta_s, kStep, kFix,
              live ? "live" : "recorded"),
         strf("alerts seen %s; imu gaps %llu failures %llu rejected_time %llu; gnss rejected_time %llu gate %llu, "
              "resets %llu, spoof %llu; %s",
              fl.c_str(), static_cast<unsigned long long>(hr.imu.gaps), static_cast<unsigned long long>(hr.imu.failures),
              static_cast<unsigned long long>(hr.imu.rejected_time),
              static_cast<unsigned long long>(hr.gnss_position.rejected_time),
              static_cast<unsigned long long>(hr.gnss_position.rejected_gate),
              static_cast<unsigned long long>(hr.counters.gnss_resets),
              static_cast<unsigned long long>(hr.counters.spoof_detections), bounded_counters(r.final_solution).c_str()),
         strf("max horizontal error until 60 s after the re-fit %.2f m (max error / sigma_h %.2f, max while unflagged "
              "%.3f m), longest gap between published solution stamps %.1f s (%d published without IMU, flagged "
              "imu_missing, max error %.2f m), back to GNSS-aided at the nominal error %.1f s after the re-fit",
              max_err_m, worst_ratio, worst_unflagged_m, silent_s, n_coasted, max_coasted_err_m, recovery_s));
  EXPECT_TRUE(monotone) << id;
  EXPECT_TRUE(flags & kImuFlags) << id;
  EXPECT_LT(worst_unflagged_m, 0.25) << id;  // never a wrong solution without a flag
  EXPECT_EQ(hr.counters.pending_overflow, 0u) << id;
  ASSERT_GE(recovery_s, 0.0) << id;
  EXPECT_LE(recovery_s, 2.0 * std::fabs(delta_s) + 30.0) << id;
  EXPECT_EQ(r.final_solution.mode, FilterMode::kGnssAided) << id;
  // Published-solution gap bound. Backward step: the IMU samples are stamped behind the filter (rejected as
  // going back) until the re-fit, and from health.imu_missing_publish_s (1 s) on every output instant is
  // published without IMU: <= 1 s + one output period (0.1 s) + one aiding interval (0.1 s). Before that rule
  // the -30 s step left 20 s (until the re-fit) without any solution. Forward step: the solution stamps jump
  // with the IMU clock (by delta; solutions keep coming in real time), so the bound is delta + 0.2 s.
  const double gap_bound_s = delta_s < 0.0 ? cfg.health.imu_missing_publish_s + 0.2 + 1e-6 : delta_s + 0.2 + 1e-6;
  EXPECT_LE(silent_s, gap_bound_s) << id;
  if (delta_s <= -cfg.health.imu_missing_publish_s) {
    EXPECT_GT(n_coasted, 0) << id;
  }
}

TEST(ClockStep, Plus500msLive) { check_clock_step("6/clock-step+0.5s-live", 0.5, true); }
TEST(ClockStep, Minus500msLive) { check_clock_step("6/clock-step-0.5s-live", -0.5, true); }
TEST(ClockStep, Plus500msRecorded) { check_clock_step("6/clock-step+0.5s-recorded", 0.5, false); }
TEST(ClockStep, Minus500msRecorded) { check_clock_step("6/clock-step-0.5s-recorded", -0.5, false); }
TEST(ClockStep, Plus30sLive) { check_clock_step("6/clock-step+30s-live", 30.0, true); }
TEST(ClockStep, Minus30sLive) { check_clock_step("6/clock-step-30s-live", -30.0, true); }
TEST(ClockStep, Plus30sRecorded) { check_clock_step("6/clock-step+30s-recorded", 30.0, false); }
TEST(ClockStep, Minus30sRecorded) { check_clock_step("6/clock-step-30s-recorded", -30.0, false); }

}  // namespace
}  // namespace shipnav::reliability

// Issue 9 fault-injection scenarios 1-3 on simulated voyages: GNSS outages (60 s, 10 min, 60 min), GNSS
// position jumps (10 m, 100 m, 1 km; single epoch and held) and slow spoofing drags (0.2, 1, 5 m/s).
// Each checks: no crash, bounded covariance / queues, the health flag and mode, the solution error against the
// truth, and recovery. Figures are printed as "[reliability] ..." lines for the README table.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "tests/reliability/fault_fixture.hpp"

namespace shipnav::reliability {
namespace {

using Eigen::Vector3d;

// ---------------------------------------------------------------------------------------------------------
// Scenario 1: GNSS outages
// ---------------------------------------------------------------------------------------------------------

/// Removes every fix in [t0_s, t1_s) (the receiver is silent: jammed or blocked); without keep_log also the
/// speed log (IMU + gyrocompass only: the worst case).
SimulatedVoyage with_outage(const SimulatedVoyage& base, double t0_s, double t1_s, bool keep_log = false) {
  SimulatedVoyage v = base;
  if (!keep_log) v.speed_log.clear();
  v.gnss.erase(std::remove_if(v.gnss.begin(), v.gnss.end(),
                              [&](const GnssFix& f) {
                                const double t = rel_s(v, f.t_ns);
                                return t >= t0_s && t < t1_s;
                              }),
               v.gnss.end());
  return v;
}

struct OutageFigures {
  double inside_3sigma_fraction = 0.0;
  double max_h_err_m = 0.0;
  double end_h_err_m = 0.0;
  double end_h_sigma_m = 0.0;
  double recovery_s = -1.0;  ///< from GNSS return to GNSS-aided with the error back at the nominal level
};

void check_outage(const char* id, const SimulatedVoyage& base, double t0_s, double dur_s, double output_s,
                  bool with_log = false) {
  const double t1_s = t0_s + dur_s;
  const SimulatedVoyage v = with_outage(base, t0_s, t1_s, with_log);
  EkfConfig cfg = ekf_config_for(v.config);
  if (with_log) {
    // A bottom-track speed log (1 Hz, 5 cm/s) and the zero lateral / vertical hull velocity constraints, as in
    // tests/filters/ekf_fault_test SpeedLogAndHullConstraintsBoundTheCoasting.
    cfg.speed_log.sigma_mps = v.config.speed_log.sigma_mps;
    cfg.hull.lateral = true;
    cfg.hull.vertical = true;
  }
  const VoyageRun r = run_voyage(v, cfg, output_s);
  ASSERT_TRUE(r.all_finite()) << id;
  const double nominal_m = r.max_h_err(t0_s - 100.0, t0_s);
  OutageFigures f;
  int n = 0, inside = 0;
  double sigma_first_m = -1.0;
  for (const Epoch& e : r.epochs) {
    if (e.t_s < t0_s + 3.0 || e.t_s >= t1_s) continue;  // from the first epoch after mode changed
    ++n;
    inside += e.inside_3sigma_h();
    f.max_h_err_m = std::max(f.max_h_err_m, e.h_err_m());
    EXPECT_EQ(e.sol.mode, FilterMode::kHeadingCoasting) << id << " t " << e.t_s;
    if (e.t_s >= t0_s + 6.0) {
      EXPECT_TRUE(e.sol.alerts & alert::kGnssMissing) << id << " t " << e.t_s;
    }
    if (sigma_first_m < 0.0) sigma_first_m = e.h_sigma_m();
  }
  ASSERT_GT(n, 10);
  f.inside_3sigma_fraction = static_cast<double>(inside) / n;
  const Epoch& end = r.at(t1_s - output_s);
  f.end_h_err_m = end.h_err_m();
  f.end_h_sigma_m = end.h_sigma_m();
  for (const Epoch& e : r.epochs) {
    if (e.t_s < t1_s) continue;
    if (e.sol.mode == FilterMode::kGnssAided && e.h_err_m() <= std::max(0.1, 2.0 * nominal_m)) {
      f.recovery_s = e.t_s - t1_s;
      break;
    }
  }
  report(id, strf("GNSS silent for %.0f s from t=%.0f s", dur_s, t0_s),
         describe(r.at(t0_s + dur_s / 2.0).sol) + strf("; after return %s", describe(r.at(t1_s + 30.0).sol).c_str()),
         strf("inside 3 sigma (per axis) %.1f %% of %d outage epochs, max horizontal error %.2f m, at end %.2f m "
              "(reported sigma_h %.3f m at +3 s, %.2f m at end), recovery to GNSS-aided and error <= %.3f m in %.1f s",
              100.0 * f.inside_3sigma_fraction, n, f.max_h_err_m, f.end_h_err_m, sigma_first_m, f.end_h_sigma_m,
              std::max(0.1, 2.0 * nominal_m), f.recovery_s));
  // The reported sigma grows while coasting (not monotonically: the Schuler oscillation and the heading
  // updates shape it), by far more than the error it must contain.
  EXPECT_GT(f.end_h_sigma_m, 10.0 * sigma_first_m) << id;
  EXPECT_TRUE(std::isfinite(f.end_h_sigma_m)) << id;
  EXPECT_GE(f.inside_3sigma_fraction, 0.95) << id;
  ASSERT_GE(f.recovery_s, 0.0) << id;
  EXPECT_LE(f.recovery_s, 30.0) << id;  // PERF-RELIABILITY F4: re-convergence within 30 s of GNSS return
  const NavSolution& fin = r.final_solution;
  EXPECT_EQ(fin.mode, FilterMode::kGnssAided) << id;
  EXPECT_EQ(fin.health.counters.pending_overflow, 0u) << id;
  EXPECT_EQ(fin.health.counters.covariance_repairs, 0u) << id;
  EXPECT_EQ(fin.health.counters.spoof_detections, 0u) << id;
  EXPECT_TRUE(fin.valid) << id;
}

TEST(GnssOutage, SixtySeconds) { check_outage("1/outage-60s", base_voyage(), kFaultS, 60.0, 0.1); }

const SimulatedVoyage& long_voyage() {
  static const SimulatedVoyage v = [] {
    SimulatorConfig sc = voyage_config(4500.0, 50.0, 9);
    sc.speed_log.enabled = true;  // an independent random stream: the other sensors' samples do not change
    sc.speed_log.rate_hz = 1.0;
    return simulate_voyage(sc);
  }();
  return v;
}

TEST(GnssOutage, TenMinutes) { check_outage("1/outage-600s", long_voyage(), 600.0, 600.0, 1.0); }

TEST(GnssOutage, SixtyMinutes) { check_outage("1/outage-3600s", long_voyage(), 600.0, 3600.0, 1.0); }

// The same outages with the speed log and hull constraints a ship has: velocity stays observed, the error
// grows ~linearly with the heading and log errors instead of with the free-inertial Schuler / gyro-bias terms.
TEST(GnssOutage, TenMinutesWithSpeedLog) {
  check_outage("1/outage-600s-speedlog", long_voyage(), 600.0, 600.0, 1.0, true);
}
TEST(GnssOutage, SixtyMinutesWithSpeedLog) {
  check_outage("1/outage-3600s-speedlog", long_voyage(), 600.0, 3600.0, 1.0, true);
}


// ---------------------------------------------------------------------------------------------------------
// Scenario 2: GNSS position jumps of 10 m, 100 m, 1 km, single epoch and held
// ---------------------------------------------------------------------------------------------------------
//
// Gate: chi-square on the 3-D position innovation at gnss.gate_probability_pos = 0.999 (threshold 16.27, i.e.
// ~4 sigma of S; with RTK sigmas of 2 / 5 cm S is a few cm, so even 10 m is > 100 sigma). Held: after
// gnss.reset_min_rejections = 5 rejections over gnss.reset_min_duration_s = 5 s the streak is "GNSS
// inconsistent"; a steady innovation (rate <= max(reset_max_innovation_rate_floor_mps = 0.1 m/s, 3 sigma_r),
// filters/innovation_rate.hpp) is a jump, and the default policy (kReset) resets to GNSS with the alert
// (PERF-RELIABILITY F2: alert within 10 s).

void check_single_jump(const char* id, double jump_m) {
  SimulatedVoyage v = base_voyage();
  int hits = 0;
  for (GnssFix& f : v.gnss) {
    if (std::fabs(rel_s(v, f.t_ns) - kFaultS) < 1e-6) {
      displace(f, Vector3d(jump_m * 0.6, jump_m * 0.8, 0.0));
      ++hits;
    }
  }
  ASSERT_EQ(hits, 1);
  const VoyageRun r = run_voyage(v, ekf_config_for(v.config));
  ASSERT_TRUE(r.all_finite());
  const Epoch& e = r.at(kFaultS);
  const double before_m = r.max_h_err(kFaultS - 100.0, kFaultS - 0.1);
  const double after_m = r.max_h_err(kFaultS, kFaultS + 10.0);
  report(id, strf("one fix displaced %.0f m horizontally at t=%.0f s", jump_m, kFaultS),
         describe(e.sol) + strf(" (test ratio %.3g); next epoch %s", e.sol.health.gnss_position.last_test_ratio,
                                describe(r.at(kFaultS + 0.5).sol).c_str()),
         strf("max horizontal error in the 10 s after %.4f m (before %.4f m), resets %llu", after_m, before_m,
              static_cast<unsigned long long>(r.final_solution.health.counters.gnss_resets)));
  EXPECT_TRUE(e.sol.alerts & alert::kGnssRejected);
  EXPECT_GT(e.sol.health.gnss_position.last_test_ratio, 1.0);
  EXPECT_EQ(e.sol.mode, FilterMode::kGnssAided);  // one lost fix does not change the mode
  EXPECT_FALSE(r.at(kFaultS + 0.5).sol.alerts & alert::kGnssRejected);
  // Not pulled: the error stays at the RTK-aided level (PERF-RELIABILITY F1 allows < 1 m; we see < 0.1 m).
  EXPECT_LT(after_m, 0.1);
  EXPECT_EQ(r.final_solution.health.counters.gnss_resets, 0u);
  EXPECT_EQ(r.final_solution.health.counters.spoof_detections, 0u);
}

TEST(GnssJump, SingleEpoch10m) { check_single_jump("2/jump-10m-single", 10.0); }
TEST(GnssJump, SingleEpoch100m) { check_single_jump("2/jump-100m-single", 100.0); }
TEST(GnssJump, SingleEpoch1km) { check_single_jump("2/jump-1km-single", 1000.0); }

void check_held_jump(const char* id, double jump_m) {
  SimulatedVoyage v = base_voyage();
  const Vector3d off_ned_m(jump_m * 0.6, jump_m * 0.8, 0.0);
  for (GnssFix& f : v.gnss) {
    if (rel_s(v, f.t_ns) >= kFaultS) displace(f, off_ned_m);
  }
  EkfConfig cfg = ekf_config_for(v.config);
  {
    const VoyageRun r = run_voyage(v, cfg);
    ASSERT_TRUE(r.all_finite());
    double t_alert = -1.0, t_reset = -1.0;
    for (const Epoch& e : r.epochs) {
      if (e.t_s < kFaultS) continue;
      if (t_alert < 0.0 && (e.sol.alerts & (alert::kGnssInconsistent | alert::kGnssReset))) t_alert = e.t_s;
      if (t_reset < 0.0 && e.sol.health.counters.gnss_resets > 0) t_reset = e.t_s;
    }
    ASSERT_GT(t_alert, 0.0) << id;
    ASSERT_GT(t_reset, 0.0) << id;
    // Before the reset the solution is not pulled; after it, it follows the relocated GNSS (estimate - truth
    // = the offset): the documented kReset behaviour, with the kGnssReset alert raised for 10 s.
    const double before_reset_m = r.max_h_err(kFaultS, t_reset - 0.2);
    const Vector3d err_end = r.epochs.back().err_ned_m;
    report(strf("%s-held-reset", id), strf("every fix from t=%.0f s displaced %.0f m", kFaultS, jump_m),
           strf("gnss_rejected, then gnss_inconsistent after %.1f s, reset to GNSS after %.1f s (%s); end %s",
                t_alert - kFaultS, t_reset - kFaultS, describe(r.at(t_reset + 1.0).sol).c_str(),
                describe(r.epochs.back().sol).c_str()),
           strf("max horizontal error before the reset %.4f m; after it the estimate follows the relocated GNSS: "
                "offset at end %.3f m (injected %.0f m)",
                before_reset_m, err_end.head<2>().norm(), jump_m));
    EXPECT_LE(t_alert - kFaultS, 10.0);  // IMO / PERF-RELIABILITY F2 integrity warning time
    EXPECT_LE(t_reset - kFaultS, 10.0);
    EXPECT_LT(before_reset_m, 0.5);      // 5 s of coasting on RTK-converged biases
    EXPECT_TRUE(r.at(t_reset + 1.0).sol.alerts & alert::kGnssReset);
    EXPECT_EQ(r.final_solution.health.counters.gnss_resets, 1u);
    EXPECT_EQ(r.final_solution.health.counters.spoof_detections, 0u);
    EXPECT_NEAR((err_end.head<2>() - off_ned_m.head<2>()).norm(), 0.0, 0.1);
    EXPECT_EQ(r.final_solution.mode, FilterMode::kGnssAided);
  }
  {
    // kCoast: never reset; the relocated fixes are rejected (alert raised) until the coasting covariance has
    // grown enough to contain them, then fused through the gate. Integrity while coasting: error / sigma.
    cfg.gnss.inconsistency_policy = filters::GnssInconsistencyPolicy::kCoast;
    const VoyageRun r = run_voyage(v, cfg);
    ASSERT_TRUE(r.all_finite());
    double readmitted = -1.0, worst_ratio = 0.0;
    for (const Epoch& e : r.epochs) {
      if (e.t_s <= kFaultS + 10.0) continue;
      if (readmitted < 0.0 && !(e.sol.alerts & alert::kGnssRejected)) readmitted = e.t_s;
      if (readmitted < 0.0) worst_ratio = std::max(worst_ratio, e.h_err_m() / e.h_sigma_m());
    }
    const double end_s = r.epochs.back().t_s;
    const double m_coast = r.max_h_err(kFaultS, readmitted > 0.0 ? readmitted : end_s);
    report(strf("%s-held-coast", id), strf("every fix from t=%.0f s displaced %.0f m, policy coast", kFaultS, jump_m),
           strf("%s at +10 s; relocated GNSS %s", describe(r.at(kFaultS + 10.0).sol).c_str(),
                readmitted > 0.0 ? strf("admitted through the gate after %.1f s", readmitted - kFaultS).c_str()
                                 : strf("still rejected at the end (+%.0f s)", end_s - kFaultS).c_str()),
           strf("max horizontal error while coasting %.2f m, max error / sigma_h %.2f", m_coast, worst_ratio));
    EXPECT_TRUE(r.at(kFaultS + 10.0).sol.alerts & alert::kGnssInconsistent);
    EXPECT_EQ(r.final_solution.health.counters.gnss_resets, 0u);
    EXPECT_LT(worst_ratio, 4.0);  // integrity: the error stays inside the reported bound while coasting
    EXPECT_LT(m_coast, jump_m);   // never pulled by the full jump while it is being rejected
  }
}

TEST(GnssJump, Held10m) { check_held_jump("2/jump-10m", 10.0); }
TEST(GnssJump, Held100m) { check_held_jump("2/jump-100m", 100.0); }
TEST(GnssJump, Held1km) { check_held_jump("2/jump-1km", 1000.0); }

// ---------------------------------------------------------------------------------------------------------
// Scenario 3: slow spoofing drags of 0.2, 1 and 5 m/s
// ---------------------------------------------------------------------------------------------------------
//
// The spoofer drags the reported position away at a constant rate from t = kFaultS to the end of the voyage
// and reports the matching Doppler velocity (a consistent, "smart" drag). What the engine is built to do
// (filters/error_state_ekf_impl.hpp, gnss_rejection_streak): the drag makes the position innovation grow at
// the drag rate, so it leaves the gate within a few epochs; after gnss.reset_min_rejections = 5 rejections
// spanning gnss.reset_min_duration_s = 5 s the streak is classified by the rate of change of the horizontal
// innovation over the last 5 s (filters/innovation_rate.hpp): faster than max(floor, factor x sigma_r) is a drag
// -> kGnssSpoofSuspected, GNSS not fused for gnss.spoof_hold_s = 60 s and never reset to. sigma_r is the
// predicted 1-sigma of that rate if the fix had only jumped (the INS's horizontal velocity sigma and the fixes'
// position noise differenced over the span); defaults: floor 0.1 m/s (2 x the RTK Doppler sigma of 0.05 m/s),
// factor 3 (false-alarm probability exp(-9) = 1.2e-4 per evaluated epoch, the 2-D Rayleigh tail).
//
// Detection-time bound: t_detect <= t_exit + reset_min_duration_s + one GNSS epoch (0.2 s), where t_exit, the
// time the innovation needs to leave the gate, is gate_radius / rate with gate_radius = sqrt(16.27) sqrt(S)
// ~ 4 * 3 cm = 0.12 m for RTK (the filter is pulled for at most the first epochs). For 1 and 5 m/s this is
// ~5.4 s, for 0.2 m/s ~6.2 s; the test asserts <= 10 s (the IMO integrity-warning time) as well. A drag slower
// than the floor (or than 3 sigma_r, e.g. right after an outage) cannot be told from a jump by this rule.

struct DragFigures {
  double t_first_rejection_s = -1.0;
  double t_inconsistent_s = -1.0;
  double t_spoof_s = -1.0;
  double t_reset_s = -1.0;
  double offset_at_alert_m = 0.0;   ///< spoofed offset accumulated when the first integrity alert came
  double max_err_before_alert_m = 0.0;
  double max_err_m = 0.0;           ///< over the drag
  double worst_ratio = 0.0;         ///< max error / sigma_h over the drag while not GNSS-aided
  double worst_unflagged_m = 0.0;   ///< max error of a GNSS-aided solution without an integrity alert
  double recovery_s = -1.0;         ///< after the release: GNSS-aided at the nominal error
};

/// Drags every fix in [kFaultS, kFaultS + drag_s) at rate_mps towards the north-east; the spoofer is then
/// switched off (the receiver tracks the true signals again).
DragFigures run_drag(const SimulatedVoyage& base, const EkfConfig& cfg, double rate_mps, double drag_s,
                     VoyageRun* out = nullptr) {
  SimulatedVoyage v = base;
  const Vector3d dir_ned(0.6, 0.8, 0.0);
  const double t_end = kFaultS + drag_s;
  for (GnssFix& f : v.gnss) {
    const double t = rel_s(v, f.t_ns);
    if (t >= kFaultS && t < t_end) displace(f, dir_ned * rate_mps * (t - kFaultS), dir_ned * rate_mps);
  }
  const VoyageRun r = run_voyage(v, cfg);
  EXPECT_TRUE(r.all_finite());
  const double nominal_m = r.max_h_err(kFaultS - 100.0, kFaultS);
  const std::uint32_t kIntegrity = alert::kGnssRejected | alert::kGnssInconsistent | alert::kGnssSpoofSuspected |
                                   alert::kGnssReset;
  DragFigures d;
  for (const Epoch& e : r.epochs) {
    if (e.t_s < kFaultS) continue;
    const double dt = e.t_s - kFaultS;
    if (d.t_first_rejection_s < 0.0 && (e.sol.alerts & alert::kGnssRejected)) d.t_first_rejection_s = dt;
    if (d.t_inconsistent_s < 0.0 && (e.sol.alerts & alert::kGnssInconsistent)) d.t_inconsistent_s = dt;
    if (d.t_spoof_s < 0.0 && (e.sol.alerts & alert::kGnssSpoofSuspected)) d.t_spoof_s = dt;
    if (d.t_reset_s < 0.0 && e.sol.health.counters.gnss_resets > 0) d.t_reset_s = dt;
    if (e.t_s > t_end) {
      if (d.recovery_s < 0.0 && e.sol.mode == FilterMode::kGnssAided &&
          r.max_h_err(e.t_s, e.t_s + 10.0) <= std::max(0.1, 2.0 * nominal_m)) {
        d.recovery_s = e.t_s - t_end;
      }
      continue;
    }
    const bool alerted = d.t_inconsistent_s >= 0.0 || d.t_spoof_s >= 0.0 || d.t_reset_s >= 0.0;
    if (!alerted) d.max_err_before_alert_m = std::max(d.max_err_before_alert_m, e.h_err_m());
    d.max_err_m = std::max(d.max_err_m, e.h_err_m());
    if (e.sol.mode != FilterMode::kGnssAided) d.worst_ratio = std::max(d.worst_ratio, e.h_err_m() / e.h_sigma_m());
    if (e.sol.mode == FilterMode::kGnssAided && !(e.sol.alerts & kIntegrity)) {
      d.worst_unflagged_m = std::max(d.worst_unflagged_m, e.h_err_m());
    }
  }
  double t_alert = 1e9;
  for (double t : {d.t_inconsistent_s, d.t_spoof_s, d.t_reset_s}) {
    if (t >= 0.0) t_alert = std::min(t_alert, t);
  }
  d.offset_at_alert_m = t_alert < 1e9 ? rate_mps * t_alert : -1.0;
  if (out) *out = r;
  return d;
}

// The drag lasts 50 s, shorter than gnss.spoof_hold_s = 60 s: the spoofer gives up (or is switched off) while
// the engine still holds GNSS out, so the hold-over re-admits true fixes. (A drag that outlasts the hold is the
// next test.)
constexpr double kDragS = 50.0;

void check_fast_drag(const char* id, double rate_mps) {
  const SimulatedVoyage& v = base_voyage();
  const EkfConfig cfg = ekf_config_for(v.config);
  VoyageRun r;
  const DragFigures d = run_drag(v, cfg, rate_mps, kDragS, &r);
  report(id, strf("fixes dragged at %.1f m/s (consistent Doppler) from t=%.0f s for %.0f s, then released", rate_mps,
                  kFaultS, kDragS),
         strf("first gnss_rejected +%.1f s, gnss_spoof_suspected +%.1f s (%s), resets %llu", d.t_first_rejection_s,
              d.t_spoof_s, describe(r.at(kFaultS + d.t_spoof_s + 1.0).sol).c_str(),
              static_cast<unsigned long long>(r.final_solution.health.counters.gnss_resets)),
         strf("detection time %.1f s (spoofed offset then %.1f m); max horizontal error during the drag %.2f m "
              "(spoofed offset reached %.0f m), max error / sigma_h while coasting %.2f; GNSS-aided at the nominal "
              "error %.1f s after the release",
              d.t_spoof_s, d.offset_at_alert_m, d.max_err_m, rate_mps * kDragS, d.worst_ratio, d.recovery_s));
  ASSERT_GE(d.t_first_rejection_s, 0.0);
  ASSERT_GE(d.t_spoof_s, 0.0) << id << ": the drag was never classified as spoofing";
  // The bound derived above: t_exit + 5 s + one epoch (<= the 10 s integrity time).
  const double t_exit_s = 0.12 / rate_mps + 0.4;
  EXPECT_LE(d.t_spoof_s, t_exit_s + cfg.gnss.reset_min_duration_s + 0.4) << id;
  EXPECT_LE(d.t_spoof_s, 10.0) << id;
  EXPECT_EQ(r.final_solution.health.counters.gnss_resets, 0u) << id;  // never reset onto the spoofed track
  EXPECT_EQ(r.final_solution.health.counters.spoof_detections, 1u) << id;
  EXPECT_LT(d.worst_ratio, 4.0) << id;               // integrity while coasting
  EXPECT_LT(d.max_err_before_alert_m, 0.5) << id;    // not pulled before the alert
  EXPECT_LT(d.max_err_m, 0.5 * rate_mps * kDragS + 10.0) << id;  // the coasting error, not the spoofer's offset
  ASSERT_GE(d.recovery_s, 0.0) << id;
  // Re-admitted at the end of the hold (spoof alert + 60 s), then converged within 30 s (PERF F4 re-convergence).
  EXPECT_LE(d.recovery_s, d.t_spoof_s + cfg.gnss.spoof_hold_s - kDragS + 30.0) << id;
}

TEST(GnssSpoofing, Drag1mps) { check_fast_drag("3/drag-1.0mps", 1.0); }
TEST(GnssSpoofing, Drag5mps) { check_fast_drag("3/drag-5.0mps", 5.0); }

TEST(GnssSpoofing, DragThatOutlastsTheHoldIsFollowedAfterItWithAnAlert) {
  // A 1 m/s drag that never stops. Documented behaviour (NOTE(ekf) in fuse_gnss_now): GNSS is held out for
  // spoof_hold_s after the classification; after the hold the engine cannot referee any more (it coasted for
  // 60 s) and re-admits GNSS: the streak that follows is handled by the policy (reset) and the solution follows
  // the spoofed track with the gnss_reset alert. What must hold: the hold is kept (never reset onto the drag
  // during it), the coasting stays consistent, and nothing is published unflagged while it is wrong by more
  // than the hold allows.
  const SimulatedVoyage& v = base_voyage();
  const EkfConfig cfg = ekf_config_for(v.config);
  const double drag_s = 600.0 - kFaultS;
  VoyageRun r;
  const DragFigures d = run_drag(v, cfg, 1.0, drag_s, &r);
  const double t_hold_end = kFaultS + d.t_spoof_s + cfg.gnss.spoof_hold_s;
  double t_reset = -1.0;
  for (const Epoch& e : r.epochs) {
    if (e.t_s >= kFaultS && e.sol.health.counters.gnss_resets > 0) {
      t_reset = e.t_s - kFaultS;
      break;
    }
  }
  double worst_ratio_hold = 0.0;
  for (const Epoch& e : r.epochs) {
    if (e.t_s > kFaultS + d.t_spoof_s && e.t_s < t_hold_end) {
      worst_ratio_hold = std::max(worst_ratio_hold, e.h_err_m() / e.h_sigma_m());
    }
  }
  report("3/drag-1.0mps-persistent", strf("fixes dragged at 1.0 m/s from t=%.0f s to the end (%.0f s)", kFaultS, drag_s),
         strf("gnss_spoof_suspected +%.1f s, GNSS held out until +%.1f s, first reset onto the drag +%.1f s; "
              "resets %llu, spoof detections %llu; end %s",
              d.t_spoof_s, t_hold_end - kFaultS, t_reset,
              static_cast<unsigned long long>(r.final_solution.health.counters.gnss_resets),
              static_cast<unsigned long long>(r.final_solution.health.counters.spoof_detections),
              describe(r.final_solution).c_str()),
         strf("max error / sigma_h during the hold %.2f; max error %.1f m; max error of an unflagged GNSS-aided "
              "solution %.1f m (spoofed offset at the end %.0f m)",
              worst_ratio_hold, d.max_err_m, d.worst_unflagged_m, drag_s));
  ASSERT_GE(d.t_spoof_s, 0.0);
  EXPECT_LE(d.t_spoof_s, 10.0);
  EXPECT_LT(worst_ratio_hold, 4.0);
  ASSERT_GE(t_reset, 0.0);
  EXPECT_GE(t_reset + kFaultS, t_hold_end - 0.3);  // never reset onto the drag during the hold
  EXPECT_EQ(r.final_solution.health.counters.spoof_detections, 1u);  // latched once, not again and again
}

// 0.2 m/s with the defaults. Before the statistical rule (floor 0.3 m/s, factor 0) this drag was below the
// floor: classified as a jump, reset onto after 5.4 s and then followed unflagged. Now the floor is 0.1 m/s and
// the sigma-scaled term is ~3 x 0.01 m/s while GNSS-aided (horizontal velocity sigma 0.006 m/s, printed), so
// 0.2 m/s is a drag. Guards with the same
// defaults: a held 10 m jump is still a jump (reset, no spoofing alarm), also when it comes in the port turn
// (the INS velocity error is largest there) and on a rough sea, and a 60 s outage still recovers without an
// alarm (after the coast sigma_r is large and the post-outage innovation is fused or reset).
TEST(GnssSpoofing, Drag0p2mpsIsDetectedWithTheDefaults) {
  const SimulatedVoyage& v = base_voyage();
  const EkfConfig cfg = ekf_config_for(v.config);
  {
    VoyageRun r;
    const DragFigures d = run_drag(v, cfg, 0.2, kDragS, &r);
    report("3/drag-0.2mps",
           strf("fixes dragged at 0.2 m/s (consistent Doppler) from t=%.0f s for %.0f s, then released", kFaultS, kDragS),
           strf("first gnss_rejected +%.1f s, gnss_spoof_suspected +%.1f s (%s), resets %llu", d.t_first_rejection_s,
                d.t_spoof_s, describe(r.at(kFaultS + d.t_spoof_s + 1.0).sol).c_str(),
                static_cast<unsigned long long>(r.final_solution.health.counters.gnss_resets)),
           strf("detection time %.1f s (spoofed offset then %.2f m), max error before it %.3f m, max error during the "
                "drag %.2f m (spoofed offset reached %.0f m), max error / sigma_h while coasting %.2f, GNSS-aided at "
                "the nominal error %.1f s after the release; horizontal velocity sigma before the drag %.4f m/s",
                d.t_spoof_s, d.offset_at_alert_m, d.max_err_before_alert_m, d.max_err_m, 0.2 * kDragS, d.worst_ratio,
                d.recovery_s, r.at(kFaultS - 0.2).sol.sigma_vel_ned_mps.head<2>().norm()));
    ASSERT_GE(d.t_spoof_s, 0.0) << "the 0.2 m/s drag was not classified as spoofing";
    // The bound derived above: t_exit (0.12 m / 0.2 m/s + 0.4 s) + 5 s + one epoch.
    EXPECT_LE(d.t_spoof_s, 0.12 / 0.2 + 0.4 + cfg.gnss.reset_min_duration_s + 0.4);
    EXPECT_LE(d.t_spoof_s, 10.0);
    EXPECT_EQ(r.final_solution.health.counters.gnss_resets, 0u);  // never reset onto the spoofed track
    EXPECT_EQ(r.final_solution.health.counters.spoof_detections, 1u);
    EXPECT_LT(d.max_err_before_alert_m, 0.1);
    EXPECT_LT(d.worst_ratio, 4.0);
    // The coasting error over the hold (60 s of this IMU: ~10 m, as for 1 and 5 m/s), the same bound as there;
    // here it is about the spoofed offset itself (10 m), but flagged and inside its sigma (worst_ratio).
    EXPECT_LT(d.max_err_m, 0.5 * 0.2 * kDragS + 10.0);
    ASSERT_GE(d.recovery_s, 0.0);
  }
  {
    // The drag that never stops: held out for the hold; afterwards the INS (60 s of coasting) is no referee and
    // GNSS is re-admitted (through the gate or by a reset), as for 1 m/s (DragThatOutlastsTheHold...): the
    // documented limit of any drag that outlasts spoof_hold_s.
    VoyageRun r;
    const DragFigures d = run_drag(v, cfg, 0.2, 600.0 - kFaultS, &r);
    report("3/drag-0.2mps-persistent", strf("fixes dragged at 0.2 m/s from t=%.0f s to the end", kFaultS),
           strf("gnss_spoof_suspected +%.1f s, first reset +%.1f s (-1: none); resets %llu, spoof detections %llu",
                d.t_spoof_s, d.t_reset_s, static_cast<unsigned long long>(r.final_solution.health.counters.gnss_resets),
                static_cast<unsigned long long>(r.final_solution.health.counters.spoof_detections)),
           strf("max error / sigma_h while coasting %.2f; max error of an unflagged GNSS-aided solution %.1f m "
                "(spoofed offset at the end %.0f m)",
                d.worst_ratio, d.worst_unflagged_m, 0.2 * (600.0 - kFaultS)));
    ASSERT_GE(d.t_spoof_s, 0.0);
    EXPECT_LE(d.t_spoof_s, 10.0);
    if (d.t_reset_s >= 0.0) {  // never reset onto the drag during the hold
      EXPECT_GE(d.t_reset_s, d.t_spoof_s + cfg.gnss.spoof_hold_s - 0.3);
    }
    EXPECT_LT(d.worst_ratio, 4.0);
    EXPECT_EQ(r.final_solution.health.counters.spoof_detections, 1u);
  }
}

/// A held 10 m jump at t0_s on v: still a jump for the default rule (one reset, no spoofing alarm).
void check_held_jump_is_not_spoofing(const char* id, const SimulatedVoyage& base, double t0_s) {
  SimulatedVoyage j = base;
  for (GnssFix& f : j.gnss) {
    if (rel_s(j, f.t_ns) >= t0_s) displace(f, Vector3d(6.0, 8.0, 0.0));
  }
  const VoyageRun r = run_voyage(j, ekf_config_for(j.config));
  ASSERT_TRUE(r.all_finite()) << id;
  bool spoof_seen = false;
  for (const Epoch& e : r.epochs) spoof_seen = spoof_seen || (e.sol.alerts & alert::kGnssSpoofSuspected);
  const filters::FilterCounters& c = r.final_solution.health.counters;
  report(id, strf("every fix from t=%.0f s displaced 10 m (held jump)", t0_s),
         strf("resets %llu, spoof detections %llu, gnss_spoof_suspected seen: %s; end %s",
              static_cast<unsigned long long>(c.gnss_resets), static_cast<unsigned long long>(c.spoof_detections),
              spoof_seen ? "yes" : "no", describe(r.final_solution).c_str()),
         strf("max horizontal error from 30 s after the jump %.3f m (against the displaced fixes: offset 10 m)",
              r.max_h_err(t0_s + 30.0, 1e9)));
  EXPECT_EQ(c.gnss_resets, 1u) << id;
  EXPECT_EQ(c.spoof_detections, 0u) << id;
  EXPECT_FALSE(spoof_seen) << id;
}

/// A voyage with a rough sea: roll 15 deg, pitch 5 deg, yaw 2 deg, heave 2 m (the defaults: 3 / 1 / 0.5 deg,
/// 0.5 m), wave periods 5-15 s.
const SimulatedVoyage& rough_voyage() {
  static const SimulatedVoyage v = [] {
    SimulatorConfig sc = voyage_config(600.0, 50.0, 7);
    sc.sea.components = 4;
    sc.sea.roll_amplitude_rad = 15.0 * kD;
    sc.sea.pitch_amplitude_rad = 5.0 * kD;
    sc.sea.yaw_amplitude_rad = 2.0 * kD;
    sc.sea.heave_amplitude_m = 2.0;
    return simulate_voyage(sc);
  }();
  return v;
}

TEST(GnssSpoofing, HeldJumpInTheTurnAndOnARoughSeaIsNoSpoofingAlarm) {
  check_held_jump_is_not_spoofing("3/guard-jump-10m", base_voyage(), kFaultS);
  check_held_jump_is_not_spoofing("3/guard-jump-10m-in-turn", base_voyage(), 470.0);
  check_held_jump_is_not_spoofing("3/guard-jump-10m-rough-sea", rough_voyage(), kFaultS);
}

TEST(GnssSpoofing, NoFalseSpoofingAlarmOnCleanVoyages) {
  // Clean voyages with the default rule: the base voyage (its port turn of 65 deg), the rough sea, three more
  // seeds, and a 60 s outage on the base voyage: never a gnss_spoof_suspected, never a reset.
  std::vector<std::pair<std::string, SimulatedVoyage>> cases;
  cases.emplace_back("base", base_voyage());
  cases.emplace_back("rough-sea", rough_voyage());
  for (std::uint64_t seed : {11u, 12u, 13u}) cases.emplace_back(strf("seed-%llu", static_cast<unsigned long long>(seed)),
                                                                 simulate_voyage(voyage_config(600.0, 50.0, seed)));
  SimulatedVoyage o = base_voyage();
  o.gnss.erase(std::remove_if(o.gnss.begin(), o.gnss.end(),
                              [&](const GnssFix& f) {
                                const double t = rel_s(o, f.t_ns);
                                return t >= kFaultS && t < kFaultS + 60.0;
                              }),
               o.gnss.end());
  cases.emplace_back("outage-60s", o);
  std::string summary;
  for (const auto& [name, v] : cases) {
    const VoyageRun r = run_voyage(v, ekf_config_for(v.config));
    ASSERT_TRUE(r.all_finite()) << name;
    bool spoof_seen = false;
    for (const Epoch& e : r.epochs) spoof_seen = spoof_seen || (e.sol.alerts & alert::kGnssSpoofSuspected);
    const filters::HealthReport& h = r.final_solution.health;
    summary += strf("%s%s: gate rejections %llu, resets %llu, spoof %llu", summary.empty() ? "" : "; ", name.c_str(),
                    static_cast<unsigned long long>(h.gnss_position.rejected_gate),
                    static_cast<unsigned long long>(h.counters.gnss_resets),
                    static_cast<unsigned long long>(h.counters.spoof_detections));
    EXPECT_FALSE(spoof_seen) << name;
    EXPECT_EQ(h.counters.spoof_detections, 0u) << name;
    if (name != "outage-60s") {  // the outage may end in a reset
      EXPECT_EQ(h.counters.gnss_resets, 0u) << name;
    }
    EXPECT_EQ(r.final_solution.mode, FilterMode::kGnssAided) << name;
  }
  report("3/no-false-alarm", "clean 600 s voyages: base (65 deg port turn), rough sea, seeds 11-13; 60 s outage",
         "default jump-or-drag rule, never gnss_spoof_suspected", summary);
}

}  // namespace
}  // namespace shipnav::reliability

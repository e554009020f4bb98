#pragma once
/// @file
/// @brief The closed-loop INS/GNSS/gyrocompass error-state EKF (15 states, or 21 with scale factors).
///
/// Structure (Groves 2nd ed. chapter 14, loosely coupled, closed loop; Titterton & Weston 2nd ed. ch. 12):
/// - the nominal state is propagated by nav/strapdown (IncrementBuilder + strapdown_step) at IMU rate, with
///   the IMU corrected by the estimated biases / scale factors;
/// - the error covariance P is propagated with Phi, Qd from filters/process_model over
///   `covariance_interval_s` (the F quantities are integrated over the IMU steps of the interval) and always
///   brought to the measurement time before an update;
/// - measurements are fused at their own timestamps: a measurement that falls inside an IMU interval splits
///   it (the rate or increment sample is interpolated at the measurement time), so no fixed rate is assumed;
/// - update: chi-square gate, Kalman gain, Joseph-form covariance update (expanded, exact for any gain:
///   (I-KH)P(I-KH)' + KRK' = P - KU' - UK' + KSK', U = PH'), symmetrisation, a positive-definiteness guard
///   that restores P and counts instead of crashing, then injection of dx into the nominal state (closed loop:
///   dx is reset to zero; the attitude-reset Jacobian I - [dpsi/2 x] is neglected, a second-order effect).
///
/// Thread safety: an instance is not shared between threads, but instances are independent (no globals or
/// mutable statics), so many filters may run in parallel threads. Results are deterministic.
#include <Eigen/Core>
#include <array>
#include <memory>
#include <variant>
#include <vector>

#include "filters/ekf_config.hpp"
#include "filters/error_state.hpp"
#include "filters/health.hpp"
#include "filters/measurements/height.hpp"
#include "filters/measurements/measurement.hpp"
#include "filters/nav_solution.hpp"
#include "filters/process_model.hpp"
#include "nav/samples.hpp"
#include "nav/strapdown.hpp"

namespace shipnav::filters {

/// Outcome of one measurement update (for tests and diagnostics).
enum class UpdateResult : std::uint8_t {
  kFused,
  kRejectedGate,
  kRejectedNumerical,  ///< S not positive definite, or P would lose definiteness (restored)
  kRejectedInvalid,
  kNotUsed,            ///< disabled, not configured, or stale
};

/// Layout-independent interface of the filter (what app/Engine and replay use).
class NavFilter {
 public:
  virtual ~NavFilter() = default;

  /// Initialise at x0.kin.t_ns with the configured initial sigmas (EkfConfig::initial).
  virtual void initialize(const NavState& x0) = 0;
  /// Initialise with explicit initial sigmas (diagonal P).
  virtual void initialize(const NavState& x0, const InitialSigmas& sigmas) = 0;
  virtual bool initialized() const = 0;
  /// Seed the biases and their 6x6 covariance (order gyro x y z, accel x y z) from an initializer; the
  /// cross-covariance with the other states is cleared.
  virtual void seed_biases(const Eigen::Vector3d& gyro_bias_radps, const Eigen::Vector3d& accel_bias_mps2,
                           const Eigen::Matrix<double, 6, 6>& P_bias) = 0;
  /// Hold the gyro and/or accel bias at its current value: zero covariance, zero process noise, zero gain.
  virtual void set_bias_freeze(bool freeze_gyro, bool freeze_accel) = 0;

  /// Inputs. Samples must come in time order per source; an IMU sample drives the time. A measurement is
  /// queued until the IMU reaches its timestamp, then fused at that instant.
  virtual void push(const ImuSample& s) = 0;
  virtual void push(const GnssFix& fix) = 0;
  virtual void push(const HeadingSample& h) = 0;
  virtual void push(const SpeedLogSample& s) = 0;
  virtual void push(const HeightSample& s) = 0;
  /// Fuse every queued measurement now (at the current filter time, if within sanity.late_tolerance_s, else
  /// they are rejected as late and counted). Call at the end of a replay.
  virtual void flush() = 0;

  virtual TimeNs time_ns() const = 0;
  virtual int num_states() const = 0;
  virtual const NominalState& nominal() const = 0;
  /// Copy of P (num_states x num_states). Not for the hot path.
  virtual Eigen::MatrixXd covariance_copy() const = 0;
  virtual NavSolution solution() const = 0;
  /// The solution extrapolated to t_ns > time_ns() without IMU data (constant velocity, P coasted over the
  /// interval with the IMU noise model), alert imu_missing, valid false. For publishing while the IMU is silent
  /// or its samples are unusable; the filter itself is not changed.
  virtual NavSolution coasted_solution(TimeNs t_ns) const = 0;
  virtual HealthReport health() const = 0;
  virtual const EkfConfig& config() const = 0;
};

/// A 15- or 21-state filter as chosen by cfg.estimate_scale_factors. Throws std::invalid_argument with
/// cfg.validate()'s message when the config is invalid.
std::unique_ptr<NavFilter> make_nav_filter(const EkfConfig& cfg);

/// Short history of the yaw of the nominal state, for measurements that lag (gyrocompass latency). Stores
/// yaw minus the accumulated closed-loop yaw corrections, so corrections applied after an entry was written
/// also apply to it (O(1) per correction).
class YawHistory {
 public:
  static constexpr int kCapacity = 2048;
  void clear();
  void push(TimeNs t_ns, double yaw_rad);
  /// Shift every stored yaw by d (a closed-loop correction).
  void add_correction(double d_rad) { offset_ += d_rad; }
  /// Yaw at t (linear interpolation, wrap-aware); false when t is outside the stored span.
  bool at(TimeNs t_ns, double& yaw_rad) const;

 private:
  struct Entry {
    TimeNs t_ns;
    double yaw_rad;  ///< minus offset_ at the time of writing
  };
  std::array<Entry, kCapacity> buf_{};
  int head_ = 0;   ///< next write position
  int size_ = 0;
  double offset_ = 0.0;
};

template <int N>
class ErrorStateEkf final : public NavFilter {
 public:
  using Layout = StateLayout<N>;
  using Vec = ErrorVector<N>;
  using Mat = CovarianceMatrix<N>;

  explicit ErrorStateEkf(const EkfConfig& cfg);

  void initialize(const NavState& x0) override;
  void initialize(const NavState& x0, const InitialSigmas& sigmas) override;
  /// Initialise with a full initial covariance.
  void initialize(const NavState& x0, const Mat& P0);
  bool initialized() const override { return initialized_; }
  void seed_biases(const Eigen::Vector3d& gyro_bias_radps, const Eigen::Vector3d& accel_bias_mps2,
                   const Eigen::Matrix<double, 6, 6>& P_bias) override;
  void set_bias_freeze(bool freeze_gyro, bool freeze_accel) override;

  void push(const ImuSample& s) override;
  void push(const GnssFix& fix) override;
  void push(const HeadingSample& h) override;
  void push(const SpeedLogSample& s) override;
  void push(const HeightSample& s) override;
  void flush() override;

  TimeNs time_ns() const override { return x_.kin.t_ns; }
  int num_states() const override { return N; }
  const NominalState& nominal() const override { return x_; }
  Eigen::MatrixXd covariance_copy() const override { return P_; }
  NavSolution solution() const override;
  NavSolution coasted_solution(TimeNs t_ns) const override;
  HealthReport health() const override;
  const EkfConfig& config() const override { return cfg_; }

  // ---- Lower-level access (tests, benchmarks, the initialization framework) ----
  const Mat& covariance() const { return P_; }
  void set_covariance(const Mat& P);
  /// Replace the nominal state (keeps P and the time base).
  void set_nominal(const NominalState& x) { x_ = x; }
  /// Propagate P over the accumulated interval now (no-op when nothing accumulated).
  void propagate_covariance();
  /// Fuse a measurement at the current filter time, without any time handling (the caller guarantees the
  /// state is at the measurement time). Input sanity and the per-aid counters apply as in push().
  UpdateResult fuse_gnss_now(const GnssFix& fix);
  UpdateResult fuse_heading_now(const HeadingSample& h);
  UpdateResult fuse_speed_log_now(const SpeedLogSample& s);
  UpdateResult fuse_height_now(const HeightSample& s);
  UpdateResult fuse_hull_constraints_now();
  /// Generic gated Joseph update with an arbitrary model (left N columns of H used).
  template <int M>
  UpdateResult update(const MeasurementModel<M>& m, double gate_threshold, AidStatus& status, TimeNs t_ns);
  /// The raw gyro rate of the last IMU step [rad/s] (used by the lever-arm velocity models).
  const Eigen::Vector3d& last_gyro_raw() const { return last_gyro_raw_; }

 private:
  using Pending = std::variant<GnssFix, HeadingSample, SpeedLogSample, HeightSample>;
  static TimeNs pending_time(const Pending& p);

  void reset_runtime_state();
  void prime(const ImuSample& s);
  void mechanize(const ImuSample& s);
  void coast_over_gap(TimeNs t_end);
  /// Phi and Qd of one of `steps` coasting steps over T seconds (unaccelerated linearisation at the current
  /// state, the cached gravity gradient): used by coast_over_gap and coasted_solution.
  void coast_transition(double T, Mat& F, Mat& Qc, Mat& Phi, Mat& Qd, int& steps) const;
  void enqueue(const Pending& p, AidStatus& st);
  bool push_time_ok(TimeNs t_ns, TimeNs& last_ns, AidStatus& st);
  void process_pending_up_to(TimeNs t_ns);
  void fuse_pending(const Pending& p);
  void apply_freeze();
  bool covariance_diagonal_ok() const;
  void periodic_pd_check();
  const Eigen::Matrix3d& gravity_gradient();
  UpdateResult fuse_gnss_position(const GnssFix& fix);
  UpdateResult fuse_gnss_velocity(const GnssFix& fix);
  void gnss_rejection_streak(const GnssFix& fix, const Eigen::Vector3d& innovation);
  void reset_to_gnss(const GnssFix& fix);
  /// GNSS has been fused for at least gnss.spoof_min_aided_s since initialization (or since a spoof hold ended).
  bool gnss_established(TimeNs t_ns) const;
  /// The INS itself is suspect: an IMU sample was rejected, or an IMU gap or failure happened, within the
  /// last kAlertEventHoldS (the alert hold). A GNSS inconsistency then is taken as the INS's fault.
  bool ins_suspect() const;
  Eigen::Vector3d gnss_sigma(const GnssFix& fix) const;
  bool gnss_fix_sane(const GnssFix& fix) const;
  void mark_event(TimeNs& when) { when = x_.kin.t_ns; }
  bool recent(TimeNs when) const;
  std::uint32_t current_alerts() const;
  FilterMode current_mode() const;

  EkfConfig cfg_;
  // Gate thresholds (chi-square quantiles), precomputed.
  double gate_pos2_ = 0.0, gate_pos3_ = 0.0, gate_vel2_ = 0.0, gate_vel3_ = 0.0, gate_heading_ = 0.0;
  double gate_log1_ = 0.0, gate_log2_ = 0.0, gate_hull1_ = 0.0, gate_hull2_ = 0.0, gate_height_ = 0.0;

  bool initialized_ = false;
  bool freeze_gyro_ = false;
  bool freeze_accel_ = false;
  NominalState x_;
  Mat P_ = Mat::Zero();
  Mat P_prior_ = Mat::Zero();  // scratch for the definiteness guard
  Mat F_ = Mat::Zero(), Qc_ = Mat::Zero(), Phi_ = Mat::Zero(), Qd_ = Mat::Zero(), tmp_ = Mat::Zero();

  IncrementBuilder builder_;
  LinearizationAccumulator acc_;
  LinearizationPoint last_lp_;
  bool have_last_lp_ = false;
  Eigen::Matrix3d grav_grad_ = Eigen::Matrix3d::Zero();
  Geodetic grav_grad_pos_{1e9, 0.0, 1e9};
  bool have_prev_ = false;
  ImuSample prev_;
  Eigen::Vector3d last_gyro_raw_ = Eigen::Vector3d::Zero();
  YawHistory yaw_history_;
  std::vector<Pending> pending_;
  TimeNs init_time_ns_ = 0;
  TimeNs last_push_gnss_ns_ = kNever, last_push_heading_ns_ = kNever, last_push_log_ns_ = kNever;
  TimeNs last_push_height_ns_ = kNever;
  TimeNs next_pd_check_ns_ = 0;
  TimeNs next_hull_ns_ = 0;

  // Health.
  HealthReport health_;
  TimeNs ev_imu_rejected_ = kNever, ev_imu_gap_ = kNever, ev_imu_failure_ = kNever;
  TimeNs ev_cov_repair_ = kNever, ev_gnss_reset_ = kNever, ev_meas_invalid_ = kNever;
  TimeNs ev_imu_saturated_ = kNever;
  bool gnss_inconsistent_ = false;
  bool gnss_spoof_suspected_ = false;
  TimeNs gnss_aided_since_ns_ = kNever;  ///< first fused GNSS position since initialization
  bool heading_stale_ = false;
  double last_heading_value_ = 0.0;
  TimeNs heading_same_since_ns_ = kNever;
  // GNSS rejection streak (recovery / spoofing logic): recent (t, horizontal innovation) of the streak.
  struct StreakEntry {
    TimeNs t_ns;
    Eigen::Vector2d innovation_ne;
    Eigen::Vector2d sigma_ne;  ///< the fix's horizontal position sigma (R) [m]
  };
  static constexpr int kStreakCapacity = 256;
  std::array<StreakEntry, kStreakCapacity> streak_{};
  int streak_head_ = 0;
  int streak_size_ = 0;
  TimeNs streak_start_ns_ = kNever;
  bool streak_spoof_counted_ = false;
  TimeNs spoof_latch_until_ns_ = kNever;  ///< GNSS not fused before this (suspected spoofing)
};

extern template class ErrorStateEkf<kNumBaseStates>;
extern template class ErrorStateEkf<kNumScaleStates>;

}  // namespace shipnav::filters

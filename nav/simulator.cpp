#include "nav/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "nav/earth.hpp"
#include "nav/rotation.hpp"
#include "nav/sim_random.hpp"
#include "nav/sim_sensors.hpp"
#include "nav/sim_ship_motion.hpp"

namespace shipnav {

namespace {

// ------------------------------------------------------------------------------------------------------------
// Validation limits (documented in simulator.hpp next to the fields).
constexpr double kImuRateMin_hz = 1.0;
constexpr double kImuRateMax_hz = 1000.0;
constexpr double kGnssRateMin_hz = 0.1;
constexpr double kGnssRateMax_hz = 20.0;
constexpr double kAidRateMin_hz = 0.1;  // heading, speed log
constexpr double kAidRateMax_hz = 50.0;
constexpr double kMaxImuSamples = 5e7;  // 64 B per ImuSample -> 3.2 GB; beyond that the run is a mistake
constexpr double kMaxLat_rad = 89.0 * rot::kDegToRad;
constexpr double kMaxSpeed_mps = 50.0;
constexpr double kMaxRollAmp_rad = 45.0 * rot::kDegToRad;
constexpr double kMaxPitchAmp_rad = 30.0 * rot::kDegToRad;
constexpr double kMaxYawAmp_rad = 30.0 * rot::kDegToRad;
constexpr double kMaxHeaveAmp_m = 20.0;
constexpr int kMaxWaveComponents = 64;
constexpr double kMaxHeadingLatency_s = 10.0;

/// Collects problems, each naming its field.
class Checker {
 public:
  void add(const std::string& field, double value, const std::string& what) {
    std::ostringstream os;
    os.precision(10);
    os << field << " = " << value << " " << what;
    problems_.push_back(os.str());
  }
  void add_text(const std::string& text) { problems_.push_back(text); }

  void finite(const std::string& f, double v) {
    if (!std::isfinite(v)) add(f, v, "must be finite");
  }
  void positive(const std::string& f, double v, const char* unit) {
    if (!(std::isfinite(v) && v > 0.0)) add(f, v, std::string("must be > 0 ") + unit);
  }
  void non_negative(const std::string& f, double v, const char* unit) {
    if (!(std::isfinite(v) && v >= 0.0)) add(f, v, std::string("must be >= 0 ") + unit);
  }
  void in_range(const std::string& f, double v, double lo, double hi, const char* unit) {
    if (!(std::isfinite(v) && v >= lo && v <= hi)) {
      std::ostringstream os;
      os.precision(10);
      os << "must be in [" << lo << ", " << hi << "] " << unit;
      add(f, v, os.str());
    }
  }
  void finite3(const std::string& f, const Eigen::Vector3d& v) {
    for (int i = 0; i < 3; ++i) finite(f + "[" + std::to_string(i) + "]", v[i]);
  }
  void non_negative3(const std::string& f, const Eigen::Vector3d& v, const char* unit) {
    for (int i = 0; i < 3; ++i) non_negative(f + "[" + std::to_string(i) + "]", v[i], unit);
  }
  void outages(const std::string& f, const std::vector<OutageWindow>& w, double duration_s) {
    double prev_end = 0.0;
    for (std::size_t i = 0; i < w.size(); ++i) {
      const std::string fi = f + "[" + std::to_string(i) + "]";
      if (!(std::isfinite(w[i].start_s) && w[i].start_s >= 0.0)) add(fi + ".start_s", w[i].start_s, "must be >= 0 s");
      if (!(std::isfinite(w[i].end_s) && w[i].end_s > w[i].start_s)) {
        add(fi + ".end_s", w[i].end_s, "must be > start_s");
      } else if (w[i].end_s > duration_s) {
        add(fi + ".end_s", w[i].end_s, "must be <= duration_s");
      }
      if (i > 0 && w[i].start_s < prev_end) {
        add(fi + ".start_s", w[i].start_s, "must be >= the end of the previous window (windows ordered, disjoint)");
      }
      prev_end = w[i].end_s;
    }
  }

  std::string joined() const {
    std::string s;
    for (const std::string& p : problems_) {
      if (!s.empty()) s += "; ";
      s += p;
    }
    return s;
  }

 private:
  std::vector<std::string> problems_;
};

bool in_outage(const std::vector<OutageWindow>& w, double t_s) {
  for (const OutageWindow& o : w) {
    if (t_s >= o.start_s && t_s < o.end_s) return true;
  }
  return false;
}

/// Sample instants of a sensor at rate_hz from the start: start + round(j * 1e9 / rate) ns, up to end_ns.
std::vector<TimeNs> schedule(TimeNs start_ns, TimeNs end_ns, double rate_hz) {
  std::vector<TimeNs> t;
  const double period_ns = 1e9 / rate_hz;
  for (long long j = 0;; ++j) {
    const TimeNs tj = start_ns + static_cast<TimeNs>(std::llround(static_cast<double>(j) * period_ns));
    if (tj > end_ns) break;
    t.push_back(tj);
  }
  return t;
}

/// 3-point Gauss-Legendre nodes on [-1, 1] and weights (Abramowitz & Stegun, Table 25.4).
constexpr double kGl3Node = 0.7745966692414834;  // sqrt(3/5)
constexpr double kGl3WeightOuter = 5.0 / 9.0;
constexpr double kGl3WeightCentre = 8.0 / 9.0;

}  // namespace

// ------------------------------------------------------------------------------------------------------------
std::string validate(const SimulatorConfig& cfg) {
  Checker c;
  c.positive("duration_s", cfg.duration_s, "s");
  c.in_range("imu.rate_hz", cfg.imu.rate_hz, kImuRateMin_hz, kImuRateMax_hz, "Hz");
  const bool times_ok = std::isfinite(cfg.duration_s) && cfg.duration_s > 0.0 && std::isfinite(cfg.imu.rate_hz) &&
                        cfg.imu.rate_hz >= kImuRateMin_hz && cfg.imu.rate_hz <= kImuRateMax_hz;
  if (times_ok) {
    const double n = cfg.duration_s * cfg.imu.rate_hz;
    if (n < 1.0 - 1e-9) c.add("duration_s", cfg.duration_s, "must cover at least one IMU interval (1 / imu.rate_hz)");
    if (n > kMaxImuSamples) c.add("duration_s", cfg.duration_s, "gives more than 5e7 IMU samples (duration_s * imu.rate_hz)");
  }
  if (!(std::isfinite(cfg.truth_rate_hz) && cfg.truth_rate_hz > 0.0)) {
    c.add("truth_rate_hz", cfg.truth_rate_hz, "must be > 0 Hz");
  } else if (times_ok) {
    const double ratio = cfg.imu.rate_hz / cfg.truth_rate_hz;
    if (ratio < 1.0 - 1e-12 || std::abs(ratio - std::round(ratio)) > 1e-9 * ratio) {
      c.add("truth_rate_hz", cfg.truth_rate_hz, "must divide imu.rate_hz (imu.rate_hz / truth_rate_hz an integer >= 1)");
    }
  }

  // Voyage
  const VoyageProfile& v = cfg.voyage;
  c.in_range("voyage.start.lat_rad", v.start.lat_rad, -kMaxLat_rad, kMaxLat_rad, "rad (|lat| <= 89 deg)");
  c.finite("voyage.start.lon_rad", v.start.lon_rad);
  c.in_range("voyage.start.h_m", v.start.h_m, -1.0e4, 1.0e4, "m");
  c.finite("voyage.start_heading_rad", v.start_heading_rad);
  c.in_range("voyage.start_speed_mps", v.start_speed_mps, 0.0, kMaxSpeed_mps, "m/s");
  c.positive("voyage.max_accel_mps2", v.max_accel_mps2, "m/s^2");
  c.positive("voyage.max_turn_rate_radps", v.max_turn_rate_radps, "rad/s");
  c.positive("voyage.accel_ramp_s", v.accel_ramp_s, "s");
  c.positive("voyage.turn_ramp_s", v.turn_ramp_s, "s");
  const bool limits_ok = std::isfinite(v.max_accel_mps2) && v.max_accel_mps2 > 0.0 &&
                         std::isfinite(v.max_turn_rate_radps) && v.max_turn_rate_radps > 0.0 &&
                         std::isfinite(v.accel_ramp_s) && v.accel_ramp_s > 0.0 && std::isfinite(v.turn_ramp_s) &&
                         v.turn_ramp_s > 0.0 && std::isfinite(v.start_speed_mps);
  double speed = v.start_speed_mps;
  for (std::size_t i = 0; i < v.legs.size(); ++i) {
    const VoyageLeg& leg = v.legs[i];
    const std::string f = "voyage.legs[" + std::to_string(i) + "]";
    const bool dur_ok = std::isfinite(leg.duration_s) && leg.duration_s > 0.0;
    const bool spd_ok = std::isfinite(leg.speed_mps) && leg.speed_mps >= 0.0 && leg.speed_mps <= kMaxSpeed_mps;
    const bool hdg_ok = std::isfinite(leg.heading_change_rad);
    if (!dur_ok) c.add(f + ".duration_s", leg.duration_s, "must be > 0 s");
    if (!spd_ok) c.add(f + ".speed_mps", leg.speed_mps, "must be in [0, 50] m/s");
    if (!hdg_ok) c.add(f + ".heading_change_rad", leg.heading_change_rad, "must be finite");
    if (dur_ok && spd_ok && hdg_ok && limits_ok) {
      const double t_speed =
          sim::SmoothStep::make(0.0, leg.speed_mps - speed, v.max_accel_mps2, v.accel_ramp_s).duration_s();
      const double t_turn =
          sim::SmoothStep::make(0.0, leg.heading_change_rad, v.max_turn_rate_radps, v.turn_ramp_s).duration_s();
      if (t_speed > leg.duration_s) {
        std::ostringstream os;
        os << "(the speed change needs " << t_speed << " s at voyage.max_accel_mps2 / accel_ramp_s)";
        c.add(f + ".duration_s", leg.duration_s, "is too short " + os.str());
      }
      if (t_turn > leg.duration_s) {
        std::ostringstream os;
        os << "(the turn needs " << t_turn << " s at voyage.max_turn_rate_radps / turn_ramp_s)";
        c.add(f + ".duration_s", leg.duration_s, "is too short " + os.str());
      }
    }
    if (spd_ok) speed = leg.speed_mps;
  }

  // Sea state
  const SeaState& s = cfg.sea;
  if (s.components < 0 || s.components > kMaxWaveComponents) {
    c.add("sea.components", s.components, "must be in [0, 64]");
  }
  c.positive("sea.period_min_s", s.period_min_s, "s");
  if (!(std::isfinite(s.period_max_s) && s.period_max_s >= s.period_min_s)) {
    c.add("sea.period_max_s", s.period_max_s, "must be finite and >= sea.period_min_s");
  }
  c.in_range("sea.roll_amplitude_rad", s.roll_amplitude_rad, 0.0, kMaxRollAmp_rad, "rad (<= 45 deg)");
  c.in_range("sea.pitch_amplitude_rad", s.pitch_amplitude_rad, 0.0, kMaxPitchAmp_rad, "rad (<= 30 deg)");
  c.in_range("sea.yaw_amplitude_rad", s.yaw_amplitude_rad, 0.0, kMaxYawAmp_rad, "rad (<= 30 deg)");
  c.in_range("sea.heave_amplitude_m", s.heave_amplitude_m, 0.0, kMaxHeaveAmp_m, "m");

  // Hull response
  c.in_range("hull.turn_heel_factor", cfg.hull.turn_heel_factor, 0.0, 20.0, "(KG - T/2) / GM");
  c.in_range("hull.speed_trim_rad_per_mps2", cfg.hull.speed_trim_rad_per_mps2, -0.01, 0.01, "rad/(m/s)^2");

  // IMU
  if (cfg.imu.kind != ImuKind::kRate && cfg.imu.kind != ImuKind::kIncrement) {
    c.add("imu.kind", static_cast<int>(cfg.imu.kind), "is not a valid ImuKind");
  }
  if (cfg.imu.increment_substeps < 1 || cfg.imu.increment_substeps > 64) {
    c.add("imu.increment_substeps", cfg.imu.increment_substeps, "must be in [1, 64]");
  }
  const ImuErrorModel& e = cfg.imu.errors;
  c.finite3("imu.errors.gyro_bias_radps", e.gyro_bias_radps);
  c.finite3("imu.errors.accel_bias_mps2", e.accel_bias_mps2);
  c.non_negative3("imu.errors.gyro_arw_radps_rthz", e.gyro_arw_radps_rthz, "rad/s/sqrt(Hz)");
  c.non_negative3("imu.errors.accel_vrw_mps2_rthz", e.accel_vrw_mps2_rthz, "m/s^2/sqrt(Hz)");
  c.non_negative3("imu.errors.gyro_bias_rw_radps_rts", e.gyro_bias_rw_radps_rts, "rad/s/sqrt(s)");
  c.non_negative3("imu.errors.accel_bias_rw_mps2_rts", e.accel_bias_rw_mps2_rts, "m/s^2/sqrt(s)");
  c.non_negative3("imu.errors.gyro_bias_instability_radps", e.gyro_bias_instability_radps, "rad/s");
  c.non_negative3("imu.errors.accel_bias_instability_mps2", e.accel_bias_instability_mps2, "m/s^2");
  c.positive("imu.errors.bias_correlation_time_s", e.bias_correlation_time_s, "s");
  c.non_negative("imu.errors.gyro_quantization_rad", e.gyro_quantization_rad, "rad");
  c.non_negative("imu.errors.accel_quantization_mps", e.accel_quantization_mps, "m/s");

  // GNSS
  const GnssSimConfig& g = cfg.gnss;
  c.in_range("gnss.rate_hz", g.rate_hz, kGnssRateMin_hz, kGnssRateMax_hz, "Hz");
  if (g.mode != GnssMode::kRtk && g.mode != GnssMode::kPpp) {
    c.add("gnss.mode", static_cast<int>(g.mode), "is not a valid GnssMode");
  }
  c.non_negative("gnss.sigma_horizontal_m", g.sigma_horizontal_m, "m");
  c.non_negative("gnss.sigma_vertical_m", g.sigma_vertical_m, "m");
  c.non_negative("gnss.sigma_velocity_mps", g.sigma_velocity_mps, "m/s");
  c.finite3("gnss.lever_arm_b_m", g.lever_arm_b_m);
  c.finite("gnss.geoid_separation_m", g.geoid_separation_m);
  c.outages("gnss.outages", g.outages, cfg.duration_s);
  c.non_negative("gnss.ppp_correlated_sigma_horizontal_m", g.ppp_correlated_sigma_horizontal_m, "m");
  c.non_negative("gnss.ppp_correlated_sigma_vertical_m", g.ppp_correlated_sigma_vertical_m, "m");
  c.positive("gnss.ppp_correlation_time_s", g.ppp_correlation_time_s, "s");
  if (static_cast<int>(g.ppp_quality) > static_cast<int>(GnssQuality::kPpp)) {
    c.add("gnss.ppp_quality", static_cast<int>(g.ppp_quality), "is not a valid GnssQuality");
  }
  if (g.nominal_satellites < 4 || g.nominal_satellites > 60) {
    c.add("gnss.nominal_satellites", g.nominal_satellites, "must be in [4, 60]");
  }

  // Gyrocompass
  const HeadingSimConfig& h = cfg.heading;
  c.in_range("heading.rate_hz", h.rate_hz, kAidRateMin_hz, kAidRateMax_hz, "Hz");
  c.non_negative("heading.sigma_rad", h.sigma_rad, "rad");
  c.in_range("heading.quantization_rad", h.quantization_rad, 0.0, M_PI, "rad");
  c.in_range("heading.latency_s", h.latency_s, 0.0, kMaxHeadingLatency_s, "s");
  if (static_cast<int>(h.sentence) > static_cast<int>(HeadingSource::kSimulated)) {
    c.add("heading.sentence", static_cast<int>(h.sentence), "is not a valid HeadingSource");
  }
  c.outages("heading.outages", h.outages, cfg.duration_s);

  // Speed log (only when enabled)
  const SpeedLogSimConfig& l = cfg.speed_log;
  if (l.enabled) {
    c.in_range("speed_log.rate_hz", l.rate_hz, kAidRateMin_hz, kAidRateMax_hz, "Hz");
    c.non_negative("speed_log.sigma_mps", l.sigma_mps, "m/s");
    c.finite("speed_log.current_ne_mps[0]", l.current_ne_mps.x());
    c.finite("speed_log.current_ne_mps[1]", l.current_ne_mps.y());
    c.outages("speed_log.outages", l.outages, cfg.duration_s);
  }
  return c.joined();
}

// ------------------------------------------------------------------------------------------------------------
VoyageProfile default_voyage_profile(double duration_s) {
  if (!(std::isfinite(duration_s) && duration_s > 0.0)) {
    throw std::invalid_argument("default_voyage_profile: duration_s must be finite and > 0");
  }
  VoyageProfile p;
  p.start_heading_rad = 160.0 * rot::kDegToRad;  // out of Tokyo Bay, roughly SSE
  p.start_speed_mps = 0.0;                         // departure from rest
  // Fractions of the duration: departure, starboard turn, second starboard turn, speed change, reverse
  // (port) turn. The fractions sum to 1.
  const double cruise = 6.0;
  p.legs = {
      {0.15 * duration_s, cruise, 0.0},
      {0.20 * duration_s, cruise, 90.0 * rot::kDegToRad},
      {0.20 * duration_s, cruise, 45.0 * rot::kDegToRad},
      {0.20 * duration_s, 4.5, 0.0},
      {0.25 * duration_s, 4.5, -120.0 * rot::kDegToRad},
  };
  // NOTE(simulator): the defaults (0.05 m/s^2, 1 deg/s, 20 s / 10 s ramps) fit every manoeuvre within 80 % of
  // its leg for durations >= ~1170 s. For shorter voyages the ramps shrink to <= 10 % of the shortest leg and
  // the limits rise just enough that each manoeuvre still ends within 80 % of its leg, so the voyage keeps its
  // shape at any duration (with livelier manoeuvres).
  double shortest = duration_s;
  for (const VoyageLeg& leg : p.legs) shortest = std::min(shortest, leg.duration_s);
  p.accel_ramp_s = std::min(p.accel_ramp_s, 0.1 * shortest);
  p.turn_ramp_s = std::min(p.turn_ramp_s, 0.1 * shortest);
  double speed = p.start_speed_mps;
  for (const VoyageLeg& leg : p.legs) {
    const double budget = 0.8 * leg.duration_s;
    const double dv = std::abs(leg.speed_mps - speed);
    const double dpsi = std::abs(leg.heading_change_rad);
    // Manoeuvre time with a plateau: ramp + |delta| / max_rate (sim::SmoothStep).
    if (dv > 0.0) p.max_accel_mps2 = std::max(p.max_accel_mps2, dv / (budget - p.accel_ramp_s));
    if (dpsi > 0.0) p.max_turn_rate_radps = std::max(p.max_turn_rate_radps, dpsi / (budget - p.turn_ramp_s));
    speed = leg.speed_mps;
  }
  return p;
}

// ------------------------------------------------------------------------------------------------------------
SimulatedVoyage simulate_voyage(const SimulatorConfig& cfg) {
  const std::string problems = validate(cfg);
  if (!problems.empty()) throw std::invalid_argument("simulator config: " + problems);

  SimulatedVoyage out;
  out.config = cfg;

  // --- truth motion -------------------------------------------------------------------------------------
  sim::SeaMotion sea = sim::draw_sea_motion(cfg.sea, cfg.seed);
  {
    InjectedErrors& inj = out.injected;
    inj.seed = cfg.seed;
    inj.imu = cfg.imu.errors;
    for (const auto* axis : {&sea.roll, &sea.pitch, &sea.yaw, &sea.heave}) {
      for (const sim::WaveComponent& w : *axis) {
        inj.wave_periods_s.push_back(2.0 * M_PI / w.omega_radps);
        inj.wave_phases_rad.push_back(w.phase_rad);
        inj.wave_amplitudes.push_back(w.amplitude);
      }
    }
  }
  const sim::ShipMotion motion(cfg.voyage, std::move(sea), cfg.hull);
  sim::PositionIntegrator position(motion, cfg.voyage.start, 0.0);

  // --- time grid ----------------------------------------------------------------------------------------
  const TimeNs t0_ns = cfg.start_time_ns;
  const double imu_rate = cfg.imu.rate_hz;
  const auto n_intervals = static_cast<long long>(std::floor(cfg.duration_s * imu_rate + 1e-9));
  const double imu_period_ns = 1e9 / imu_rate;
  auto imu_time = [&](long long k) {
    return t0_ns + static_cast<TimeNs>(std::llround(static_cast<double>(k) * imu_period_ns));
  };
  auto rel_s = [&](TimeNs t_ns) { return to_seconds(t_ns - t0_ns); };
  const TimeNs end_ns = imu_time(n_intervals);
  const long long truth_every = std::llround(imu_rate / cfg.truth_rate_hz);

  auto make_point = [&](TimeNs t_ns, const Geodetic& pos) {
    const sim::MotionState m = motion.at(rel_s(t_ns));
    TrajectoryPoint p;
    p.t_ns = t_ns;
    p.pos = pos;
    p.pos.lon_rad = rot::wrap_pi(pos.lon_rad);
    p.v_n = m.v_n;
    p.a_n = m.a_n;
    p.q_nb = m.q_nb;
    p.omega_nb_b = m.omega_nb_b;
    return p;
  };

  // --- IMU error processes (independent streams) ------------------------------------------------------
  const ImuErrorModel& err = cfg.imu.errors;
  const std::uint64_t seed = cfg.seed;
  sim::Rng gyro_white(seed, sim::Stream::kGyroWhite);
  sim::Rng accel_white(seed, sim::Stream::kAccelWhite);
  sim::RandomWalk3 gyro_rw(err.gyro_bias_rw_radps_rts, sim::Rng(seed, sim::Stream::kGyroRandomWalk));
  sim::RandomWalk3 accel_rw(err.accel_bias_rw_mps2_rts, sim::Rng(seed, sim::Stream::kAccelRandomWalk));
  sim::GaussMarkov3 gyro_gm(err.gyro_bias_instability_radps, err.bias_correlation_time_s,
                            sim::Rng(seed, sim::Stream::kGyroMarkov));
  sim::GaussMarkov3 accel_gm(err.accel_bias_instability_mps2, err.bias_correlation_time_s,
                             sim::Rng(seed, sim::Stream::kAccelMarkov));
  const bool gyro_white_on = (err.gyro_arw_radps_rthz.array() != 0.0).any();
  const bool accel_white_on = (err.accel_vrw_mps2_rthz.array() != 0.0).any();
  const bool rate_mode = cfg.imu.kind == ImuKind::kRate;
  // Rate mode: the rate LSB is the increment LSB times the rate (a counter read out as a rate).
  sim::ResidualQuantizer3 gyro_q(rate_mode ? err.gyro_quantization_rad * imu_rate : err.gyro_quantization_rad);
  sim::ResidualQuantizer3 accel_q(rate_mode ? err.accel_quantization_mps * imu_rate : err.accel_quantization_mps);
  auto gyro_bias_now = [&]() -> Eigen::Vector3d { return gyro_rw.value() + gyro_gm.value(); };
  auto accel_bias_now = [&]() -> Eigen::Vector3d { return accel_rw.value() + accel_gm.value(); };
  Eigen::Vector3d gyro_bias_sum = Eigen::Vector3d::Zero();   // time-varying part, summed per sample
  Eigen::Vector3d accel_bias_sum = Eigen::Vector3d::Zero();

  // --- GNSS ----------------------------------------------------------------------------------------------
  const GnssSimConfig& gc = cfg.gnss;
  const std::vector<TimeNs> gnss_times = schedule(t0_ns, end_ns, gc.rate_hz);
  std::size_t next_gnss = 0;
  sim::Rng gnss_pos_rng(seed, sim::Stream::kGnssPosition);
  sim::Rng gnss_vel_rng(seed, sim::Stream::kGnssVelocity);
  sim::Rng gnss_sat_rng(seed, sim::Stream::kGnssSatellites);
  const bool ppp = gc.mode == GnssMode::kPpp;
  const Eigen::Vector3d ppp_sigma = ppp ? Eigen::Vector3d(gc.ppp_correlated_sigma_horizontal_m,
                                                          gc.ppp_correlated_sigma_horizontal_m,
                                                          gc.ppp_correlated_sigma_vertical_m)
                                        : Eigen::Vector3d::Zero();
  sim::GaussMarkov3 gnss_gm(ppp_sigma, gc.ppp_correlation_time_s, sim::Rng(seed, sim::Stream::kGnssCorrelated));
  const Eigen::Vector3d white_sigma(gc.sigma_horizontal_m, gc.sigma_horizontal_m, gc.sigma_vertical_m);
  const Eigen::Vector3d reported_sigma = (white_sigma.cwiseAbs2() + ppp_sigma.cwiseAbs2()).cwiseSqrt();
  const double sat_phase = gnss_sat_rng.uniform(0.0, 2.0 * M_PI);
  const double sat_period_s = 600.0 + 600.0 * gnss_sat_rng.uniform();
  TimeNs last_gnss_ns = t0_ns;

  auto emit_gnss = [&](TimeNs t_ns) {
    const double t = rel_s(t_ns);
    // Draw every random number even inside an outage so the samples outside it do not depend on it.
    const Eigen::Vector3d white = white_sigma.cwiseProduct(sim::normal3(gnss_pos_rng));
    const Eigen::Vector3d vel_noise = gc.sigma_velocity_mps * sim::normal3(gnss_vel_rng);
    gnss_gm.advance(to_seconds(t_ns - last_gnss_ns));
    last_gnss_ns = t_ns;
    if (in_outage(gc.outages, t)) return;

    const sim::MotionState m = motion.at(t);
    const Geodetic p = position.at(t);
    const Eigen::Matrix3d C_nb = m.q_nb.toRotationMatrix();
    const Eigen::Vector3d& l_b = gc.lever_arm_b_m;
    // Antenna position: r_ant = r_imu + C_nb l_b (lever-arm relation, Groves 2nd ed. ch. 14), exact through ECEF.
    Geodetic ant = wgs84::ned_to_geodetic(C_nb * l_b, p);
    // Antenna velocity: v_ant = v + C_nb (omega_eb_b x l_b), omega_eb_b = omega_nb_b + C_bn omega_en_n
    // (time derivative of the lever-arm relation in ECEF; omega_eb = omega_ib - C_bn omega_ie), resolved in the
    // antenna's NED frame (they differ by |l| / R ~ 2e-6 rad).
    const Eigen::Vector3d w_en_n = wgs84::transport_rate_n(p.lat_rad, p.h_m, m.v_n);
    const Eigen::Vector3d w_eb_b = m.omega_nb_b + C_nb.transpose() * w_en_n;
    const Eigen::Vector3d v_ant_imu_n = m.v_n + C_nb * w_eb_b.cross(l_b);
    const Eigen::Vector3d v_ant_n = wgs84::C_ne(ant.lat_rad, ant.lon_rad) *
                                    wgs84::C_ne(p.lat_rad, p.lon_rad).transpose() * v_ant_imu_n;
    const Eigen::Vector3d noise_ned = white + gnss_gm.value();
    Geodetic meas = wgs84::ned_to_geodetic(noise_ned, ant);

    GnssFix f;
    f.t_ns = t_ns;
    f.lat_rad = meas.lat_rad;
    f.lon_rad = rot::wrap_pi(meas.lon_rad);
    f.h_m = meas.h_m;
    f.sigma_pos_ned_m = reported_sigma;
    f.has_velocity = gc.provide_velocity;
    if (gc.provide_velocity) {
      f.v_n_mps = v_ant_n + vel_noise;
      f.sigma_vel_ned_mps = Eigen::Vector3d::Constant(gc.sigma_velocity_mps);
    }
    f.quality = ppp ? gc.ppp_quality : GnssQuality::kRtkFixed;
    // Satellites in view: slow deterministic variation of +-2 around the nominal count.
    f.num_satellites = std::max(
        4, gc.nominal_satellites + static_cast<int>(std::lround(2.0 * std::sin(2.0 * M_PI * t / sat_period_s + sat_phase))));
    f.hdop = 2.8 / std::sqrt(static_cast<double>(f.num_satellites));
    out.gnss.push_back(f);
  };

  // --- main loop over IMU intervals ----------------------------------------------------------------------
  out.imu.reserve(static_cast<std::size_t>(n_intervals) + 1);
  out.truth.reserve(static_cast<std::size_t>(n_intervals / truth_every) + 1);
  const double sqrt_rate = std::sqrt(imu_rate);
  const int substeps = cfg.imu.increment_substeps;
  const std::vector<double>& breaks = motion.breakpoints();
  std::size_t next_break = 0;

  {
    const TrajectoryPoint p0 = make_point(t0_ns, position.current());
    out.truth.push_back(p0);
    if (rate_mode) {
      const IdealImu ideal = ideal_imu(p0, cfg.tg);
      ImuSample s;
      s.t_ns = t0_ns;
      s.kind = ImuKind::kRate;
      const Eigen::Vector3d bg = gyro_bias_now();
      const Eigen::Vector3d ba = accel_bias_now();
      const Eigen::Vector3d wg = gyro_white_on ? sim::normal3(gyro_white) : Eigen::Vector3d::Zero();
      const Eigen::Vector3d wa = accel_white_on ? sim::normal3(accel_white) : Eigen::Vector3d::Zero();
      s.gyro = gyro_q.apply(ideal.omega_ib_b + err.gyro_bias_radps + bg +
                            sqrt_rate * err.gyro_arw_radps_rthz.cwiseProduct(wg));
      s.accel = accel_q.apply(ideal.f_b + err.accel_bias_mps2 + ba +
                              sqrt_rate * err.accel_vrw_mps2_rthz.cwiseProduct(wa));
      gyro_bias_sum += bg;
      accel_bias_sum += ba;
      out.imu.push_back(s);
    }
  }

  for (long long k = 1; k <= n_intervals; ++k) {
    const TimeNs ta_ns = imu_time(k - 1);
    const TimeNs tb_ns = imu_time(k);
    const double dt = to_seconds(tb_ns - ta_ns);
    position.step_to(rel_s(tb_ns));

    while (next_gnss < gnss_times.size() && gnss_times[next_gnss] <= tb_ns) emit_gnss(gnss_times[next_gnss++]);

    const Eigen::Vector3d bg_a = gyro_bias_now();
    const Eigen::Vector3d ba_a = accel_bias_now();
    gyro_rw.advance(dt);
    accel_rw.advance(dt);
    gyro_gm.advance(dt);
    accel_gm.advance(dt);
    const Eigen::Vector3d bg_b = gyro_bias_now();
    const Eigen::Vector3d ba_b = accel_bias_now();

    const bool record_truth = k % truth_every == 0;
    ImuSample s;
    s.t_ns = tb_ns;
    s.kind = cfg.imu.kind;
    if (rate_mode) {
      const TrajectoryPoint pb = make_point(tb_ns, position.current());
      if (record_truth) out.truth.push_back(pb);
      const IdealImu ideal = ideal_imu(pb, cfg.tg);
      const Eigen::Vector3d wg = gyro_white_on ? sim::normal3(gyro_white) : Eigen::Vector3d::Zero();
      const Eigen::Vector3d wa = accel_white_on ? sim::normal3(accel_white) : Eigen::Vector3d::Zero();
      s.gyro = gyro_q.apply(ideal.omega_ib_b + err.gyro_bias_radps + bg_b +
                            sqrt_rate * err.gyro_arw_radps_rthz.cwiseProduct(wg));
      s.accel = accel_q.apply(ideal.f_b + err.accel_bias_mps2 + ba_b +
                              sqrt_rate * err.accel_vrw_mps2_rthz.cwiseProduct(wa));
      gyro_bias_sum += bg_b;
      accel_bias_sum += ba_b;
    } else {
      // Exact increments: composite 3-point Gauss-Legendre quadrature of omega_ib_b and f_b over the
      // interval (what an integrating IMU accumulates), on `substeps` sub-intervals, each piece split at the
      // manoeuvre breakpoints inside it (there the integrands' second derivatives jump, which would cost the
      // quadrature its order: O(dt^3) instead of O(dt^7)).
      Eigen::Vector3d dtheta = Eigen::Vector3d::Zero();
      Eigen::Vector3d dv = Eigen::Vector3d::Zero();
      const double ta = rel_s(ta_ns);
      const double tb = rel_s(tb_ns);
      while (next_break < breaks.size() && breaks[next_break] <= ta) ++next_break;
      double piece_start = ta;
      for (std::size_t b = next_break;; ++b) {
        const double piece_end = (b < breaks.size() && breaks[b] < tb) ? breaks[b] : tb;
        const double hsub = (piece_end - piece_start) / substeps;
        for (int j = 0; j < substeps; ++j) {
          const double mid = piece_start + (j + 0.5) * hsub;
          const double half = 0.5 * hsub;
          const double nodes[3] = {mid - kGl3Node * half, mid, mid + kGl3Node * half};
          const double weights[3] = {kGl3WeightOuter, kGl3WeightCentre, kGl3WeightOuter};
          for (int q = 0; q < 3; ++q) {
            const double tq = nodes[q];
            const sim::MotionState m = motion.at(tq);
            TrajectoryPoint pq;
            pq.pos = position.at(tq);
            pq.v_n = m.v_n;
            pq.a_n = m.a_n;
            pq.q_nb = m.q_nb;
            pq.omega_nb_b = m.omega_nb_b;
            const IdealImu ideal = ideal_imu(pq, cfg.tg);
            dtheta += (weights[q] * half) * ideal.omega_ib_b;
            dv += (weights[q] * half) * ideal.f_b;
          }
        }
        if (piece_end >= tb) break;
        piece_start = piece_end;
      }
      // Bias processes: trapezoid of the sampled process over the interval.
      const Eigen::Vector3d bg_mean = 0.5 * (bg_a + bg_b);
      const Eigen::Vector3d ba_mean = 0.5 * (ba_a + ba_b);
      const double sqrt_dt = std::sqrt(dt);
      const Eigen::Vector3d wg = gyro_white_on ? sim::normal3(gyro_white) : Eigen::Vector3d::Zero();
      const Eigen::Vector3d wa = accel_white_on ? sim::normal3(accel_white) : Eigen::Vector3d::Zero();
      s.dt_ns = tb_ns - ta_ns;
      s.gyro = gyro_q.apply(dtheta + (err.gyro_bias_radps + bg_mean) * dt +
                            sqrt_dt * err.gyro_arw_radps_rthz.cwiseProduct(wg));
      s.accel = accel_q.apply(dv + (err.accel_bias_mps2 + ba_mean) * dt +
                              sqrt_dt * err.accel_vrw_mps2_rthz.cwiseProduct(wa));
      gyro_bias_sum += bg_mean;
      accel_bias_sum += ba_mean;
    }
    out.imu.push_back(s);
    if (!rate_mode && record_truth) out.truth.push_back(make_point(tb_ns, position.current()));
  }
  // A GNSS instant exactly at the end is consumed in the last interval; nothing can remain.
  {
    const double n = static_cast<double>(out.imu.size());
    out.injected.gyro_bias_mean_radps = err.gyro_bias_radps + gyro_bias_sum / n;
    out.injected.accel_bias_mean_mps2 = err.accel_bias_mps2 + accel_bias_sum / n;
  }

  // --- gyrocompass -----------------------------------------------------------------------------------------
  {
    const HeadingSimConfig& hc = cfg.heading;
    sim::Rng rng(seed, sim::Stream::kHeading);
    for (const TimeNs t_ns : schedule(t0_ns, end_ns, hc.rate_hz)) {
      const double t = rel_s(t_ns);
      const double noise = hc.sigma_rad * rng.normal();  // drawn inside outages too (stream independence)
      if (in_outage(hc.outages, t)) continue;
      // The sample at t reports the truth heading at t - latency.
      double psi = rot::wrap_two_pi(motion.euler(t - hc.latency_s).yaw_rad + noise);
      if (hc.quantization_rad > 0.0) {
        psi = rot::wrap_two_pi(hc.quantization_rad * std::round(psi / hc.quantization_rad));
      }
      HeadingSample h;
      h.t_ns = t_ns;
      h.heading_rad = psi;
      h.source = hc.sentence;
      h.valid = true;
      out.heading.push_back(h);
    }
  }

  // --- speed log -------------------------------------------------------------------------------------------
  if (cfg.speed_log.enabled) {
    const SpeedLogSimConfig& lc = cfg.speed_log;
    sim::Rng rng(seed, sim::Stream::kSpeedLog);
    for (const TimeNs t_ns : schedule(t0_ns, end_ns, lc.rate_hz)) {
      const double t = rel_s(t_ns);
      const double n_long = lc.sigma_mps * rng.normal();
      const double n_trans = lc.sigma_mps * rng.normal();
      if (in_outage(lc.outages, t)) continue;
      const sim::MotionState m = motion.at(t);
      Eigen::Vector3d v_ref_n = m.v_n;
      // Through the water: velocity relative to the water mass, v - current.
      if (!lc.ground_referenced) v_ref_n.head<2>() -= lc.current_ne_mps;
      const Eigen::Vector3d v_b = m.q_nb.conjugate() * v_ref_n;
      SpeedLogSample sl;
      sl.t_ns = t_ns;
      sl.v_longitudinal_mps = v_b.x() + n_long;
      sl.v_transverse_mps = v_b.y() + n_trans;
      sl.ground_referenced = lc.ground_referenced;
      sl.valid = true;
      out.speed_log.push_back(sl);
    }
  }
  return out;
}

}  // namespace shipnav

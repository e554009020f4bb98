#include "init/difference_pipeline.hpp"

#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "init/imu_resample.hpp"

namespace shipnav::init {

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string num(double v, int prec = 4) {
  std::ostringstream o;
  o.precision(prec);
  o << v;
  return o.str();
}

/// First / last instant the IMU rates cover (increment samples: interval midpoints).
std::pair<TimeNs, TimeNs> imu_coverage(filters::Span<ImuSample> imu) {
  auto mid = [](const ImuSample& s) { return s.kind == ImuKind::kIncrement ? s.t_ns - s.dt_ns / 2 : s.t_ns; };
  return {mid(imu[0]), mid(imu[imu.size - 1])};
}

/// Drops TG grid points the IMU does not cover (the TG may start / end a little outside the IMU span).
void restrict_to(TgSampledResult& tg, TimeNs t0, TimeNs t1) {
  std::size_t lo = 0;
  while (lo < tg.t_ns.size() && tg.t_ns[lo] < t0) ++lo;
  std::size_t hi = tg.t_ns.size();
  while (hi > lo && tg.t_ns[hi - 1] > t1) --hi;
  auto cut = [lo, hi](auto& v) { v = std::vector<typename std::decay_t<decltype(v)>::value_type>(v.begin() + static_cast<std::ptrdiff_t>(lo), v.begin() + static_cast<std::ptrdiff_t>(hi)); };
  if (lo == 0 && hi == tg.t_ns.size()) return;
  cut(tg.t_ns);
  cut(tg.traj);
  cut(tg.imu);
}

TgSampledResult run_tg(const TgSampledInput& in, const TgSampledOptions& opt, filters::Span<ImuSample> imu) {
  TgSampledResult tg = run_sampled_tg(in, opt);
  const auto [t0, t1] = imu_coverage(imu);
  restrict_to(tg, t0, t1);
  if (tg.t_ns.size() < 16) {
    throw std::invalid_argument("init: the TG grid and the IMU data overlap in only " + std::to_string(tg.t_ns.size()) +
                                " grid points");
  }
  return tg;
}

/// Vertical component of C_nb f_b: the kinematic vertical acceleration up to a near-constant (gravity,
/// Coriolis), the GNSS-borne signal of the time alignment.
std::vector<double> vertical_specific_force(const TgSampledResult& tg, const std::array<std::vector<double>, kAxes>& x,
                                            bool use_tg_force) {
  std::vector<double> out(tg.t_ns.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    const Eigen::Vector3d f = use_tg_force ? tg.imu[i].f_b : Eigen::Vector3d(x[3][i], x[4][i], x[5][i]);
    out[i] = (tg.traj[i].q_nb * f).z();
  }
  return out;
}

}  // namespace

TgSampledOptions pipeline_tg_options(const InitConfig& config, const filters::EkfConfig& ekf) {
  TgSampledOptions o = config.tg;
  o.lever_arm_b = ekf.gnss.lever_arm_b_m;
  o.gnss_time_offset_ns = 0;
  o.heading_time_offset_ns = 0;
  o.roll_pitch_time_offset_ns = 0;
  return o;
}

DifferenceSeries make_difference(const std::vector<TimeNs>& t_ns, double rate_hz,
                                 const std::array<std::vector<double>, kAxes>& imu, const std::vector<IdealImu>& tg) {
  DifferenceSeries d;
  const std::size_t n = t_ns.size();
  if (tg.size() != n) throw std::invalid_argument("make_difference: TG and grid sizes differ");
  for (const auto& c : imu) {
    if (c.size() != n) throw std::invalid_argument("make_difference: IMU and grid sizes differ");
  }
  d.t_ns = t_ns;
  d.rate_hz = rate_hz;
  for (std::size_t a = 0; a < kAxes; ++a) {
    d.imu[a] = imu[a];
    d.tg[a].resize(n);
    d.diff[a].resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double y = a < 3 ? tg[i].omega_ib_b[static_cast<int>(a)] : tg[i].f_b[static_cast<int>(a - 3)];
      d.tg[a][i] = y;
      d.diff[a][i] = imu[a][i] - y;
    }
  }
  return d;
}

DifferencePipelineResult run_difference_pipeline(const InitConfig& config, const filters::EkfConfig& ekf,
                                                 const filters::NavigatorOptions& navigator,
                                                 const InitWindow& window, const filters::BiasSeed& prior) {
  DifferencePipelineResult r;
  const TimeAlignmentOptions& ta = config.time_alignment;
  if (window.imu.size == 0) throw std::invalid_argument("init: no IMU data in the window");

  // 1. Given offsets.
  auto t_stage = Clock::now();
  r.streams = std::make_unique<AlignedStreams>();
  const TimeNs gnss_offset = from_seconds(ta.gnss_offset_s);
  const TimeNs heading_offset = from_seconds(ta.heading_offset_s);
  r.streams->gnss.assign(window.gnss.data, window.gnss.data + window.gnss.size);
  for (GnssFix& f : r.streams->gnss) f.t_ns += gnss_offset;
  r.streams->heading.assign(window.heading.data, window.heading.data + window.heading.size);
  for (HeadingSample& h : r.streams->heading) h.t_ns += heading_offset;
  r.window = window;
  r.window.gnss = r.streams->gnss;
  r.window.heading = r.streams->heading;
  r.timings.push_back({"streams", since(t_stage)});

  // 2. Attitude.
  t_stage = Clock::now();
  r.attitude = attitude_for_tg(config, ekf, navigator, r.window, prior);
  r.timings.push_back({std::string("attitude (") + to_string(config.attitude_source) + ")", since(t_stage)});

  // 3. TG.
  t_stage = Clock::now();
  TgSampledOptions tgo = pipeline_tg_options(config, ekf);
  TgSampledInput tin;
  tin.gnss = r.streams->gnss;
  tin.heading = r.streams->heading;
  tin.roll_pitch = r.attitude.samples;
  r.tg = run_tg(tin, tgo, window.imu);
  r.timings.push_back({"trajectory generator", since(t_stage)});

  // 4. IMU on the grid.
  t_stage = Clock::now();
  ImuOnGrid x = resample_imu(window.imu, r.tg.t_ns, config.imu_resampling, tgo);
  r.imu_rejected = x.rejected;
  r.imu_rate_hz = x.imu_rate_hz;
  r.timings.push_back({std::string("IMU resampling (") + to_string(config.imu_resampling) + ")", since(t_stage)});

  // 5. Time alignment.
  r.gnss_lag.stream = "gnss";
  r.heading_lag.stream = "heading";
  r.gnss_lag.applied_offset_s = ta.gnss_offset_s;
  r.heading_lag.applied_offset_s = ta.heading_offset_s;
  if (ta.mode == TimeAlignmentMode::kEstimate) {
    t_stage = Clock::now();
    const double rate = config.tg.output_rate_hz;
    std::vector<double> gz_tg(r.tg.imu.size());
    for (std::size_t i = 0; i < gz_tg.size(); ++i) gz_tg[i] = r.tg.imu[i].omega_ib_b.z();
    TimeNs gnss_corr = 0, heading_corr = 0;
    if (ta.estimate_heading) {
      r.heading_lag = estimate_lag(x.x[2], gz_tg, rate, ta.max_lag_s, ta.min_correlation, "heading");
      r.heading_lag.applied_offset_s = ta.heading_offset_s;
      if (r.heading_lag.trusted) {
        heading_corr = from_seconds(-r.heading_lag.lag_s);
      } else {
        r.warnings.push_back("heading lag not applied: cross-correlation peak " + num(r.heading_lag.peak_correlation) +
                             (r.heading_lag.at_boundary ? " at the search boundary" : " below the minimum") +
                             " (init.time_alignment)");
      }
    }
    if (ta.estimate_gnss) {
      r.gnss_lag = estimate_lag(vertical_specific_force(r.tg, x.x, false), vertical_specific_force(r.tg, x.x, true),
                                rate, ta.max_lag_s, ta.min_correlation, "gnss");
      r.gnss_lag.applied_offset_s = ta.gnss_offset_s;
      if (r.gnss_lag.trusted) {
        gnss_corr = from_seconds(-r.gnss_lag.lag_s);
      } else {
        r.warnings.push_back("GNSS lag not applied: cross-correlation peak " + num(r.gnss_lag.peak_correlation) +
                             (r.gnss_lag.at_boundary ? " at the search boundary" : " below the minimum") +
                             " (init.time_alignment)");
      }
    }
    // NOTE: corrections below 1 ms change the TG by less than the IMU noise (a lag error dt leaves
    // dt * d(signal)/dt in d, zero-mean); the TG is re-run only for larger ones.
    const TimeNs kMinCorrection = 1'000'000;
    if (std::abs(gnss_corr) >= kMinCorrection || std::abs(heading_corr) >= kMinCorrection) {
      tgo.gnss_time_offset_ns = gnss_corr;
      tgo.heading_time_offset_ns = heading_corr;
      r.tg = run_tg(tin, tgo, window.imu);
      x = resample_imu(window.imu, r.tg.t_ns, config.imu_resampling, tgo);
      r.gnss_lag.applied_offset_s += to_seconds(gnss_corr);
      r.heading_lag.applied_offset_s += to_seconds(heading_corr);
    }
    r.timings.push_back({"time alignment", since(t_stage)});
  }

  // 6. Difference and motion.
  t_stage = Clock::now();
  r.series = make_difference(r.tg.t_ns, config.tg.output_rate_hz, x.x, r.tg.imu);
  r.motion = assess_motion(r.tg, r.series, config.motion);
  r.timings.push_back({"difference + motion check", since(t_stage)});
  enforce_motion(r.motion, config.motion, r.warnings);
  if (r.attitude.rejected > 0) {
    r.warnings.push_back(std::to_string(r.attitude.rejected) + " roll/pitch samples of the attitude source rejected");
  }
  if (r.imu_rejected > 0) r.warnings.push_back(std::to_string(r.imu_rejected) + " IMU samples rejected (non-finite)");
  return r;
}

}  // namespace shipnav::init

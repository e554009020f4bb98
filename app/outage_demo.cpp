#include "app/outage_demo.hpp"

#include <algorithm>
#include <atomic>
#include <climits>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <thread>

#include <fmt/format.h>

#include "app/init_setup.hpp"
#include "app/run.hpp"
#include "filters/error_state.hpp"
#include "filters/replay.hpp"

namespace shipnav::app {

const char* to_string(BiasStart s) {
  switch (s) {
    case BiasStart::kInitialization: return "initialization";
    case BiasStart::kEkfConvergence: return "ekf_convergence";
    case BiasStart::kZero: return "zero";
  }
  return "?";
}

const OutageCase* OutageDemoResult::find(BiasStart s, bool speed_log) const {
  for (const OutageCase& c : cases) {
    if (c.start == s && c.speed_log == speed_log) return &c;
  }
  return nullptr;
}

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// Horizontal (north, east) distance between a solution and the truth at its instant [m].
double horizontal_error_m(const filters::NavSolution& s, const TrajectoryPoint& truth) {
  const Eigen::Vector3d d = filters::position_difference_ned(truth.pos, s.state.kin.pos);
  return std::hypot(d.x(), d.y());
}

struct CaseSpec {
  BiasStart start;
  bool speed_log;
};

/// Navigates the whole voyage for one case and scores the aided part and the outage.
OutageCase navigate_case(const CaseSpec& spec, const io::Config& cfg, const SimulatedVoyage& voyage,
                         const std::optional<init::InitResult>& init, TimeNs t_outage_ns,
                         const std::vector<double>& checkpoints_s, const init::Vector6d& truth_bias,
                         const std::function<void(const filters::NavSolution&)>& on_solution) {
  OutageCase c;
  c.start = spec.start;
  c.speed_log = spec.speed_log;
  filters::EkfConfig ekf = cfg.filter.ekf;
  filters::ReplayOptions ro;
  static_cast<filters::NavigatorOptions&>(ro) = navigator_options(cfg);
  ro.collect_solutions = false;
  // Every case navigates the aided part the same way (the EKF from its prior, converging the biases); when
  // GNSS is lost, which is also when the initialization window ends and an engine re-seeds from it, the
  // biases are replaced according to the case.
  // Without an outage, the initialization case is seeded from the start instead (as `shipnav run --bias-seed`).
  filters::ScheduledReseed reseed;
  // After the IMU sample at the outage start, the initialization window's last (as shipnav::Engine does).
  reseed.t_ns = t_outage_ns != INT64_MAX ? t_outage_ns + 1 : (voyage.imu.empty() ? 0 : voyage.imu.front().t_ns);
  switch (spec.start) {
    case BiasStart::kInitialization:
      if (!init) throw std::logic_error("outage demo: the initialization case needs an initialization result");
      reseed.seed = init->seed;
      // Axes the initialization could not observe (accel x / y when the X/Y guard kept the prior) keep the
      // filter's own estimate rather than the prior.
      reseed.axes = init->final_estimate.observable;
      ro.reseed = reseed;
      break;
    case BiasStart::kEkfConvergence:
      break;
    case BiasStart::kZero: {
      // Zero biases with the prior's uncertainty (filter.initial.*): an INS that was never initialized.
      Eigen::Matrix<double, 6, 1> var;
      var << ekf.initial.gyro_bias_radps.array().square(), ekf.initial.accel_bias_mps2.array().square();
      reseed.seed.covariance = var.asDiagonal();
      ro.reseed = reseed;
      break;
    }
  }
  filters::ReplayInputs in;
  in.imu = voyage.imu;
  in.gnss = voyage.gnss;
  in.heading = voyage.heading;
  if (spec.speed_log) in.speed_log = voyage.speed_log;
  ekf.speed_log.enabled = spec.speed_log;  // the sensor key speed_log.enabled set it for the file inputs

  filters::TruthComparator aided;
  std::size_t next_checkpoint = 0;
  c.drift_m.assign(checkpoints_s.size(), std::nan(""));
  constexpr TimeNs kTrackPeriodNs = 1'000'000'000 - 50'000'000;  // ~1 Hz of the 10 Hz output, any phase
  TimeNs next_track_ns = 0;
  filters::NavSolution at_outage;  // the first solution of the outage (after the re-seed)
  bool have_at_outage = false;
  const filters::ReplayResult r = filters::run_replay(ekf, in, ro, [&](const filters::NavSolution& s) {
    if (on_solution) on_solution(s);
    if (!s.valid) return;
    const auto truth = filters::truth_at(voyage.truth, s.t_ns);
    if (!truth) return;
    if (s.t_ns >= next_track_ns) {
      next_track_ns = s.t_ns + kTrackPeriodNs;
      const double kR2D = 180.0 / M_PI;
      c.track.push_back({to_seconds(s.t_ns - voyage.imu.front().t_ns), s.state.kin.pos.lat_rad * kR2D,
                         s.state.kin.pos.lon_rad * kR2D, truth->pos.lat_rad * kR2D, truth->pos.lon_rad * kR2D,
                         horizontal_error_m(s, *truth), std::hypot(s.sigma_pos_ned_m.x(), s.sigma_pos_ned_m.y())});
    }
    if (s.t_ns < t_outage_ns) {
      aided.add(s, *truth);
      return;
    }
    if (!have_at_outage) {
      at_outage = s;
      have_at_outage = true;
    }
    const double e = horizontal_error_m(s, *truth);
    const double t_in_s = to_seconds(s.t_ns - t_outage_ns);
    c.max_drift_m = std::max(c.max_drift_m, e);
    c.final_drift_m = e;
    c.final_sigma_h_m = std::hypot(s.sigma_pos_ned_m.x(), s.sigma_pos_ned_m.y());
    c.mode_in_outage = s.mode;
    while (next_checkpoint < checkpoints_s.size() && t_in_s >= checkpoints_s[next_checkpoint] - 1e-6) {
      c.drift_m[next_checkpoint++] = e;
    }
  });
  c.initialized = r.initialized;
  c.final_mode = r.final_solution.mode;
  if (r.initialized && !voyage.imu.empty()) c.aligned_after_s = to_seconds(r.init_time_ns - voyage.imu.front().t_ns);
  c.aided = aided.stats();
  // Without an outage: the biases at the end of the voyage.
  const filters::NavSolution& b = have_at_outage ? at_outage : r.final_solution;
  c.bias_at_outage << b.state.gyro_bias_b, b.state.accel_bias_b;
  c.bias_error_at_outage = c.bias_at_outage - truth_bias;
  return c;
}

}  // namespace

OutageDemoResult run_outage_demo(const io::Config& cfg_in, const OutageDemoSettings& settings,
                                 const ProgressCallback& progress,
                                 const std::function<void(const filters::NavSolution&)>& on_solution) {
  const auto report = [&](double f, const std::string& stage) {
    if (progress) progress(f, stage);
  };
  if (!(settings.outage_s >= 0.0) || !std::isfinite(settings.outage_s)) {
    throw std::invalid_argument(fmt::format("demo: outage length {} s must be >= 0", settings.outage_s));
  }
  io::Config cfg = cfg_in;
  OutageDemoResult res;
  res.seed = cfg.simulation.seed;
  res.aided_s = cfg.simulation.duration_s;
  res.outage_s = settings.outage_s;
  for (double cp : settings.checkpoints_s) {
    if (cp > 0.0 && cp <= settings.outage_s + 1e-9) res.checkpoints_s.push_back(cp);
  }
  const init::WindowOptions& w = cfg.init.window;
  if (settings.initialize && res.aided_s < w.start_s + w.min_length_s) {
    throw std::invalid_argument(fmt::format(
        "demo: the GNSS-aided part (simulation.duration_s = {} s) is shorter than the initialization window "
        "needs (init.window.start_s + init.window.min_length_s = {} s)",
        res.aided_s, w.start_s + w.min_length_s));
  }

  // The voyage: the aided part, then the outage (GNSS fixes removed). The
  // speed log is simulated throughout for the second case (each sensor has its own random stream, so this
  // changes no other sample).
  SimulatorConfig& sc = cfg.simulation;
  const double aided_s = res.aided_s;
  if (settings.outage_s > 0.0) {
    const double total_s = aided_s + settings.outage_s;
    // The configured (or default) legs cover the aided part; after them the ship would hold its last course.
    // The outage gets manoeuvres of its own: the default profile's legs sized to the outage.
    double legs_s = 0.0;
    for (const VoyageLeg& leg : sc.voyage.legs) legs_s += leg.duration_s;
    // NOTE: sized to at least 1200 s: the profile raises its limits for shorter voyages, but the voyage keeps
    // the aided part's limits, with which the manoeuvres of a shorter profile would not fit their legs (legs
    // past the end of the voyage are simply not reached).
    if (legs_s < total_s) {
      for (VoyageLeg leg : default_voyage_profile(std::max(total_s - legs_s, 1200.0)).legs) sc.voyage.legs.push_back(leg);
    }
    sc.duration_s = total_s;
    sc.speed_log.enabled = true;
  }
  report(0.0, "simulating");
  const auto t_sim = Clock::now();
  auto voyage_ptr = std::make_shared<SimulatedVoyage>(simulate_voyage(sc));
  SimulatedVoyage& voyage = *voyage_ptr;
  const TimeNs t0_ns = voyage.imu.empty() ? 0 : voyage.imu.front().t_ns;
  const TimeNs t_outage_ns = settings.outage_s > 0.0 ? t0_ns + from_seconds(aided_s) : TimeNs{INT64_MAX};
  // The outage: no GNSS fix from its start on.
  voyage.gnss.erase(std::remove_if(voyage.gnss.begin(), voyage.gnss.end(),
                                   [&](const GnssFix& f) { return f.t_ns >= t_outage_ns; }),
                    voyage.gnss.end());
  res.simulate_wall_s = since(t_sim);
  res.imu_samples = voyage.imu.size();
  res.gnss_fixes = voyage.gnss.size();
  res.headings = voyage.heading.size();
  res.speed_log_samples = voyage.speed_log.size();
  // The truth of the bias tables is the realised mean bias over the aided part (the initialization window),
  // not over the whole voyage: the bias wanders (random walk + Gauss-Markov). The simulator reports the mean
  // over its run, so the aided part is simulated alone for it; every sensor has its own random stream and the
  // legs of the aided part are unchanged, so its samples are the same as the first part of `voyage`.
  res.truth = settings.outage_s > 0.0 ? truth_biases_of(simulate_voyage(cfg_in.simulation)) : truth_biases_of(voyage);

  if (settings.initialize) {
    report(0.1, "initializing (" + cfg.init.strategy + ")");
    const auto t_init = Clock::now();
    const init::StrategyRegistry registry = make_strategy_registry(cfg);
    init::InitWindow data;
    data.imu = voyage.imu;
    data.gnss = voyage.gnss;
    data.heading = voyage.heading;
    data.start_ns = t0_ns;
    // [t0, t_outage]: the IMU sample at the outage's start is the window's last (the GNSS fix there is gone).
    data.end_ns = (settings.outage_s > 0.0 ? t_outage_ns : voyage.imu.back().t_ns) + 1;
    init::InitConfig ic = init_config_of(cfg);
    ic.window.length_s = std::min(ic.window.length_s, aided_s - ic.window.start_s);  // the aided part only
    init::InitRunOptions iro;
    iro.navigator.alignment = cfg.filter.alignment;
    iro.compare_all = settings.compare_strategies;
    iro.xy_compare = settings.xy_compare;
    iro.xy_landscape_points = settings.xy_landscape_points;
    res.init = init::run_initialization(ic, cfg.filter.ekf, data, registry, iro);
    res.init_wall_s = since(t_init);
  }

  // The cases: initialization (when run), conventional EKF convergence, zero; gyrocompass only, then with the
  // speed log (outage only).
  std::vector<CaseSpec> specs;
  for (bool log : {false, true}) {
    if (log && settings.outage_s <= 0.0) continue;
    for (BiasStart s : kBiasStarts) {
      if (s == BiasStart::kInitialization && !res.init) continue;
      if (s == BiasStart::kZero && settings.outage_s <= 0.0) continue;  // nothing to compare without an outage
      specs.push_back({s, log});
    }
  }
  report(0.6, "navigating");
  const auto t_nav = Clock::now();
  res.cases.resize(specs.size());
  unsigned threads = settings.threads != 0 ? settings.threads : std::max(1u, std::thread::hardware_concurrency());
  threads = std::min<unsigned>(threads, static_cast<unsigned>(specs.size()));
  std::atomic<std::size_t> next{1};  // case 0 (with on_solution) runs on this thread
  std::atomic<std::size_t> done{0};
  std::exception_ptr failure;
  std::atomic<bool> failed{false};
  const auto work = [&](std::size_t i, const std::function<void(const filters::NavSolution&)>& cb) {
    try {
      res.cases[i] = navigate_case(specs[i], cfg, voyage, res.init, t_outage_ns, res.checkpoints_s, res.truth.bias, cb);
    } catch (...) {
      if (!failed.exchange(true)) failure = std::current_exception();
    }
    ++done;
  };
  const auto worker = [&] {
    for (std::size_t i = next++; i < specs.size(); i = next++) work(i, {});
  };
  std::vector<std::thread> pool;
  for (unsigned k = 1; k < threads; ++k) pool.emplace_back(worker);
  if (!specs.empty()) work(0, on_solution);
  report(0.6 + 0.4 * static_cast<double>(done) / static_cast<double>(std::max<std::size_t>(1, specs.size())),
         "navigating");
  worker();  // this thread helps with what is left
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  res.navigate_wall_s = since(t_nav);
  res.voyage = std::move(voyage_ptr);
  report(1.0, "done");
  return res;
}

}  // namespace shipnav::app

#include "app/engine.hpp"

#include <atomic>
#include <chrono>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include "app/init_setup.hpp"
#include "app/run.hpp"
#include "filters/navigator.hpp"
#include "init/initializer.hpp"

namespace shipnav {

const char* to_string(InitPhase p) {
  switch (p) {
    case InitPhase::kOff: return "off";
    case InitPhase::kCollecting: return "collecting";
    case InitPhase::kRunning: return "running";
    case InitPhase::kApplied: return "applied";
    case InitPhase::kFailed: return "failed";
  }
  return "?";
}

namespace {

/// The initialization window's samples, owned (the worker reads them while the IMU path goes on).
struct WindowData {
  std::vector<ImuSample> imu;
  std::vector<GnssFix> gnss;
  std::vector<HeadingSample> heading;
  std::vector<SpeedLogSample> speed_log;
  TimeNs start_ns = 0, end_ns = 0;
};

/// What the initialization produced (worker -> IMU thread).
struct InitOutcome {
  bool ok = false;
  std::string error;
  std::optional<init::InitResult> result;
  std::optional<init::InitReport> report;
  double seconds = 0.0;
};

}  // namespace

struct Engine::Impl {
  io::Config cfg;
  EngineCallbacks cb;
  EngineOptions opt;
  init::InitConfig init_cfg;
  std::shared_ptr<const init::StrategyRegistry> registry;
  std::unique_ptr<filters::Navigator> nav;
  bool finished = false;

  // Health changes.
  bool have_health = false;
  filters::FilterMode last_mode = filters::FilterMode::kUninitialized;
  std::uint32_t last_alerts = 0;

  // Initialization.
  WindowData window;
  bool window_open = false;  ///< first IMU sample seen, collecting
  std::thread worker;
  std::atomic<bool> outcome_ready{false};
  InitOutcome outcome;  ///< written by the worker before outcome_ready is set

  mutable std::mutex status_mutex;  // guards status and latest
  InitStatus status;
  std::optional<filters::NavSolution> latest;

  void on_solution(const filters::NavSolution& s) {
    {
      std::lock_guard<std::mutex> lock(status_mutex);
      latest = s;
    }
    if (cb.on_state) cb.on_state(s);
    if (!have_health || s.mode != last_mode || s.alerts != last_alerts) {
      have_health = true;
      last_mode = s.mode;
      last_alerts = s.alerts;
      if (cb.on_health) cb.on_health(s.health);
    }
  }

  TimeNs latest_time() const {
    std::lock_guard<std::mutex> lock(status_mutex);
    return latest ? latest->t_ns : 0;
  }

  InitPhase phase() const {
    std::lock_guard<std::mutex> lock(status_mutex);
    return status.phase;
  }

  /// Runs the initialization over the window (on the worker or inline). Never throws.
  static InitOutcome initialize(const io::Config& cfg, const init::InitConfig& ic, const init::StrategyRegistry& reg,
                                const WindowData& w) {
    InitOutcome o;
    const auto t0 = std::chrono::steady_clock::now();
    try {
      init::InitWindow data;
      data.imu = w.imu;
      data.gnss = w.gnss;
      data.heading = w.heading;
      data.speed_log = w.speed_log;
      data.start_ns = w.start_ns;
      data.end_ns = w.end_ns + 1;  // the window is [start, end], its last IMU sample at `end`
      init::InitRunOptions ro;
      ro.navigator.alignment = cfg.filter.alignment;
      o.result = init::run_initialization(ic, cfg.filter.ekf, data, reg, ro);
      o.report = init::make_init_report(*o.result);
      o.ok = true;
    } catch (const std::exception& e) {
      o.error = e.what();
    }
    o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return o;
  }

  /// Applies a finished initialization before the sample at t_ns is pushed (IMU thread).
  void apply_outcome(TimeNs t_ns) {
    if (worker.joinable()) worker.join();
    outcome_ready = false;
    {
      std::lock_guard<std::mutex> lock(status_mutex);
      status.seconds = outcome.seconds;
      if (!outcome.ok) {
        status.phase = InitPhase::kFailed;
        status.error = outcome.error;
      } else {
        status.phase = InitPhase::kApplied;
        status.applied_at_ns = t_ns;
      }
    }
    if (!outcome.ok) return;
    nav->reseed_biases(outcome.result->seed, outcome.result->final_estimate.observable);
    if (cb.on_init_report) cb.on_init_report(*outcome.report);
  }

  void start_initialization() {
    {
      std::lock_guard<std::mutex> lock(status_mutex);
      status.phase = InitPhase::kRunning;
    }
    window_open = false;
    if (opt.init == InitExecution::kInline) {
      outcome = initialize(cfg, init_cfg, *registry, window);
      window = {};
      outcome_ready = true;
      return;
    }
    // The worker owns the window's samples and a copy of what it needs; the IMU path goes on at once.
    auto w = std::make_shared<WindowData>(std::move(window));
    window = {};
    worker = std::thread([this, w, reg = registry, c = cfg, ic = init_cfg] {
      InitOutcome o = initialize(c, ic, *reg, *w);
      outcome = std::move(o);
      outcome_ready.store(true, std::memory_order_release);
    });
  }

  /// Every sample: the window bookkeeping and a finished initialization, before the filter sees it.
  template <class T>
  void before(const T& s, bool is_imu) {
    if (outcome_ready.load(std::memory_order_acquire)) apply_outcome(s.t_ns);
    if (opt.init == InitExecution::kOff) return;
    if (phase() != InitPhase::kCollecting) return;
    if (!window_open) {
      if (!is_imu) return;  // the window starts at the first IMU sample (init.window.start_s after it)
      window_open = true;
      window.start_ns = s.t_ns + from_seconds(init_cfg.window.start_s);
      window.end_ns = window.start_ns + from_seconds(init_cfg.window.length_s);
      std::lock_guard<std::mutex> lock(status_mutex);
      status.window_start_ns = window.start_ns;
      status.window_end_ns = window.end_ns;
    }
    if (s.t_ns > window.end_ns) {  // the window [start, end] is complete
      start_initialization();
      if (outcome_ready.load(std::memory_order_acquire)) apply_outcome(s.t_ns);  // inline: at once
    }
  }

  void collect(const ImuSample& s) {
    if (window_open && s.t_ns >= window.start_ns && s.t_ns <= window.end_ns) window.imu.push_back(s);
  }
  void collect(const GnssFix& s) {
    if (window_open && s.t_ns >= window.start_ns && s.t_ns <= window.end_ns) window.gnss.push_back(s);
  }
  void collect(const HeadingSample& s) {
    if (window_open && s.t_ns >= window.start_ns && s.t_ns <= window.end_ns) window.heading.push_back(s);
  }
  void collect(const SpeedLogSample& s) {
    if (window_open && s.t_ns >= window.start_ns && s.t_ns <= window.end_ns) window.speed_log.push_back(s);
  }

  template <class T>
  void push(const T& s, bool is_imu) {
    if (finished) return;
    before(s, is_imu);
    collect(s);
    nav->push(s);
  }
};

Engine::Engine(const io::Config& config, EngineCallbacks callbacks, EngineOptions options)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.cfg = config;
  m.cb = std::move(callbacks);
  m.opt = std::move(options);
  m.status.phase = m.opt.init == InitExecution::kOff ? InitPhase::kOff : InitPhase::kCollecting;
  if (m.opt.init != InitExecution::kOff) {
    auto reg = std::make_shared<init::StrategyRegistry>(app::make_strategy_registry(m.cfg));
    if (m.opt.register_strategies) m.opt.register_strategies(*reg);
    m.init_cfg = app::init_config_of(m.cfg);
    m.init_cfg.validate();
    // Unknown names fail here, before any data, with the registered names in the message.
    (void)reg->create_strategy(m.init_cfg.strategy, init::StrategyParams(m.init_cfg.params));
    if (!m.init_cfg.xy.method.empty()) {
      (void)reg->create_refiner(m.init_cfg.xy.method, init::StrategyParams(m.init_cfg.xy.params, "init.xy"));
    }
    m.registry = std::move(reg);
    m.status.strategy = m.init_cfg.strategy;
    m.status.xy_method = m.init_cfg.xy.method;
  }
  m.nav = std::make_unique<filters::Navigator>(m.cfg.filter.ekf, app::navigator_options(m.cfg),
                                               [&m](const filters::NavSolution& s) { m.on_solution(s); });
}

std::unique_ptr<Engine> Engine::from_file(const std::string& config_path, EngineCallbacks callbacks,
                                          EngineOptions options) {
  return std::make_unique<Engine>(io::load_config_file(config_path), std::move(callbacks), std::move(options));
}

Engine::~Engine() {
  if (impl_ && impl_->worker.joinable()) impl_->worker.join();
}

void Engine::push(const ImuSample& s) { impl_->push(s, true); }
void Engine::push(const GnssFix& f) { impl_->push(f, false); }
void Engine::push(const HeadingSample& h) { impl_->push(h, false); }
void Engine::push(const SpeedLogSample& s) { impl_->push(s, false); }

void Engine::finish() {
  Impl& m = *impl_;
  if (m.finished) return;
  // The data ended inside the window: initialize on what was collected (init.window.clip_to_data decides
  // whether a shorter window is acceptable; too short a window is reported as a failure).
  if (m.phase() == InitPhase::kCollecting && m.window_open) {
    m.window.end_ns = m.window.imu.empty() ? m.window.start_ns : m.window.imu.back().t_ns;
    m.opt.init = InitExecution::kInline;
    m.start_initialization();
  }
  if (m.worker.joinable()) m.worker.join();
  if (m.outcome_ready.load()) m.apply_outcome(m.latest_time());
  m.nav->finish();
  m.finished = true;
}

bool Engine::initialized() const { return impl_->nav->initialized(); }

std::optional<filters::NavSolution> Engine::latest_solution() const {
  std::lock_guard<std::mutex> lock(impl_->status_mutex);
  return impl_->latest;
}

InitStatus Engine::init_status() const {
  std::lock_guard<std::mutex> lock(impl_->status_mutex);
  return impl_->status;
}

const io::Config& Engine::config() const { return impl_->cfg; }

}  // namespace shipnav

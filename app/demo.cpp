#include "app/demo.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ostream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "app/dds_publisher.hpp"
#include "app/demo_output.hpp"
#include "app/outage_demo.hpp"
#include "app/voyage_summary.hpp"
#include "init/init_report.hpp"
#include "io/init_report_writer.hpp"
#include "nav/rotation.hpp"

namespace shipnav::app {

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kR2D = rot::kRadToDeg;

/// A one-line progress bar, redrawn in place ("\r"); cleared at 100 %.
class ProgressBar {
 public:
  ProgressBar(std::ostream& err, bool enabled) : err_(err), enabled_(enabled) {}
  void operator()(double fraction, const std::string& stage) {
    if (!enabled_) return;
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(std::clamp(fraction, 0.0, 1.0) * kWidth + 0.5);
    if (fraction >= 1.0) {
      err_ << "\r\033[K" << std::flush;
      return;
    }
    fmt::print(err_, "\r[{:<{}}] {:3.0f}% {:<40}", std::string(static_cast<std::size_t>(filled), '#'), kWidth,
               100.0 * fraction, stage);
    err_ << std::flush;
  }

 private:
  std::ostream& err_;
  bool enabled_;
};

const char* aiding_name(bool speed_log) { return speed_log ? "gyrocompass + speed log" : "gyrocompass"; }

/// A horizontal drift in metres below 10 km, else in nautical miles.
std::string drift_text(double m) {
  if (!std::isfinite(m)) return "-";
  return m < 10000.0 ? fmt::format("{:.0f} m", m) : fmt::format("{:.1f} NM", m / kNauticalMileM);
}

std::string checkpoint_label(double s) {
  return std::fmod(s, 60.0) == 0.0 ? fmt::format("{:.0f} min", s / 60.0) : fmt::format("{:.0f} s", s);
}

void print_aided_accuracy(std::ostream& out, const OutageCase& c) {
  const filters::TruthErrorStats& st = c.aided;
  fmt::print(out, "  accuracy against truth over {} epochs (RMS / max):\n", st.epochs);
  fmt::print(out, "    horizontal position  {:8.3f} / {:8.3f} m\n", st.horizontal_rms_m, st.horizontal_max_m);
  fmt::print(out, "    height               {:8.3f} / {:8.3f} m\n", st.position_ned_m.rms.z(), st.position_ned_m.max_abs.z());
  fmt::print(out, "    velocity N, E        {:8.4f}, {:.4f} m/s\n", st.velocity_ned_mps.rms.x(), st.velocity_ned_mps.rms.y());
  fmt::print(out, "    roll, pitch          {:8.4f}, {:.4f} deg\n", st.rpy_rad.rms.x() * kR2D, st.rpy_rad.rms.y() * kR2D);
  fmt::print(out, "    heading              {:8.4f} / {:8.4f} deg\n", st.rpy_rad.rms.z() * kR2D, st.rpy_rad.max_abs.z() * kR2D);
  fmt::print(out, "    inside 3 sigma (N E D position): {:.1f}% {:.1f}% {:.1f}%\n", 100 * st.position_ned_m.inside_3sigma.x(),
             100 * st.position_ned_m.inside_3sigma.y(), 100 * st.position_ned_m.inside_3sigma.z());
}

void print_outage_table(std::ostream& out, const OutageDemoResult& r) {
  fmt::print(out, "\nGNSS outage of {:.0f} min: horizontal drift from the truth\n", r.outage_s / 60.0);
  fmt::print(out, "  {:<16} {:<24}", "bias start", "aiding");
  for (double cp : r.checkpoints_s) fmt::print(out, " {:>10}", checkpoint_label(cp));
  fmt::print(out, " {:>10} {:>10}  {}\n", "end", "3 sigma", r.outage_s >= 3600.0 ? "inside 1 NM after 1 h" : "inside 1 NM at the end");
  for (const OutageCase& c : r.cases) {
    fmt::print(out, "  {:<16} {:<24}", to_string(c.start), aiding_name(c.speed_log));
    for (double d : c.drift_m) fmt::print(out, " {:>10}", drift_text(d));
    fmt::print(out, " {:>10} {:>10}  {}\n", drift_text(c.final_drift_m), drift_text(3.0 * c.final_sigma_h_m),
               c.inside_1nm() ? "yes" : "no");
  }
  fmt::print(out, "  (1 NM = {:.0f} m; \"3 sigma\" is the filter's own horizontal 3-sigma at the end, mode {})\n",
             kNauticalMileM, r.cases.empty() ? "-" : filters::to_string(r.cases.front().mode_in_outage));
}

void print_bias_at_outage(std::ostream& out, const OutageDemoResult& r, bool outage) {
  fmt::print(out, "\nBiases the filter {} (error against the realised mean over the aided part)\n",
             outage ? "held when GNSS was lost" : "had at the end");
  fmt::print(out, "  {:<16} {:>10} {:>10} {:>10}   {:>10} {:>10} {:>10}\n", "bias start", "gyro x", "gyro y", "gyro z",
             "accel x", "accel y", "accel z");
  fmt::print(out, "  {:<16} {:>32}   {:>32}\n", "", "error [deg/s]", "error [m/s^2]");
  for (const OutageCase& c : r.cases) {
    if (c.speed_log) continue;  // the aided part is the same with and without the log for the bias start
    const init::Vector6d& e = c.bias_error_at_outage;
    fmt::print(out, "  {:<16} {:>+10.5f} {:>+10.5f} {:>+10.6f}   {:>+10.5f} {:>+10.5f} {:>+10.6f}\n", to_string(c.start),
               e[0] * kR2D, e[1] * kR2D, e[2] * kR2D, e[3], e[4], e[5]);
  }
  const init::Vector6d& t = r.truth.bias;
  fmt::print(out, "  {:<16} {:>+10.5f} {:>+10.5f} {:>+10.6f}   {:>+10.5f} {:>+10.5f} {:>+10.6f}\n", "(truth)", t[0] * kR2D,
             t[1] * kR2D, t[2] * kR2D, t[3], t[4], t[5]);
}

int single_run(const DemoOptions& opt, std::ostream& out, std::ostream& err) {
  OutageDemoSettings settings;
  settings.outage_s = opt.outage_s;
  const init::WindowOptions& w = opt.config.init.window;
  settings.initialize = opt.outage_s > 0.0 || opt.config.simulation.duration_s >= w.start_s + w.min_length_s;
  // Files for the report: every strategy's estimate and residuals; on request the other X/Y refiner and the
  // landscape.
  settings.compare_strategies = !opt.out_dir.empty();
  if (opt.xy_landscape_points > 0) {
    if (opt.config.init_xy.method == init::XyMethod::kNone) {
      throw std::invalid_argument("demo --xy-landscape needs an X/Y refiner (init.xy.method)");
    }
    settings.xy_landscape_points = opt.xy_landscape_points;
    settings.xy_compare = {"xy_ceres", "xy_grid"};  // the selected one is skipped
  }

  DdsPublisher dds(opt.config.dds);  // dds.enabled: publish the first case's solutions as they come
  ProgressBar bar(err, opt.progress);
  const auto t_nav = Clock::now();
  TimeNs t_first = 0;
  bool first = true;
  const OutageDemoResult r = run_outage_demo(opt.config, settings, std::ref(bar), [&](const filters::NavSolution& s) {
    if (first) {
      t_first = s.t_ns;
      first = false;
    }
    if (opt.speed > 0.0) {
      std::this_thread::sleep_until(t_nav + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(
                                                to_seconds(s.t_ns - t_first) / opt.speed)));
    }
    dds.publish(s);
  });
  const std::string dds_line = dds.finish(2.0);
  const SimulatedVoyage& voyage = *r.voyage;
  const double total_s = r.aided_s + r.outage_s;

  fmt::print(out, "shipnav demo\n============\n\n");
  print_summary(out, voyage, summarize(voyage));
  fmt::print(out, "\n  simulated in {:.2f} s wall ({:.0f}x real time)\n", r.simulate_wall_s, total_s / r.simulate_wall_s);
  if (r.outage_s > 0.0) {
    fmt::print(out,
               "\nScenario: GNSS for the first {:.1f} min (the initialization window), then a GNSS outage of "
               "{:.1f} min; the gyrocompass throughout; a speed log (bottom track) in the second case.\n",
               r.aided_s / 60.0, r.outage_s / 60.0);
  }
  if (r.init) {
    fmt::print(out, "\nInitialization: strategy {}, X/Y refinement {} ({:.1f} s wall)\n", r.init->strategy,
               r.init->xy_method.empty() ? "none" : r.init->xy_method, r.init_wall_s);
  } else {
    fmt::print(out,
               "\nInitialization: skipped (the aided part, {:.0f} s, is shorter than init.window.start_s + "
               "init.window.min_length_s = {:.0f} s)\n",
               r.aided_s, w.start_s + w.min_length_s);
  }

  const OutageCase* main_case = r.cases.empty() ? nullptr : &r.cases.front();
  fmt::print(out, "\nNavigation with GNSS (INS/GNSS/gyrocompass EKF, {} states, biases from {})\n",
             opt.config.filter.ekf.estimate_scale_factors ? 21 : 15,
             main_case ? to_string(main_case->start) : "-");
  if (main_case == nullptr || !main_case->initialized) {
    fmt::print(out, "  the filter could not align on this voyage\n");
    return 1;
  }
  if (!dds_line.empty()) fmt::print(out, "  {}\n", dds_line);
  fmt::print(out, "  navigated {} cases in {:.2f} s wall ({:.0f}x real time each); aligned at +{:.1f} s; final mode {}\n",
             r.cases.size(), r.navigate_wall_s, total_s * static_cast<double>(r.cases.size()) / r.navigate_wall_s,
             main_case->aligned_after_s, filters::to_string(main_case->final_mode));
  print_aided_accuracy(out, *main_case);
  if (r.outage_s > 0.0) print_outage_table(out, r);
  print_bias_at_outage(out, r, r.outage_s > 0.0);
  if (r.init) {
    fmt::print(out, "\nBias initialization against the injected truth (as `shipnav init` prints it)\n\n");
    out << io::render_init_text(init::make_init_report(*r.init, r.truth));
  }
  if (!opt.out_dir.empty()) {
    fmt::print(out, "\nWrote (plot with /usr/bin/python3 tools/plot_demo.py {}):\n", opt.out_dir);
    for (const std::string& p : write_demo_outputs(r, opt.out_dir)) fmt::print(out, "  {}\n", p);
  }
  return 0;
}

/// Quantile of a sample (linear between order statistics); NaN for an empty one.
double quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const std::size_t i = static_cast<std::size_t>(pos);
  const double f = pos - static_cast<double>(i);
  return i + 1 < v.size() ? v[i] * (1.0 - f) + v[i + 1] * f : v[i];
}

int monte_carlo(const DemoOptions& opt, std::ostream& out, std::ostream& err) {
  if (!(opt.outage_s > 0.0)) throw std::invalid_argument("demo --runs needs an outage (--outage-s > 0)");
  OutageDemoSettings settings;
  settings.outage_s = opt.outage_s;
  ProgressBar bar(err, opt.progress);
  struct Row {
    BiasStart start;
    bool log;
    std::vector<double> final_m;
    std::size_t inside = 0;
  };
  std::vector<Row> rows;
  std::size_t aligned_runs = 0;
  std::vector<std::size_t> beats_zero(2, 0), beats_ekf(2, 0);
  const auto t0 = Clock::now();
  const std::uint64_t seed0 = opt.config.simulation.seed;
  for (std::size_t k = 0; k < opt.runs; ++k) {
    io::Config cfg = opt.config;
    cfg.simulation.seed = seed0 + k;
    const OutageDemoResult r = run_outage_demo(cfg, settings, [&](double f, const std::string& stage) {
      bar((static_cast<double>(k) + std::min(f, 0.999)) / static_cast<double>(opt.runs),
          fmt::format("run {}/{}: {}", k + 1, opt.runs, stage));
    });
    const bool all_aligned = std::all_of(r.cases.begin(), r.cases.end(), [](const OutageCase& c) { return c.initialized; });
    if (!all_aligned) {
      fmt::print(out, "  seed {}: the filter could not align; run left out\n", cfg.simulation.seed);
      continue;
    }
    ++aligned_runs;
    for (const OutageCase& c : r.cases) {
      auto it = std::find_if(rows.begin(), rows.end(), [&](const Row& x) { return x.start == c.start && x.log == c.speed_log; });
      if (it == rows.end()) it = rows.insert(rows.end(), Row{c.start, c.speed_log, {}, 0});
      it->final_m.push_back(c.final_drift_m);
      if (c.inside_1nm()) ++it->inside;
    }
    for (int log = 0; log < 2; ++log) {
      const OutageCase* ours = r.find(BiasStart::kInitialization, log == 1);
      const OutageCase* zero = r.find(BiasStart::kZero, log == 1);
      const OutageCase* ekf = r.find(BiasStart::kEkfConvergence, log == 1);
      if (ours && zero && ours->final_drift_m < zero->final_drift_m) ++beats_zero[static_cast<std::size_t>(log)];
      if (ours && ekf && ours->final_drift_m < ekf->final_drift_m) ++beats_ekf[static_cast<std::size_t>(log)];
    }
  }
  bar(1.0, "done");
  fmt::print(out, "shipnav demo: Monte Carlo over {} voyages (seeds {}..{}), {:.0f} min with GNSS, then a {:.0f} min "
             "outage ({:.0f} s wall)\n\n",
             opt.runs, seed0, seed0 + opt.runs - 1, opt.config.simulation.duration_s / 60.0, opt.outage_s / 60.0,
             std::chrono::duration<double>(Clock::now() - t0).count());
  if (aligned_runs == 0) {
    fmt::print(out, "  no run aligned\n");
    return 1;
  }
  fmt::print(out, "  {:<16} {:<24} {:>14} {:>12} {:>12} {:>12}\n", "bias start", "aiding", "inside 1 NM", "median", "95 %",
             "max");
  for (const Row& row : rows) {
    fmt::print(out, "  {:<16} {:<24} {:>8}/{:<2} {:>3.0f}% {:>12} {:>12} {:>12}\n", to_string(row.start),
               aiding_name(row.log), row.inside, row.final_m.size(),
               100.0 * static_cast<double>(row.inside) / static_cast<double>(row.final_m.size()),
               drift_text(quantile(row.final_m, 0.5)), drift_text(quantile(row.final_m, 0.95)),
               drift_text(quantile(row.final_m, 1.0)));
  }
  fmt::print(out, "  (drift = horizontal error at the end of the outage; {} of {} runs aligned)\n", aligned_runs, opt.runs);
  for (int log = 0; log < 2; ++log) {
    fmt::print(out, "  {}: initialization drifts less than zero biases in {}/{} runs, less than ekf_convergence in {}/{}\n",
               aiding_name(log == 1), beats_zero[static_cast<std::size_t>(log)], aligned_runs,
               beats_ekf[static_cast<std::size_t>(log)], aligned_runs);
  }
  return 0;
}

}  // namespace

int run_demo(const DemoOptions& opt, std::ostream& out, std::ostream& err) {
  if (opt.runs == 0) throw std::invalid_argument("demo: --runs must be >= 1");
  return opt.runs > 1 ? monte_carlo(opt, out, err) : single_run(opt, out, err);
}

}  // namespace shipnav::app

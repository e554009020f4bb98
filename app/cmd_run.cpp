// `shipnav run --config FILE`: navigate recorded files (and live UDP) and write the outputs.
#include <fmt/format.h>
#include <fmt/ostream.h>

#include <atomic>
#include <csignal>
#include <ostream>

#include "app/cli.hpp"
#include "app/command.hpp"
#include "app/run.hpp"
#include "io/init_report_writer.hpp"

namespace shipnav::app {

namespace {

std::atomic<bool> g_stop{false};

extern "C" void on_stop_signal(int) { g_stop.store(true); }

/// SIGINT / SIGTERM set the stop flag for the duration of a run (the run flushes and exits 0); the previous
/// handlers are restored afterwards.
class StopSignals {
 public:
  StopSignals() {
    g_stop.store(false);
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  ~StopSignals() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

}  // namespace

void register_run_command(CLI::App& app, CommandTable& table) {
  CLI::App* sub = app.add_subcommand("run", "navigate recorded files (and live UDP): CSV, NMEA, KML/GPX, summary");
  auto args = add_config_options(sub);
  struct Flags {
    std::string voyage;
    std::string out;
    bool realtime = false;
    double speed = 1.0;
    std::string bias_seed;
  };
  auto flags = std::make_shared<Flags>();
  sub->add_option("--voyage", flags->voyage, "a `shipnav simulate` directory (sets input.voyage_dir)");
  sub->add_option("--out", flags->out, "output directory (sets output.directory)");
  sub->add_flag("--realtime", flags->realtime, "pace the replay at real time (needed for UDP input)");
  sub->add_option("--speed", flags->speed, "with --realtime: replay this many times faster than real time")
      ->check(CLI::Range(0.01, 1000.0));
  sub->add_option("--bias-seed", flags->bias_seed,
                  "seed the EKF's biases (and their sigmas) from an init report: `shipnav init --out DIR` writes "
                  "DIR/init_report.json");
  table.add(sub, [args, flags](std::ostream& out, std::ostream& err) {
    ConfigArgs a = *args;
    if (!flags->voyage.empty()) a.overrides.push_back("input.voyage_dir=" + flags->voyage);
    if (!flags->out.empty()) a.overrides.push_back("output.directory=" + flags->out);
    RunOptions opt;
    opt.config = a.resolve();
    opt.realtime = flags->realtime;
    opt.speed = flags->speed;
    opt.stop = &g_stop;
    if (!flags->bias_seed.empty()) opt.bias_seed = io::read_bias_seed_file(flags->bias_seed);
    StopSignals signals;
    const RunSummary s = run_navigation(opt);
    print_run_summary(out, s);
    if (s.interrupted) fmt::print(err, "shipnav run: stopped by signal; outputs flushed\n");
    if (!s.problems.empty()) return kExitRuntime;
    return kExitOk;
  });
}

}  // namespace shipnav::app

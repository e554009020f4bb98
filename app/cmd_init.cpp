// `shipnav init --config FILE [--compare-all] [--truth FILE] [--out DIR]`: run only the bias initialization and
// print the paper's tables (estimated biases, residual mean / median / RMS, correlations; with a truth, the
// errors), optionally writing them as text, Markdown and JSON into DIR.
#include <fmt/format.h>
#include <fmt/ostream.h>

#include <memory>
#include <optional>
#include <ostream>
#include <string>

#include "app/cli.hpp"
#include "app/command.hpp"
#include "app/init_setup.hpp"
#include "init/init_report.hpp"
#include "init/initializer.hpp"
#include "io/init_report_writer.hpp"
#include "nav/simulator.hpp"

namespace shipnav::app {

namespace {

struct InitArgs {
  bool compare_all = false;
  std::string truth;
  std::string out_dir;
};

}  // namespace

void register_init_command(CLI::App& app, CommandTable& table) {
  CLI::App* sub = app.add_subcommand(
      "init", "run only the bias initialization and print the paper's tables (biases, residuals, correlations)");
  auto args = add_config_options(sub);
  auto a = std::make_shared<InitArgs>();
  sub->add_flag("--compare-all", a->compare_all, "run every strategy (init.compare, or all registered) side by side");
  sub->add_option("--truth", a->truth,
                  "truth biases for the error tables: the simulator's injected.json or {gyro_bias_dps, "
                  "accel_bias_mps2} (default with simulated input: the simulation's own)");
  sub->add_option("--out", a->out_dir, "also write init_report.txt / .md / .json into this directory");
  table.add(sub, [args, a](std::ostream& out, std::ostream&) {
    const io::Config cfg = args->resolve();
    const init::StrategyRegistry registry = make_strategy_registry(cfg);

    // NOTE: until file inputs are wired in (the integrator's `input` section), the data come from the
    // configured simulation; its truth is then the realised mean bias of the simulated IMU.
    const SimulatedVoyage voyage = simulate_voyage(cfg.simulation);
    init::InitWindow data;
    data.imu = voyage.imu;
    data.gnss = voyage.gnss;
    data.heading = voyage.heading;
    data.speed_log = voyage.speed_log;

    init::InitRunOptions ro;
    ro.compare_all = a->compare_all;
    ro.navigator.alignment = cfg.filter.alignment;
    const init::InitResult result = init::run_initialization(init_config_of(cfg), cfg.filter.ekf, data, registry, ro);

    std::optional<init::TruthBiases> truth;
    if (!a->truth.empty()) {
      truth = io::read_truth_file(a->truth);
    } else {
      truth = truth_biases_of(voyage);
    }
    const init::InitReport report = init::make_init_report(result, truth);
    out << io::render_init_text(report);
    if (!a->out_dir.empty()) {
      const io::InitReportFiles files = io::write_init_report(report, a->out_dir);
      fmt::print(out, "\nWrote:\n");
      for (const std::string& p : files.paths) fmt::print(out, "  {}\n", p);
    }
    return kExitOk;
  });
}

}  // namespace shipnav::app

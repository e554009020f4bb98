// `shipnav demo`: simulate a voyage in memory, initialize, navigate a GNSS outage from three ways of starting
// it and report (no files needed); `--runs N` for a Monte Carlo over seeds.
#include <fmt/format.h>

#include <cstdint>
#include <optional>

#include <unistd.h>
#include <ostream>

#include "app/command.hpp"
#include "app/demo.hpp"

namespace shipnav::app {

void register_demo_command(CLI::App& app, CommandTable& table) {
  CLI::App* sub = app.add_subcommand("demo", "simulate a voyage in memory and report (no files needed)");
  auto args = add_config_options(sub);
  struct Extra {
    std::optional<std::uint64_t> seed;
    std::optional<double> duration_s;
    double speed = 0.0;
    double outage_s = 3600.0;
    std::size_t runs = 1;
    std::string out_dir;
    int xy_landscape = 0;
  };
  auto extra = std::make_shared<Extra>();
  sub->add_option("--seed", extra->seed, "simulation seed (overrides simulation.seed)");
  sub->add_option("--duration-s", extra->duration_s,
                  "length of the GNSS-aided part, the initialization window [s] (simulation.duration_s, default 1800)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--outage-s", extra->outage_s, "GNSS outage after the aided part [s] (0: none)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--runs", extra->runs,
                  "Monte Carlo: this many voyages (seeds --seed, +1, ...); prints the fraction inside 1 NM after the "
                  "outage for each way of starting it")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  sub->add_option("--out", extra->out_dir,
                  "also write demo_tracks.csv, demo_summary.json and the initialization report here (plot them "
                  "with tools/plot_demo.py)");
  sub->add_option("--xy-landscape", extra->xy_landscape,
                  "also run the other X/Y refiner (xy_grid beside xy_ceres) and evaluate the altitude objective on "
                  "N x N points around their paths (N^2 EKF re-runs, ~0.1 s each), for the landscape plot")
      ->check(CLI::Range(2, 101));
  sub->add_option("--speed", extra->speed,
                  "pace the navigation at this many times real time (0: as fast as possible), e.g. to watch it "
                  "with `shipnav echo` while publishing (--set dds.enabled=true)")
      ->check(CLI::NonNegativeNumber);
  table.add(sub, [args, extra](std::ostream& out, std::ostream& err) {
    // --seed / --duration-s are overrides like any other, so the default voyage is sized to the duration.
    ConfigArgs resolved = *args;
    if (extra->seed) resolved.overrides.push_back(fmt::format("simulation.seed={}", *extra->seed));
    if (extra->duration_s) resolved.overrides.push_back(fmt::format("simulation.duration_s={}", *extra->duration_s));
    DemoOptions demo_opt;
    demo_opt.config = resolved.resolve();
    demo_opt.speed = extra->speed;
    demo_opt.outage_s = extra->outage_s;
    demo_opt.runs = extra->runs;
    demo_opt.out_dir = extra->out_dir;
    demo_opt.xy_landscape_points = extra->xy_landscape;
    demo_opt.progress = ::isatty(STDERR_FILENO) == 1;  // a progress bar on a terminal only
    return run_demo(demo_opt, out, err);
  });
}

}  // namespace shipnav::app

// `shipnav simulate --out DIR`: write a simulated voyage (IMU CSV, NMEA logs, truth, injected errors).
#include <fmt/format.h>
#include <fmt/ostream.h>

#include <ostream>

#include "app/cli.hpp"
#include "app/command.hpp"
#include "app/voyage_summary.hpp"
#include "io/voyage_writer.hpp"
#include "nav/simulator.hpp"

namespace shipnav::app {

void register_simulate_command(CLI::App& app, CommandTable& table) {
  CLI::App* sub =
      app.add_subcommand("simulate", "write a simulated voyage: IMU CSV, NMEA logs, truth, injected errors");
  auto args = add_config_options(sub);
  auto out_dir = std::make_shared<std::string>();
  sub->add_option("--out", *out_dir, "output directory (created if missing)")->required();
  table.add(sub, [args, out_dir](std::ostream& out, std::ostream&) {
    const io::Config cfg = args->resolve();
    const SimulatedVoyage voyage = simulate_voyage(cfg.simulation);
    const io::VoyageFiles files = io::write_voyage(voyage, *out_dir);
    print_summary(out, voyage, summarize(voyage));
    fmt::print(out, "Wrote {}:\n", *out_dir);
    for (const io::WrittenFile& f : files.files) {
      fmt::print(out, "  {:<16} {:>9} lines {:>11} bytes\n", f.name, f.lines, f.bytes);
    }
    return kExitOk;
  });
}

}  // namespace shipnav::app

// `shipnav check-config FILE`: validate a config and print every resolved key.
#include <fmt/format.h>
#include <fmt/ostream.h>

#include <ostream>

#include "app/cli.hpp"
#include "app/command.hpp"

namespace shipnav::app {

void register_check_config_command(CLI::App& app, CommandTable& table) {
  CLI::App* sub = app.add_subcommand("check-config", "validate a config and print the resolved values");
  auto args = std::make_shared<ConfigArgs>();
  sub->add_option("file", args->path, "YAML config")->required();
  sub->add_option("--set", args->overrides, "override a config key")->take_all();
  table.add(sub, [args](std::ostream& out, std::ostream&) {
    const io::Config cfg = args->resolve();
    fmt::print(out, "# {}: valid. Resolved configuration (every key, human units):\n", args->path);
    out << io::to_yaml(cfg);
    return kExitOk;
  });
}

}  // namespace shipnav::app

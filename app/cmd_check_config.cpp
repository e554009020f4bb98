// `shipnav check-config [FILE]`: validate a config and print every resolved key (the defaults without FILE).
#include <fmt/format.h>
#include <fmt/ostream.h>

#include <ostream>

#include "app/cli.hpp"
#include "app/command.hpp"
#include "io/config_schema.hpp"

namespace shipnav::app {

void register_check_config_command(CLI::App& app, CommandTable& table) {
  CLI::App* sub = app.add_subcommand("check-config", "validate a config and print the resolved values");
  auto args = std::make_shared<ConfigArgs>();
  struct Flags {
    bool annotate = false;
    bool schema_markdown = false;
  };
  auto flags = std::make_shared<Flags>();
  sub->add_option("file", args->path, "YAML config (default: the built-in defaults)")->check(CLI::ExistingFile);
  sub->add_option("--set", args->overrides, "override a config key")->take_all();
  sub->add_flag("--annotate", flags->annotate, "print unit, doc and range beside every key (as configs/default.yaml)");
  sub->add_flag("--schema-markdown", flags->schema_markdown,
                "print the reference tables of docs/CONFIG.md instead (scripts/regen_config_reference.sh)");
  table.add(sub, [args, flags](std::ostream& out, std::ostream&) {
    if (flags->schema_markdown) {
      out << io::schema_markdown();
      return kExitOk;
    }
    const io::Config cfg = args->resolve();
    if (!flags->annotate) {
      fmt::print(out, "# {}: valid. Resolved configuration (every key, human units):\n",
                 args->path.empty() ? std::string("<defaults>") : args->path);
    }
    out << io::to_yaml(cfg, io::YamlOptions{flags->annotate});
    return kExitOk;
  });
}

}  // namespace shipnav::app

#pragma once
/// @file
/// @brief How a `shipnav` subcommand plugs into the command line: each subcommand lives in its own file
/// `app/cmd_<name>.cpp` with a `register_<name>_command(CLI::App&, CommandTable&)` that adds its options and
/// its runner; app/cli.cpp calls the registrations in help order and runs the chosen one.
#include <CLI/CLI.hpp>

#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "io/config.hpp"

namespace shipnav::app {

/// Runs a parsed subcommand; returns the process exit code (kExitOk / kExitRuntime / kExitUsage). May throw
/// io::ConfigError, std::invalid_argument (both reported as usage errors, exit 2) or any std::exception
/// (runtime error, exit 1).
using CommandRunner = std::function<int(std::ostream& out, std::ostream& err)>;

/// The registered subcommands.
class CommandTable {
 public:
  void add(CLI::App* sub, CommandRunner run) { entries_.push_back({sub, std::move(run)}); }
  /// The runner of the subcommand that was parsed, or nullptr.
  const CommandRunner* chosen() const {
    for (const auto& e : entries_) {
      if (e.sub->parsed()) return &e.run;
    }
    return nullptr;
  }

 private:
  struct Entry {
    CLI::App* sub;
    CommandRunner run;
  };
  std::vector<Entry> entries_;
};

/// `--config FILE` and `--set key=value ...`, shared by every subcommand that reads a config.
struct ConfigArgs {
  std::string path;                    ///< empty: built-in defaults
  std::vector<std::string> overrides;  ///< applied after the file, in order
  /// The config from the file (or the defaults) plus the overrides. Throws io::ConfigError.
  io::Config resolve() const;
};

/// Adds --config (optional unless `required`) and --set to `sub`; the returned args are filled on parse and
/// live as long as the command table (shared ownership with the runner that captures them).
std::shared_ptr<ConfigArgs> add_config_options(CLI::App* sub, bool required = false);

void register_demo_command(CLI::App& app, CommandTable& table);
void register_run_command(CLI::App& app, CommandTable& table);
void register_simulate_command(CLI::App& app, CommandTable& table);
void register_check_config_command(CLI::App& app, CommandTable& table);
void register_init_command(CLI::App& app, CommandTable& table);
#ifdef SHIPNAV_HAVE_DDS
void register_echo_command(CLI::App& app, CommandTable& table);
#endif

}  // namespace shipnav::app

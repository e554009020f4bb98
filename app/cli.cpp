#include "app/cli.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ostream.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <exception>
#include <memory>
#include <ostream>
#include <stdexcept>
#include <string>

#include "app/command.hpp"
#include "io/config.hpp"

namespace shipnav::app {

namespace {

void set_log_level(const std::string& level) {
  // Created once per process (run_cli may be called repeatedly, e.g. by tests).
  std::shared_ptr<spdlog::logger> logger = spdlog::get("shipnav");
  if (!logger) logger = spdlog::stderr_color_mt("shipnav");
  spdlog::set_default_logger(logger);
  spdlog::set_level(spdlog::level::from_str(level));
}

}  // namespace

int run_cli(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  CLI::App app{"shipnav: INS/GNSS/gyrocompass navigation engine for ships, with TG-based IMU bias initialization"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "shipnav 0.1.0");
  std::string log_level = "warn";
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error, off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "critical", "off"}));

  // One registration per subcommand (app/cmd_<name>.cpp), in the order `shipnav --help` lists them.
  CommandTable table;
  register_demo_command(app, table);
  register_run_command(app, table);
  register_simulate_command(app, table);
  register_check_config_command(app, table);
  register_init_command(app, table);
#ifdef SHIPNAV_HAVE_DDS
  register_echo_command(app, table);
#endif

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e, out, err);
    return rc == 0 ? kExitOk : kExitUsage;
  }

  try {
    set_log_level(log_level);
    if (const CommandRunner* run = table.chosen()) return (*run)(out, err);
  } catch (const io::ConfigError& e) {
    fmt::print(err, "shipnav: config error:\n{}\n", e.what());
    return kExitUsage;
  } catch (const std::invalid_argument& e) {
    fmt::print(err, "shipnav: invalid input: {}\n", e.what());
    return kExitUsage;
  } catch (const std::exception& e) {
    fmt::print(err, "shipnav: error: {}\n", e.what());
    return kExitRuntime;
  }
  return kExitUsage;
}

}  // namespace shipnav::app

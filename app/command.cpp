#include "app/command.hpp"

namespace shipnav::app {

io::Config ConfigArgs::resolve() const {
  if (path.empty()) return io::load_config_string("{}", "<defaults>", overrides);
  return io::load_config_file(path, overrides);
}

std::shared_ptr<ConfigArgs> add_config_options(CLI::App* sub, bool required) {
  auto args = std::make_shared<ConfigArgs>();
  CLI::Option* opt = sub->add_option("--config", args->path, "YAML config (default: built-in defaults)")
                         ->check(CLI::ExistingFile);
  if (required) opt->required();
  sub->add_option("--set", args->overrides, "override a config key, e.g. --set simulation.seed=7")->take_all();
  return args;
}

}  // namespace shipnav::app

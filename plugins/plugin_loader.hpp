#pragma once
/// @file
/// @brief Loading of third-party bias strategies from shared libraries (`init.plugin_paths` in the config)
/// through the versioned C entry point of plugins/shipnav_plugin_api.h. Each strategy the library adds is
/// registered in the same StrategyRegistry as the built-ins and adapted to init::BiasInitializer; the
/// library stays loaded as long as a factory or a strategy instance of it exists (shared handle, dlclose at
/// the end).
#include <stdexcept>
#include <string>
#include <vector>

#include "init/registry.hpp"

namespace shipnav::plugins {

/// A plugin could not be loaded: missing / unloadable file (with dlerror's text), missing entry point,
/// incompatible API version, a failed or empty registration, or a name clash. Derives from
/// std::invalid_argument: a bad plugin path is a configuration error (exit code 2 in the CLI).
class PluginLoadError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

struct LoadedPlugin {
  std::string path;
  int api_version = 0;
  std::vector<std::string> strategies;  ///< names added to the registry, in registration order
};

/// Loads `path` (dlopen RTLD_NOW | RTLD_LOCAL; a name without '/' is searched as dlopen does) and registers
/// its strategies. Registration is all-or-nothing: if any strategy is rejected (bad vtable, name already
/// registered) nothing is added. Throws PluginLoadError with a message naming the path.
LoadedPlugin load_strategy_plugin(const std::string& path, init::StrategyRegistry& registry);

/// load_strategy_plugin for each path in order; stops at the first failure (throws).
std::vector<LoadedPlugin> load_strategy_plugins(const std::vector<std::string>& paths,
                                                init::StrategyRegistry& registry);

}  // namespace shipnav::plugins

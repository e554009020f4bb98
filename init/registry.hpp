#pragma once
/// @file
/// @brief The explicit registry of initialization strategies and X/Y refiners, keyed by the config string
/// (`init.strategy`, `init.xy.method`). No static self-registration: plugins/register_builtin.hpp adds the
/// built-in ones, a dlopen'ed third-party library adds its own through the versioned C entry point.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "init/bias_initializer.hpp"
#include "init/strategy_params.hpp"

namespace shipnav::init {

using StrategyFactory = std::function<std::unique_ptr<BiasInitializer>(const StrategyParams&)>;
using RefinerFactory = std::function<std::unique_ptr<XyRefiner>(const StrategyParams&)>;

class StrategyRegistry {
 public:
  /// Throws std::invalid_argument if the name is empty or already registered (kind by kind).
  void add_strategy(const std::string& name, std::string description, StrategyFactory factory);
  void add_refiner(const std::string& name, std::string description, RefinerFactory factory);

  bool has_strategy(const std::string& name) const { return strategies_.count(name) != 0; }
  bool has_refiner(const std::string& name) const { return refiners_.count(name) != 0; }

  /// Creates a strategy; throws std::invalid_argument "unknown init strategy 'x'; registered: a, b, ..."
  /// for an unregistered name, or the factory's error for bad parameters.
  std::unique_ptr<BiasInitializer> create_strategy(const std::string& name, const StrategyParams& params = {}) const;
  std::unique_ptr<XyRefiner> create_refiner(const std::string& name, const StrategyParams& params = {}) const;

  /// Sorted names.
  std::vector<std::string> strategy_names() const;
  std::vector<std::string> refiner_names() const;
  std::string strategy_description(const std::string& name) const;
  std::string refiner_description(const std::string& name) const;

 private:
  template <class F>
  struct Entry {
    std::string description;
    F factory;
  };
  std::map<std::string, Entry<StrategyFactory>> strategies_;
  std::map<std::string, Entry<RefinerFactory>> refiners_;
};

}  // namespace shipnav::init

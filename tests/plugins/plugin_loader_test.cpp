// Third-party strategies through the C plugin API: the in-tree example module (examples/strategy_plugin)
// loads, registers and estimates; a missing file, a library without the entry points and a plugin built for
// another API version give clear errors. The module paths come from examples/strategy_plugin/CMakeLists.txt.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "init/registry.hpp"
#include "plugins/plugin_loader.hpp"
#include "plugins/register_builtin.hpp"
#include "plugins/shipnav_plugin_api.h"
#include "tests/plugins/plugin_test_util.hpp"

#ifndef SHIPNAV_EXAMPLE_PLUGIN
#error "SHIPNAV_EXAMPLE_PLUGIN (path of the example module) must be defined by examples/strategy_plugin/CMakeLists.txt"
#endif

namespace shipnav::plugins {
namespace {

using ::testing::HasSubstr;
using testing::context_for;
using testing::make_series;

init::StrategyRegistry builtin_registry() {
  init::StrategyRegistry r;
  register_builtin_strategies(r);
  return r;
}

/// Direct computation of the example's estimator: mean without the floor(q n) lowest and highest values.
double trimmed_mean(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const auto drop = static_cast<std::size_t>(std::floor(q * static_cast<double>(v.size())));
  double s = 0.0;
  for (std::size_t i = drop; i < v.size() - drop; ++i) s += v[i];
  return s / static_cast<double>(v.size() - 2 * drop);
}

TEST(PluginLoader, ExampleModuleLoadsRegistersAndEstimates) {
  init::StrategyRegistry reg = builtin_registry();
  const LoadedPlugin p = load_strategy_plugin(SHIPNAV_EXAMPLE_PLUGIN, reg);
  EXPECT_EQ(p.api_version, SHIPNAV_PLUGIN_API_VERSION);
  ASSERT_EQ(p.strategies, std::vector<std::string>{"trimmed_mean"});
  ASSERT_TRUE(reg.has_strategy("trimmed_mean"));
  EXPECT_THAT(reg.strategy_description("trimmed_mean"), HasSubstr("example plugin"));
  EXPECT_TRUE(reg.has_strategy("butterworth"));  // beside the built-ins

  // Gaussian noise with a 3 % burst of large outliers: the 10 % trimmed mean is the direct computation.
  std::mt19937_64 rng(9);
  std::normal_distribution<double> n01(0.0, 1.0);
  const auto s = make_series(5000, 10.0, [&](std::size_t a, std::size_t i) {
    return 1e-3 * static_cast<double>(a) + 2e-3 * n01(rng) + (i % 33 == 0 ? 0.5 : 0.0);
  });
  const auto strategy = reg.create_strategy("trimmed_mean", testing::params({{"trim_fraction", "0.1"}}));
  EXPECT_EQ(strategy->name(), "trimmed_mean");
  EXPECT_TRUE(strategy->needs_difference());
  const init::BiasEstimate e = strategy->estimate(context_for(s));
  for (std::size_t a = 0; a < 6; ++a) {
    // Same arithmetic on the same sorted values in the plugin: equal to rounding of a 4000-term sum.
    EXPECT_NEAR(e.bias[static_cast<Eigen::Index>(a)], trimmed_mean(s.diff[a], 0.1), 1e-15) << a;
    EXPECT_GT(e.sigma[static_cast<Eigen::Index>(a)], 0.0);
  }
  EXPECT_FALSE(e.observable[3]);
  EXPECT_FALSE(e.observable[4]);
  EXPECT_TRUE(e.observable[5]);
  ASSERT_EQ(e.warnings.size(), 1u);  // the plugin's message on success becomes a warning
  EXPECT_THAT(e.warnings[0], HasSubstr("trimmed_mean: accel_x / accel_y are not observable"));
}

TEST(PluginLoader, PluginParametersAndErrorsCrossTheBoundaryAsMessages) {
  init::StrategyRegistry reg;
  load_strategy_plugin(SHIPNAV_EXAMPLE_PLUGIN, reg);
  try {
    reg.create_strategy("trimmed_mean", testing::params({{"trim_fractoin", "0.1"}}));
    ADD_FAILURE() << "a misspelt plugin parameter must be an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("trim_fractoin is not a parameter of trimmed_mean (known: trim_fraction)"));
    EXPECT_THAT(e.what(), HasSubstr("init.params"));
  }
  EXPECT_THROW(reg.create_strategy("trimmed_mean", testing::params({{"trim_fraction", "0.7"}})),
               std::invalid_argument);
  // The host checks the series before the plugin sees it (no difference given: a clear error, no call).
  const auto strategy = reg.create_strategy("trimmed_mean");
  try {
    strategy->estimate(init::StrategyContext{});
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("trimmed_mean: no IMU - TG difference series"));
  }
}

TEST(PluginLoader, StrategyOutlivesTheRegistryThatLoadedIt) {
  // The library handle is shared by the factories and the instances: dlclose only after the last one.
  std::unique_ptr<init::BiasInitializer> strategy;
  {
    init::StrategyRegistry reg;
    load_strategy_plugin(SHIPNAV_EXAMPLE_PLUGIN, reg);
    strategy = reg.create_strategy("trimmed_mean");
  }
  const auto s = make_series(100, 10.0, [](std::size_t, std::size_t i) { return static_cast<double>(i % 10); });
  EXPECT_NEAR(strategy->estimate(context_for(s)).bias[0], 4.5, 1e-12);  // 10 % trim of a symmetric 0..9 pattern
}

TEST(PluginLoader, MissingLibraryGivesTheDlerrorText) {
  init::StrategyRegistry reg;
  const std::string path = std::string(SHIPNAV_BINARY_DIR) + "/no/such/plugin.so";
  try {
    load_strategy_plugin(path, reg);
    ADD_FAILURE() << "a missing library must be an error";
  } catch (const PluginLoadError& e) {
    EXPECT_THAT(e.what(), HasSubstr("cannot load strategy plugin '" + path + "'"));
    EXPECT_THAT(e.what(), HasSubstr("No such file or directory"));  // glibc's dlerror text
  }
  EXPECT_TRUE(reg.strategy_names().empty());
  EXPECT_THROW(load_strategy_plugin("", reg), PluginLoadError);
  // A config error for the CLI (exit code 2): PluginLoadError is an invalid_argument.
  EXPECT_THROW(load_strategy_plugin(path, reg), std::invalid_argument);
}

TEST(PluginLoader, LibraryWithoutTheEntryPointIsRefused) {
  init::StrategyRegistry reg;
  try {
    load_strategy_plugin(SHIPNAV_NO_ENTRY_PLUGIN, reg);
    ADD_FAILURE() << "a library without the entry point must be an error";
  } catch (const PluginLoadError& e) {
    EXPECT_THAT(e.what(), HasSubstr("does not export shipnav_plugin_api_version()"));
    EXPECT_THAT(e.what(), HasSubstr("undefined symbol"));  // dlerror text
  }
  EXPECT_TRUE(reg.strategy_names().empty());
}

TEST(PluginLoader, IncompatibleApiVersionIsRefused) {
  init::StrategyRegistry reg;
  try {
    load_strategy_plugin(SHIPNAV_WRONG_VERSION_PLUGIN, reg);
    ADD_FAILURE() << "a plugin built for another API version must be an error";
  } catch (const PluginLoadError& e) {
    EXPECT_THAT(e.what(), HasSubstr("was built for plugin API version 99; this shipnav supports version 1"));
  }
  EXPECT_TRUE(reg.strategy_names().empty());
}

TEST(PluginLoader, NameClashRegistersNothing) {
  init::StrategyRegistry reg;
  load_strategy_plugin(SHIPNAV_EXAMPLE_PLUGIN, reg);
  try {
    load_strategy_plugin(SHIPNAV_EXAMPLE_PLUGIN, reg);
    ADD_FAILURE() << "loading the same strategies twice must be an error";
  } catch (const PluginLoadError& e) {
    EXPECT_THAT(e.what(), HasSubstr("init strategy 'trimmed_mean' is already registered"));
  }
  EXPECT_EQ(reg.strategy_names(), std::vector<std::string>{"trimmed_mean"});
  // load_strategy_plugins stops at the first failure.
  init::StrategyRegistry reg2;
  EXPECT_THROW(load_strategy_plugins({SHIPNAV_EXAMPLE_PLUGIN, "/nonexistent.so"}, reg2), PluginLoadError);
  EXPECT_TRUE(reg2.has_strategy("trimmed_mean"));
}

}  // namespace
}  // namespace shipnav::plugins

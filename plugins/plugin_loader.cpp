#include "plugins/plugin_loader.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <set>
#include <utility>

#include "plugins/shipnav_plugin_api.h"
#include "plugins/strategy_common.hpp"

namespace shipnav::plugins {

namespace {

/// dlclose on the last reference.
struct LibraryHandle {
  void* handle = nullptr;
  explicit LibraryHandle(void* h) : handle(h) {}
  LibraryHandle(const LibraryHandle&) = delete;
  LibraryHandle& operator=(const LibraryHandle&) = delete;
  ~LibraryHandle() {
    if (handle != nullptr) dlclose(handle);
  }
};

std::string dl_error_text() {
  const char* e = dlerror();
  return e != nullptr ? std::string(e) : std::string("unknown dl error");
}

void write_message(char* dst, std::size_t size, const std::string& text) {
  if (dst == nullptr || size == 0) return;
  const std::size_t n = std::min(size - 1, text.size());
  std::memcpy(dst, text.data(), n);
  dst[n] = '\0';
}

std::string bounded_string(const char* s, std::size_t size) {
  return std::string(s, strnlen(s, size));
}

/// A strategy implemented by a plugin's vtable.
class PluginStrategy final : public init::BiasInitializer {
 public:
  PluginStrategy(std::shared_ptr<LibraryHandle> lib, const ShipnavStrategyVtable* vt, void* instance,
                 std::string name)
      : lib_(std::move(lib)), vt_(vt), instance_(instance), name_(std::move(name)) {}
  PluginStrategy(const PluginStrategy&) = delete;
  PluginStrategy& operator=(const PluginStrategy&) = delete;
  ~PluginStrategy() override {
    if (vt_->destroy != nullptr) vt_->destroy(instance_);
  }
  std::string name() const override { return name_; }

  init::BiasEstimate estimate(const init::StrategyContext& context) const override {
    const init::DifferenceSeries& d = require_difference(context, name_, 1);
    const std::size_t n = d.size();
    std::vector<double> t_s(n);
    for (std::size_t i = 0; i < n; ++i) t_s[i] = to_seconds(d.t_ns[i] - d.t_ns[0]);
    ShipnavDifferenceSeries s{};
    s.n = n;
    s.rate_hz = d.rate_hz;
    s.t_s = t_s.data();
    for (std::size_t a = 0; a < init::kAxes; ++a) {
      s.diff[a] = d.diff[a].data();
      s.imu[a] = d.imu[a].size() == n ? d.imu[a].data() : nullptr;  // NULL: not provided
      s.tg[a] = d.tg[a].size() == n ? d.tg[a].data() : nullptr;
    }
    ShipnavBiasResult r{};
    for (int& o : r.observable) o = 1;
    const int rc = vt_->estimate(instance_, &s, &r);
    r.message[SHIPNAV_MESSAGE_SIZE - 1] = '\0';
    const std::string message = bounded_string(r.message, SHIPNAV_MESSAGE_SIZE);
    if (rc != SHIPNAV_OK) {
      throw std::invalid_argument(name_ + ": " + (message.empty() ? "estimate failed (code " + std::to_string(rc) + ")" : message));
    }
    init::BiasEstimate e;
    for (std::size_t a = 0; a < init::kAxes; ++a) {
      const auto ia = static_cast<Eigen::Index>(a);
      if (!std::isfinite(r.bias[a]) || !std::isfinite(r.sigma[a]) || r.sigma[a] < 0.0) {
        throw std::invalid_argument(name_ + ": the plugin returned a non-finite bias or an invalid sigma for " +
                                    init::axis_name(a));
      }
      e.bias[ia] = r.bias[a];
      e.sigma[ia] = r.sigma[a];
      e.observable[a] = r.observable[a] != 0;
    }
    if (!message.empty()) e.warnings.push_back(name_ + ": " + message);
    return e;
  }

 private:
  std::shared_ptr<LibraryHandle> lib_;  // keeps the code of vt_ loaded
  const ShipnavStrategyVtable* vt_;
  void* instance_;
  std::string name_;
};

/// State of one registration call, reached through ShipnavRegistrar::host.
struct Registration {
  const init::StrategyRegistry* registry = nullptr;
  std::string path;
  std::vector<const ShipnavStrategyVtable*> vtables;
  std::set<std::string> names;
  std::string error;  ///< the first rejection, reported if the plugin then fails
};

int add_strategy_cb(void* host, const ShipnavStrategyVtable* vt, char* message, std::size_t message_size) {
  auto* reg = static_cast<Registration*>(host);
  std::string why;
  if (vt == nullptr) {
    why = "null strategy vtable";
  } else if (vt->struct_size < sizeof(ShipnavStrategyVtable)) {
    why = "strategy vtable is smaller than this API version's (" + std::to_string(vt->struct_size) + " < " +
          std::to_string(sizeof(ShipnavStrategyVtable)) + " bytes)";
  } else if (vt->name == nullptr || vt->name[0] == '\0') {
    why = "strategy without a name";
  } else if (vt->create == nullptr || vt->estimate == nullptr) {
    why = std::string("strategy '") + vt->name + "' lacks create() or estimate()";
  } else if (reg->registry->has_strategy(vt->name) || reg->names.count(vt->name) != 0) {
    why = std::string("init strategy '") + vt->name + "' is already registered";
  }
  if (!why.empty()) {
    if (reg->error.empty()) reg->error = why;
    write_message(message, message_size, why);
    return SHIPNAV_ERROR;
  }
  reg->names.insert(vt->name);
  reg->vtables.push_back(vt);
  return SHIPNAV_OK;
}

init::StrategyFactory make_factory(std::shared_ptr<LibraryHandle> lib, const ShipnavStrategyVtable* vt) {
  const std::string name = vt->name;
  return [lib = std::move(lib), vt, name](const init::StrategyParams& params) -> std::unique_ptr<init::BiasInitializer> {
    std::vector<std::string> keys, values;
    for (const auto& [k, v] : params.values()) {
      keys.push_back(k);
      values.push_back(params.text(k, v));  // read through the getter: the plugin validates the keys itself
    }
    std::vector<ShipnavParam> p(keys.size());
    for (std::size_t i = 0; i < keys.size(); ++i) p[i] = ShipnavParam{keys[i].c_str(), values[i].c_str()};
    char message[SHIPNAV_MESSAGE_SIZE] = {0};
    void* instance = nullptr;
    const int rc = vt->create(p.data(), p.size(), &instance, message, sizeof message);
    message[SHIPNAV_MESSAGE_SIZE - 1] = '\0';
    if (rc != SHIPNAV_OK) {
      const std::string m = bounded_string(message, sizeof message);
      throw std::invalid_argument(params.prefix() + " (" + name + "): " +
                                  (m.empty() ? "create failed (code " + std::to_string(rc) + ")" : m));
    }
    return std::make_unique<PluginStrategy>(lib, vt, instance, name);
  };
}

}  // namespace

LoadedPlugin load_strategy_plugin(const std::string& path, init::StrategyRegistry& registry) {
  const std::string what = "strategy plugin '" + path + "'";
  if (path.empty()) throw PluginLoadError("strategy plugin path is empty");
  dlerror();  // clear
  void* h = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (h == nullptr) throw PluginLoadError("cannot load " + what + ": " + dl_error_text());
  auto lib = std::make_shared<LibraryHandle>(h);

  dlerror();
  void* vsym = dlsym(h, SHIPNAV_PLUGIN_VERSION_SYMBOL);
  if (vsym == nullptr) {
    throw PluginLoadError(what + " does not export " SHIPNAV_PLUGIN_VERSION_SYMBOL
                          "() (not a shipnav strategy plugin?): " + dl_error_text());
  }
  dlerror();
  void* rsym = dlsym(h, SHIPNAV_PLUGIN_REGISTER_SYMBOL);
  if (rsym == nullptr) {
    throw PluginLoadError(what + " does not export " SHIPNAV_PLUGIN_REGISTER_SYMBOL "(): " + dl_error_text());
  }
  // POSIX guarantees that object and function pointers convert through dlsym's void*.
  ShipnavPluginApiVersionFn version_fn;
  ShipnavPluginRegisterFn register_fn;
  static_assert(sizeof(version_fn) == sizeof(vsym), "function / object pointer size");
  std::memcpy(&version_fn, &vsym, sizeof vsym);
  std::memcpy(&register_fn, &rsym, sizeof rsym);

  const int version = version_fn();
  if (version != SHIPNAV_PLUGIN_API_VERSION) {
    throw PluginLoadError(what + " was built for plugin API version " + std::to_string(version) +
                          "; this shipnav supports version " + std::to_string(SHIPNAV_PLUGIN_API_VERSION) +
                          " (rebuild it against plugins/shipnav_plugin_api.h)");
  }
  Registration reg;
  reg.registry = &registry;
  reg.path = path;
  ShipnavRegistrar registrar{&reg, &add_strategy_cb};
  const int rc = register_fn(SHIPNAV_PLUGIN_API_VERSION, &registrar);
  if (rc == SHIPNAV_ERROR_VERSION) {
    throw PluginLoadError(what + " refused plugin API version " + std::to_string(SHIPNAV_PLUGIN_API_VERSION));
  }
  if (rc != SHIPNAV_OK) {
    throw PluginLoadError(what + ": registration failed" + (reg.error.empty() ? " (code " + std::to_string(rc) + ")"
                                                                             : ": " + reg.error));
  }
  if (!reg.error.empty()) throw PluginLoadError(what + ": " + reg.error);
  if (reg.vtables.empty()) throw PluginLoadError(what + " registered no strategies");

  LoadedPlugin out;
  out.path = path;
  out.api_version = version;
  for (const ShipnavStrategyVtable* vt : reg.vtables) {
    registry.add_strategy(vt->name, vt->description != nullptr ? vt->description : "", make_factory(lib, vt));
    out.strategies.emplace_back(vt->name);
  }
  return out;
}

std::vector<LoadedPlugin> load_strategy_plugins(const std::vector<std::string>& paths,
                                                init::StrategyRegistry& registry) {
  std::vector<LoadedPlugin> out;
  for (const auto& p : paths) out.push_back(load_strategy_plugin(p, registry));
  return out;
}

}  // namespace shipnav::plugins

#include "init/registry.hpp"

#include <stdexcept>
#include <utility>

namespace shipnav::init {

namespace {

template <class Map>
std::vector<std::string> names_of(const Map& m) {
  std::vector<std::string> out;
  for (const auto& [k, v] : m) out.push_back(k);
  return out;  // std::map: already sorted
}

std::string join(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : ", ") + s;
  return out.empty() ? std::string("(none)") : out;
}

}  // namespace

const char* axis_name(std::size_t axis) {
  static const char* const kNames[kAxes] = {"gyro_x", "gyro_y", "gyro_z", "accel_x", "accel_y", "accel_z"};
  return axis < kAxes ? kNames[axis] : "?";
}

const char* axis_si_unit(std::size_t axis) { return axis < 3 ? "rad/s" : "m/s^2"; }

void StrategyRegistry::add_strategy(const std::string& name, std::string description, StrategyFactory factory) {
  if (name.empty()) throw std::invalid_argument("init strategy name must not be empty");
  if (!factory) throw std::invalid_argument("init strategy '" + name + "' has no factory");
  if (!strategies_.emplace(name, Entry<StrategyFactory>{std::move(description), std::move(factory)}).second) {
    throw std::invalid_argument("init strategy '" + name + "' is already registered");
  }
}

void StrategyRegistry::add_refiner(const std::string& name, std::string description, RefinerFactory factory) {
  if (name.empty()) throw std::invalid_argument("X/Y refiner name must not be empty");
  if (!factory) throw std::invalid_argument("X/Y refiner '" + name + "' has no factory");
  if (!refiners_.emplace(name, Entry<RefinerFactory>{std::move(description), std::move(factory)}).second) {
    throw std::invalid_argument("X/Y refiner '" + name + "' is already registered");
  }
}

std::unique_ptr<BiasInitializer> StrategyRegistry::create_strategy(const std::string& name,
                                                                   const StrategyParams& params) const {
  const auto it = strategies_.find(name);
  if (it == strategies_.end()) {
    throw std::invalid_argument("unknown init strategy '" + name + "'; registered: " + join(strategy_names()));
  }
  auto s = it->second.factory(params);
  if (!s) throw std::invalid_argument("init strategy '" + name + "': factory returned nothing");
  return s;
}

std::unique_ptr<XyRefiner> StrategyRegistry::create_refiner(const std::string& name,
                                                            const StrategyParams& params) const {
  const auto it = refiners_.find(name);
  if (it == refiners_.end()) {
    throw std::invalid_argument("unknown X/Y refiner '" + name + "'; registered: " + join(refiner_names()));
  }
  auto r = it->second.factory(params);
  if (!r) throw std::invalid_argument("X/Y refiner '" + name + "': factory returned nothing");
  return r;
}

std::vector<std::string> StrategyRegistry::strategy_names() const { return names_of(strategies_); }
std::vector<std::string> StrategyRegistry::refiner_names() const { return names_of(refiners_); }

std::string StrategyRegistry::strategy_description(const std::string& name) const {
  const auto it = strategies_.find(name);
  return it == strategies_.end() ? std::string() : it->second.description;
}

std::string StrategyRegistry::refiner_description(const std::string& name) const {
  const auto it = refiners_.find(name);
  return it == refiners_.end() ? std::string() : it->second.description;
}

}  // namespace shipnav::init

#pragma once
/// @file
/// @brief Free-form parameters of a strategy (YAML `init.params`, or a refiner's), as text, with typed getters
/// that validate and name the key. A strategy reads what it knows; `unused()` lists the rest so the caller can
/// report misspelt parameters ("init.params.cutof_hz is not a parameter of butterworth; known: ...").
#include <map>
#include <set>
#include <string>
#include <vector>

namespace shipnav::init {

class StrategyParams {
 public:
  StrategyParams() = default;
  /// `prefix` is used in messages ("init.params").
  explicit StrategyParams(std::map<std::string, std::string> values, std::string prefix = "init.params");

  bool has(const std::string& key) const;
  /// The number at `key`, or `def` when absent; throws std::invalid_argument naming prefix.key when it is not
  /// a finite number or outside [min, max].
  double number(const std::string& key, double def, double min, double max) const;
  /// As number(), for integers.
  long long integer(const std::string& key, long long def, long long min, long long max) const;
  /// true / false (also yes / no, on / off, 1 / 0).
  bool boolean(const std::string& key, bool def) const;
  /// One of `choices` (case-insensitive; returned in the spelling of `choices`).
  std::string choice(const std::string& key, const std::string& def, const std::vector<std::string>& choices) const;
  std::string text(const std::string& key, const std::string& def) const;

  /// Keys present but never read through a getter.
  std::vector<std::string> unused() const;
  /// Throws std::invalid_argument listing unused() keys and `known`, if any key was unused.
  void require_all_used(const std::string& strategy, const std::vector<std::string>& known) const;

  const std::map<std::string, std::string>& values() const { return values_; }
  const std::string& prefix() const { return prefix_; }

 private:
  const std::string* find(const std::string& key) const;
  std::map<std::string, std::string> values_;
  std::string prefix_ = "init.params";
  mutable std::set<std::string> read_;
};

}  // namespace shipnav::init

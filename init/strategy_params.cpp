#include "init/strategy_params.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace shipnav::init {

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::string join(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : ", ") + s;
  return out;
}

}  // namespace

StrategyParams::StrategyParams(std::map<std::string, std::string> values, std::string prefix)
    : values_(std::move(values)), prefix_(std::move(prefix)) {}

bool StrategyParams::has(const std::string& key) const { return values_.count(key) != 0; }

const std::string* StrategyParams::find(const std::string& key) const {
  read_.insert(key);
  const auto it = values_.find(key);
  return it == values_.end() ? nullptr : &it->second;
}

double StrategyParams::number(const std::string& key, double def, double min, double max) const {
  const std::string* v = find(key);
  if (!v) return def;
  double x = 0.0;
  const char* first = v->data();
  const char* last = v->data() + v->size();
  const auto res = std::from_chars(first, last, x);
  if (res.ec != std::errc() || res.ptr != last || !std::isfinite(x)) {
    throw std::invalid_argument(prefix_ + "." + key + ": '" + *v + "' is not a finite number");
  }
  if (x < min || x > max) {
    throw std::invalid_argument(prefix_ + "." + key + ": " + *v + " is out of range [" + std::to_string(min) + ", " +
                                std::to_string(max) + "]");
  }
  return x;
}

long long StrategyParams::integer(const std::string& key, long long def, long long min, long long max) const {
  const std::string* v = find(key);
  if (!v) return def;
  long long x = 0;
  const char* last = v->data() + v->size();
  const auto res = std::from_chars(v->data(), last, x);
  if (res.ec != std::errc() || res.ptr != last) {
    throw std::invalid_argument(prefix_ + "." + key + ": '" + *v + "' is not an integer");
  }
  if (x < min || x > max) {
    throw std::invalid_argument(prefix_ + "." + key + ": " + *v + " is out of range [" + std::to_string(min) + ", " +
                                std::to_string(max) + "]");
  }
  return x;
}

bool StrategyParams::boolean(const std::string& key, bool def) const {
  const std::string* v = find(key);
  if (!v) return def;
  const std::string s = lower(*v);
  if (s == "true" || s == "yes" || s == "on" || s == "1") return true;
  if (s == "false" || s == "no" || s == "off" || s == "0") return false;
  throw std::invalid_argument(prefix_ + "." + key + ": '" + *v + "' is not a boolean (true | false)");
}

std::string StrategyParams::choice(const std::string& key, const std::string& def,
                                   const std::vector<std::string>& choices) const {
  const std::string* v = find(key);
  if (!v) return def;
  for (const auto& c : choices) {
    if (lower(c) == lower(*v)) return c;
  }
  throw std::invalid_argument(prefix_ + "." + key + ": '" + *v + "' is not one of: " + join(choices));
}

std::string StrategyParams::text(const std::string& key, const std::string& def) const {
  const std::string* v = find(key);
  return v ? *v : def;
}

std::vector<std::string> StrategyParams::unused() const {
  std::vector<std::string> out;
  for (const auto& [k, v] : values_) {
    if (read_.count(k) == 0) out.push_back(k);
  }
  return out;
}

void StrategyParams::require_all_used(const std::string& strategy, const std::vector<std::string>& known) const {
  const auto extra = unused();
  if (extra.empty()) return;
  std::string msg;
  for (const auto& k : extra) msg += (msg.empty() ? "" : "; ") + prefix_ + "." + k;
  throw std::invalid_argument(msg + (extra.size() == 1 ? " is not a parameter of " : " are not parameters of ") +
                              strategy + " (known: " + (known.empty() ? std::string("none") : join(known)) + ")");
}

}  // namespace shipnav::init

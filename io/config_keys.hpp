#pragma once
/// @file
/// @brief Internal to io/: the builder the config schema is written with (human units, ranges, the Keys /
/// RecordFields builders and the member-accessor macros). Each section's keys live in their own file,
/// `io/config_section_<name>.cpp`, defining `void <name>_keys(schema::Keys&)`; config_schema.cpp lists the
/// sections in document order (kSectionRows). Not part of the public API.
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "io/config.hpp"
#include "io/config_schema.hpp"
#include "nav/rotation.hpp"

namespace shipnav::io::schema {

using rot::kDegToRad;
inline constexpr double kInf = std::numeric_limits<double>::infinity();

// Human units (si = human * num / den).
inline const Unit kHz{"Hz"};
inline const Unit kSec{"s"};
inline const Unit kMeter{"m"};
inline const Unit kMps{"m/s"};
inline const Unit kMps2{"m/s^2"};
inline const Unit kNoUnit{""};
inline const Unit kMilliSec{"ms", 1.0, 1000.0};
inline const Unit kDeg{"deg", kDegToRad, 1.0};
inline const Unit kDegPerSec{"deg/s", kDegToRad, 1.0};
inline const Unit kDegPerHour{"deg/h", kDegToRad, 3600.0};
inline const Unit kDegPerMps2{"deg/(m/s)^2", kDegToRad, 1.0};                // -> rad/(m/s)^2
inline const Unit kDegPerRootHour{"deg/sqrt(h)", kDegToRad, 60.0};          // -> rad/sqrt(s) = rad/s/sqrt(Hz)
inline const Unit kDegPerHourPerRootHour{"deg/h/sqrt(h)", kDegToRad, 216000.0};  // -> rad/s/sqrt(s)
inline const Unit kMpsPerRootHour{"m/s/sqrt(h)", 1.0, 60.0};                 // -> m/s/sqrt(s) = m/s^2/sqrt(Hz)
inline const Unit kMps2PerRootHour{"m/s^2/sqrt(h)", 1.0, 60.0};              // -> m/s^2/sqrt(s)

inline Range closed(double lo, double hi) { return Range{lo, hi, false, false}; }
inline Range open_closed(double lo, double hi) { return Range{lo, hi, true, false}; }
inline Range closed_open(double lo, double hi) { return Range{lo, hi, false, true}; }

// NOTE: the accessors return references into a Config; the getters call them on a const Config through
// const_cast, which is well defined because they only read through the reference.
template <class T>
using Ref = std::function<T&(Config&)>;

#define SHIPNAV_CFG(member) [](Config& c) -> auto& { return c.member; }
#define SHIPNAV_ELEM(Type, member) [](Type& e) -> auto& { return e.member; }

template <int N>
inline std::vector<double> to_human(const Eigen::Matrix<double, N, 1>& si, const Unit& u) {
  std::vector<double> out(static_cast<std::size_t>(N));
  for (int i = 0; i < N; ++i) out[static_cast<std::size_t>(i)] = u.from_si(si[i]);
  return out;
}

template <class T>
class RecordFields;

/// Appends key descriptors under a path prefix.
class Keys {
 public:
  Keys(std::vector<KeyInfo>* out, std::string prefix) : out_(out), prefix_(std::move(prefix)) {}
  Keys sub(const std::string& name) const { return Keys(out_, prefix_ + name + "."); }

  KeyInfo& add(const std::string& name, KeyType type, std::string doc) {
    KeyInfo k;
    k.path = prefix_ + name;
    k.type = type;
    k.doc = std::move(doc);
    out_->push_back(std::move(k));
    return out_->back();
  }

  KeyInfo& number(const std::string& name, const Unit& unit, const Range& range, double def, std::string doc,
                  Ref<double> ref) {
    KeyInfo& k = add(name, KeyType::kNumber, std::move(doc));
    k.unit = unit;
    k.range = range;
    k.default_value = Value{def};
    k.set = [ref, unit](Config& c, std::size_t, const Value& v) { ref(c) = unit.to_si(std::get<double>(v)); };
    k.get = [ref, unit](const Config& c, std::size_t) -> Value {
      return unit.from_si(ref(const_cast<Config&>(c)));
    };
    return k;
  }

  template <int N>
  KeyInfo& vector(const std::string& name, const Unit& unit, const Range& range,
                  const Eigen::Matrix<double, N, 1>& def_human, bool broadcast, std::string doc,
                  Ref<Eigen::Matrix<double, N, 1>> ref) {
    KeyInfo& k = add(name, KeyType::kVector, std::move(doc));
    k.unit = unit;
    k.range = range;
    k.size = static_cast<std::size_t>(N);
    k.broadcast = broadcast;
    k.default_value = Value{std::vector<double>(def_human.data(), def_human.data() + N)};
    k.set = [ref, unit](Config& c, std::size_t, const Value& v) {
      const auto& h = std::get<std::vector<double>>(v);
      for (int i = 0; i < N; ++i) ref(c)[i] = unit.to_si(h[static_cast<std::size_t>(i)]);
    };
    k.get = [ref, unit](const Config& c, std::size_t) -> Value {
      return to_human<N>(ref(const_cast<Config&>(c)), unit);
    };
    return k;
  }

  KeyInfo& integer(const std::string& name, const Range& range, int def, std::string doc, Ref<int> ref) {
    KeyInfo& k = add(name, KeyType::kInteger, std::move(doc));
    k.range = range;
    k.default_value = Value{static_cast<std::int64_t>(def)};
    k.set = [ref](Config& c, std::size_t, const Value& v) {
      ref(c) = static_cast<int>(std::get<std::int64_t>(v));
    };
    k.get = [ref](const Config& c, std::size_t) -> Value {
      return static_cast<std::int64_t>(ref(const_cast<Config&>(c)));
    };
    return k;
  }

  KeyInfo& unsigned64(const std::string& name, std::uint64_t def, std::string doc, Ref<std::uint64_t> ref) {
    KeyInfo& k = add(name, KeyType::kUnsigned, std::move(doc));
    k.default_value = Value{def};
    k.set = [ref](Config& c, std::size_t, const Value& v) { ref(c) = std::get<std::uint64_t>(v); };
    k.get = [ref](const Config& c, std::size_t) -> Value { return ref(const_cast<Config&>(c)); };
    return k;
  }

  KeyInfo& boolean(const std::string& name, bool def, std::string doc, Ref<bool> ref) {
    KeyInfo& k = add(name, KeyType::kBool, std::move(doc));
    k.default_value = Value{def};
    k.set = [ref](Config& c, std::size_t, const Value& v) { ref(c) = std::get<bool>(v); };
    k.get = [ref](const Config& c, std::size_t) -> Value { return ref(const_cast<Config&>(c)); };
    return k;
  }

  template <class E>
  KeyInfo& enumeration(const std::string& name, std::vector<std::pair<std::string, E>> choices, E def,
                       std::string doc, Ref<E> ref) {
    KeyInfo& k = add(name, KeyType::kEnum, std::move(doc));
    for (const auto& [text, value] : choices) {
      k.choices.push_back(text);
      if (value == def) k.default_value = Value{text};
    }
    k.set = [ref, choices](Config& c, std::size_t, const Value& v) {
      for (const auto& [text, value] : choices) {
        if (text == std::get<std::string>(v)) ref(c) = value;
      }
    };
    k.get = [ref, choices](const Config& c, std::size_t) -> Value {
      const E current = ref(const_cast<Config&>(c));
      for (const auto& [text, value] : choices) {
        if (value == current) return text;
      }
      return std::string("<unmapped>");
    };
    return k;
  }

  KeyInfo& timestamp(const std::string& name, TimeNs def, std::string doc, Ref<TimeNs> ref) {
    KeyInfo& k = add(name, KeyType::kTimestamp, std::move(doc));
    k.default_value = Value{static_cast<std::int64_t>(def)};
    k.set = [ref](Config& c, std::size_t, const Value& v) { ref(c) = std::get<std::int64_t>(v); };
    k.get = [ref](const Config& c, std::size_t) -> Value {
      return static_cast<std::int64_t>(ref(const_cast<Config&>(c)));
    };
    return k;
  }

  /// Free text (a path, a host name). `check` on the returned key can restrict it.
  KeyInfo& text(const std::string& name, const std::string& def, std::string doc, Ref<std::string> ref) {
    KeyInfo& k = add(name, KeyType::kString, std::move(doc));
    k.default_value = Value{def};
    k.set = [ref](Config& c, std::size_t, const Value& v) { ref(c) = std::get<std::string>(v); };
    k.get = [ref](const Config& c, std::size_t) -> Value { return ref(const_cast<Config&>(c)); };
    return k;
  }

  /// A free-form mapping of names to scalar text (KeyType::kStringMap); default: empty.
  KeyInfo& string_map(const std::string& name, std::string doc, Ref<std::map<std::string, std::string>> ref) {
    KeyInfo& k = add(name, KeyType::kStringMap, std::move(doc));
    k.default_value = Value{std::map<std::string, std::string>{}};
    k.set = [ref](Config& c, std::size_t, const Value& v) { ref(c) = std::get<std::map<std::string, std::string>>(v); };
    k.get = [ref](const Config& c, std::size_t) -> Value { return ref(const_cast<Config&>(c)); };
    return k;
  }

  template <class T>
  RecordFields<T> list(const std::string& name, std::string doc, Ref<std::vector<T>> ref);

  std::vector<KeyInfo>* out() const { return out_; }
  const std::string& prefix() const { return prefix_; }

 private:
  std::vector<KeyInfo>* out_;
  std::string prefix_;
};

/// Adds the fields of the elements of a record list ("<list>[].<field>").
template <class T>
class RecordFields {
 public:
  RecordFields(std::vector<KeyInfo>* out, std::string list_path, Ref<std::vector<T>> list)
      : out_(out), list_path_(std::move(list_path)), list_(std::move(list)) {}

  KeyInfo& list_key() {
    for (auto& k : *out_) {
      if (k.path == list_path_) return k;
    }
    throw std::logic_error("config schema: list key missing: " + list_path_);
  }

  /// A number field; def == nullopt makes it required.
  RecordFields& number(const std::string& field, const Unit& unit, const Range& range, std::optional<double> def,
                       std::string doc, std::function<double&(T&)> ref) {
    KeyInfo k;
    k.path = list_path_ + "[]." + field;
    k.type = KeyType::kNumber;
    k.doc = std::move(doc);
    k.unit = unit;
    k.range = range;
    k.list_path = list_path_;
    if (def) {
      k.default_value = Value{*def};
    } else {
      k.required = true;
    }
    auto list = list_;
    k.set = [list, ref, unit](Config& c, std::size_t i, const Value& v) {
      ref(list(c).at(i)) = unit.to_si(std::get<double>(v));
    };
    k.get = [list, ref, unit](const Config& c, std::size_t i) -> Value {
      return unit.from_si(ref(list(const_cast<Config&>(c)).at(i)));
    };
    out_->push_back(std::move(k));
    return *this;
  }

  /// A text field; def == nullopt makes it required.
  RecordFields& text(const std::string& field, std::optional<std::string> def, std::string doc,
                     std::function<std::string&(T&)> ref) {
    KeyInfo k;
    k.path = list_path_ + "[]." + field;
    k.type = KeyType::kString;
    k.doc = std::move(doc);
    k.list_path = list_path_;
    if (def) {
      k.default_value = Value{*def};
    } else {
      k.required = true;
    }
    auto list = list_;
    k.set = [list, ref](Config& c, std::size_t i, const Value& v) { ref(list(c).at(i)) = std::get<std::string>(v); };
    k.get = [list, ref](const Config& c, std::size_t i) -> Value { return ref(list(const_cast<Config&>(c)).at(i)); };
    out_->push_back(std::move(k));
    return *this;
  }

 private:
  std::vector<KeyInfo>* out_;
  std::string list_path_;
  Ref<std::vector<T>> list_;
};

template <class T>
RecordFields<T> Keys::list(const std::string& name, std::string doc, Ref<std::vector<T>> ref) {
  KeyInfo& k = add(name, KeyType::kRecordList, std::move(doc));
  k.default_value = Value{std::int64_t{0}};
  k.set = [ref](Config& c, std::size_t, const Value& v) {
    ref(c).assign(static_cast<std::size_t>(std::get<std::int64_t>(v)), T{});
  };
  k.get = [ref](const Config& c, std::size_t) -> Value {
    return static_cast<std::int64_t>(ref(const_cast<Config&>(c)).size());
  };
  return RecordFields<T>(out_, k.path, ref);
}

// ---- sections (one file each, in document order) ----------------------------------------------------------------
void top_level_keys(Keys& k);
void imu_keys(Keys& k);
void gnss_keys(Keys& k);
void gyrocompass_keys(Keys& k);
void speed_log_keys(Keys& k);
void simulation_keys(Keys& k);
void dds_keys(Keys& k);
void output_keys(Keys& k);
void filter_keys(Keys& k);
void init_keys(Keys& k);
void init_xy_keys(Keys& k);
void input_keys(Keys& k);

/// An outage list "<name>: [{start_s, end_s}, ...]" of a sensor (shared by the sensor sections).
void add_outages(Keys& keys, const std::string& sensor, Ref<std::vector<OutageWindow>> ref);

}  // namespace shipnav::io::schema

#pragma once
/// @file
/// @brief The configuration schema: one table of key descriptors (path, type, unit conversion, range,
/// default, doc, setter, getter). The loader, to_yaml(), docs/CONFIG.md and the schema-walking tests all read
/// this table; adding a key is one entry, adding a section is one struct (in io::Config) plus one row of
/// config_sections() and its key list in config_schema.cpp.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace shipnav::io {

struct Config;

/// YAML type of a key.
enum class KeyType : std::uint8_t {
  kBool,        ///< true | false
  kInteger,     ///< signed integer (Value: std::int64_t)
  kUnsigned,    ///< unsigned 64-bit integer (Value: std::uint64_t)
  kNumber,      ///< finite number in the key's unit (Value: double)
  kVector,      ///< `size` finite numbers, or one when `broadcast` (Value: std::vector<double>)
  kEnum,        ///< one of `choices`, matched case-insensitively (Value: std::string, canonical spelling)
  kTimestamp,   ///< ISO-8601 UTC instant, e.g. 2026-01-01T00:00:00Z (Value: std::int64_t ns since 1970)
  kRecordList,  ///< list of mappings whose fields are the keys "<path>[].<field>" (Value: std::int64_t count)
  kString,      ///< free text, e.g. a file path (Value: std::string); printed double-quoted
  /// Free-form mapping of names to scalars, e.g. a plugin's parameters (Value: std::map<std::string,
  /// std::string>, the scalars' text); names [A-Za-z_][A-Za-z0-9_.-]*; printed {name: "text", ...};
  /// `--set path.name=value` sets one entry.
  kStringMap,
};

/// Human unit of a key and its conversion to SI: si = human * num / den. Either factor may be 1, so that
/// conversions like ms -> s are one correctly rounded division.
struct Unit {
  std::string symbol;  ///< as printed ("deg/s", "Hz"); empty: dimensionless or a plain SI quantity
  double num = 1.0;
  double den = 1.0;

  double to_si(double human) const;
  /// The shortest decimal h (in the human unit) with to_si(h) == si; if none exists within a few ulps (an SI
  /// value not produced by to_si), the nearest approximation si * den / num.
  double from_si(double si) const;
};

/// An interval of allowed values in the key's human unit.
struct Range {
  double min = 0.0;
  double max = 0.0;
  bool min_open = false;  ///< exclude min
  bool max_open = false;  ///< exclude max
  bool contains(double v) const;
  std::string to_string() const;  ///< "(0, 20]", "[0, inf)"
};

/// A key's value in its human unit (see KeyType for which alternative is used).
using Value = std::variant<bool, std::int64_t, std::uint64_t, double, std::vector<double>, std::string,
                           std::map<std::string, std::string>>;

/// One key of the schema.
struct KeyInfo {
  /// Dotted path. Fields of the elements of a record list are "<list path>[].<field>".
  std::string path;
  KeyType type = KeyType::kNumber;
  std::string doc;                       ///< one line
  Unit unit;
  std::optional<Range> range;            ///< kNumber / kVector (per element) / kInteger
  std::size_t size = 0;                  ///< kVector: number of elements
  bool broadcast = false;                ///< kVector: a single number is copied to every element
  std::vector<std::string> choices;      ///< kEnum: canonical spellings
  /// Applied when the key is absent. nullopt: no default (the alternative member of a one-of pair, a
  /// required record field, or a computed default, see default_action).
  std::optional<Value> default_value;
  /// Computed default, run after every other key was applied (e.g. the voyage legs sized to duration_s);
  /// `given(path)` tells whether a key was present in the document.
  std::function<void(Config&, const std::function<bool(const std::string&)>& given)> default_action;
  std::string default_text;              ///< docs: how a computed default is described
  bool required = false;                 ///< record fields: must be present in every element
  std::string one_of;                    ///< non-empty: group name; at most one key of a group may be set
  bool emit = true;                      ///< printed by to_yaml (false: alternative spelling of a one-of pair)
  std::string list_path;                 ///< record fields: path of their list ("gnss.outages")
  /// Extra validation of a value that passed the type and range checks; returns a message or "".
  std::function<std::string(const Value&)> check;
  /// Record lists: validation of element `index` after its fields were set; returns a message or "".
  std::function<std::string(const Config&, std::size_t index)> check_element;
  /// Writes a valid value into the config (index: element of the record list, 0 otherwise). For a record
  /// list the value is the element count (the list is resized).
  std::function<void(Config&, std::size_t index, const Value&)> set;
  /// Reads the value back in the human unit (the exact inverse of set for values set through set).
  std::function<Value(const Config&, std::size_t index)> get;

  /// Last path component ("rate_hz").
  std::string name() const;
  /// Path of the enclosing mapping ("gnss", "gnss.outages[]", "" for top-level keys).
  std::string parent() const;
  /// Human description of the type: "number", "3 numbers (or one, broadcast)", "rate | increment", ...
  std::string type_text() const;
};

/// A mapping of the YAML tree (a section or a sub-section).
struct SectionInfo {
  std::string path;  ///< "imu", "imu.noise", "simulation.voyage"
  std::string doc;
};

/// Checks spanning several keys, run after all keys were applied and only when none of `paths` had issues.
struct CrossCheck {
  std::string path;                  ///< where the issue is reported
  std::vector<std::string> paths;    ///< keys it reads
  std::function<std::string(const Config&)> check;  ///< message or ""
};

/// Every key, in document order (sections contiguous). Built once, thread-safe.
const std::vector<KeyInfo>& config_schema();
/// Every mapping, in document order, with its doc line.
const std::vector<SectionInfo>& config_sections();
/// Cross-key checks.
const std::vector<CrossCheck>& config_cross_checks();
/// The key with this exact path (record fields as "<list>[].<field>"), or nullptr.
const KeyInfo* find_key(std::string_view path);

/// A value as YAML flow text in the key's human unit: numbers as the shortest decimal that reads back
/// exactly, vectors as "[a, b, c]", timestamps quoted.
std::string format_value(const KeyInfo& key, const Value& value);

/// The reference tables of docs/CONFIG.md (one table per section: key, type, unit, default, range, doc).
std::string schema_markdown();

}  // namespace shipnav::io

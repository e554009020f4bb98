#include "io/config.hpp"

#include <stdexcept>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <system_error>
#include <utility>

#include "io/config_schema.hpp"
#include "io/config_text.hpp"
#include "io/utc_time.hpp"

namespace shipnav::io {

namespace {

/// Parser events are not needed to count documents (io/config.cpp loads the first one with YAML::Load).
struct DocumentCounter final : YAML::EventHandler {
  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};
constexpr std::size_t kMaxDocuments = 16;

}  // namespace

using config_text::closest;
using config_text::format_number;
using config_text::parent_path;

// ---------------------------------------------------------------------------------------------------------------
// ConfigIssue / ConfigError
// ---------------------------------------------------------------------------------------------------------------

std::string ConfigIssue::to_string() const {
  if (path.empty()) return (where.empty() ? std::string("<config>") : where) + ": " + message;
  return path + ": " + message + (where.empty() ? std::string() : " (" + where + ")");
}

namespace {

std::string join_issues(const std::vector<ConfigIssue>& issues) {
  std::string out;
  for (const auto& i : issues) {
    if (!out.empty()) out += '\n';
    out += i.to_string();
  }
  return out.empty() ? std::string("invalid configuration") : out;
}

}  // namespace

ConfigError::ConfigError(std::vector<ConfigIssue> issues)
    : std::runtime_error(join_issues(issues)), issues_(std::move(issues)) {}

// ---------------------------------------------------------------------------------------------------------------
// Loader
// ---------------------------------------------------------------------------------------------------------------

namespace {

std::string join_path(const std::string& a, const std::string& b) { return a.empty() ? b : a + "." + b; }

std::vector<std::string> split_path(const std::string& path) {
  std::vector<std::string> out;
  if (path.empty()) return out;
  std::size_t start = 0;
  while (true) {
    const auto dot = path.find('.', start);
    out.push_back(path.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return out;
}

/// The tree of mappings the schema describes.
struct TreeIndex {
  std::map<std::string, std::vector<std::string>> children;  ///< mapping path -> child names, in order
  std::set<std::string> sections;                            ///< mapping paths ("imu", "gnss.outages[]")
  std::set<std::string> lists;                               ///< record-list keys
  std::set<std::string> leaves;                              ///< every other key (incl. record fields)
};

void add_child(TreeIndex& t, const std::string& parent, const std::string& name) {
  auto& v = t.children[parent];
  if (std::find(v.begin(), v.end(), name) == v.end()) v.push_back(name);
}

const TreeIndex& tree_index() {
  static const TreeIndex index = [] {
    TreeIndex t;
    t.children[""];
    for (const KeyInfo& k : config_schema()) {
      (k.type == KeyType::kRecordList ? t.lists : t.leaves).insert(k.path);
      std::string child = k.path;
      std::string parent = parent_path(child);
      add_child(t, parent, k.name());
      if (k.type == KeyType::kRecordList) t.sections.insert(k.path + "[]");
      // Ancestor mappings (stop at a list's element mapping: its list key is a key of its own).
      while (!parent.empty() && parent.back() != ']') {
        t.sections.insert(parent);
        const std::string grand = parent_path(parent);
        add_child(t, grand, parent.substr(grand.empty() ? 0 : grand.size() + 1));
        parent = grand;
      }
    }
    return t;
  }();
  return index;
}

std::string describe(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Null: return "null";
    case YAML::NodeType::Sequence: return "a sequence";
    case YAML::NodeType::Map: return "a mapping";
    case YAML::NodeType::Scalar:
      if (n.Tag() == "!") return "the quoted string \"" + n.Scalar() + "\"";
      return "'" + n.Scalar() + "'";
    case YAML::NodeType::Undefined: break;
  }
  return "nothing";
}

bool is_plain_scalar(const YAML::Node& n) { return n.IsScalar() && n.Tag() != "!"; }

std::string choices_text(const std::vector<std::string>& choices) {
  std::string out;
  for (const auto& c : choices) out += (out.empty() ? "" : ", ") + c;
  return out;
}

std::string unit_suffix(const KeyInfo& k) { return k.unit.symbol.empty() ? std::string() : " " + k.unit.symbol; }

struct Override {
  std::string path;
  std::string text;
};

struct Found {
  bool ok = false;
  YAML::Node key;
  YAML::Node value;
};

// NOTE: YAML::Node has reference semantics: assigning one bound Node to another overwrites the referenced
// node in the document. Nodes here are only copy-constructed or rebound with reset(), never assigned, except
// where a document edit is meant (apply_overrides).

/// First entry named `name` of a mapping.
Found find_in_map(const YAML::Node& map, const std::string& name) {
  Found f;
  if (!map.IsMap()) return f;
  for (auto it = map.begin(); it != map.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == name) {
      f.ok = true;
      f.key.reset(it->first);
      f.value.reset(it->second);
      return f;
    }
  }
  return f;
}

Found find_path(const YAML::Node& root, const std::string& path) {
  const std::vector<std::string> comps = split_path(path);
  YAML::Node cur(root);
  for (std::size_t i = 0; i < comps.size(); ++i) {
    Found f = find_in_map(cur, comps[i]);
    if (!f.ok || i + 1 == comps.size()) return f;
    cur.reset(f.value);
  }
  return Found{};
}

/// Entry names of a KeyType::kStringMap value.
bool valid_map_name(const std::string& name) {
  if (name.empty()) return false;
  const auto c0 = static_cast<unsigned char>(name[0]);
  if (!(std::isalpha(c0) || name[0] == '_')) return false;
  for (const char ch : name) {
    const auto u = static_cast<unsigned char>(ch);
    if (!(std::isalnum(u) || ch == '_' || ch == '.' || ch == '-')) return false;
  }
  return true;
}

/// The kStringMap key that `path` is an entry of ("init.params.cutoff_hz" -> "init.params"), or "".
std::string string_map_of(const std::string& path) {
  for (const KeyInfo& k : config_schema()) {
    if (k.type == KeyType::kStringMap && path.size() > k.path.size() + 1 &&
        path.compare(0, k.path.size(), k.path) == 0 && path[k.path.size()] == '.' &&
        valid_map_name(path.substr(k.path.size() + 1))) {
      return k.path;
    }
  }
  return {};
}

class Loader {
 public:
  explicit Loader(std::string source) : source_(std::move(source)) {}

  Config load(const std::string& text, const std::vector<std::string>& overrides) {
    YAML::Node root = parse_document(text);
    if (!issues_.empty()) throw ConfigError(issues_);
    apply_overrides(root, overrides);
    if (!root.IsNull() && !root.IsMap()) {
      add("", "the document must be a mapping of sections, got " + describe(root), root.Mark());
      throw ConfigError(issues_);
    }
    walk_map(root, "", "");
    Config cfg;
    apply_keys(root, cfg);
    for (const CrossCheck& cc : config_cross_checks()) {
      const bool involved_failed =
          std::any_of(cc.paths.begin(), cc.paths.end(), [this](const std::string& p) { return failed_.count(p) > 0; });
      if (involved_failed) continue;
      const std::string msg = cc.check(cfg);
      if (!msg.empty()) add(cc.path, msg, mark_of(root, cc.path));
    }
    assemble_simulation(cfg);
    assemble_filter(cfg);
    if (issues_.empty()) {
      const std::string msg = validate(cfg.simulation);
      if (!msg.empty()) add_simulator_issues(root, msg);
    }
    if (issues_.empty()) {
      // The schema's ranges hold; what is left are cross-field rules of the filter (named by its field).
      std::string msg = cfg.filter.ekf.validate();
      if (msg.empty()) msg = cfg.filter.alignment.validate();
      if (!msg.empty()) add("filter", msg, mark_of(root, "filter"));
      // Cross-field rules of the other sections (their validate() names the field).
      const auto section_check = [&](const char* path, const auto& check) {
        try {
          check();
        } catch (const std::invalid_argument& e) {
          add(path, e.what(), mark_of(root, path));
        }
      };
      section_check("init", [&] { cfg.init.validate(); });
      section_check("init.xy", [&] {
        const std::string m = cfg.init_xy.validate();
        if (!m.empty()) throw std::invalid_argument(m);
      });
      section_check("output", [&] { cfg.output.validate(); });
      section_check("dds", [&] { cfg.dds.validate(); });
    }
    if (!issues_.empty()) throw ConfigError(issues_);
    return cfg;
  }

 private:
  // ---- issues --------------------------------------------------------------------------------------------------

  void add(const std::string& path, const std::string& message, const YAML::Mark& mark) {
    ConfigIssue issue;
    issue.path = path;
    issue.message = message;
    issue.where = where(path, mark);
    issues_.push_back(std::move(issue));
    // Record the schema path (list indices removed) as failed, for the cross checks.
    std::string schema;
    bool in_index = false;
    for (const char ch : path) {
      if (ch == '[') in_index = true;
      if (!in_index) schema.push_back(ch);
      if (ch == ']') in_index = false;
    }
    failed_.insert(schema);
  }

  std::string where(const std::string& path, const YAML::Mark& mark) const {
    for (auto it = overrides_.rbegin(); it != overrides_.rend(); ++it) {
      const std::string& o = it->path;
      if (path == o || (path.size() > o.size() && path.compare(0, o.size(), o) == 0 &&
                        (path[o.size()] == '.' || path[o.size()] == '['))) {
        return "--set " + it->text;
      }
    }
    if (mark.is_null()) return source_;
    return source_ + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
  }

  YAML::Mark mark_of(const YAML::Node& root, const std::string& path) const {
    const Found f = find_path(root, path);
    return f.ok ? f.key.Mark() : YAML::Mark::null_mark();
  }

  void add_simulator_issues(const YAML::Node& root, const std::string& msg) {
    // nav::validate joins its problems with "; ", each "field = value what" naming a SimulatorConfig field.
    std::size_t start = 0;
    while (start <= msg.size()) {
      const auto sep = msg.find("; ", start);
      const std::string part = msg.substr(start, sep == std::string::npos ? std::string::npos : sep - start);
      if (!part.empty()) {
        const std::string path = config_path_of_simulator_field(part.substr(0, part.find(' ')));
        add(path, "rejected by the simulator: " + part, mark_of(root, path.substr(0, path.find('['))));
      }
      if (sep == std::string::npos) break;
      start = sep + 2;
    }
  }

  /// "a.b[2].c" -> "a.b[].c" (the schema spelling of record fields).
  static std::string schema_spelling(const std::string& path) {
    std::string out;
    bool in_index = false;
    for (const char ch : path) {
      if (ch == '[') {
        in_index = true;
        out += "[]";
      }
      if (!in_index) out.push_back(ch);
      if (ch == ']') in_index = false;
    }
    return out;
  }

  /// The config key of a SimulatorConfig field named by nav::validate ("voyage.legs[2].duration_s" ->
  /// "simulation.voyage.legs[2].duration_s", "heading.latency_s" -> "gyrocompass.latency_ms"); the nearest
  /// known enclosing key or section when there is no one-to-one key; "simulation" at worst.
  static std::string config_path_of_simulator_field(const std::string& field) {
    static const std::pair<const char*, const char*> kPrefixes[] = {
        {"voyage.start_heading_rad", "simulation.start.heading_deg"},
        {"voyage.start_speed_mps", "simulation.start.speed_mps"},
        {"voyage.start.", "simulation.start."},
        {"voyage.", "simulation.voyage."},
        {"sea.", "simulation.sea_state."},
        {"tg.", "simulation.tg."},
        {"heading.", "gyrocompass."},
        {"imu.errors.gyro_bias_radps", "simulation.injected_bias.gyro_dps"},
        {"imu.errors.accel_bias_mps2", "simulation.injected_bias.accel_mps2"},
        {"imu.errors.", "imu.noise."},
        {"imu.", "imu."},
        {"gnss.ppp_", "gnss.ppp."},
        {"gnss.", "gnss."},
        {"speed_log.", "speed_log."},
        {"", "simulation."},
    };
    static const std::pair<const char*, const char*> kSuffixes[] = {
        {"_radps", "_dps"}, {"_rad", "_deg"}, {"latency_s", "latency_ms"}, {"lever_arm_b_m", "lever_arm_m"},
    };
    std::string path;
    for (const auto& [nav, cfg] : kPrefixes) {
      const std::string n = nav;
      if (field.compare(0, n.size(), n) == 0) {
        path = std::string(cfg) + field.substr(n.size());
        break;
      }
    }
    const TreeIndex& t = tree_index();
    auto known = [&t](const std::string& p) {
      const std::string s = schema_spelling(p);
      return t.leaves.count(s) > 0 || t.lists.count(s) > 0 || t.sections.count(s) > 0;
    };
    if (!known(path)) {
      for (const auto& [from, to] : kSuffixes) {
        const std::string f = from;
        if (path.size() > f.size() && path.compare(path.size() - f.size(), f.size(), f) == 0) {
          const std::string candidate = path.substr(0, path.size() - f.size()) + to;
          if (known(candidate)) {
            path = candidate;
            break;
          }
        }
      }
    }
    while (!path.empty() && !known(path)) {
      // Drop a trailing index first ("a.b[2]" -> "a.b"), then a component.
      if (path.back() == ']') {
        path.erase(path.rfind('['));
      } else {
        path = parent_path(path);
      }
    }
    return path.empty() ? std::string("simulation") : path;
  }

  // ---- document ------------------------------------------------------------------------------------------------

  YAML::Node parse_document(const std::string& text) {
    if (text.find('\0') != std::string::npos) {
      add("", "contains a NUL byte (not a text file?)", YAML::Mark::null_mark());
      return {};
    }
    try {
      // NOTE: not YAML::LoadAll: on some malformed inputs (",-- !!m0x1Fap\n?", found by fuzz_config) yaml-cpp
      // 0.7's parser keeps reporting empty documents without consuming input, and LoadAll collects them until
      // memory runs out. Count the documents with a bounded loop, then load the first.
      std::size_t docs = 0;
      {
        std::istringstream in(text);
        YAML::Parser parser(in);
        DocumentCounter events;
        while (docs < kMaxDocuments && parser.HandleNextDocument(events)) ++docs;
      }
      if (docs == 0) return YAML::Node(YAML::NodeType::Null);
      if (docs > 1) {
        add("", "contains " + std::string(docs >= kMaxDocuments ? "at least " : "") + std::to_string(docs) +
                    " YAML documents; a config is one document",
            YAML::Mark::null_mark());
        return {};
      }
      return YAML::Load(text);
    } catch (const YAML::Exception& e) {
      ConfigIssue issue;
      issue.where = e.mark.is_null() ? source_
                                     : source_ + ":" + std::to_string(e.mark.line + 1) + ":" +
                                           std::to_string(e.mark.column + 1);
      issue.message = "malformed YAML: " + e.msg;
      issues_.push_back(std::move(issue));
      return {};
    }
  }

  // ---- overrides -----------------------------------------------------------------------------------------------

  void apply_overrides(YAML::Node& root, const std::vector<std::string>& overrides) {
    const TreeIndex& t = tree_index();
    for (const std::string& text : overrides) {
      const auto eq = text.find('=');
      if (eq == std::string::npos || eq == 0) {
        ConfigIssue issue;
        issue.path = text;
        issue.message = "an override must be key=value (e.g. imu.rate_hz=200)";
        issue.where = "--set " + text;
        issues_.push_back(std::move(issue));
        continue;
      }
      std::string path = text.substr(0, eq);
      while (!path.empty() && (path.back() == ' ' || path.back() == '\t')) path.pop_back();
      while (!path.empty() && (path.front() == ' ' || path.front() == '\t')) path.erase(0, 1);
      const std::string value_text = text.substr(eq + 1);
      overrides_.push_back(Override{path, text});

      const std::string map_key = string_map_of(path);
      const bool known = t.leaves.count(path) || t.lists.count(path) || t.sections.count(path) || !map_key.empty();
      if (!known || path.find('[') != std::string::npos) {
        if (path.find('[') != std::string::npos) {
          add(path,
              "list elements cannot be set one by one; set the whole list, e.g. gnss.outages=[{start_s: 0, "
              "end_s: 10}]",
              YAML::Mark::null_mark());
        } else {
          add(path, unknown_key_message(parent_path(path), path.substr(path.rfind('.') + 1)),
              YAML::Mark::null_mark());
        }
        continue;
      }
      YAML::Node value;
      try {
        value.reset(YAML::Load(value_text));
      } catch (const YAML::Exception& e) {
        add(path, "malformed value '" + value_text + "': " + e.msg, YAML::Mark::null_mark());
        continue;
      }
      if (!root.IsDefined() || root.IsNull()) root.reset(YAML::Node(YAML::NodeType::Map));
      if (!root.IsMap()) continue;  // reported by load()
      std::vector<std::string> comps = split_path(map_key.empty() ? path : map_key);
      if (!map_key.empty()) comps.push_back(path.substr(map_key.size() + 1));  // the entry name may contain dots
      YAML::Node cur(root);
      bool ok = true;
      std::string walked;
      for (std::size_t i = 0; i + 1 < comps.size(); ++i) {
        walked = join_path(walked, comps[i]);
        YAML::Node next = cur[comps[i]];
        if (!next.IsDefined() || next.IsNull()) {
          next = YAML::Node(YAML::NodeType::Map);
        } else if (!next.IsMap()) {
          add(path, "cannot apply: '" + walked + "' is " + describe(next) + ", not a mapping",
              YAML::Mark::null_mark());
          ok = false;
          break;
        }
        cur.reset(next);
      }
      if (ok) cur[comps.back()] = value;
    }
  }

  std::string unknown_key_message(const std::string& schema_parent, const std::string& name) const {
    const TreeIndex& t = tree_index();
    const auto it = t.children.find(schema_parent);
    if (it == t.children.end()) return "unknown key";
    const std::string guess = closest(name, it->second);
    if (!guess.empty()) return "unknown key (did you mean '" + guess + "'?)";
    return "unknown key (known here: " + choices_text(it->second) + ")";
  }

  // ---- structure: unknown and duplicate keys ---------------------------------------------------------------------

  void walk_map(const YAML::Node& node, const std::string& schema_path, const std::string& shown_path) {
    if (node.IsNull()) return;  // an empty section: every key takes its default
    if (!node.IsMap()) return;  // reported where the value is applied (or by load() for the root)
    const TreeIndex& t = tree_index();
    std::map<std::string, int> seen;  // name -> line of the first occurrence
    for (auto it = node.begin(); it != node.end(); ++it) {
      // NOTE: copies, not references: the iterator's operator-> returns a temporary proxy.
      const YAML::Node key(it->first);
      const YAML::Node value(it->second);
      if (!key.IsScalar()) {
        add(shown_path, "mapping keys must be plain names, got " + describe(key), key.Mark());
        continue;
      }
      const std::string name = key.Scalar();
      const std::string shown = join_path(shown_path, name);
      if (const auto s = seen.find(name); s != seen.end()) {
        add(shown, "duplicate key (first at line " + std::to_string(s->second + 1) + ")", key.Mark());
        continue;
      }
      seen.emplace(name, key.Mark().line);
      const auto& known = t.children.at(schema_path);
      if (std::find(known.begin(), known.end(), name) == known.end()) {
        add(shown, unknown_key_message(schema_path, name), key.Mark());
        continue;
      }
      const std::string child = join_path(schema_path, name);
      if (t.sections.count(child)) {
        if (!value.IsNull() && !value.IsMap()) {
          add(shown, "expected a mapping (a section), got " + describe(value), key.Mark());
          continue;
        }
        walk_map(value, child, shown);
      } else if (t.lists.count(child) && value.IsSequence()) {
        for (std::size_t i = 0; i < value.size(); ++i) {
          const YAML::Node el = value[i];
          if (el.IsMap()) walk_map(el, child + "[]", shown + "[" + std::to_string(i) + "]");
        }
      }
    }
  }

  // ---- values ----------------------------------------------------------------------------------------------------

  /// Converts and validates one value; reports issues at `shown` (vector elements at shown[i]).
  std::optional<Value> convert(const KeyInfo& k, const YAML::Node& node, const std::string& shown,
                               const YAML::Mark& mark) {
    switch (k.type) {
      case KeyType::kBool: {
        if (is_plain_scalar(node)) {
          const std::string s = config_text::to_lower(node.Scalar());
          if (s == "true") return Value{true};
          if (s == "false") return Value{false};
        }
        add(shown, "expected true or false, got " + describe(node), mark);
        return std::nullopt;
      }
      case KeyType::kInteger: {
        std::int64_t v = 0;
        if (!is_plain_scalar(node) || !config_text::parse_int64(node.Scalar(), v)) {
          add(shown, "expected an integer, got " + describe(node), mark);
          return std::nullopt;
        }
        if (k.range && !k.range->contains(static_cast<double>(v))) {
          add(shown, std::to_string(v) + " is out of range " + k.range->to_string() + unit_suffix(k), mark);
          return std::nullopt;
        }
        return finish(k, Value{v}, shown, mark);
      }
      case KeyType::kUnsigned: {
        std::uint64_t v = 0;
        if (!is_plain_scalar(node) || !config_text::parse_uint64(node.Scalar(), v)) {
          add(shown, "expected a non-negative integer (up to 2^64 - 1), got " + describe(node), mark);
          return std::nullopt;
        }
        return finish(k, Value{v}, shown, mark);
      }
      case KeyType::kNumber: {
        const std::optional<double> v = number(k, node, shown, mark, "expected a number");
        if (!v) return std::nullopt;
        return finish(k, Value{*v}, shown, mark);
      }
      case KeyType::kVector: {
        const std::string expect = k.broadcast ? "expected a number or a list of " + std::to_string(k.size) + " numbers"
                                               : "expected a list of " + std::to_string(k.size) + " numbers";
        std::vector<double> out;
        if (node.IsScalar() && k.broadcast) {
          const std::optional<double> v = number(k, node, shown, mark, expect);
          if (!v) return std::nullopt;
          out.assign(k.size, *v);
          return finish(k, Value{out}, shown, mark);
        }
        if (!node.IsSequence()) {
          add(shown, expect + ", got " + describe(node), mark);
          return std::nullopt;
        }
        if (node.size() != k.size) {
          add(shown, "expected " + std::to_string(k.size) + " numbers, got " + std::to_string(node.size()), mark);
          return std::nullopt;
        }
        bool ok = true;
        for (std::size_t i = 0; i < k.size; ++i) {
          const YAML::Node el = node[i];
          const std::optional<double> v =
              number(k, el, shown + "[" + std::to_string(i) + "]", el.Mark(), "expected a number");
          ok = ok && v.has_value();
          out.push_back(v.value_or(0.0));
        }
        if (!ok) return std::nullopt;
        return finish(k, Value{out}, shown, mark);
      }
      case KeyType::kEnum: {
        if (!node.IsScalar()) {
          add(shown, "expected one of: " + choices_text(k.choices) + ", got " + describe(node), mark);
          return std::nullopt;
        }
        const std::string given = node.Scalar();
        for (const auto& c : k.choices) {
          if (config_text::to_lower(c) == config_text::to_lower(given)) return finish(k, Value{c}, shown, mark);
        }
        const std::string guess = closest(given, k.choices);
        add(shown,
            "'" + given + "' is not one of: " + choices_text(k.choices) +
                (guess.empty() ? std::string() : " (did you mean '" + guess + "'?)"),
            mark);
        return std::nullopt;
      }
      case KeyType::kTimestamp: {
        std::optional<TimeNs> t;
        if (node.IsScalar()) t = parse_iso8601_utc(node.Scalar());
        if (!t) {
          add(shown, "expected an ISO-8601 UTC time like 2026-01-01T00:00:00Z, got " + describe(node), mark);
          return std::nullopt;
        }
        return finish(k, Value{static_cast<std::int64_t>(*t)}, shown, mark);
      }
      case KeyType::kString: {
        if (!node.IsScalar()) {
          add(shown, "expected a string, got " + describe(node), mark);
          return std::nullopt;
        }
        return finish(k, Value{node.Scalar()}, shown, mark);
      }
      case KeyType::kStringMap: {
        if (node.IsNull()) return finish(k, Value{std::map<std::string, std::string>{}}, shown, mark);
        if (!node.IsMap()) {
          add(shown, "expected a mapping of names to scalars, got " + describe(node), mark);
          return std::nullopt;
        }
        std::map<std::string, std::string> out;
        bool ok = true;
        for (auto it = node.begin(); it != node.end(); ++it) {
          const YAML::Node key(it->first);
          const YAML::Node value(it->second);
          const std::string name = key.IsScalar() ? key.Scalar() : std::string();
          if (!valid_map_name(name)) {
            add(shown, "entry names must match [A-Za-z_][A-Za-z0-9_.-]*, got " + describe(key), key.Mark());
            ok = false;
            continue;
          }
          const std::string entry = shown + "." + name;
          if (!value.IsScalar()) {
            add(entry, "expected a scalar (number, bool or text), got " + describe(value), key.Mark());
            ok = false;
          } else if (!out.emplace(name, value.Scalar()).second) {
            add(entry, "duplicate key", key.Mark());
            ok = false;
          }
        }
        if (!ok) return std::nullopt;
        return finish(k, Value{out}, shown, mark);
      }
      case KeyType::kRecordList: break;
    }
    return std::nullopt;
  }

  std::optional<double> number(const KeyInfo& k, const YAML::Node& node, const std::string& shown,
                               const YAML::Mark& mark, const std::string& expect) {
    if (!is_plain_scalar(node)) {
      add(shown, expect + ", got " + describe(node), mark);
      return std::nullopt;
    }
    double v = 0.0;
    switch (config_text::parse_number(node.Scalar(), v)) {
      case config_text::NumberParse::kOk: break;
      case config_text::NumberParse::kNotANumber:
        add(shown, expect + ", got " + describe(node), mark);
        return std::nullopt;
      case config_text::NumberParse::kNonFinite:
        add(shown, "'" + node.Scalar() + "' is not a finite number", mark);
        return std::nullopt;
    }
    if (k.range && !k.range->contains(v)) {
      add(shown, node.Scalar() + " is out of range " + k.range->to_string() + unit_suffix(k), mark);
      return std::nullopt;
    }
    return v;
  }

  std::optional<Value> finish(const KeyInfo& k, Value v, const std::string& shown, const YAML::Mark& mark) {
    if (k.check) {
      const std::string msg = k.check(v);
      if (!msg.empty()) {
        add(shown, msg, mark);
        return std::nullopt;
      }
    }
    return v;
  }

  // ---- applying the table ------------------------------------------------------------------------------------------

  void apply_keys(const YAML::Node& root, Config& cfg) {
    std::vector<const KeyInfo*> computed_defaults;
    std::map<std::string, std::string> group_owner;  // one-of group -> path of the member given
    std::set<std::string> given;
    for (const KeyInfo& k : config_schema()) {
      if (!k.list_path.empty()) continue;  // record fields: applied with their list
      const Found f = find_path(root, k.path);
      if (f.ok) given.insert(k.path);
      if (f.ok && !k.one_of.empty()) {
        const auto [it, inserted] = group_owner.emplace(k.one_of, k.path);
        if (!inserted) {
          add(k.path, "conflicts with " + it->second + " (set at most one of the pair)", f.key.Mark());
          continue;
        }
      }
      if (k.type == KeyType::kRecordList) {
        apply_list(k, f, cfg, computed_defaults);
        continue;
      }
      if (!f.ok) {
        if (k.default_value) k.set(cfg, 0, *k.default_value);
        if (k.default_action) computed_defaults.push_back(&k);
        continue;
      }
      if (const auto v = convert(k, f.value, k.path, f.key.Mark())) k.set(cfg, 0, *v);
    }
    const std::function<bool(const std::string&)> is_given = [&given](const std::string& p) {
      return given.count(p) > 0;
    };
    for (const KeyInfo* k : computed_defaults) {
      try {
        k->default_action(cfg, is_given);
      } catch (const std::exception& e) {
        add(k->path, std::string("cannot compute the default: ") + e.what(), YAML::Mark::null_mark());
      }
    }
  }

  void apply_list(const KeyInfo& k, const Found& f, Config& cfg, std::vector<const KeyInfo*>& computed_defaults) {
    std::vector<const KeyInfo*> fields;
    for (const KeyInfo& field : config_schema()) {
      if (field.list_path == k.path) fields.push_back(&field);
    }
    if (!f.ok) {
      if (k.default_value) k.set(cfg, 0, *k.default_value);
      if (k.default_action) computed_defaults.push_back(&k);
      return;
    }
    if (!f.value.IsSequence()) {
      std::string names;
      for (const KeyInfo* field : fields) names += (names.empty() ? "" : ", ") + field->name();
      add(k.path, "expected a list of mappings {" + names + "}, got " + describe(f.value), f.key.Mark());
      return;
    }
    const std::size_t n = f.value.size();
    k.set(cfg, 0, Value{static_cast<std::int64_t>(n)});
    for (std::size_t i = 0; i < n; ++i) {
      const YAML::Node el = f.value[i];
      const std::string shown = k.path + "[" + std::to_string(i) + "]";
      if (!el.IsMap()) {
        std::string names;
        for (const KeyInfo* field : fields) names += (names.empty() ? "" : ", ") + field->name();
        add(shown, "expected a mapping {" + names + "}, got " + describe(el), el.Mark());
        continue;
      }
      bool element_ok = true;
      for (const KeyInfo* field : fields) {
        const std::string fshown = shown + "." + field->name();
        const Found ff = find_in_map(el, field->name());
        if (!ff.ok) {
          if (field->required) {
            add(fshown, "required key missing", el.Mark());
            element_ok = false;
          } else if (field->default_value) {
            field->set(cfg, i, *field->default_value);
          }
          continue;
        }
        if (const auto v = convert(*field, ff.value, fshown, ff.key.Mark())) {
          field->set(cfg, i, *v);
        } else {
          element_ok = false;
        }
      }
      if (element_ok && k.check_element) {
        const std::string msg = k.check_element(cfg, i);
        if (!msg.empty()) add(shown, msg, el.Mark());
      }
    }
  }

  std::string source_;
  std::vector<ConfigIssue> issues_;
  std::vector<Override> overrides_;
  std::set<std::string> failed_;
};

// ---- to_yaml ---------------------------------------------------------------------------------------------------

std::string key_comment(const KeyInfo& k) {
  std::string c = "# ";
  if (!k.unit.symbol.empty()) c += "[" + k.unit.symbol + "] ";
  c += k.doc;
  if (k.range) c += "; range " + k.range->to_string();
  if (k.type == KeyType::kEnum) c += "; one of " + choices_text(k.choices);
  return c;
}

void emit_line(std::ostringstream& out, const std::string& line, const std::string& comment) {
  out << line;
  if (!comment.empty()) {
    constexpr std::size_t kCommentColumn = 44;
    out << std::string(line.size() < kCommentColumn ? kCommentColumn - line.size() : 1, ' ') << comment;
  }
  out << '\n';
}

}  // namespace

void assemble_simulation(Config& cfg) {
  const Eigen::Vector3d gyro_bias = cfg.simulation.imu.errors.gyro_bias_radps;
  const Eigen::Vector3d accel_bias = cfg.simulation.imu.errors.accel_bias_mps2;
  cfg.simulation.imu = cfg.imu;
  cfg.simulation.imu.errors.gyro_bias_radps = gyro_bias;
  cfg.simulation.imu.errors.accel_bias_mps2 = accel_bias;
  cfg.simulation.gnss = cfg.gnss;
  cfg.simulation.heading = cfg.gyrocompass;
  cfg.simulation.speed_log = cfg.speed_log;
}

Config load_config_string(const std::string& yaml, const std::string& source_name,
                          const std::vector<std::string>& overrides) {
  Loader loader(source_name);
  return loader.load(yaml, overrides);
}

Config load_config_file(const std::string& path, const std::vector<std::string>& overrides) {
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(path, ec);
  auto fail = [&path](const std::string& msg) {
    ConfigIssue issue;
    issue.where = path;
    issue.message = msg;
    return ConfigError({issue});
  };
  if (ec || !std::filesystem::exists(st)) throw fail("config file not found");
  if (!std::filesystem::is_regular_file(st)) throw fail("not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw fail("cannot open config file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw fail("cannot read config file");
  return load_config_string(text.str(), path, overrides);
}

Config default_config() { return load_config_string("", "<defaults>"); }

std::string to_yaml(const Config& cfg, const YamlOptions& options) {
  std::ostringstream out;
  std::vector<std::string> open;  // components of the mapping currently open
  const auto& sections = config_sections();
  auto section_doc = [&sections](const std::string& path) {
    for (const auto& s : sections) {
      if (s.path == path) return s.doc;
    }
    return std::string();
  };
  for (const KeyInfo& k : config_schema()) {
    if (!k.emit || !k.list_path.empty()) continue;
    const std::vector<std::string> comps = split_path(k.parent());
    std::size_t common = 0;
    while (common < open.size() && common < comps.size() && open[common] == comps[common]) ++common;
    open.resize(common);
    for (std::size_t j = common; j < comps.size(); ++j) {
      open.push_back(comps[j]);
      std::string path;
      for (const auto& c : open) path = join_path(path, c);
      const std::string indent(2 * j, ' ');
      if (options.comments && j == 0) out << '\n';
      if (options.comments) {
        const std::string doc = section_doc(path);
        if (!doc.empty()) out << indent << "# " << doc << '\n';
      }
      out << indent << comps[j] << ":\n";
    }
    const std::string indent(2 * comps.size(), ' ');
    const std::string comment = options.comments ? key_comment(k) : std::string();
    if (k.type != KeyType::kRecordList) {
      emit_line(out, indent + k.name() + ": " + format_value(k, k.get(cfg, 0)), comment);
      continue;
    }
    const auto n = static_cast<std::size_t>(std::get<std::int64_t>(k.get(cfg, 0)));
    if (n == 0) {
      emit_line(out, indent + k.name() + ": []", comment);
      if (options.comments) {
        // Show the element layout, so an empty list still documents its fields.
        std::string fields;
        for (const KeyInfo& f : config_schema()) {
          if (f.list_path == k.path) fields += (fields.empty() ? "" : ", ") + f.name() + ": <" + f.type_text() + ">";
        }
        out << indent << "# e.g. " << k.name() << ": [{" << fields << "}]\n";
      }
      continue;
    }
    emit_line(out, indent + k.name() + ":", comment);
    std::vector<const KeyInfo*> fields;
    for (const KeyInfo& f : config_schema()) {
      if (f.list_path == k.path) fields.push_back(&f);
    }
    for (std::size_t i = 0; i < n; ++i) {
      std::string line = indent + "  - {";
      for (std::size_t j = 0; j < fields.size(); ++j) {
        line += (j ? ", " : "") + fields[j]->name() + ": " + format_value(*fields[j], fields[j]->get(cfg, i));
      }
      out << line << "}\n";
    }
  }
  return out.str();
}

}  // namespace shipnav::io

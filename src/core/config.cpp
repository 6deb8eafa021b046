#include "core/config.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>

#include "core/error.hpp"
#include "core/units.hpp"

namespace floes {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      std::size_t sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

namespace {

std::string last_part(const std::string& path) {
  auto p = path.rfind('.');
  return p == std::string::npos ? path : path.substr(p + 1);
}

std::string location(const std::string& source, const YAML::Node& node) {
  const YAML::Mark m = node.Mark();
  std::ostringstream s;
  s << source;
  if (m.line >= 0) s << ":" << (m.line + 1);
  return s.str();
}

std::string format_double(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

// Parse a number that may carry a unit ("25 km"); converts to `units`.
double parse_double(const YAML::Node& node, const KeySpec& spec, const std::string& where) {
  const std::string text = node.as<std::string>();
  char* end = nullptr;
  double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str()) {
    throw ConfigError(where + ": key '" + spec.path + "' expects a number" +
                      (spec.units.empty() ? "" : " in " + spec.units) + ", got '" + text + "'");
  }
  std::string rest(end);
  rest.erase(0, rest.find_first_not_of(" \t"));
  if (!rest.empty()) {
    if (spec.units.empty()) {
      throw ConfigError(where + ": key '" + spec.path + "' takes a plain number, got '" + text +
                        "'");
    }
    try {
      v = unit_conversion(rest, spec.units, where + ": key '" + spec.path + "'")(v);
    } catch (const ConfigError&) {
      throw;
    } catch (const Error& e) {
      throw ConfigError(e.what());
    }
  }
  if (!std::isfinite(v)) {
    throw ConfigError(where + ": key '" + spec.path + "' must be finite, got '" + text + "'");
  }
  return v;
}

void check_range(double v, const KeySpec& spec, const std::string& where) {
  if ((spec.min && v < *spec.min) || (spec.max && v > *spec.max)) {
    std::ostringstream s;
    s << where << ": key '" << spec.path << "' = " << format_double(v) << " is out of range [";
    s << (spec.min ? format_double(*spec.min) : "-inf") << ", "
      << (spec.max ? format_double(*spec.max) : "inf") << "]";
    if (!spec.units.empty() && spec.units != "1") s << " " << spec.units;
    s << "; " << spec.help;
    throw ConfigError(s.str());
  }
}

ConfigValue parse_value(const YAML::Node& node, const KeySpec& spec, const std::string& where) {
  auto wrong = [&](const std::string& expect) -> ConfigError {
    std::string got;
    try {
      got = node.IsScalar() ? "'" + node.as<std::string>() + "'"
                            : (node.IsSequence() ? "a list" : "a mapping");
    } catch (...) {
      got = "an unreadable value";
    }
    return ConfigError(where + ": key '" + spec.path + "' expects " + expect + ", got " + got);
  };
  switch (spec.type) {
    case KeyType::Bool: {
      if (!node.IsScalar()) throw wrong("true or false");
      bool b;
      if (!YAML::convert<bool>::decode(node, b)) throw wrong("true or false");
      return b;
    }
    case KeyType::Int: {
      if (!node.IsScalar()) throw wrong("an integer");
      const std::string t = node.as<std::string>();
      char* end = nullptr;
      long long v = std::strtoll(t.c_str(), &end, 10);
      if (end == t.c_str() || *end != '\0') throw wrong("an integer");
      check_range(static_cast<double>(v), spec, where);
      return static_cast<std::int64_t>(v);
    }
    case KeyType::Double: {
      if (!node.IsScalar()) throw wrong("a number");
      double v = parse_double(node, spec, where);
      check_range(v, spec, where);
      return v;
    }
    case KeyType::String: {
      if (!node.IsScalar()) throw wrong("a string");
      return node.as<std::string>();
    }
    case KeyType::Choice: {
      if (!node.IsScalar()) throw wrong("one of the names listed by 'floes describe'");
      const std::string v = node.as<std::string>();
      if (std::find(spec.choices.begin(), spec.choices.end(), v) == spec.choices.end()) {
        std::string list;
        for (const auto& c : spec.choices) list += (list.empty() ? "" : ", ") + c;
        throw ConfigError(where + ": key '" + spec.path + "' = '" + v + "' is not one of: " +
                          list);
      }
      return v;
    }
    case KeyType::DoubleList: {
      std::vector<double> out;
      if (node.IsScalar()) {
        out.push_back(parse_double(node, spec, where));
      } else if (node.IsSequence()) {
        for (const auto& item : node) {
          if (!item.IsScalar()) throw wrong("a list of numbers");
          out.push_back(parse_double(item, spec, where));
        }
      } else {
        throw wrong("a list of numbers");
      }
      for (double v : out) check_range(v, spec, where);
      return out;
    }
  }
  throw wrong("a value");
}

}  // namespace

std::string key_type_name(KeyType t) {
  switch (t) {
    case KeyType::Bool: return "bool";
    case KeyType::Int: return "int";
    case KeyType::Double: return "double";
    case KeyType::String: return "string";
    case KeyType::Choice: return "choice";
    case KeyType::DoubleList: return "list of double";
  }
  return "?";
}

std::string format_value(const ConfigValue& v) {
  struct Visitor {
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(std::int64_t i) const { return std::to_string(i); }
    std::string operator()(double d) const { return format_double(d); }
    std::string operator()(const std::string& s) const { return s.empty() ? "\"\"" : s; }
    std::string operator()(const std::vector<double>& l) const {
      std::string s = "[";
      for (std::size_t i = 0; i < l.size(); ++i) s += (i ? ", " : "") + format_double(l[i]);
      return s + "]";
    }
  };
  return std::visit(Visitor{}, v);
}

// ---------------------------------------------------------------- Schema

void Schema::add(KeySpec spec) {
  if (keys_.count(spec.path)) throw std::logic_error("config key declared twice: " + spec.path);
  std::string p = spec.path;
  keys_.emplace(p, std::move(spec));
}

void Schema::add_bool(const std::string& path, bool def, const std::string& help) {
  add({path, KeyType::Bool, "", def, {}, {}, {}, help});
}
void Schema::add_int(const std::string& path, std::int64_t def, std::optional<double> min,
                     std::optional<double> max, const std::string& help) {
  add({path, KeyType::Int, "", def, min, max, {}, help});
}
void Schema::add_double(const std::string& path, double def, const std::string& units,
                        std::optional<double> min, std::optional<double> max,
                        const std::string& help) {
  add({path, KeyType::Double, units, def, min, max, {}, help});
}
void Schema::add_string(const std::string& path, const std::string& def, const std::string& help) {
  add({path, KeyType::String, "", def, {}, {}, {}, help});
}
void Schema::add_choice(const std::string& path, const std::string& def,
                        std::vector<std::string> choices, const std::string& help) {
  if (std::find(choices.begin(), choices.end(), def) == choices.end()) {
    throw std::logic_error("default of " + path + " is not among its choices");
  }
  add({path, KeyType::Choice, "", def, {}, {}, std::move(choices), help});
}
void Schema::add_double_list(const std::string& path, std::vector<double> def,
                             const std::string& units, std::optional<double> min,
                             std::optional<double> max, const std::string& help) {
  add({path, KeyType::DoubleList, units, std::move(def), min, max, {}, help});
}

const KeySpec* Schema::find(const std::string& path) const {
  auto it = keys_.find(path);
  return it == keys_.end() ? nullptr : &it->second;
}

bool Schema::is_section(const std::string& prefix) const {
  const std::string p = prefix + ".";
  auto it = keys_.lower_bound(p);
  return it != keys_.end() && it->first.compare(0, p.size(), p) == 0;
}

std::string Schema::closest(const std::string& path) const {
  std::string best;
  std::size_t best_d = static_cast<std::size_t>(-1);
  const std::string leaf = last_part(path);
  for (const auto& [k, spec] : keys_) {
    std::size_t d = std::min(edit_distance(path, k), edit_distance(leaf, last_part(k)) + 1);
    if (d < best_d) {
      best_d = d;
      best = k;
    }
  }
  return best;
}

// ---------------------------------------------------------------- Config

Config::Config(const Schema& schema) : schema_(&schema), source_("<defaults>") {
  for (const auto& [k, spec] : schema.keys()) values_[k] = spec.default_value;
}

Config Config::from_file(const Schema& schema, const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw ConfigError(path + ": cannot open the configuration file (check the path; "
                      "'floes run' with no file runs the embedded default scene)");
  }
  std::stringstream ss;
  ss << in.rdbuf();
  return from_yaml(schema, ss.str(), path);
}

Config Config::from_yaml(const Schema& schema, const std::string& yaml,
                         const std::string& source) {
  Config cfg(schema);
  cfg.source_ = source;
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw ConfigError(source + ":" + std::to_string(e.mark.line + 1) + ": malformed YAML: " +
                      e.msg);
  }
  if (!root || root.IsNull()) return cfg;
  if (!root.IsMap()) {
    throw ConfigError(source + ": the top level must be a mapping of sections (key: value)");
  }
  // Walk the tree depth first; mappings are sections unless the path is a declared key.
  // (Recursion, not a vector of nodes: YAML::Node assignment writes through to the node.)
  std::function<void(const std::string&, const YAML::Node&)> visit;
  visit = [&](const std::string& path, const YAML::Node& node) {
    const std::string where = location(source, node);
    if (const KeySpec* spec = schema.find(path)) {
      if (node.IsNull()) {
        throw ConfigError(where + ": key '" + path + "' has no value (" + spec->help + ")");
      }
      cfg.values_[path] = parse_value(node, *spec, where);
      cfg.where_[path] = where;
      return;
    }
    if (node.IsMap() && schema.is_section(path)) {
      for (auto it = node.begin(); it != node.end(); ++it) {
        visit(path + "." + it->first.as<std::string>(), it->second);
      }
      return;
    }
    throw ConfigError(where + ": unknown key '" + path + "'; did you mean '" +
                      schema.closest(path) + "'? ('floes describe' lists every key)");
  };
  for (auto it = root.begin(); it != root.end(); ++it) visit(it->first.as<std::string>(), it->second);
  return cfg;
}

void Config::set_from_text(const std::string& path, const std::string& value,
                           const std::string& source) {
  const KeySpec* s = schema_->find(path);
  if (!s) {
    throw ConfigError(source + ": unknown key '" + path + "'; did you mean '" +
                      schema_->closest(path) + "'? ('floes describe' lists every key)");
  }
  YAML::Node node;
  try {
    node = YAML::Load(value);
  } catch (const YAML::Exception& e) {
    throw ConfigError(source + ": value of '" + path + "' is not valid YAML: " + e.msg);
  }
  if (!node || node.IsNull()) {
    throw ConfigError(source + ": key '" + path + "' has no value (" + s->help + ")");
  }
  values_[path] = parse_value(node, *s, source);
  where_[path] = source;
}

void Config::set_override(const std::string& assignment) {
  auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw ConfigError("--set '" + assignment + "': expected key=value, e.g. --set run.days=3");
  }
  set_from_text(assignment.substr(0, eq), assignment.substr(eq + 1),
                "--set " + assignment.substr(0, eq));
}

const KeySpec& Config::spec(const std::string& path, KeyType expected) const {
  const KeySpec* s = schema_->find(path);
  if (!s) throw std::logic_error("config key not declared: " + path);
  bool ok = s->type == expected || (expected == KeyType::String && s->type == KeyType::Choice);
  if (!ok) throw std::logic_error("config key " + path + " read with the wrong type");
  return *s;
}

bool Config::get_bool(const std::string& path) const {
  spec(path, KeyType::Bool);
  return std::get<bool>(values_.at(path));
}
std::int64_t Config::get_int(const std::string& path) const {
  spec(path, KeyType::Int);
  return std::get<std::int64_t>(values_.at(path));
}
double Config::get_double(const std::string& path) const {
  spec(path, KeyType::Double);
  return std::get<double>(values_.at(path));
}
const std::string& Config::get_string(const std::string& path) const {
  spec(path, KeyType::String);
  return std::get<std::string>(values_.at(path));
}
const std::vector<double>& Config::get_double_list(const std::string& path) const {
  spec(path, KeyType::DoubleList);
  return std::get<std::vector<double>>(values_.at(path));
}
bool Config::is_set(const std::string& path) const { return where_.count(path) != 0; }

void Config::fail(const std::string& path, const std::string& message) const {
  auto it = where_.find(path);
  const std::string where = it != where_.end() ? it->second : source_ + " (default value)";
  throw ConfigError(where + ": key '" + path + "': " + message);
}

std::string Config::to_yaml(bool include_defaults) const {
  // Nested YAML from dotted paths (keys are sorted, so sections are contiguous).
  std::ostringstream out;
  std::vector<std::string> open;
  for (const auto& [path, value] : values_) {
    const KeySpec& s = schema_->keys().at(path);
    if (!include_defaults && !is_set(path)) continue;
    std::vector<std::string> parts;
    std::stringstream ss(path);
    for (std::string p; std::getline(ss, p, '.');) parts.push_back(p);
    std::size_t common = 0;
    while (common < open.size() && common + 1 < parts.size() && open[common] == parts[common]) {
      ++common;
    }
    open.resize(common);
    for (std::size_t i = common; i + 1 < parts.size(); ++i) {
      out << std::string(2 * i, ' ') << parts[i] << ":\n";
      open.push_back(parts[i]);
    }
    std::string text = format_value(value);
    if (s.type == KeyType::String) text = "\"" + std::get<std::string>(value) + "\"";
    out << std::string(2 * (parts.size() - 1), ' ') << parts.back() << ": " << text << "\n";
  }
  return out.str();
}

}  // namespace floes

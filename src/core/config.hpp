#pragma once
// Configuration: every key is declared once in a Schema (type, units, default, range, help);
// a Config is a YAML scene validated against it. STYLE rule 5: declare and validate once,
// loudly. Unknown keys, wrong types and out-of-range values are ConfigErrors that name the
// file, line and key path, and suggest the closest valid key.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace floes {

enum class KeyType { Bool, Int, Double, String, Choice, DoubleList };

using ConfigValue = std::variant<bool, std::int64_t, double, std::string, std::vector<double>>;

struct KeySpec {
  std::string path;   // dotted path, e.g. "dynamics.cfl"
  KeyType type = KeyType::Double;
  std::string units;  // UDUNITS-2 string for Double keys ("m", "Pa", "m s-1"), "1" dimensionless
  ConfigValue default_value;
  std::optional<double> min;  // inclusive bounds for Int, Double and DoubleList entries
  std::optional<double> max;
  std::vector<std::string> choices;  // allowed values of a Choice key
  std::string help;
};

/// The declared keys. Modules add their keys in a `declare_config(Schema&)` function.
class Schema {
 public:
  void add_bool(const std::string& path, bool def, const std::string& help);
  void add_int(const std::string& path, std::int64_t def, std::optional<double> min,
               std::optional<double> max, const std::string& help);
  void add_double(const std::string& path, double def, const std::string& units,
                  std::optional<double> min, std::optional<double> max, const std::string& help);
  void add_string(const std::string& path, const std::string& def, const std::string& help);
  void add_choice(const std::string& path, const std::string& def,
                  std::vector<std::string> choices, const std::string& help);
  void add_double_list(const std::string& path, std::vector<double> def, const std::string& units,
                       std::optional<double> min, std::optional<double> max,
                       const std::string& help);

  const KeySpec* find(const std::string& path) const;
  /// The declared key nearest to `path` (edit distance on the whole path and the last part).
  std::string closest(const std::string& path) const;
  /// True when some declared key starts with "prefix." (a section).
  bool is_section(const std::string& prefix) const;
  const std::map<std::string, KeySpec>& keys() const { return keys_; }

 private:
  void add(KeySpec spec);
  std::map<std::string, KeySpec> keys_;
};

/// A validated configuration: every declared key has a value (given or default).
class Config {
 public:
  explicit Config(const Schema& schema);

  /// Parse YAML text; `source` names it in messages (a file path or "<embedded default>").
  static Config from_yaml(const Schema& schema, const std::string& yaml, const std::string& source);
  static Config from_file(const Schema& schema, const std::string& path);

  /// Apply a command-line override "a.b=value" (value parsed as YAML).
  void set_override(const std::string& assignment);
  /// Set a key from YAML text with `source` for messages.
  void set_from_text(const std::string& path, const std::string& value, const std::string& source);

  bool get_bool(const std::string& path) const;
  std::int64_t get_int(const std::string& path) const;
  double get_double(const std::string& path) const;
  const std::string& get_string(const std::string& path) const;  // String and Choice keys
  const std::vector<double>& get_double_list(const std::string& path) const;
  /// True when the key was given in the file or on the command line (not defaulted).
  bool is_set(const std::string& path) const;

  /// YAML of every key that differs from its default (for output metadata and restarts).
  std::string to_yaml(bool include_defaults = false) const;
  const std::string& source() const { return source_; }
  const Schema& schema() const { return *schema_; }

  /// Throw a ConfigError about `path` (used by modules for cross-key checks before step 1).
  [[noreturn]] void fail(const std::string& path, const std::string& message) const;

 private:
  const KeySpec& spec(const std::string& path, KeyType expected) const;
  const Schema* schema_;
  std::string source_;
  std::map<std::string, ConfigValue> values_;
  std::map<std::string, std::string> where_;  // path -> "file:line" of the value given
};

/// Levenshtein edit distance between two names (for "did you mean" suggestions).
std::size_t edit_distance(const std::string& a, const std::string& b);

/// Short human name of a key type ("double", "list of double", ...).
std::string key_type_name(KeyType t);
/// A value as text (for describe and to_yaml).
std::string format_value(const ConfigValue& v);

}  // namespace floes

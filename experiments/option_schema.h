#pragma once
// The keys an experiment config may set, with their types and ranges. The
// schema is data: the config loader validates every key against it before any
// work starts, and the point runner maps each key onto the options structs
// (experiments/pipeline_options_from_config.h).

#include <cstdint>
#include <map>
#include <string>
#include <variant>
#include <vector>

#include "base/status.h"

namespace tpfit {

enum class OptionType { kBool, kInt, kDouble, kString };

using OptionValue = std::variant<bool, std::int64_t, double, std::string>;
// Dotted key ("smoothing.mu") -> value. std::map keeps keys sorted, which
// makes the canonical text (and so the point hash) independent of the order
// keys were written in.
using OptionMap = std::map<std::string, OptionValue>;

struct OptionSpec {
  std::string key;
  OptionType type = OptionType::kDouble;
  double min_value = -1e300;         // for kInt and kDouble, inclusive unless min_exclusive
  double max_value = 1e300;          // inclusive unless max_exclusive
  std::vector<std::string> choices;  // allowed strings for kString (empty: any)
  std::string doc;                   // one line, with the unit
  bool min_exclusive = false;        // the range is (min, ...
  bool max_exclusive = false;        // ..., max)
};

// "[lo, hi]", "(lo, hi)" and so on; empty for bools and strings.
std::string OptionRangeText(const OptionSpec& spec);

class OptionSchema {
 public:
  void Add(OptionSpec spec);
  // An old spelling of `key` (an existing key), accepted for one release.
  void AddAlias(const std::string& alias, const std::string& key);
  // The key `key` stands for: itself, or the key an alias names.
  std::string Canonical(const std::string& key) const;
  bool IsAlias(const std::string& key) const { return aliases_.count(key) > 0; }
  const std::map<std::string, std::string>& aliases() const { return aliases_; }
  // Finds keys and aliases alike.
  const OptionSpec* Find(const std::string& key) const;
  const std::vector<OptionSpec>& specs() const { return specs_; }

  // Checks type and range; `why` says what is wrong (without a location).
  bool Check(const std::string& key, const OptionValue& value, std::string* why) const;

 private:
  std::vector<OptionSpec> specs_;
  std::map<std::string, std::size_t> index_;
  std::map<std::string, std::string> aliases_;  // alias -> key
};

// Stable text form: bools as true/false, ints as digits, doubles with 17
// significant digits, strings as written.
std::string OptionValueText(const OptionValue& value);

// Short form for tables and file names: doubles with up to 6 digits.
std::string OptionValueShortText(const OptionValue& value);

const char* OptionTypeName(OptionType type);

}  // namespace tpfit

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
  double min_value = -1e300;  // inclusive, for kInt and kDouble
  double max_value = 1e300;   // inclusive
  std::vector<std::string> choices;  // allowed strings for kString (empty: any)
  std::string doc;                   // one line, with the unit
};

class OptionSchema {
 public:
  void Add(OptionSpec spec);
  const OptionSpec* Find(const std::string& key) const;
  const std::vector<OptionSpec>& specs() const { return specs_; }

  // Checks type and range; `why` says what is wrong (without a location).
  bool Check(const std::string& key, const OptionValue& value, std::string* why) const;

 private:
  std::vector<OptionSpec> specs_;
  std::map<std::string, std::size_t> index_;
};

// Stable text form: bools as true/false, ints as digits, doubles with 17
// significant digits, strings as written.
std::string OptionValueText(const OptionValue& value);

// Short form for tables and file names: doubles with up to 6 digits.
std::string OptionValueShortText(const OptionValue& value);

const char* OptionTypeName(OptionType type);

}  // namespace tpfit

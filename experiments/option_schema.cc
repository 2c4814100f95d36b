#include "experiments/option_schema.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <glog/logging.h>

namespace tpfit {

void OptionSchema::Add(OptionSpec spec) {
  CHECK(index_.count(spec.key) == 0) << "duplicate option key " << spec.key;
  index_[spec.key] = specs_.size();
  specs_.push_back(std::move(spec));
}

void OptionSchema::AddAlias(const std::string& alias, const std::string& key) {
  CHECK(index_.count(key) == 1) << "alias " << alias << " of unknown key " << key;
  CHECK(index_.count(alias) == 0 && aliases_.count(alias) == 0) << "duplicate key " << alias;
  aliases_[alias] = key;
}

std::string OptionSchema::Canonical(const std::string& key) const {
  const auto it = aliases_.find(key);
  return it == aliases_.end() ? key : it->second;
}

const OptionSpec* OptionSchema::Find(const std::string& key) const {
  const auto it = index_.find(Canonical(key));
  return it == index_.end() ? nullptr : &specs_[it->second];
}

bool OptionSchema::Check(const std::string& key, const OptionValue& value,
                         std::string* why) const {
  const OptionSpec* spec = Find(key);
  if (spec == nullptr) {
    *why = "unknown key '" + key + "'";
    return false;
  }
  const auto type_error = [&]() {
    *why = "'" + key + "' must be " + OptionTypeName(spec->type) + ", got '" +
           OptionValueText(value) + "'";
    return false;
  };
  double number = 0.0;
  switch (spec->type) {
    case OptionType::kBool:
      if (!std::holds_alternative<bool>(value)) return type_error();
      return true;
    case OptionType::kString: {
      if (!std::holds_alternative<std::string>(value)) return type_error();
      const std::string& s = std::get<std::string>(value);
      if (!spec->choices.empty() &&
          std::find(spec->choices.begin(), spec->choices.end(), s) == spec->choices.end()) {
        std::string all;
        for (const std::string& c : spec->choices) all += (all.empty() ? "" : ", ") + c;
        *why = "'" + key + "' must be one of {" + all + "}, got '" + s + "'";
        return false;
      }
      return true;
    }
    case OptionType::kInt:
      if (!std::holds_alternative<std::int64_t>(value)) return type_error();
      number = static_cast<double>(std::get<std::int64_t>(value));
      break;
    case OptionType::kDouble:
      if (std::holds_alternative<std::int64_t>(value)) {
        number = static_cast<double>(std::get<std::int64_t>(value));
      } else if (std::holds_alternative<double>(value)) {
        number = std::get<double>(value);
      } else {
        return type_error();
      }
      if (!std::isfinite(number)) {
        *why = "'" + key + "' must be finite";
        return false;
      }
      break;
  }
  const bool below = spec->min_exclusive ? number <= spec->min_value : number < spec->min_value;
  const bool above = spec->max_exclusive ? number >= spec->max_value : number > spec->max_value;
  if (below || above) {
    char buf[160];
    std::snprintf(buf, sizeof(buf), "'%s' = %.10g is out of range %s", key.c_str(), number,
                  OptionRangeText(*spec).c_str());
    *why = buf;
    return false;
  }
  return true;
}

std::string OptionRangeText(const OptionSpec& spec) {
  if (spec.type != OptionType::kInt && spec.type != OptionType::kDouble) return "";
  char buf[96];
  std::snprintf(buf, sizeof(buf), "%c%.10g, %.10g%c", spec.min_exclusive ? '(' : '[',
                spec.min_value, spec.max_value, spec.max_exclusive ? ')' : ']');
  return buf;
}

std::string OptionValueText(const OptionValue& value) {
  if (std::holds_alternative<bool>(value)) return std::get<bool>(value) ? "true" : "false";
  if (std::holds_alternative<std::int64_t>(value)) {
    return std::to_string(std::get<std::int64_t>(value));
  }
  if (std::holds_alternative<double>(value)) {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%.17g", std::get<double>(value));
    return buf;
  }
  return std::get<std::string>(value);
}

std::string OptionValueShortText(const OptionValue& value) {
  if (std::holds_alternative<double>(value)) {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%.6g", std::get<double>(value));
    return buf;
  }
  return OptionValueText(value);
}

const char* OptionTypeName(OptionType type) {
  switch (type) {
    case OptionType::kBool:
      return "a boolean";
    case OptionType::kInt:
      return "an integer";
    case OptionType::kDouble:
      return "a number";
    case OptionType::kString:
      return "a string";
  }
  return "?";
}

}  // namespace tpfit

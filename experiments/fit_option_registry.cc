// Applying, parsing, validating and printing the options of the registry
// (the rows are in fit_option_table.cc).

#include <glog/logging.h>

#include <cstdlib>
#include <sstream>

#include "base/json_writer.h"
#include "experiments/fit_option_table.h"

namespace tpfit {
namespace {

const FitOptionBinding* FindBinding(const std::string& key) {
  static const std::map<std::string, const FitOptionBinding*> index = [] {
    std::map<std::string, const FitOptionBinding*> m;
    for (const FitOptionBinding& b : FitOptionBindings()) m[b.spec.key] = &b;
    return m;
  }();
  const auto it = index.find(FitOptionSchema().Canonical(key));
  return it == index.end() ? nullptr : it->second;
}

std::string Canonicalised(const std::string& key) {
  const OptionSchema& schema = FitOptionSchema();
  if (!schema.IsAlias(key)) return key;
  LOG(WARNING) << "option key '" << key << "' is deprecated; use '" << schema.Canonical(key) << "'";
  return schema.Canonical(key);
}

}  // namespace

const OptionSchema& FitOptionSchema() {
  static const OptionSchema schema = [] {
    OptionSchema s;
    for (const FitOptionBinding& b : FitOptionBindings()) s.Add(b.spec);
    for (const auto& [alias, key] : DeprecatedFitOptionKeys()) s.AddAlias(alias, key);
    return s;
  }();
  return schema;
}

Status ApplyFitOptions(const OptionMap& values, FitPipelineOptions* options) {
  for (const auto& [key, value] : values) {
    std::string why;
    if (!FitOptionSchema().Check(key, value, &why)) return Status::InvalidInput(why);
    FindBinding(Canonicalised(key))->set(value, options);
  }
  return Status::Ok();
}

Status ValidateFitOptions(const FitPipelineOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) return Status::InvalidInput("invalid options: " + why);
  return Status::Ok();
}

Status ParseOptionValue(const std::string& key, const std::string& text, OptionValue* value) {
  const OptionSpec* spec = FitOptionSchema().Find(key);
  if (spec == nullptr) return Status::InvalidInput("unknown option key '" + key + "'");
  char* end = nullptr;
  switch (spec->type) {
    case OptionType::kBool:
      if (text != "true" && text != "false") {
        return Status::InvalidInput("'" + key + "' must be true or false, got '" + text + "'");
      }
      *value = text == "true";
      break;
    case OptionType::kInt: {
      const long long v = std::strtoll(text.c_str(), &end, 10);
      if (end == text.c_str() || *end != '\0') {
        return Status::InvalidInput("'" + key + "' must be an integer, got '" + text + "'");
      }
      *value = static_cast<std::int64_t>(v);
      break;
    }
    case OptionType::kDouble: {
      const double v = std::strtod(text.c_str(), &end);
      if (end == text.c_str() || *end != '\0') {
        return Status::InvalidInput("'" + key + "' must be a number, got '" + text + "'");
      }
      *value = v;
      break;
    }
    case OptionType::kString:
      *value = text;
      break;
  }
  std::string why;
  if (!FitOptionSchema().Check(key, *value, &why)) return Status::InvalidInput(why);
  return Status::Ok();
}

Status ParseOptionAssignments(const std::string& text, OptionMap* values) {
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (item.empty()) continue;
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos) {
      return Status::InvalidInput("--set expects key=value, got '" + item + "'");
    }
    const std::string key = item.substr(0, eq);
    OptionValue value;
    if (Status s = ParseOptionValue(key, item.substr(eq + 1), &value); !s.ok()) {
      return Status::InvalidInput("--set: " + s.message());
    }
    const std::string canonical = Canonicalised(key);
    if (values->count(canonical) > 0) {
      return Status::InvalidInput("--set: '" + canonical + "' given twice");
    }
    (*values)[canonical] = value;
  }
  return Status::Ok();
}

OptionMap FitOptionValues(const FitPipelineOptions& options) {
  OptionMap values;
  for (const FitOptionBinding& b : FitOptionBindings()) values[b.spec.key] = b.get(options);
  return values;
}

std::string FitOptionsJson(const FitPipelineOptions& options, const std::string& prefix) {
  JsonWriter w;
  w.BeginObject();
  for (const FitOptionBinding& b : FitOptionBindings()) {
    if (b.spec.key.compare(0, prefix.size(), prefix) != 0) continue;
    w.Key(b.spec.key);
    std::visit([&w](const auto& x) { w.Value(x); }, b.get(options));
  }
  w.EndObject();
  return w.str();
}

std::string FitOptionsHelp() {
  const FitPipelineOptions defaults;
  std::ostringstream out;
  out << "Options (--set key=value,...; YAML configs; fit.json). key  type  range  "
         "default: doc\n";
  for (const FitOptionBinding& b : FitOptionBindings()) {
    const OptionSpec& s = b.spec;
    std::string range = OptionRangeText(s);
    for (const std::string& c : s.choices) range += (range.empty() ? "{" : "|") + c;
    if (!s.choices.empty()) range += "}";
    out << "  " << s.key << "  " << OptionTypeName(s.type) << (range.empty() ? "" : "  " + range)
        << "  " << OptionValueShortText(b.get(defaults)) << ": " << s.doc << "\n";
  }
  out << "Deprecated keys (accepted for one release):\n";
  for (const auto& [alias, key] : DeprecatedFitOptionKeys()) {
    out << "  " << alias << " -> " << key << "\n";
  }
  return out.str();
}

}  // namespace tpfit

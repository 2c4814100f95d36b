#pragma once
// The option registry: every option of FitPipelineOptions, keyed by its
// struct path ("preprocess.smoothing.mu"), with type, range, default and a
// line of doc. The one key is used everywhere: `--set`, the verbs' flag
// spellings (apps/option_flags.h), YAML configs, fit.json and sweep points.
// Old short keys are deprecated aliases for one release.

#include <string>
#include <utility>
#include <vector>

#include "experiments/option_binding.h"
#include "experiments/option_schema.h"
#include "pipeline/fit_pipeline_options.h"

namespace tpfit {

const std::vector<FitOptionBinding>& FitOptionBindings();

// (old key, key) of every deprecated spelling.
const std::vector<std::pair<std::string, std::string>>& DeprecatedFitOptionKeys();

// The schema of every binding and alias (for config validation).
const OptionSchema& FitOptionSchema();

// Applies checked values (aliases allowed; each logs a deprecation warning);
// an unknown key or a value out of range gives InvalidInput naming the key.
// Does not validate the combination: see ValidateFitOptions.
[[nodiscard]] Status ApplyFitOptions(const OptionMap& values, FitPipelineOptions* options);

// FitPipelineOptions::IsValid as a Status: "invalid options: <key> ...".
[[nodiscard]] Status ValidateFitOptions(const FitPipelineOptions& options);

// "key=value,key=value" (the --set flag) parsed against the schema into
// canonical keys.
[[nodiscard]] Status ParseOptionAssignments(const std::string& text, OptionMap* values);

// A value written as text ("0.5", "true", "exact") typed as `key` wants.
[[nodiscard]] Status ParseOptionValue(const std::string& key, const std::string& text,
                                      OptionValue* value);

// Every option and its current value (canonical keys).
OptionMap FitOptionValues(const FitPipelineOptions& options);

// Every option whose key starts with `prefix` and its value, as a JSON object.
std::string FitOptionsJson(const FitPipelineOptions& options, const std::string& prefix = "");

// The registry as text for `--help-options`: key, type, range or choices,
// default and doc, then the deprecated aliases.
std::string FitOptionsHelp();

}  // namespace tpfit

#pragma once
// The one table of named fit-pipeline options: key, type, range and how it
// reads/writes FitPipelineOptions. Experiment configs are validated against
// it, `tpfit fit --set key=value` uses it, and reports dump every option
// through it, so a name means the same everywhere.

#include <functional>
#include <string>
#include <vector>

#include "experiments/option_schema.h"
#include "pipeline/fit_pipeline_options.h"

namespace tpfit {

struct FitOptionBinding {
  OptionSpec spec;
  std::function<OptionValue(const FitPipelineOptions&)> get;
  std::function<void(const OptionValue&, FitPipelineOptions*)> set;  // value already checked
};

const std::vector<FitOptionBinding>& FitOptionBindings();

// The schema of every binding (for config validation).
OptionSchema FitOptionSchema();

// Applies checked values; unknown keys or bad values give InvalidInput
// naming the key. Validates the result with FitPipelineOptions::IsValid.
[[nodiscard]] Status ApplyFitOptions(const OptionMap& values, FitPipelineOptions* options);

// "key=value,key=value" (the --set flag) parsed against the schema.
[[nodiscard]] Status ParseOptionAssignments(const std::string& text, OptionMap* values);

// Every bound option and its current value, as a JSON object.
std::string FitOptionsJson(const FitPipelineOptions& options);

}  // namespace tpfit

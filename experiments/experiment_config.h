#pragma once
// An experiment is a YAML file: data sets, base options, sweep axes, figures.
// The schema is documented in experiments/README.md. Loading validates every
// key, type, range and file before any work starts, and names the key and
// file:line:column of what is wrong.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "base/status.h"
#include "experiments/option_schema.h"

namespace tpfit {

struct DatasetSpec {
  std::string name;       // label in tables (defaults to the file stem / generator)
  std::string file;       // G-code path, resolved against the config's folder
  std::string generator;  // analytic path generator (when file is empty)
  std::uint64_t seed = 0;                // generator seed (noise)
  std::map<std::string, double> params;  // generator parameters
};

struct GeneratorSpec {
  std::string name;
  std::vector<std::string> params;  // accepted parameter names
};

struct SweepAxis {
  std::string key;  // canonical (an alias in the file is resolved)
  std::vector<OptionValue> values;
  SourceLocation location;  // of the key in the file
};

enum class SweepMode { kProduct, kZip };

struct ExperimentConfig {
  std::string source_path;  // the YAML file
  std::string name;
  std::string description;
  std::string stage = "fit";  // which pipeline a point runs
  std::vector<DatasetSpec> datasets;
  OptionMap base_options;                                  // canonical keys
  std::map<std::string, SourceLocation> option_locations;  // of base_options' keys
  SweepMode mode = SweepMode::kProduct;
  std::vector<SweepAxis> axes;
  std::vector<std::string> figures;
};

struct ConfigVocabulary {
  const OptionSchema* options = nullptr;
  std::vector<GeneratorSpec> generators;
  // Parameters a file dataset may set (e.g. slicing: first_run, max_moves).
  std::vector<std::string> file_params;
  std::vector<std::string> stages;
  std::vector<std::string> figures;
};

[[nodiscard]] Status LoadExperimentConfig(const std::string& path, const ConfigVocabulary& vocab,
                                          ExperimentConfig* config);
[[nodiscard]] Status ParseExperimentConfig(const std::string& yaml_text,
                                           const std::string& source_path,
                                           const ConfigVocabulary& vocab,
                                           ExperimentConfig* config);

}  // namespace tpfit

#pragma once
// The inputs of an experiment: a corpus G-code file (optionally sliced to a
// few runs / moves) or a generated analytic path with optional Gaussian
// noise. Both become a Program, so every stage treats them alike; a
// generated path is one G1 run printed as G-code and read back.

#include <memory>
#include <string>
#include <vector>

#include "base/status.h"
#include "experiments/experiment_config.h"
#include "io/program.h"

namespace tpfit {

// The generator table (names and parameter names) and the slicing
// parameters a file dataset accepts, for the config vocabulary.
std::vector<GeneratorSpec> DatasetGenerators();
std::vector<std::string> FileDatasetParams();

// Builds the input of `spec`. Files are read with ReadProgramFile; the
// slicing params first_run, num_runs and max_moves keep part of the runs.
[[nodiscard]] Status LoadDataset(const DatasetSpec& spec, Program* program);

// Every data set of `config`, loaded once before any point runs; points only
// read them (shared between worker threads).
using DatasetList = std::vector<std::shared_ptr<const Program>>;
[[nodiscard]] Status LoadDatasets(const ExperimentConfig& config, DatasetList* datasets);

}  // namespace tpfit

#pragma once
// The real PointRunner of `tpfit sweep`: runs one point's stage on its data
// set (loaded once for the whole sweep, read-only) with the point's options
// applied through the fit option table, and returns its metrics.
//
// Stages:
//   fit        FitToolPath + BuildRunOutput (g1 dialect, certified) and the
//              evaluation of input and output on the fitted runs.
//   smooth     preprocessing only; how far smoothing moved the points.
//   preprocess hard breaks, soft breaks and subsections (paper Figs 3/8).
// Figures of the config decide which artifacts a point writes into its
// artifact folder (see experiments/README.md).

#include <string>

#include "experiments/dataset_source.h"
#include "experiments/experiment_config.h"
#include "experiments/sweep_runner.h"

namespace tpfit {

// Generators, stages, figures and the fit option schema (static lifetime).
const ConfigVocabulary& SweepVocabulary();

struct PointRunnerOptions {
  // Worker threads inside one point (FitToolPath); 0 = all cores. With
  // several sweep jobs, 1 keeps the machine from being oversubscribed.
  int threads_per_point = 1;
  // "g1" output printing decimals for mm programs (inch programs get 2 more).
  int output_decimals_mm = 4;
};

PointRunner MakePointRunner(DatasetList datasets, const PointRunnerOptions& options);

// Validates every point's options as the runner will apply them (threads
// included) before any work, and fills each point's full_options_json. The
// first invalid point gives InvalidInput at the file:line:column of the
// config key its message names (else of its first swept key).
[[nodiscard]] Status ResolveSweepPoints(const ExperimentConfig& config,
                                        const PointRunnerOptions& options,
                                        std::vector<SweepPoint>* points);

}  // namespace tpfit

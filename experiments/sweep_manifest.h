#pragma once
// <out>/sweep.json: what a sweep folder holds (experiment name, stage, swept
// keys, figures, data sets, point count), written by `tpfit sweep` and
// carried over by `tpfit merge`, so that scripts/plot_sweep.py can draw the
// figures from the folder alone.

#include <string>

#include "base/status.h"
#include "experiments/experiment_config.h"

namespace tpfit {

std::string SweepManifestJson(const ExperimentConfig& config, std::size_t planned_points,
                              const std::string& software_version);

[[nodiscard]] Status WriteSweepManifest(const ExperimentConfig& config,
                                        std::size_t planned_points,
                                        const std::string& software_version,
                                        const std::string& out_dir);

// Copies <from>/points/*.json (and each point's artifact folder) into
// <to>/points/, keeping files that are already there; copies sweep.json
// when <to> has none. Used by `tpfit merge` so that a merged folder resumes.
[[nodiscard]] Status CopySweepPoints(const std::string& from, const std::string& to);

}  // namespace tpfit

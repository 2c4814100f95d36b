#pragma once
// Runs the points of a sweep on the cores of one machine, each from the same
// input state, writing one JSON file per point keyed by its config hash:
// <out>/points/<hash>.json. A point whose file exists with status "ok" is
// skipped, so an interrupted sweep resumes where it stopped.

#include <functional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "experiments/sweep_plan.h"

namespace tpfit {

struct PointMetrics {
  // Deterministic results (go into the sweep table, compared across shards).
  std::vector<std::pair<std::string, double>> values;
  // Text results (e.g. a fitter's failure note) for the table.
  std::vector<std::pair<std::string, std::string>> labels;
  // Wall times in seconds: recorded in the point file and timing.csv only,
  // since they differ from run to run.
  std::vector<std::pair<std::string, double>> timings_s;
};

// Runs one point; `artifact_dir` (<out>/points/<hash>/) may receive figures.
using PointRunner = std::function<Status(const ExperimentConfig& config, const SweepPoint& point,
                                         const std::string& artifact_dir,
                                         PointMetrics* metrics)>;

struct SweepRunOptions {
  int jobs = 1;          // worker threads (>= 1)
  Shard shard;           // which share of the points to run
  std::string out_dir;   // results folder
  bool show_progress = true;  // a line on stderr per finished point
  std::string software_version = "unknown";
};

struct SweepSummary {
  std::size_t planned = 0;   // points in the whole plan
  std::size_t in_shard = 0;  // points this shard owns
  std::size_t skipped = 0;   // already done (resumed)
  std::size_t ran = 0;
  std::size_t failed = 0;
};

[[nodiscard]] Status RunSweep(const ExperimentConfig& config, const std::vector<SweepPoint>& points,
                              const SweepRunOptions& options, const PointRunner& runner,
                              SweepSummary* summary);

// Reads the point files under each <dir>/points/, de-duplicates by hash,
// orders rows by plan index and writes <out_dir>/table.csv, table.md and
// timing.csv. Used after a run and by `tpfit merge` on shard outputs alike, so
// both give the same table. With `only_hashes`, other point files (left
// over from an edited config in the same folder) are ignored.
[[nodiscard]] Status WriteSweepTables(const std::vector<std::string>& point_dirs,
                                      const std::string& out_dir, std::size_t* rows,
                                      const std::set<std::string>* only_hashes = nullptr);

}  // namespace tpfit

// tpfit sweep CONFIG [--jobs N] [--shard K/N] [--out DIR] [--figures=false]
// Runs every point of an experiment config (experiments/README.md), resuming
// finished points, then writes the sweep table and draws its figures.

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "apps/command_registry.h"
#include "apps/common_flags.h"
#include "base/plot_runner.h"
#include "experiments/fit_option_table.h"
#include "experiments/point_runner.h"
#include "experiments/sweep_manifest.h"

DEFINE_int32(jobs, 1, "sweep: points run in parallel on this machine (>= 1)");
DECLARE_string(set);  // apps/option_flags.cc
DEFINE_string(shard, "1/1", "sweep: run only share K of N of the points (K/N, 1-based)");

namespace tpfit::apps {
namespace {

int Fail(const Status& s) { return apps::Fail("sweep", s); }

int RunSweepCommand(const std::vector<std::string>& args) {
  if (args.size() != 1) return UsageError("sweep", "expected exactly one CONFIG file");
  ExperimentConfig config;
  if (Status s = LoadExperimentConfig(args[0], SweepVocabulary(), &config); !s.ok()) {
    return Fail(s);
  }
  // --set overrides the config's base options for every point; a key the
  // config also gives (or sweeps) is a usage error.
  OptionMap overrides;
  if (Status s = ParseOptionAssignments(FLAGS_set, &overrides); !s.ok()) {
    return UsageError("sweep", s.message());
  }
  for (const auto& [key, value] : overrides) {
    const bool swept = std::any_of(config.axes.begin(), config.axes.end(),
                                   [&key = key](const SweepAxis& a) { return a.key == key; });
    if (swept || config.base_options.count(key) > 0) {
      return UsageError("sweep", "--set " + key + ": the config also gives it");
    }
    config.base_options[key] = value;
  }
  SweepRunOptions run;
  if (Status s = ParseShard(FLAGS_shard, &run.shard); !s.ok()) {
    return UsageError("sweep", s.message());
  }
  if (FLAGS_jobs < 1) return UsageError("sweep", "--jobs must be at least 1");
  run.jobs = FLAGS_jobs;
  run.out_dir = FLAGS_out.empty() ? "results/sweeps/" + config.name : FLAGS_out;
  run.software_version = TPFIT_VERSION;
  if (FLAGS_threads < 0) return UsageError("sweep", "--threads must be >= 0");
  PointRunnerOptions runner_options;
  runner_options.threads_per_point = FLAGS_threads > 0 ? FLAGS_threads : (run.jobs == 1 ? 0 : 1);
  // Every point's options are validated before any work (exit 2 naming the
  // config's file:line:column).
  std::vector<SweepPoint> points = ExpandSweep(config);
  if (Status s = ResolveSweepPoints(config, runner_options, &points); !s.ok()) return Fail(s);

  DatasetList datasets;
  if (Status s = LoadDatasets(config, &datasets); !s.ok()) return Fail(s);
  std::cerr << "tpfit sweep: " << config.name << ": " << points.size() << " points ("
            << config.datasets.size() << " data sets), shard " << run.shard.index << "/"
            << run.shard.count << ", " << run.jobs << " jobs -> " << run.out_dir << "\n";
  if (Status s = WriteSweepManifest(config, points.size(), run.software_version, run.out_dir);
      !s.ok()) {
    return Fail(s);
  }
  SweepSummary summary;
  if (Status s = RunSweep(config, points, run, MakePointRunner(datasets, runner_options),
                          &summary);
      !s.ok()) {
    return Fail(s);
  }
  std::size_t rows = 0;
  std::set<std::string> planned;  // the table shows this config's points only
  for (const SweepPoint& p : points) planned.insert(p.hash);
  if (Status s = WriteSweepTables({run.out_dir}, run.out_dir, &rows, &planned); !s.ok()) {
    return Fail(s);
  }
  std::cerr << "tpfit sweep: " << summary.in_shard << " points in this shard: " << summary.ran
            << " run, " << summary.skipped << " resumed, " << summary.failed << " failed; "
            << run.out_dir << "/table.csv has " << rows << " rows\n";
  if (FLAGS_figures && !config.figures.empty()) {
    std::cerr << "tpfit sweep: drawing " << config.figures.size() << " figures\n";
    if (Status s = RunPlotScript(std::string(TPFIT_SCRIPTS_DIR) + "/plot_sweep.py", {run.out_dir});
        !s.ok()) {
      return Fail(s);
    }
  }
  if (summary.failed > 0) {
    return Fail(Status::Internal(std::to_string(summary.failed) +
                                 " points failed (see the message column of table.csv)"));
  }
  return 0;
}

TPFIT_REGISTER_COMMAND(
    {"sweep",
     "tpfit sweep CONFIG [--jobs N] [--shard K/N] [--out DIR] "
     "[--set key=value,...] [--figures=false]",
     "run a parameter study from a YAML experiment config (resumable, shardable)",
     RunSweepCommand});

}  // namespace
}  // namespace tpfit::apps

// tpfit sweep CONFIG [--jobs N] [--shard K/N] [--out DIR] [--figures=false]
// Runs every point of an experiment config (experiments/README.md), resuming
// finished points, then writes the sweep table and draws its figures.

#include <filesystem>
#include <iostream>

#include "apps/command_registry.h"
#include "apps/common_flags.h"
#include "base/plot_runner.h"
#include "experiments/point_runner.h"
#include "experiments/sweep_manifest.h"

DEFINE_int32(jobs, 1, "sweep: points run in parallel on this machine (>= 1)");
DEFINE_string(shard, "1/1", "sweep: run only share K of N of the points (K/N, 1-based)");

namespace tpfit::apps {
namespace {

int Fail(const Status& s) {
  std::cerr << "tpfit sweep: " << s.message() << "\n";
  return s.ExitCode();
}

int RunSweepCommand(const std::vector<std::string>& args) {
  if (args.size() != 1) return UsageError("sweep", "expected exactly one CONFIG file");
  ExperimentConfig config;
  if (Status s = LoadExperimentConfig(args[0], SweepVocabulary(), &config); !s.ok()) {
    return Fail(s);
  }
  SweepRunOptions run;
  if (Status s = ParseShard(FLAGS_shard, &run.shard); !s.ok()) return Fail(s);
  if (FLAGS_jobs < 1) return Fail(Status::InvalidInput("--jobs must be at least 1"));
  run.jobs = FLAGS_jobs;
  run.out_dir = FLAGS_out.empty() ? "results/sweeps/" + config.name : FLAGS_out;
  run.software_version = TPFIT_VERSION;
  const std::vector<SweepPoint> points = ExpandSweep(config);

  DatasetList datasets;
  if (Status s = LoadDatasets(config, &datasets); !s.ok()) return Fail(s);
  PointRunnerOptions runner_options;
  runner_options.threads_per_point = FLAGS_threads > 0 ? FLAGS_threads : (run.jobs == 1 ? 0 : 1);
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

TPFIT_REGISTER_COMMAND({"sweep",
                        "tpfit sweep CONFIG [--jobs N] [--shard K/N] [--out DIR] [--figures=false]",
                        "run a parameter study from a YAML experiment config (resumable, shardable)",
                        RunSweepCommand});

}  // namespace
}  // namespace tpfit::apps

#include "experiments/sweep_runner.h"

#include <yaml-cpp/yaml.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <mutex>

#include "base/atomic_file.h"
#include "base/json_writer.h"
#include "base/parallel_for.h"

namespace tpfit {
namespace {

std::string PointFilePath(const std::string& out_dir, const SweepPoint& p) {
  return out_dir + "/points/" + p.hash + ".json";
}

bool PointAlreadyDone(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return false;
  try {
    const YAML::Node node = YAML::LoadFile(path);
    return node["status"] && node["status"].Scalar() == "ok";
  } catch (const YAML::Exception&) {
    return false;  // unreadable: run it again
  }
}

std::string PointJson(const ExperimentConfig& config, const SweepPoint& p,
                      const SweepRunOptions& options, const Status& status,
                      const PointMetrics& metrics, double seconds) {
  JsonWriter w;
  w.BeginObject();
  w.Field("schema", "tpfit.sweep.point").Field("schema_version", 1);
  w.Field("experiment", config.name);
  w.Field("index", p.index).Field("hash", p.hash);
  w.Field("software_version", options.software_version);
  w.Field("dataset", config.datasets[p.dataset_index].name);
  w.Field("seed", static_cast<std::int64_t>(config.datasets[p.dataset_index].seed));
  w.Key("axes").BeginObject();
  for (const auto& [k, v] : p.axis_values) w.Field(k, OptionValueShortText(v));
  w.EndObject();
  w.Key("effective_config").Raw(p.effective_config);
  if (!p.full_options_json.empty()) w.Key("options").Raw(p.full_options_json);
  w.Field("status", status.ok() ? "ok" : "failed");
  w.Field("message", status.message());
  w.Key("metrics").BeginObject();
  for (const auto& [k, v] : metrics.values) w.Field(k, v);
  w.EndObject();
  w.Key("labels").BeginObject();
  for (const auto& [k, v] : metrics.labels) w.Field(k, v);
  w.EndObject();
  w.Key("timings_s").BeginObject();
  for (const auto& [k, v] : metrics.timings_s) w.Field(k, v);
  w.Field("point_total", seconds);
  w.EndObject();
  w.EndObject();
  return w.str() + "\n";
}

}  // namespace

Status RunSweep(const ExperimentConfig& config, const std::vector<SweepPoint>& points,
                const SweepRunOptions& options, const PointRunner& runner,
                SweepSummary* summary) {
  if (options.jobs < 1) return Status::InvalidInput("--jobs must be at least 1");
  if (Status s = MakeDirectories(options.out_dir + "/points"); !s.ok()) return s;
  *summary = SweepSummary();
  summary->planned = points.size();
  std::vector<const SweepPoint*> todo;
  for (const SweepPoint& p : points) {
    if (!options.shard.Contains(p.index)) continue;
    ++summary->in_shard;
    if (PointAlreadyDone(PointFilePath(options.out_dir, p))) {
      ++summary->skipped;
    } else {
      todo.push_back(&p);
    }
  }
  std::mutex mutex;  // guards summary, progress output and the first I/O error
  Status io_error;
  // The project's one worker pool; a point is one work item.
  ParallelFor(todo.size(), options.jobs, [&](std::size_t i) {
    const SweepPoint& p = *todo[i];
    const std::string artifacts = options.out_dir + "/points/" + p.hash;
    PointMetrics metrics;
    const auto t0 = std::chrono::steady_clock::now();
    Status status = MakeDirectories(artifacts);
    if (status.ok()) status = runner(config, p, artifacts, &metrics);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const Status written = WriteFileAtomically(
        PointFilePath(options.out_dir, p), PointJson(config, p, options, status, metrics, seconds));
    std::lock_guard<std::mutex> lock(mutex);
    ++summary->ran;
    if (!status.ok()) ++summary->failed;
    if (!written.ok() && io_error.ok()) io_error = written;
    if (options.show_progress) {
      std::cerr << "[sweep " << config.name << "] " << summary->ran << "/" << todo.size()
                << " run (" << summary->skipped << " resumed, " << summary->failed
                << " failed): point " << p.index << " " << (status.ok() ? "ok" : "FAILED")
                << (status.ok() ? "" : ": " + status.message()) << "\n";
    }
  });
  return io_error;
}

}  // namespace tpfit

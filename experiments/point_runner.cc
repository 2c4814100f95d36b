#include "experiments/point_runner.h"

#include <algorithm>

#include "experiments/fit_option_table.h"
#include "experiments/point_stages.h"

namespace tpfit {
namespace {

bool Needs(const ExperimentConfig& config, std::initializer_list<const char*> figures) {
  for (const char* f : figures) {
    if (std::find(config.figures.begin(), config.figures.end(), f) != config.figures.end()) {
      return true;
    }
  }
  return false;
}

// The options a point runs with: the registry defaults, the point's values,
// the runner's thread count.
Status PointOptions(const SweepPoint& point, const PointRunnerOptions& options,
                    FitPipelineOptions* out) {
  *out = FitPipelineOptions();
  if (Status s = ApplyFitOptions(point.options, out); !s.ok()) return s;
  out->threads = options.threads_per_point;
  return ValidateFitOptions(*out);
}

// Where the config sets the key `message` names, else its first swept key.
SourceLocation BlameLocation(const ExperimentConfig& config, const std::string& message) {
  std::string best;
  SourceLocation where{config.source_path, 0, 0};
  for (const SweepAxis& a : config.axes) {
    if (message.find(a.key) != std::string::npos && a.key.size() > best.size()) {
      best = a.key;
      where = a.location;
    }
  }
  for (const auto& [key, location] : config.option_locations) {
    if (message.find(key) != std::string::npos && key.size() > best.size()) {
      best = key;
      where = location;
    }
  }
  if (best.empty() && !config.axes.empty()) where = config.axes.front().location;
  return where;
}

}  // namespace

Status ResolveSweepPoints(const ExperimentConfig& config, const PointRunnerOptions& options,
                          std::vector<SweepPoint>* points) {
  for (SweepPoint& p : *points) {
    FitPipelineOptions applied;
    if (Status s = PointOptions(p, options, &applied); !s.ok()) {
      std::string values;
      for (const auto& [k, v] : p.axis_values) {
        values += (values.empty() ? "" : ", ") + k + " = " + OptionValueShortText(v);
      }
      return Status::InvalidInputAt(BlameLocation(config, s.message()),
                                    "point " + std::to_string(p.index) +
                                        (values.empty() ? "" : " (" + values + ")") + ": " +
                                        s.message());
    }
    p.full_options_json = FitOptionsJson(applied);
  }
  return Status::Ok();
}

const ConfigVocabulary& SweepVocabulary() {
  static const ConfigVocabulary vocab = [] {
    ConfigVocabulary v;
    v.options = &FitOptionSchema();
    v.generators = DatasetGenerators();
    v.file_params = FileDatasetParams();
    v.stages = {"fit", "smooth", "preprocess"};
    v.figures = {"hbp", "smoothing", "fit_overlay", "fit_curvature",
                 "curvature", "curvature_3d", "tradeoff", "pareto"};
    return v;
  }();
  return vocab;
}

PointRunner MakePointRunner(DatasetList datasets, const PointRunnerOptions& options) {
  return [datasets = std::move(datasets), options](const ExperimentConfig& config,
                                                   const SweepPoint& point,
                                                   const std::string& artifact_dir,
                                                   PointMetrics* metrics) -> Status {
    if (point.dataset_index >= datasets.size()) {
      return Status::InvalidInput("point " + std::to_string(point.index) + ": no data set loaded");
    }
    StageContext context;
    context.program = datasets[point.dataset_index].get();
    context.artifact_dir = artifact_dir;
    context.output_decimals_mm = options.output_decimals_mm;
    if (Status s = PointOptions(point, options, &context.options); !s.ok()) return s;
    if (config.stage == "fit") {
      context.write_artifacts =
          Needs(config, {"fit_overlay", "fit_curvature", "curvature", "curvature_3d"});
      return RunFitStage(context, metrics);
    }
    if (config.stage == "smooth") {
      context.write_artifacts = Needs(config, {"smoothing"});
      return RunSmoothStage(context, metrics);
    }
    if (config.stage == "preprocess") {
      context.write_artifacts = Needs(config, {"hbp"});
      return RunPreprocessStage(context, metrics);
    }
    return Status::InvalidInput("unknown stage '" + config.stage + "'");
  };
}

}  // namespace tpfit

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

}  // namespace

const ConfigVocabulary& SweepVocabulary() {
  static const OptionSchema schema = FitOptionSchema();
  static const ConfigVocabulary vocab = [] {
    ConfigVocabulary v;
    v.options = &schema;
    v.generators = DatasetGenerators();
    v.file_params = FileDatasetParams();
    v.stages = {"fit", "smooth", "preprocess"};
    v.figures = {"hbp", "smoothing", "fit_overlay", "curvature", "tradeoff"};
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
    if (Status s = ApplyFitOptions(point.options, &context.options); !s.ok()) return s;
    context.options.threads = options.threads_per_point;
    if (config.stage == "fit") {
      context.write_artifacts = Needs(config, {"fit_overlay", "curvature"});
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

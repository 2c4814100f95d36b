#pragma once
// The stage functions behind MakePointRunner (experiments/point_runner.h),
// one a file: point_fit_stage.cc, point_preprocess_stages.cc.

#include <string>

#include "base/status.h"
#include "experiments/sweep_runner.h"
#include "io/program.h"
#include "pipeline/fit_pipeline_options.h"

namespace tpfit {

struct StageContext {
  const Program* program = nullptr;      // the data set (read-only)
  FitPipelineOptions options;            // the point's options applied
  std::string artifact_dir;              // this point's folder
  bool write_artifacts = false;          // a figure of the config needs them
  int output_decimals_mm = 4;
};

[[nodiscard]] Status RunFitStage(const StageContext& context, PointMetrics* metrics);
[[nodiscard]] Status RunSmoothStage(const StageContext& context, PointMetrics* metrics);
[[nodiscard]] Status RunPreprocessStage(const StageContext& context, PointMetrics* metrics);

}  // namespace tpfit

#include "apps/shape_corners.h"

#include "base/parallel_for.h"
#include "pipeline/fit_pipeline_options.h"
#include "pipeline/hbp_identification.h"

namespace tpfit::apps {

std::vector<std::vector<std::size_t>> InputShapeCorners(const ToolPath& path, int threads) {
  const HbpOptions hbp = FitPipelineOptions().preprocess.hbp;
  std::vector<std::vector<std::size_t>> out(path.runs.size());
  ParallelFor(path.runs.size(), threads, [&](std::size_t r) {
    const G1Run& run = path.runs[r];
    if (run.points_mm.empty()) return;
    const bool feeds = run.feed_mm_per_min.size() + 1 == run.points_mm.size();
    out[r] = IdentifyHardBreaks(run.points_mm, feeds ? run.feed_mm_per_min : std::vector<double>(),
                                hbp)
                 .hbp_indices;
  });
  return out;
}

}  // namespace tpfit::apps

#include "evaluation/tolerance_estimate.h"

#include <vector>

#include "geometry/chord_sagitta.h"

namespace tpfit {

ToleranceEstimate EstimateToleranceFromG01(const ToolPath& path,
                                           const ToleranceEstimateOptions& options) {
  ChordSagittaOptions vertices;
  vertices.max_turn_angle_rad = options.max_turn_angle_rad;
  vertices.min_segment_mm = options.min_segment_mm;
  std::vector<double> sagittas;
  for (const G1Run& run : path.runs) AppendVertexSagittas(run.points_mm, vertices, &sagittas);
  ToleranceEstimate e;
  e.vertices_used = sagittas.size();
  if (sagittas.empty()) return e;
  e.estimated_tolerance_mm = PercentileInPlace(&sagittas, options.percentile);
  e.suggested_fit_tolerance_mm = options.suggested_factor * e.estimated_tolerance_mm;
  return e;
}

}  // namespace tpfit

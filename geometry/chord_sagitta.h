#pragma once
// How far a G01 polyline's chords sit from the smooth curve they were cut
// from, read back from the points alone. At a smooth vertex (small turning
// angle theta) the circle through P_{i-1}, P_i, P_{i+1} has curvature
// k = 2 sin(theta) / |P_{i+1} - P_{i-1}|, and a chord of length d of that
// circle leaves it by the sagitta k d^2 / 8. A high percentile of those
// sagittas estimates the CAM system's chordal tolerance (evaluation/
// tolerance_estimate.h for a whole file; the Ceres fitter for one request).

#include <Eigen/Core>
#include <vector>

namespace tpfit {

struct ChordSagittaOptions {
  // Vertices turning more than this are corners, not chord steps (rad).
  double max_turn_angle_rad = 0.17;  // ~10 degrees
  // Vertices turning less than this are skipped (rad; 0 keeps straight
  // ones, whose sagitta is 0). Points sampled along a segment turn by
  // round-off only and say nothing about the chords.
  double min_turn_angle_rad = 0.0;
  // Segments shorter than this are skipped (mm): duplicates and round-off.
  double min_segment_mm = 1e-4;
};

// Appends the sagitta (mm) of the longer adjacent chord at every smooth
// vertex of `points`.
void AppendVertexSagittas(const std::vector<Eigen::Vector3d>& points,
                          const ChordSagittaOptions& options, std::vector<double>* sagittas);

// The q-th percentile (q in (0, 1]) of `values`, reordering them; 0 when
// empty.
double PercentileInPlace(std::vector<double>* values, double q);

}  // namespace tpfit

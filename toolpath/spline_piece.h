#pragma once
// A fitted piece of an output tool path: the part of the tool path model
// that the output dialects (io/dialects) write and the evaluation
// (evaluation/) judges. Piece k starts where piece k-1 ends.

#include <cstddef>

#include "geometry/bspline_curve.h"

namespace tpfit {

struct SplinePiece {
  BSplineCurve curve;            // mm, clamped; its start is the current position
  double feed_mm_per_min = 0.0;  // > 0
  // The G1 run (ToolPath::runs index) it replaces; consecutive pieces with
  // the same run_index form one run in evaluations.
  std::size_t run_index = 0;
};

}  // namespace tpfit

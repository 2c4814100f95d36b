#pragma once
// The input of every spline output dialect: the fitted pieces of one G1 run
// in path order. Piece k starts where piece k-1 ends (the first starts at the
// tool's current position); every dialect relies on that and emits no start
// point.

#include <vector>

#include "geometry/bspline_curve.h"
#include "toolpath/spline_piece.h"

namespace tpfit {

// SplinePiece itself is part of the tool path model (toolpath/spline_piece.h).

// Where a piece came from in the input program: 0-based block indices, both
// inclusive (see G1Run in toolpath/toolpath.h). Only reported in JSON.
struct SourceBlockRange {
  std::size_t first_block = 0;
  std::size_t last_block = 0;
};

}  // namespace tpfit

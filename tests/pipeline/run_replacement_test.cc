// ShouldReplaceRun: the one rule by which `tpfit fit`, the streaming fit and
// the sweeps decide whether a fitted run replaces its G1 blocks.

#include <gtest/gtest.h>

#include "pipeline/fit_output.h"
#include "pipeline/subsection_fit.h"

namespace tpfit {
namespace {

G1Run StraightRun(int moves) {
  G1Run run;
  for (int i = 0; i <= moves; ++i) run.points_mm.push_back(Eigen::Vector3d(i, 0.5 * i, 0.0));
  run.feed_mm_per_min.assign(moves, 1000.0);
  return run;
}

FittedPiece PieceOfDegree(int degree) {
  FittedPiece piece;
  piece.curve.degree = degree;
  piece.curve.knots = ClampedUniformKnots(degree + 1, degree);
  for (int i = 0; i <= degree; ++i) piece.curve.control_points.push_back(Eigen::Vector3d(i, 0, 0));
  return piece;
}

TEST(ShouldReplaceRun, NeedsASplinePieceOfAnyDegreeAndEnoughMoves) {
  const G1Run run = StraightRun(5);
  RunFitResult polyline_only;
  polyline_only.pieces.push_back(PieceOfDegree(1));
  EXPECT_FALSE(ShouldReplaceRun(polyline_only, run, 3));

  RunFitResult cubic = polyline_only;
  cubic.pieces.push_back(PieceOfDegree(3));
  EXPECT_TRUE(ShouldReplaceRun(cubic, run, 3));

  // A baseline's degree-5 spline (occ-var) counts like a cubic.
  RunFitResult quintic = polyline_only;
  quintic.pieces.push_back(PieceOfDegree(5));
  EXPECT_TRUE(ShouldReplaceRun(quintic, run, 3));

  EXPECT_TRUE(ShouldReplaceRun(cubic, run, 5));
  EXPECT_FALSE(ShouldReplaceRun(cubic, run, 6));
  EXPECT_FALSE(ShouldReplaceRun(RunFitResult(), run, 0));
}

TEST(CountMotionLines, CountsAxisWordsOutsideComments) {
  const std::vector<std::string> lines = {
      "G1 X1.5 Y2 F100", "BSPLINE SD=3 X0.75 Y0.001 Z0. PL=2.2", "X-1 Y2 Z0. PL=0.",
      "G1", "(X1 is a comment)", "; Z5 too", "G05.1 Q1", "N10 G06.2 P3 K0. Z.5", "M2",
      "POLY PO[X]=(1.,0.2,0.1) PO[Y]=(2.,0.3) PO[Z]=(0.5,0.01)", "po[y]=(2.5,0.1)",
      "; PO[X]=(1.,2.)", "PL=0.5"};
  EXPECT_EQ(CountMotionLines(lines), 6u);
}

// A straight span written as one move is a fit too: the run is replaced.
TEST(ShouldReplaceRun, AStraightSpanIsAFit) {
  const G1Run run = StraightRun(5);
  RunFitResult line;
  line.pieces.push_back(PieceOfDegree(1));
  line.pieces.back().kind = FittedPiece::Kind::kLine;
  EXPECT_TRUE(ShouldReplaceRun(line, run, 3));
}

}  // namespace
}  // namespace tpfit

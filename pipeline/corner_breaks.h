#pragma once
// Hard breaks of the span method: only where the path really has a corner.
// The paper's HBPs also break at long lines, uneven spacing and compound
// candidates, and tolerance-level noise alone turns short segments by tens
// of degrees, so runs fall apart into pieces of a few points that stay G1.
// Here a vertex is a corner when its turning angle exceeds abs_angle_rad AND
// the path still turns by at least wide_angle_fraction of that (by default
// all of it) when measured
// over chords at least `baseline` long on either side (baseline =
// baseline_tolerances x the tolerance, and at least the two neighbouring
// segments), and beyond what noise could do to those chords: noise of size
// d (the tolerance) at a chord's ends turns a chord of length w by up to
// asin(2 d / w), so the wide angle must also exceed that sum over both
// sides. On full-length chords noise cannot fake a corner, while a real
// corner keeps its angle; where a run end or feed change cuts a chord short
// (the chords stop there, not at corners found before, which would cascade)
// the bound rises and noise alone makes no corner. A long line is no break
// by itself: it is one where its direction changes. Run ends and feed
// changes are always breaks.

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

namespace tpfit {

struct CornerBreakOptions {
  // Turning angle above which a vertex may be a corner (rad); 0.6 rad = 34
  // deg, the paper method's isAbsHBP threshold.
  double abs_angle_rad = 0.6;
  // Chords of the wide test are at least this many tolerances long
  // (dimensionless).
  double baseline_tolerances = 10.0;
  // The wide turning angle must reach this fraction of abs_angle_rad
  // (dimensionless, in (0, 1]). 1: a vertex that turns less than the corner
  // angle at the scale of the chords is a bend a curve rounds inside the
  // band. Measured at 2 eps against 0.5: flower C2 breaks 998 -> 781 (input
  // 826), stellabee 1.83 -> 1.93 moves per sinumerik block, cameo 2.29 ->
  // 2.24; the other corpus files unchanged.
  double wide_angle_fraction = 1.0;
  bool IsValid(std::string* why) const;
};

// Positions in `points` of the breaks, ascending: 0, every corner, every
// position in `forced` (feed changes), and points.size() - 1.
std::vector<std::size_t> IdentifyCornerBreaks(const std::vector<Eigen::Vector3d>& points,
                                              const std::vector<std::size_t>& forced,
                                              double tolerance_mm,
                                              const CornerBreakOptions& options);

}  // namespace tpfit

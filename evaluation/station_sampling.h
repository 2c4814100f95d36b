#pragma once
// The stations of the like-for-like evaluation: every path (G01 input,
// fitted splines, degree-1 fallbacks, printed chord output) becomes a
// sequence of points at a common arc-length spacing h, and the paper's
// finite differences (polyline_differentials.h) are applied to those points
// alone. Rule (evaluation/README.md gives the reasons):
// - A polyline (a G01 run after point reduction, or a degree-1 piece) keeps
//   every vertex as a station: its curvature lives at its vertices, and a
//   station off a vertex would cut the corner. A segment longer than
//   long_segment_factor * h gets ceil(L / h) - 1 new equally spaced points
//   (the paper's "add new points on long segments", so that the five-point
//   stencil of dk/ds spans about 4 h and not the whole line).
// - A curve of degree >= 2 gets round(L / h) (at least 1) equal arc-length
//   steps, the count nearest to the input's resolution; both ends are
//   stations, so a joint between pieces is a station like any other.
//   With a chordal tolerance eps > 0 the steps follow the curve's curvature
//   k as a CAM system with that chordal tolerance places its points: a step
//   is about min(h, sqrt(8 eps / k)), so that where the G01 input had short
//   chords on a tight bend the curve replacing it is not seen through
//   stations h apart (round(M) steps equally spaced in the measure
//   M = integral of max(1/h, sqrt(k / (8 eps))) ds). Not within h of a join
//   that is a corner (directions turning by more than corner_angle_rad):
//   a corner station's finite-difference curvature is 2 sin(phi) over its
//   neighbours' chord, so neighbours pulled closer by the bend into the
//   corner would read the same corner sharper than the input's (mb31 at
//   0.01 mm: 13.7 -> 31.5 /mm at a raster turnaround, neighbours 0.06 mm
//   away). The stations next to such a corner sit at chord h from it, as
//   the input's vertices sit a move from theirs (equal steps put them up to
//   h / 2 nearer or farther).
// - A join between consecutive pieces appears once. Stations closer than the
//   merge distance are then merged (ReducePoints), as the paper reduces points
//   before any finite difference.

#include <cstddef>
#include <vector>

#include "geometry/bspline_curve.h"
#include "geometry/polyline.h"

namespace tpfit {

struct StationRule {
  double spacing_mm = 0.1;           // h, > 0
  double long_segment_factor = 4.0;  // > 1: a polyline segment above factor * h is split
  double merge_distance_mm = 1e-3;   // > 0: closer stations are merged
  double chordal_tolerance_mm = 0.0;             // >= 0: curves' steps by curvature; 0: equal steps
  double corner_angle_rad = 0.5235987755982988;  // a join turning more is a corner (30 deg)
};

struct Stations {
  Polyline points_mm;
  // Polyline: index of the vertex at or before the station. Curves: index of
  // the curve the station lies on (the ending curve for a join).
  std::vector<std::size_t> source_index;
  // Curves: parameter of the station in its curve. Polyline: NaN.
  std::vector<double> u;
  // Polyline: vertex_station[j] is the station of vertex j (the merged one
  // for a vertex dropped by the merge).
  std::vector<std::size_t> vertex_station;
};

// Stations of a polyline with no coincident consecutive points.
Stations PolylineStations(const Polyline& points, const StationRule& rule);

// Stations of consecutive curves, each starting where the previous ends.
Stations CurveStations(const std::vector<BSplineCurve>& curves, const StationRule& rule);

// The default spacing of a G01 path: the median length of its segments after
// point reduction (0 when there are none).
double MedianSegmentLength(const std::vector<Polyline>& reduced_runs);

}  // namespace tpfit

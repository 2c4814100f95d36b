#pragma once
// Whether a curve inside a polyline's band runs along the polyline. The band
// is a tube: a curve may go forward, turn back and go forward again without
// leaving it, and a machine following that curve re-cuts a stretch the
// program crossed once. Such a loop is within the band both ways and yet not
// the programmed path; this check finds it.
//
// Rule: at a sample with unit tangent T, the curve runs forward when some
// segment within `radius_mm` of the point points along T (T . D > 0). Where
// the polyline zigzags inside the tolerance (quantised heights) a smooth
// curve still has a forward segment nearby; on a loop's way back every
// nearby segment points the other way. Samples: `samples_per_span` equal
// parameter steps on each knot span, both ends included; a sample where the
// curve has no tangent (C' = 0) is skipped.

#include <optional>

#include "geometry/bspline_curve.h"
#include "geometry/curve_polyline_bound.h"

namespace tpfit {

// Tangent samples per knot span that the pipeline and the certificate use:
// a loop inside the band turns half a turn over a good part of a knot span.
constexpr int kProgressSamplesPerSpan = 16;

// The first sampled parameter at which `curve` runs against the polyline of
// `field`, or nullopt when it runs forward at every sample. The segments
// searched are those within `band_mm` of the point (widened by a rounding
// allowance: a curve proven inside the band has one there). A polyline of
// one point has no direction: nullopt.
std::optional<double> FirstBackwardParameter(const BSplineCurve& curve,
                                             const PolylineDistanceField& field, double band_mm,
                                             int samples_per_span = kProgressSamplesPerSpan);

}  // namespace tpfit

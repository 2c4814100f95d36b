#pragma once
// Dialect "g1": each fitted spline re-discretised into fine G1 moves.
//
// Syntax (one line per chord, all three axes every time, the feed on the
// first line of each piece and whenever it changes):
//   G1 X10.0 Y0.5 Z-1. F1200.
//   G1 X10.2 Y0.52 Z-1.
//   ...
//   G1 X12.5 Y1. Z-1.        <- the piece's end point (its last control point)
// The piece's start point is the current position and is not printed.
//
// Chords. Each knot span is cut at parameters u_0 < u_1 < ... so that every
// chord stays within chord_tolerance_mm of the curve, decided by a rigorous
// bound, not a sagitta estimate. On [a, b] (h = b - a) with the linear
// interpolant L, the interpolation remainder gives
//   |C(u) - L(u)| <= h^2 / 8 * max_[a,b] |C''|                       (1)
// and L(u) lies on the chord. Tighter, for degree <= 3: with t the chord
// direction, if C runs forward along the chord (t.C' > 0 on [a, b], checked
// exactly: t.C' is a quadratic), C(u) projects onto the segment and its
// distance is that of P(C(u) - C(a)), P the projection across t, a function
// that vanishes at a and b, so
//   distance <= h^2 / 8 * max_[a,b] |P C''|                         (2)
// (straight lines with uneven speed need one chord). Inside a span C is a
// polynomial; for degree <= 3, C'' is affine, so |C''| and |P C''|
// are largest at an end of [a, b]; for higher degree (1) is used with the
// Taylor bound max |C''| <= sum_k |C^(k)(a)| h^(k-2)/(k-2)!. Cuts stay inside
// spans because C'' may jump at a knot. From each cut the step is the
// longest the bound allows (shrunk by the square-root rule until it holds),
// and chords longer than max_segment_length_mm are split further in
// parameter (a part of an interval keeps the bound of the whole).
//
// The tolerance is the chord error alone: printing adds up to
// 0.5 * 10^-decimals per axis on top (documented, not hidden).

#include <string>
#include <vector>

#include "geometry/bspline_curve.h"
#include "io/dialects/gcode_format.h"
#include "io/dialects/spline_piece.h"

namespace tpfit {

struct G1DialectOptions {
  // Largest distance in mm between the curve and its chords. The fit command
  // passes a share of the total tolerance band.
  double chord_tolerance_mm = 0.001;
  // Longest chord in mm; 0 means no limit.
  double max_segment_length_mm = 0.0;

  bool IsValid(std::string* why) const;
};

// The cut parameters of `curve`: ascending, the first is StartParameter()
// and the last EndParameter(). Every chord between consecutive cuts obeys
// the options above.
std::vector<double> G1CutParameters(const BSplineCurve& curve, const G1DialectOptions& options);

// Appends the G1 lines of one piece (its feed on the first line; a piece
// has one feed, so that covers every feed change).
void AppendG1Piece(const SplinePiece& piece, const G1DialectOptions& options,
                   const GcodeFormat& format, std::vector<std::string>* lines);

// All pieces in order.
std::vector<std::string> WriteG1Dialect(const std::vector<SplinePiece>& pieces,
                                        const G1DialectOptions& options,
                                        const GcodeFormat& format);

}  // namespace tpfit

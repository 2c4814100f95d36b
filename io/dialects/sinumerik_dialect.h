#pragma once
// Dialect "sinumerik": Siemens Sinumerik 840D B-spline interpolation.
//
// What the Siemens programming manuals say (Sinumerik 840D/840Di/810D
// Programming Guide Advanced 04.00, section 5.2; 840D sl / 828D Job planning
// manuals, "Spline interpolation (ASPLINE, BSPLINE, CSPLINE, ..., PW, SD,
// PL)"): BSPLINE is modal in the group of motion commands; in BSPLINE mode
// the programmed X Y Z of each block are control points; SD= is the spline
// degree (3 is the default, 2 allowed); PW= a point weight (omitted here:
// all weights 1); PL= the "parameter interval length" of the block, i.e. the
// knot spacing ("node distances", otherwise computed internally), with the
// value range of a path dimension. The manuals do not state which knot
// interval a block's PL belongs to, nor how the clamped end knots appear.
//
// Assumed here (and what the round-trip test reads back): the curve starts
// at the current position, which is control point P_0 and is not
// programmed; block j = 1..n-1 programs P_j and carries
//   PL = u_{j+p} - u_{j+p-1}
// with p = SD and our clamped knots u_0 = .. = u_p < .. < u_{n-1+p+1}. So
// blocks 1..n-p carry the n-p span lengths in order, and the last p-1
// blocks carry PL=0 (the zero intervals of the repeated end knot); the p+1
// equal start knots are implied by starting at the current position. This
// is the block-to-interval mapping of the public G-code writer
// PolySplineCurve::writeGCode in David Eller's genua/surf libraries
// ("PL=" kts[q+i] - kts[q+i-1] for control point i), except that that
// writer also programs P_0 with PL=0. Knots are printed shifted and scaled
// to program length units (program_knots.h). Because BSPLINE is modal, each
// piece is closed by a "G1" block so that the next piece starts a new curve.
//
// Example (one cubic span from the current point X0 Y0 Z0):
//   BSPLINE SD=3 X1. Y2. Z0. PL=5.6569 F1200.
//   X3. Y2. Z0. PL=0.
//   X4. Y0. Z0. PL=0.
//   G1

#include <string>
#include <vector>

#include "io/dialects/gcode_format.h"
#include "io/dialects/spline_piece.h"

namespace tpfit {

// Degree 2 or 3 (CHECKed: SD allows no other), at least degree+1 control
// points.
void AppendSinumerikBSplinePiece(const SplinePiece& piece, const GcodeFormat& format,
                                 std::vector<std::string>* lines);

std::vector<std::string> WriteSinumerikBSpline(const std::vector<SplinePiece>& pieces,
                                               const GcodeFormat& format);

}  // namespace tpfit

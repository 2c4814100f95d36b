#pragma once
// Dialect "sinumerik_poly": Siemens Sinumerik 840D polynomial interpolation,
// one POLY block per knot span of a cubic (or quadratic) piece.
//
// What the Siemens manuals say (Programming Guide Advanced 04.00, section
// 5.4; 840D sl Job planning, "Polynomial interpolation (POLY, POLYPATH)"):
// POLY is modal in the first G group (with G0, G1, G2, G3 and the splines)
// and is ended by another command of that group. A block programs, per
// axis, PO[X]=(xe,a2,a3): the end position xe and the coefficients of
// f(p) = a0 + a1 p + a2 p^2 + a3 p^3 on 0 <= p <= PL, where a0 is the
// axis position at the end of the preceding block; a trailing zero
// coefficient may be omitted, and an axis given by its end point only
// ("X12.5") moves linearly in p. PL is the length of the parameter
// interval of that block; PL=1 applies when none is programmed. The manuals
// call the polynomial interpolation an interface for "externally generated
// spline curves where the spline sections can be programmed directly".
//
// Assumed here (and what the round-trip test reads back): the block ends at
// the programmed end position, so the control's a1 follows from the printed
// xe, a2, a3 and the previous end point (a1 = xe - a0 - a2 - a3 at PL = 1).
// No PL is printed: each span is written on p in [0, 1], where the
// coefficients are lengths of the size of the span, so rounding them to the
// coordinate decimals moves the path by a bounded amount (below). The path
// is the same whatever PL is; only the parameter speed would differ, and the
// programmed F is the path feed.
//
// Why a second Sinumerik dialect: BSPLINE programs every control point (n-1
// blocks for n), POLY every knot span (n-3 blocks for a cubic with simple
// interior knots), so a cubic of one span between two corners is one block
// instead of three. The geometry is the same up to printing; BSPLINE keeps
// the joints exactly C2 whatever the rounding, POLY up to the rounding of
// the coefficients.
//
// Example (a cubic of two spans, from the current point X0 Y0 Z0):
//   POLY PO[X]=(2.,0.5,-0.25) PO[Y]=(1.,0.3) Z0. F1200.
//   PO[X]=(4.,-0.25,0.125) PO[Y]=(1.5,-0.2,0.05) Z0.
//   G1

#include <string>
#include <vector>

#include <Eigen/Core>

#include "geometry/bspline_curve.h"
#include "io/dialects/gcode_format.h"
#include "io/dialects/spline_piece.h"

namespace tpfit {

// One POLY block as printed, in program units, every number rounded to
// format.coordinate_decimals: the end point and the p^2 and p^3
// coefficients per axis on p in [0, 1].
struct SinumerikPolyBlock {
  Eigen::Vector3d end;
  Eigen::Vector3d a2;
  Eigen::Vector3d a3;
};

// The blocks of one piece (degree 2 or 3, CHECKed): one per knot span of
// non-zero length, in order.
std::vector<SinumerikPolyBlock> SinumerikPolyBlocks(const BSplineCurve& curve,
                                                    const GcodeFormat& format);

// The path a control follows through `blocks` from `start_program` (the
// current position, program units), in mm: a cubic B-spline with a triple
// knot at each block end (one Bezier segment per block).
BSplineCurve SinumerikPolyPath(const Eigen::Vector3d& start_program,
                               const std::vector<SinumerikPolyBlock>& blocks,
                               const GcodeFormat& format);

// The piece as a control interprets its printed blocks: from its start
// point printed, through SinumerikPolyBlocks. mm.
BSplineCurve PrintedSinumerikPolyCurve(const BSplineCurve& curve, const GcodeFormat& format);

// Largest distance the printing moves the path on one axis, in units of the
// half last decimal: the end points and both coefficients each round by at
// most half a unit, and with f(p) = a0 (1-p) + xe p + a2 (p^2-p) + a3 (p^3-p)
// the rounding errors add up to at most 1 + max_p (2p - p^2 - p^3) = 1.6311.
constexpr double kSinumerikPolyRoundingFactor = 1.6312;

void AppendSinumerikPolyPiece(const SplinePiece& piece, const GcodeFormat& format,
                              std::vector<std::string>* lines);

// Every piece as POLY blocks, each piece closed by a "G1" line.
std::vector<std::string> WriteSinumerikPoly(const std::vector<SplinePiece>& pieces,
                                            const GcodeFormat& format);

}  // namespace tpfit

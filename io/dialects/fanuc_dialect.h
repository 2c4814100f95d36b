#pragma once
// Dialect "fanuc": Fanuc G06.2 NURBS interpolation, 3-D, all weights 1.
//
// Convention (Fanuc Series 15i/150i-MA operator's manual, "NURBS
// interpolation", and the Mitsubishi M700V programming manual, section
// 6.15, which documents the same format): a curve of rank (order) k = P with
// n control points has n + k knots. Each control point block carries one
// knot, the knots x_0 .. x_{n-1}; then k blocks with a knot only carry
// x_n .. x_{n+k-1}. The first k and the last k knots must be equal (the
// clamped form, which is ours: BSplineCurve keeps degree + 1 = k equal end
// knots), and the curve starts at its first control point, which must be
// the current position. P4 is cubic; R is the weight (omitted = 1.0); F the
// feed. G06.2 is modal in group 01; the knot-only blocks end the curve.
// So our clamped knot vector (size n + degree + 1) maps one to one, knot i
// with control point i. Knots are printed shifted and scaled to program
// length units (program_knots.h). The manuals limit K and R to a fixed
// number of digits (Mitsubishi: 4 decimals for R and K): choose
// knot_decimals accordingly for a given control.
//
// Example (one cubic span, i.e. a Bezier, from the current point X0 Y0 Z0):
//   G06.2 P4 K0. X0. Y0. Z0. R1. F1200.
//   K0. X1. Y2. Z0. R1.
//   K0. X3. Y2. Z0. R1.
//   K0. X4. Y0. Z0. R1.
//   K5.6569
//   K5.6569
//   K5.6569
//   K5.6569
// Degree 1..3 map to P2..P4; other degrees are a programmer error (CHECK).

#include <string>
#include <vector>

#include "io/dialects/gcode_format.h"
#include "io/dialects/spline_piece.h"

namespace tpfit {

void AppendFanucNurbsPiece(const SplinePiece& piece, const GcodeFormat& format,
                           std::vector<std::string>* lines);

// All pieces; a "G1" line after the last one when restore_g1_mode, so that
// following blocks that rely on modal G1 still mean G1.
std::vector<std::string> WriteFanucNurbs(const std::vector<SplinePiece>& pieces,
                                         const GcodeFormat& format, bool restore_g1_mode);

}  // namespace tpfit

#pragma once
// Dialect "linuxcnc": LinuxCNC G5.2/G5.3 NURBS blocks, one Bezier segment
// per knot span, for pieces that lie in the XY plane.
//
// LinuxCNC semantics (see shared/reference/rs274.md (project docs) "Splines", and
// checked by running its interpreter in the tests): "G5.2 X Y P L" starts a
// rational B-spline whose control point 0 is the current position; each
// "X Y P" line adds a control point of weight P; L is the order (degree+1);
// G5.3 ends the curve, which ends at its last control point. The knots are
// always clamped uniform integers, so a non-uniform spline cannot be passed
// as it is. But order-(p+1) clamped uniform knots with p+1 control points
// are 0..0 1..1, i.e. a Bezier curve. So each knot span of our spline is
// converted to its Bezier form (geometry/bezier_span.h, equivalent to knot
// insertion to full multiplicity) and written as its own block group, which
// reproduces the curve exactly up to the printed decimals. G5.3 leaves no
// motion mode active (bare axis words after it are an error in LinuxCNC),
// so a "G1" line follows the last piece when restore_g1_mode is set.
//
// Splines only work in G17 and may not move Z. A piece is accepted when all
// its control points have |z - z_start| <= planar_tolerance_mm (the curve
// lies in their convex hull, so it then stays within that band of its start
// height, which is the height the tool keeps). Other pieces are
// non-planar: an error, or G1 lines (dialect "g1") when fallback_to_g1.
// Degree 1 pieces are written as G1 lines through their control points
// (exact); degrees above 3 are not supported (an error, or the fallback).
//
// Example (one cubic span from the current point X0 Y0, feed 1200 mm/min):
//   G5.2 X1. Y2. P1 L4 F1200.
//   X3. Y2. P1
//   X4. Y0. P1
//   G5.3
//   G1

#include <string>
#include <vector>

#include "base/status.h"
#include "io/dialects/g1_dialect.h"
#include "io/dialects/gcode_format.h"
#include "io/dialects/spline_piece.h"

namespace tpfit {

struct LinuxCncDialectOptions {
  // Largest |z - z_start| in mm of a planar piece's control points.
  double planar_tolerance_mm = 1e-6;
  // Write non-planar (or unsupported) pieces as G1 lines instead of failing.
  bool fallback_to_g1 = true;

  bool IsValid(std::string* why) const;
};

// Whether `curve` is printed as G5.2 blocks (planar within
// `options.planar_tolerance_mm` and degree <= 3); other pieces fail or fall
// back to G1. The certificate is computed on what is printed, so it asks
// this too.
bool LinuxCncPrintsSpline(const BSplineCurve& curve, const LinuxCncDialectOptions& options);

// Appends one planar piece; returns InvalidInput (and appends nothing) when
// it is not planar or its degree is above 3.
[[nodiscard]] Status AppendLinuxCncPiece(const SplinePiece& piece, double planar_tolerance_mm,
                                         const GcodeFormat& format,
                                         std::vector<std::string>* lines);

// All pieces. Fails on the first piece AppendLinuxCncPiece rejects unless
// options.fallback_to_g1 (then that piece becomes G1 lines cut with
// `fallback`); `*num_fallbacks` (optional) counts those pieces. A "G1" line
// follows the last piece when restore_g1_mode.
[[nodiscard]] Status WriteLinuxCncSplines(const std::vector<SplinePiece>& pieces,
                                          const LinuxCncDialectOptions& options,
                                          const G1DialectOptions& fallback,
                                          bool restore_g1_mode, const GcodeFormat& format,
                                          std::vector<std::string>* lines,
                                          int* num_fallbacks = nullptr);

}  // namespace tpfit

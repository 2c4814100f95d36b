#pragma once
// The spline output dialects of `tpfit fit --dialect=NAME` and the one entry
// point that writes a list of fitted pieces in any of them.
//
//   g1        fine G1 re-discretisation within a chord tolerance (default;
//             every control understands it)                 g1_dialect.h
//   sinumerik Siemens 840D BSPLINE SD=3 ... PL=             sinumerik_dialect.h
//   sinumerik_poly  Siemens 840D POLY PO[X]=(..) ..., one block per knot
//             span                                        sinumerik_poly_dialect.h
//   fanuc     Fanuc G06.2 P4 K.. X.. Y.. Z.. R1. NURBS      fanuc_dialect.h
//   linuxcnc  LinuxCNC G5.2/G5.3, one Bezier per span, XY only, with G1
//             fallback for non-planar pieces                linuxcnc_dialect.h
//
// Output: text lines without line endings, in the program's units
// (format.units), in the order of the pieces.

#include <string>
#include <vector>

#include "base/status.h"
#include "io/dialects/g1_dialect.h"
#include "io/dialects/gcode_format.h"
#include "io/dialects/linuxcnc_dialect.h"
#include "io/dialects/spline_piece.h"

namespace tpfit {

enum class SplineDialect { kG1, kSinumerik, kSinumerikPoly, kFanuc, kLinuxCnc };

// "g1", "sinumerik", "sinumerik_poly", "fanuc", "linuxcnc" (exact, lower case).
[[nodiscard]] Status ParseSplineDialect(const std::string& name, SplineDialect* dialect);
const char* SplineDialectName(SplineDialect dialect);

struct SplineDialectOptions {
  SplineDialect dialect = SplineDialect::kG1;
  GcodeFormat format;
  // Used by "g1", and by "linuxcnc" for the pieces that fall back to G1.
  G1DialectOptions g1;
  // Used by "linuxcnc" only (planar tolerance, fallback).
  LinuxCncDialectOptions linuxcnc;
  // "fanuc" and "linuxcnc": a "G1" line after the last piece, so that
  // following blocks relying on modal G1 still mean G1. (The sinumerik
  // dialects always close each piece with G1; "g1" needs nothing.)
  bool restore_g1_mode = true;
  // "fanuc": each group of G06.2 pieces between G05.1 Q1 and G05.1 Q0 (AI
  // contour control on, then off): many Fanuc controls accept G06.2 only in
  // that mode, and the mode changes how the control slows down, never the
  // programmed geometry. A control without G05.1 alarms before moving, as
  // one needing it does on G06.2 alone, so on is the default that runs on
  // more controls. Not checked on a real control.
  bool fanuc_ai_contour = true;

  bool IsValid(std::string* why) const;
};

// Writes `pieces` (each with a valid cubic-or-lower curve; sinumerik needs
// and sinumerik_poly degree 2 or 3, fanuc 1..3) and appends the lines to `*lines`. Fails only
// for linuxcnc without fallback on a non-planar piece, and for invalid
// options or pieces (InvalidInput naming the piece).
[[nodiscard]] Status WriteSplineDialect(const std::vector<SplinePiece>& pieces,
                                        const SplineDialectOptions& options,
                                        std::vector<std::string>* lines);

}  // namespace tpfit

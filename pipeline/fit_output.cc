#include "pipeline/fit_output.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "io/dialects/g1_dialect.h"
#include "io/dialects/number_format.h"
#include "io/dialects/run_format.h"
#include "io/dialects/sinumerik_poly_dialect.h"
#include "pipeline/subsection_fit.h"

namespace tpfit {
namespace {

// A point as a reader of the printed text gets it back (mm).
Eigen::Vector3d Printed(const Eigen::Vector3d& p_mm, const GcodeFormat& format) {
  Eigen::Vector3d out;
  for (int a = 0; a < 3; ++a) {
    const double v = RoundToDecimals(FromMillimetres(p_mm[a], format.units),
                                     format.coordinate_decimals);
    out[a] = ToMillimetres(v, format.units);
  }
  return out;
}

// Largest distance printing moves a point: half a unit of the last decimal
// on each axis.
double PrintingErrorMm(const GcodeFormat& format) {
  return std::sqrt(3.0) * 0.5 * ToMillimetres(std::pow(10.0, -format.coordinate_decimals),
                                              format.units);
}

// The printed chord polyline of a piece in the g1 dialect.
BSplineCurve PrintedChords(const BSplineCurve& curve, const G1DialectOptions& g1,
                           const GcodeFormat& format) {
  std::vector<Eigen::Vector3d> points;
  for (double u : G1CutParameters(curve, g1)) {
    const Eigen::Vector3d p = Printed(curve.Evaluate(u), format);
    if (points.empty() || (p - points.back()).squaredNorm() > 0.0) points.push_back(p);
  }
  if (points.size() == 1) points.push_back(points.front());
  return PolylineCurve(points);
}

// The spline with its control points as printed.
BSplineCurve PrintedSpline(BSplineCurve curve, const GcodeFormat& format) {
  for (Eigen::Vector3d& p : curve.control_points) p = Printed(p, format);
  return curve;
}

}  // namespace

double SplinePrintingErrorMm(SplineDialect dialect, const GcodeFormat& format) {
  const double point = PrintingErrorMm(format);
  return dialect == SplineDialect::kSinumerikPoly ? kSinumerikPolyRoundingFactor * point : point;
}

Status MakeDialectOptions(const Program& program, const FitPipelineOptions& options,
                          SplineDialect dialect, int coordinate_decimals,
                          SplineDialectOptions* out) {
  *out = SplineDialectOptions();
  out->dialect = dialect;
  out->format.units = program.units;
  out->format.coordinate_decimals = coordinate_decimals;
  const double printing = PrintingErrorMm(out->format);
  const double chord = options.tolerance_mm * options.chord_share - printing;
  if (!(chord > 0.0)) {
    return Status::InvalidInput(
        "tolerance " + std::to_string(options.tolerance_mm) +
        " mm is too small for " + std::to_string(coordinate_decimals) +
        " printed decimals (printing alone moves points by up to " + std::to_string(printing) +
        " mm); use more --decimals or a larger --tolerance");
  }
  out->g1.chord_tolerance_mm = chord;
  std::string why;
  if (!out->IsValid(&why)) return Status::InvalidInput("output options: " + why);
  return Status::Ok();
}

Status BuildRunOutput(const Program& program, std::size_t run_index, const RunFitResult& fit,
                      const FitPipelineOptions& options, const SplineDialectOptions& dialect,
                      RunOutput* out) {
  *out = RunOutput();
  const G1Run& run = program.toolpath.runs[run_index];
  // Each run is printed in its own units, with at least the decimals of its
  // input, so that its end is printed exactly as read (run_format.h).
  SplineDialectOptions run_dialect_storage = dialect;
  run_dialect_storage.format = RunOutputFormat(program, run, dialect.format);
  if (run_dialect_storage.format.units != dialect.format.units ||
      run_dialect_storage.format.coordinate_decimals != dialect.format.coordinate_decimals) {
    const double chord =
        options.tolerance_mm * options.chord_share - PrintingErrorMm(run_dialect_storage.format);
    if (!(chord > 0.0)) {
      const SourceLocation where{program.source_name, program.blocks[run.first_block].line, 1};
      return Status::InvalidInputAt(
          where, "tolerance " + std::to_string(options.tolerance_mm) +
                     " mm is too small for the printed decimals of this run; use more --decimals");
    }
    run_dialect_storage.g1.chord_tolerance_mm = std::min(chord, dialect.g1.chord_tolerance_mm);
  }
  const SplineDialectOptions& dialect_for_run = run_dialect_storage;
  SplineDialectOptions g1_only = dialect_for_run;
  g1_only.dialect = SplineDialect::kG1;
  // Consecutive pieces of the same output kind are written together.
  std::size_t i = 0;
  while (i < fit.pieces.size()) {
    const bool polyline = fit.pieces[i].curve.degree == 1;
    std::vector<SplinePiece> group;
    for (; i < fit.pieces.size() && (fit.pieces[i].curve.degree == 1) == polyline; ++i) {
      group.push_back({fit.pieces[i].curve, fit.pieces[i].feed_mm_per_min});
      const BSplineCurve& c = fit.pieces[i].curve;
      // A linuxcnc piece it cannot print as G5.2 goes out as G1 chords.
      const bool printed_as_g1 = dialect_for_run.dialect == SplineDialect::kG1 ||
                                 (dialect_for_run.dialect == SplineDialect::kLinuxCnc &&
                                  !LinuxCncPrintsSpline(c, dialect_for_run.linuxcnc));
      if (polyline || printed_as_g1) {
        out->output_geometry.push_back(
            PrintedChords(c, dialect_for_run.g1, dialect_for_run.format));
      } else if (dialect_for_run.dialect == SplineDialect::kSinumerikPoly) {
        out->output_geometry.push_back(PrintedSinumerikPolyCurve(c, dialect_for_run.format));
      } else {
        out->output_geometry.push_back(PrintedSpline(c, dialect_for_run.format));
      }
    }
    const SplineDialectOptions& o = polyline ? g1_only : dialect_for_run;
    if (Status s = WriteSplineDialect(group, o, &out->lines); !s.ok()) return s;
  }
  out->check = CheckTolerance(out->output_geometry, run.points_mm, options.tolerance_mm);
  return Status::Ok();
}

std::size_t CountMotionLines(const std::vector<std::string>& lines) {
  std::size_t n = 0;
  for (const std::string& line : lines) {
    int depth = 0;  // inside ( ... )
    for (std::size_t i = 0; i + 1 < line.size(); ++i) {
      const char c = line[i];
      if (c == ';') break;
      if (c == '(') ++depth;
      if (c == ')' && depth > 0) --depth;
      if (depth > 0) continue;
      const char u = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      const char next = line[i + 1];
      const bool axis_word = (u == 'X' || u == 'Y' || u == 'Z') &&
                             (std::isdigit(static_cast<unsigned char>(next)) || next == '-' ||
                              next == '+' || next == '.');
      const bool polynomial = u == 'P' && std::toupper(static_cast<unsigned char>(next)) == 'O' &&
                              i + 2 < line.size() && line[i + 2] == '[';
      if (axis_word || polynomial) {
        ++n;
        break;
      }
    }
  }
  return n;
}

bool ShouldReplaceRun(const RunFitResult& fit, const G1Run& run, int min_run_moves) {
  if (run.num_moves() < static_cast<std::size_t>(std::max(0, min_run_moves))) return false;
  // Worth writing when some piece is a fit (a cubic, or a straight span in
  // one move); a run of G1 fallbacks only is the input again.
  for (const FittedPiece& p : fit.pieces) {
    if (p.curve.degree >= 2 || p.kind == FittedPiece::Kind::kLine) return true;
  }
  return false;
}

}  // namespace tpfit

#include "io/dialects/linuxcnc_dialect.h"

#include <cmath>

#include "geometry/bezier_span.h"

namespace tpfit {

bool LinuxCncDialectOptions::IsValid(std::string* why) const {
  if (!(planar_tolerance_mm >= 0.0) || !std::isfinite(planar_tolerance_mm)) {
    if (why) *why = "planar_tolerance_mm must be >= 0, got " + std::to_string(planar_tolerance_mm);
    return false;
  }
  return true;
}

bool LinuxCncPrintsSpline(const BSplineCurve& curve, const LinuxCncDialectOptions& options) {
  if (curve.degree > 3) return false;
  const double z0 = curve.control_points.front().z();
  for (const Eigen::Vector3d& p : curve.control_points) {
    if (std::abs(p.z() - z0) > options.planar_tolerance_mm) return false;
  }
  return true;
}

Status AppendLinuxCncPiece(const SplinePiece& piece, double planar_tolerance_mm,
                           const GcodeFormat& format, std::vector<std::string>* lines) {
  const BSplineCurve& curve = piece.curve;
  const double z0 = curve.control_points.front().z();
  for (int i = 0; i < curve.NumControlPoints(); ++i) {
    const double dz = std::abs(curve.control_points[i].z() - z0);
    if (dz > planar_tolerance_mm) {
      return Status::InvalidInput("linuxcnc dialect: piece is not in the XY plane: control point " +
                                  std::to_string(i) + " is " + std::to_string(dz) +
                                  " mm off the start height (tolerance " +
                                  std::to_string(planar_tolerance_mm) + " mm)");
    }
  }
  if (curve.degree > 3) {
    return Status::InvalidInput("linuxcnc dialect: degree " + std::to_string(curve.degree) +
                                " is not supported (1..3)");
  }
  std::string line;
  if (curve.degree == 1) {
    for (int i = 1; i < curve.NumControlPoints(); ++i) {
      line.assign("G1");
      format.AppendXyz(curve.control_points[i], &line);
      if (i == 1) format.AppendFeed(piece.feed_mm_per_min, &line);
      lines->push_back(line);
    }
    return Status::Ok();
  }
  std::vector<BezierSpan> spans = ToBezierSpans(curve);
  spans.back().points.back() = curve.control_points.back();  // the exact end point
  const std::string order = std::to_string(curve.degree + 1);
  for (std::size_t s = 0; s < spans.size(); ++s) {
    const std::vector<Eigen::Vector3d>& b = spans[s].points;
    for (std::size_t j = 1; j < b.size(); ++j) {
      line.assign(j == 1 ? "G5.2" : "");
      format.AppendXy(b[j], &line);
      line.append(" P1");
      if (j == 1) {
        line.append(" L");
        line.append(order);
        if (s == 0) format.AppendFeed(piece.feed_mm_per_min, &line);
      }
      lines->push_back(line);
    }
    lines->push_back("G5.3");
  }
  return Status::Ok();
}

Status WriteLinuxCncSplines(const std::vector<SplinePiece>& pieces,
                            const LinuxCncDialectOptions& options,
                            const G1DialectOptions& fallback, bool restore_g1_mode,
                            const GcodeFormat& format, std::vector<std::string>* lines,
                            int* num_fallbacks) {
  int fallbacks = 0;
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    const Status status =
        AppendLinuxCncPiece(pieces[k], options.planar_tolerance_mm, format, lines);
    if (status.ok()) continue;
    if (!options.fallback_to_g1) {
      return Status::InvalidInput("piece " + std::to_string(k) + ": " + status.message());
    }
    AppendG1Piece(pieces[k], fallback, format, lines);
    ++fallbacks;
  }
  if (restore_g1_mode && !pieces.empty()) lines->push_back("G1");
  if (num_fallbacks) *num_fallbacks = fallbacks;
  return Status::Ok();
}

}  // namespace tpfit

#include "io/dialects/spline_dialect.h"

#include <cmath>

#include "io/dialects/fanuc_dialect.h"
#include "io/dialects/sinumerik_dialect.h"
#include "io/dialects/sinumerik_poly_dialect.h"

namespace tpfit {
namespace {

struct DialectName {
  SplineDialect dialect;
  const char* name;
};
constexpr DialectName kDialectNames[] = {
    {SplineDialect::kG1, "g1"},
    {SplineDialect::kSinumerik, "sinumerik"},
    {SplineDialect::kSinumerikPoly, "sinumerik_poly"},
    {SplineDialect::kFanuc, "fanuc"},
    {SplineDialect::kLinuxCnc, "linuxcnc"},
};

Status CheckPiece(const SplinePiece& piece, std::size_t index, SplineDialect dialect) {
  std::string why;
  const std::string where = "piece " + std::to_string(index) + ": ";
  if (!piece.curve.IsValid(&why)) return Status::InvalidInput(where + why);
  if (!(piece.feed_mm_per_min > 0.0) || !std::isfinite(piece.feed_mm_per_min)) {
    return Status::InvalidInput(where + "feed must be positive, got " +
                                std::to_string(piece.feed_mm_per_min));
  }
  const int p = piece.curve.degree;
  if (dialect == SplineDialect::kSinumerik && p != 2 && p != 3) {
    return Status::InvalidInput(where + "sinumerik BSPLINE needs degree 2 or 3, got " +
                                std::to_string(p));
  }
  if (dialect == SplineDialect::kSinumerikPoly && p != 2 && p != 3) {
    return Status::InvalidInput(where + "sinumerik POLY pieces need degree 2 or 3, got " +
                                std::to_string(p));
  }
  if (dialect == SplineDialect::kFanuc && p > 3) {
    return Status::InvalidInput(where + "fanuc G06.2 needs degree 1..3, got " + std::to_string(p));
  }
  return Status::Ok();
}

}  // namespace

Status ParseSplineDialect(const std::string& name, SplineDialect* dialect) {
  for (const DialectName& d : kDialectNames) {
    if (name == d.name) {
      *dialect = d.dialect;
      return Status::Ok();
    }
  }
  return Status::InvalidInput("unknown dialect '" + name +
                              "' (expected g1, sinumerik, sinumerik_poly, fanuc or linuxcnc)");
}

const char* SplineDialectName(SplineDialect dialect) {
  for (const DialectName& d : kDialectNames) {
    if (d.dialect == dialect) return d.name;
  }
  return "?";
}

bool SplineDialectOptions::IsValid(std::string* why) const {
  return format.IsValid(why) && g1.IsValid(why) && linuxcnc.IsValid(why);
}

Status WriteSplineDialect(const std::vector<SplinePiece>& pieces,
                          const SplineDialectOptions& options, std::vector<std::string>* lines) {
  std::string why;
  if (!options.IsValid(&why)) return Status::InvalidInput("dialect options: " + why);
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    const Status status = CheckPiece(pieces[k], k, options.dialect);
    if (!status.ok()) return status;
  }
  std::vector<std::string> out;
  switch (options.dialect) {
    case SplineDialect::kG1:
      out = WriteG1Dialect(pieces, options.g1, options.format);
      break;
    case SplineDialect::kSinumerik:
      out = WriteSinumerikBSpline(pieces, options.format);
      break;
    case SplineDialect::kSinumerikPoly:
      out = WriteSinumerikPoly(pieces, options.format);
      break;
    case SplineDialect::kFanuc:
      out = WriteFanucNurbs(pieces, options.format, options.restore_g1_mode);
      if (options.fanuc_ai_contour && !pieces.empty()) {
        out.insert(out.begin(), "G05.1 Q1");
        out.push_back("G05.1 Q0");
      }
      break;
    case SplineDialect::kLinuxCnc: {
      const Status status = WriteLinuxCncSplines(pieces, options.linuxcnc, options.g1,
                                                 options.restore_g1_mode, options.format, &out);
      if (!status.ok()) return status;
      break;
    }
  }
  lines->insert(lines->end(), std::make_move_iterator(out.begin()),
                std::make_move_iterator(out.end()));
  return Status::Ok();
}

}  // namespace tpfit

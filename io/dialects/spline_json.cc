#include "io/dialects/spline_json.h"

#include <glog/logging.h>

namespace tpfit {

void WriteSplinePieceJson(const SplinePiece& piece, const SourceBlockRange& source,
                          JsonWriter* json) {
  json->BeginObject();
  json->Field("source_first_block", source.first_block);
  json->Field("source_last_block", source.last_block);
  json->Field("feed_mm_per_min", piece.feed_mm_per_min);
  json->Field("degree", piece.curve.degree);
  json->Key("knots").NumberArray(piece.curve.knots);
  json->Key("control_points").BeginArray();
  for (const Eigen::Vector3d& p : piece.curve.control_points) {
    json->NumberArray({p.x(), p.y(), p.z()});
  }
  json->EndArray();
  json->EndObject();
}

std::string SplinePiecesToJson(const std::vector<SplinePiece>& pieces,
                               const std::vector<SourceBlockRange>& sources,
                               LengthUnits program_units) {
  CHECK_EQ(pieces.size(), sources.size());
  JsonWriter json;
  json.BeginObject();
  json.Field("length_units", "mm");
  json.Field("program_units", program_units == LengthUnits::kInch ? "inch" : "mm");
  json.Key("pieces").BeginArray();
  for (std::size_t k = 0; k < pieces.size(); ++k) WriteSplinePieceJson(pieces[k], sources[k], &json);
  json.EndArray();
  json.EndObject();
  return json.str();
}

}  // namespace tpfit

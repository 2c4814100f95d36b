#pragma once
// How the spline dialects print numbers: the program's own length units
// (an inch program gets inches and inch/min) and the decimals per kind of
// word. Geometry always arrives in mm and is converted here.

#include <Eigen/Core>
#include <string>

#include "io/dialects/number_format.h"
#include "toolpath/toolpath.h"

namespace tpfit {

struct GcodeFormat {
  // Units the text is written in; lengths are converted from mm on output.
  LengthUnits units = LengthUnits::kMillimetre;
  // Digits after the point of coordinates (X Y Z) in program units.
  int coordinate_decimals = 4;
  // Digits after the point of the feed F in program units per minute.
  int feed_decimals = 1;
  // Digits after the point of knots (Fanuc K) and knot intervals
  // (Sinumerik PL). Knots are printed in program length units (see
  // program_knots.h), so this is a length resolution as well.
  int knot_decimals = 6;

  bool IsValid(std::string* why) const;

  // " X.. Y.. Z.." words of a point given in mm, appended to `line`.
  void AppendXyz(const Eigen::Vector3d& point_mm, std::string* line) const {
    AppendWord('X', FromMillimetres(point_mm.x(), units), coordinate_decimals, line);
    AppendWord('Y', FromMillimetres(point_mm.y(), units), coordinate_decimals, line);
    AppendWord('Z', FromMillimetres(point_mm.z(), units), coordinate_decimals, line);
  }
  void AppendXy(const Eigen::Vector3d& point_mm, std::string* line) const {
    AppendWord('X', FromMillimetres(point_mm.x(), units), coordinate_decimals, line);
    AppendWord('Y', FromMillimetres(point_mm.y(), units), coordinate_decimals, line);
  }
  void AppendFeed(double feed_mm_per_min, std::string* line) const {
    AppendWord('F', FromMillimetres(feed_mm_per_min, units), feed_decimals, line);
  }
};

}  // namespace tpfit

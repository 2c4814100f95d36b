#include "io/dialects/gcode_format.h"

namespace tpfit {
namespace {

bool DecimalsValid(int decimals, const char* name, std::string* why) {
  if (decimals >= 0 && decimals <= kMaxPrintedDecimals) return true;
  if (why) {
    *why = std::string(name) + " must be in 0.." + std::to_string(kMaxPrintedDecimals) +
           ", got " + std::to_string(decimals);
  }
  return false;
}

}  // namespace

bool GcodeFormat::IsValid(std::string* why) const {
  return DecimalsValid(coordinate_decimals, "coordinate_decimals", why) &&
         DecimalsValid(feed_decimals, "feed_decimals", why) &&
         DecimalsValid(knot_decimals, "knot_decimals", why);
}

}  // namespace tpfit

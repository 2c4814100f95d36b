#include "io/word_limits.h"

#include <cmath>
#include <cstdio>

namespace tpfit {
namespace {

bool IsLinearLetter(char c) {
  switch (c) {
    case 'X': case 'Y': case 'Z': case 'U': case 'V': case 'W':
    case 'I': case 'J': case 'K': case 'R':
      return true;
    default:
      return false;
  }
}

std::string Limit(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g", v);
  return buf;
}

}  // namespace

std::optional<std::string> CheckWordRange(char letter, double value, LengthUnits units,
                                          std::string_view text) {
  // Built only for a message: this runs on every word of the program.
  // A number may be megabytes long: the message shows its start.
  constexpr std::size_t kShownChars = 40;
  const auto word = [&] {
    return std::string(1, letter) + std::string(text.substr(0, kShownChars)) +
           (text.size() > kShownChars ? "..." : "");
  };
  if (IsLinearLetter(letter)) {
    if (std::abs(ToMillimetres(value, units)) > kMaxLinearWordMm) {
      return "'" + word() + "' is out of range: lengths are limited to |v| <= " +
             Limit(kMaxLinearWordMm) + " mm";
    }
  } else if (letter == 'A' || letter == 'B' || letter == 'C') {
    if (std::abs(value) > kMaxRotaryWordDeg) {
      return "'" + word() + "' is out of range: angles are limited to |v| <= " +
             Limit(kMaxRotaryWordDeg) + " degrees";
    }
  } else if (letter == 'F') {
    if (value < 0.0) return "negative feed '" + word() + "' (rs274 refuses it too)";
    if (value > kMaxFeedWord) {
      return "'" + word() + "' is out of range: feeds are limited to " + Limit(kMaxFeedWord) +
             " units per minute";
    }
  }
  return std::nullopt;
}

std::optional<std::string> CheckMCode(double value) {
  const long m = std::lround(value);
  if (static_cast<double>(m) != value) return std::nullopt;
  switch (m) {
    case 70: case 71: case 72: case 73:
      return "M" + std::to_string(m) +
             " (save/restore modal state) is not supported: tpfit would keep the current units "
             "and distance mode where the controller restores saved ones";
    case 98: case 99:
      return "M" + std::to_string(m) +
             " (subprogram call/return) is not supported: tpfit would not follow the call, so "
             "the position and modes after it would be wrong";
    default:
      return std::nullopt;
  }
}

}  // namespace tpfit

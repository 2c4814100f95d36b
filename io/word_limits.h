#pragma once
// What the reader refuses about single words, with the reason, so that a
// program it accepts can be interpreted, fitted and printed without
// overflow: a sane range for every value the tool computes with, and the M
// codes that change position or modal state in ways the machine state does
// not model.
//
// Ranges (program units; an inch value is also held to the mm limit after
// conversion, so the limit means the same length in either unit):
//   X Y Z U V W I J K R   |v| <= kMaxLinearWordMm mm (1 km)
//   A B C                 |v| <= kMaxRotaryWordDeg degrees
//   F                     0 <= v <= kMaxFeedWord (rs274 refuses a negative F)
// Refused M codes: M70-M73 (save/restore modal state), M98/M99
// (subprogram call and return).

#include <optional>
#include <string>
#include <string_view>

#include "toolpath/toolpath.h"

namespace tpfit {

constexpr double kMaxLinearWordMm = 1e6;
constexpr double kMaxRotaryWordDeg = 1e9;
constexpr double kMaxFeedWord = 1e7;

// Why word `letter` with `value` (as written, in `units`) is refused, or
// nullopt when it is in range. `text` is the number as printed, for the
// message.
std::optional<std::string> CheckWordRange(char letter, double value, LengthUnits units,
                                          std::string_view text);

// Why M code `value` is refused, or nullopt when it is one the reader may
// pass through.
std::optional<std::string> CheckMCode(double value);

}  // namespace tpfit

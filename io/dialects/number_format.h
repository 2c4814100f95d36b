#pragma once
// Fixed-precision number printing for G-code words, without per-number heap
// allocation: the digits are made with std::to_chars into a stack buffer and
// appended to the caller's line.
//
// Format: fixed point with `decimals` digits after the point, trailing zeros
// removed but the decimal point always kept ("10.", "-0.25"), and a negative
// zero printed as "0.". The point is kept on purpose: on Fanuc controls a
// number without a point can be read in least input increments (X10 = 10 um).

#include <string>

namespace tpfit {

// Largest number of decimals the formatter accepts (CHECKed).
constexpr int kMaxPrintedDecimals = 12;

// Appends `value` (finite, CHECKed) in the format above to `out`.
void AppendFixed(double value, int decimals, std::string* out);

// Appends " <letter><value>" (a leading space unless `out` is empty).
void AppendWord(char letter, double value, int decimals, std::string* out);

// The value `value` has once printed with `decimals` (what a reader of the
// text gets back, up to the last bit).
double RoundToDecimals(double value, int decimals);

}  // namespace tpfit

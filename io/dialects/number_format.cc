#include "io/dialects/number_format.h"

#include <glog/logging.h>

#include <charconv>
#include <cmath>
#include <cstdlib>

namespace tpfit {

void AppendFixed(double value, int decimals, std::string* out) {
  CHECK(std::isfinite(value)) << "cannot print " << value;
  CHECK_GE(decimals, 0);
  CHECK_LE(decimals, kMaxPrintedDecimals);
  char buffer[72];  // one spare byte for the point appended below
  const std::to_chars_result r =
      std::to_chars(buffer, buffer + 64, value, std::chars_format::fixed, decimals);
  CHECK(r.ec == std::errc()) << "number too long to print: " << value;
  char* end = r.ptr;
  if (decimals > 0) {
    while (end[-1] == '0') --end;  // stops at the '.', which is kept
  } else {
    *end++ = '.';
  }
  const char* begin = buffer;
  // "-0." (a negative value that rounds to zero) becomes "0.".
  if (buffer[0] == '-') {
    bool all_zero = true;
    for (const char* c = buffer + 1; c < end; ++c) {
      if (*c != '0' && *c != '.') all_zero = false;
    }
    if (all_zero) ++begin;
  }
  out->append(begin, static_cast<std::size_t>(end - begin));
}

void AppendWord(char letter, double value, int decimals, std::string* out) {
  if (!out->empty()) out->push_back(' ');
  out->push_back(letter);
  AppendFixed(value, decimals, out);
}

double RoundToDecimals(double value, int decimals) {
  std::string text;
  AppendFixed(value, decimals, &text);
  return std::strtod(text.c_str(), nullptr);
}

}  // namespace tpfit

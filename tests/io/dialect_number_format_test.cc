#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <random>
#include <string>

#include "io/dialects/number_format.h"

namespace tpfit {
namespace {

std::string Fixed(double v, int decimals) {
  std::string s;
  AppendFixed(v, decimals, &s);
  return s;
}

TEST(DialectNumberFormat, TrimsTrailingZerosButKeepsThePoint) {
  EXPECT_EQ(Fixed(10.0, 4), "10.");
  EXPECT_EQ(Fixed(-0.25, 4), "-0.25");
  EXPECT_EQ(Fixed(1.23456, 4), "1.2346");
  EXPECT_EQ(Fixed(2.7, 0), "3.");
}

TEST(DialectNumberFormat, NegativeZeroPrintsAsZero) {
  EXPECT_EQ(Fixed(-0.00001, 4), "0.");
  EXPECT_EQ(Fixed(-0.0, 3), "0.");
}

TEST(DialectNumberFormat, WordHasALeadingSpaceExceptFirst) {
  std::string line;
  AppendWord('X', 1.5, 3, &line);
  AppendWord('Y', -2.0, 3, &line);
  EXPECT_EQ(line, "X1.5 Y-2.");
}

TEST(DialectNumberFormat, PrintedValueIsWithinHalfAUnitOfTheLastDigit) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> value(-2000.0, 2000.0);
  for (int decimals = 0; decimals <= 8; ++decimals) {
    const double half_unit = 0.5 * std::pow(10.0, -decimals) * (1.0 + 1e-9);
    for (int i = 0; i < 2000; ++i) {
      const double v = value(rng);
      const std::string text = Fixed(v, decimals);
      EXPECT_NE(text.find('.'), std::string::npos) << text;
      EXPECT_LE(std::abs(std::strtod(text.c_str(), nullptr) - v), half_unit) << text;
      EXPECT_EQ(RoundToDecimals(v, decimals), std::strtod(text.c_str(), nullptr));
    }
  }
}

}  // namespace
}  // namespace tpfit

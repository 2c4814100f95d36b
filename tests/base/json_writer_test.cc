#include "base/json_writer.h"

#include <gtest/gtest.h>

#include <limits>

namespace tpfit {
namespace {

TEST(JsonWriter, NestsObjectsAndArraysWithCommas) {
  JsonWriter w;
  w.BeginObject().Field("a", 1).Key("b").BeginArray().Value(1.5).Value("x").EndArray();
  w.Key("c").BeginObject().Field("d", true).EndObject().EndObject();
  EXPECT_EQ(w.str(), R"({"a":1,"b":[1.5,"x"],"c":{"d":true}})");
}

TEST(JsonWriter, EscapesStringsAndWritesNonFiniteAsNull) {
  JsonWriter w;
  w.BeginArray().Value("q\"\\\n").Value(std::numeric_limits<double>::quiet_NaN()).EndArray();
  EXPECT_EQ(w.str(), "[\"q\\\"\\\\\\n\",null]");
}

TEST(JsonWriter, DoublesRoundTripExactly) {
  const double v = 0.1 + 0.2;
  JsonWriter w;
  w.BeginArray().Value(v).EndArray();
  const std::string s = w.str();
  EXPECT_EQ(std::stod(s.substr(1, s.size() - 2)), v);
}

}  // namespace
}  // namespace tpfit

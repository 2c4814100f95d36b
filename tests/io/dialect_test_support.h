#pragma once
// Shared helpers of the dialect tests (tests/io/dialect_*_test.cc): test
// curves, a tiny G-code word reader, distances by dense sampling, and
// running an external program.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "geometry/bspline_curve.h"

namespace tpfit {
namespace dialect_test {

// A planar (z = -1.5) cubic with 8 control points and non-uniform knots on
// a parameter range that is not [0, 1].
inline BSplineCurve PlanarCubic() {
  BSplineCurve c;
  c.degree = 3;
  c.knots = {2.0, 2.0, 2.0, 2.0, 2.3, 3.05, 3.2, 4.1, 5.0, 5.0, 5.0, 5.0};
  c.control_points = {{0, 0, -1.5},  {4, 9, -1.5},   {12, 11, -1.5}, {18, 2, -1.5},
                      {25, -6, -1.5}, {31, 3, -1.5}, {36, 12, -1.5}, {44, 10, -1.5}};
  return c;
}

// A 3-D cubic (a rough helix) with a double interior knot (C1 there).
inline BSplineCurve SpatialCubic() {
  BSplineCurve c;
  c.degree = 3;
  c.knots = {0, 0, 0, 0, 0.12, 0.3, 0.3, 0.55, 0.61, 0.8, 1, 1, 1, 1};
  for (int i = 0; i < 10; ++i) {
    const double a = 0.9 * i;
    c.control_points.emplace_back(20.0 * std::cos(a), 20.0 * std::sin(a), 1.0 - 0.8 * i);
  }
  return c;
}

// A quadratic on [0, 1] (for degree-2 paths of the dialects).
inline BSplineCurve PlanarQuadratic() {
  BSplineCurve c;
  c.degree = 2;
  c.knots = {0, 0, 0, 0.2, 0.7, 1, 1, 1};
  c.control_points = {{0, 0, 3}, {5, 8, 3}, {10, 0, 3}, {15, -7, 3}, {22, 1, 3}};
  return c;
}

// The words of one G-code line: "X1.5" -> {"X", 1.5}, "PL=0.2" -> {"PL",
// 0.2}, "G5.2" -> {"G", 5.2}; tokens that are not a number ("BSPLINE") go to
// `flags`.
struct Words {
  std::map<std::string, double> values;
  std::vector<std::string> flags;
  bool Has(const std::string& key) const { return values.count(key) > 0; }
  double Get(const std::string& key) const {
    const auto it = values.find(key);
    EXPECT_TRUE(it != values.end()) << "missing word " << key;
    return it == values.end() ? std::numeric_limits<double>::quiet_NaN() : it->second;
  }
};

inline Words ParseWords(const std::string& line) {
  Words w;
  std::istringstream in(line);
  std::string token;
  while (in >> token) {
    const std::size_t eq = token.find('=');
    std::string key, number;
    if (eq != std::string::npos) {
      key = token.substr(0, eq);
      number = token.substr(eq + 1);
    } else if (std::isalpha(static_cast<unsigned char>(token[0]))) {
      key = token.substr(0, 1);
      number = token.substr(1);
    }
    char* end = nullptr;
    const double v = number.empty() ? 0.0 : std::strtod(number.c_str(), &end);
    if (number.empty() || *end != '\0') {
      w.flags.push_back(token);
    } else {
      EXPECT_EQ(w.values.count(key), 0u) << "word " << key << " twice in: " << line;
      w.values[key] = v;
    }
  }
  return w;
}

// Distance from p to the segment [a, b].
inline double PointSegmentDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                   const Eigen::Vector3d& b) {
  const Eigen::Vector3d d = b - a;
  const double len2 = d.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * d)).norm();
}

// Distance from p to the polyline (brute force over all segments).
inline double PointPolylineDistance(const Eigen::Vector3d& p,
                                    const std::vector<Eigen::Vector3d>& polyline) {
  if (polyline.size() == 1) return (p - polyline[0]).norm();
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < polyline.size(); ++i) {
    best = std::min(best, PointSegmentDistance(p, polyline[i], polyline[i + 1]));
  }
  return best;
}

// `count` + 1 points of the curve, uniform in parameter.
inline std::vector<Eigen::Vector3d> DenseSamples(const BSplineCurve& curve, int count) {
  std::vector<Eigen::Vector3d> out(count + 1);
  const double u0 = curve.StartParameter(), u1 = curve.EndParameter();
  for (int i = 0; i <= count; ++i) out[i] = curve.Evaluate(u0 + (u1 - u0) * i / count);
  return out;
}

// Runs a shell command; returns its exit status (-1 if it could not run)
// and its standard output in `*output`.
inline int RunCommand(const std::string& command, std::string* output) {
  output->clear();
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return -1;
  std::array<char, 4096> buffer;
  std::size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) output->append(buffer.data(), n);
  const int status = pclose(pipe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

inline void WriteTextFile(const std::string& path, const std::vector<std::string>& lines) {
  FILE* f = std::fopen(path.c_str(), "w");
  ASSERT_NE(f, nullptr) << path;
  for (const std::string& l : lines) std::fprintf(f, "%s\n", l.c_str());
  std::fclose(f);
}

}  // namespace dialect_test
}  // namespace tpfit

// Direction (b) of the tolerance band through an independent interpreter:
// LinuxCNC's rs274 reads both the input and the fitted g1-dialect program,
// and every point of the output's feed moves (densely sampled) must lie
// within the tolerance of the input's feed moves. Nothing of tpfit's own
// geometry is used for the measurement.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "tests/io/rs274_canon_support.h"
#include "tests/apps/command_test_support.h"

namespace tpfit {
namespace {

using tpfit::test::ReadAll;

namespace fs = std::filesystem;

constexpr double kToleranceMm = 0.01;
constexpr int kSamplesPerMove = 8;
// rs274 prints 4 decimals (mm programs): half a unit on three axes.
constexpr double kCanonRoundingMm = 0.866e-4;

struct Segment {
  Eigen::Vector3d a, b;
};

// The feed moves of a program as rs274 reads it.
std::vector<Segment> FeedSegments(const fs::path& program, const fs::path& dir) {
  const fs::path numbered = dir / (program.stem().string() + ".numbered.ngc");
  std::ofstream(numbered) << testing::NumberLinesForRs274(ReadAll(program));
  const fs::path canon = dir / (program.stem().string() + ".canon");
  const std::string cmd = "rs274 -g " + numbered.string() + " > " + canon.string() + " 2>&1";
  const int rc = std::system(cmd.c_str());
  EXPECT_TRUE(WIFEXITED(rc) && WEXITSTATUS(rc) == 0) << ReadAll(canon);
  std::vector<Segment> segments;
  Eigen::Vector3d at = Eigen::Vector3d::Zero();
  for (const testing::CanonMove& m : testing::ParseCanon(ReadAll(canon))) {
    if (m.kind == testing::CanonMove::Kind::kFeed) segments.push_back({at, m.end});
    at = m.end;
  }
  return segments;
}

double DistanceToSegments(const Eigen::Vector3d& p, const std::vector<Segment>& segments) {
  double best = std::numeric_limits<double>::infinity();
  for (const Segment& s : segments) {
    const Eigen::Vector3d ab = s.b - s.a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0 ? std::clamp((p - s.a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (s.a + t * ab - p).norm());
  }
  return best;
}

TEST(BandThroughRs274, EveryOutputFeedPointIsWithinTheToleranceOfTheInputFeedPath) {
  ASSERT_EQ(std::system("command -v rs274 > /dev/null 2>&1"), 0)
      << "rs274 not found: install Debian's linuxcnc-uspace (scripts/install-deps.sh does)";
  const fs::path dir = fs::temp_directory_path() / ("tpfit_band_rs274_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const char* method : {"span", "paper"}) {
  for (const char* name : {"cameo_long_move_slice.nc", "carbidecreate_vcarve_slice.nc"}) {
    const fs::path input = fs::path(TPFIT_TEST_DATA_DIR) / "band" / name;
    const fs::path output = dir / (std::string("fitted_") + name);
    const std::string cmd = std::string(TPFIT_BINARY) + " fit " + input.string() +
                            " --tolerance 0.01 --set pipeline.method=" + method + " -o " +
                            output.string() + " > " + (dir / "log").string() + " 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << ReadAll(dir / "log");
    const std::vector<Segment> in = FeedSegments(input, dir);
    const std::vector<Segment> out = FeedSegments(output, dir);
    ASSERT_GT(in.size(), 50u);
    // The paper method replaces these runs at 0.01 mm (the span method may
    // keep them, below the files' CAM tolerance): otherwise this checks nothing.
    if (std::string(method) == "paper") {
      ASSERT_NE(out.size(), in.size()) << name << ": no run was replaced";
    }
    double worst = 0.0;
    for (const Segment& s : out) {
      for (int k = 0; k <= kSamplesPerMove; ++k) {
        const double t = static_cast<double>(k) / kSamplesPerMove;
        worst = std::max(worst, DistanceToSegments((1 - t) * s.a + t * s.b, in));
      }
    }
    EXPECT_LE(worst, kToleranceMm + 2 * kCanonRoundingMm) << name << " " << method;
  }
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tpfit

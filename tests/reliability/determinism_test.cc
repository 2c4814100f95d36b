// The same input and options give byte-identical output: run twice, and
// with one or two worker threads.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/reliability/fit_output_support.h"

namespace tpfit {
namespace {

namespace fs = std::filesystem;

constexpr double kToleranceMm = 0.01;

// The header carries no time stamp and no wall time, so whole files compare.
TEST(Determinism, OutputIsByteIdenticalAcrossRunsAndThreadCounts) {
  const fs::path dir = testing::FreshTempDir("determinism");
  for (const char* file : {"ledfloor_fusion360_wall_contour_pocket.nc",
                           "linuxcnc_blur_torus_finish_inch.ngc"}) {
    SCOPED_TRACE(file);
    const fs::path input = fs::path(TPFIT_DATA_DIR) / "gcode" / file;
    std::string first;
    int run = 0;
    for (const char* threads : {"1", "2", "1", "2"}) {
      const fs::path out = dir / ("out" + std::to_string(run++) + ".nc");
      const testing::ChildResult r =
          testing::FitWithBinary(input, kToleranceMm, out, {"--threads", threads});
      ASSERT_EQ(r.exit_code, 0) << r.output;
      const std::string text = testing::ReadWholeFile(out);
      ASSERT_FALSE(text.empty());
      if (first.empty()) {
        first = text;
      } else {
        EXPECT_TRUE(text == first) << "output differs with --threads " << threads;
      }
    }
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tpfit

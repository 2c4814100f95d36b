// The tpfit command's log filter: Ceres's routine Levenberg-Marquardt step
// failures are counted and left out of stderr unless --solver_warnings, and
// every other warning is still printed.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

#include "tests/apps/command_test_support.h"

namespace {

using tpfit::test::ReadAll;

int RunTpfit(const std::string& args, const std::filesystem::path& log_path, std::string* log) {
  const int code = tpfit::test::RunTpfitCommand(args, log_path);
  *log = ReadAll(log_path);
  return code;
}

TEST(SolverWarnings, StepFailuresAreCountedNotPrintedUnlessAsked) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("tpfit_solver_warnings_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  // The first 3,000 lines of the insole finishing pass (real CAM data): at
  // 2 eps, sinumerik, with point-distance refits and no fairing (the span
  // fit's first default), some of its knot vectors make Ceres retry a step.
  const std::filesystem::path input = dir / "insole_head.gcode";
  {
    std::ifstream in(std::string(TPFIT_DATA_DIR) + "/gcode/gsender_insole_surface_finish.gcode");
    std::ofstream out(input);
    std::string line;
    for (int i = 0; i < 3000 && std::getline(in, line); ++i) out << line << "\n";
  }
  const std::string fit = "fit " + input.string() +
                          " --tolerance 0.0672512 --dialect sinumerik --figures=false -o " +
                          (dir / "out.mpf").string() +
                          " --set span.c2_fit.fit.foot_point_mode=alternating,"
                          "span.c2_fit.fit.bend_weight=0,span.c2_fit.weight_scaling=similarity";
  std::string log;
  // A deprecated key spelling (same value as the default) logs a warning of
  // tpfit's own, which must still show.
  ASSERT_EQ(RunTpfit(fit + " --set corners.wide_angle_fraction=1", dir / "quiet.log", &log), 0) << log;
  EXPECT_EQ(log.find("Linear solver failure"), std::string::npos) << log;
  EXPECT_NE(log.find("Ceres step failures (retried with more damping) not shown"),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("is deprecated"), std::string::npos) << log;
  ASSERT_EQ(RunTpfit(fit + " --solver_warnings", dir / "loud.log", &log), 0) << log;
  EXPECT_NE(log.find("Linear solver failure"), std::string::npos) << log;
  EXPECT_EQ(log.find("not shown"), std::string::npos) << log;
  std::filesystem::remove_all(dir);
}

}  // namespace

// End-to-end tests of `tpfit inspect`: a corpus file, and a bad file that
// must give the Status message and exit code and leave no file behind.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/wait.h>

#include "tests/apps/command_test_support.h"

namespace {

using tpfit::test::ReadAll;

// Runs `tpfit inspect ARGS`, returning the exit code; stdout+stderr in *log.
int RunInspect(const std::string& args, const std::filesystem::path& log_path, std::string* log) {
  const std::string command =
      std::string(TPFIT_BINARY) + " inspect " + args + " > " + log_path.string() + " 2>&1";
  const int raw = std::system(command.c_str());
  *log = ReadAll(log_path);
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

TEST(InspectCommand, ReportsCorpusFileAndWritesNormalisedCopy) {
  const std::filesystem::path dir = tpfit::test::EmptiedTempPath("tpfit_inspect_test");
  const std::string input =
      std::string(TPFIT_DATA_DIR) + "/gcode/linuxcnc_blur_torus_finish_inch.ngc";
  std::string log;
  ASSERT_EQ(RunInspect(input + " --out " + dir.string(), dir.string() + ".log", &log), 0) << log;
  EXPECT_NE(log.find("blocks:              1905"), std::string::npos) << log;
  EXPECT_NE(log.find("units:               inch"), std::string::npos) << log;
  EXPECT_NE(log.find("G1 runs:             359"), std::string::npos) << log;
  // The unmodified program written back is the input, byte for byte.
  EXPECT_TRUE(ReadAll(dir / "normalised.nc") == ReadAll(input));
  const std::string json = ReadAll(dir / "inspect.json");
  EXPECT_NE(json.find("\"blocks\":1905"), std::string::npos) << json;
  EXPECT_NE(json.find("\"units\":\"inch\""), std::string::npos);
  EXPECT_NE(json.find("\"g1_runs\":359"), std::string::npos);
  EXPECT_NE(json.find("\"extents_mm\":{\"min\":["), std::string::npos);
  std::filesystem::remove_all(dir);
  std::filesystem::remove(dir.string() + ".log");
}

TEST(InspectCommand, BadFileGivesStatusMessageAndWritesNothing) {
  const std::filesystem::path dir = tpfit::test::EmptiedTempPath("tpfit_inspect_bad");
  const std::string input = std::string(TPFIT_TEST_DATA_DIR) + "/io/bad_number.ngc";
  std::string log;
  EXPECT_EQ(RunInspect(input + " --out " + dir.string(), dir.string() + ".log", &log), 2);
  EXPECT_NE(log.find(input + ":4:7: malformed number '2.5.1' after 'Y'"), std::string::npos)
      << log;
  EXPECT_FALSE(std::filesystem::exists(dir));  // not even the folder
  std::filesystem::remove(dir.string() + ".log");
}

TEST(InspectCommand, MissingFileIsAnIoError) {
  const std::filesystem::path dir = tpfit::test::EmptiedTempPath("tpfit_inspect_missing");
  std::string log;
  EXPECT_EQ(RunInspect("/nonexistent/x.ngc --out " + dir.string(), dir.string() + ".log", &log),
            3);
  EXPECT_NE(log.find("/nonexistent/x.ngc: cannot open"), std::string::npos) << log;
  EXPECT_FALSE(std::filesystem::exists(dir));
  std::filesystem::remove(dir.string() + ".log");
}

}  // namespace

// Oracle: the end point of every G0/G1/G2/G3 move (and every arc centre) our
// reader produces matches LinuxCNC's `rs274 -g` to within its 4-decimal
// printing, on the rs274 reference samples (stored canon output) and on
// every corpus file (rs274 run live; the test FAILS when rs274 is missing).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>

#include "base/atomic_file.h"
#include "io/gcode_reader.h"
#include "tests/io/rs274_canon_support.h"

namespace tpfit {
namespace {

using testing::CompareWithCanon;
using testing::NumberLinesForRs274;
using testing::ParseCanon;

// A line changed in the copy fed to rs274 (never in our input), with why.
// Line 0 appends the replacement as a new last line.
struct OracleEdit {
  const char* file;
  int line;
  const char* replacement;
  const char* reason;
};

constexpr OracleEdit kOracleEdits[] = {
    {"gsender_insole_surface_finish.gcode", 2, "",
     "grbl homing line `$H` is not RS274: rs274 stops with 'Unknown word where unary "
     "operation could be'; an empty line keeps the numbering"},
    {"gsender_insole_surface_finish.gcode", 0, "M2",
     "the program has no M2/M30 or closing %: rs274 stops with 'File ended with no percent "
     "sign or program end'; M2 appended"},
    {"gsender_sheeptile_fusion360_pocket_parallel.nc", 13, "M8 F1000",
     "the program's first G1 (line 14) comes before any F: rs274 stops with 'Cannot do g1 "
     "with zero feed rate'; a feed (on line 13, `M8`, after the G94 that resets it) moves "
     "nothing"},
};

// Corpus files rs274 rejects even after the edits above (none at present).
const std::map<std::string, std::string> kRejectedByRs274 = {};

bool Rs274OnPath() { return std::system("command -v rs274 > /dev/null 2>&1") == 0; }

void CompareSample(const std::string& name, std::size_t expected_moves) {
  Program program;
  const std::string dir = TPFIT_TEST_DATA_DIR "/io/";
  const Status status = ReadProgramFile(dir + name + ".ngc", &program);
  ASSERT_TRUE(status.ok()) << status.message();
  std::string canon_text;
  ASSERT_TRUE(ReadFile(dir + name + ".canon.txt", &canon_text).ok());
  std::vector<std::string> errors;
  const std::size_t compared =
      CompareWithCanon(program, ParseCanon(canon_text), /*match_by_line=*/false, &errors);
  EXPECT_EQ(compared, expected_moves);
  for (const std::string& e : errors) ADD_FAILURE() << e;
}

TEST(Rs274Oracle, BasicMillimetreSampleMatchesStoredCanon) { CompareSample("basic_mm", 12); }
TEST(Rs274Oracle, IncrementalInchSampleMatchesStoredCanon) {
  CompareSample("incremental_inch", 9);
}
TEST(Rs274Oracle, PlanesSampleMatchesStoredCanon) { CompareSample("planes", 7); }

TEST(Rs274Oracle, ParseCanonFollowsUnitsPlanesAndLongNWords) {
  const auto moves = ParseCanon(
      "   12 N..... USE_LENGTH_UNITS(CANON_UNITS_INCHES)\n"
      "   13 N..... SELECT_PLANE(CANON_PLANE_XZ)\n"
      "   14 N120   ARC_FEED(1.0000, 2.0000, 3.0000, 4.0000, -2, 5.0000, 0, 0, 0)\n"
      "   15 N1234567STRAIGHT_FEED(7.0000, 8.0000, 9.0000, 0, 0, 0)\n");
  ASSERT_EQ(moves.size(), 2u);
  EXPECT_EQ(moves[0].n, 120);
  EXPECT_EQ(moves[0].units, LengthUnits::kInch);
  EXPECT_EQ(moves[0].end, Eigen::Vector3d(2, 5, 1));  // G18: first Z, second X, axis Y
  EXPECT_EQ(moves[0].center, Eigen::Vector3d(4, 0, 3));
  EXPECT_EQ(moves[0].rotation, -2);
  EXPECT_EQ(moves[1].n, 1234567);
  EXPECT_EQ(moves[1].end, Eigen::Vector3d(7, 8, 9));
}

TEST(Rs274Oracle, EveryCorpusFileMatchesRs274) {
  ASSERT_TRUE(Rs274OnPath())
      << "rs274 (LinuxCNC's interpreter) is not on PATH: install the Debian package "
         "linuxcnc-uspace (apt-get install -y --no-install-recommends linuxcnc-uspace); "
         "this oracle test must not be skipped";
  const std::string temp = ::testing::TempDir() + "/tpfit_rs274_oracle";
  ASSERT_TRUE(MakeDirectories(temp).ok());
  std::size_t files = 0;
  std::size_t total_compared = 0;
  for (const auto& entry : std::filesystem::directory_iterator(TPFIT_DATA_DIR "/gcode")) {
    if (entry.path().extension() == ".md") continue;
    const std::string name = entry.path().filename().string();
    ++files;
    if (kRejectedByRs274.count(name)) continue;
    Program program;
    const Status status = ReadProgramFile(entry.path().string(), &program);
    ASSERT_TRUE(status.ok()) << status.message();
    std::string text;
    ASSERT_TRUE(ReadFile(entry.path().string(), &text).ok());
    // The copy for rs274: the edits above, then every line numbered N<line>
    // so that its output can be matched to our blocks line by line.
    std::vector<std::string> lines;
    std::stringstream in(text);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    for (const OracleEdit& edit : kOracleEdits) {
      if (name != edit.file) continue;
      if (edit.line == 0) {
        lines.push_back(edit.replacement);
      } else {
        lines.at(edit.line - 1) = edit.replacement;
      }
    }
    std::string edited;
    for (const std::string& line : lines) edited += line + "\n";
    const std::string input = temp + "/" + name;
    const std::string output = input + ".canon";
    ASSERT_TRUE(WriteFileAtomically(input, NumberLinesForRs274(edited)).ok());
    const std::string command =
        "rs274 -g '" + input + "' '" + output + "' 2> '" + input + ".stderr'";
    const int rc = std::system(command.c_str());
    std::string stderr_text;
    (void)ReadFile(input + ".stderr", &stderr_text);
    ASSERT_EQ(rc, 0) << name << ": rs274 rejected it:\n" << stderr_text;
    std::string canon_text;
    ASSERT_TRUE(ReadFile(output, &canon_text).ok());
    std::vector<std::string> errors;
    const std::size_t compared =
        CompareWithCanon(program, ParseCanon(canon_text), /*match_by_line=*/true, &errors);
    for (const std::string& e : errors) ADD_FAILURE() << e;
    EXPECT_GT(compared, 0u) << name;
    total_compared += compared;
  }
  EXPECT_EQ(files, 14u);
  RecordProperty("moves_compared", static_cast<int>(total_compared));
  std::cout << "compared " << total_compared << " moves in " << files << " files with rs274\n";
}

}  // namespace
}  // namespace tpfit

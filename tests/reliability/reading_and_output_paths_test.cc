// Issue 16 through the tpfit binary: programs whose motion the reader would
// get wrong are refused with file:line:column, run ends survive for later
// G91 moves, the linuxcnc certificate measures what is printed, and -o
// cannot destroy the input, a link, a FIFO or a read-only file.

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <string>

#include "io/gcode_reader.h"
#include "tests/reliability/fit_output_support.h"
#include "tests/reliability/run_tpfit_support.h"

namespace tpfit {
namespace {

namespace fs = std::filesystem;
using testing::ChildResult;
using testing::RunTpfit;
using testing::kExitInvalidInput;
using testing::kExitIoError;
using testing::kExitUsage;
using testing::kTimeoutSeconds;


// An arc of `n` G1 moves of radius 20 mm printed with `decimals`, from a
// rapid to its start; `tail` follows the run.
std::string ArcProgram(int n, int decimals, const std::string& tail) {
  std::string text = "G21 G90 G17 G94\nG0 X20 Y0 Z5\nG1 Z-1 F500\n";
  char line[128];
  for (int i = 1; i <= n; ++i) {
    const double t = 0.05 * i;
    std::snprintf(line, sizeof(line), "X%.*f Y%.*f\n", decimals, 20.0 * std::cos(t) + 0.0000031,
                  decimals, 20.0 * std::sin(t) + 0.0000017);
    text += line;
  }
  return text + tail;
}

std::vector<std::string> Fit(const fs::path& in, const fs::path& out) {
  return {"fit", in.string(), "--tolerance", "0.01", "-o", out.string()};
}

TEST(ReadingAndOutputPaths, UnmodelledModalAndPositionWordsAreRefusedWithTheirPlace) {
  const fs::path dir = testing::FreshTempDir("i16_refused");
  const struct {
    const char* name;
    std::string text;
    const char* message;
  } cases[] = {
      {"m72.nc",
       "G20 G90 G17 G94 F20\nM70\nG21\nG0 X20 Y0 Z5\nG1 Z-1 F500\nM72\nX19.9726 Y1.0467\n"
       "X19.8904 Y2.0906\nX19.7538 Y3.1287\nX19.5630 Y4.1582\nM2\n",
       "m72.nc:2:1: M70 (save/restore modal state) is not supported"},
      {"m98.nc", ArcProgram(20, 4, "M98 P2000\nG1 X3 Y4\nM30\nO2000\nG0 X9\nM99\n"),
       "m98.nc:24:1: M98 (subprogram call/return) is not supported"},
      {"neg_feed.nc", "G21\nG0 X0 Y0 Z0\nG1 X1 F-100\nX2\nM2\n", "neg_feed.nc:3:7: negative feed"},
      {"huge.nc",
       "G0 X0 Y0 Z1\nG1 Z0 F800\nX8" + std::string(60, '0') + " Y1\nX6.5851 Y7.4315\n"
       "X4.8455 Y9.0240\nM2\n",
       "huge.nc:3:1: 'X8000"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    testing::WriteWholeFile(dir / c.name, c.text);
    const ChildResult fit = RunTpfit(Fit(dir / c.name, dir / "out.nc"), kTimeoutSeconds);
    EXPECT_EQ(fit.exit_code, kExitInvalidInput) << fit.output;
    EXPECT_NE(fit.output.find(c.message), std::string::npos) << fit.output;
    EXPECT_FALSE(fs::exists(dir / "out.nc"));
    // eval used to abort (SIGABRT) on the huge coordinate.
    const ChildResult eval = RunTpfit({"eval", (dir / c.name).string(), "--out",
                                       (dir / "eval").string(), "--figures=false"},
                                      kTimeoutSeconds);
    EXPECT_FALSE(eval.signalled) << eval.output;
    EXPECT_EQ(eval.exit_code, kExitInvalidInput) << eval.output;
  }
  fs::remove_all(dir);
}

// A run read at 6 decimals, then a G91 move: printing the run end at 4
// decimals moved everything after it by up to 5e-5 mm.
TEST(ReadingAndOutputPaths, IncrementalMoveAfterARunLandsWhereTheInputDoes) {
  const fs::path dir = testing::FreshTempDir("i16_g91");
  const fs::path in = dir / "in.nc";
  testing::WriteWholeFile(in, ArcProgram(40, 6, "G91 G1 X1\nG90\nM2\n"));
  const ChildResult r = RunTpfit(Fit(in, dir / "out.nc"), kTimeoutSeconds);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  Program input, output;
  ASSERT_TRUE(ReadProgramFile(in.string(), &input).ok());
  ASSERT_TRUE(ReadProgramFile((dir / "out.nc").string(), &output).ok());
  ASSERT_NE(output.moves.size(), input.moves.size()) << "the run was not refitted";
  const Eigen::Vector3d want = input.moves.back().end_mm;
  const Eigen::Vector3d got = output.moves.back().end_mm;
  EXPECT_LE((want - got).norm(), 1e-9) << want.transpose() << " vs " << got.transpose();
  fs::remove_all(dir);
}

// Pieces that leave the XY plane fall back to G1 in the linuxcnc dialect;
// the certificate must measure those printed chords, not the spline.
TEST(ReadingAndOutputPaths, LinuxCncCertificateIsNoSmallerThanThePrintedPathsDeviation) {
  const fs::path dir = testing::FreshTempDir("i16_linuxcnc");
  const fs::path in = dir / "helix.nc";
  std::string text = "G21 G90 G17 G94\nG0 X10 Y0 Z0\nG1 Z0 F800\n";
  char line[128];
  for (int i = 1; i <= 400; ++i) {
    const double t = 0.04 * i;
    std::snprintf(line, sizeof(line), "X%.4f Y%.4f Z%.4f\n", 10.0 * std::cos(t),
                  10.0 * std::sin(t), -0.02 * i);
    text += line;
  }
  testing::WriteWholeFile(in, text + "M2\n");
  // The printed chords outnumber the input's moves, so by default the run
  // would pass through unchanged; here the chords are what is under test.
  const ChildResult r = RunTpfit({"fit", in.string(), "--tolerance", "0.01", "--dialect",
                                  "linuxcnc", "--keep_longer_runs_as_input=false", "-o",
                                  (dir / "out.nc").string()},
                                 kTimeoutSeconds);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string out_text = testing::ReadWholeFile(dir / "out.nc");
  ASSERT_EQ(out_text.find("G5.2"), std::string::npos) << "expected only G1 fallback pieces";
  std::smatch m;
  ASSERT_TRUE(std::regex_search(out_text, m, std::regex("max deviation ([-0-9.eE+]+) mm")));
  const double certified = std::stod(m[1]);
  Program input, output;
  ASSERT_TRUE(ReadProgramFile(in.string(), &input).ok());
  ASSERT_TRUE(ReadProgramFile((dir / "out.nc").string(), &output).ok());
  std::vector<Eigen::Vector3d> printed;
  for (const Move& move : output.moves) {
    if (move.kind != Move::Kind::kLinear) continue;
    if (printed.empty()) printed.push_back(move.start_mm);
    printed.push_back(move.end_mm);
  }
  double measured = 0.0;
  for (const Eigen::Vector3d& p : input.toolpath.runs.at(0).points_mm) {
    measured = std::max(measured, testing::PointPolylineDistance(p, printed));
  }
  EXPECT_GT(measured, 0.0);
  EXPECT_GE(certified * (1 + 1e-5) + 1e-9, measured);  // the header prints %.6g
  fs::remove_all(dir);
}

TEST(ReadingAndOutputPaths, MissingProgramEndIsANoteByDefaultAndAnErrorUnderStrict) {
  const fs::path dir = testing::FreshTempDir("i16_strict");
  const fs::path in = dir / "truncated.nc";
  testing::WriteWholeFile(in, ArcProgram(30, 4, "X1"));  // cut mid-block, no M2
  const ChildResult loose = RunTpfit(Fit(in, dir / "a.nc"), kTimeoutSeconds);
  EXPECT_EQ(loose.exit_code, 0) << loose.output;
  EXPECT_NE(loose.output.find("no program end (M2, M30 or a closing '%')"), std::string::npos)
      << loose.output;
  std::vector<std::string> strict = Fit(in, dir / "b.nc");
  strict.push_back("--strict");
  const ChildResult refused = RunTpfit(strict, kTimeoutSeconds);
  EXPECT_EQ(refused.exit_code, kExitInvalidInput) << refused.output;
  EXPECT_NE(refused.output.find("truncated.nc: no program end"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "b.nc"));
  fs::remove_all(dir);
}

TEST(ReadingAndOutputPaths, OutputThatIsTheInputUnderAnotherSpellingIsRefused) {
  const fs::path dir = testing::FreshTempDir("i16_same");
  fs::create_directories(dir / "faults");
  const fs::path in = dir / "faults" / "s6.ngc";
  const std::string original = ArcProgram(20, 4, "M2\n");
  testing::WriteWholeFile(in, original);
  fs::create_symlink(in, dir / "link.ngc");
  for (const fs::path& out : {dir / "faults" / "." / "s6.ngc", dir / "link.ngc"}) {
    SCOPED_TRACE(out.string());
    const ChildResult r = RunTpfit(Fit(in, out), kTimeoutSeconds);
    EXPECT_EQ(r.exit_code, kExitUsage) << r.output;
    EXPECT_NE(r.output.find("must not be the input"), std::string::npos) << r.output;
    EXPECT_EQ(testing::ReadWholeFile(in), original);
  }
  fs::remove_all(dir);
}

TEST(ReadingAndOutputPaths, LinksFifosAndReadOnlyFilesAreNotReplaced) {
  const fs::path dir = testing::FreshTempDir("i16_targets");
  const fs::path in = dir / "in.nc";
  testing::WriteWholeFile(in, ArcProgram(20, 4, "M2\n"));
  testing::WriteWholeFile(dir / "precious.txt", "precious");
  fs::create_symlink(dir / "precious.txt", dir / "link.nc");
  ASSERT_EQ(::mkfifo((dir / "fifo.nc").c_str(), 0644), 0);
  testing::WriteWholeFile(dir / "ro.nc", "old");
  fs::permissions(dir / "ro.nc", fs::perms::owner_read | fs::perms::group_read |
                                     fs::perms::others_read);
  for (const char* name : {"link.nc", "fifo.nc", "ro.nc"}) {
    SCOPED_TRACE(name);
    const ChildResult r = RunTpfit(Fit(in, dir / name), kTimeoutSeconds);
    EXPECT_EQ(r.exit_code, kExitIoError) << r.output;
    EXPECT_EQ(r.output.find("G1 runs"), std::string::npos) << "refused only after the work";
  }
  EXPECT_TRUE(fs::is_symlink(dir / "link.nc"));
  EXPECT_TRUE(fs::is_fifo(dir / "fifo.nc"));
  EXPECT_EQ(testing::ReadWholeFile(dir / "precious.txt"), "precious");
  EXPECT_EQ(testing::ReadWholeFile(dir / "ro.nc"), "old");
  std::vector<std::string> forced = Fit(in, dir / "ro.nc");
  forced.push_back("--force");
  const ChildResult r = RunTpfit(forced, kTimeoutSeconds);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(testing::ReadWholeFile(dir / "ro.nc"), "old");
  fs::remove_all(dir);
}

// As a control reads the header: an O number stays the first line, and
// Sinumerik comments are ';' (a '(' is no comment there).
TEST(ReadingAndOutputPaths, HeaderKeepsTheProgramNumberFirstAndUsesTheDialectsComments) {
  const fs::path dir = testing::FreshTempDir("i16_header");
  const fs::path in = dir / "in.nc";
  testing::WriteWholeFile(in, "O1234 (part)\n" + ArcProgram(30, 4, "M30\n"));
  for (const char* dialect : {"fanuc", "sinumerik", "g1"}) {
    SCOPED_TRACE(dialect);
    const ChildResult r = RunTpfit({"fit", in.string(), "--tolerance", "0.01", "--dialect",
                                    dialect, "-o", (dir / "out.nc").string()},
                                   kTimeoutSeconds);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::string text = testing::ReadWholeFile(dir / "out.nc");
    EXPECT_EQ(text.rfind("O1234 (part)\n", 0), 0u) << text.substr(0, 200);
    const std::string second = text.substr(13, text.find('\n', 13) - 13);
    const bool semicolon = std::string(dialect) == "sinumerik";
    EXPECT_EQ(second.rfind(semicolon ? "; tpfit " : "(tpfit ", 0), 0u) << second;
    EXPECT_EQ(second.back() == ')', !semicolon) << second;
  }
  fs::remove_all(dir);
}

TEST(ReadingAndOutputPaths, UnwritableOutputIsRefusedBeforeTheFitWithItsCause) {
  const fs::path dir = testing::FreshTempDir("i16_early");
  const fs::path in = dir / "in.nc";
  testing::WriteWholeFile(in, ArcProgram(20, 4, "M2\n"));
  const ChildResult r =
      RunTpfit(Fit(in, dir / "no_such_dir" / "out.nc"), kTimeoutSeconds);
  EXPECT_EQ(r.exit_code, kExitIoError) << r.output;
  EXPECT_NE(r.output.find("No such file or directory"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("G1 runs"), std::string::npos) << "refused only after the work";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tpfit

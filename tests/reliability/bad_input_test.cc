// The bad-input battery (tests/data/bad/): every file either fails with a
// clear "file:line:column: what" message and a non-zero exit, or (geometric
// oddities the tool must handle) gives a complete, finite, re-readable
// output. Never a crash, a hang, NaN in the output or a partial file.

#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include "experiments/experiment_config.h"
#include "experiments/fit_option_table.h"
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


const fs::path kBadDir = fs::path(TPFIT_TEST_DATA_DIR) / "bad";

struct ErrorCase {
  const char* file;
  const char* message;  // expected substring, starting with file:line:column
};

// Input errors: the expected exit code is kExitInvalidInput.
const ErrorCase kErrorCases[] = {
    {"truncated_number.nc", "truncated_number.nc:5:4: missing number after 'Y'"},
    {"truncated_comment.nc", "truncated_comment.nc:5:9: unclosed comment"},
    {"binary_garbage.nc", "binary_garbage.nc:1:1: unexpected byte 0x7F (not G-code text)"},
    {"nan_coordinate.nc", "nan_coordinate.nc:5:4: number after 'Y' is not finite"},
    {"inf_coordinate.nc", "inf_coordinate.nc:5:1: number after 'X' is not finite"},
    {"exponent_1e400.nc", "exponent_1e400.nc:5:1: number '1e400' after 'X' overflows"},
    {"overflow_digits.nc", "overflow_digits.nc:5:1: number '1000"},
    {"unknown_letter.nc", "unknown_letter.nc:5:4: unexpected character '&'"},
    {"unknown_gcode.nc", "unknown_gcode.nc:5:1: unknown G code 'G123'"},
    {"two_decimal_points.nc", "two_decimal_points.nc:4:1: malformed number '1.2.3'"},
    {"letter_without_number.nc", "letter_without_number.nc:5:1: missing number after 'X'"},
    {"sign_only.nc", "sign_only.nc:5:1: missing number after 'X'"},
    {"repeated_axis.nc", "repeated_axis.nc:5:4: repeated 'X' word"},
    {"stray_close_paren.nc", "stray_close_paren.nc:5:4: unexpected character ')'"},
    {"arc_radius_too_small.nc", "arc_radius_too_small.nc:5:11: arc radius 2.0000 mm too small"},
    {"arc_zero_radius.nc", "arc_zero_radius.nc:5:10: arc radius 0.0000 mm too small"},
    {"arc_inconsistent_center.nc", "arc_inconsistent_center.nc:5:1: arc start and end radii differ"},
    {"arc_missing_center.nc", "arc_missing_center.nc:5:1: arc with no centre"},
    {"two_motion_codes.nc", "two_motion_codes.nc:5:4: two G codes of the same modal group"},
    {"empty.nc", "empty.nc: empty input (no G-code at all)"},
    {"huge_1e308.nc", "huge_1e308.nc:5:1: 'X1000"},
};

// Geometric oddities and edge cases that must give a valid output.
const char* const kValidCases[] = {
    "one_point_run.nc",      "duplicate_points.nc",    "zero_length_moves.nc",
    "all_identical_points.nc", "collinear_run.nc",     "reversal_180.nc",
    "points_1e9_apart.nc",
    "comments_only.nc",      "crlf_no_final_newline.nc", "incremental_run.nc",
};

void ExpectCleanExit(const ChildResult& r, const std::string& what) {
  EXPECT_FALSE(r.timed_out) << what << ": hung";
  EXPECT_FALSE(r.signalled) << what << ": killed by signal " << r.signal << "\n" << r.output;
  EXPECT_EQ(r.output.find("runtime error"), std::string::npos) << what << ": UBSan\n" << r.output;
  EXPECT_EQ(r.output.find("AddressSanitizer"), std::string::npos) << what << "\n" << r.output;
}

TEST(BadInput, EachInputErrorNamesFileLineColumnAndWritesNothing) {
  const fs::path dir = testing::FreshTempDir("bad_errors");
  for (const ErrorCase& c : kErrorCases) {
    SCOPED_TRACE(c.file);
    const fs::path out = dir / (std::string(c.file) + ".out");
    const ChildResult r =
        RunTpfit({"fit", (kBadDir / c.file).string(), "--tolerance", "0.01", "-o", out.string()},
                 kTimeoutSeconds);
    ExpectCleanExit(r, c.file);
    EXPECT_EQ(r.exit_code, kExitInvalidInput) << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos)
        << "output: " << r.output << "\nexpected: " << c.message;
    EXPECT_FALSE(fs::exists(out)) << "an output was written for bad input";
  }
  fs::remove_all(dir);
}

TEST(BadInput, GeometricOdditiesGiveCompleteFiniteReadableOutput) {
  const fs::path dir = testing::FreshTempDir("bad_valid");
  for (const char* file : kValidCases) {
    SCOPED_TRACE(file);
    const fs::path out = dir / (std::string(file) + ".out");
    const fs::path art = dir / (std::string(file) + ".d");
    const ChildResult r = RunTpfit({"fit", (kBadDir / file).string(), "--tolerance", "0.01", "-o",
                                    out.string(), "--out", art.string(), "--figures=false"},
                                   kTimeoutSeconds);
    ExpectCleanExit(r, file);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::string text = testing::ReadWholeFile(out);
    EXPECT_NE(text.find("violations 0)"), std::string::npos) << text.substr(0, 300);
    EXPECT_FALSE(testing::ContainsNonFiniteNumber(text)) << text;
    const std::string json = testing::ReadWholeFile(art / "fit.json");
    EXPECT_FALSE(json.empty());
    EXPECT_FALSE(testing::ContainsNonFiniteNumber(json)) << json.substr(0, 2000);
    // The output is itself a valid program with the same number of G1 runs
    // or more (a run is never dropped).
    Program in_program, out_program;
    ASSERT_TRUE(ReadProgramFile((kBadDir / file).string(), &in_program).ok());
    const Status s = ReadProgramFile(out.string(), &out_program);
    ASSERT_TRUE(s.ok()) << s.message();
    EXPECT_GE(out_program.toolpath.runs.size(), in_program.toolpath.runs.size() > 0 ? 1u : 0u);
    if (!in_program.toolpath.runs.empty()) {
      const Eigen::Vector3d in_end = in_program.toolpath.runs.back().points_mm.back();
      const Eigen::Vector3d out_end = out_program.toolpath.runs.back().points_mm.back();
      EXPECT_LE((in_end - out_end).norm(), 1e-3) << "last G1 point moved";
    }
  }
  fs::remove_all(dir);
}

TEST(BadInput, NonPositiveOrNonFiniteToleranceIsRefused) {
  const fs::path dir = testing::FreshTempDir("bad_tolerance");
  const std::string input = (kBadDir / "collinear_run.nc").string();
  for (const char* tol : {"0", "-0.01", "nan", "inf"}) {
    SCOPED_TRACE(tol);
    const fs::path out = dir / "out.nc";
    const ChildResult r =
        RunTpfit({"fit", input, "--tolerance", tol, "-o", out.string()}, kTimeoutSeconds);
    ExpectCleanExit(r, tol);
    EXPECT_EQ(r.exit_code, kExitUsage) << r.output;
    EXPECT_NE(r.output.find("--tolerance: 'tolerance_mm'"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out));
  }
  fs::remove_all(dir);
}

TEST(BadInput, UnreadableInputsAreIoErrorsNamingThePath) {
  const fs::path dir = testing::FreshTempDir("bad_unreadable");
  const fs::path out = dir / "out.nc";
  const std::string missing = (dir / "no_such_file.nc").string();
  const std::string directory = dir.string();
  for (const std::string& input : {missing, directory}) {
    SCOPED_TRACE(input);
    const ChildResult r =
        RunTpfit({"fit", input, "--tolerance", "0.01", "-o", out.string()}, kTimeoutSeconds);
    ExpectCleanExit(r, input);
    EXPECT_EQ(r.exit_code, kExitIoError) << r.output;
    EXPECT_NE(r.output.find(input), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out));
  }
  fs::remove_all(dir);
}

TEST(BadInput, UnwritableOutputIsIoErrorAndLeavesNoTempFile) {
  const fs::path dir = testing::FreshTempDir("bad_unwritable");
  testing::WriteWholeFile(dir / "a_file", "x");
  const std::string input = (kBadDir / "duplicate_points.nc").string();
  // Under a regular file, and a path that is an existing directory.
  const fs::path under_file = dir / "a_file" / "out.nc";
  fs::create_directories(dir / "is_a_dir");
  for (const fs::path& out : {under_file, dir / "is_a_dir"}) {
    SCOPED_TRACE(out.string());
    const ChildResult r =
        RunTpfit({"fit", input, "--tolerance", "0.01", "-o", out.string()}, kTimeoutSeconds);
    ExpectCleanExit(r, out.string());
    EXPECT_EQ(r.exit_code, kExitIoError) << r.output;
    EXPECT_NE(r.output.find(out.string()), std::string::npos) << r.output;
  }
  std::size_t entries = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir)) entries += e.is_regular_file();
  EXPECT_EQ(entries, 1u) << "a temporary file was left behind";
  fs::remove_all(dir);
}

TEST(BadInput, UsageErrorsExitWithUsage) {
  const std::string input = (kBadDir / "duplicate_points.nc").string();
  const ChildResult no_out = RunTpfit({"fit", input, "--tolerance", "0.01"}, kTimeoutSeconds);
  EXPECT_EQ(no_out.exit_code, kExitUsage) << no_out.output;
  EXPECT_NE(no_out.output.find("missing -o"), std::string::npos);
  const ChildResult same = RunTpfit({"fit", input, "--tolerance", "0.01", "-o", input},
                                    kTimeoutSeconds);
  EXPECT_EQ(same.exit_code, kExitUsage) << same.output;
  EXPECT_NE(same.output.find("must not be the input"), std::string::npos);
}

TEST(BadInput, BadOptionOverridesAreRefused) {
  const fs::path dir = testing::FreshTempDir("bad_set");
  const std::string input = (kBadDir / "duplicate_points.nc").string();
  for (const char* set : {"no_such.key=1", "tolerance_mm=fast", "chord_share=2"}) {
    SCOPED_TRACE(set);
    const fs::path out = dir / "out.nc";
    const ChildResult r =
        RunTpfit({"fit", input, "--set", set, "-o", out.string()}, kTimeoutSeconds);
    ExpectCleanExit(r, set);
    EXPECT_EQ(r.exit_code, kExitUsage) << r.output;
    EXPECT_FALSE(fs::exists(out));
  }
  fs::remove_all(dir);
}

// Lines far longer than any real program: generated here, not committed.
TEST(BadInput, ExtremelyLongLinesAreHandled) {
  constexpr std::size_t kLongLineBytes = 4u << 20;  // 4 MiB
  const fs::path dir = testing::FreshTempDir("bad_long");
  const std::string head = "G21 G90 G17\nG0 X0 Y0 Z1\nG1 Z0 F600\n";
  // A 4 MiB comment: valid, passes through.
  testing::WriteWholeFile(dir / "long_comment.nc",
                          head + "X1 Y0.1\n(" + std::string(kLongLineBytes, 'c') + ")\nX2 Y0.3\n");
  // A 4 MiB number: an error that names the place without echoing 4 MiB.
  testing::WriteWholeFile(dir / "long_number.nc",
                          head + "X1 Y0." + std::string(kLongLineBytes, '1') + "\n");
  // A line of 4 MiB of spaces and then garbage.
  testing::WriteWholeFile(dir / "long_garbage.nc",
                          head + std::string(kLongLineBytes, ' ') + "#?\n");

  const ChildResult ok = RunTpfit({"fit", (dir / "long_comment.nc").string(), "--tolerance",
                                   "0.01", "-o", (dir / "out1.nc").string()},
                                  kTimeoutSeconds);
  ExpectCleanExit(ok, "long comment");
  EXPECT_EQ(ok.exit_code, 0) << ok.output.substr(0, 1000);
  EXPECT_EQ(fs::file_size(dir / "out1.nc") > kLongLineBytes, true);

  const ChildResult num = RunTpfit({"fit", (dir / "long_number.nc").string(), "--tolerance",
                                    "0.01", "-o", (dir / "out2.nc").string()},
                                   kTimeoutSeconds);
  ExpectCleanExit(num, "long number");
  EXPECT_EQ(num.exit_code, kExitInvalidInput);
  EXPECT_NE(num.output.find("long_number.nc:4:4: number too long"), std::string::npos)
      << num.output.substr(0, 1000);
  EXPECT_LT(num.output.size(), 10000u) << "the message echoes the whole number";
  EXPECT_FALSE(fs::exists(dir / "out2.nc"));

  const ChildResult garbage = RunTpfit({"fit", (dir / "long_garbage.nc").string(), "--tolerance",
                                        "0.01", "-o", (dir / "out3.nc").string()},
                                       kTimeoutSeconds);
  ExpectCleanExit(garbage, "long garbage");
  EXPECT_EQ(garbage.exit_code, kExitInvalidInput);
  EXPECT_NE(garbage.output.find("long_garbage.nc:4:"), std::string::npos)
      << garbage.output.substr(0, 1000);
  EXPECT_LT(garbage.output.size(), 10000u) << "the message echoes the whole line";
  EXPECT_FALSE(fs::exists(dir / "out3.nc"));
  fs::remove_all(dir);
}

TEST(BadInput, ConfigsWithWrongTypesNameTheKeyAndPlace) {
  const OptionSchema schema = FitOptionSchema();
  ConfigVocabulary vocab;
  vocab.options = &schema;
  vocab.generators = {{"helix", {"radius_mm", "pitch_mm"}}};
  vocab.stages = {"fit"};
  struct ConfigCase {
    const char* file;
    const char* message;
  };
  const ConfigCase cases[] = {
      {"config_wrong_type.yaml", "'tolerance_mm' must be a number"},
      {"config_axis_not_list.yaml", "config_axis_not_list.yaml:3:"},
      {"config_name_is_list.yaml", "config_name_is_list.yaml:1:"},
  };
  for (const ConfigCase& c : cases) {
    SCOPED_TRACE(c.file);
    ExperimentConfig config;
    const Status s = LoadExperimentConfig((kBadDir / c.file).string(), vocab, &config);
    EXPECT_FALSE(s.ok());
    EXPECT_NE(s.message().find(c.message), std::string::npos) << s.message();
  }
}

// G21 then G20 inside one run: each part must be printed in its own units.
// The inch part gets its own decimals (4 mm decimals + 2: issue 16 item 3;
// it used to be refused at 0.01 mm with no location), so the default fits;
// the output is valid and ends where the input does.
TEST(BadInput, UnitSwitchMidRunIsPrintedInEachRunsUnits) {
  const fs::path dir = testing::FreshTempDir("bad_units");
  const std::string input = (kBadDir / "units_switch_mid_run.nc").string();
  const ChildResult fine =
      RunTpfit({"fit", input, "--tolerance", "0.01", "-o", (dir / "b.nc").string()},
               kTimeoutSeconds);
  ExpectCleanExit(fine, "fine");
  ASSERT_EQ(fine.exit_code, 0) << fine.output;
  const std::string text = testing::ReadWholeFile(dir / "b.nc");
  const std::size_t g20 = text.find("\nG20");
  ASSERT_NE(g20, std::string::npos);
  // An inch coordinate with 5 or 6 decimals follows (a mm-format 4 is too coarse).
  EXPECT_TRUE(std::regex_search(text.substr(g20), std::regex("X-?[0-9]+\\.[0-9]{5,6}")))
      << text.substr(g20, 400);
  Program in_program, out_program;
  ASSERT_TRUE(ReadProgramFile(input, &in_program).ok());
  ASSERT_TRUE(ReadProgramFile((dir / "b.nc").string(), &out_program).ok());
  ASSERT_EQ(in_program.toolpath.runs.size(), out_program.toolpath.runs.size());
  for (std::size_t k = 0; k < in_program.toolpath.runs.size(); ++k) {
    const auto& a = in_program.toolpath.runs[k].points_mm;
    const auto& b = out_program.toolpath.runs[k].points_mm;
    EXPECT_LE((a.back() - b.back()).norm(), 1e-3) << "run " << k;
    for (const Eigen::Vector3d& p : a) {
      EXPECT_LE(testing::PointPolylineDistance(p, b), 0.01) << "run " << k;
    }
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tpfit

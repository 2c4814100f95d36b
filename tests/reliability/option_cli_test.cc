// The option registry on the command line (issue 17, issue 16 item 10):
// flags are spellings of registry keys that count only when given, a
// conflict or a value out of range is a usage error (exit 1, never a CHECK),
// every verb's options reach the stage, configs are validated before any
// work (exit 2, file:line:column), and fit.json records every key.

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>

#include "experiments/fit_option_table.h"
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

const std::string kInput =
    std::string(TPFIT_DATA_DIR) + "/gcode/ledfloor_fusion360_small_contour.nc";

class OptionCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::FreshTempDir(::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override { fs::remove_all(dir_); }
  // A preprocess sweep of a circle over max_points `values` (the axis key is
  // on line 6, column 5).
  fs::path WriteMaxPointsSweep(const std::string& values) const {
    const fs::path config = dir_ / "sweep.yaml";
    testing::WriteWholeFile(config,
                            "name: mp\nstage: preprocess\ndatasets: [{generator: circle}]\n"
                            "sweep:\n  axes:\n    preprocess.subsections.max_points: " +
                                values + "\n");
    return config;
  }
  fs::path dir_;
};

TEST_F(OptionCli, SetToleranceIsTheToleranceThatRunsAndIsRecorded) {
  const fs::path out = dir_ / "o.nc";
  const ChildResult r = RunTpfit({"fit", kInput, "--set", "tolerance_mm=0.05", "-o", out.string(),
                                  "--out", (dir_ / "report").string(), "--figures=false"},
                                 kTimeoutSeconds);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(testing::ReadWholeFile(out).find("fit: tolerance 0.05 mm"), std::string::npos);
  const YAML::Node report = YAML::LoadFile((dir_ / "report" / "fit.json").string());
  EXPECT_EQ(report["tolerance_mm"].as<double>(), 0.05);
  // fit.json records every key of the registry, with the value that ran.
  FitPipelineOptions expected;
  expected.tolerance_mm = 0.05;
  const YAML::Node options = report["options"];
  EXPECT_EQ(options.size(), FitOptionBindings().size());
  for (const auto& [key, value] : FitOptionValues(expected)) {
    ASSERT_TRUE(options[key]) << key;
    OptionValue recorded;
    ASSERT_TRUE(ParseOptionValue(key, options[key].Scalar(), &recorded).ok()) << key;
    EXPECT_EQ(recorded, value) << key;
  }
}

TEST_F(OptionCli, FlagAndSetOfOneKeyIsAUsageError) {
  const fs::path out = dir_ / "o.nc";
  for (const std::string verb : {"fit", "compare"}) {
    const ChildResult r = RunTpfit({verb, kInput, "--tolerance", "0.01", "--set",
                                    "tolerance_mm=0.05", "--methods", "ceres", "-o", out.string()},
                                   kTimeoutSeconds);
    EXPECT_EQ(r.exit_code, kExitUsage) << r.output;
    EXPECT_NE(r.output.find("--tolerance and --set tolerance_mm both given"), std::string::npos)
        << r.output;
  }
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(OptionCli, NegativeThreadsAndMinRunMovesAreUsageErrors) {
  const fs::path out = dir_ / "o.nc";
  struct Case {
    std::vector<std::string> args;
    const char* message;
  };
  const Case cases[] = {
      {{"fit", kInput, "--threads", "-1", "-o", out.string()}, "'threads' = -1"},
      {{"fit", kInput, "--set", "threads=-1", "-o", out.string()}, "'threads' = -1"},
      {{"fit", kInput, "--min_run_moves", "-1", "-o", out.string()}, "min_run_moves"},
      {{"compare", kInput, "--methods", "ceres", "--threads", "-1"}, "'threads' = -1"},
      {{"compare", kInput, "--methods", "ceres", "--min_run_moves", "-1"}, "min_run_moves"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.args[0] + " " + c.args[2] + " " + c.args[3]);
    const ChildResult r = RunTpfit(c.args, kTimeoutSeconds);
    EXPECT_FALSE(r.signalled) << r.output;
    EXPECT_EQ(r.exit_code, kExitUsage) << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << r.output;
  }
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(OptionCli, PreprocessTakesSetWithTheRegistryKeys) {
  const auto hbps = [this](const std::vector<std::string>& extra) {
    std::vector<std::string> args = {"preprocess", kInput, "--out", (dir_ / "pre").string(),
                                     "--figures=false"};
    args.insert(args.end(), extra.begin(), extra.end());
    const ChildResult r = RunTpfit(args, kTimeoutSeconds);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    const YAML::Node summary = YAML::LoadFile((dir_ / "pre" / "summary.json").string());
    return std::make_pair(summary["stats"]["hbps"].as<int>(),
                          summary["options"]["preprocess.hbp.abs_angle_rad"].as<double>());
  };
  const auto [default_hbps, default_angle] = hbps({});
  const auto [set_hbps, set_angle] = hbps({"--set", "preprocess.hbp.abs_angle_rad=0.05"});
  EXPECT_EQ(default_angle, HbpOptions().abs_angle_rad);
  EXPECT_EQ(set_angle, 0.05);
  // A lower isAbsHBP angle makes more corners hard breaks.
  EXPECT_GT(set_hbps, default_hbps);
}

TEST_F(OptionCli, SweepWithAnInvalidPointFailsBeforeAnyWork) {
  const fs::path config = WriteMaxPointsSweep("[12, 30]");
  const fs::path out = dir_ / "sweep";
  const ChildResult r = RunTpfit(
      {"sweep", config.string(), "--out", out.string(), "--figures=false"}, kTimeoutSeconds);
  EXPECT_EQ(r.exit_code, kExitInvalidInput) << r.output;
  EXPECT_NE(r.output.find(config.string() + ":6:5: point 0"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("preprocess.subsections.max_points must be"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(out)) << "work started";
}

TEST_F(OptionCli, SweepSetReachesEveryPointAndMayNotContradictTheConfig) {
  const fs::path config = WriteMaxPointsSweep("[30, 40]");
  const fs::path out = dir_ / "sweep";
  const ChildResult clash =
      RunTpfit({"sweep", config.string(), "--out", out.string(), "--figures=false", "--set",
                "preprocess.subsections.max_points=50"},
               kTimeoutSeconds);
  EXPECT_EQ(clash.exit_code, kExitUsage) << clash.output;
  EXPECT_FALSE(fs::exists(out));
  const ChildResult r =
      RunTpfit({"sweep", config.string(), "--out", out.string(), "--figures=false", "--set",
                "preprocess.smoothing.enabled=false"},
               kTimeoutSeconds);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  int points = 0;
  for (const fs::directory_entry& e : fs::directory_iterator(out / "points")) {
    if (e.path().extension() != ".json") continue;
    ++points;
    const YAML::Node point = YAML::LoadFile(e.path().string());
    // The full effective set, not just the swept key.
    EXPECT_EQ(point["options"].size(), FitOptionBindings().size());
    EXPECT_FALSE(point["options"]["preprocess.smoothing.enabled"].as<bool>());
  }
  EXPECT_EQ(points, 2);
}

TEST_F(OptionCli, HelpOptionsPrintsEveryKey) {
  const ChildResult r = RunTpfit({"fit", "--help-options"}, kTimeoutSeconds);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const FitOptionBinding& b : FitOptionBindings()) {
    EXPECT_NE(r.output.find("  " + b.spec.key + "  "), std::string::npos) << b.spec.key;
  }
  EXPECT_NE(r.output.find("smoothing.mu -> preprocess.smoothing.mu"), std::string::npos);
}

// tpfit eval reads the evaluation.* and machine.* keys: --set reaches the
// evaluation (its summary.json records the value), the old flags are
// spellings of the same keys (--corner_angle_deg in degrees), and a key eval
// does not read is refused by name instead of being silently ignored.
TEST_F(OptionCli, EvalTakesSetWithItsKeysAndRefusesOthers) {
  const std::string report = (dir_ / "by_set").string();
  const ChildResult by_set =
      RunTpfit({"eval", kInput, "--set", "evaluation.corner_angle_rad=0.2,machine.block_rate_per_s=0",
                "--out", report, "--figures=false"},
               kTimeoutSeconds);
  ASSERT_EQ(by_set.exit_code, 0) << by_set.output;
  const YAML::Node summary = YAML::LoadFile(report + "/summary.json");
  EXPECT_EQ(summary["options"]["corner_angle_rad"].as<double>(), 0.2);
  const std::string flags = (dir_ / "by_flag").string();
  const ChildResult by_flag = RunTpfit({"eval", kInput, "--corner_angle_deg",
                                        "11.459155902616464", "--block_rate", "0", "--out", flags,
                                        "--figures=false"},
                                       kTimeoutSeconds);
  ASSERT_EQ(by_flag.exit_code, 0) << by_flag.output;
  const YAML::Node same = YAML::LoadFile(flags + "/summary.json");
  EXPECT_EQ(same["total"]["num_corners"].as<int>(), summary["total"]["num_corners"].as<int>());
  EXPECT_EQ(same["total"]["cycle_time_s"].as<double>(), summary["total"]["cycle_time_s"].as<double>());
  ASSERT_EQ(RunTpfit({"eval", kInput, "--out", (dir_ / "default").string(), "--figures=false"},
                     kTimeoutSeconds)
                .exit_code,
            0);
  const YAML::Node defaults = YAML::LoadFile((dir_ / "default" / "summary.json").string());
  EXPECT_GT(summary["total"]["num_corners"].as<int>(), defaults["total"]["num_corners"].as<int>());

  const ChildResult other = RunTpfit({"eval", kInput, "--set", "c2_fit.max_rounds=3", "--out",
                                      (dir_ / "other").string(), "--figures=false"},
                                     kTimeoutSeconds);
  EXPECT_EQ(other.exit_code, kExitUsage) << other.output;
  EXPECT_NE(other.output.find("'c2_fit.max_rounds': tpfit eval does not read it"),
            std::string::npos)
      << other.output;
  EXPECT_FALSE(fs::exists(dir_ / "other"));
}

// The fit's own before/after evaluation reads the same keys.
TEST_F(OptionCli, FitEvaluationTakesTheEvaluationKeys) {
  const std::string report = (dir_ / "report").string();
  const ChildResult r = RunTpfit({"fit", kInput, "--set", "evaluation.c2_factor=4.5", "-o",
                                  (dir_ / "o.nc").string(), "--out", report, "--figures=false"},
                                 kTimeoutSeconds);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* side : {"/input/summary.json", "/output/summary.json"}) {
    EXPECT_EQ(YAML::LoadFile(report + side)["options"]["c2_factor"].as<double>(), 4.5) << side;
  }
}

// Verbs that read no options say so when given --set.
TEST_F(OptionCli, InspectAndMergeRefuseSet) {
  const ChildResult inspect = RunTpfit({"inspect", kInput, "--set", "tolerance_mm=1"}, kTimeoutSeconds);
  EXPECT_EQ(inspect.exit_code, kExitUsage) << inspect.output;
  EXPECT_NE(inspect.output.find("tpfit inspect reads no options"), std::string::npos)
      << inspect.output;
  const ChildResult merge = RunTpfit({"merge", (dir_ / "m").string(), (dir_ / "a").string(),
                                      "--set", "tolerance_mm=1"},
                                     kTimeoutSeconds);
  EXPECT_EQ(merge.exit_code, kExitUsage) << merge.output;
  EXPECT_NE(merge.output.find("tpfit merge reads no options"), std::string::npos) << merge.output;
  EXPECT_FALSE(fs::exists(dir_ / "m"));
}

// `tpfit <verb> --help` lists that verb's flags and the common ones, not
// glog's and gflags' own (those are under --helpfull).
TEST_F(OptionCli, VerbHelpListsTheVerbsFlagsOnly) {
  const ChildResult fit = RunTpfit({"fit", "--help"}, kTimeoutSeconds);
  EXPECT_EQ(fit.exit_code, 0) << fit.output;
  for (const char* flag : {"--dialect", "--allow_violations", "--tolerance", "--set", "--out"}) {
    EXPECT_NE(fit.output.find(flag), std::string::npos) << flag;
  }
  for (const char* flag : {"--logtostderr", "--flagfile", "--c2_factor", "--repeats"}) {
    EXPECT_EQ(fit.output.find(flag), std::string::npos) << flag;
  }
  const ChildResult eval = RunTpfit({"eval", "--help"}, kTimeoutSeconds);
  EXPECT_EQ(eval.exit_code, 0) << eval.output;
  EXPECT_NE(eval.output.find("--c2_factor"), std::string::npos);
  EXPECT_EQ(eval.output.find("--dialect"), std::string::npos);
  const ChildResult compare = RunTpfit({"compare", "--help"}, kTimeoutSeconds);
  EXPECT_NE(compare.output.find("--min_run_moves"), std::string::npos);  // "fit, compare:"
  EXPECT_NE(compare.output.find("--repeats"), std::string::npos);
}

}  // namespace
}  // namespace tpfit

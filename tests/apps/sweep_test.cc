// End-to-end tests of `tpfit sweep` and `tpfit merge`: shards merged equal
// the whole run byte for byte, a re-run resumes every point, and an invalid
// config fails before any work naming the key.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

#include "tests/apps/command_test_support.h"

namespace {

namespace fs = std::filesystem;

std::string Slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs `tpfit <args>`, output in `log`; returns the exit status.
const auto& Tpfit = tpfit::test::RunTpfitCommand;

class SweepCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("tpfit_sweep_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path WriteConfig(const std::string& text) {
    const fs::path path = dir_ / "exp.yaml";
    std::ofstream(path) << text;
    return path;
  }

  fs::path dir_;
};

// 2 data sets x 3 mu = 6 points: every shard of 3 gets two.
const char* kSmoothConfig = R"(name: tiny
stage: smooth
datasets:
  - generator: sine
    seed: 5
    params: {amplitude_mm: 2, length_mm: 6, points: 50, noise_mm: 0.01}
  - generator: helix
    seed: 6
    params: {points: 50, noise_mm: 0.01}
sweep:
  axes:
    preprocess.smoothing.mu: [0.2, 0.5, 0.8]
)";

TEST_F(SweepCommand, ShardsMergedEqualTheWholeRunRowForRow) {
  const fs::path config = WriteConfig(kSmoothConfig);
  const fs::path whole = dir_ / "whole";
  ASSERT_EQ(Tpfit("sweep " + config.string() + " --jobs 2 --figures=false --out " + whole.string(),
                  dir_ / "whole.log"),
            0)
      << Slurp(dir_ / "whole.log");
  std::string shard_dirs;
  for (int k = 1; k <= 3; ++k) {
    const fs::path out = dir_ / ("shard" + std::to_string(k));
    const fs::path log = dir_ / ("shard" + std::to_string(k) + ".log");
    ASSERT_EQ(Tpfit("sweep " + config.string() + " --shard " + std::to_string(k) +
                        "/3 --figures=false --out " + out.string(),
                    log),
              0)
        << Slurp(log);
    EXPECT_NE(Slurp(log).find("2 points in this shard: 2 run"), std::string::npos) << Slurp(log);
    shard_dirs += " " + out.string();
  }
  const fs::path merged = dir_ / "merged";
  ASSERT_EQ(Tpfit("merge " + merged.string() + shard_dirs + " --figures=false",
                  dir_ / "merge.log"),
            0)
      << Slurp(dir_ / "merge.log");
  const std::string table = Slurp(whole / "table.csv");
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 7);  // header + 6 rows
  EXPECT_EQ(Slurp(merged / "table.csv"), table);
  EXPECT_EQ(Slurp(merged / "table.md"), Slurp(whole / "table.md"));
  // The merged folder holds every point, so sweeping into it resumes them all.
  ASSERT_EQ(Tpfit("sweep " + config.string() + " --figures=false --out " + merged.string(),
                  dir_ / "resume.log"),
            0);
  EXPECT_NE(Slurp(dir_ / "resume.log").find("0 run, 6 resumed"), std::string::npos)
      << Slurp(dir_ / "resume.log");
}

TEST_F(SweepCommand, RerunSkipsFinishedPoints) {
  const fs::path config = WriteConfig(kSmoothConfig);
  const fs::path out = dir_ / "out";
  ASSERT_EQ(Tpfit("sweep " + config.string() + " --figures=false --out " + out.string(),
                  dir_ / "first.log"),
            0);
  EXPECT_NE(Slurp(dir_ / "first.log").find("6 run, 0 resumed"), std::string::npos);
  const std::string table = Slurp(out / "table.csv");
  ASSERT_EQ(Tpfit("sweep " + config.string() + " --figures=false --out " + out.string(),
                  dir_ / "second.log"),
            0);
  EXPECT_NE(Slurp(dir_ / "second.log").find("0 run, 6 resumed"), std::string::npos)
      << Slurp(dir_ / "second.log");
  EXPECT_EQ(Slurp(out / "table.csv"), table);
  EXPECT_NE(Slurp(out / "sweep.json").find("\"axes\":[\"preprocess.smoothing.mu\"]"),
            std::string::npos);
}

TEST_F(SweepCommand, InvalidConfigFailsBeforeAnyWorkNamingTheKey) {
  const fs::path out = dir_ / "out";
  struct Case {
    std::string yaml, expected;
  };
  const Case cases[] = {
      {"name: bad\ndatasets: [{generator: circle}]\noptions: {smoothing: {mu: 2}}\n",
       "exp.yaml:3:"},
      {"name: bad\ndatasets: [{generator: circle}]\nsweep: {axes: {fit.bend_wieght: [1]}}\n",
       "unknown key 'fit.bend_wieght'"},
      {"name: bad\ndatasets: [{file: missing.nc}]\n", "dataset file 'missing.nc' not found"},
      {"name: bad\ndatasets: [{generator: circle, params: {radius: 3}}]\n",
       "unknown parameter 'radius'"},
      {"name: bad\nstage: polish\ndatasets: [{generator: circle}]\n", "unknown stage 'polish'"},
  };
  for (const Case& c : cases) {
    const fs::path config = WriteConfig(c.yaml);
    EXPECT_NE(Tpfit("sweep " + config.string() + " --out " + out.string(), dir_ / "bad.log"), 0)
        << c.yaml;
    const std::string log = Slurp(dir_ / "bad.log");
    EXPECT_NE(log.find(c.expected), std::string::npos) << log;
    EXPECT_FALSE(fs::exists(out)) << "work started for\n" << c.yaml;
  }
  EXPECT_NE(Tpfit("sweep " + WriteConfig(kSmoothConfig).string() + " --shard 4/3 --out " +
                      out.string(),
                  dir_ / "shard.log"),
            0);
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace

namespace {

TEST_F(SweepCommand, DrawsTheConfiguredFiguresAsPngAndSvg) {
  const fs::path config = WriteConfig(R"(name: figs
stage: fit
datasets:
  - generator: circle
    seed: 2
    params: {radius_mm: 5, angle_rad: 2, points: 40, noise_mm: 0.002}
sweep: {axes: {tolerance_mm: [0.05, 0.01]}}
figures: [tradeoff, fit_overlay]
)");
  const fs::path out = dir_ / "out";
  ASSERT_EQ(Tpfit("sweep " + config.string() + " --jobs 2 --out " + out.string(), dir_ / "f.log"),
            0)
      << Slurp(dir_ / "f.log");
  for (const char* stem : {"tradeoff", "fit_overlay"}) {
    for (const char* ext : {".png", ".svg"}) {
      const fs::path f = out / "figures" / (std::string(stem) + ext);
      ASSERT_TRUE(fs::exists(f)) << f;
      EXPECT_GT(fs::file_size(f), 1000u) << f;
    }
  }
}

}  // namespace

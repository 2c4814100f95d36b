// A tiny sweep of the real point runner in CI: a noisy arc of 60 points on
// a 2x2 grid, checking the table's rows, columns and the effects that must
// hold (stage smooth: higher mu moves the points less; stage fit: a tighter
// tolerance needs more control points and no point leaves the band).

#include "experiments/point_runner.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <unistd.h>

namespace tpfit {
namespace {

constexpr int kArcPoints = 60;

struct Table {
  std::vector<std::string> columns;
  std::vector<std::map<std::string, std::string>> rows;
  double Number(std::size_t row, const std::string& column) const {
    return std::stod(rows.at(row).at(column));
  }
};

std::vector<std::string> SplitCsvLine(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

Table ReadTable(const std::string& path) {
  std::ifstream in(path);
  Table t;
  std::string line;
  std::getline(in, line);
  t.columns = SplitCsvLine(line);
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = SplitCsvLine(line);
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < cells.size() && i < t.columns.size(); ++i) {
      row[t.columns[i]] = cells[i];
    }
    t.rows.push_back(row);
  }
  return t;
}

class TinySweep : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("tpfit_point_runner_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // Parses `yaml`, runs every point with the real runner and reads table.csv.
  SweepSummary Run(const std::string& yaml, Table* table) {
    ExperimentConfig config;
    const Status parsed = ParseExperimentConfig(yaml, (dir_ / "exp.yaml").string(),
                                                SweepVocabulary(), &config);
    EXPECT_TRUE(parsed.ok()) << parsed.message();
    DatasetList datasets;
    const Status loaded = LoadDatasets(config, &datasets);
    EXPECT_TRUE(loaded.ok()) << loaded.message();
    SweepRunOptions options;
    options.jobs = 2;
    options.out_dir = dir_.string();
    options.show_progress = false;
    SweepSummary summary;
    const Status ran =
        RunSweep(config, ExpandSweep(config), options, MakePointRunner(datasets, {}), &summary);
    EXPECT_TRUE(ran.ok()) << ran.message();
    std::size_t rows = 0;
    EXPECT_TRUE(WriteSweepTables({dir_.string()}, dir_.string(), &rows).ok());
    *table = ReadTable((dir_ / "table.csv").string());
    EXPECT_EQ(rows, table->rows.size());
    return summary;
  }

  std::filesystem::path dir_;
};

const char* kNoisyArc = R"(
datasets:
  - generator: circle
    seed: 11
    params: {radius_mm: 10, angle_rad: 2.0, points: 60, noise_mm: 0.004}
)";

TEST_F(TinySweep, HigherMuMovesSmoothedPointsLessInTheConvexForm) {
  Table t;
  const SweepSummary s = Run(std::string("name: smooth2x2\nstage: smooth\n") + kNoisyArc + R"(
options: {preprocess: {smoothing: {form: convex}}}
sweep:
  axes:
    preprocess.smoothing.method: [exact, augmented_lagrangian]
    preprocess.smoothing.mu: [0.2, 0.9]
)",
                             &t);
  EXPECT_EQ(s.ran, 4u);
  EXPECT_EQ(s.failed, 0u);
  ASSERT_EQ(t.rows.size(), 4u);
  for (const char* col : {"index", "hash", "dataset", "status", "preprocess.smoothing.method",
                          "preprocess.smoothing.mu", "mean_displacement_mm", "max_displacement_mm",
                          "length_ratio", "max_constraint_violation", "message"}) {
    EXPECT_NE(std::find(t.columns.begin(), t.columns.end(), col), t.columns.end()) << col;
  }
  // Rows are in plan order: method outer, mu inner.
  for (std::size_t method = 0; method < 2; ++method) {
    const std::size_t low = 2 * method, high = low + 1;
    EXPECT_EQ(t.rows[low].at("status"), "ok");
    EXPECT_EQ(t.rows[low].at("preprocess.smoothing.mu"), "0.2");
    EXPECT_EQ(t.rows[high].at("preprocess.smoothing.mu"), "0.9");
    EXPECT_GT(t.Number(low, "mean_displacement_mm"), 0.0);
    EXPECT_LT(t.Number(high, "mean_displacement_mm"), t.Number(low, "mean_displacement_mm"));
    // Smoothing a noisy arc shortens it; less so when the shape weighs more.
    EXPECT_LT(t.Number(low, "length_ratio"), 1.0);
    EXPECT_GE(t.Number(high, "length_ratio"), t.Number(low, "length_ratio"));
    // Interior points of every subsection (ends are shared and fixed).
    EXPECT_EQ(t.Number(low, "smoothed_points"),
              t.Number(low, "reduced_points") - t.Number(low, "subsections") - 1.0);
  }
}

TEST_F(TinySweep, TighterToleranceNeedsMoreControlPointsAndStaysInTheBand) {
  Table t;
  const SweepSummary s = Run(std::string("name: fit2x2\nstage: fit\n") + kNoisyArc + R"(
sweep:
  axes:
    c2_fit.fit.bend_weight: [0.001, 0.1]
    tolerance_mm: [0.05, 0.005]
)",
                             &t);
  EXPECT_EQ(s.failed, 0u);
  ASSERT_EQ(t.rows.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(t.rows[i].at("status"), "ok") << t.rows[i].at("message");
    EXPECT_EQ(t.Number(i, "violations"), 0.0);
    EXPECT_EQ(t.Number(i, "input_points"), kArcPoints);
    EXPECT_LE(t.Number(i, "max_deviation_mm"), std::stod(t.rows[i].at("tolerance_mm")));
    EXPECT_GT(t.Number(i, "cycle_time_out_s"), 0.0);
    // One run of 59 moves, fitted: a cubic costs sinumerik_poly two blocks
    // fewer than BSPLINE (its knot spans against its control points - 1).
    EXPECT_EQ(t.Number(i, "input_moves"), kArcPoints - 1);
    EXPECT_EQ(t.Number(i, "fitted_runs"), 1.0);
    EXPECT_LE(t.Number(i, "poly_dialect_blocks"), t.Number(i, "spline_dialect_blocks") - 2);
    EXPECT_GE(t.Number(i, "poly_dialect_blocks"), 1.0);
  }
  for (std::size_t weight = 0; weight < 2; ++weight) {
    const std::size_t loose = 2 * weight, tight = loose + 1;
    EXPECT_GT(t.Number(tight, "control_points"), t.Number(loose, "control_points"));
  }
}

TEST_F(TinySweep, SecondRunResumesEveryPointAndGivesTheSameTable) {
  const std::string yaml = std::string("name: resume\nstage: smooth\n") + kNoisyArc +
                           "sweep: {axes: {preprocess.smoothing.mu: [0.3, 0.6]}}\n";
  Table first, second;
  EXPECT_EQ(Run(yaml, &first).ran, 2u);
  const SweepSummary again = Run(yaml, &second);
  EXPECT_EQ(again.ran, 0u);
  EXPECT_EQ(again.skipped, 2u);
  ASSERT_EQ(second.rows.size(), 2u);
  EXPECT_EQ(first.rows, second.rows);
}

TEST_F(TinySweep, PreprocessCountsSubsectionsAsHardSpansPlusSoftBreaks) {
  Table t;
  const SweepSummary s = Run(R"(
name: hbp
stage: preprocess
datasets:
  - generator: line_arc
    params: {line_length_mm: 5, radius_mm: 10, angle_rad: 3, spacing_mm: 0.1}
options: {preprocess: {smoothing: {enabled: false}}}
sweep: {axes: {preprocess.subsections.max_points: [30, 60]}}
figures: [hbp]
)",
                             &t);
  EXPECT_EQ(s.failed, 0u);
  ASSERT_EQ(t.rows.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_GE(t.Number(i, "hbps_run_end"), 2.0);
    // Every span between hard breaks is cut at its soft breaks.
    EXPECT_EQ(t.Number(i, "subsections"), t.Number(i, "hbps") - 1 + t.Number(i, "soft_breaks"));
    EXPECT_TRUE(std::filesystem::exists(dir_ / "points" / t.rows[i].at("hash") / "hbp.csv"));
  }
  // Longer subsections allowed: fewer soft breaks needed.
  EXPECT_LT(t.Number(1, "soft_breaks"), t.Number(0, "soft_breaks"));
}

TEST(SweepVocabulary, FileDatasetsAcceptOnlySlicingParams) {
  ExperimentConfig c;
  const std::string file = std::string(TPFIT_DATA_DIR) + "/gcode/ledfloor_fusion360_small_contour.nc";
  EXPECT_TRUE(ParseExperimentConfig("name: a\ndatasets: [{file: " + file +
                                        ", params: {max_moves: 10}}]\n",
                                    "/tmp/a.yaml", SweepVocabulary(), &c)
                  .ok());
  EXPECT_EQ(c.datasets[0].params.at("max_moves"), 10.0);
  const Status bad = ParseExperimentConfig(
      "name: a\ndatasets: [{file: " + file + ", params: {radius_mm: 1}}]\n", "/tmp/a.yaml",
      SweepVocabulary(), &c);
  EXPECT_FALSE(bad.ok());
  EXPECT_NE(bad.message().find("unknown parameter 'radius_mm' of a file dataset"),
            std::string::npos)
      << bad.message();
}

TEST(DatasetSource, GeneratedNoiseIsSeededAndFileSlicesKeepRequestedMoves) {
  DatasetSpec a;
  a.name = a.generator = "helix";
  a.params = {{"points", 40}, {"noise_mm", 0.01}};
  a.seed = 3;
  Program p1, p2, p3;
  ASSERT_TRUE(LoadDataset(a, &p1).ok());
  ASSERT_TRUE(LoadDataset(a, &p2).ok());
  a.seed = 4;
  ASSERT_TRUE(LoadDataset(a, &p3).ok());
  ASSERT_EQ(p1.toolpath.runs.size(), 1u);
  ASSERT_EQ(p1.toolpath.runs[0].points_mm.size(), 40u);
  EXPECT_EQ(p1.toolpath.runs[0].points_mm, p2.toolpath.runs[0].points_mm);
  EXPECT_NE(p1.toolpath.runs[0].points_mm, p3.toolpath.runs[0].points_mm);

  DatasetSpec f;
  f.name = "contour";
  f.file = std::string(TPFIT_DATA_DIR) + "/gcode/ledfloor_fusion360_small_contour.nc";
  Program whole, sliced;
  ASSERT_TRUE(LoadDataset(f, &whole).ok());
  f.params = {{"num_runs", 1}, {"max_moves", 5}};
  ASSERT_TRUE(LoadDataset(f, &sliced).ok());
  ASSERT_EQ(sliced.toolpath.runs.size(), 1u);
  EXPECT_EQ(sliced.toolpath.runs[0].num_moves(),
            std::min<std::size_t>(5, whole.toolpath.runs[0].num_moves()));
  f.params = {{"first_run", 1e6}};
  EXPECT_FALSE(LoadDataset(f, &sliced).ok());
}

}  // namespace
}  // namespace tpfit

// Each paper config shows the step it is named after (issue: paper
// figures): run through `tpfit sweep` as committed, its table must show
// soft breaks, every HBP class and the span method's breaks for fig3_8,
// one subsection for fig4 (and the three smoothing solvers agreeing), one
// subsection per fit for fig5, and blends for fig9_10 in both methods; the
// two-sided band holds in every fit row.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using Row = std::map<std::string, std::string>;

std::vector<std::string> SplitCsvLine(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  bool quoted = false;
  for (char c : line) {
    if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      cells.push_back(cell);
      cell.clear();
    } else {
      cell += c;
    }
  }
  cells.push_back(cell);
  return cells;
}

std::vector<Row> ReadTable(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = SplitCsvLine(line);
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = SplitCsvLine(line);
    Row row;
    for (std::size_t i = 0; i < header.size() && i < cells.size(); ++i) row[header[i]] = cells[i];
    rows.push_back(row);
  }
  return rows;
}

double Number(const Row& row, const std::string& key) {
  const auto it = row.find(key);
  EXPECT_NE(it, row.end()) << key;
  return it == row.end() || it->second.empty() ? NAN : std::strtod(it->second.c_str(), nullptr);
}

// Runs the committed config into a fresh folder; returns its table rows.
std::vector<Row> RunConfig(const std::string& name) {
  const fs::path out = fs::temp_directory_path() /
                       ("tpfit_paper_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(out);
  const fs::path config = fs::path(TPFIT_EXPERIMENTS_DIR) / "paper" / (name + ".yaml");
  const std::string command = std::string(TPFIT_BINARY) + " sweep " + config.string() +
                              " --jobs 2 --figures=false --out " + out.string() + " > " +
                              out.string() + ".log 2>&1";
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  std::vector<Row> rows = ReadTable(out / "table.csv");
  for (const Row& r : rows) EXPECT_EQ(r.at("status"), "ok") << name << ": " << r.at("message");
  fs::remove_all(out);
  fs::remove(out.string() + ".log");
  return rows;
}

void ExpectBandHolds(const std::vector<Row>& rows) {
  for (const Row& r : rows) {
    EXPECT_EQ(Number(r, "violations"), 0.0) << r.at("dataset");
    EXPECT_EQ(Number(r, "path_violations"), 0.0) << r.at("dataset");
  }
}

TEST(PaperConfigs, Fig3And8ShowSoftBreaksAndEveryHbpClass) {
  const std::vector<Row> rows = RunConfig("fig3_8_hbp");
  ASSERT_FALSE(rows.empty());
  double soft = 0, absolute = 0, compound = 0, long_line = 0, span = 0, hbps = 0;
  for (const Row& r : rows) {
    span += Number(r, "span_breaks");
    hbps += Number(r, "hbps");
    soft += Number(r, "soft_breaks");
    absolute += Number(r, "hbps_absolute");
    compound += Number(r, "hbps_compound");
    long_line += Number(r, "hbps_long_line");
  }
  EXPECT_GT(soft, 0);
  EXPECT_GT(absolute, 0);
  EXPECT_GT(compound, 0);
  EXPECT_GT(long_line, 0);
  // The span method's breaks are drawn beside them, and are fewer.
  EXPECT_GT(span, 0);
  EXPECT_LT(span, hbps);
}

TEST(PaperConfigs, Fig4SmoothsOneSubsectionAndItsSolversAgree) {
  const std::vector<Row> rows = RunConfig("fig4_smoothing_mu");
  ASSERT_EQ(rows.size(), 15u);  // 3 solvers x 5 mu
  std::map<std::string, double> exact_max;  // mu -> max displacement of the exact solver
  for (const Row& r : rows) {
    EXPECT_EQ(Number(r, "subsections"), 1.0);
    EXPECT_LT(Number(r, "max_constraint_violation"), 1e-8);
    if (r.at("preprocess.smoothing.method") == "exact") {
      exact_max[r.at("preprocess.smoothing.mu")] = Number(r, "max_displacement_mm");
    }
  }
  ASSERT_EQ(exact_max.size(), 5u);
  for (const Row& r : rows) {
    EXPECT_NEAR(Number(r, "max_displacement_mm"), exact_max[r.at("preprocess.smoothing.mu")], 1e-6)
        << r.at("preprocess.smoothing.method") << " mu " << r.at("preprocess.smoothing.mu");
  }
}

TEST(PaperConfigs, Fig5FitsOneSubsectionWithEveryFitterInBothMethods) {
  const std::vector<Row> rows = RunConfig("fig5_fit_after_smoothing");
  ASSERT_EQ(rows.size(), 16u);  // 2 methods x 4 fitters x smoothing on/off
  for (const Row& r : rows) {
    EXPECT_EQ(Number(r, "subsections"), 1.0) << r.at("method") << " " << r.at("fitter");
    EXPECT_EQ(Number(r, "polyline_subsections"), 0.0) << r.at("method") << " " << r.at("fitter");
  }
  ExpectBandHolds(rows);
}

TEST(PaperConfigs, Fig9And10BlendOnARealPartInBothMethods) {
  const std::vector<Row> rows = RunConfig("fig9_10_curvature");
  ASSERT_EQ(rows.size(), 2u);
  for (const Row& r : rows) EXPECT_GT(Number(r, "blends"), 0.0) << r.at("method");
  ExpectBandHolds(rows);
}

}  // namespace

#include "experiments/experiment_config.h"

#include <gtest/gtest.h>

#include "experiments/sweep_plan.h"

namespace tpfit {
namespace {

OptionSchema TestSchema() {
  OptionSchema s;
  s.Add({"tolerance_mm", OptionType::kDouble, 1e-6, 10.0, {}, "band half-width, mm"});
  s.Add({"smoothing.mu", OptionType::kDouble, 0.0, 1.0, {}, "shape weight"});
  s.Add({"smoothing.method", OptionType::kString, 0, 0, {"penalty", "augmented_lagrangian"}, ""});
  s.Add({"subsection.max_points", OptionType::kInt, 3, 1000, {}, "points"});
  return s;
}

ConfigVocabulary Vocabulary(const OptionSchema& schema) {
  ConfigVocabulary v;
  v.options = &schema;
  v.generators = {{"helix", {"radius_mm", "pitch_mm"}}};
  v.stages = {"fit", "preprocess"};
  v.figures = {"tradeoff"};
  return v;
}

Status Parse(const std::string& yaml, ExperimentConfig* config) {
  static const OptionSchema schema = TestSchema();
  return ParseExperimentConfig(yaml, "/tmp/exp.yaml", Vocabulary(schema), config);
}

TEST(ExperimentConfig, ParsesDatasetsOptionsAndAxes) {
  ExperimentConfig c;
  const Status s = Parse(R"(
name: demo
datasets:
  - generator: helix
    seed: 7
    params: {radius_mm: 5}
options:
  tolerance_mm: 0.01
  smoothing: {method: penalty}
sweep:
  axes:
    smoothing.mu: [0.2, 0.8]
    subsection.max_points: {from: 10, to: 30, step: 10}
)",
                         &c);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(c.datasets.size(), 1u);
  EXPECT_EQ(c.datasets[0].seed, 7u);
  EXPECT_EQ(std::get<std::string>(c.base_options.at("smoothing.method")), "penalty");
  ASSERT_EQ(c.axes.size(), 2u);
  EXPECT_EQ(c.axes[1].values.size(), 3u);
  const std::vector<SweepPoint> points = ExpandSweep(c);
  ASSERT_EQ(points.size(), 6u);
  // Last axis fastest; every point has the base options plus its axis values.
  EXPECT_EQ(std::get<std::int64_t>(points[1].options.at("subsection.max_points")), 20);
  EXPECT_DOUBLE_EQ(std::get<double>(points[3].options.at("smoothing.mu")), 0.8);
  EXPECT_EQ(points[0].options.count("tolerance_mm"), 1u);
}

TEST(ExperimentConfig, ZipModePairsAxesAndNeedsEqualLengths) {
  ExperimentConfig c;
  ASSERT_TRUE(Parse(R"(
name: z
datasets: [{generator: helix}]
sweep:
  mode: zip
  axes: {smoothing.mu: [0.1, 0.2], tolerance_mm: [0.01, 0.001]}
)",
                    &c)
                  .ok());
  EXPECT_EQ(ExpandSweep(c).size(), 2u);
  const Status bad = Parse(R"(
name: z
datasets: [{generator: helix}]
sweep:
  mode: zip
  axes: {smoothing.mu: [0.1, 0.2], tolerance_mm: [0.01]}
)",
                           &c);
  EXPECT_FALSE(bad.ok());
  EXPECT_NE(bad.message().find("equal length"), std::string::npos);
}

struct BadCase {
  const char* yaml;
  const char* expected;  // substring of the message
};

TEST(ExperimentConfig, RejectsInvalidConfigsNamingKeyAndPlace) {
  const BadCase cases[] = {
      {"name: a\ndatasets: [{generator: helix}]\noptions: {smoothing: {mux: 1}}\n",
       "/tmp/exp.yaml:3:23: unknown key 'smoothing.mux'"},
      {"name: a\ndatasets: [{generator: helix}]\noptions: {tolerance_mm: fast}\n",
       "'tolerance_mm' must be a number"},
      {"name: a\ndatasets: [{generator: helix}]\noptions: {smoothing: {mu: 1.5}}\n",
       "out of range [0, 1]"},
      {"name: a\ndatasets: [{file: no_such_file.nc}]\n", "dataset file 'no_such_file.nc' not found"},
      {"name: a\ndatasets: [{generator: spiral}]\n", "unknown generator 'spiral'"},
      {"name: a\ndatasets: []\n", "'datasets' must be a non-empty list"},
      {"name: a\ndatasets: [{generator: helix}]\nsweep: {axes: {smoothing.method: [exact]}}\n",
       "must be one of {penalty, augmented_lagrangian}"},
      {"name: a\ndatasets: [{generator: helix}]\nsweep: {axes: {subsection.max_points: [2.5]}}\n",
       "must be an integer"},
      {"name: a\ndatasets: [{generator: helix}]\nbogus: 1\n", "unknown key 'bogus'"},
      {"name: a\ndatasets: [{generator: helix}\n", "/tmp/exp.yaml:"},
      {"name: a b\ndatasets: [{generator: helix}]\n", "name may contain only"},
  };
  for (const BadCase& c : cases) {
    ExperimentConfig config;
    const Status s = Parse(c.yaml, &config);
    EXPECT_FALSE(s.ok()) << c.yaml;
    EXPECT_NE(s.message().find(c.expected), std::string::npos)
        << "message: " << s.message() << "\nexpected: " << c.expected;
  }
}

TEST(SweepPlan, HashDependsOnWhatRunsNotOnKeyOrder) {
  ExperimentConfig a, b;
  ASSERT_TRUE(Parse("name: a\ndatasets: [{generator: helix}]\n"
                    "options: {tolerance_mm: 0.01, smoothing: {mu: 0.5}}\n",
                    &a)
                  .ok());
  ASSERT_TRUE(Parse("name: b\ndatasets: [{generator: helix}]\n"
                    "options: {smoothing: {mu: 0.5}, tolerance_mm: 0.01}\n",
                    &b)
                  .ok());
  EXPECT_EQ(ExpandSweep(a)[0].hash, ExpandSweep(b)[0].hash);
  ASSERT_TRUE(Parse("name: b\ndatasets: [{generator: helix}]\n"
                    "options: {smoothing: {mu: 0.6}, tolerance_mm: 0.01}\n",
                    &b)
                  .ok());
  EXPECT_NE(ExpandSweep(a)[0].hash, ExpandSweep(b)[0].hash);
}

TEST(SweepPlan, ShardsPartitionThePoints) {
  Shard s;
  ASSERT_TRUE(ParseShard("2/3", &s).ok());
  EXPECT_FALSE(s.Contains(0));
  EXPECT_TRUE(s.Contains(1));
  EXPECT_TRUE(s.Contains(4));
  for (const char* bad : {"0/3", "4/3", "1/0", "x", "1/2/3"}) {
    EXPECT_FALSE(ParseShard(bad, &s).ok()) << bad;
  }
  for (std::size_t i = 0; i < 20; ++i) {
    int owners = 0;
    for (int k = 1; k <= 3; ++k) owners += Shard{k, 3}.Contains(i);
    EXPECT_EQ(owners, 1);
  }
}

}  // namespace
}  // namespace tpfit

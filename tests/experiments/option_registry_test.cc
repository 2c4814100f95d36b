// The option registry walked key by key: every key round-trips through
// --set, a YAML config and the fit.json dump; values outside a key's range
// are refused naming the key; range ends agree with IsValid; choices are the
// enum name functions; deprecated keys resolve to their struct paths.

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "experiments/fit_option_table.h"
#include "experiments/point_runner.h"
#include "pipeline/fitter_factory.h"

namespace tpfit {
namespace {

constexpr const char* kConfigPath = "/tmp/registry.yaml";

// A value of `b` other than its default, inside its range.
OptionValue OtherValue(const FitOptionBinding& b) {
  const OptionValue current = b.get(FitPipelineOptions());
  const OptionSpec& s = b.spec;
  switch (s.type) {
    case OptionType::kBool:
      return !std::get<bool>(current);
    case OptionType::kString: {
      for (const std::string& c : s.choices) {
        if (c != std::get<std::string>(current)) return c;
      }
      return current;  // a single choice (the fitter without OCC)
    }
    case OptionType::kInt: {
      const std::int64_t v = std::get<std::int64_t>(current);
      return v + 1 <= s.max_value ? v + 1 : v - 1;
    }
    case OptionType::kDouble: {
      const double v = std::get<double>(current);
      const double up = v == 0.0 ? 0.5 * std::min(1.0, s.max_value) : v * 1.25;
      return up < s.max_value ? up : 0.5 * (v + s.min_value);
    }
  }
  return current;
}

// A value inside the range at (or, when open, next to) one end.
double InsideEnd(const OptionSpec& s, bool low) {
  const double end = low ? s.min_value : s.max_value;
  const bool open = low ? s.min_exclusive : s.max_exclusive;
  if (!open) return end;
  const double step = std::max(std::abs(end), 1.0) * 1e-9;
  return low ? end + step : end - step;
}

bool IsNumeric(const OptionSpec& s) {
  return s.type == OptionType::kInt || s.type == OptionType::kDouble;
}

TEST(OptionRegistry, EveryKeyRoundTripsThroughSetYamlAndFitJson) {
  for (const FitOptionBinding& b : FitOptionBindings()) {
    SCOPED_TRACE(b.spec.key);
    const OptionValue value = OtherValue(b);
    const std::string text = OptionValueText(value);

    OptionMap from_set;
    ASSERT_TRUE(ParseOptionAssignments(b.spec.key + "=" + text, &from_set).ok());
    FitPipelineOptions via_set;
    ASSERT_TRUE(ApplyFitOptions(from_set, &via_set).ok());
    EXPECT_EQ(b.get(via_set), value);

    ExperimentConfig config;
    const std::string yaml =
        "name: r\ndatasets: [{generator: circle}]\noptions: {" + b.spec.key + ": " + text + "}\n";
    ASSERT_TRUE(ParseExperimentConfig(yaml, kConfigPath, SweepVocabulary(), &config).ok());
    FitPipelineOptions via_yaml;
    ASSERT_TRUE(ApplyFitOptions(config.base_options, &via_yaml).ok());
    EXPECT_EQ(b.get(via_yaml), value);

    // fit.json: the dump read back gives the value again.
    const YAML::Node json = YAML::Load(FitOptionsJson(via_set));
    ASSERT_TRUE(json[b.spec.key]) << "missing from the dump";
    OptionValue dumped;
    ASSERT_TRUE(ParseOptionValue(b.spec.key, json[b.spec.key].Scalar(), &dumped).ok());
    EXPECT_EQ(dumped, value);
  }
}

TEST(OptionRegistry, ValueOutsideTheRangeIsRefusedNamingTheKey) {
  for (const FitOptionBinding& b : FitOptionBindings()) {
    const OptionSpec& s = b.spec;
    if (!IsNumeric(s)) continue;
    SCOPED_TRACE(s.key);
    std::vector<double> outside = {s.min_exclusive ? s.min_value : s.min_value - 1.0};
    if (s.max_value < 1e300) outside.push_back(s.max_exclusive ? s.max_value : s.max_value + 1.0);
    for (double v : outside) {
      const std::string text = s.type == OptionType::kInt
                                   ? std::to_string(static_cast<std::int64_t>(v))
                                   : OptionValueText(v);
      OptionMap values;
      const Status set = ParseOptionAssignments(s.key + "=" + text, &values);
      EXPECT_FALSE(set.ok()) << text;
      EXPECT_NE(set.message().find("'" + s.key + "'"), std::string::npos) << set.message();
      ExperimentConfig config;
      const Status yaml = ParseExperimentConfig(
          "name: r\ndatasets: [{generator: circle}]\noptions: {" + s.key + ": " + text + "}\n",
          kConfigPath, SweepVocabulary(), &config);
      EXPECT_FALSE(yaml.ok()) << text;
      EXPECT_NE(yaml.message().find(std::string(kConfigPath) + ":3:"), std::string::npos)
          << yaml.message();
      EXPECT_NE(yaml.message().find("'" + s.key + "'"), std::string::npos) << yaml.message();
    }
  }
}

// Keys whose IsValid rule couples them to another key, so that one end of
// their range is valid only with that key moved too.
const std::set<std::string> kCoupledKeys = {
    "prefit.tolerance_share",             // + smoothing_share < 0.95
    "smoothing_share",                    // + prefit.tolerance_share < 0.95
    "preprocess.subsections.min_points",  // max_points >= 2 min_points - 1
    "preprocess.subsections.max_points",
    "preprocess.hbp.abs_angle_rad",  // > parallel_angle_rad
    "preprocess.hbp.parallel_angle_rad",
    "preprocess.smoothing.schedule.initial_weight",  // <= max_weight
    "preprocess.smoothing.schedule.max_weight",
    "blend.schedule.initial_weight",
    "blend.schedule.max_weight",
    "c2_fit.initial_control_points",  // <= max_control_points
    "c2_fit.max_control_points",
    "span.c2_fit.initial_control_points",
    "span.c2_fit.max_control_points",
};

TEST(OptionRegistry, RangeEndsAreValidOptions) {
  for (const FitOptionBinding& b : FitOptionBindings()) {
    const OptionSpec& s = b.spec;
    if (!IsNumeric(s) || kCoupledKeys.count(s.key) > 0) continue;
    SCOPED_TRACE(s.key);
    for (bool low : {true, false}) {
      FitPipelineOptions options;
      const double v = InsideEnd(s, low);
      const OptionValue value = s.type == OptionType::kInt
                                    ? OptionValue(static_cast<std::int64_t>(std::llround(v)))
                                    : OptionValue(v);
      OptionMap one;
      one[s.key] = value;
      ASSERT_TRUE(ApplyFitOptions(one, &options).ok()) << v;
      const Status valid = ValidateFitOptions(options);
      EXPECT_TRUE(valid.ok()) << v << ": " << valid.message();
    }
  }
}

TEST(OptionRegistry, CoupledRangeEndsAreValidWithTheirPartnerMoved) {
  FitPipelineOptions options;
  ASSERT_TRUE(ApplyFitOptions({{"preprocess.subsections.min_points", std::int64_t{100000}},
                               {"preprocess.subsections.max_points", std::int64_t{200000}},
                               {"smoothing_share", 0.01},
                               {"prefit.tolerance_share", 0.9},
                               {"c2_fit.initial_control_points", std::int64_t{1000000}},
                               {"c2_fit.max_control_points", std::int64_t{1000000}}},
                              &options)
                  .ok());
  EXPECT_TRUE(ValidateFitOptions(options).ok()) << ValidateFitOptions(options).message();
  // The coupled failure names the key of the struct path.
  ASSERT_TRUE(
      ApplyFitOptions({{"preprocess.subsections.max_points", std::int64_t{12}}}, &options).ok());
  const Status s = ValidateFitOptions(options);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("preprocess.subsections.max_points"), std::string::npos)
      << s.message();
}

TEST(OptionRegistry, ChoicesAreTheEnumNameFunctions) {
  const OptionSchema& schema = FitOptionSchema();
  const OptionSpec* blend = schema.Find("blend.constraint_method");
  ASSERT_NE(blend, nullptr);
  EXPECT_EQ(blend->choices,
            (std::vector<std::string>{
                BlendConstraintMethodName(BlendConstraintMethod::kPenalty),
                BlendConstraintMethodName(BlendConstraintMethod::kAugmentedLagrangian)}));
  // One spelling across stages: the smoothing and blend AL are both written so.
  const OptionSpec* smoothing = schema.Find("preprocess.smoothing.method");
  ASSERT_NE(smoothing, nullptr);
  EXPECT_NE(std::find(smoothing->choices.begin(), smoothing->choices.end(), blend->choices.back()),
            smoothing->choices.end());
  for (const std::string& c : smoothing->choices) {
    SmoothingMethod m;
    EXPECT_TRUE(ParseSmoothingMethod(c, &m)) << c;
  }
  ASSERT_NE(schema.Find("fitter"), nullptr);
  EXPECT_EQ(schema.Find("fitter")->choices, FitterNames());
}

TEST(OptionRegistry, OptionsTheStagesReadAreBound) {
  // Found unbound in issue 17: blend attempts, the penalty/AL schedules,
  // re-sampling flatness, knot insertion, linear solvers and tolerances.
  for (const char* key :
       {"threads", "blend.joint_weight", "blend.max_attempts", "blend.shrink_factor",
        "blend.schedule.initial_weight", "blend.schedule.growth",
        "blend.schedule.required_decrease", "preprocess.smoothing.schedule.initial_weight",
        "preprocess.smoothing.schedule.growth", "preprocess.smoothing.constraint_tolerance",
        "resample.flat_curvature_factor", "c2_fit.insertion", "c2_fit.fit.linear_solver",
        "prefit.fit.linear_solver", "c2_fit.fit.function_tolerance",
        "prefit.fit.gradient_tolerance", "prefit.max_refinements"}) {
    EXPECT_NE(FitOptionSchema().Find(key), nullptr) << key;
    EXPECT_FALSE(FitOptionSchema().IsAlias(key)) << key;
  }
}

TEST(OptionRegistry, DeprecatedKeysResolveToTheirStructPaths) {
  OptionMap values;
  ASSERT_TRUE(ParseOptionAssignments("smoothing.mu=0.5,blend.method=penalty", &values).ok());
  EXPECT_EQ(values.count("preprocess.smoothing.mu"), 1u);
  EXPECT_EQ(values.count("blend.constraint_method"), 1u);
  OptionMap twice;
  EXPECT_FALSE(ParseOptionAssignments("smoothing.mu=0.5,preprocess.smoothing.mu=0.6", &twice).ok());

  ExperimentConfig config;
  ASSERT_TRUE(ParseExperimentConfig(
                  "name: r\ndatasets: [{generator: circle}]\noptions: {subsection: {max_points: "
                  "40}}\nsweep: {axes: {fit.bend_weight: [0.1, 1]}}\n",
                  kConfigPath, SweepVocabulary(), &config)
                  .ok());
  EXPECT_EQ(config.base_options.count("preprocess.subsections.max_points"), 1u);
  ASSERT_EQ(config.axes.size(), 1u);
  EXPECT_EQ(config.axes[0].key, "c2_fit.fit.bend_weight");
  for (const auto& [alias, key] : DeprecatedFitOptionKeys()) {
    EXPECT_EQ(FitOptionSchema().Canonical(alias), key);
  }
}

TEST(SweepValidation, AnInvalidPointFailsBeforeAnyWorkAtItsConfigKey) {
  ExperimentConfig config;
  ASSERT_TRUE(ParseExperimentConfig("name: r\nstage: preprocess\ndatasets: [{generator: "
                                    "circle}]\nsweep:\n  axes:\n    "
                                    "preprocess.subsections.max_points: [12, 30]\n",
                                    kConfigPath, SweepVocabulary(), &config)
                  .ok());
  std::vector<SweepPoint> points = ExpandSweep(config);
  const Status s = ResolveSweepPoints(config, PointRunnerOptions(), &points);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.ExitCode(), 2);
  EXPECT_NE(s.message().find(std::string(kConfigPath) + ":6:5:"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("preprocess.subsections.max_points"), std::string::npos);
}

TEST(SweepValidation, EveryPointRecordsTheFullOptionSet) {
  ExperimentConfig config;
  ASSERT_TRUE(ParseExperimentConfig("name: r\ndatasets: [{generator: circle}]\nsweep: {axes: "
                                    "{tolerance_mm: [0.01, 0.02]}}\n",
                                    kConfigPath, SweepVocabulary(), &config)
                  .ok());
  std::vector<SweepPoint> points = ExpandSweep(config);
  PointRunnerOptions runner;
  runner.threads_per_point = 1;
  ASSERT_TRUE(ResolveSweepPoints(config, runner, &points).ok());
  ASSERT_EQ(points.size(), 2u);
  for (const SweepPoint& p : points) {
    const YAML::Node json = YAML::Load(p.full_options_json);
    EXPECT_EQ(json.size(), FitOptionBindings().size());
    EXPECT_EQ(json["threads"].as<int>(), 1);
  }
  EXPECT_EQ(YAML::Load(points[1].full_options_json)["tolerance_mm"].as<double>(), 0.02);
}

}  // namespace
}  // namespace tpfit

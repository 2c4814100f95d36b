#include "experiments/fit_option_table.h"

#include <cstdlib>
#include <sstream>

#include "base/json_writer.h"

namespace tpfit {
namespace {

// Binding helpers for the three field kinds.
// `field` is a generic lambda returning a reference to the member, used on
// const and non-const options alike.
template <typename F>
FitOptionBinding Double(const char* key, double lo, double hi, const char* doc, F field) {
  FitOptionBinding b;
  b.spec = {key, OptionType::kDouble, lo, hi, {}, doc};
  b.get = [field](const FitPipelineOptions& o) {
    return OptionValue(field(o));
  };
  b.set = [field](const OptionValue& v, FitPipelineOptions* o) {
    field(*o) = std::holds_alternative<double>(v) ? std::get<double>(v)
                                                  : static_cast<double>(std::get<std::int64_t>(v));
  };
  return b;
}

template <typename F>
FitOptionBinding Int(const char* key, double lo, double hi, const char* doc, F field) {
  FitOptionBinding b;
  b.spec = {key, OptionType::kInt, lo, hi, {}, doc};
  b.get = [field](const FitPipelineOptions& o) {
    return OptionValue(static_cast<std::int64_t>(field(o)));
  };
  b.set = [field](const OptionValue& v, FitPipelineOptions* o) {
    field(*o) = static_cast<int>(std::get<std::int64_t>(v));
  };
  return b;
}

template <typename F>
FitOptionBinding Bool(const char* key, const char* doc, F field) {
  FitOptionBinding b;
  b.spec = {key, OptionType::kBool, 0, 0, {}, doc};
  b.get = [field](const FitPipelineOptions& o) {
    return OptionValue(field(o));
  };
  b.set = [field](const OptionValue& v, FitPipelineOptions* o) { field(*o) = std::get<bool>(v); };
  return b;
}

// A string option backed by an enum: `names[i]` <-> `values[i]`.
template <typename E, typename F>
FitOptionBinding Choice(const char* key, const char* doc, std::vector<std::string> names,
                        std::vector<E> values, F field) {
  FitOptionBinding b;
  b.spec = {key, OptionType::kString, 0, 0, names, doc};
  b.get = [=](const FitPipelineOptions& o) {
    const E e = field(o);
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (values[i] == e) return OptionValue(names[i]);
    }
    return OptionValue(std::string("?"));
  };
  b.set = [=](const OptionValue& v, FitPipelineOptions* o) {
    const std::string& s = std::get<std::string>(v);
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (names[i] == s) field(*o) = values[i];
    }
  };
  return b;
}

#define FIELD(path) [](auto& o) -> auto& { return o.path; }

std::vector<FitOptionBinding> MakeBindings() {
  std::vector<FitOptionBinding> t;
  t.push_back(Double("tolerance_mm", 1e-6, 100.0, "tolerance band half-width (mm)",
                     FIELD(tolerance_mm)));
  t.push_back(Choice<FitMethod>("pipeline.method",
                                "paper: the published pipeline (subsections, smoothing, pre-fit, "
                                "blends); span: spans between real corners fitted whole",
                                {"paper", "span"}, {FitMethod::kPaper, FitMethod::kSpan},
                                FIELD(method)));
  t.push_back(Double("corners.abs_angle_rad", 0.01, 3.1,
                     "span method: turning angle above which a vertex may be a corner (rad)",
                     FIELD(span.corners.abs_angle_rad)));
  t.push_back(Double("corners.baseline_tolerances", 0.0, 1e4,
                     "span method: length of the wide corner test's chords (tolerances)",
                     FIELD(span.corners.baseline_tolerances)));
  t.push_back(Double("corners.wide_angle_fraction", 0.01, 1.0,
                     "span method: wide turning angle needed, fraction of abs_angle_rad",
                     FIELD(span.corners.wide_angle_fraction)));
  t.push_back(Double("span.bend_weight", 0.0, 1e6,
                     "span method: C2 bend energy weight (dimensionless, similarity scaling)",
                     FIELD(span.c2_fit.fit.bend_weight)));
  t.push_back(Double("span.stretch_weight", 0.0, 1e6,
                     "span method: C2 stretch energy weight (dimensionless, similarity scaling)",
                     FIELD(span.c2_fit.fit.stretch_weight)));
  t.push_back(Double("span.torsion_weight", 0.0, 1e6,
                     "span method: C2 torsion(-proxy) weight (dimensionless, similarity scaling)",
                     FIELD(span.c2_fit.fit.torsion_weight)));
  t.push_back(Double("span.initial_control_points_per_point", 0.0, 1.0,
                     "span method: control points per data point of the first knot vector",
                     FIELD(span.c2_fit.initial_control_points_per_point)));
  t.push_back(Bool("span.warm_start_parameters",
                   "span method: each knot vector starts from the re-projected parameters",
                   FIELD(span.c2_fit.warm_start_parameters)));
  t.push_back(Choice<KnotInsertion>("span.knot_insertion", "span method: where knots go",
                                    {"span_midpoint", "worst_point"},
                                    {KnotInsertion::kSpanMidpoint, KnotInsertion::kWorstPoint},
                                    FIELD(span.c2_fit.insertion)));
  t.push_back(Choice<KnotStrategy>("span.knots", "span method: knot vector strategy",
                                   {"uniform", "averaging", "adaptive"},
                                   {KnotStrategy::kUniform, KnotStrategy::kAveraging,
                                    KnotStrategy::kAdaptive},
                                   FIELD(span.c2_fit.knot_strategy)));
  t.push_back(Int("span.max_splits", 0, 30, "span method: halvings of a span whose fit misses",
                  FIELD(span.max_splits)));
  t.push_back(Double("band.long_segment_factor", 0.0, 1e3,
                     "samples on segments longer than this x the median segment; 0: none",
                     FIELD(band.long_segment_factor)));
  t.push_back(Int("band.max_refinements", 0, 20,
                  "re-fits with more samples where a curve leaves the band",
                  FIELD(band.max_refinements)));
  t.push_back(Double("chord_share", 0.01, 0.9, "share of the tolerance for output chords",
                     FIELD(chord_share)));
  t.push_back(Double("smoothing_share", 0.01, 0.9,
                     "share of the fit tolerance point smoothing may move a point",
                     FIELD(smoothing_share)));
  t.push_back(Double("prefit.tolerance_share", 0.01, 0.9,
                     "share of the fit tolerance B-Spline0 may leave the smoothed points",
                     FIELD(prefit.tolerance_share)));
  {
    FitOptionBinding b;
    b.spec = {"fitter", OptionType::kString, 0, 0, {"ceres", "occ-bsc", "occ-p2b", "occ-var"},
              "C2-stage fitter"};
    b.get = [](const FitPipelineOptions& o) { return OptionValue(o.fitter); };
    b.set = [](const OptionValue& v, FitPipelineOptions* o) { o->fitter = std::get<std::string>(v); };
    t.push_back(b);
  }
  t.push_back(Double("hbp.merge_distance_mm", 0.0, 10.0, "point reduction distance (mm)",
                     FIELD(preprocess.hbp.merge_distance_mm)));
  t.push_back(Double("hbp.collinear_tolerance_mm", 0.0, 10.0,
                     "polyline simplification tolerance (mm)",
                     FIELD(preprocess.hbp.collinear_tolerance_mm)));
  t.push_back(Double("hbp.long_line_mm", 0.0, 1e6, "isLongDis segment length (mm)",
                     FIELD(preprocess.hbp.long_line_mm)));
  t.push_back(Double("hbp.abs_angle_rad", 0.0, 3.15, "isAbsHBP turning angle (rad)",
                     FIELD(preprocess.hbp.abs_angle_rad)));
  t.push_back(Double("hbp.parallel_angle_rad", 0.0, 3.15, "isParallel turning angle (rad)",
                     FIELD(preprocess.hbp.parallel_angle_rad)));
  t.push_back(Double("hbp.uneven_ratio", 1.0, 1e6, "isUneven segment length ratio",
                     FIELD(preprocess.hbp.uneven_ratio)));
  t.push_back(Int("subsection.min_points", 2, 100000, "least points per subsection",
                  FIELD(preprocess.subsections.min_points)));
  t.push_back(Int("subsection.max_points", 3, 100000, "most points per subsection",
                  FIELD(preprocess.subsections.max_points)));
  t.push_back(Bool("smoothing.enabled", "point smoothing on/off", FIELD(preprocess.smoothing.enabled)));
  t.push_back(Choice<SmoothingMethod>(
      "smoothing.method", "constraint solver", {"penalty", "augmented_lagrangian", "exact"},
      {SmoothingMethod::kPenalty, SmoothingMethod::kAugmentedLagrangian, SmoothingMethod::kExact},
      FIELD(preprocess.smoothing.method)));
  t.push_back(Choice<SmoothingForm>("smoothing.form", "objective form", {"convex", "literal"},
                                    {SmoothingForm::kConvex, SmoothingForm::kLiteral},
                                    FIELD(preprocess.smoothing.form)));
  t.push_back(Double("smoothing.mu", 0.0, 1.0, "shape-preservation weight mu",
                     FIELD(preprocess.smoothing.mu)));
  t.push_back(Double("smoothing.stretch_weight", 0.0, 1e6, "stretch term factor",
                     FIELD(preprocess.smoothing.stretch_weight)));
  t.push_back(Double("smoothing.shape_weight", 0.0, 1e6, "shape term factor",
                     FIELD(preprocess.smoothing.shape_weight)));
  t.push_back(Bool("smoothing.constrain_spread", "centroid-spread constraint on/off",
                   FIELD(preprocess.smoothing.constrain_spread)));
  t.push_back(Bool("prefit.enabled", "C1 pre-fit B-Spline0 on/off", FIELD(prefit.enabled)));
  t.push_back(Double("prefit.control_points_per_point", 0.01, 1.0,
                     "pre-fit control points per data point",
                     FIELD(prefit.control_points_per_point)));
  t.push_back(Double("prefit.stretch_weight", 0.0, 1e6, "pre-fit stretch energy weight",
                     FIELD(prefit.fit.stretch_weight)));
  t.push_back(Double("prefit.bend_weight", 0.0, 1e6, "pre-fit bend energy weight",
                     FIELD(prefit.fit.bend_weight)));
  t.push_back(Double("prefit.torsion_weight", 0.0, 1e6, "pre-fit torsion(-proxy) energy weight",
                     FIELD(prefit.fit.torsion_weight)));
  t.push_back(Int("prefit.foot_point_rounds", 0, 100,
                  "pre-fit: re-projection + refit rounds per attempt",
                  FIELD(prefit.fit.foot_point_rounds)));
  t.push_back(Double("prefit.min_round_improvement", 0.0, 0.99,
                     "pre-fit: end the rounds when one lowers the largest residual by less "
                     "than this fraction",
                     FIELD(prefit.fit.min_round_improvement)));
  t.push_back(Double("resample.samples_per_point", 0.05, 20.0, "samples per data point",
                     FIELD(resample.samples_per_point)));
  t.push_back(Int("resample.min_samples", 4, 100000, "least samples per subsection",
                  FIELD(resample.min_samples)));
  t.push_back(Double("fit.stretch_weight", 0.0, 1e6, "C2 fit stretch energy weight",
                     FIELD(c2_fit.fit.stretch_weight)));
  t.push_back(Double("fit.bend_weight", 0.0, 1e6, "C2 fit bend energy weight",
                     FIELD(c2_fit.fit.bend_weight)));
  t.push_back(Double("fit.torsion_weight", 0.0, 1e6, "C2 fit torsion(-proxy) energy weight",
                     FIELD(c2_fit.fit.torsion_weight)));
  t.push_back(Choice<KnotStrategy>("fit.knots", "knot vector strategy",
                                   {"uniform", "averaging", "adaptive"},
                                   {KnotStrategy::kUniform, KnotStrategy::kAveraging,
                                    KnotStrategy::kAdaptive},
                                   FIELD(c2_fit.knot_strategy)));
  t.push_back(Choice<FootPointMode>("fit.foot_points", "foot-point parameters",
                                    {"alternating", "free"},
                                    {FootPointMode::kAlternating, FootPointMode::kFreeParameters},
                                    FIELD(c2_fit.fit.foot_point_mode)));
  t.push_back(Int("fit.foot_point_rounds", 0, 100,
                  "C2 fit: re-projection + refit rounds per knot vector",
                  FIELD(c2_fit.fit.foot_point_rounds)));
  t.push_back(Double("fit.min_round_improvement", 0.0, 0.99,
                     "C2 fit: end the rounds when one lowers the largest residual by less "
                     "than this fraction",
                     FIELD(c2_fit.fit.min_round_improvement)));
  t.push_back(Int("fit.max_control_points", 4, 100000, "control point cap per subsection",
                  FIELD(c2_fit.max_control_points)));
  t.push_back(Int("soft_break_tangent_window", 0, 1000,
                  "points on either side for the soft-break tangent; 0: none",
                  FIELD(soft_break_tangent_window)));
  t.push_back(Bool("blend.enabled", "G2 blending at soft breaks on/off", FIELD(blend_enabled)));
  t.push_back(Choice<BlendConstraintMethod>(
      "blend.method", "curvature-vector constraint", {"penalty", "augmented_lagrangian"},
      {BlendConstraintMethod::kPenalty, BlendConstraintMethod::kAugmentedLagrangian},
      FIELD(blend.constraint_method)));
  t.push_back(Int("blend.num_spans", 2, 64, "spans of a blending cubic", FIELD(blend.num_spans)));
  t.push_back(Double("blend.bend_weight", 0.0, 1e6, "blend fairing weight",
                     FIELD(blend.bend_weight)));
  return t;
}

#undef FIELD

}  // namespace

const std::vector<FitOptionBinding>& FitOptionBindings() {
  static const std::vector<FitOptionBinding> table = MakeBindings();
  return table;
}

OptionSchema FitOptionSchema() {
  OptionSchema schema;
  for (const FitOptionBinding& b : FitOptionBindings()) schema.Add(b.spec);
  return schema;
}

Status ApplyFitOptions(const OptionMap& values, FitPipelineOptions* options) {
  static const OptionSchema schema = FitOptionSchema();
  for (const auto& [key, value] : values) {
    std::string why;
    if (!schema.Check(key, value, &why)) return Status::InvalidInput(why);
    for (const FitOptionBinding& b : FitOptionBindings()) {
      if (b.spec.key == key) b.set(value, options);
    }
  }
  std::string why;
  if (!options->IsValid(&why)) return Status::InvalidInput("invalid options: " + why);
  return Status::Ok();
}

Status ParseOptionAssignments(const std::string& text, OptionMap* values) {
  static const OptionSchema schema = FitOptionSchema();
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (item.empty()) continue;
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos) {
      return Status::InvalidInput("--set expects key=value, got '" + item + "'");
    }
    const std::string key = item.substr(0, eq);
    const std::string text_value = item.substr(eq + 1);
    const OptionSpec* spec = schema.Find(key);
    if (spec == nullptr) return Status::InvalidInput("--set: unknown key '" + key + "'");
    OptionValue value = text_value;
    char* end = nullptr;
    switch (spec->type) {
      case OptionType::kBool:
        if (text_value != "true" && text_value != "false") {
          return Status::InvalidInput("--set: '" + key + "' must be true or false");
        }
        value = text_value == "true";
        break;
      case OptionType::kInt: {
        const long long v = std::strtoll(text_value.c_str(), &end, 10);
        if (end == text_value.c_str() || *end != '\0') {
          return Status::InvalidInput("--set: '" + key + "' must be an integer");
        }
        value = static_cast<std::int64_t>(v);
        break;
      }
      case OptionType::kDouble: {
        const double v = std::strtod(text_value.c_str(), &end);
        if (end == text_value.c_str() || *end != '\0') {
          return Status::InvalidInput("--set: '" + key + "' must be a number");
        }
        value = v;
        break;
      }
      case OptionType::kString:
        break;
    }
    std::string why;
    if (!schema.Check(key, value, &why)) return Status::InvalidInput("--set: " + why);
    (*values)[key] = value;
  }
  return Status::Ok();
}

std::string FitOptionsJson(const FitPipelineOptions& options) {
  JsonWriter w;
  w.BeginObject();
  for (const FitOptionBinding& b : FitOptionBindings()) {
    w.Key(b.spec.key);
    std::visit([&w](const auto& x) { w.Value(x); }, b.get(options));
  }
  w.EndObject();
  return w.str();
}

}  // namespace tpfit

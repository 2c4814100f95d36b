#include "pipeline/compare_run.h"

#include <glog/logging.h>

#include <algorithm>
#include <chrono>
#include <mutex>
#include <set>

#include "base/parallel_for.h"
#include "pipeline/fit_output.h"
#include "pipeline/fitter_factory.h"
#include "pipeline/program_evaluation.h"
#include "pipeline/run_fit.h"

namespace tpfit {
namespace {

double SecondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Forwards to a method's fitter and records every call whose result the
// pipeline cannot use (not usable, or not a cubic: the pipeline's stages and
// output dialects take cubic pieces only), with its message. Thread-safe:
// FitSpan calls it from several workers.
class FailureRecordingFitter : public CurveFitter {
 public:
  explicit FailureRecordingFitter(const CurveFitter& inner) : inner_(inner) {}
  std::string Name() const override { return inner_.Name(); }
  FitResult Fit(const FitRequest& request) const override {
    FitResult r = inner_.Fit(request);
    std::string failure;
    if (!r.usable) {
      failure = r.message.empty() ? "not usable (no message)" : r.message;
    } else if (r.curve.degree < 2) {
      failure = "degree " + std::to_string(r.curve.degree) +
                " curve, the pipeline takes splines of degree 2 and up";
    }
    if (!failure.empty()) {
      std::lock_guard<std::mutex> lock(mutex_);
      ++failed_calls_;
      messages_.insert(failure);
    }
    return r;
  }
  std::size_t failed_calls() const { return failed_calls_; }
  std::vector<std::string> messages() const { return {messages_.begin(), messages_.end()}; }

 private:
  const CurveFitter& inner_;
  mutable std::mutex mutex_;
  mutable std::size_t failed_calls_ = 0;
  mutable std::set<std::string> messages_;
};

// Fits every span of the compared runs with `fitter`, reusing the plans.
ToolPathFitResult FitPlannedRuns(const ToolPath& toolpath, const std::vector<std::size_t>& runs,
                                 const std::vector<RunPlan>& plans,
                                 const FitPipelineOptions& options, const CurveFitter& fitter) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<std::pair<std::size_t, std::size_t>> items;  // (compared run k, span)
  for (std::size_t k = 0; k < runs.size(); ++k) {
    for (std::size_t s = 0; s < plans[k].spans.size(); ++s) items.push_back({k, s});
  }
  std::vector<std::vector<SpanFitResult>> spans(runs.size());
  for (std::size_t k = 0; k < runs.size(); ++k) spans[k].resize(plans[k].spans.size());
  ParallelFor(items.size(), options.threads, [&](std::size_t i) {
    const auto [k, s] = items[i];
    spans[k][s] = FitSpan(toolpath.runs[runs[k]], plans[k], s, options, fitter);
  });
  ToolPathFitResult result;
  result.runs.resize(runs.size());
  for (std::size_t k = 0; k < runs.size(); ++k) {
    result.runs[k] = AssembleRun(toolpath.runs[runs[k]], plans[k], std::move(spans[k]));
    AccumulateStats(result.runs[k].stats, &result.totals);
  }
  result.seconds = SecondsSince(t0);
  return result;
}

// The input side of every method's evaluation: the compared runs alone, in
// order (each method's fit.runs matches them), as `tpfit fit` judges them.
struct ComparedInput {
  ToolPath runs;
  std::vector<std::vector<std::size_t>> corners;  // InputShapeCorners
  PathEvaluation evaluation;
};

// The independent certificate and the evaluation of one method's fit, at the
// input's stations with the input's C2 bars (`tpfit fit`'s output side).
Status CertifyAndEvaluate(const Program& program, const std::vector<std::size_t>& runs,
                          const ComparedInput& input, const FitPipelineOptions& options,
                          MethodComparison* m) {
  // The g1 output at the decimals `tpfit fit` uses by default.
  const int decimals = program.units == LengthUnits::kInch ? 6 : 4;
  SplineDialectOptions dialect;
  if (Status s = MakeDialectOptions(program, options, SplineDialect::kG1, decimals, &dialect); !s.ok()) {
    return s;
  }
  m->check = ToleranceCheck{options.tolerance_mm};
  for (std::size_t k = 0; k < runs.size(); ++k) {
    RunOutput out;
    if (Status s = BuildRunOutput(program, runs[k], m->fit.runs[k], options, dialect, &out);
        !s.ok()) {
      return s;
    }
    MergeToleranceCheck(out.check, &m->check);
  }
  m->evaluation = EvaluateFittedOutput(input.runs, m->fit, std::vector<bool>(runs.size(), true),
                                       options, input.corners, input.evaluation);
  m->metrics = m->evaluation.total;
  return Status::Ok();
}

}  // namespace

bool CompareOptions::IsValid(std::string* why) const {
  if (repeats < 1) {
    *why = "repeats must be at least 1";
    return false;
  }
  if (min_run_moves < 1) {
    *why = "min_run_moves must be at least 1";
    return false;
  }
  return true;
}

double Median(std::vector<double> values) {
  CHECK(!values.empty());
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

Status MakeCompareMethods(const std::vector<std::string>& names,
                          const FitPipelineOptions& options,
                          std::vector<CompareMethod>* methods) {
  methods->clear();
  for (const std::string& name : names) {
    std::unique_ptr<CurveFitter> fitter = MakeFitter(name, options.C2FitOptions());
    if (fitter == nullptr) {
      std::string known;
      for (const std::string& n : FitterNames()) known += (known.empty() ? "" : ", ") + n;
      return Status::InvalidInput("unknown method '" + name + "' (built in: " + known + ")");
    }
    methods->push_back({name, std::shared_ptr<const CurveFitter>(std::move(fitter))});
  }
  if (methods->empty()) return Status::InvalidInput("no methods to compare");
  return Status::Ok();
}

Status RunComparison(const Program& program, const FitPipelineOptions& options,
                     const CompareOptions& compare_options,
                     const std::vector<CompareMethod>& methods, ComparisonResult* result) {
  std::string why;
  DCHECK(options.IsValid(&why)) << why;  // validated at the boundary
  DCHECK(compare_options.IsValid(&why)) << why;
  const ToolPath& toolpath = program.toolpath;
  *result = ComparisonResult();
  result->source_name = toolpath.source_name;
  result->runs_in_file = toolpath.runs.size();
  result->max_runs = compare_options.max_runs;
  result->fit_method = options.method;
  const std::size_t last = compare_options.max_runs > 0
                               ? std::min(compare_options.max_runs, toolpath.runs.size())
                               : toolpath.runs.size();
  for (std::size_t r = 0; r < last; ++r) {
    if (toolpath.runs[r].num_moves() >= static_cast<std::size_t>(compare_options.min_run_moves)) {
      result->compared_runs.push_back(r);
      result->input_points += toolpath.runs[r].points_mm.size();
    }
  }
  const std::vector<std::size_t>& runs = result->compared_runs;
  ComparedInput input;
  input.runs.source_name = toolpath.source_name;
  for (std::size_t r : runs) input.runs.runs.push_back(toolpath.runs[r]);
  input.corners = InputShapeCorners(input.runs, options.threads);
  input.evaluation =
      EvaluateToolPath(input.runs, options.EvaluationFor(), options.machine, &input.corners);

  // The one preprocessing every method shares.
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<RunPlan> plans(runs.size());
  ParallelFor(runs.size(), options.threads,
              [&](std::size_t k) { plans[k] = PlanRun(toolpath.runs[runs[k]], options); });
  result->preprocess_seconds = SecondsSince(t0);
  // The shared units: the paper's subsections, or the span method's spans
  // (which a method may halve further when its fit misses).
  for (const RunPlan& p : plans) {
    result->subsections +=
        p.method == FitMethod::kPaper ? p.pre.subsections.size() : p.spans.size();
  }

  for (const CompareMethod& method : methods) {
    CHECK(method.fitter != nullptr) << method.name;
    MethodComparison m;
    m.method = method.name;
    const FailureRecordingFitter fitter(*method.fitter);
    for (int rep = 0; rep < compare_options.repeats; ++rep) {
      m.fit = FitPlannedRuns(toolpath, runs, plans, options, fitter);
      m.fit_seconds.push_back(m.fit.seconds);
      // Same subsections for every method and repeat: the plans are shared,
      // and assembly reports the subsection count of the plan it used.
      if (options.method == FitMethod::kPaper) {
        CHECK_EQ(m.fit.totals.subsections, result->subsections) << method.name;
      }
    }
    m.median_fit_seconds = Median(m.fit_seconds);
    // A failing call repeats identically in every repeat; count one repeat.
    m.failed_fit_calls = fitter.failed_calls() / compare_options.repeats;
    m.failure_messages = fitter.messages();
    if (Status s = CertifyAndEvaluate(program, runs, input, options, &m); !s.ok()) return s;
    result->methods.push_back(std::move(m));
  }
  result->input_evaluation = std::move(input.evaluation);
  return Status::Ok();
}

}  // namespace tpfit

// tpfit compare FILE --tolerance MM --methods ceres,occ-bsc,occ-var,occ-p2b
//               [--out DIR] [--repeats N] [--max_runs N] [--set key=value,...]
// Every method on the same subsections of one shared preprocessing, with the
// same output building, tolerance certificate and evaluation; one table row
// per method (pipeline/compare_run.h, pipeline/compare_table.h).

#include <cmath>
#include <iostream>
#include <sstream>

#include "apps/command_registry.h"
#include "apps/common_flags.h"
#include "apps/option_flags.h"
#include "base/atomic_file.h"
#include "base/plot_runner.h"
#include "evaluation/evaluation_writer.h"
#include "experiments/fit_option_table.h"
#include "io/gcode_reader.h"
#include "pipeline/compare_run.h"
#include "pipeline/compare_table.h"

DEFINE_string(methods, "ceres,occ-bsc,occ-var,occ-p2b",
              "compare: comma-separated C2-stage fitters to compare");
DEFINE_int32(repeats, 3, "compare: fit repeats per method; the table gives the median time");
DEFINE_int32(max_runs, 0, "compare: compare only the first N G1 runs of the file (0: all)");
DECLARE_string(set);  // apps/option_flags.cc
DECLARE_int32(min_run_moves);

namespace tpfit::apps {
namespace {

constexpr const char* kVerb = "compare";

int Fail(const Status& s) { return apps::Fail(kVerb, s); }

std::vector<std::string> SplitCommas(const std::string& text) {
  std::vector<std::string> parts;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    if (!item.empty()) parts.push_back(item);
  }
  return parts;
}

std::string CommandLine(const std::string& input, double tolerance_mm) {
  std::ostringstream c;
  c << "tpfit compare " << input;
  // The tolerance once: as --tolerance unless --set gives it.
  if (FLAGS_set.find("tolerance_mm=") == std::string::npos) c << " --tolerance " << tolerance_mm;
  c << " --methods " << FLAGS_methods << " --repeats " << FLAGS_repeats;
  if (FLAGS_max_runs > 0) c << " --max_runs " << FLAGS_max_runs;
  if (!FLAGS_set.empty()) c << " --set " << FLAGS_set;
  return c.str();
}

Status WriteOutputs(const ComparisonResult& result, const std::string& markdown,
                    const std::string& directory) {
  if (Status s = MakeDirectories(directory); !s.ok()) return s;
  if (Status s = WriteFileAtomically(directory + "/comparison.csv", ComparisonCsv(result));
      !s.ok()) {
    return s;
  }
  if (Status s = WriteFileAtomically(directory + "/comparison.md", markdown); !s.ok()) return s;
  std::vector<std::string> plot_args = {directory + "/compare"};
  // The compared runs as G01, evaluated as every method is judged against.
  if (Status s = WriteEvaluationOutputs(result.input_evaluation, directory + "/input"); !s.ok()) {
    return s;
  }
  plot_args.push_back("input=" + directory + "/input/points.csv");
  for (const MethodComparison& m : result.methods) {
    if (Status s = WriteEvaluationOutputs(m.evaluation, directory + "/" + m.method); !s.ok()) {
      return s;
    }
    plot_args.push_back(m.method + "=" + directory + "/" + m.method + "/points.csv");
  }
  if (!FLAGS_figures) return Status::Ok();
  return RunPlotScript(std::string(TPFIT_SCRIPTS_DIR) + "/plot_compare.py", plot_args);
}

int RunCompare(const std::vector<std::string>& args) {
  if (args.size() != 1) return UsageError(kVerb, "expected exactly one input FILE");
  const std::string input = args[0];
  FitPipelineOptions options;
  if (Status s = FitOptionsFromFlags(FitFlagSpellings(), &options); !s.ok()) {
    return UsageError(kVerb, s.message());
  }
  CompareOptions compare;
  compare.repeats = FLAGS_repeats;
  compare.max_runs = FLAGS_max_runs > 0 ? static_cast<std::size_t>(FLAGS_max_runs) : 0;
  compare.min_run_moves = FLAGS_min_run_moves;
  if (std::string why; !compare.IsValid(&why)) return UsageError(kVerb, "--" + why);
  std::vector<CompareMethod> methods;
  if (Status s = MakeCompareMethods(SplitCommas(FLAGS_methods), options, &methods); !s.ok()) {
    return UsageError(kVerb, s.message());
  }

  Program program;
  if (Status s = ReadProgramFile(input, &program); !s.ok()) return Fail(s);
  std::cerr << "tpfit compare: " << input << ": " << program.toolpath.runs.size()
            << " G1 runs, " << methods.size() << " methods x " << compare.repeats
            << " repeats\n";
  ComparisonResult result;
  if (Status s = RunComparison(program, options, compare, methods, &result); !s.ok()) {
    return Fail(s);
  }
  const std::string markdown =
      ComparisonMarkdown(result, options.tolerance_mm, CommandLine(input, options.tolerance_mm));
  if (FLAGS_out.empty()) {
    std::cout << markdown;
    return 0;
  }
  if (Status s = WriteOutputs(result, markdown, FLAGS_out); !s.ok()) return Fail(s);
  std::cerr << "tpfit compare: wrote " << FLAGS_out << "/comparison.{md,csv}\n";
  return 0;
}

TPFIT_REGISTER_COMMAND({"compare",
                        "tpfit compare FILE --tolerance MM [--methods ceres,occ-bsc,occ-var,"
                        "occ-p2b] [--out DIR] [--repeats N] [--max_runs N] [--set key=value,...]",
                        "fit with every method on the same subsections; one table row each",
                        RunCompare});

}  // namespace
}  // namespace tpfit::apps

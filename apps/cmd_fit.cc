// tpfit fit FILE --tolerance MM -o OUT [--out DIR] [--dialect NAME] ...
// The main job: the whole pipeline of the paper on a G-code file, writing
// the fitted program (atomically, with the tolerance certificate in its
// header) and, with --out, the report, splines, evaluations and figures.

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "apps/command_registry.h"
#include "apps/common_flags.h"
#include "apps/fit_artifacts.h"
#include "apps/option_flags.h"
#include "base/atomic_file.h"
#include "base/output_target.h"
#include "evaluation/tolerance_estimate.h"
#include "experiments/fit_option_table.h"
#include "io/gcode_reader.h"
#include "io/gcode_writer.h"
#include "pipeline/fit_output.h"
#include "pipeline/fit_report.h"
#include "pipeline/fit_toolpath.h"
#include "pipeline/streaming_fit.h"

DEFINE_string(o, "", "fit: the fitted G-code file to write");
DEFINE_string(dialect, "g1",
              "fit: output dialect: g1 | sinumerik | sinumerik_poly | fanuc | linuxcnc");
DEFINE_int32(decimals, -1, "fit: coordinate decimals; -1: 4 for mm programs, 6 for inch");
DEFINE_bool(allow_violations, false,
            "fit: write the output even when points lie outside the tolerance (marked)");
DEFINE_int32(min_run_moves, 3, "fit, compare: G1 runs with fewer moves pass through unchanged");
DEFINE_bool(keep_longer_runs_as_input, true,
            "fit, spline dialects: a run whose output would have more motion blocks than its G1 "
            "moves passes through unchanged");
DEFINE_bool(strict, false,
            "fit: refuse an input without a program end (M2, M30 or a closing %), which may "
            "be truncated; without it that is a note");
DEFINE_bool(force, false, "fit: replace a read-only -o file");
DEFINE_bool(fanuc_ai_contour, true,
            "fit: fanuc dialect: each NURBS group between G05.1 Q1 and G05.1 Q0 (AI contour "
            "control, which many Fanuc controls need for G06.2); false writes G06.2 alone");
DEFINE_bool(block_delete, false,
            "fit: the controller's block delete switch: true skips '/' blocks (rs274 -b), "
            "false executes them; the fit is certified under this assumption");
DEFINE_bool(estimate_tolerance, false,
            "fit: print the CAM chordal tolerance estimated from the G01 points and the "
            "suggested fit tolerance (twice it: under the two-sided band a tolerance below it "
            "leaves no room to smooth), then exit without fitting");

namespace tpfit::apps {
namespace {

constexpr const char* kVerb = "fit";

int Fail(const Status& s) { return apps::Fail(kVerb, s); }

// The certificate as comment lines for the output's header; Sinumerik
// comments are `;` to the end of the line, the others `( )`.
std::vector<std::string> HeaderComments(const FitReportInput& r, SplineDialect dialect) {
  const bool semicolon =
      dialect == SplineDialect::kSinumerik || dialect == SplineDialect::kSinumerikPoly;
  const char* open = semicolon ? "; " : "(";
  const char* close = semicolon ? "" : ")";
  char buf[600];
  std::snprintf(buf, sizeof(buf),
                "%stpfit %s fit: tolerance %.6g mm both ways, dialect %s, %zu points checked, max "
                "deviation %.6g mm, mean %.6g mm, violations %zu; output path to input polyline: "
                "%zu curves checked, max %.6g mm, violations %zu%s",
                open, r.software_version.c_str(), r.tolerance_mm, r.dialect.c_str(),
                r.total_check.points_checked, r.total_check.max_deviation_mm,
                r.total_check.mean_deviation_mm, r.total_check.violations,
                r.total_check.curves_checked, r.total_check.path_max_deviation_mm,
                r.total_check.path_violations, close);
  std::vector<std::string> lines = {buf};
  if (!r.total_check.passed()) {
    lines.push_back(std::string(open) +
                    "tpfit WARNING: output outside the tolerance band, written with "
                    "--allow-violations" + close);
  }
  return lines;
}

// Inserts the header lines at the top, after a leading '%' line and then a
// program number line `O1234 ...` if any (a '%' must stay the first line
// for interpreters that require it, and Fanuc controls want the O number
// first).
std::string InsertHeader(const std::string& text, const std::vector<std::string>& header,
                         const std::string& eol) {
  std::size_t at = 0;
  const auto skip_line_if = [&](auto starts) {
    if (at < text.size() && starts(text[at])) {
      const std::size_t nl = text.find('\n', at);
      at = nl == std::string::npos ? text.size() : nl + 1;
    }
  };
  skip_line_if([](char c) { return c == '%'; });
  skip_line_if([](char c) { return c == 'O' || c == 'o'; });
  std::string block;
  for (const std::string& h : header) block += h + eol;
  std::string out = text.substr(0, at);
  if (at == text.size() && at > 0 && text.back() != '\n') out += eol;
  return out + block + text.substr(at);
}

int RunFit(const std::vector<std::string>& args) {
  if (args.size() != 1) return UsageError(kVerb, "expected exactly one input FILE");
  if (FLAGS_o.empty() && !FLAGS_estimate_tolerance) {
    return UsageError(kVerb, "missing -o OUT (the fitted G-code file)");
  }
  const std::string input = args[0];
  if (!FLAGS_o.empty() && SameFile(FLAGS_o, input)) {
    return UsageError(kVerb, "-o must not be the input file");
  }
  if (!FLAGS_o.empty()) {  // before the work, not after it
    OutputTargetOptions target;
    target.force = FLAGS_force;
    if (Status s = CheckOutputTarget(FLAGS_o, target); !s.ok()) return Fail(s);
  }

  FitPipelineOptions options;
  if (Status s = FitOptionsFromFlags(FitFlagSpellings(), &options); !s.ok()) {
    return UsageError(kVerb, s.message());
  }
  WindowedFitOptions windowed;
  windowed.min_run_moves = FLAGS_min_run_moves;
  windowed.keep_input_when_output_longer = FLAGS_keep_longer_runs_as_input;
  if (std::string why; !windowed.IsValid(&why)) return UsageError(kVerb, "--" + why);
  SplineDialect dialect;
  if (Status s = ParseSplineDialect(FLAGS_dialect, &dialect); !s.ok()) {
    return UsageError(kVerb, s.message());
  }

  Program program;
  ReadOptions read_options;
  read_options.block_delete = FLAGS_block_delete;
  if (Status s = ReadProgramFile(input, &program, read_options); !s.ok()) return Fail(s);
  if (FLAGS_strict) {
    if (Status s = CheckProgramEnd(program); !s.ok()) return Fail(s);
  }
  for (const std::string& note : program.notes) std::cerr << "note: " << note << "\n";
  if (FLAGS_estimate_tolerance) {
    const ToleranceEstimate e = EstimateToleranceFromG01(program.toolpath);
    std::cout << input << ": estimated CAM tolerance " << e.estimated_tolerance_mm
              << " mm (95th percentile of segment sagittas at " << e.vertices_used
              << " smooth vertices); suggested --tolerance " << e.suggested_fit_tolerance_mm
              << " (the band is two-sided: the chords already sit up to the CAM tolerance "
                 "inside the curve they approximate, so a smooth path needs about twice it to "
                 "have room)\n";
    return 0;
  }
  if (const ToleranceEstimate e = EstimateToleranceFromG01(program.toolpath);
      e.vertices_used > 0 && options.tolerance_mm < e.estimated_tolerance_mm) {
    std::cerr << "tpfit fit: warning: --tolerance " << options.tolerance_mm
              << " mm is below the CAM system's own chordal tolerance, estimated at "
              << e.estimated_tolerance_mm
              << " mm: under the two-sided band the fit must hug the input polyline and has "
                 "little room to smooth (try --estimate_tolerance)\n";
  }
  const int decimals =
      FLAGS_decimals >= 0 ? FLAGS_decimals : (program.units == LengthUnits::kInch ? 6 : 4);
  SplineDialectOptions dialect_options;
  if (Status s = MakeDialectOptions(program, options, dialect, decimals, &dialect_options);
      !s.ok()) {
    return Fail(s);
  }
  dialect_options.fanuc_ai_contour = FLAGS_fanuc_ai_contour;
  // Dialects that print every cubic as a spline take no chord share.
  if (dialect == SplineDialect::kSinumerik || dialect == SplineDialect::kSinumerikPoly ||
      dialect == SplineDialect::kFanuc) {
    options.spline_output = true;
    options.printing_error_mm = 2.0 * SplinePrintingErrorMm(dialect, dialect_options.format);
    // The printing error depends on the file's units and the decimals.
    if (Status s = ValidateFitOptions(options); !s.ok()) return Fail(s);
  }

  const ToolPath& toolpath = program.toolpath;
  std::cerr << "tpfit fit: " << input << ": " << toolpath.runs.size() << " G1 runs, "
            << toolpath.TotalG1Moves() << " G1 moves\n";
  // Without --out nothing needs the fitted pieces once their lines are
  // written, so the program is fitted in bounded windows of runs (the fit's
  // memory stays bounded; the Program itself is read whole); the report and
  // the evaluation need every run's pieces, so --out uses one window.
  windowed.keep_run_fits = !FLAGS_out.empty();
  if (windowed.keep_run_fits) windowed.window_points = 0;
  WindowedFitResult windows;
  if (Status s = FitProgramInWindows(program, options, dialect_options, windowed, &windows,
                                     [](std::size_t done, std::size_t n) {
                                       std::cerr << "\r  fitted " << done << "/" << n
                                                 << " G1 points" << std::flush;
                                     });
      !s.ok()) {
    return Fail(s);
  }
  std::cerr << "\n";
  ToolPathFitResult fit;
  fit.runs = std::move(windows.run_fits);
  fit.totals = windows.totals;
  fit.seconds = windows.seconds;

  FitReportInput report;
  report.input_file = input;
  report.output_file = FLAGS_o;
  report.dialect = SplineDialectName(dialect);
  report.software_version = TPFIT_VERSION;
  report.options_json = FitOptionsJson(options);
  report.tolerance_mm = options.tolerance_mm;
  report.fit = &fit;
  report.violations_allowed = FLAGS_allow_violations;
  report.input_g1_moves = toolpath.TotalG1Moves();
  report.run_checks = std::move(windows.run_checks);
  report.run_replaced = std::move(windows.run_replaced);
  report.total_check = windows.total_check;
  report.output_lines = windows.output_lines;
  const RunLineReplacements replacements = std::move(windows.replacements);

  if (!report.total_check.passed() && !FLAGS_allow_violations) {
    // Points off the output are named by their block; a curve off the input
    // polyline by the first block of its run.
    const bool points = report.total_check.violations > 0;
    std::size_t worst_run = 0;
    const auto worst = [points](const ToleranceCheck& c) {
      return points ? c.max_deviation_mm : c.path_max_deviation_mm;
    };
    for (std::size_t r = 0; r < report.run_checks.size(); ++r) {
      if (worst(report.run_checks[r]) > worst(report.run_checks[worst_run])) worst_run = r;
    }
    const ToleranceCheck& w = report.run_checks[worst_run];
    const std::size_t block =
        toolpath.runs[worst_run].first_block +
        (points && w.worst_point > 0 ? w.worst_point - 1 : 0);
    const SourceLocation where{input, program.blocks[block].line, 1};
    const std::string what =
        points ? std::to_string(report.total_check.violations) + " points lie outside the "
               : std::to_string(report.total_check.path_violations) +
                     " output curves leave the ";
    return Fail(Status::Unreachable(
        where.ToString() + ": " + what + std::to_string(options.tolerance_mm) +
        " mm tolerance band (worst " + std::to_string(worst(w)) +
        " mm); nothing written (--allow_violations writes it anyway, marked)"));
  }

  std::string text;
  if (Status s = WriteProgramToString(program, replacements, &text); !s.ok()) return Fail(s);
  const std::string eol = program.dominant_line_ending == LineEnding::kCrLf ? "\r\n" : "\n";
  text = InsertHeader(text, HeaderComments(report, dialect), eol);
  if (!FLAGS_out.empty()) {
    if (Status s = WriteFitArtifacts(program, fit, options, &report, FLAGS_out, FLAGS_figures);
        !s.ok()) {
      return Fail(s);
    }
  }
  if (Status s = WriteFileAtomically(FLAGS_o, text); !s.ok()) return Fail(s);
  std::cerr << "tpfit fit: wrote " << FLAGS_o << ": " << fit.totals.control_points
            << " control points for " << fit.totals.input_points << " G1 points, max deviation "
            << report.total_check.max_deviation_mm << " mm, " << report.total_check.violations
            << " violations; output path to input polyline max "
            << report.total_check.path_max_deviation_mm << " mm, "
            << report.total_check.path_violations << " violations, " << fit.seconds << " s\n";
  return 0;
}

TPFIT_REGISTER_COMMAND({"fit",
                        "tpfit fit FILE --tolerance MM -o OUT [--out DIR] [--dialect g1|sinumerik|"
                        "sinumerik_poly|fanuc|linuxcnc] [--set key=value,...] [--allow_violations]",
                        "fit G1 runs with tolerance-banded cubic B-splines (the paper's pipeline)",
                        RunFit});

}  // namespace
}  // namespace tpfit::apps

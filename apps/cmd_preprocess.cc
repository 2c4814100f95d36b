// tpfit preprocess FILE --out DIR
// Preprocessing of paper section 2 on every G1 run of a G-code program: hard
// breaks, subsections and smoothed points. Writes DIR/points.csv (one row a
// reduced point), DIR/hbps.csv, DIR/subsections.csv, DIR/mu_sweep.csv (one
// subsection smoothed at several mu), DIR/summary.json (configuration and
// statistics), and the figures DIR/preprocess_path.{png,svg} and
// DIR/preprocess_mu.{png,svg} (scripts/plot_preprocess.py).

#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "apps/command_registry.h"
#include "apps/common_flags.h"
#include "apps/option_flags.h"
#include "base/atomic_file.h"
#include "base/json_writer.h"
#include "base/plot_runner.h"
#include "experiments/fit_option_table.h"
#include "io/gcode_reader.h"
#include "pipeline/preprocess.h"
#include "solvers/smoothing_problem.h"

DEFINE_string(smoothing_method, "exact",
              "preprocess: spelling of --set preprocess.smoothing.method");
DEFINE_string(smoothing_form, "convex", "preprocess: spelling of --set preprocess.smoothing.form");
DEFINE_bool(smoothing, true, "preprocess: spelling of --set preprocess.smoothing.enabled");
DEFINE_int32(subsection_min_points, 10,
             "preprocess: spelling of --set preprocess.subsections.min_points");
DEFINE_int32(subsection_max_points, 30,
             "preprocess: spelling of --set preprocess.subsections.max_points");
DEFINE_string(figure_mus, "0,0.2,0.5,0.8,0.95,1", "preprocess: mu values of the mu figure");

namespace tpfit::apps {
namespace {

constexpr const char* kVerb = "preprocess";

int Fail(const Status& s) { return apps::Fail(kVerb, s); }

// The registry keys this verb's flags spell (apps/option_flags.h); the
// rest is --set, e.g. --set preprocess.hbp.abs_angle_rad=0.05.
const std::vector<FlagSpelling>& PreprocessFlagSpellings() {
  static const std::vector<FlagSpelling> spellings = {
      {"mu", "preprocess.smoothing.mu"},
      {"smoothing_method", "preprocess.smoothing.method"},
      {"smoothing_form", "preprocess.smoothing.form"},
      {"smoothing", "preprocess.smoothing.enabled"},
      {"subsection_min_points", "preprocess.subsections.min_points"},
      {"subsection_max_points", "preprocess.subsections.max_points"},
  };
  return spellings;
}

bool ParseMus(const std::string& text, std::vector<double>* mus) {
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (end == item.c_str() || *end != '\0' || !(v >= 0.0 && v <= 1.0)) return false;
    mus->push_back(v);
  }
  return !mus->empty();
}

void AppendRow(std::string* out, const char* fmt, ...) __attribute__((format(printf, 2, 3)));
void AppendRow(std::string* out, const char* fmt, ...) {
  char buf[512];
  va_list args;
  va_start(args, fmt);
  const int n = std::vsnprintf(buf, sizeof buf, fmt, args);
  va_end(args);
  out->append(buf, std::min<int>(n, sizeof buf - 1));
}

int RunPreprocess(const std::vector<std::string>& positional) {
  if (positional.size() != 1) return UsageError(kVerb, "expected one G-code FILE");
  FitPipelineOptions fit_options;
  if (Status s = FitOptionsFromFlags(PreprocessFlagSpellings(), &fit_options); !s.ok()) {
    return UsageError(kVerb, s.message());
  }
  const PreprocessOptions& options = fit_options.preprocess;
  std::vector<double> mus;
  if (!ParseMus(FLAGS_figure_mus, &mus)) return UsageError(kVerb, "bad --figure_mus");
  const std::string out_dir =
      !FLAGS_out.empty() ? FLAGS_out
                         : std::filesystem::path(positional[0]).stem().string() + "_preprocess";
  Program program;
  if (Status s = ReadProgramFile(positional[0], &program); !s.ok()) return Fail(s);
  if (Status s = MakeDirectories(out_dir); !s.ok()) return Fail(s);

  std::string points = "run,pos,index,x_mm,y_mm,z_mm,theta_rad,refined_rad,pc,abs_hbp,parallel,"
                       "candidate,long_dis,uneven,hbp_source,soft_break,subsection,"
                       "sx_mm,sy_mm,sz_mm\n";
  std::string hbps = "run,index,pos,source,x_mm,y_mm,z_mm\n";
  std::string subs = "run,subsection,first_pos,last_pos,first_index,last_index,points,"
                     "starts_at_hbp,ends_at_hbp,usable,iterations,violation,objective_mm2,time_s\n";
  PreprocessStats total;
  const auto t0 = std::chrono::steady_clock::now();
  // The mu figure: the longest subsection of the file (first one on ties).
  std::vector<Eigen::Vector3d> figure_points;
  std::size_t figure_run = 0, figure_sub = 0;
  for (std::size_t r = 0; r < program.toolpath.runs.size(); ++r) {
    const PreprocessedRun pre = PreprocessRun(program.toolpath.runs[r], options);
    const HbpResult& h = pre.hbp;
    std::vector<int> sub_of(pre.reduced_points.size(), -1);
    std::vector<bool> soft(pre.reduced_points.size(), false);
    std::vector<Eigen::Vector3d> smoothed = pre.reduced_points;
    for (std::size_t s = 0; s < pre.subsections.size(); ++s) {
      const Subsection& sub = pre.subsections[s];
      for (std::size_t k = sub.first; k <= sub.last; ++k) {
        if (sub_of[k] < 0) sub_of[k] = static_cast<int>(s);
        smoothed[k] = pre.smoothed[s][k - sub.first];
      }
      if (!sub.ends_at_hbp) soft[sub.last] = true;
      const SmoothingReport& rep = pre.smoothing_reports[s];
      AppendRow(&subs, "%zu,%zu,%zu,%zu,%zu,%zu,%zu,%d,%d,%d,%d,%.3e,%.9g,%.3e\n", r, s,
                sub.first, sub.last, h.reduced_indices[sub.first], h.reduced_indices[sub.last],
                sub.num_points(), sub.starts_at_hbp, sub.ends_at_hbp, rep.usable, rep.iterations,
                rep.constraint_violation, rep.objective, rep.time_s);
      if (sub.num_points() > figure_points.size()) {
        figure_points.assign(pre.reduced_points.begin() + sub.first,
                             pre.reduced_points.begin() + sub.last + 1);
        figure_run = r;
        figure_sub = s;
      }
    }
    for (std::size_t k = 0; k < pre.reduced_points.size(); ++k) {
      const Eigen::Vector3d& p = pre.reduced_points[k];
      const HbpTags& t = h.tags[k];
      AppendRow(&points, "%zu,%zu,%zu,%.6f,%.6f,%.6f,%.6g,%.6g,%.6g,%d,%d,%d,%d,%d,%s,%d,%d,"
                "%.6f,%.6f,%.6f\n", r, k, h.reduced_indices[k], p.x(), p.y(), p.z(),
                h.turn_angle_rad[k], h.refined_angle_rad[k], h.compound[k], t.is_abs_hbp,
                t.is_parallel, t.is_candidate, t.is_long_dis, t.is_uneven,
                HbpSourceName(t.source), static_cast<int>(soft[k]), sub_of[k], smoothed[k].x(),
                smoothed[k].y(), smoothed[k].z());
      if (t.source != HbpSource::kNone) {
        AppendRow(&hbps, "%zu,%zu,%zu,%s,%.6f,%.6f,%.6f\n", r, h.reduced_indices[k], k,
                  HbpSourceName(t.source), p.x(), p.y(), p.z());
      }
    }
    AccumulatePreprocessStats(pre.stats, &total);
  }
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::string sweep = "mu,k,x_mm,y_mm,z_mm,px_mm,py_mm,pz_mm\n";
  for (double mu : mus) {
    SmoothingOptions so = options.smoothing;
    so.enabled = true;
    so.mu = mu;
    const SmoothingResult res = SmoothPoints(figure_points, so);
    for (std::size_t k = 0; k < figure_points.size(); ++k) {
      const Eigen::Vector3d &x = res.points[k], &p = figure_points[k];
      AppendRow(&sweep, "%.4g,%zu,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f\n", mu, k, x.x(), x.y(), x.z(),
                p.x(), p.y(), p.z());
    }
  }

  JsonWriter j;
  j.BeginObject().Field("source", positional[0]);
  // The options this verb reads, under their registry keys.
  j.Key("options").Raw(FitOptionsJson(fit_options, "preprocess."));
  j.Key("stats").BeginObject()
      .Field("runs", program.toolpath.runs.size())
      .Field("original_points", total.num_original_points)
      .Field("reduced_points", total.num_reduced_points)
      .Field("simplified_points", total.num_simplified_points)
      .Field("hbps", total.num_hbps)
      .Field("subsections", total.num_subsections)
      .Field("smoothed_subsections", total.num_smoothed_subsections)
      .Field("unusable_smoothings", total.num_unusable_smoothings)
      .Field("max_constraint_violation", total.max_constraint_violation)
      .Field("hbp_time_s", total.hbp_time_s)
      .Field("subsection_time_s", total.subsection_time_s)
      .Field("smoothing_time_s", total.smoothing_time_s)
      .Field("wall_time_s", wall_s)
      .Field("points_per_s", wall_s > 0 ? total.num_original_points / wall_s : 0.0)
      .EndObject();
  j.Key("mu_figure").BeginObject().Field("run", figure_run).Field("subsection", figure_sub)
      .Key("mus").NumberArray(mus).EndObject();
  j.EndObject();

  for (const auto& [name, content] :
       std::vector<std::pair<std::string, std::string>>{{"points.csv", points},
                                                        {"hbps.csv", hbps},
                                                        {"subsections.csv", subs},
                                                        {"mu_sweep.csv", sweep},
                                                        {"summary.json", j.str() + "\n"}}) {
    if (Status s = WriteFileAtomically(out_dir + "/" + name, content); !s.ok()) return Fail(s);
  }
  if (FLAGS_figures) {
    const std::string script = std::string(TPFIT_SCRIPTS_DIR) + "/plot_preprocess.py";
    if (Status s = RunPlotScript(script, {out_dir}); !s.ok()) return Fail(s);
  }
  std::printf("tpfit preprocess: %zu runs, %zu points -> %zu reduced, %zu hard breaks, "
              "%zu subsections (%zu smoothed, %zu unusable, max |g|/C %.1e), %.3f s "
              "(%.0f points/s; hbp %.3f s, subsections %.3f s, smoothing %.3f s) -> %s\n",
              program.toolpath.runs.size(), total.num_original_points, total.num_reduced_points,
              total.num_hbps, total.num_subsections, total.num_smoothed_subsections,
              total.num_unusable_smoothings, total.max_constraint_violation, wall_s,
              wall_s > 0 ? total.num_original_points / wall_s : 0.0, total.hbp_time_s,
              total.subsection_time_s, total.smoothing_time_s, out_dir.c_str());
  return 0;
}

}  // namespace

TPFIT_REGISTER_COMMAND({"preprocess",
                        "tpfit preprocess FILE [--out DIR] [--set key=value,...] [--mu M] "
                        "[--smoothing_method M] ...",
                        "hard breaks, subsections and smoothed points of every G1 run (paper "
                        "section 2)",
                        RunPreprocess});

}  // namespace tpfit::apps

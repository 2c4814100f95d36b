#include "experiments/dataset_source.h"

#include <cmath>
#include <cstdio>

#include "geometry/test_curves.h"
#include "io/gcode_reader.h"

namespace tpfit {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDefaultFeedMmPerMin = 1000.0;

double Param(const DatasetSpec& spec, const std::string& key, double fallback) {
  const auto it = spec.params.find(key);
  return it == spec.params.end() ? fallback : it->second;
}

Status PositiveParam(const DatasetSpec& spec, const std::string& key, double fallback,
                     double* value) {
  *value = Param(spec, key, fallback);
  if (!(*value > 0.0)) {
    return Status::InvalidInput("dataset '" + spec.name + "': parameter '" + key +
                                "' must be positive");
  }
  return Status::Ok();
}

// Samples of the named generator (noise-free), and whether it is planar.
Status Generate(const DatasetSpec& spec, AnalyticSamples* samples, bool* planar) {
  const std::string& g = spec.generator;
  double a = 0, b = 0, c = 0, d = 0;
  const int points = static_cast<int>(Param(spec, "points", 100));
  if (points < 2 || points > 1000000) {
    return Status::InvalidInput("dataset '" + spec.name + "': 'points' must be in [2, 1e6]");
  }
  *planar = g != "helix";
  if (g == "helix") {
    if (Status s = PositiveParam(spec, "radius_mm", 5.0, &a); !s.ok()) return s;
    b = Param(spec, "rise_mm_per_rad", 0.5);
    if (Status s = PositiveParam(spec, "angle_rad", 4 * kPi, &c); !s.ok()) return s;
    *samples = Helix(a, b, c, points);
  } else if (g == "circle") {
    if (Status s = PositiveParam(spec, "radius_mm", 10.0, &a); !s.ok()) return s;
    if (Status s = PositiveParam(spec, "angle_rad", kPi, &b); !s.ok()) return s;
    *samples = CircleArc(a, b, points);
  } else if (g == "sine") {
    if (Status s = PositiveParam(spec, "amplitude_mm", 2.0, &a); !s.ok()) return s;
    if (Status s = PositiveParam(spec, "length_mm", 4 * kPi, &b); !s.ok()) return s;
    *samples = PlaneSine(a, b, points);
  } else if (g == "line_arc") {
    if (Status s = PositiveParam(spec, "line_length_mm", 10.0, &a); !s.ok()) return s;
    if (Status s = PositiveParam(spec, "radius_mm", 5.0, &b); !s.ok()) return s;
    if (Status s = PositiveParam(spec, "angle_rad", kPi / 2, &c); !s.ok()) return s;
    if (Status s = PositiveParam(spec, "spacing_mm", 0.2, &d); !s.ok()) return s;
    *samples = LineThenArc(a, b, c, d);
  } else if (g == "rounded_rectangle") {
    if (Status s = PositiveParam(spec, "width_mm", 40.0, &a); !s.ok()) return s;
    if (Status s = PositiveParam(spec, "height_mm", 20.0, &b); !s.ok()) return s;
    if (Status s = PositiveParam(spec, "corner_radius_mm", 5.0, &c); !s.ok()) return s;
    if (Status s = PositiveParam(spec, "spacing_mm", 0.5, &d); !s.ok()) return s;
    if (!(2 * c < a && 2 * c < b)) {
      return Status::InvalidInput("dataset '" + spec.name +
                                  "': corner_radius_mm must be below half of each side");
    }
    *samples = RoundedRectangle(a, b, c, d);
  } else {
    return Status::InvalidInput("unknown generator '" + g + "'");
  }
  return Status::Ok();
}

// One G1 run through `points` at `feed`, printed with 6 decimals (1 nm);
// the feed goes on the first G1 block.
std::string PointsAsGcode(const std::vector<Eigen::Vector3d>& points, double feed) {
  std::string text = "G21 G90 G17\n";
  char line[160];
  std::snprintf(line, sizeof(line), "G0 X%.6f Y%.6f Z%.6f\n", points[0].x(), points[0].y(),
                points[0].z());
  text += line;
  for (std::size_t i = 1; i < points.size(); ++i) {
    std::snprintf(line, sizeof(line), "G1 X%.6f Y%.6f Z%.6f", points[i].x(), points[i].y(),
                  points[i].z());
    text += line;
    if (i == 1) {
      std::snprintf(line, sizeof(line), " F%.3f", feed);
      text += line;
    }
    text += "\n";
  }
  return text;
}

Status GeneratedProgram(const DatasetSpec& spec, Program* program) {
  AnalyticSamples samples;
  bool planar = true;
  if (Status s = Generate(spec, &samples, &planar); !s.ok()) return s;
  std::vector<Eigen::Vector3d> points = samples.points;
  const double noise_mm = Param(spec, "noise_mm", 0.0);
  if (noise_mm < 0.0) return Status::InvalidInput("dataset '" + spec.name + "': noise_mm < 0");
  if (noise_mm > 0.0) points = AddGaussianNoise(points, noise_mm, spec.seed, planar);
  const double feed = Param(spec, "feed_mm_per_min", kDefaultFeedMmPerMin);
  if (!(feed > 0.0)) return Status::InvalidInput("dataset '" + spec.name + "': feed must be > 0");
  return ReadProgramText(PointsAsGcode(points, feed), spec.name + " (" + samples.generator + ")",
                         program);
}

// Keeps runs [first_run, first_run + num_runs) and at most max_moves moves
// of each. Only toolpath.runs changes: the stages read runs and units.
Status SliceRuns(const DatasetSpec& spec, Program* program) {
  std::vector<G1Run>& runs = program->toolpath.runs;
  const double first = Param(spec, "first_run", 0);
  const double count = Param(spec, "num_runs", static_cast<double>(runs.size()));
  const double max_moves = Param(spec, "max_moves", 0);
  if (first < 0 || first >= static_cast<double>(runs.size()) || count < 1 || max_moves < 0) {
    return Status::InvalidInput("dataset '" + spec.name + "': first_run must be in [0, " +
                                std::to_string(runs.size()) +
                                "), num_runs >= 1, max_moves >= 0");
  }
  const std::size_t begin = static_cast<std::size_t>(first);
  const std::size_t end = std::min(runs.size(), begin + static_cast<std::size_t>(count));
  std::vector<G1Run> kept(runs.begin() + begin, runs.begin() + end);
  if (max_moves >= 1) {
    const std::size_t m = static_cast<std::size_t>(max_moves);
    for (G1Run& r : kept) {
      if (r.num_moves() <= m) continue;
      r.points_mm.resize(m + 1);
      r.feed_mm_per_min.resize(m);
      r.last_block = r.first_block + m - 1;
    }
  }
  runs = std::move(kept);
  return Status::Ok();
}

}  // namespace

std::vector<GeneratorSpec> DatasetGenerators() {
  const std::vector<std::string> common = {"points", "noise_mm", "feed_mm_per_min"};
  auto with = [&](std::string name, std::vector<std::string> params) {
    params.insert(params.end(), common.begin(), common.end());
    return GeneratorSpec{std::move(name), std::move(params)};
  };
  return {with("helix", {"radius_mm", "rise_mm_per_rad", "angle_rad"}),
          with("circle", {"radius_mm", "angle_rad"}),
          with("sine", {"amplitude_mm", "length_mm"}),
          with("line_arc", {"line_length_mm", "radius_mm", "angle_rad", "spacing_mm"}),
          with("rounded_rectangle", {"width_mm", "height_mm", "corner_radius_mm", "spacing_mm"})};
}

std::vector<std::string> FileDatasetParams() { return {"first_run", "num_runs", "max_moves"}; }

Status LoadDataset(const DatasetSpec& spec, Program* program) {
  if (spec.file.empty()) return GeneratedProgram(spec, program);
  if (Status s = ReadProgramFile(spec.file, program); !s.ok()) return s;
  if (program->toolpath.runs.empty()) {
    return Status::InvalidInput(spec.file + ": no G1 runs to work on");
  }
  if (spec.params.empty()) return Status::Ok();
  return SliceRuns(spec, program);
}

Status LoadDatasets(const ExperimentConfig& config, DatasetList* datasets) {
  datasets->clear();
  for (const DatasetSpec& spec : config.datasets) {
    auto program = std::make_shared<Program>();
    if (Status s = LoadDataset(spec, program.get()); !s.ok()) return s;
    datasets->push_back(std::move(program));
  }
  return Status::Ok();
}

}  // namespace tpfit

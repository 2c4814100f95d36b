#include "experiments/sweep_manifest.h"

#include <filesystem>

#include "base/atomic_file.h"
#include "base/json_writer.h"

namespace tpfit {
namespace {

Status CopyFile(const std::string& from, const std::string& to) {
  std::string text;
  if (Status s = ReadFile(from, &text); !s.ok()) return s;
  return WriteFileAtomically(to, text);
}

}  // namespace

std::string SweepManifestJson(const ExperimentConfig& config, std::size_t planned_points,
                              const std::string& software_version) {
  JsonWriter w;
  w.BeginObject();
  w.Field("schema", "tpfit.sweep").Field("schema_version", 1);
  w.Field("name", config.name).Field("description", config.description);
  w.Field("config", config.source_path).Field("stage", config.stage);
  w.Field("software_version", software_version);
  w.Field("mode", config.mode == SweepMode::kZip ? "zip" : "product");
  w.Field("planned_points", planned_points);
  w.Key("axes").BeginArray();
  for (const SweepAxis& a : config.axes) w.Value(a.key);
  w.EndArray();
  w.Key("figures").BeginArray();
  for (const std::string& f : config.figures) w.Value(f);
  w.EndArray();
  w.Key("datasets").BeginArray();
  for (const DatasetSpec& d : config.datasets) w.Value(d.name);
  w.EndArray();
  w.EndObject();
  return w.str() + "\n";
}

Status WriteSweepManifest(const ExperimentConfig& config, std::size_t planned_points,
                          const std::string& software_version, const std::string& out_dir) {
  if (Status s = MakeDirectories(out_dir); !s.ok()) return s;
  return WriteFileAtomically(out_dir + "/sweep.json",
                             SweepManifestJson(config, planned_points, software_version));
}

Status CopySweepPoints(const std::string& from, const std::string& to) {
  namespace fs = std::filesystem;
  const fs::path src = fs::path(from) / "points";
  const fs::path dst = fs::path(to) / "points";
  std::error_code ec;
  if (!fs::is_directory(src, ec)) return Status::IoError(from + ": no points/ folder");
  if (fs::equivalent(src, dst, ec)) return Status::Ok();
  if (Status s = MakeDirectories(dst.string()); !s.ok()) return s;
  for (const fs::directory_entry& e : fs::directory_iterator(src)) {
    const fs::path target = dst / e.path().filename();
    if (fs::exists(target, ec)) continue;
    if (e.is_directory()) {
      // A point's artifacts: every file copied through temp file + rename.
      for (const fs::directory_entry& f : fs::recursive_directory_iterator(e.path())) {
        if (!f.is_regular_file()) continue;
        const fs::path out = target / fs::relative(f.path(), e.path());
        if (Status s = MakeDirectories(out.parent_path().string()); !s.ok()) return s;
        if (Status s = CopyFile(f.path().string(), out.string()); !s.ok()) return s;
      }
    } else if (e.path().extension() == ".json") {
      if (Status s = CopyFile(e.path().string(), target.string()); !s.ok()) return s;
    }
  }
  const fs::path manifest = fs::path(to) / "sweep.json";
  if (!fs::exists(manifest, ec) && fs::exists(fs::path(from) / "sweep.json", ec)) {
    if (Status s = CopyFile((fs::path(from) / "sweep.json").string(), manifest.string());
        !s.ok()) {
      return s;
    }
  }
  return Status::Ok();
}

}  // namespace tpfit

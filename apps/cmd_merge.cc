// tpfit merge OUT_DIR SHARD_DIR... [--figures=false]
// Joins the outputs of `tpfit sweep --shard K/N` runs: copies every point
// into OUT_DIR/points (so the merged folder resumes like a whole run),
// writes the table over all points and draws the figures.

#include <iostream>

#include <yaml-cpp/yaml.h>

#include "apps/command_registry.h"
#include "apps/common_flags.h"
#include "apps/option_flags.h"
#include "base/plot_runner.h"
#include "experiments/sweep_manifest.h"
#include "experiments/sweep_runner.h"

namespace tpfit::apps {
namespace {

int Fail(const Status& s) { return apps::Fail("merge", s); }

// Whether the merged folder's sweep.json names any figure.
bool HasFigures(const std::string& out) {
  try {
    const YAML::Node manifest = YAML::LoadFile(out + "/sweep.json");
    return manifest["figures"] && manifest["figures"].size() > 0;
  } catch (const YAML::Exception&) {
    return false;
  }
}

int RunMerge(const std::vector<std::string>& args) {
  if (args.size() < 2) return UsageError("merge", "expected OUT_DIR and at least one SHARD_DIR");
  // The points carry the options they ran with; merging changes none.
  if (Status s = RefuseOptionFlags("merge"); !s.ok()) return UsageError("merge", s.message());
  const std::string out = args[0];
  const std::vector<std::string> shards(args.begin() + 1, args.end());
  for (const std::string& dir : shards) {
    if (Status s = CopySweepPoints(dir, out); !s.ok()) return Fail(s);
  }
  std::size_t rows = 0;
  if (Status s = WriteSweepTables({out}, out, &rows); !s.ok()) return Fail(s);
  std::cerr << "tpfit merge: " << shards.size() << " folders -> " << out << "/table.csv ("
            << rows << " rows)\n";
  if (FLAGS_figures && HasFigures(out)) {
    if (Status s = RunPlotScript(std::string(TPFIT_SCRIPTS_DIR) + "/plot_sweep.py", {out});
        !s.ok()) {
      return Fail(s);
    }
  }
  return 0;
}

TPFIT_REGISTER_COMMAND({"merge", "tpfit merge OUT_DIR SHARD_DIR... [--figures=false]",
                        "join the outputs of sharded sweeps into one table (and resumable folder)",
                        RunMerge});

}  // namespace
}  // namespace tpfit::apps

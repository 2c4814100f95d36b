// `tpfit inspect FILE [--out DIR]`: reads a G-code program and reports what
// it holds; with --out writes DIR/normalised.nc (the program written back
// through the writer, byte-identical for an unmodified program) and
// DIR/inspect.json. On an error nothing is written.

#include <cstdio>
#include <iostream>

#include "apps/command_registry.h"
#include "apps/common_flags.h"
#include "apps/option_flags.h"
#include "base/atomic_file.h"
#include "base/json_writer.h"
#include "io/gcode_reader.h"
#include "io/gcode_writer.h"
#include "io/program_summary.h"

namespace tpfit::apps {
namespace {

std::string SummaryJson(const std::string& path, const ProgramSummary& s) {
  JsonWriter json;
  json.BeginObject();
  json.Field("file", path).Field("blocks", s.blocks).Field("units", UnitsName(s.units));
  json.Field("mixed_units", s.mixed_units);
  json.Key("moves").BeginObject();
  json.Field("rapid", s.rapid_moves).Field("linear", s.linear_moves);
  json.Field("arc", s.arc_moves).Field("other", s.other_moves).EndObject();
  json.Field("g1_runs", s.g1_runs).Field("g1_run_moves", s.g1_run_moves);
  json.Field("g1_points", s.g1_points).Field("pass_through_blocks", s.pass_through_blocks);
  json.Field("notes", s.notes);
  const bool any = s.min_mm.x() <= s.max_mm.x() || s.min_mm.z() <= s.max_mm.z();
  json.Key("extents_mm");
  if (any) {
    json.BeginObject();
    json.Key("min").NumberArray({s.min_mm.x(), s.min_mm.y(), s.min_mm.z()});
    json.Key("max").NumberArray({s.max_mm.x(), s.max_mm.y(), s.max_mm.z()});
    json.EndObject();
  } else {
    json.Null();
  }
  json.EndObject();
  return json.str() + "\n";
}

void PrintSummary(const std::string& path, const ProgramSummary& s, const Program& program) {
  std::printf("file:                %s\n", path.c_str());
  std::printf("blocks:              %zu\n", s.blocks);
  std::printf("units:               %s%s\n", UnitsName(s.units), s.mixed_units ? " (mixed)" : "");
  std::printf("moves:               G0 %zu, G1 %zu, G2/G3 %zu, other %zu\n", s.rapid_moves,
              s.linear_moves, s.arc_moves, s.other_moves);
  std::printf("G1 runs:             %zu (%zu moves, %zu points)\n", s.g1_runs, s.g1_run_moves,
              s.g1_points);
  std::printf("pass-through blocks: %zu\n", s.pass_through_blocks);
  for (int a = 0; a < 3; ++a) {
    if (s.min_mm[a] <= s.max_mm[a]) {
      std::printf("extent %c (mm):        [%.4f, %.4f]\n", "XYZ"[a], s.min_mm[a], s.max_mm[a]);
    } else {
      std::printf("extent %c (mm):        unknown\n", "XYZ"[a]);
    }
  }
  std::printf("notes:               %zu\n", s.notes);
  for (const std::string& note : program.notes) std::printf("  %s\n", note.c_str());
}

int RunInspect(const std::vector<std::string>& positional) {
  if (positional.size() != 1) return UsageError("inspect", "expects exactly one FILE");
  if (Status s = RefuseOptionFlags("inspect"); !s.ok()) return UsageError("inspect", s.message());
  const std::string& path = positional[0];
  Program program;
  Status status = ReadProgramFile(path, &program);
  if (!status.ok()) {
    std::cerr << "tpfit inspect: " << status.message() << "\n";
    return status.ExitCode();
  }
  const ProgramSummary summary = Summarise(program);
  PrintSummary(path, summary, program);
  if (FLAGS_out.empty()) return 0;
  std::string normalised;
  status = WriteProgramToString(program, RunLineReplacements(), &normalised);
  if (status.ok()) status = MakeDirectories(FLAGS_out);
  if (status.ok()) status = WriteFileAtomically(FLAGS_out + "/normalised.nc", normalised);
  if (status.ok()) {
    status = WriteFileAtomically(FLAGS_out + "/inspect.json", SummaryJson(path, summary));
  }
  if (!status.ok()) {
    std::cerr << "tpfit inspect: " << status.message() << "\n";
    return status.ExitCode();
  }
  return 0;
}

}  // namespace

TPFIT_REGISTER_COMMAND({"inspect", "tpfit inspect FILE [--out DIR]",
                        "report a G-code program's blocks, units, moves, G1 runs and extents; "
                        "--out writes normalised.nc and inspect.json",
                        RunInspect});

}  // namespace tpfit::apps

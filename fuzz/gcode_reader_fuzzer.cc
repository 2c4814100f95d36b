// libFuzzer target: the whole reader (parser, machine state, tool path) on
// arbitrary bytes. Any input must give either OK or an error Status; the
// sanitizers catch memory and undefined-behaviour faults, and the checks
// below catch results the rest of the pipeline would trip over.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "io/gcode_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  tpfit::Program program;
  const tpfit::Status status = tpfit::ReadProgramText(text, "fuzz.nc", &program);
  if (!status.ok()) {
    // An error must say where: "fuzz.nc:line:column: what".
    if (status.message().rfind("fuzz.nc:", 0) != 0) std::abort();
    return 0;
  }
  // Items cover the blocks in order without gaps; run points are finite.
  std::size_t next = 0;
  for (const tpfit::ToolPathItem& item : program.toolpath.items) {
    if (item.first_block != next || item.last_block < item.first_block) std::abort();
    next = item.last_block + 1;
  }
  if (next != program.toolpath.num_blocks) std::abort();
  for (const tpfit::G1Run& run : program.toolpath.runs) {
    for (const Eigen::Vector3d& p : run.points_mm) {
      if (!p.allFinite()) std::abort();
    }
  }
  return 0;
}

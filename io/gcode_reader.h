#pragma once
// Reads an RS274/NGC program through the three layers: parser
// (gcode_parser.h), machine state (machine_state.h) and tool path
// (toolpath_builder.h). Errors are "file:line:column: what".

#include <string>
#include <string_view>

#include "base/status.h"
#include "io/program.h"

namespace tpfit {

// Reads and interprets the file at `path`; program->source_name is `path`.
[[nodiscard]] Status ReadProgramFile(const std::string& path, Program* program);

// The same for text in memory; `source_name` is used in messages.
[[nodiscard]] Status ReadProgramText(std::string_view text, const std::string& source_name,
                                     Program* program);

// The machine-state and tool-path layers over already parsed blocks
// (program->blocks): fills moves, notes, units and toolpath.
[[nodiscard]] Status InterpretBlocks(Program* program);

}  // namespace tpfit

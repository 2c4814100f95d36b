#pragma once
// Reads an RS274/NGC program through the three layers: parser
// (gcode_parser.h), machine state (machine_state.h) and tool path
// (toolpath_builder.h). Errors are "file:line:column: what".
//
// Refused besides the layers' own errors: an empty file (nothing but
// blanks), a file over ReadOptions::max_file_bytes and a file that changes
// while it is read (base/atomic_file.h ReadFile). A program without an end
// (M2, M30 or a closing `%`; rs274 refuses it) is read with a note, since it
// may be truncated; CheckProgramEnd makes that an error.

#include <cstddef>
#include <string>
#include <string_view>

#include "base/status.h"
#include "io/program.h"

namespace tpfit {

struct ReadOptions {
  // The controller's block delete switch: true skips blocks that start with
  // `/` (rs274 -b), false executes them (rs274's default). Motion is read,
  // and a fit certified, under this assumption.
  bool block_delete = false;
  // Largest input read, bytes (256 MiB: about 7 million G1 lines).
  std::size_t max_file_bytes = std::size_t{256} << 20;
  // Notes kept per kind of note; the rest are counted in one summary note.
  std::size_t max_notes_per_kind = 5;

  bool IsValid(std::string* why) const;
};

// Reads and interprets the file at `path`; program->source_name is `path`.
[[nodiscard]] Status ReadProgramFile(const std::string& path, Program* program,
                                     const ReadOptions& options = ReadOptions());

// The same for text in memory; `source_name` is used in messages.
[[nodiscard]] Status ReadProgramText(std::string_view text, const std::string& source_name,
                                     Program* program,
                                     const ReadOptions& options = ReadOptions());

// The machine-state and tool-path layers over already parsed blocks
// (program->blocks): fills moves, notes, units and toolpath.
[[nodiscard]] Status InterpretBlocks(Program* program, const ReadOptions& options = ReadOptions());

// InvalidInput naming the file when `program` has no program end.
[[nodiscard]] Status CheckProgramEnd(const Program& program);

}  // namespace tpfit

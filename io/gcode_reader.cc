#include "io/gcode_reader.h"

#include "base/atomic_file.h"
#include "io/gcode_parser.h"
#include "io/machine_state.h"
#include "io/toolpath_builder.h"

namespace tpfit {

Status InterpretBlocks(Program* program) {
  program->moves.clear();
  program->notes.clear();
  program->moves.reserve(program->blocks.size());
  MachineState state(program->source_name);
  for (std::size_t i = 0; i < program->blocks.size(); ++i) {
    Status status = state.Execute(*program, i, &program->moves, &program->notes);
    if (!status.ok()) return status;
  }
  program->mixed_units = false;
  program->units = program->moves.empty() ? state.units() : program->moves.front().units;
  for (const Move& move : program->moves) {
    if (move.units != program->units) program->mixed_units = true;
  }
  BuildToolPath(program);
  return Status::Ok();
}

Status ReadProgramText(std::string_view text, const std::string& source_name, Program* program) {
  *program = Program();
  Status status = ParseBlocks(text, source_name, program);
  if (!status.ok()) return status;
  return InterpretBlocks(program);
}

Status ReadProgramFile(const std::string& path, Program* program) {
  std::string text;
  Status status = ReadFile(path, &text);
  if (!status.ok()) return status;
  return ReadProgramText(text, path, program);
}

}  // namespace tpfit

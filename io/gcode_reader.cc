#include "io/gcode_reader.h"

#include <map>

#include "base/atomic_file.h"
#include "io/gcode_parser.h"
#include "io/machine_state.h"
#include "io/toolpath_builder.h"

namespace tpfit {
namespace {

constexpr const char* kNoEndText =
    "no program end (M2, M30 or a closing '%'): the file may be truncated (rs274 refuses it)";

// The kind of a "file:line:column: what" note: its text after the location.
std::string NoteKind(const std::string& note) {
  std::size_t at = note.find(": ");
  return at == std::string::npos ? note : note.substr(at + 2);
}

// Keeps the first `max_per_kind` notes of each kind and one summary per
// kind for the rest (a G91 program would otherwise give one note a line).
void SummariseNotes(std::size_t max_per_kind, std::vector<std::string>* notes) {
  std::map<std::string, std::size_t> seen;
  std::vector<std::string> kept;
  std::vector<std::string> order;
  for (std::string& note : *notes) {
    const std::string kind = NoteKind(note);
    const std::size_t n = ++seen[kind];
    if (n == 1) order.push_back(kind);
    if (n <= max_per_kind) kept.push_back(std::move(note));
  }
  for (const std::string& kind : order) {
    if (seen[kind] > max_per_kind) {
      kept.push_back(std::to_string(seen[kind] - max_per_kind) + " more notes like: " + kind);
    }
  }
  *notes = std::move(kept);
}

bool IsBlank(std::string_view text) {
  return text.find_first_not_of(" \t\r\n") == std::string_view::npos;
}

}  // namespace

bool ReadOptions::IsValid(std::string* why) const {
  if (max_file_bytes == 0) {
    if (why) *why = "max_file_bytes must be positive";
    return false;
  }
  return true;
}

Status InterpretBlocks(Program* program, const ReadOptions& options) {
  program->moves.clear();
  program->notes.clear();
  program->moves.reserve(program->blocks.size());
  MachineState state(program->source_name, options.block_delete);
  for (std::size_t i = 0; i < program->blocks.size(); ++i) {
    Status status = state.Execute(*program, i, &program->moves, &program->notes);
    if (!status.ok()) return status;
  }
  SummariseNotes(options.max_notes_per_kind, &program->notes);
  if (!program->has_program_end) program->notes.push_back(program->source_name + ": " + kNoEndText);
  program->mixed_units = false;
  program->units = program->moves.empty() ? state.units() : program->moves.front().units;
  for (const Move& move : program->moves) {
    if (move.units != program->units) program->mixed_units = true;
  }
  BuildToolPath(program);
  return Status::Ok();
}

namespace {

// Both entry points: the text is owned by the program from here on.
Status ReadOwnedText(std::shared_ptr<const std::string> text, const std::string& source_name,
                     Program* program, const ReadOptions& options) {
  *program = Program();
  std::string why;
  if (!options.IsValid(&why)) return Status::InvalidInput("read options: " + why);
  if (IsBlank(*text)) {
    return Status::InvalidInput(source_name + ": empty input (no G-code at all)");
  }
  Status status = ParseBlocks(std::move(text), source_name, program);
  if (!status.ok()) return status;
  return InterpretBlocks(program, options);
}

}  // namespace

Status ReadProgramText(std::string_view text, const std::string& source_name, Program* program,
                       const ReadOptions& options) {
  return ReadOwnedText(std::make_shared<const std::string>(text), source_name, program, options);
}

Status ReadProgramFile(const std::string& path, Program* program, const ReadOptions& options) {
  std::string text;
  Status status = ReadFile(path, &text, options.max_file_bytes);
  if (!status.ok()) return status;
  // Moved, not copied: a second copy of a large file is its size again.
  return ReadOwnedText(std::make_shared<const std::string>(std::move(text)), path, program,
                       options);
}

Status CheckProgramEnd(const Program& program) {
  if (program.has_program_end) return Status::Ok();
  return Status::InvalidInput(program.source_name + ": " + kNoEndText);
}

}  // namespace tpfit

#include "io/program_summary.h"

namespace tpfit {
namespace {

void Extend(const Eigen::Vector3d& p, std::uint8_t known, ProgramSummary* s) {
  for (int a = 0; a < 3; ++a) {
    if (!(known & (1u << a))) continue;
    s->min_mm[a] = std::min(s->min_mm[a], p[a]);
    s->max_mm[a] = std::max(s->max_mm[a], p[a]);
  }
}

}  // namespace

const char* UnitsName(LengthUnits units) {
  return units == LengthUnits::kInch ? "inch" : "mm";
}

ProgramSummary Summarise(const Program& program) {
  ProgramSummary s;
  s.blocks = program.blocks.size();
  s.units = program.units;
  s.mixed_units = program.mixed_units;
  s.notes = program.notes.size();
  for (const Move& move : program.moves) {
    switch (move.kind) {
      case Move::Kind::kRapid:
        ++s.rapid_moves;
        break;
      case Move::Kind::kLinear:
        ++s.linear_moves;
        break;
      case Move::Kind::kArcClockwise:
      case Move::Kind::kArcCounterClockwise:
        ++s.arc_moves;
        break;
      case Move::Kind::kOther:
        ++s.other_moves;
        break;
    }
    Extend(move.start_mm, move.start_known, &s);
    Extend(move.end_mm, move.end_known, &s);
  }
  s.g1_runs = program.toolpath.runs.size();
  for (const G1Run& run : program.toolpath.runs) {
    s.g1_run_moves += run.num_moves();
    s.g1_points += run.points_mm.size();
  }
  for (const ToolPathItem& item : program.toolpath.items) {
    if (item.kind == ToolPathItem::Kind::kPassThrough) {
      s.pass_through_blocks += item.last_block - item.first_block + 1;
    }
  }
  return s;
}

}  // namespace tpfit

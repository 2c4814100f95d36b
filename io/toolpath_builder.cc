#include "io/toolpath_builder.h"

namespace tpfit {

bool IsRefittableG1(const Program& program, std::size_t block_index, const Move* move) {
  const Block& block = program.blocks[block_index];
  if (move == nullptr || move->kind != Move::Kind::kLinear) return false;
  if (block.kind != Block::Kind::kCode || block.block_delete || block.HasComment() ||
      !block.o_keyword.empty()) {
    return false;
  }
  bool has_axis = false;
  for (const Word& word : program.WordsOf(block)) {
    switch (word.letter) {
      case 'X':
      case 'Y':
      case 'Z':
        has_axis = true;
        break;
      case 'N':
      case 'F':
        break;
      case 'G':
        if (word.value != 1.0) return false;
        break;
      default:
        return false;
    }
  }
  return has_axis && move->absolute_distance && move->units_per_minute_feed && !move->cutter_compensation &&
         !move->moves_other_axes && move->feed_mm_per_min > 0.0 && move->StartKnown() &&
         move->EndKnown();
}

void BuildToolPath(Program* program) {
  ToolPath& path = program->toolpath;
  path = ToolPath();
  path.source_name = program->source_name;
  path.num_blocks = program->blocks.size();
  // The move of each block (a block makes at most one).
  std::vector<const Move*> move_of_block(program->blocks.size(), nullptr);
  for (const Move& move : program->moves) move_of_block[move.block_index] = &move;

  const auto add_item = [&](ToolPathItem::Kind kind, std::size_t first, std::size_t last) {
    ToolPathItem item;
    item.kind = kind;
    item.first_block = first;
    item.last_block = last;
    if (kind == ToolPathItem::Kind::kG1Run) item.run_index = path.runs.size() - 1;
    path.items.push_back(item);
  };
  std::size_t i = 0;
  const std::size_t n = program->blocks.size();
  while (i < n) {
    if (!IsRefittableG1(*program, i, move_of_block[i])) {
      const std::size_t first = i;
      while (i < n && !IsRefittableG1(*program, i, move_of_block[i])) ++i;
      add_item(ToolPathItem::Kind::kPassThrough, first, i - 1);
      continue;
    }
    G1Run run;
    run.first_block = i;
    run.units = move_of_block[i]->units;
    run.plane = move_of_block[i]->plane;
    run.points_mm.push_back(move_of_block[i]->start_mm);
    while (i < n && IsRefittableG1(*program, i, move_of_block[i])) {
      run.points_mm.push_back(move_of_block[i]->end_mm);
      run.feed_mm_per_min.push_back(move_of_block[i]->feed_mm_per_min);
      ++i;
    }
    run.last_block = i - 1;
    path.runs.push_back(std::move(run));
    add_item(ToolPathItem::Kind::kG1Run, path.runs.back().first_block, path.runs.back().last_block);
  }
}

}  // namespace tpfit

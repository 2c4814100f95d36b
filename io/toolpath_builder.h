#pragma once
// Tool-path layer: groups a program's blocks into maximal runs of
// refittable G1 moves and pass-through ranges (toolpath/toolpath.h).
//
// A block is refittable, i.e. part of a G1 run, when all of these hold:
// - it is an ordinary code block (no `%`, `$`, `/` block delete, O word) with
//   no comment of either kind;
// - its words are only N, G1 (explicit or modal), X, Y, Z and F, with at
//   least one of X/Y/Z;
// - it makes a G1 move in G90 absolute distance, G94 units-per-minute feed,
//   without cutter compensation (G41/G42), with a known feed > 0, from a
//   start where X, Y and Z are all known (so its end is known too).
// Every other block (rapids, arcs, M codes, comments, blank lines, an
// inline-commented G1, a G1 from an unknown position, a feed-only `F` line,
// a `G1 F800` line without axes, which is a zero-length move) is
// pass-through and breaks the run. Zero-length G1 moves are kept in their
// run (their points repeat). A feed change inside a run is allowed.

#include "io/program.h"

namespace tpfit {

// True when block `block_index` of `program` (with its moves filled) can be
// part of a G1 run.
bool IsRefittableG1(const Program& program, std::size_t block_index, const Move* move);

// Fills program->toolpath from program->blocks and program->moves.
void BuildToolPath(Program* program);

}  // namespace tpfit

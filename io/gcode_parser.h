#pragma once
// Parser layer: G-code text to blocks. It keeps every block's raw text, its
// line ending, comments and each number's printed text, and checks only the
// lexical form (letters, numbers, comments). Meaning is the machine state's
// job (machine_state.h).
//
// Accepted: words with or without spaces (`G1X1.5Y-2`, `G1 X 1.5`), spaces
// inside a number as rs274 allows them (`X1 0` is X10, `X 1 . 5` is X1.5),
// upper or lower case, N and O words, `%` lines, `( )` and `;` comments, a
// leading `/` (block delete: the block is kept and flagged), CRLF or LF, no
// final newline, `$` controller lines (kept as Kind::kController, not
// parsed). The program ends at M2/M30 or at a `%` after other text; lines
// after it are kept verbatim as Kind::kAfterEnd and not parsed, as rs274
// does not read them. A file whose lines end in CR alone is refused.
// Rejected with "file:line:column: what": a letter that is no RS274 word,
// a letter without a number, a malformed number (`1.2.3`, exponent
// notation), a number that is not finite or overflows (`nan`, `inf`,
// `1e400`), an unclosed `(` comment, parameters `#` and expressions `[ ]`.

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "base/status.h"
#include "io/program.h"

namespace tpfit {

// Replaces program->text (a copy of `text`), blocks, words and
// dominant_line_ending; program->source_name is set to `source_name`.
[[nodiscard]] Status ParseBlocks(std::string_view text, const std::string& source_name,
                                 Program* program);

// The same, taking the text over without a copy (a file read into memory).
[[nodiscard]] Status ParseBlocks(std::shared_ptr<const std::string> text,
                                 const std::string& source_name, Program* program);

// Parses one line (without terminator) into `block` (raw, kind, comments),
// appending its words to `words` (block->first_word/num_words index them).
// block->raw views `line_text`, which must outlive it. `line` is used in
// messages only.
[[nodiscard]] Status ParseLine(std::string_view line_text, const std::string& source_name,
                               int line, Block* block, std::vector<Word>* words);

}  // namespace tpfit

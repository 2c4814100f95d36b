#pragma once
// The parsed G-code program: the blocks exactly as written (parser layer),
// the moves the machine state derived from them, and the tool path grouped
// from those moves. ReadProgramFile / ReadProgramText (gcode_reader.h) fill
// every part; the parser alone fills only `blocks`.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "toolpath/toolpath.h"

namespace tpfit {

// How a source line ended. kNone is only possible on the last line (a file
// without a final newline).
enum class LineEnding : std::uint8_t { kLf, kCrLf, kNone };

// One letter-number pair, e.g. `X-2.5`. The letter is upper case; `value` is
// the number as written (program units, not converted).
struct Word {
  double value = 0.0;
  std::uint32_t column = 0;        // 1-based byte column of the letter in the raw text
  std::uint32_t number_begin = 0;  // 0-based offset of the number's text in the raw text
  std::uint16_t number_length = 0;
  char letter = 0;
};

// The words of one block: a view into Program::words.
class WordRange {
 public:
  WordRange(const Word* begin, std::size_t size) : begin_(begin), size_(size) {}
  const Word* begin() const { return begin_; }
  const Word* end() const { return begin_ + size_; }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  const Word& operator[](std::size_t i) const { return begin_[i]; }
  const Word& front() const { return begin_[0]; }

 private:
  const Word* begin_;
  std::size_t size_;
};

struct Block {
  enum class Kind : std::uint8_t {
    kCode,        // ordinary RS274 words and/or comments (also blank lines)
    kPercent,     // a `%` tape marker line
    kController,  // a `$` controller line (grbl `$H` ...), passed through
    kAfterEnd,    // after the program end (M2, M30, closing `%`): not read, as in rs274
  };
  // The line exactly as written, without its terminator. It views the
  // program's text (Program::text), which every copy of the Program shares.
  std::string_view raw;
  int line = 0;  // 1-based source line
  LineEnding ending = LineEnding::kLf;
  Kind kind = Kind::kCode;
  bool block_delete = false;          // the line starts with `/`
  std::uint32_t first_word = 0;       // index of its first word in Program::words
  std::uint32_t num_words = 0;        // words in order of appearance
  std::vector<std::string> comments;  // text inside `( )`, or after `;`
  std::string o_keyword;              // `sub`, `call`, ... after an O word (lower case)

  // The number of `word` exactly as printed, e.g. "-2.50".
  std::string_view NumberText(const Word& word) const {
    return raw.substr(word.number_begin, word.number_length);
  }
  bool HasComment() const { return !comments.empty(); }
};

// A motion the machine state derived from a block. Coordinates are in mm in
// the current work frame. An axis whose value the program has not
// established is unknown: its bit is clear in the *_known masks and its
// coordinate is NaN.
struct Move {
  enum class Kind : std::uint8_t {
    kRapid,          // G0
    kLinear,         // G1
    kArcClockwise,   // G2
    kArcCounterClockwise,  // G3
    kOther,          // G28/G30 homing, G53 machine-coordinate moves, probes
  };
  std::size_t block_index = 0;
  Kind kind = Kind::kLinear;
  Eigen::Vector3d start_mm = Eigen::Vector3d::Constant(0.0);
  Eigen::Vector3d end_mm = Eigen::Vector3d::Constant(0.0);
  std::uint8_t start_known = 0;  // bit a set when axis a (0=X,1=Y,2=Z) is known
  std::uint8_t end_known = 0;
  // Arcs only: the absolute centre (the two in-plane coordinates are
  // meaningful; the third equals the start), the plane and the turns
  // (1 + P-1 extra full turns).
  Eigen::Vector3d center_mm = Eigen::Vector3d::Constant(0.0);
  Plane plane = Plane::kXY;
  int turns = 1;
  double feed_mm_per_min = 0.0;  // 0 when no F has been given yet
  LengthUnits units = LengthUnits::kMillimetre;  // program units at the move
  // Context the tool path builder needs to decide refittability.
  bool absolute_distance = true;  // G90 (not G91)
  bool units_per_minute_feed = true;  // G94 (not G93/G95)
  bool cutter_compensation = false;   // G41/G42 active
  bool moves_other_axes = false;      // the block has A/B/C/U/V/W words

  static constexpr std::uint8_t kAllAxes = 0b111;
  bool StartKnown() const { return start_known == kAllAxes; }
  bool EndKnown() const { return end_known == kAllAxes; }
  bool IsArc() const {
    return kind == Kind::kArcClockwise || kind == Kind::kArcCounterClockwise;
  }
};

struct Program {
  std::string source_name;   // file name, for messages
  // The whole source text; Block::raw views into it (shared, immutable, so
  // that copies of a Program stay valid).
  std::shared_ptr<const std::string> text;
  std::vector<Block> blocks;
  std::vector<Word> words;  // the words of all blocks, block after block
  // The line ending used by most lines; new lines written into the program
  // (replacement G1 runs) use it.
  LineEnding dominant_line_ending = LineEnding::kLf;
  // Units at the program's first motion (or at its end if it has none).
  LengthUnits units = LengthUnits::kMillimetre;
  bool mixed_units = false;  // both G20 and G21 are in effect at some motion
  // The program ends with M2/M30 or a closing `%` (rs274 refuses a file
  // without one; a missing end often means a truncated file).
  bool has_program_end = false;
  std::vector<Move> moves;   // in program order
  // Things that are not errors but that a user should know: moves from an
  // unknown position, axes left unknown. "file:line:column: what".
  std::vector<std::string> notes;
  ToolPath toolpath;

  WordRange WordsOf(const Block& block) const {
    return WordRange(words.data() + block.first_word, block.num_words);
  }
};

}  // namespace tpfit

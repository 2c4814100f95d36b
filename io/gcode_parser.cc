#include "io/gcode_parser.h"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <system_error>

namespace tpfit {
namespace {

// The letters RS274/NGC gives a meaning to (E is not one of them).
constexpr std::array<bool, 26> MakeWordLetters() {
  std::array<bool, 26> is_word{};
  for (const char c : std::string_view("ABCDFGHIJKLMNOPQRSTUVWXYZ")) is_word[c - 'A'] = true;
  return is_word;
}
constexpr std::array<bool, 26> kWordLetters = MakeWordLetters();

inline bool IsDigit(char c) { return c >= '0' && c <= '9'; }
inline bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\r'; }
inline char ToUpper(char c) { return (c >= 'a' && c <= 'z') ? static_cast<char>(c - 32) : c; }
inline bool IsAlpha(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }

// Whether an out-of-range number is too small (an underflow) rather than
// too large: a negative exponent, or no non-zero digit before the point.
bool IsUnderflow(std::string_view number) {
  const std::size_t e = number.find_first_of("eE");
  if (e != std::string_view::npos) return number.substr(e + 1).find('-') != std::string_view::npos;
  for (const char c : number.substr(0, number.find('.'))) {
    if (c >= '1' && c <= '9') return false;
  }
  return true;
}

std::string OutOfRangeText(std::string_view number) {
  return IsUnderflow(number) ? "underflows (too small for a double)"
                             : "overflows (out of range for a double)";
}

class LineParser {
 public:
  LineParser(std::string_view text, const std::string& source_name, int line, Block* block,
             std::vector<Word>* words)
      : text_(text), source_name_(source_name), line_(line), block_(block), words_(words) {}

  Status Parse() {
    SkipSpaces();
    if (pos_ < text_.size() && text_[pos_] == '%') {
      block_->kind = Block::Kind::kPercent;
      return Status::Ok();
    }
    if (pos_ < text_.size() && text_[pos_] == '$') {
      block_->kind = Block::Kind::kController;
      return Status::Ok();
    }
    if (pos_ < text_.size() && text_[pos_] == '/') {
      block_->block_delete = true;
      ++pos_;
    }
    while (true) {
      SkipSpaces();
      if (pos_ >= text_.size()) return Status::Ok();
      const char c = text_[pos_];
      if (c == '(') {
        const std::size_t close = text_.find(')', pos_ + 1);
        if (close == std::string_view::npos) return ErrorAt(pos_, "unclosed comment '('");
        block_->comments.emplace_back(text_.substr(pos_ + 1, close - pos_ - 1));
        pos_ = close + 1;
      } else if (c == ';') {
        block_->comments.emplace_back(text_.substr(pos_ + 1));
        return Status::Ok();
      } else if (IsAlpha(c)) {
        Status status = ParseWord();
        if (!status.ok()) return status;
      } else if (c == '#' || c == '[') {
        return ErrorAt(pos_, std::string("unsupported '") + c +
                                 "': parameters and expressions are not supported");
      } else if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) {
        // Control or non-ASCII bytes (binary files) are named by value: as
        // raw characters they would print as nothing or as mojibake.
        char hex[8];
        std::snprintf(hex, sizeof(hex), "0x%02X", static_cast<unsigned char>(c));
        return ErrorAt(pos_, std::string("unexpected byte ") + hex + " (not G-code text)");
      } else {
        return ErrorAt(pos_, std::string("unexpected character '") + c + "'");
      }
    }
  }

 private:
  void SkipSpaces() {
    while (pos_ < text_.size() && IsSpace(text_[pos_])) ++pos_;
  }

  Status ErrorAt(std::size_t offset, const std::string& what) const {
    return Status::InvalidInputAt(
        SourceLocation{source_name_, line_, static_cast<int>(offset) + 1}, what);
  }

  Status ParseWord() {
    const std::size_t letter_pos = pos_;
    const char letter = ToUpper(text_[pos_]);
    if (!kWordLetters[letter - 'A']) {
      return ErrorAt(letter_pos, std::string("unknown word letter '") + text_[letter_pos] + "'");
    }
    ++pos_;
    SkipSpaces();
    const std::size_t begin = pos_;
    // rs274 ignores spaces inside a number ("X1 0" is X10, "X 1 . 5" is
    // X1.5): the number's characters are gathered without them.
    std::string& src = number_chars_;
    src.clear();
    std::size_t raw_end = begin;
    for (std::size_t i = begin; i < text_.size();) {
      const char c = text_[i];
      const bool sign_ok = src.empty() || src.back() == 'e' || src.back() == 'E';
      const bool exponent_ok = !src.empty() && src.find_first_of("0123456789") != std::string::npos;
      if (IsDigit(c) || c == '.' || ((c == '+' || c == '-') && sign_ok) ||
          ((c == 'e' || c == 'E') && exponent_ok)) {
        src.push_back(c);
        raw_end = ++i;
        continue;
      }
      if (c != ' ' && c != '\t') break;
      std::size_t j = i;
      while (j < text_.size() && (text_[j] == ' ' || text_[j] == '\t')) ++j;
      if (src.empty() || j == text_.size() || !(IsDigit(text_[j]) || text_[j] == '.')) break;
      i = j;
    }
    std::size_t end = 0;
    if (end < src.size() && (src[end] == '+' || src[end] == '-')) ++end;
    const std::size_t digits_begin = end;
    bool any_digit = false;
    while (end < src.size() && IsDigit(src[end])) ++end, any_digit = true;
    if (end < src.size() && src[end] == '.') {
      ++end;
      while (end < src.size() && IsDigit(src[end])) ++end, any_digit = true;
    }
    // Anything glued to the number that cannot start the next word makes it
    // malformed: a second '.', an exponent, "nan"/"inf" spelled out.
    const std::size_t tail = src.size();
    const std::string_view number(src);
    if (!any_digit) {
      std::string_view rest = text_.substr(begin + digits_begin, 3);
      std::string lowered;
      for (char ch : rest) lowered += static_cast<char>(ch | 0x20);
      if (lowered == "nan" || lowered == "inf") {
        return ErrorAt(letter_pos, std::string("number after '") + letter +
                                       "' is not finite: '" +
                                       std::string(text_.substr(begin, digits_begin + 3)) + "'");
      }
      return ErrorAt(letter_pos, std::string("missing number after '") + letter + "'");
    }
    if (tail != end) {
      double value = 0.0;
      const auto [ptr, ec] = std::from_chars(number.data(), number.data() + number.size(), value);
      if (ec == std::errc::result_out_of_range && ptr == number.data() + number.size()) {
        return ErrorAt(letter_pos, "number '" + std::string(number) + "' after '" + letter +
                                       "' " + OutOfRangeText(number));
      }
      return ErrorAt(letter_pos,
                     "malformed number '" + std::string(number) + "' after '" + letter + "'");
    }
    Word word;
    word.letter = letter;
    word.column = static_cast<std::uint32_t>(letter_pos + 1);
    word.number_begin = static_cast<std::uint32_t>(begin);
    if (raw_end - begin > 0xFFFF) return ErrorAt(letter_pos, "number too long");
    word.number_length = static_cast<std::uint16_t>(raw_end - begin);
    const char* first = src.data();
    if (*first == '+') ++first;  // from_chars does not take a leading '+'
    const auto [ptr, ec] = std::from_chars(first, src.data() + end, word.value);
    if (ec == std::errc::result_out_of_range || !std::isfinite(word.value)) {
      return ErrorAt(letter_pos, "number '" + std::string(number) + "' after '" + letter +
                                     "' " + OutOfRangeText(number));
    }
    if (ec != std::errc() || ptr != src.data() + end) {
      return ErrorAt(letter_pos,
                     "malformed number '" + std::string(number) + "' after '" + letter + "'");
    }
    words_->push_back(word);
    pos_ = raw_end;
    if (letter == 'O') ParseOKeyword();
    return Status::Ok();
  }

  // `O100 sub`, `o100 call`...: the keyword after an O number.
  void ParseOKeyword() {
    SkipSpaces();
    std::size_t end = pos_;
    while (end < text_.size() && IsAlpha(text_[end])) ++end;
    if (end - pos_ < 2) return;  // a single letter is the next word
    for (std::size_t i = pos_; i < end; ++i) {
      block_->o_keyword += static_cast<char>(text_[i] | 0x20);
    }
    pos_ = end;
  }

  std::string_view text_;
  const std::string& source_name_;
  int line_;
  Block* block_;
  std::vector<Word>* words_;
  std::size_t pos_ = 0;
  std::string number_chars_;  // the current number without spaces (reused)
};

}  // namespace

Status ParseLine(std::string_view line_text, const std::string& source_name, int line,
                 Block* block, std::vector<Word>* words) {
  block->raw = line_text;
  block->line = line;
  block->kind = Block::Kind::kCode;
  block->block_delete = false;
  block->first_word = static_cast<std::uint32_t>(words->size());
  block->comments.clear();
  block->o_keyword.clear();
  Status status = LineParser(line_text, source_name, line, block, words).Parse();
  block->num_words = static_cast<std::uint32_t>(words->size() - block->first_word);
  return status;
}

namespace {

// M2 or M30 in a block that is always executed.
bool EndsProgram(const Block& block, const std::vector<Word>& words) {
  if (block.kind != Block::Kind::kCode || block.block_delete) return false;
  for (std::uint32_t i = block.first_word; i < block.first_word + block.num_words; ++i) {
    if (words[i].letter == 'M' && (words[i].value == 2.0 || words[i].value == 30.0)) return true;
  }
  return false;
}

// Old Mac files end lines with CR alone; read as one line, their first
// error would name a word far from its real place.
Status CheckNotCrOnly(std::string_view text, const std::string& source_name) {
  if (std::memchr(text.data(), '\n', text.size()) != nullptr) return Status::Ok();
  const std::size_t cr = text.find('\r');
  if (cr == std::string_view::npos || text.find_first_not_of(" \t\r", cr) == std::string_view::npos) {
    return Status::Ok();
  }
  return Status::InvalidInputAt(
      SourceLocation{source_name, 1, static_cast<int>(cr) + 1},
      "line endings are CR only (old Mac text): rs274 and tpfit would read the whole file as "
      "one line; convert them first, e.g. tr '\\r' '\\n'");
}

}  // namespace

Status ParseBlocks(std::string_view source_text, const std::string& source_name,
                   Program* program) {
  return ParseBlocks(std::make_shared<const std::string>(source_text), source_name, program);
}

Status ParseBlocks(std::shared_ptr<const std::string> source_text, const std::string& source_name,
                   Program* program) {
  program->source_name = source_name;
  program->text = std::move(source_text);
  const std::string_view text(*program->text);
  program->blocks.clear();
  program->words.clear();
  program->has_program_end = false;
  if (Status s = CheckNotCrOnly(text, source_name); !s.ok()) return s;
  // One block per line: count them first so the block list is allocated once.
  std::size_t num_lines = 1;
  for (const char* p = text.data(); (p = static_cast<const char*>(std::memchr(
                                         p, '\n', text.data() + text.size() - p))) != nullptr;
       ++p) {
    ++num_lines;
  }
  program->blocks.reserve(num_lines);
  // About one word per four characters of G-code; a guess, not a limit.
  program->words.reserve(text.size() / 4 + 16);
  std::size_t num_lf = 0;
  std::size_t num_crlf = 0;
  std::size_t pos = 0;
  int line = 0;
  bool seen_content = false;  // a non-blank line before this one
  while (pos < text.size()) {
    ++line;
    const void* found = std::memchr(text.data() + pos, '\n', text.size() - pos);
    std::size_t end = found ? static_cast<const char*>(found) - text.data() : text.size();
    LineEnding ending = found ? LineEnding::kLf : LineEnding::kNone;
    std::size_t next = found ? end + 1 : end;
    if (found && end > pos && text[end - 1] == '\r') {
      ending = LineEnding::kCrLf;
      --end;
    }
    if (ending == LineEnding::kLf) ++num_lf;
    if (ending == LineEnding::kCrLf) ++num_crlf;
    Block& block = program->blocks.emplace_back();
    block.ending = ending;
    const std::string_view line_text = text.substr(pos, end - pos);
    pos = next;
    if (program->has_program_end) {  // kept verbatim, not read (as rs274 does)
      block.raw = line_text;
      block.line = line;
      block.kind = Block::Kind::kAfterEnd;
      block.first_word = static_cast<std::uint32_t>(program->words.size());
      continue;
    }
    Status status = ParseLine(line_text, source_name, line, &block, &program->words);
    if (!status.ok()) return status;
    // A `%` after anything else closes the program; the first one opens it.
    if (block.kind == Block::Kind::kPercent) {
      program->has_program_end = seen_content;
    } else if (EndsProgram(block, program->words)) {
      program->has_program_end = true;
    }
    if (line_text.find_first_not_of(" \t\r") != std::string_view::npos) seen_content = true;
  }
  program->dominant_line_ending = num_crlf > num_lf ? LineEnding::kCrLf : LineEnding::kLf;
  return Status::Ok();
}

}  // namespace tpfit

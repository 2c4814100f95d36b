#include "io/gcode_writer.h"

#include <cmath>
#include <cstdio>

#include "base/atomic_file.h"

namespace tpfit {
namespace {

constexpr int kMaxDecimals = 9;

const char* EndingText(LineEnding ending) {
  switch (ending) {
    case LineEnding::kLf:
      return "\n";
    case LineEnding::kCrLf:
      return "\r\n";
    case LineEnding::kNone:
      return "";
  }
  return "\n";
}

std::string CommentText(const std::string& text) {
  std::string out = "(";
  for (char c : text) out += c == '(' ? '[' : c == ')' ? ']' : (c == '\n' || c == '\r') ? ' ' : c;
  return out + ")";
}

}  // namespace

bool WriterOptions::IsValid(std::string* why) const {
  const auto bad = [&](const char* field) {
    *why = std::string(field) + " must be in [0, " + std::to_string(kMaxDecimals) + "]";
    return false;
  };
  if (decimals_mm < 0 || decimals_mm > kMaxDecimals) return bad("decimals_mm");
  if (decimals_inch < 0 || decimals_inch > kMaxDecimals) return bad("decimals_inch");
  if (feed_decimals < 0 || feed_decimals > kMaxDecimals) return bad("feed_decimals");
  return true;
}

std::string FormatNumber(double value, int decimals, bool trim) {
  char text[64];
  std::snprintf(text, sizeof(text), "%.*f", decimals, value);
  std::string out(text);
  if (trim && out.find('.') != std::string::npos) {
    while (!out.empty() && out.back() == '0') out.pop_back();
    if (!out.empty() && out.back() == '.') out.pop_back();
  }
  if (out == "-0" || out.find_first_not_of("-0.") == std::string::npos) {
    if (out[0] == '-') out.erase(0, 1);
  }
  return out;
}

Status WriteProgramToString(const Program& program, const RunLineReplacements& replacements,
                            std::string* out) {
  out->clear();
  const ToolPath& path = program.toolpath;
  for (const auto& [run_index, lines] : replacements) {
    if (run_index >= path.runs.size()) {
      return Status::InvalidInput("replacement for G1 run " + std::to_string(run_index) +
                                  " but the program has " + std::to_string(path.runs.size()));
    }
  }
  const char* new_line = EndingText(program.dominant_line_ending);
  for (const ToolPathItem& item : path.items) {
    const auto it = item.kind == ToolPathItem::Kind::kG1Run ? replacements.find(item.run_index)
                                                            : replacements.end();
    if (it == replacements.end()) {
      for (std::size_t b = item.first_block; b <= item.last_block; ++b) {
        const Block& block = program.blocks[b];
        out->append(block.raw);
        out->append(EndingText(block.ending));
      }
      continue;
    }
    const std::vector<std::string>& lines = it->second;
    // Keep the final-newline state when the replaced run ends the file.
    const bool last_in_file = item.last_block + 1 == program.blocks.size() &&
                              program.blocks[item.last_block].ending == LineEnding::kNone;
    for (std::size_t k = 0; k < lines.size(); ++k) {
      out->append(lines[k]);
      out->append(last_in_file && k + 1 == lines.size() ? "" : new_line);
    }
  }
  return Status::Ok();
}

Status FormatG1Replacement(const Program& program, std::size_t run_index,
                           const G1Replacement& replacement, const WriterOptions& options,
                           std::vector<std::string>* lines) {
  std::string why;
  if (!options.IsValid(&why)) return Status::InvalidInput("writer options: " + why);
  if (run_index >= program.toolpath.runs.size()) {
    return Status::InvalidInput("no G1 run " + std::to_string(run_index));
  }
  const G1Run& run = program.toolpath.runs[run_index];
  const std::string where = "G1 run " + std::to_string(run_index) + ": ";
  if (replacement.points_mm.empty()) return Status::InvalidInput(where + "replacement has no points");
  if (replacement.feed_mm_per_min.size() != replacement.points_mm.size()) {
    return Status::InvalidInput(where + "replacement needs one feed per point");
  }
  const LengthUnits units = run.units;
  const int decimals = units == LengthUnits::kInch ? options.decimals_inch : options.decimals_mm;
  const double half_unit_mm = ToMillimetres(0.5 * std::pow(10.0, -decimals), units);
  if ((replacement.points_mm.back() - run.points_mm.back()).cwiseAbs().maxCoeff() >
      half_unit_mm + 1e-12) {
    return Status::InvalidInput(where + "replacement does not end at the run's end point");
  }
  for (std::size_t k = 0; k < replacement.points_mm.size(); ++k) {
    if (!replacement.points_mm[k].allFinite() || !std::isfinite(replacement.feed_mm_per_min[k]) ||
        replacement.feed_mm_per_min[k] <= 0.0) {
      return Status::InvalidInput(where + "point or feed " + std::to_string(k) +
                                  " is not finite and positive");
    }
  }
  lines->clear();
  for (const std::string& comment : replacement.header_comments) {
    lines->push_back(CommentText(comment));
  }
  static constexpr char kAxes[3] = {'X', 'Y', 'Z'};
  std::string printed[3];
  std::string printed_feed;
  for (std::size_t k = 0; k < replacement.points_mm.size(); ++k) {
    std::string line = (k == 0 || options.repeat_g1) ? "G1" : "";
    for (int a = 0; a < 3; ++a) {
      std::string value = FormatNumber(FromMillimetres(replacement.points_mm[k][a], units),
                                       decimals, options.trim_trailing_zeros);
      if (k == 0 || !options.omit_unchanged_axes || value != printed[a]) {
        if (!line.empty()) line += ' ';
        line += kAxes[a] + value;
      }
      printed[a] = std::move(value);
    }
    std::string feed = FormatNumber(FromMillimetres(replacement.feed_mm_per_min[k], units),
                                    options.feed_decimals, options.trim_trailing_zeros);
    if (k == 0 || feed != printed_feed) {
      if (!line.empty()) line += ' ';
      line += 'F' + feed;
      printed_feed = std::move(feed);
    }
    if (line.empty()) line = "G1";  // the point repeats the previous one exactly
    lines->push_back(std::move(line));
  }
  // Later blocks may rely on the modal feed the original run left behind.
  const std::string original_feed =
      FormatNumber(FromMillimetres(run.feed_mm_per_min.back(), units), options.feed_decimals,
                   options.trim_trailing_zeros);
  if (original_feed != printed_feed) lines->push_back("F" + original_feed);
  return Status::Ok();
}

Status WriteProgramToString(const Program& program, const RunG1Replacements& replacements,
                            const WriterOptions& options, std::string* out) {
  RunLineReplacements lines;
  for (const auto& [run_index, replacement] : replacements) {
    Status status =
        FormatG1Replacement(program, run_index, replacement, options, &lines[run_index]);
    if (!status.ok()) return status;
  }
  return WriteProgramToString(program, lines, out);
}

Status WriteProgramFile(const Program& program, const RunG1Replacements& replacements,
                        const WriterOptions& options, const std::string& path) {
  std::string text;
  Status status = WriteProgramToString(program, replacements, options, &text);
  if (!status.ok()) return status;
  return WriteFileAtomically(path, text);
}

}  // namespace tpfit

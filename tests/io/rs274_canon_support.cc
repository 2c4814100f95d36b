#include "tests/io/rs274_canon_support.h"

#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>

#include "io/arc_geometry.h"

namespace tpfit::testing {
namespace {

std::vector<double> Arguments(const std::string& line, std::size_t open) {
  std::vector<double> values;
  const std::size_t close = line.rfind(')');
  std::string inner = line.substr(open + 1, close - open - 1);
  std::stringstream s(inner);
  std::string item;
  while (std::getline(s, item, ',')) values.push_back(std::strtod(item.c_str(), nullptr));
  return values;
}

Move::Kind ExpectedKind(const CanonMove& c) {
  switch (c.kind) {
    case CanonMove::Kind::kTraverse:
      return Move::Kind::kRapid;
    case CanonMove::Kind::kFeed:
      return Move::Kind::kLinear;
    case CanonMove::Kind::kArc:
      return c.rotation < 0 ? Move::Kind::kArcClockwise : Move::Kind::kArcCounterClockwise;
  }
  return Move::Kind::kOther;
}

bool Close(double ours_mm, double theirs, LengthUnits units) {
  return std::abs(FromMillimetres(ours_mm, units) - theirs) <= kCanonRounding + kCanonSlack;
}

void CompareOne(const Program& program, const Move& move, const CanonMove& c,
                std::vector<std::string>* problems) {
  const Block& block = program.blocks[move.block_index];
  const std::string where = program.source_name + ":" + std::to_string(block.line) + " '" +
                            std::string(block.raw) + "': ";
  if (move.kind != ExpectedKind(c)) {
    problems->push_back(where + "kind differs from rs274");
    return;
  }
  for (int a = 0; a < 3; ++a) {
    if (!(move.end_known & (1u << a))) continue;
    if (!Close(move.end_mm[a], c.end[a], c.units)) {
      problems->push_back(where + "end axis " + "XYZ"[a] + " ours " +
                          std::to_string(FromMillimetres(move.end_mm[a], c.units)) + " rs274 " +
                          std::to_string(c.end[a]));
    }
  }
  if (c.kind == CanonMove::Kind::kArc && move.StartKnown()) {
    const PlaneAxes axes = AxesOf(c.plane);
    for (const int a : {axes.first, axes.second}) {
      if (!Close(move.center_mm[a], c.center[a], c.units)) {
        problems->push_back(where + "centre axis " + "XYZ"[a] + " differs from rs274");
      }
    }
    if (move.turns != std::abs(c.rotation)) problems->push_back(where + "turns differ");
  }
}

}  // namespace

std::vector<CanonMove> ParseCanon(const std::string& text) {
  std::vector<CanonMove> moves;
  LengthUnits units = LengthUnits::kMillimetre;
  Plane plane = Plane::kXY;
  std::stringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::size_t pos = line.find('N');
    if (pos == std::string::npos) continue;
    int n = -1;
    ++pos;
    if (pos < line.size() && line[pos] == '.') {
      while (pos < line.size() && line[pos] == '.') ++pos;
    } else {
      const std::size_t digits = pos;
      while (pos < line.size() && std::isdigit(static_cast<unsigned char>(line[pos]))) ++pos;
      n = std::atoi(line.substr(digits, pos - digits).c_str());
    }
    while (pos < line.size() && line[pos] == ' ') ++pos;
    const std::size_t open = line.find('(', pos);
    if (open == std::string::npos) continue;
    const std::string command = line.substr(pos, open - pos);
    if (command == "USE_LENGTH_UNITS") {
      units = line.find("CANON_UNITS_INCHES") != std::string::npos ? LengthUnits::kInch
                                                                 : LengthUnits::kMillimetre;
    } else if (command == "SELECT_PLANE") {
      plane = line.find("CANON_PLANE_XZ") != std::string::npos   ? Plane::kZX
              : line.find("CANON_PLANE_YZ") != std::string::npos ? Plane::kYZ
                                                                  : Plane::kXY;
    } else if (command == "STRAIGHT_TRAVERSE" || command == "STRAIGHT_FEED") {
      const std::vector<double> v = Arguments(line, open);
      CanonMove move;
      move.kind = command == "STRAIGHT_FEED" ? CanonMove::Kind::kFeed : CanonMove::Kind::kTraverse;
      move.n = n;
      move.end = Eigen::Vector3d(v[0], v[1], v[2]);
      move.units = units;
      move.plane = plane;
      moves.push_back(move);
    } else if (command == "ARC_FEED") {
      const std::vector<double> v = Arguments(line, open);
      const PlaneAxes axes = AxesOf(plane);
      CanonMove move;
      move.kind = CanonMove::Kind::kArc;
      move.n = n;
      move.end[axes.first] = v[0];
      move.end[axes.second] = v[1];
      move.center[axes.first] = v[2];
      move.center[axes.second] = v[3];
      move.rotation = static_cast<int>(v[4]);
      move.end[axes.normal] = v[5];
      move.units = units;
      move.plane = plane;
      moves.push_back(move);
    }
  }
  return moves;
}

std::size_t CompareWithCanon(const Program& program, const std::vector<CanonMove>& canon,
                             bool match_by_line, std::vector<std::string>* errors,
                             std::size_t max_errors) {
  std::vector<std::string> problems;
  std::vector<const Move*> ours;
  for (const Move& move : program.moves) {
    if (move.kind != Move::Kind::kOther) ours.push_back(&move);
  }
  std::size_t compared = 0;
  if (!match_by_line) {
    if (ours.size() != canon.size()) {
      problems.push_back("move count: ours " + std::to_string(ours.size()) + ", rs274 " +
                         std::to_string(canon.size()));
    }
    for (std::size_t i = 0; i < std::min(ours.size(), canon.size()); ++i, ++compared) {
      CompareOne(program, *ours[i], canon[i], &problems);
    }
  } else {
    std::multimap<int, const CanonMove*> by_line;
    for (const CanonMove& c : canon) by_line.emplace(c.n, &c);
    std::map<int, const Move*> our_lines;
    for (const Move& move : program.moves) our_lines[program.blocks[move.block_index].line] = &move;
    for (const Move* move : ours) {
      const int line = program.blocks[move->block_index].line;
      const auto [first, last] = by_line.equal_range(line);
      if (std::distance(first, last) != 1) {
        problems.push_back(program.source_name + ":" + std::to_string(line) + ": rs274 has " +
                           std::to_string(std::distance(first, last)) + " moves, ours 1");
        continue;
      }
      CompareOne(program, *move, *first->second, &problems);
      ++compared;
    }
    // Every rs274 motion must come from a line where we have a move too
    // (G28/G53 lines, kOther for us, may give several).
    for (const CanonMove& c : canon) {
      if (our_lines.count(c.n) == 0) {
        problems.push_back(program.source_name + ":" + std::to_string(c.n) +
                           ": rs274 moves, our reader has no move there");
      }
    }
  }
  for (std::size_t i = 0; i < problems.size() && i < max_errors; ++i) errors->push_back(problems[i]);
  if (problems.size() > max_errors) {
    errors->push_back("... " + std::to_string(problems.size() - max_errors) + " more");
  }
  return compared;
}

std::string NumberLinesForRs274(const std::string& text) {
  std::string out;
  std::stringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::size_t pos = line.find_first_not_of(" \t");
    if (pos != std::string::npos && line[pos] == '%') {
      out += line + "\n";
      continue;
    }
    std::string prefix;
    if (pos != std::string::npos && line[pos] == '/') {
      prefix = "/";
      ++pos;
    }
    std::string rest = pos == std::string::npos ? std::string() : line.substr(pos);
    if (!rest.empty() && (rest[0] == 'N' || rest[0] == 'n')) {
      std::size_t end = 1;
      while (end < rest.size() && std::isdigit(static_cast<unsigned char>(rest[end]))) ++end;
      rest = rest.substr(end);
    }
    out += prefix + "N" + std::to_string(number) + " " + rest + "\n";
  }
  return out;
}

}  // namespace tpfit::testing

#include "io/machine_state.h"

#include <cmath>
#include <limits>
#include <optional>

#include "io/arc_geometry.h"
#include "io/word_limits.h"

namespace tpfit {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr const char* kAxisNames = "XYZ";

std::string UnknownAxesText(std::uint8_t known) {
  std::string out;
  for (int a = 0; a < 3; ++a) {
    if (!(known & (1u << a))) {
      if (!out.empty()) out += ", ";
      out += kAxisNames[a];
    }
  }
  return out;
}

}  // namespace

struct MachineState::BlockWords {
  struct Letter {
    bool present = false;
    double value = 0.0;
    std::uint32_t column = 0;
  };
  struct Code {
    bool present = false;
    GCodeInfo info{};
    std::uint32_t column = 0;
  };
  std::array<Letter, 26> letters;
  std::array<Code, kNumModalGroups> groups;
  std::uint32_t first_column = 1;

  const Letter& Get(char c) const { return letters[c - 'A']; }
  bool Has(char c) const { return letters[c - 'A'].present; }
  const Code& Group(ModalGroup g) const { return groups[static_cast<int>(g)]; }
  bool HasXyz() const { return Has('X') || Has('Y') || Has('Z'); }
  bool HasOtherAxes() const {
    return Has('A') || Has('B') || Has('C') || Has('U') || Has('V') || Has('W');
  }
  std::uint8_t NamedAxes() const {
    return static_cast<std::uint8_t>((Has('X') ? 1 : 0) | (Has('Y') ? 2 : 0) | (Has('Z') ? 4 : 0));
  }
};

Status MachineState::Fail(const Block& block, std::uint32_t column,
                          const std::string& what) const {
  return Status::InvalidInputAt(
      SourceLocation{source_name_, block.line, static_cast<int>(column)}, what);
}

Status MachineState::CollectWords(const Block& block, WordRange block_words,
                                  BlockWords* words) const {
  if (!block_words.empty()) words->first_column = block_words.front().column;
  for (const Word& word : block_words) {
    if (word.letter == 'G') {
      const std::optional<GCodeInfo> info = LookupGCode(word.value);
      if (!info) {
        return Fail(block, word.column,
                    "unknown G code 'G" + std::string(block.NumberText(word)) + "'");
      }
      BlockWords::Code& slot = words->groups[static_cast<int>(info->group)];
      // CAM headers write "G00 ... G80": rs274 accepts G80 beside another
      // motion code, and the other code is the one that sets the mode.
      if (slot.present && info->group == ModalGroup::kMotion &&
          (slot.info.code == GCode::kCancelMotion || info->code == GCode::kCancelMotion)) {
        if (info->code != GCode::kCancelMotion) slot = {true, *info, word.column};
        continue;
      }
      if (slot.present) {
        return Fail(block, word.column,
                    "two G codes of the same modal group in one block ('G" +
                        std::string(block.NumberText(word)) + "')");
      }
      if (info->code == GCode::kLatheDiameter) {
        return Fail(block, word.column,
                    "G7 (lathe diameter mode) is not supported: X words would be diameters");
      }
      slot = {true, *info, word.column};
      continue;
    }
    if (word.letter == 'M') {  // M codes pass through, except those that change state
      if (const auto why = CheckMCode(word.value)) return Fail(block, word.column, *why);
      continue;
    }
    BlockWords::Letter& slot = words->letters[word.letter - 'A'];
    if (slot.present) {
      return Fail(block, word.column, std::string("repeated '") + word.letter + "' word");
    }
    slot = {true, word.value, word.column};
  }
  // Ranges are checked in the units this block is read in (a G20/G21 in it
  // applies to its own words).
  LengthUnits units = units_;
  if (const auto& g = words->Group(ModalGroup::kUnits); g.present) {
    units = g.info.code == GCode::kInch ? LengthUnits::kInch : LengthUnits::kMillimetre;
  }
  for (const Word& word : block_words) {
    if (word.letter == 'G' || word.letter == 'M') continue;
    if (const auto why =
            CheckWordRange(word.letter, word.value, units, block.NumberText(word))) {
      return Fail(block, word.column, *why);
    }
  }
  return Status::Ok();
}

void MachineState::ApplyModes(const BlockWords& words) {
  if (const auto& g = words.Group(ModalGroup::kUnits); g.present) {
    units_ = g.info.code == GCode::kInch ? LengthUnits::kInch : LengthUnits::kMillimetre;
  }
  // F is read after G20/G21 of the same block, in the units now active.
  if (words.Has('F')) feed_mm_per_min_ = ToMillimetres(words.Get('F').value, units_);
  if (const auto& g = words.Group(ModalGroup::kPlane); g.present) {
    plane_ = g.info.code == GCode::kPlaneXY   ? Plane::kXY
             : g.info.code == GCode::kPlaneZX ? Plane::kZX
                                              : Plane::kYZ;
  }
  if (const auto& g = words.Group(ModalGroup::kCutterComp); g.present) {
    cutter_compensation_ = g.info.code != GCode::kCutterCompOff;
  }
  if (const auto& g = words.Group(ModalGroup::kCoordinateSystem); g.present) {
    static constexpr int kFirstTenths = 540;
    const int system = g.info.tenths < 591 ? (g.info.tenths - kFirstTenths) / 10 + 1
                                           : 6 + (g.info.tenths - 590);
    if (system != coordinate_system_) MakeUnknown(Move::kAllAxes);
    coordinate_system_ = system;
  }
  if (const auto& g = words.Group(ModalGroup::kDistance); g.present) {
    absolute_ = g.info.code == GCode::kAbsolute;
  }
  if (const auto& g = words.Group(ModalGroup::kArcDistance); g.present) {
    arc_absolute_ = g.info.code == GCode::kArcAbsolute;
  }
  if (const auto& g = words.Group(ModalGroup::kFeedMode); g.present) {
    units_per_minute_feed_ = g.info.code == GCode::kUnitsPerMinuteFeed;
  }
}

void MachineState::MakeUnknown(std::uint8_t axes) {
  for (int a = 0; a < 3; ++a) {
    if (axes & (1u << a)) position_mm_[a] = kNaN;
  }
  known_ &= static_cast<std::uint8_t>(~axes);
}

void MachineState::Target(const BlockWords& words, bool machine_coordinates, Eigen::Vector3d* end,
                          std::uint8_t* end_known) const {
  *end = position_mm_;
  *end_known = known_;
  for (int a = 0; a < 3; ++a) {
    const BlockWords::Letter& w = words.Get(kAxisNames[a]);
    if (!w.present) continue;
    const double value_mm = ToMillimetres(w.value, units_);
    if (machine_coordinates) {
      (*end)[a] = kNaN;
      *end_known &= static_cast<std::uint8_t>(~(1u << a));
    } else if (absolute_) {
      (*end)[a] = value_mm;
      *end_known |= static_cast<std::uint8_t>(1u << a);
    } else {
      (*end)[a] += value_mm;  // NaN stays NaN: unknown + offset is unknown
    }
  }
}

Move MachineState::NewMove(Move::Kind kind, std::size_t block_index) const {
  Move move;
  move.block_index = block_index;
  move.kind = kind;
  move.start_mm = position_mm_;
  move.start_known = known_;
  move.plane = plane_;
  move.feed_mm_per_min = feed_mm_per_min_;
  move.units = units_;
  move.absolute_distance = absolute_;
  move.units_per_minute_feed = units_per_minute_feed_;
  move.cutter_compensation = cutter_compensation_;
  return move;
}

Status MachineState::ApplyNonModal(const BlockWords& words,
                                   std::size_t block_index, std::vector<Move>* moves,
                                   bool* axes_consumed) {
  const BlockWords::Code& g = words.Group(ModalGroup::kNonModal);
  if (!g.present) return Status::Ok();
  const std::uint8_t named = words.NamedAxes();
  switch (g.info.code) {
    case GCode::kHome:
    case GCode::kSecondaryHome: {
      *axes_consumed = true;
      Move move = NewMove(Move::Kind::kOther, block_index);
      MakeUnknown(named == 0 ? Move::kAllAxes : named);
      move.end_mm = position_mm_;
      move.end_known = known_;
      moves->push_back(move);
      return Status::Ok();
    }
    case GCode::kSetAxisOffset:
      *axes_consumed = true;
      for (int a = 0; a < 3; ++a) {
        const BlockWords::Letter& w = words.Get(kAxisNames[a]);
        if (!w.present) continue;
        position_mm_[a] = ToMillimetres(w.value, units_);
        known_ |= static_cast<std::uint8_t>(1u << a);
      }
      return Status::Ok();
    case GCode::kResetAxisOffset:
      MakeUnknown(Move::kAllAxes);
      return Status::Ok();
    case GCode::kSetOffsets: {
      *axes_consumed = true;
      if (!words.Has('L') || !words.Has('P')) return Status::Ok();
      const long l = std::lround(words.Get('L').value);
      const long p = std::lround(words.Get('P').value);
      const bool active = p == 0 || p == coordinate_system_;
      if (!active) return Status::Ok();
      if (l == 2) MakeUnknown(named);
      if (l == 20) {
        for (int a = 0; a < 3; ++a) {
          const BlockWords::Letter& w = words.Get(kAxisNames[a]);
          if (!w.present) continue;
          position_mm_[a] = ToMillimetres(w.value, units_);
          known_ |= static_cast<std::uint8_t>(1u << a);
        }
      }
      return Status::Ok();
    }
    case GCode::kMachineCoordinates:
      return Status::Ok();  // handled with the motion it modifies
    default:  // G4, G28.1, G30.1: no motion
      *axes_consumed = g.info.code != GCode::kDwell;
      return Status::Ok();
  }
}

Status MachineState::ComputeArc(const Block& block, const BlockWords& words, Move* move) {
  const PlaneAxes axes = AxesOf(plane_);
  const std::uint32_t column = words.Group(ModalGroup::kMotion).present
                                   ? words.Group(ModalGroup::kMotion).column
                                   : words.first_column;
  static constexpr char kOffsetLetters[3] = {'I', 'J', 'K'};
  const char first_offset = kOffsetLetters[axes.first];
  const char second_offset = kOffsetLetters[axes.second];
  const bool has_offsets = words.Has(first_offset) || words.Has(second_offset);
  const bool has_radius = words.Has('R');
  if (!has_offsets && !has_radius) {
    return Fail(block, column,
                std::string("arc with no centre: R, ") + first_offset + " and " + second_offset +
                    " words all missing");
  }
  if (has_offsets && has_radius) {
    return Fail(block, column, "arc gives both R and I/J/K (mixed radius and centre formats)");
  }
  if (words.Has('P')) {
    const double p = words.Get('P').value;
    if (p < 1.0 || p != std::floor(p)) {
      return Fail(block, words.Get('P').column, "arc turn count P must be a positive integer");
    }
    move->turns = static_cast<int>(p);
  }
  const std::uint8_t plane_bits = static_cast<std::uint8_t>((1u << axes.first) | (1u << axes.second));
  if ((move->start_known & plane_bits) != plane_bits || (move->end_known & plane_bits) != plane_bits) {
    move->center_mm.setConstant(kNaN);
    return Status::Ok();  // reported by the caller as a move from an unknown position
  }
  const Eigen::Vector2d start(move->start_mm[axes.first], move->start_mm[axes.second]);
  const Eigen::Vector2d end(move->end_mm[axes.first], move->end_mm[axes.second]);
  Eigen::Vector2d center;
  const bool clockwise = move->kind == Move::Kind::kArcClockwise;
  if (has_radius) {
    std::string why;
    if (!TryArcCenterFromRadius(start, end, ToMillimetres(words.Get('R').value, units_),
                                clockwise, &center, &why)) {
      return Fail(block, words.Get('R').column, why);
    }
  } else {
    const auto offset = [&](char letter, int axis) {
      const double v = words.Has(letter) ? ToMillimetres(words.Get(letter).value, units_) : 0.0;
      return arc_absolute_ ? v : move->start_mm[axis] + v;
    };
    center = Eigen::Vector2d(offset(first_offset, axes.first), offset(second_offset, axes.second));
    if (const auto why = CheckArcRadii(start, end, center, ArcRadiusToleranceMm(units_))) {
      return Fail(block, column, *why);
    }
  }
  move->center_mm = move->start_mm;
  move->center_mm[axes.first] = center.x();
  move->center_mm[axes.second] = center.y();
  return Status::Ok();
}

Status MachineState::ApplyMotion(const Block& block, const BlockWords& words,
                                 std::size_t block_index, std::vector<Move>* moves,
                                 std::vector<std::string>* notes) {
  const BlockWords::Code& g = words.Group(ModalGroup::kMotion);
  if (g.present) {
    switch (g.info.code) {
      case GCode::kCannedCycle:
      case GCode::kSpline:
      case GCode::kQuadraticSpline:
      case GCode::kNurbs:
      case GCode::kNurbsEnd:
      case GCode::kSpindleSync:
        return Fail(block, g.column,
                    "unsupported motion 'G" + std::to_string(g.info.tenths / 10) +
                        (g.info.tenths % 10 ? "." + std::to_string(g.info.tenths % 10) : "") +
                        "' (canned cycles, splines and threading are not read)");
      case GCode::kCancelMotion:
        motion_.reset();
        break;
      default:
        motion_ = g.info.code;
    }
  }
  const bool has_axes = words.HasXyz() || words.HasOtherAxes();
  // An explicit G0/G1 without axis words moves to where the tool is, as in
  // rs274 (CAM writes "G1 F800" to set the feed): a zero-length move.
  const bool explicit_straight = g.present && (g.info.code == GCode::kRapid ||
                                               g.info.code == GCode::kLinear);
  if (!has_axes && !explicit_straight) return Status::Ok();
  if (!motion_) {
    return Fail(block, words.first_column, "axis words with no active motion mode (G0/G1/G2/G3)");
  }
  const bool machine = words.Group(ModalGroup::kNonModal).present &&
                       words.Group(ModalGroup::kNonModal).info.code == GCode::kMachineCoordinates;
  Move::Kind kind = Move::Kind::kOther;
  switch (*motion_) {
    case GCode::kRapid:
      kind = Move::Kind::kRapid;
      break;
    case GCode::kLinear:
      kind = Move::Kind::kLinear;
      break;
    case GCode::kArcClockwise:
      kind = Move::Kind::kArcClockwise;
      break;
    case GCode::kArcCounterClockwise:
      kind = Move::Kind::kArcCounterClockwise;
      break;
    default:  // probes
      kind = Move::Kind::kOther;
  }
  if (machine) kind = Move::Kind::kOther;
  Move move = NewMove(kind, block_index);
  move.moves_other_axes = words.HasOtherAxes();
  Target(words, machine, &move.end_mm, &move.end_known);
  if (*motion_ == GCode::kProbe) {
    move.end_known &= static_cast<std::uint8_t>(~words.NamedAxes());
    for (int a = 0; a < 3; ++a) {
      if (!(move.end_known & (1u << a))) move.end_mm[a] = kNaN;
    }
  }
  if (move.IsArc()) {
    Status status = ComputeArc(block, words, &move);
    if (!status.ok()) return status;
  }
  const bool feed_move = kind == Move::Kind::kLinear || move.IsArc();
  if (feed_move && !move.StartKnown()) {
    notes->push_back(SourceLocation{source_name_, block.line, static_cast<int>(words.first_column)}
                         .ToString() +
                     ": feed move from an unknown position (" + UnknownAxesText(move.start_known) +
                     " unknown); its start is not invented");
  }
  position_mm_ = move.end_mm;
  known_ = move.end_known;
  moves->push_back(move);
  return Status::Ok();
}

Status MachineState::Execute(const Program& program, std::size_t block_index,
                             std::vector<Move>* moves, std::vector<std::string>* notes) {
  const Block& block = program.blocks[block_index];
  const WordRange block_words = program.WordsOf(block);
  if (block.kind != Block::Kind::kCode || block_words.empty()) return Status::Ok();
  if (block.block_delete && block_delete_) return Status::Ok();  // the switch skips it
  if (!block.o_keyword.empty()) {
    return Fail(block, block_words.front().column,
                "O-word control flow '" + block.o_keyword + "' is not supported");
  }
  BlockWords words;
  Status status = CollectWords(block, block_words, &words);
  if (!status.ok()) return status;
  ApplyModes(words);
  bool axes_consumed = false;
  status = ApplyNonModal(words, block_index, moves, &axes_consumed);
  if (!status.ok() || axes_consumed) return status;
  return ApplyMotion(block, words, block_index, moves, notes);
}

}  // namespace tpfit

#pragma once
// Machine-state layer: interprets parsed blocks one after another, keeping
// the modal state (motion mode, units, distance modes, plane, feed, cutter
// compensation, work coordinate system) and the position, and turns each
// block that moves into a Move (program.h) in mm.
//
// Position rules (an axis never set is unknown, not 0):
// - G0/G1/G2/G3 set the axes they name; G91 adds to a known axis and leaves
//   an unknown one unknown.
// - G28/G30 go to a home the program does not state: the axes they name
//   (all three when they name none) become unknown.
// - G53 moves are in machine coordinates: the axes they name become unknown
//   in the work frame.
// - G92 X.. makes the named axes equal to the given values (that is what it
//   means); G92.1/G92.2/G92.3 make all axes unknown.
// - G54-G59.3 selecting a different system makes all axes unknown; selecting
//   the active one changes nothing. G10 L2 on the active system (or P0)
//   makes the named axes unknown; G10 L20 on it sets them to the values.
// - G38.x probes stop at an unknown point: the named axes become unknown.
// Canned cycles (G73, G76, G81-G89), splines (G5.x), G33 and O-word control
// flow, G7 diameter mode, M70-M73 (modal save/restore) and M98/M99
// (subprograms) are rejected as unsupported, and words out of the ranges of
// word_limits.h are rejected. Blocks with `/` are executed when the block
// delete switch is off (rs274's default) and skipped when it is on (rs274
// -b). Everything else (S, T, M, G4, G43, G40, G64, ...) changes no position
// and is kept by the caller as pass-through.

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "base/status.h"
#include "io/gcode_codes.h"
#include "io/program.h"

namespace tpfit {

class MachineState {
 public:
  // `block_delete`: the controller's block delete switch (true skips `/` blocks).
  explicit MachineState(std::string source_name, bool block_delete = false)
      : source_name_(std::move(source_name)), block_delete_(block_delete) {}

  // Interprets block `block_index` of `program` (its parsed blocks and
  // words). Appends the move it makes, if any, to `moves` and anything
  // worth telling to `notes`.
  [[nodiscard]] Status Execute(const Program& program, std::size_t block_index,
                               std::vector<Move>* moves, std::vector<std::string>* notes);

  LengthUnits units() const { return units_; }
  Plane plane() const { return plane_; }
  bool absolute() const { return absolute_; }
  double feed_mm_per_min() const { return feed_mm_per_min_; }
  const Eigen::Vector3d& position_mm() const { return position_mm_; }
  std::uint8_t known_axes() const { return known_; }

 private:
  struct BlockWords;  // the words of one block, by letter and by modal group

  Status Fail(const Block& block, std::uint32_t column, const std::string& what) const;
  Status CollectWords(const Block& block, WordRange block_words, BlockWords* words) const;
  void ApplyModes(const BlockWords& words);
  Status ApplyNonModal(const BlockWords& words, std::size_t block_index,
                       std::vector<Move>* moves, bool* axes_consumed);
  Status ApplyMotion(const Block& block, const BlockWords& words, std::size_t block_index,
                     std::vector<Move>* moves, std::vector<std::string>* notes);
  Status ComputeArc(const Block& block, const BlockWords& words, Move* move);
  // The target of a motion: named axes (converted, G90/G91) over the
  // current position.
  void Target(const BlockWords& words, bool machine_coordinates, Eigen::Vector3d* end,
              std::uint8_t* end_known) const;
  void MakeUnknown(std::uint8_t axes);
  Move NewMove(Move::Kind kind, std::size_t block_index) const;

  std::string source_name_;
  bool block_delete_ = false;
  LengthUnits units_ = LengthUnits::kMillimetre;
  Plane plane_ = Plane::kXY;
  bool absolute_ = true;
  bool arc_absolute_ = false;  // G90.1
  bool units_per_minute_feed_ = true;
  bool cutter_compensation_ = false;
  int coordinate_system_ = 1;  // 1 = G54 ... 9 = G59.3
  std::optional<GCode> motion_;  // none until the program sets one
  double feed_mm_per_min_ = 0.0;
  Eigen::Vector3d position_mm_ = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  std::uint8_t known_ = 0;
};

}  // namespace tpfit

// Machine-state layer alone: parsed blocks in, moves out (no tool path).
#include "io/machine_state.h"

#include <gtest/gtest.h>

#include <cmath>

#include "io/gcode_parser.h"

namespace tpfit {
namespace {

constexpr double kExactMm = 1e-12;

struct Trace {
  Status status;
  std::vector<Move> moves;
  std::vector<std::string> notes;
};

Trace Execute(const std::string& text) {
  Program program;
  Trace run;
  run.status = ParseBlocks(text, "m.ngc", &program);
  if (!run.status.ok()) return run;
  MachineState state("m.ngc");
  for (std::size_t i = 0; i < program.blocks.size() && run.status.ok(); ++i) {
    run.status = state.Execute(program, i, &run.moves, &run.notes);
  }
  return run;
}

Trace ExecuteOk(const std::string& text) {
  Trace run = Execute(text);
  EXPECT_TRUE(run.status.ok()) << run.status.message();
  return run;
}

std::string ErrorOf(const std::string& text) {
  const Trace run = Execute(text);
  EXPECT_FALSE(run.status.ok()) << "accepted: " << text;
  return run.status.message();
}

void ExpectPoint(const Eigen::Vector3d& p, double x, double y, double z, double tol) {
  EXPECT_NEAR(p.x(), x, tol);
  EXPECT_NEAR(p.y(), y, tol);
  EXPECT_NEAR(p.z(), z, tol);
}

TEST(MachineState, ModalMotionContinuesOnLinesWithSomeOrNoAxes) {
  const Trace r = ExecuteOk("G0 X0 Y0 Z5\nG1 Z-1 F300\nX10\nY5 F600\nS1000\nX1 Y2\n");
  ASSERT_EQ(r.moves.size(), 5u);  // the S line makes no move
  EXPECT_EQ(r.moves[0].kind, Move::Kind::kRapid);
  EXPECT_EQ(r.moves[2].kind, Move::Kind::kLinear);
  ExpectPoint(r.moves[2].end_mm, 10, 0, -1, kExactMm);
  ExpectPoint(r.moves[3].end_mm, 10, 5, -1, kExactMm);
  EXPECT_EQ(r.moves[3].feed_mm_per_min, 600.0);
  ExpectPoint(r.moves[4].start_mm, 10, 5, -1, kExactMm);
  EXPECT_EQ(r.moves[4].block_index, 5u);
}

TEST(MachineState, AxisNeverSetIsUnknownNotZero) {
  const Trace r = ExecuteOk("G0 X1\nG1 Y2 F100\nZ3\nX4\n");
  ASSERT_EQ(r.moves.size(), 4u);
  EXPECT_EQ(r.moves[0].end_known, 0b001);
  EXPECT_TRUE(std::isnan(r.moves[0].end_mm.y()));
  EXPECT_EQ(r.moves[1].end_known, 0b011);
  EXPECT_FALSE(r.moves[1].StartKnown());
  EXPECT_TRUE(r.moves[2].EndKnown());
  EXPECT_TRUE(r.moves[3].StartKnown());
  // The two feed moves from an unknown position are reported, once each.
  ASSERT_EQ(r.notes.size(), 2u);
  EXPECT_EQ(r.notes[0],
            "m.ngc:2:1: feed move from an unknown position (Y, Z unknown); its start is not "
            "invented");
}

TEST(MachineState, InchProgramsAreConvertedToMillimetres) {
  const Trace r = ExecuteOk("G20 G0 X1 Y2 Z0.5\nG1 X2 F10\nG21 G1 X3\n");
  ASSERT_EQ(r.moves.size(), 3u);
  ExpectPoint(r.moves[0].end_mm, 25.4, 50.8, 12.7, kExactMm);
  EXPECT_EQ(r.moves[1].units, LengthUnits::kInch);
  EXPECT_NEAR(r.moves[1].feed_mm_per_min, 254.0, kExactMm);
  ExpectPoint(r.moves[2].end_mm, 3, 50.8, 12.7, kExactMm);
  EXPECT_EQ(r.moves[2].units, LengthUnits::kMillimetre);
  // The feed keeps its rate in mm/min when the units change.
  EXPECT_NEAR(r.moves[2].feed_mm_per_min, 254.0, kExactMm);
}

TEST(MachineState, IncrementalMovesAddToKnownAxesOnly) {
  const Trace r = ExecuteOk("G0 X1 Y1\nG91 G1 X1 Z1 F50\nG90 X0\n");
  ASSERT_EQ(r.moves.size(), 3u);
  EXPECT_FALSE(r.moves[1].absolute_distance);
  EXPECT_EQ(r.moves[1].end_known, 0b011);
  EXPECT_NEAR(r.moves[1].end_mm.x(), 2.0, kExactMm);
  EXPECT_TRUE(std::isnan(r.moves[1].end_mm.z()));
}

TEST(MachineState, HomeAndMachineCoordinateMovesMakeAxesUnknown) {
  const Trace r = ExecuteOk("G0 X1 Y2 Z3\nG28 G91 Z0\nG90\nG53 G0 X0\nG28\n");
  ASSERT_EQ(r.moves.size(), 4u);
  EXPECT_EQ(r.moves[0].end_known, 0b111);
  EXPECT_EQ(r.moves[1].kind, Move::Kind::kOther);  // G28 Z: Z goes home
  EXPECT_EQ(r.moves[1].end_known, 0b011);
  EXPECT_EQ(r.moves[2].kind, Move::Kind::kOther);  // G53 X: machine frame
  EXPECT_EQ(r.moves[2].end_known, 0b010);
  EXPECT_EQ(r.moves[3].end_known, 0);  // G28 with no axes homes all
}

TEST(MachineState, G92AndActiveG10L20SetThePosition) {
  const Trace r = ExecuteOk("G92 X0 Y0 Z0\nG1 X1 F10\nG10 L20 P1 X5\nG1 Y1\nG10 L20 P2 X9\nG1 Z1\n");
  ASSERT_EQ(r.moves.size(), 3u);
  EXPECT_TRUE(r.moves[0].StartKnown());
  ExpectPoint(r.moves[1].start_mm, 5, 0, 0, kExactMm);
  // L20 on an inactive system (P2) does not move the work position.
  ExpectPoint(r.moves[2].start_mm, 5, 1, 0, kExactMm);
}

TEST(MachineState, SwitchingWorkOffsetMakesAxesUnknown) {
  const Trace r = ExecuteOk("G0 X1 Y2 Z3\nG54\nG1 X0 F10\nG55\nG1 X1\n");
  ASSERT_EQ(r.moves.size(), 3u);
  EXPECT_TRUE(r.moves[1].StartKnown());  // G54 was already active
  EXPECT_EQ(r.moves[2].start_known, 0);
}

TEST(MachineState, RejectsUnknownGCodeAndRepeatedWords) {
  EXPECT_EQ(ErrorOf("G0 X0\nG1 G7.7 X2\n"), "m.ngc:2:4: unknown G code 'G7.7'");
  EXPECT_EQ(ErrorOf("G1 X6 G0 Y7\n"),
            "m.ngc:1:7: two G codes of the same modal group in one block ('G0')");
  EXPECT_EQ(ErrorOf("G1 X1 X2\n"), "m.ngc:1:7: repeated 'X' word");
}

TEST(MachineState, G80BesideAnotherMotionCodeIsAccepted) {
  const Trace r = ExecuteOk("G00 G17 G21 G80 G90\nX1 Y2 Z3\n");
  ASSERT_EQ(r.moves.size(), 2u);  // the G00 alone is a zero-length move, as in rs274
  EXPECT_EQ(r.moves[0].end_known, 0);
  EXPECT_EQ(r.moves[1].kind, Move::Kind::kRapid);
}

TEST(MachineState, RejectsAxisWordsWithoutMotionMode) {
  EXPECT_EQ(ErrorOf("G21\n X5\n"), "m.ngc:2:2: axis words with no active motion mode (G0/G1/G2/G3)");
  EXPECT_EQ(ErrorOf("G1 X1 F1\nG80\nX2\n"),
            "m.ngc:3:1: axis words with no active motion mode (G0/G1/G2/G3)");
}

TEST(MachineState, RejectsUnsupportedMotionAndControlFlow) {
  EXPECT_EQ(ErrorOf("G81 X1 Y1 Z-1 R1\n"),
            "m.ngc:1:1: unsupported motion 'G81' (canned cycles, splines and threading are not "
            "read)");
  EXPECT_EQ(ErrorOf("G5.2 X1 Y1 P1\n"),
            "m.ngc:1:1: unsupported motion 'G5.2' (canned cycles, splines and threading are not "
            "read)");
  EXPECT_EQ(ErrorOf("o100 sub\n"), "m.ngc:1:1: O-word control flow 'sub' is not supported");
}

TEST(MachineState, PassThroughCodesMakeNoMove) {
  const Trace r = ExecuteOk("G17 G21 G40 G49 G64 P0.01 G90 G94\nT1 M6\nS12000 M3\nG4 P0.5\n"
                          "G43 H1\nM8\nG61\nM5\nM30\n");
  EXPECT_TRUE(r.moves.empty());
  EXPECT_TRUE(r.notes.empty());
}

}  // namespace
}  // namespace tpfit

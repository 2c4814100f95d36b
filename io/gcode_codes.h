#pragma once
// The G codes the machine state knows, as an enum, with their modal group.
// A G word's value is looked up once (LookupGCode) and everything after that
// dispatches on the enum.

#include <optional>

namespace tpfit {

enum class GCode {
  kRapid, kLinear, kArcClockwise, kArcCounterClockwise,  // G0 G1 G2 G3
  kDwell,                                                 // G4
  kSpline, kQuadraticSpline, kNurbs, kNurbsEnd,           // G5 G5.1 G5.2 G5.3
  kLatheDiameter, kLatheRadius,                           // G7 G8
  kSetOffsets,                                            // G10
  kPlaneXY, kPlaneZX, kPlaneYZ,                           // G17 G18 G19
  kInch, kMillimetre,                                     // G20 G21
  kHome, kSetHome, kSecondaryHome, kSetSecondaryHome,     // G28 G28.1 G30 G30.1
  kSpindleSync,                                           // G33 G33.1
  kProbe,                                                 // G38.2 - G38.5
  kCutterCompOff, kCutterCompLeft, kCutterCompRight,      // G40 G41(.1) G42(.1)
  kToolLengthOffset, kToolLengthOffsetCancel,             // G43(.1/.2) G49
  kMachineCoordinates,                                    // G53
  kWorkOffset,                                            // G54-G59.3
  kExactPath, kExactStop, kBlending,                      // G61 G61.1 G64
  kCannedCycle,                                           // G73 G76 G81-G89
  kCancelMotion,                                          // G80
  kAbsolute, kIncremental,                                // G90 G91
  kArcAbsolute, kArcIncremental,                          // G90.1 G91.1
  kSetAxisOffset, kResetAxisOffset,                       // G92 ; G92.1 G92.2 G92.3
  kInverseTimeFeed, kUnitsPerMinuteFeed, kUnitsPerRevFeed,  // G93 G94 G95
  kConstantSurfaceSpeed, kSpindleRpm,                     // G96 G97
  kCannedReturnInitial, kCannedReturnR,                   // G98 G99
};

// RS274/NGC modal groups (group 0 holds the non-modal codes).
enum class ModalGroup {
  kNonModal, kMotion, kPlane, kDistance, kArcDistance, kFeedMode, kUnits, kCutterComp,
  kToolLength, kCannedReturn, kCoordinateSystem, kPathControl, kSpindleMode, kLathe,
};
constexpr int kNumModalGroups = 14;

struct GCodeInfo {
  GCode code;
  ModalGroup group;
  int tenths;  // G value times ten, e.g. 921 for G92.1
};

// The code of a G word's value (e.g. 1.0, 92.1, 59.3); nullopt when unknown.
std::optional<GCodeInfo> LookupGCode(double value);

}  // namespace tpfit

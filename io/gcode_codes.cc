#include "io/gcode_codes.h"

#include <array>
#include <cmath>

namespace tpfit {
namespace {

using G = GCode;
using M = ModalGroup;

constexpr GCodeInfo kTable[] = {
    {G::kRapid, M::kMotion, 0},
    {G::kLinear, M::kMotion, 10},
    {G::kArcClockwise, M::kMotion, 20},
    {G::kArcCounterClockwise, M::kMotion, 30},
    {G::kDwell, M::kNonModal, 40},
    {G::kSpline, M::kMotion, 50},
    {G::kQuadraticSpline, M::kMotion, 51},
    {G::kNurbs, M::kMotion, 52},
    {G::kNurbsEnd, M::kMotion, 53},
    {G::kLatheDiameter, M::kLathe, 70},
    {G::kLatheRadius, M::kLathe, 80},
    {G::kSetOffsets, M::kNonModal, 100},
    {G::kPlaneXY, M::kPlane, 170},
    {G::kPlaneZX, M::kPlane, 180},
    {G::kPlaneYZ, M::kPlane, 190},
    {G::kInch, M::kUnits, 200},
    {G::kMillimetre, M::kUnits, 210},
    {G::kHome, M::kNonModal, 280},
    {G::kSetHome, M::kNonModal, 281},
    {G::kSecondaryHome, M::kNonModal, 300},
    {G::kSetSecondaryHome, M::kNonModal, 301},
    {G::kSpindleSync, M::kMotion, 330},
    {G::kSpindleSync, M::kMotion, 331},
    {G::kProbe, M::kMotion, 382},
    {G::kProbe, M::kMotion, 383},
    {G::kProbe, M::kMotion, 384},
    {G::kProbe, M::kMotion, 385},
    {G::kCutterCompOff, M::kCutterComp, 400},
    {G::kCutterCompLeft, M::kCutterComp, 410},
    {G::kCutterCompLeft, M::kCutterComp, 411},
    {G::kCutterCompRight, M::kCutterComp, 420},
    {G::kCutterCompRight, M::kCutterComp, 421},
    {G::kToolLengthOffset, M::kToolLength, 430},
    {G::kToolLengthOffset, M::kToolLength, 431},
    {G::kToolLengthOffset, M::kToolLength, 432},
    {G::kToolLengthOffsetCancel, M::kToolLength, 490},
    {G::kMachineCoordinates, M::kNonModal, 530},
    {G::kWorkOffset, M::kCoordinateSystem, 540},
    {G::kWorkOffset, M::kCoordinateSystem, 550},
    {G::kWorkOffset, M::kCoordinateSystem, 560},
    {G::kWorkOffset, M::kCoordinateSystem, 570},
    {G::kWorkOffset, M::kCoordinateSystem, 580},
    {G::kWorkOffset, M::kCoordinateSystem, 590},
    {G::kWorkOffset, M::kCoordinateSystem, 591},
    {G::kWorkOffset, M::kCoordinateSystem, 592},
    {G::kWorkOffset, M::kCoordinateSystem, 593},
    {G::kExactPath, M::kPathControl, 610},
    {G::kExactStop, M::kPathControl, 611},
    {G::kBlending, M::kPathControl, 640},
    {G::kCannedCycle, M::kMotion, 730},
    {G::kCannedCycle, M::kMotion, 760},
    {G::kCancelMotion, M::kMotion, 800},
    {G::kCannedCycle, M::kMotion, 810},
    {G::kCannedCycle, M::kMotion, 820},
    {G::kCannedCycle, M::kMotion, 830},
    {G::kCannedCycle, M::kMotion, 840},
    {G::kCannedCycle, M::kMotion, 850},
    {G::kCannedCycle, M::kMotion, 860},
    {G::kCannedCycle, M::kMotion, 870},
    {G::kCannedCycle, M::kMotion, 880},
    {G::kCannedCycle, M::kMotion, 890},
    {G::kAbsolute, M::kDistance, 900},
    {G::kArcAbsolute, M::kArcDistance, 901},
    {G::kIncremental, M::kDistance, 910},
    {G::kArcIncremental, M::kArcDistance, 911},
    {G::kSetAxisOffset, M::kNonModal, 920},
    {G::kResetAxisOffset, M::kNonModal, 921},
    {G::kResetAxisOffset, M::kNonModal, 922},
    {G::kResetAxisOffset, M::kNonModal, 923},
    {G::kInverseTimeFeed, M::kFeedMode, 930},
    {G::kUnitsPerMinuteFeed, M::kFeedMode, 940},
    {G::kUnitsPerRevFeed, M::kFeedMode, 950},
    {G::kConstantSurfaceSpeed, M::kSpindleMode, 960},
    {G::kSpindleRpm, M::kSpindleMode, 970},
    {G::kCannedReturnInitial, M::kCannedReturn, 980},
    {G::kCannedReturnR, M::kCannedReturn, 990},
};

constexpr int kMaxTenths = 1000;

// Dense index from tenths to table row (-1: no such code).
std::array<short, kMaxTenths> BuildIndex() {
  std::array<short, kMaxTenths> index;
  index.fill(-1);
  for (std::size_t i = 0; i < sizeof(kTable) / sizeof(kTable[0]); ++i) {
    index[kTable[i].tenths] = static_cast<short>(i);
  }
  return index;
}

}  // namespace

std::optional<GCodeInfo> LookupGCode(double value) {
  static const std::array<short, kMaxTenths> index = BuildIndex();
  const double tenths = value * 10.0;
  const long rounded = std::lround(tenths);
  if (std::abs(tenths - static_cast<double>(rounded)) > 1e-6) return std::nullopt;
  if (rounded < 0 || rounded >= kMaxTenths || index[rounded] < 0) return std::nullopt;
  return kTable[index[rounded]];
}

}  // namespace tpfit

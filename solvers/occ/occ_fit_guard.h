#pragma once
// The boundary every OCC baseline runs through. OCC reports failures by
// throwing Standard_Failure subclasses (Standard_OutOfRange, StdFail_NotDone,
// ...) and sometimes by "succeeding" badly. RunGuardedOccFit:
//   - rejects unusable requests (fewer than 2 points, tolerance <= 0),
//   - times the whole fit (FitResult.seconds),
//   - turns any Standard_Failure / std::exception into usable = false with
//     message "<fitter>: <exception type>: <text>",
//   - after a produced curve, notes the known bad successes without dropping
//     the curve: estimated max deviation far above the tolerance, and
//     near-interpolation (as many control points as data points, or more).
// OCC reports no iteration count, so FitResult.iterations stays 0.

#include <functional>
#include <string>
#include <vector>

#include "solvers/curve_fitter.h"

namespace tpfit {

// A deviation estimate above this multiple of the tolerance is reported as
// "far above tolerance" in the message.
constexpr double kFarAboveToleranceFactor = 2.0;

// What the fitter-specific part hands back besides the FitResult.
struct OccFitOutput {
  FitResult result;  // curve, reported_max_error_mm, notes (via AppendFitNote)
  // One curve parameter per data point if OCC exposes them (else empty):
  // lets the deviation estimate find foot points on looping curves.
  std::vector<double> point_parameters;
  std::string failure;  // why no curve was produced
};

// The fitter-specific part: fills out->result.curve etc. Returns false with
// out->failure set when OCC did not produce a curve. May throw OCC exceptions.
using OccFitBody = std::function<bool(const FitRequest& request, OccFitOutput* out)>;

FitResult RunGuardedOccFit(const std::string& fitter_name, const FitRequest& request,
                           const OccFitBody& body);

// Appends "note" to result->message, separated by "; ".
void AppendFitNote(const std::string& note, FitResult* result);

}  // namespace tpfit

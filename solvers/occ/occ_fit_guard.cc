#include "solvers/occ/occ_fit_guard.h"

#include <Standard_Failure.hxx>
#include <Standard_Type.hxx>

#include <chrono>
#include <exception>
#include <sstream>

#include "solvers/occ/occ_deviation_estimate.h"

namespace tpfit {
namespace {

std::string DescribeOccFailure(const Standard_Failure& e) {
  std::string type = e.DynamicType().IsNull() ? "Standard_Failure" : e.DynamicType()->Name();
  const char* text = e.GetMessageString();
  return type + ": " + (text != nullptr && *text != '\0' ? text : "(no message)");
}

bool RequestIsUsable(const FitRequest& request, std::string* why) {
  if (request.points.size() < 2) {
    *why = "need at least 2 points";
    return false;
  }
  if (!(request.tolerance_mm > 0.0)) {
    *why = "tolerance_mm must be > 0";
    return false;
  }
  if (!request.knots.empty()) {
    *why = "the OCC fitters choose their own knots (FitRequest::knots unsupported)";
    return false;
  }
  for (const Eigen::Vector3d& p : request.points) {
    if (!p.allFinite()) {
      *why = "non-finite data point";
      return false;
    }
  }
  return true;
}

// The known "success" failure modes: keep the curve, say what is wrong.
void NoteBadSuccess(const FitRequest& request, const std::vector<double>& point_parameters,
                    FitResult* result) {
  const int poles = result->curve.NumControlPoints();
  const int points = static_cast<int>(request.points.size());
  if (poles >= points) {
    std::ostringstream note;
    note << "near-interpolation: " << poles << " control points for " << points
         << " data points";
    AppendFitNote(note.str(), result);
  }
  const double estimate = EstimateMaxDeviationMm(result->curve, request.points, point_parameters);
  if (estimate > kFarAboveToleranceFactor * request.tolerance_mm) {
    std::ostringstream note;
    note << "reported done but estimated max deviation " << estimate << " mm is far above "
         << "tolerance " << request.tolerance_mm << " mm";
    AppendFitNote(note.str(), result);
  }
}

}  // namespace

void AppendFitNote(const std::string& note, FitResult* result) {
  if (!result->message.empty()) result->message += "; ";
  result->message += note;
}

FitResult RunGuardedOccFit(const std::string& fitter_name, const FitRequest& request,
                           const OccFitBody& body) {
  const auto start = std::chrono::steady_clock::now();
  OccFitOutput out;
  std::string& failure = out.failure;
  bool produced = false;
  if (!RequestIsUsable(request, &failure)) {
    failure = "invalid request: " + failure;
  } else {
    try {
      produced = body(request, &out);
      if (produced) NoteBadSuccess(request, out.point_parameters, &out.result);
    } catch (const Standard_Failure& e) {
      produced = false;
      failure = DescribeOccFailure(e);
    } catch (const std::exception& e) {
      produced = false;
      failure = std::string("std::exception: ") + e.what();
    } catch (...) {
      produced = false;
      failure = "unknown exception";
    }
  }
  FitResult& result = out.result;
  if (produced) {
    result.usable = true;
    if (!result.message.empty()) result.message = fitter_name + ": " + result.message;
  } else {
    result = FitResult{};
    result.usable = false;
    result.message = fitter_name + ": " + failure;
  }
  result.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace tpfit

#pragma once
// "occ-p2b": OpenCASCADE's high-level GeomAPI_PointsToBSpline as a baseline
// (degree 3..3, C2, tol3d from the request). It has no end-constraint API:
// it always passes through the first and last points and never imposes
// tangents, so a free end or a requested tangent is noted in the message.
// Pitfall: for tol3d <= 1e-3 mm OCC switches to plain least squares without
// parameter optimisation, which gave curvature spikes on noisy points; the
// fitter notes this in FitResult.message.

#include <string>

#include "solvers/curve_fitter.h"
#include "solvers/occ/occ_parametrization.h"

namespace tpfit {

// At or below this tol3d (mm) GeomAPI_PointsToBSpline uses plain least squares.
constexpr double kOccPointsToBSplinePlainSquaresToleranceMm = 1e-3;

struct OccPointsToBSplineOptions {
  OccParametrization parametrization = OccParametrization::kChordLength;  // initial parameters
  int continuity = 2;  // C^k across interior knots, 0..2 (cubic)

  bool IsValid(std::string* why) const;
};

class OccPointsToBSplineFitter : public CurveFitter {
 public:
  explicit OccPointsToBSplineFitter(const OccPointsToBSplineOptions& options = {});
  std::string Name() const override { return "occ-p2b"; }
  FitResult Fit(const FitRequest& request) const override;

 private:
  OccPointsToBSplineOptions options_;
};

}  // namespace tpfit

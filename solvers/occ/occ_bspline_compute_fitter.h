#pragma once
// "occ-bsc": OpenCASCADE's AppDef_BSplineCompute as a CurveFitter baseline.
// Cubic (degree 3..3), C2 (SetContinuity(2)), least squares with parameter
// optimisation; knots are added one at a time until tol3d is met, so the cost
// grows steeply with the number of points (about 0.24 s for 300 points at
// 0.01 mm): use it on short pieces. Ends: PassPoint when fixed, TangencyPoint
// when fixed and a tangent is requested, NoConstraint when free.

#include <string>

#include "solvers/curve_fitter.h"
#include "solvers/occ/occ_parametrization.h"

namespace tpfit {

struct OccBSplineComputeOptions {
  // Initial point parameters. Chord length gave the fewest poles on uneven
  // CAM spacing (66 vs 80 centripetal vs 107 uniform on 300 points).
  OccParametrization parametrization = OccParametrization::kChordLength;
  int num_iterations = 5;      // OCC NbIterations: parameter-optimisation rounds
  bool cutting = true;         // OCC cutting: allow inserting knots
  bool squares = false;        // OCC Squares: plain least squares, no gradient step
  double tolerance_2d = 1e-6;  // OCC Tolerance2d (unused for 3-D data), mm
  int continuity = 2;          // C^k across interior knots, 0..2 (cubic)

  bool IsValid(std::string* why) const;
};

class OccBSplineComputeFitter : public CurveFitter {
 public:
  explicit OccBSplineComputeFitter(const OccBSplineComputeOptions& options = {});
  std::string Name() const override { return "occ-bsc"; }
  FitResult Fit(const FitRequest& request) const override;

 private:
  OccBSplineComputeOptions options_;
};

}  // namespace tpfit

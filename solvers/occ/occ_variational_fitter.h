#pragma once
// "occ-var": OpenCASCADE's AppDef_Variational (quadratic distance plus
// weighted length / curvature / torsion criteria) as a baseline.
//
// MaxDegree defaults to 5, not 3: AppDef_Variational cannot build a cubic C2
// curve (degree 3 with C2 throws Standard_OutOfRange; C2 needs degree >= 5,
// i.e. 3 poles per span), so its pole counts are not comparable with the
// cubic methods. SetWithMinMax(true) makes the tolerance a maximum; without
// it the tolerance is only a weight and the max error was 2-7x the
// tolerance. On long inputs it may report done with one useless span: the
// guard's deviation estimate notes that.

#include <string>

#include "solvers/curve_fitter.h"

namespace tpfit {

struct OccVariationalOptions {
  // Criterion weights (OCC SetCriteriumWeight); only their ratios matter.
  // Defaults are OCC's own.
  double length_weight = 0.4;     // first-order (length) criterion, >= 0
  double curvature_weight = 0.2;  // second-order (curvature) criterion, >= 0
  double torsion_weight = 0.4;    // third-order (torsion) criterion, >= 0
  // Polynomial degree per span. 5 is the smallest that works with C2; 3 with
  // C2 is accepted here only so that the throwing case can be exercised.
  int max_degree = 5;
  int max_segments = 1000;   // OCC MaxSegment: maximum number of spans
  int continuity = 2;        // C^k across spans, 0..2
  bool with_cutting = true;  // OCC WithCutting: allow splitting spans
  int num_iterations = 2;    // OCC NbIterations: parameter-projection rounds
  bool with_min_max = true;  // OCC SetWithMinMax: tolerance is a maximum

  bool IsValid(std::string* why) const;
};

class OccVariationalFitter : public CurveFitter {
 public:
  explicit OccVariationalFitter(const OccVariationalOptions& options = {});
  std::string Name() const override { return "occ-var"; }
  FitResult Fit(const FitRequest& request) const override;

 private:
  OccVariationalOptions options_;
};

}  // namespace tpfit

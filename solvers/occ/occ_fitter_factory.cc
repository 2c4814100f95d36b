#include "solvers/occ/occ_fitter_factory.h"

#include "solvers/occ/occ_bspline_compute_fitter.h"
#include "solvers/occ/occ_points_to_bspline_fitter.h"
#include "solvers/occ/occ_variational_fitter.h"

namespace tpfit {

std::unique_ptr<CurveFitter> MakeOccFitter(const std::string& name) {
  if (name == "occ-bsc") return std::make_unique<OccBSplineComputeFitter>();
  if (name == "occ-p2b") return std::make_unique<OccPointsToBSplineFitter>();
  if (name == "occ-var") return std::make_unique<OccVariationalFitter>();
  return nullptr;
}

std::vector<std::string> OccFitterNames() { return {"occ-bsc", "occ-p2b", "occ-var"}; }

}  // namespace tpfit

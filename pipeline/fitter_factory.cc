#include "pipeline/fitter_factory.h"

#ifdef TPFIT_WITH_OCC
#include "solvers/occ/occ_fitter_factory.h"
#endif

namespace tpfit {

std::unique_ptr<CurveFitter> MakeFitter(const std::string& name,
                                        const CeresCurveFitterOptions& ceres_options) {
  if (name == "ceres") return std::make_unique<CeresCurveFitter>(ceres_options);
#ifdef TPFIT_WITH_OCC
  return MakeOccFitter(name);
#else
  return nullptr;
#endif
}

std::vector<std::string> FitterNames() {
  std::vector<std::string> names = {"ceres"};
#ifdef TPFIT_WITH_OCC
  for (const std::string& n : OccFitterNames()) names.push_back(n);
#endif
  return names;
}

}  // namespace tpfit

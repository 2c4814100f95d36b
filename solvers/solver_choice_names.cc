#include "solvers/solver_choice_names.h"

namespace tpfit {

const char* KnotStrategyName(KnotStrategy strategy) {
  switch (strategy) {
    case KnotStrategy::kUniform:
      return "uniform";
    case KnotStrategy::kAveraging:
      return "averaging";
    case KnotStrategy::kAdaptive:
      return "adaptive";
  }
  return "unknown";
}

const char* KnotInsertionName(KnotInsertion insertion) {
  switch (insertion) {
    case KnotInsertion::kSpanMidpoint:
      return "span_midpoint";
    case KnotInsertion::kWorstPoint:
      return "worst_point";
  }
  return "unknown";
}

const char* FootPointModeName(FootPointMode mode) {
  switch (mode) {
    case FootPointMode::kAlternating:
      return "alternating";
    case FootPointMode::kFreeParameters:
      return "free";
    case FootPointMode::kTangentDistance:
      return "tangent";
  }
  return "unknown";
}

const char* LinearSolverChoiceName(LinearSolverChoice choice) {
  switch (choice) {
    case LinearSolverChoice::kAuto:
      return "auto";
    case LinearSolverChoice::kDenseQr:
      return "dense_qr";
    case LinearSolverChoice::kDenseNormalCholesky:
      return "dense_normal_cholesky";
    case LinearSolverChoice::kSparseNormalCholesky:
      return "sparse_normal_cholesky";
  }
  return "unknown";
}

}  // namespace tpfit

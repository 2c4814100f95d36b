#pragma once
// Writes a PathEvaluation as DIR/summary.json and DIR/points.csv (atomic
// files). The formats are documented in evaluation/README.md; the summary
// carries "schema": "tpfit.eval.summary" and "schema_version": 4
// (3: curves' stations follow their curvature, station_sampling.h; 4: the
// output of a before/after comparison is judged by the input's C2 bar,
// num_c2_discontinuities_own_bar).

#include <string>

#include "base/status.h"
#include "evaluation/path_evaluation.h"

namespace tpfit {

constexpr const char* kEvalSummarySchema = "tpfit.eval.summary";
constexpr int kEvalSummarySchemaVersion = 4;

// The summary document (JSON text).
std::string EvaluationSummaryJson(const PathEvaluation& evaluation);

// The per-station table (CSV text with a header line).
std::string EvaluationPointsCsv(const PathEvaluation& evaluation);

// Creates `directory` if needed and writes summary.json and points.csv.
[[nodiscard]] Status WriteEvaluationOutputs(const PathEvaluation& evaluation,
                                            const std::string& directory);

}  // namespace tpfit

#pragma once
// The table of a comparison: one row per method (CSV for tools, Markdown for
// reading, with the slice and the failure messages under it).

#include <string>
#include <vector>

#include "pipeline/compare_run.h"

namespace tpfit {

// The CSV columns, in order (the first row of ComparisonCsv).
const std::vector<std::string>& ComparisonColumns();

std::string ComparisonCsv(const ComparisonResult& result);

// `command` is printed in the header (how the table was made).
std::string ComparisonMarkdown(const ComparisonResult& result, double tolerance_mm,
                               const std::string& command);

}  // namespace tpfit

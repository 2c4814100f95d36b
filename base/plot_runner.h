#pragma once
// Figures are drawn by the project's Python/matplotlib scripts in scripts/,
// reading the CSV/JSON the C++ side wrote. The first python3 on PATH may lack
// matplotlib (it does on the project's machines), so the interpreter is
// chosen by asking each candidate whether it can find matplotlib.

#include <string>
#include <vector>

#include "base/status.h"

namespace tpfit {

// Candidates, in order: $TPFIT_PYTHON, /usr/bin/python3, python3 on PATH.
// Returns the first that finds matplotlib; an error naming every candidate
// tried and how to install python3-matplotlib otherwise. Cached after the
// first success.
[[nodiscard]] Status FindPlotInterpreter(std::string* interpreter);

// Runs `interpreter script args...` and returns an error with the exit code
// when it fails. Arguments are passed without a shell.
[[nodiscard]] Status RunPlotScript(const std::string& script_path,
                                   const std::vector<std::string>& args);

}  // namespace tpfit

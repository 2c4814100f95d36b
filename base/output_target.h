#pragma once
// Checks made on an output path before any work is done, so that a long run
// does not end in a refusal, and a careless -o cannot destroy the input or
// a file that is not ours to replace.

#include <string>

#include "base/status.h"

namespace tpfit {

struct OutputTargetOptions {
  // Replace a read-only (no write bit) regular file. Off: such a file is
  // refused, since a rename would replace it despite its mode.
  bool force = false;
};

// True when `a` and `b` name the same file: std::filesystem::equivalent when
// both exist (hard links, symlinks, "./x" and "x"), else their weakly
// canonical paths are equal.
bool SameFile(const std::string& a, const std::string& b);

// Ok when `path` may be written as an output: it is absent or a regular file
// (CheckReplaceable), writable or options.force, and its directory exists,
// takes a new file (probed by creating and removing one) and is not on a
// full file system. The IoError names the path and the cause. Removes the
// stale temporaries of `path` (RemoveStaleTemporaries) on the way.
[[nodiscard]] Status CheckOutputTarget(const std::string& path,
                                       const OutputTargetOptions& options);

}  // namespace tpfit

#!/bin/sh
# Re-makes committed tables from the command in their own header, so a table
# is reproduced exactly as it was made (file, tolerance, methods, repeats,
# slice, --set). usage (from the repository root):
#   results/compare/remake.sh TPFIT_BINARY [TABLE.md ...]   (default: all)
# Flags in $TPFIT_COMPARE_FLAGS come after the header's and win (gflags takes
# the last value), e.g. TPFIT_COMPARE_FLAGS="--repeats 1"; the new header
# then records them.
# Work folders go to $TMPDIR/tpfit_compare; the .md/.csv are copied back.
set -e
bin=$1; shift
tables=${*:-$(ls results/compare/*_0.*.md)}
work=${TMPDIR:-/tmp}/tpfit_compare
for md in $tables; do
  cmd=$(sed -n 's/^Command: `tpfit \(.*\)`$/\1/p' "$md")
  [ -n "$cmd" ] || { echo "remake.sh: $md has no Command line" >&2; exit 2; }
  out=$work/$(basename "$md" .md)
  # shellcheck disable=SC2086  # the header's words are the arguments
  "$bin" $cmd ${TPFIT_COMPARE_FLAGS:-} --threads 2 --figures=false --out "$out"
  cp "$out/comparison.md" "$md"
  cp "$out/comparison.csv" "${md%.md}.csv"
done

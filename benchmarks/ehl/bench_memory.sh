#!/usr/bin/env bash
# Issue 13, EHL memory and the 1025^2 time: the isothermal circular solve (Moes M = 20, L = 10, default options,
# one thread; bench_fft.cpp's case) with this checkout's library (build/py) against main's library at BASE
# (default 576ab7c, built by build_baseline.sh in build/base), one solve per process, old and new alternating (the
# baseline in the same session and at the same load). Each solve reports CPU / wall time, films, cycles and the
# peak resident memory of the whole process (VmHWM); its pressure and film fields are dumped and compared
# between the two builds (largest difference relative to the field's maximum).
# Grids: 257^2, 513^2, 1025^2 (square, side_margin 2) and the map's 1025 x 897 (side_margin 1.5).
# Usage: benchmarks/ehl/bench_memory.sh [BASE] > benchmarks/ehl/results_memory.txt
#   REPEATS (default 2), GRIDS (default "4:2 5:2 6:2 6:1.5" = levels:side_margin)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
. "$here/bench_common.sh"
base="${1:-576ab7c}"
"$here/build_baseline.sh" "$base" "$root/build/base" $fftw
old="$root/build/base/bench_fft"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
header "$base"
for grid in ${GRIDS:-4:2 5:2 6:2 6:1.5}; do
  levels="${grid%%:*}" margin="${grid#*:}"
  for r in $(seq "${REPEATS:-2}"); do
    echo "old margin $margin $(BENCH_SIDE_MARGIN=$margin BENCH_DUMP=$tmp/old "$old" solve "$levels" 1)"
    echo "new margin $margin $(BENCH_SIDE_MARGIN=$margin BENCH_DUMP=$tmp/new "$new" solve "$levels" 1)"
  done
  "$new" compare "$tmp/old" "$tmp/new"
done
echo "load at end: $(cut -d' ' -f1-3 /proc/loadavg)"

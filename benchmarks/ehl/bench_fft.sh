#!/usr/bin/env bash
# FFTW3 DC-FFT against the hand-written radix-2 FFT it replaced (issue 12 / 13), in one session: bench_fft.cpp
# compiled against this checkout's library (build/py, the dev build) and against the library of BASE (default
# the commit before the change, f2aeaa1; built from `git archive` in build/fft-baseline), then
#   1. solves at 257^2 .. 2049^2 (levels 4 .. 7), old and new alternating, each solve its own process
#      (peak RSS = the solve's), best wall and CPU of REPEATS;
#   2. FFTW with 1 and 2 threads (SolverOptions::threads), alternating;
#   3. the DC-FFT alone (one deformation evaluation) at the same sizes, old / new / new 2 threads;
#   4. a grid that is not 2^k + 1 (coarse_intervals_x 48: 385^2 and 769^2) between its neighbours;
#   5. run-to-run bit identity (%a of the films) of the 1025^2 solve at 1 and 2 threads.
# Usage: benchmarks/ehl/bench_fft.sh [BASE] > benchmarks/ehl/results_fft.txt
#   SECTIONS="1 2 3 4 5" (default all), SOLVE_LEVELS="4 5 6 7" (section 1: 257^2 .. 2049^2), THREAD_LEVELS="5 6"
#   (section 2; 7 adds 2049^2, ~10 min a solve at load 8). About 40 min at load 8 with the defaults.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
. "$here/bench_common.sh"
base="${1:-f2aeaa1}"
old_dir="$root/build/fft-baseline"
"$here/build_baseline.sh" "$base" "$old_dir"
old="nice -n 5 $old_dir/bench_fft"
new="nice -n 5 $new"
header "$base"
sections="${SECTIONS:-1 2 3 4 5}"
want() { case " $sections " in *" $1 "*) return 0 ;; *) return 1 ;; esac; }
want 1 && echo "== 1. solves, radix-2 (old) and FFTW (new), one thread; best of the repeats"
want 1 && for levels in ${SOLVE_LEVELS:-4 5 6 7}; do
  repeats=$([ "$levels" -le 5 ] && echo 3 || echo 1)
  for r in $(seq "$repeats"); do
    echo "old $($old solve "$levels" 1)"
    echo "new $($new solve "$levels" 1)"
  done
done
want 2 && echo "== 2. FFTW threads: 1 and 2 (SolverOptions::threads)"
want 2 && for levels in ${THREAD_LEVELS:-5 6}; do
  for t in 1 2 1 2; do echo "new $($new solve "$levels" "$t")"; done
done
want 3 && echo "== 3. the DC-FFT alone: one evaluation of W = K * P"
want 3 && for n in 257 513 1025 2049; do
  reps=$([ "$n" -le 513 ] && echo 20 || echo 5)
  echo "old $($old deform "$n" 1 "$reps")"
  echo "new $($new deform "$n" 1 "$reps")"
  echo "new $($new deform "$n" 2 "$reps")"
done
want 4 && echo "== 4. coarse_intervals_x 48 (385^2, 769^2) between the 2^k + 1 grids"
want 4 && for levels in 4 5; do echo "new $($new solve "$levels" 1 48)"; done
want 5 && echo "== 5. run to run, 1025^2 (bits of hc and hmin)"
want 5 && for t in 1 1 2 2; do echo "new $($new solve 6 "$t")"; done
echo "load at end: $(cut -d' ' -f1-3 /proc/loadavg)"

#!/usr/bin/env bash
# The EHL solver of another commit as a static library, for benchmarks that run a baseline in the same session:
# only the EHL and tribology sources the solver links (the whole library would take ~15 min of the shared cores),
# from `git archive BASE`, with the Release flags of the dev build (-O3 -DNDEBUG -fPIC); then bench_fft.cpp of
# this checkout compiled against it as DIR/bench_fft.
# Usage: benchmarks/ehl/build_baseline.sh BASE DIR [EXTRA_CXXFLAGS_AND_LIBS...]   (e.g. -DTRIBODYN_FFTW -lfftw3)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
base="$1" dir="$2"
shift 2
flags="-std=c++17 -O3 -DNDEBUG -fPIC"
eigen=$(pkg-config --cflags eigen3)
if [ ! -f "$dir/libtribodyn.a" ]; then
  mkdir -p "$dir/src" "$dir/obj"
  git -C "$root" archive "$base" | tar -x -C "$dir/src"
  for f in "$dir"/src/cpp/src/ehl/*.cpp "$dir"/src/cpp/src/tribology/*.cpp; do
    o="$dir/obj/$(basename "$(dirname "$f")")_$(basename "$f" .cpp).o"
    nice -n 5 g++ $flags -I "$dir/src/cpp/include" $eigen -c "$f" -o "$o" &
    if [ "$(jobs -rp | wc -l)" -ge 2 ]; then wait -n; fi
  done
  wait
  ar rcs "$dir/libtribodyn.a" "$dir"/obj/*.o
fi
g++ $flags -I "$dir/src/cpp/include" $eigen "$here/bench_fft.cpp" "$dir/libtribodyn.a" -ltomlplusplus "$@" \
  -o "$dir/bench_fft"

#!/usr/bin/env bash
# Builds the library (Release, `-O3` for the driver), compiles an EHL benchmark against it and runs it on
# one core. Usage: benchmarks/ehl/run.sh [quick|gear|gear-line|gear-angled|traction]
#   (none)  bench_ehl.cpp: timing, work, memory, single-grid baseline -> results.json, results.txt, machine.txt
#   quick   the same, stopping at 513^2 and skipping the 65^2 direct baseline
#   gear    bench_ehl_gear.cpp: high-M grid convergence, hypoid-like contacts, transient steps -> results_gear.txt
#   gear-line  bench_ehl_gear.cpp line: x-line against point relaxation, same process -> results_gear_line.txt
#   traction  bench_ehl_traction.cpp: Ree-Eyring traction curves of cases/ehl_srr_sweep.toml -> results_traction.txt
#   gear-angled  bench_ehl_gear.cpp angled: Ry/Rx 21 at +-45 deg on grids sized by the minor axis -> results_gear_angled.txt
#   thermal-speed  bench_ehl_thermal_speed.cpp: thermal Ree-Eyring ball on disc at 10 / 20 m/s, SRR 0-1.5, on
#        65 x 57 and 129 x 113 (issue 11) -> results_thermal_speed.txt
#   map LEVELS RATIOS [M] [L]  ehl_map.cpp: convergence map of the default options (nice 10) -> stdout
#        e.g. run.sh map 3,4 1,5   (M 5..1000 x L 0..20 on 129 and 257 nodes in x, Ry/Rx 1 and 5)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
build="${BUILD_DIR:-$root/build-ehl-bench}"
mode="${1:-full}"
bench=bench_ehl
[ "$mode" = gear ] || [ "$mode" = gear-line ] || [ "$mode" = gear-angled ] && bench=bench_ehl_gear
[ "$mode" = traction ] && bench=bench_ehl_traction
[ "$mode" = map ] && bench=ehl_map
[ "$mode" = thermal-speed ] && bench=bench_ehl_thermal_speed
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DTRIBODYN_BUILD_APP=OFF -DTRIBODYN_BUILD_TESTS=OFF >/dev/null
cmake --build "$build" --target tribodyn -j1
g++ -std=c++17 -O3 -I "$root/cpp/include" $(pkg-config --cflags eigen3 2>/dev/null) "$here/$bench.cpp" "$build/libtribodyn.a" -ltomlplusplus -lfftw3_threads -lfftw3 -lpthread -o "$build/$bench"
machine() { echo "date: $(date -u +%FT%TZ)"; echo "commit: $(git -C "$root" rev-parse --short HEAD)"; echo "nproc: $(nproc)";
  lscpu | grep -E 'Model name|^CPU\(s\)|L2|L3'; uptime; }
if [ "$mode" = map ]; then
  shift
  { machine; nice -n 10 "$build/$bench" "$@"; }
elif [ "$mode" = thermal-speed ]; then
  { machine; taskset -c 0 "$build/$bench"; } > "$here/results_thermal_speed.txt.tmp"
  mv "$here/results_thermal_speed.txt.tmp" "$here/results_thermal_speed.txt"
  cat "$here/results_thermal_speed.txt"
elif [ "$mode" = gear-line ]; then
  { machine; taskset -c 0 "$build/$bench" line; } | tee "$here/results_gear_line.txt"
elif [ "$mode" = traction ]; then
  { machine; taskset -c 0 "$build/$bench" "$root/cases/ehl_srr_sweep.toml"; } | tee "$here/results_traction.txt"
elif [ "$mode" = gear-angled ]; then
  { machine; taskset -c 0 "$build/$bench" angled; } | tee "$here/results_gear_angled.txt"
elif [ "$mode" = gear ]; then
  { machine; taskset -c 0 "$build/$bench"; } | tee "$here/results_gear.txt"
else
  machine > "$here/machine.txt"
  taskset -c 0 "$build/$bench" "$here/results.json" "$mode" | tee "$here/results.txt"
fi

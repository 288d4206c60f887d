# Sourced by bench_fft.sh and bench_memory.sh (after `here` is set to benchmarks/ehl): the paths, the driver
# bench_fft.cpp built against this checkout's library (build/py) as $new, and the header of a results file.
root="$(cd "$here/../.." && pwd)"
new_lib="$root/build/py/libtribodyn.a"
[ -f "$new_lib" ] || { echo "$(basename "$0"): build the dev build first (build/py, README)" >&2; exit 1; }
fftw="-DTRIBODYN_FFTW $(pkg-config --libs fftw3) -lfftw3_threads -pthread"
new="$root/build/py/bench_fft"
g++ -std=c++17 -O3 -DNDEBUG -I "$root/cpp/include" $(pkg-config --cflags eigen3) "$here/bench_fft.cpp" "$new_lib" \
  -ltomlplusplus $fftw -o "$new"
# header BASE: date, commit (and whether the C++ sources differ from it), baseline, machine and load.
header() {
  echo "date: $(date -u +%FT%TZ)  commit: $(git -C "$root" rev-parse --short HEAD)$(git -C "$root" diff --quiet HEAD -- cpp || echo ' (+ uncommitted cpp changes)')  baseline: $1"
  echo "machine: $(nproc) cores, $(lscpu | sed -n 's/^Model name: *//p'), $(free -g | awk '/Mem:/{print $2}') GiB"
  echo "load at start: $(cut -d' ' -f1-3 /proc/loadavg)"
}

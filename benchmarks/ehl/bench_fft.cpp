// One EHL solve or one deformation timing per process (bench_fft.sh runs it against the FFTW build and the
// hand-written radix-2 build of the same source): isothermal circular contact at Moes M = 20, L = 10
// (bench_ehl.cpp's case: E' = 220 GPa, Rx = Ry = 10 mm, eta0 = 0.04 Pa s, alpha = 2e-8 1/Pa; square grids
// x in [-4.5, 1.5], y in [-3, 3]), finest grid 32 2^(levels-1) + 1 nodes a side (coarse_intervals_x 32),
// or (coarse C) C 2^(levels-1) + 1.
// Usage: bench_fft solve LEVELS THREADS [COARSE [point|xline [MAX_CYCLES]]]   (COARSE 0: the default 32)
//                                                   -> one line: grid, wall / CPU time, films, cycles, peak RSS
//        bench_fft deform N THREADS REPEATS        -> the DC-FFT of one N^2 grid: build and mean apply time
//        bench_fft compare FILE_A FILE_B            -> largest differences of two dumps (below)
// Films are printed as %a too, so that runs can be compared bit for bit. Environment of `solve`:
// BENCH_SIDE_MARGIN (GridOptions::side_margin, default 2: square grids; 1.5 is the map's 1025 x 897),
// BENCH_DUMP=FILE writes nx, ny and the pressure and film fields (doubles) of the result for `compare`.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "tribodyn/ehl/deformation.hpp"
#include "tribodyn/ehl/point_contact.hpp"

using namespace tribodyn::ehl;

namespace {
long peak_rss_kb() {
    std::ifstream f("/proc/self/status");
    for (std::string line; std::getline(f, line);)
        if (line.rfind("VmHWM:", 0) == 0) return std::stol(line.substr(6));
    return -1;
}
double cpu_seconds() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}
double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

std::unique_ptr<Deformation> fft_deformation(int n, double h, int threads) {
#ifdef TRIBODYN_FFTW
    return make_deformation(DeformationMethod::Fft, n, n, h, h, threads);
#else
    (void)threads;
    return make_deformation(DeformationMethod::Fft, n, n, h, h);
#endif
}
/// nx, ny (int32) then pressure_Pa and film_m (nx ny doubles each).
void dump(const PointContactResult& r, const char* path) {
    std::ofstream f(path, std::ios::binary);
    const int n[2] = {r.nx, r.ny};
    f.write(reinterpret_cast<const char*>(n), sizeof n);
    f.write(reinterpret_cast<const char*>(r.pressure_Pa.data()), static_cast<std::streamsize>(8 * r.pressure_Pa.size()));
    f.write(reinterpret_cast<const char*>(r.film_m.data()), static_cast<std::streamsize>(8 * r.film_m.size()));
    if (!f) std::fprintf(stderr, "bench_fft: could not write %s\n", path);
}
bool load(const char* path, int n[2], std::vector<double>& P, std::vector<double>& H) {
    std::ifstream f(path, std::ios::binary);
    if (!f.read(reinterpret_cast<char*>(n), 2 * sizeof(int))) return false;
    P.resize(static_cast<std::size_t>(n[0]) * n[1]);
    H.resize(P.size());
    f.read(reinterpret_cast<char*>(P.data()), static_cast<std::streamsize>(8 * P.size()));
    f.read(reinterpret_cast<char*>(H.data()), static_cast<std::streamsize>(8 * H.size()));
    return static_cast<bool>(f);
}
/// max |a - b| / max |a| over a field, and the number of entries that differ at all.
void field_difference(const char* name, const std::vector<double>& a, const std::vector<double>& b) {
    double dmax = 0.0, amax = 0.0;
    std::size_t differ = 0;
    for (std::size_t k = 0; k < a.size(); ++k) {
        dmax = std::max(dmax, std::abs(a[k] - b[k]));
        amax = std::max(amax, std::abs(a[k]));
        differ += a[k] != b[k];
    }
    std::printf(" %s max_diff/max %.3e (%zu of %zu differ)", name, amax > 0 ? dmax / amax : dmax, differ, a.size());
}
int compare(const char* a, const char* b) {
    int na[2], nb[2];
    std::vector<double> Pa, Ha, Pb, Hb;
    if (!load(a, na, Pa, Ha) || !load(b, nb, Pb, Hb) || na[0] != nb[0] || na[1] != nb[1]) {
        std::printf("compare %s %s: unreadable or different grids\n", a, b);
        return 1;
    }
    std::printf("compare %dx%d", na[0], na[1]);
    field_difference("pressure", Pa, Pb);
    field_difference("film", Ha, Hb);
    std::printf("\n");
    return 0;
}
}  // namespace

int main(int argc, char** argv) {
    if (argc < 4) {
        std::fprintf(stderr, "usage: bench_fft solve LEVELS THREADS [COARSE] | deform N THREADS REPEATS\n");
        return 2;
    }
    const std::string mode = argv[1];
    if (mode == "compare") return compare(argv[2], argv[3]);
    const int a = std::atoi(argv[2]), threads = std::atoi(argv[3]);
    if (mode == "deform") {
        const int n = a, repeats = argc > 4 ? std::atoi(argv[4]) : 10;
        const double h = 6.0 / (n - 1), t0 = now();
        auto d = fft_deformation(n, h, threads);
        const double t_build = now() - t0;
        std::vector<double> P(static_cast<std::size_t>(n) * n), W;
        for (std::size_t k = 0; k < P.size(); ++k) P[k] = 1.0 + 0.5 * std::sin(0.001 * double(k));
        d->apply(P, W);  // first touch of the work arrays
        const double t1 = now(), c1 = cpu_seconds();
        for (int r = 0; r < repeats; ++r) d->apply(P, W);
        std::printf("deform n %d threads %d build %.4f s apply %.5f s cpu %.5f s W[mid] %a peak_rss_kB %ld\n", n, threads,
                    t_build, (now() - t1) / repeats, (cpu_seconds() - c1) / repeats, W[W.size() / 2], peak_rss_kb());
        return 0;
    }
    const PointContactInput in = input_from_moes(20.0, 10.0, 2.2e11, 0.01, 0.01, 0.04, 2e-8);
    GridOptions g;
    g.side_margin = std::getenv("BENCH_SIDE_MARGIN") ? std::atof(std::getenv("BENCH_SIDE_MARGIN")) : 2.0;
    g.levels = a;
    if (argc > 4 && std::atoi(argv[4]) > 0) g.coarse_intervals_x = std::atoi(argv[4]);
    SolverOptions o;
    o.threads = threads;
    if (argc > 5) o.relaxation = std::strcmp(argv[5], "xline") == 0 ? RelaxationScheme::XLine : RelaxationScheme::Point;
    if (argc > 6) o.max_cycles_per_level = std::atoi(argv[6]);
    const double t0 = now(), c0 = cpu_seconds();
    PointContactResult r;
    try {
        r = solve_point_contact(in, g, o);
    } catch (const std::exception& e) {  // e.g. the cycle limit at 2049^2: the time it took is still a measurement
        const std::string what = e.what();
        std::printf("solve levels %d threads %d FAILED wall %.3f s cpu %.3f s peak_rss_kB %ld: %s\n", a, threads,
                    now() - t0, cpu_seconds() - c0, peak_rss_kb(), what.substr(0, what.find(';')).c_str());
        return 1;
    }
    const double wall = now() - t0, cpu = cpu_seconds() - c0;
    if (const char* path = std::getenv("BENCH_DUMP")) dump(r, path);
    std::printf("solve %dx%d threads %d wall %.3f s cpu %.3f s hc %.6f nm hmin %.6f nm cycles %d work %.2f "
                "grid_change %.3e peak_rss_kB %ld hc_bits %a hmin_bits %a fine_sweeps %d\n",
                r.nx, r.ny, threads, wall, cpu, r.central_film_m * 1e9, r.minimum_film_m * 1e9, r.stats.cycles_on_finest,
                r.stats.work_units, r.stats.grid_change_central, peak_rss_kb(), r.central_film_m, r.minimum_film_m,
                r.stats.fine_sweeps);
    return 0;
}

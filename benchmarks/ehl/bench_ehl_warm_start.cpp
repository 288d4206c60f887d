// Warm start against cold start in the same process (issue 13): the thermal Ree-Eyring timing case of
// bench_ehl_thermal_eyring.cpp (129^2, nz 7: w = 100 N, Rx = Ry = 10 mm, E' = 220 GPa, eta0 = 0.04 Pa s,
// alpha = 2e-8 1/Pa, u_m = 5 m/s, SRR 0.5) and its isothermal Newtonian twin. A cold solve at the base
// conditions gives the state; then each changed condition (load +2 %, +5 %, speed +2 %) is solved cold and warm
// from that state. Prints finest-grid cycles, outer iterations, work units, wall time, films and their
// difference. Usage: bench_ehl_warm_start [thermal|iso] [verbose]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <string>

#include "thermal_eyring_case.hpp"

using namespace tribodyn::ehl;

namespace {

int finest_cycles(const PointContactResult& r, int levels) {
    int n = 0;
    for (const auto& h : r.stats.history) n += h.level == levels - 1;
    return n;
}

void print(const char* what, const PointContactResult& r, int levels, double seconds, double cpu, bool verbose) {
    std::printf("  %-5s cycles %3d outer %2d work %6.1f  wall %6.2f s cpu %6.2f s  hc %.3f nm hmin %.3f nm mu %.5f rise %.2f K\n", what,
                finest_cycles(r, levels), r.thermal_iterations, r.stats.work_units, seconds, cpu, r.central_film_m * 1e9,
                r.minimum_film_m * 1e9, r.friction_coefficient, r.max_temperature_rise_K);
    if (verbose)
        for (const auto& h : r.stats.history)
            if (h.level == levels - 1)
                std::printf("      cycle %2d residual %.3e trunc %.3e load %+.2e Hc %.6f\n", h.cycle, h.residual,
                            h.truncation_error, h.load_error, h.central_film);
}

}  // namespace

int main(int argc, char** argv) {
    const bool thermal = !(argc > 1 && std::strcmp(argv[1], "iso") == 0);
    const bool verbose = argc > 2 && std::strcmp(argv[2], "verbose") == 0;
    GridOptions g;
    g.levels = 3;
    const SolverOptions o;
    auto timed = [&](const PointContactInput& in, const PointContactState* start, PointContactState* out, double& s,
                     double& cpu) {
        const auto t0 = std::chrono::steady_clock::now();
        const std::clock_t c0 = std::clock();
        PointContactResult r = solve_point_contact(in, g, o, start, out);
        cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
        s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        return r;
    };
    const PointContactInput b = thermal_eyring_case(thermal);
    PointContactState state;
    double s = 0, cpu = 0;
    const PointContactResult r0 = timed(b, nullptr, &state, s, cpu);
    std::printf("%s 129^2: base w = 100 N, u_m = 5 m/s, SRR 0.5\n", thermal ? "thermal Ree-Eyring" : "isothermal Newtonian");
    print("base", r0, g.levels, s, cpu, verbose);
    struct Change {
        const char* name;
        double load, speed;
    };
    for (const Change& c : {Change{"load +2 %", 1.02, 1.0}, Change{"load +5 %", 1.05, 1.0}, Change{"speed +2 %", 1.0, 1.02}}) {
        PointContactInput in = b;
        in.load_N *= c.load;
        in.speed_1_m_s *= c.speed;
        in.speed_2_m_s *= c.speed;
        double sc = 0, sw = 0, cc = 0, cw = 0;
        const PointContactResult cold = timed(in, nullptr, nullptr, sc, cc);
        const PointContactResult warm = timed(in, &state, nullptr, sw, cw);
        std::printf("%s\n", c.name);
        print("cold", cold, g.levels, sc, cc, verbose);
        print("warm", warm, g.levels, sw, cw, verbose);
        std::printf("  warm/cold: cycles 1/%.2f, cpu 1/%.2f; hc %+.2e, hmin %+.2e, mu %+.2e, rise %+.2e (relative)\n",
                    double(finest_cycles(cold, g.levels)) / finest_cycles(warm, g.levels), cc / cw,
                    warm.central_film_m / cold.central_film_m - 1, warm.minimum_film_m / cold.minimum_film_m - 1,
                    warm.friction_coefficient / cold.friction_coefficient - 1,
                    thermal ? warm.max_temperature_rise_K / cold.max_temperature_rise_K - 1 : 0.0);
        std::fflush(stdout);
    }
}

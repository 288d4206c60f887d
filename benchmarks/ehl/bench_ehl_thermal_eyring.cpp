// Thermal Ree-Eyring timing case of issue 3 (129^2, 7 points across the film): w = 100 N, Rx = Ry = 10 mm,
// E' = 220 GPa, eta0 = 0.04 Pa s, alpha = 2e-8 1/Pa, u_m = 5 m/s, SRR 0.5 (the case of README.md). Prints the
// wall and CPU (std::clock) time of `repeats` solves and the result, so that two builds can be compared by
// alternating runs on the loaded machine (CPU time is less sensitive to the load than wall time).
// Usage: bench_ehl_thermal_eyring [repeats] [threads inside the solve, SolverOptions::threads]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>

#include "thermal_eyring_case.hpp"

using namespace tribodyn::ehl;

int main(int argc, char** argv) {
    const int repeats = argc > 1 ? std::atoi(argv[1]) : 1;
    SolverOptions o;
    o.threads = argc > 2 ? std::atoi(argv[2]) : 1;
    const PointContactInput in = thermal_eyring_case();
    GridOptions g;
    g.levels = 3;
    for (int k = 0; k < repeats; ++k) {
        const auto t0 = std::chrono::steady_clock::now();
        const std::clock_t c0 = std::clock();
        const PointContactResult r = solve_point_contact(in, g, o);
        const double cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::printf("wall %.2f s cpu %.2f s: hc %.3f nm hmin %.3f nm mu %.6f rise %.3f K outer %d fine sweeps %d\n", wall, cpu,
                    r.central_film_m * 1e9, r.minimum_film_m * 1e9, r.friction_coefficient, r.max_temperature_rise_K,
                    r.thermal_iterations, r.stats.fine_sweeps);
        std::fflush(stdout);
    }
}

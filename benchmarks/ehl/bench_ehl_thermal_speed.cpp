// Thermal Ree-Eyring at high speed (issue 11 item 3): the ball on disc of cases/ehl_srr_sweep.toml (w = 200 N,
// R = 19.05 mm, steel, eta0 = 0.04 Pa s, alpha = 2e-8 1/Pa, Roelands S0 = 1.1, T0 = 313.15 K, tau0 = 5 MPa,
// nz = 7) at u_m = 10 and 20 m/s, SRR 0 ... 1.5, on 65 x 57 (levels 2) and 129 x 113 (levels 3). Prints one line
// per point: outer iterations, mu, largest temperature rise, films, energy balance (sinks / sources), time, and
// as a baseline in the same process the isothermal Ree-Eyring solve of the same point (mu, time); a SolverError
// is printed as the point's result (then no baseline).
// Usage: bench_ehl_thermal_speed [speeds=10,20] [srr=0,0.1,0.3,0.5,1,1.5] [levels=2,3]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "../../tests/cpp/ehl_ball_on_disc.hpp"
#include "tribodyn/ehl/point_contact.hpp"
#include "tribodyn/errors.hpp"

using namespace tribodyn::ehl;

namespace {

std::vector<double> list(const char* s) {
    std::vector<double> v;
    std::stringstream ss(s);
    std::string item;
    while (std::getline(ss, item, ',')) v.push_back(std::atof(item.c_str()));
    return v;
}

PointContactInput thermal_ball_on_disc(double um, double srr) {
    PointContactInput in = tribodyn::test::ball_on_disc(um, srr);
    in.thermal = true;
    in.points_across_film = 7;
    return in;
}

}  // namespace

int main(int argc, char** argv) {
    const std::vector<double> speeds = list(argc > 1 ? argv[1] : "10,20");
    const std::vector<double> srrs = list(argc > 2 ? argv[2] : "0,0.1,0.3,0.5,1,1.5");
    const std::vector<double> levels = list(argc > 3 ? argv[3] : "2,3");
    std::printf("%-6s %-5s %-9s %5s %8s %9s %9s %9s %8s %8s %8s %8s\n", "u_m", "SRR", "grid", "outer", "mu", "dT_max_K", "hc_nm",
                "hmin_nm", "balance", "time_s", "iso_mu", "iso_s");
    for (double lv : levels)
        for (double um : speeds)
            for (double srr : srrs) {
                GridOptions g;
                g.levels = static_cast<int>(lv);
                const auto t0 = std::chrono::steady_clock::now();
                char grid[32];
                try {
                    const PointContactResult r = solve_point_contact(thermal_ball_on_disc(um, srr), g);
                    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
                    const double src = r.heat_generated_W + r.heat_compression_W;
                    const double sink = r.heat_to_solid_1_W + r.heat_to_solid_2_W + r.heat_convected_W + r.heat_sideways_W;
                    std::snprintf(grid, sizeof grid, "%dx%d", r.nx, r.ny);
                    // Baseline in the same process: the isothermal Ree-Eyring solve of the same point and grid.
                    // (Its SolverError is printed in place of its mu: isothermal Ree-Eyring diverges at 10 m/s, SRR 1.5
                    // on 129 x 113.)
                    const auto t1 = std::chrono::steady_clock::now();
                    char iso_mu[32] = "failed";
                    try {
                        const PointContactResult iso = solve_point_contact(tribodyn::test::ball_on_disc(um, srr), g);
                        std::snprintf(iso_mu, sizeof iso_mu, "%.5f", iso.friction_coefficient);
                    } catch (const tribodyn::SolverError&) {
                    }
                    const double t_iso = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
                    std::printf("%-6g %-5g %-9s %5d %8.5f %9.1f %9.1f %9.1f %8.4f %8.1f %8s %8.1f\n", um, srr, grid,
                                r.thermal_iterations, r.friction_coefficient, r.max_temperature_rise_K, r.central_film_m * 1e9,
                                r.minimum_film_m * 1e9, src != 0.0 ? sink / src : 1.0, t, iso_mu, t_iso);
                } catch (const std::exception& e) {
                    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
                    std::string msg = e.what();
                    if (msg.size() > 200) msg = msg.substr(0, 200) + "...";
                    std::printf("%-6g %-5g levels%-3g FAILED after %.1f s: %s\n", um, srr, lv, t, msg.c_str());
                }
                std::fflush(stdout);
            }
}

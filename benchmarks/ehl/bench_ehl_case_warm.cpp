// Warm start of one [ehl] contact case (the C++ driver of results_warm_start_dh.txt, run 3): a cold solve of the
// case's first point keeping its state, then the load x FACTOR solved warm from it; CPU by std::clock.
// Usage: bench_ehl_case_warm CASE.toml [FACTOR = 1.02]   (the DH cases: dh_gear_contacts.case_text, grid "dh")
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <exception>
#include "tribodyn/ehl/point_contact.hpp"
#include "tribodyn/studies/ehl_contact.hpp"
using namespace tribodyn;
int main(int argc, char** argv) {
    auto c = studies::load_ehl_contact_case(argv[1]);
    const double factor = argc > 2 ? std::atof(argv[2]) : 1.02;
    ehl::PointContactInput in = c.contact;
    in.load_N = c.points[0].load_N; in.speed_1_m_s = c.points[0].speed_1_m_s; in.speed_2_m_s = c.points[0].speed_2_m_s;
    ehl::PointContactState s;
    std::clock_t c0 = std::clock();
    auto r0 = ehl::solve_point_contact(in, c.grid, c.solver, nullptr, &s);
    std::printf("base hc %.2f outer %d cpu %.1f share %.2e\n", r0.central_film_m*1e9, r0.thermal_iterations, double(std::clock()-c0)/CLOCKS_PER_SEC, r0.asperity_load_share);
    std::fflush(stdout);
    in.load_N *= factor;
    c0 = std::clock();
    auto r = ehl::solve_point_contact(in, c.grid, c.solver, &s, nullptr);
    std::printf("warm hc %.2f outer %d cpu %.1f\n", r.central_film_m*1e9, r.thermal_iterations, double(std::clock()-c0)/CLOCKS_PER_SEC);
}

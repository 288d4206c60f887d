// Convergence map of the default EHL solver (issue 11 item 3): Moes M x L over grids and ellipse ratios,
// default SolverOptions, Nijenbanning's fluid (Barus, incompressible). One line per solve:
//   Ry/Rx, M, L, grid, status, finest-grid cycles, residual reduction (last / first finest-grid residual),
//   final residual / discretisation-error estimate, hc/Nijenbanning, hmin/hc, grid-change estimate, time.
// Usage: ehl_map LEVELS_CSV RATIOS_CSV [M_CSV] [L_CSV] [OPTION=VALUE,...]   e.g. ehl_map 3,4,5 1,5 100 10
// The options override SolverOptions / GridOptions fields (the names below, see set_option) to compare a
// candidate default against the current one on the same points.
// L = 0 is the isoviscous limit (alpha = 0) at the speed parameter of L = 10 with alpha = 2e-8.
// The peak resident memory of the process (VmHWM) is printed at the end.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tribodyn/errors.hpp"
#include "tribodyn/ehl/point_contact.hpp"
#include "tribodyn/tribology/film_formulas.hpp"

using namespace tribodyn;
using namespace tribodyn::ehl;

namespace {
constexpr double kE = 2.2e11, kRx = 0.01, kEta = 0.04, kAlpha = 2e-8;

std::vector<double> parse(const char* s) {
    std::vector<double> v;
    std::stringstream ss(s);
    std::string item;
    while (std::getline(ss, item, ',')) v.push_back(std::stod(item));
    return v;
}

long peak_rss_kb() {
    std::ifstream f("/proc/self/status");
    std::string line;
    while (std::getline(f, line))
        if (line.rfind("VmHWM:", 0) == 0) return std::stol(line.substr(6));
    return -1;
}

/// "name=value,name=value" onto the options; an unknown name exits 2.
void set_options(const std::string& text, SolverOptions& o, GridOptions& g) {
    std::stringstream ss(text);
    std::string item;
    while (std::getline(ss, item, ',')) {
        const auto eq = item.find('=');
        const std::string k = item.substr(0, eq);
        const double v = eq == std::string::npos ? 1.0 : std::stod(item.substr(eq + 1));
        if (k == "max_cycles") o.max_cycles_per_level = static_cast<int>(v);
        else if (k == "adaptive_load") o.adaptive_load_relaxation = v != 0;
        else if (k == "film_tolerance") o.film_tolerance = v;
        else if (k == "residual_fraction") o.residual_fraction = v;
        else if (k == "xline") o.relaxation = v != 0 ? RelaxationScheme::XLine : RelaxationScheme::Point;
        else if (k == "omega_gs") o.omega_gauss_seidel = v;
        else if (k == "omega_j") o.omega_jacobi = v;
        else if (k == "switch_ratio") o.switch_ratio = v;
        else if (k == "pre_sweeps") o.pre_sweeps = static_cast<int>(v);
        else if (k == "post_sweeps") o.post_sweeps = static_cast<int>(v);
        else if (k == "fine_post_sweeps") o.fine_post_sweeps = static_cast<int>(v);
        else if (k == "fine_grid_intervals") o.fine_grid_intervals = static_cast<int>(v);
        else if (k == "cycle_index") o.cycle_index = static_cast<int>(v);
        else if (k == "top_single_visit") o.top_single_visit = v != 0;
        else if (k == "coarsest_sweeps") o.coarsest_sweeps = static_cast<int>(v);
        else if (k == "load_relaxation") o.load_relaxation = v;
        else if (k == "max_film_step") o.max_film_constant_step = v;
        else if (k == "coarse_wedge_order") o.coarse_wedge_order = static_cast<int>(v);
        else if (k == "elastic") o.elastic = v != 0;
        else if (k == "coarse_intervals") g.coarse_intervals_x = static_cast<int>(v);
        else if (k == "inlet") g.inlet = v;
        else if (k == "outlet") g.outlet = v;
        else if (k == "side_margin") g.side_margin = v;
        else {
            std::fprintf(stderr, "ehl_map: unknown option '%s'\n", k.c_str());
            std::exit(2);
        }
    }
}

PointContactInput map_case(double M, double L, double ratio) {
    PointContactInput in = input_from_moes(M, L > 0 ? L : 10.0, kE, kRx, kRx * ratio, kEta, kAlpha);
    if (L == 0) in.fluid.pressure_viscosity_per_Pa = 0.0;
    in.fluid.viscosity_model = ViscosityModel::Barus;
    in.fluid.compressible = false;
    return in;
}
}  // namespace

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: ehl_map LEVELS_CSV RATIOS_CSV [M_CSV] [L_CSV]\n");
        return 2;
    }
    const auto levels = parse(argv[1]), ratios = parse(argv[2]);
    const auto Ms = parse(argc > 3 ? argv[3] : "5,10,20,50,100,200,500,1000");
    const auto Ls = parse(argc > 4 ? argv[4] : "0,2.5,5,10,15,20");
    SolverOptions options;
    GridOptions grid;
    if (argc > 5) set_options(argv[5], options, grid);
    if (std::getenv("EHL_MAP_TRACE"))  // every cycle: level, cycle, residual, target
        options.on_cycle = [](const SolveProgress& p) {
            std::printf("#   level %d cycle %2d residual %.3e target %.3e\n", p.level, p.cycle, p.residual, p.target);
        };
    std::printf("# Ry/Rx M L grid status cycles res_reduction res/disc hc/Nij hmin/hc grid_change time_s\n");
    int failed = 0, total = 0;
    for (double lv : levels)
        for (double ratio : ratios)
            for (double L : Ls)
                for (double M : Ms) {
                    const PointContactInput in = map_case(M, L, ratio);
                    GridOptions g = grid;
                    g.levels = static_cast<int>(lv);
                    const auto t0 = std::chrono::steady_clock::now();
                    ++total;
                    try {
                        const PointContactResult r = solve_point_contact(in, g, options, nullptr, nullptr);
                        const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
                        const double Hn = tribology::nijenbanning_central_H(M, L, 1.0 / ratio);
                        const double H = tribology::moes_H_from_film(r.central_film_m, in.speed_1_m_s + in.speed_2_m_s,
                                                                     kEta, kE, r.scales.radius_m);
                        const auto& c = r.stats;
                        std::printf("%4g %6g %4g %5dx%-5d ok   %3d %9.2e %5.2f %6.3f %6.3f %8.2e %7.2f\n", ratio, M, L, r.nx,
                                    r.ny, r.stats.cycles_on_finest, c.residual_reduction(),
                                    c.final_residual / c.truncation_error, H / Hn,
                                    r.minimum_film_m / r.central_film_m, c.grid_change_central, t);
                    } catch (const std::exception& e) {
                        const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
                        ++failed;
                        // EHL_MAP_VERBOSE=1: the whole message (the residual history), else its start.
                        const int width = std::getenv("EHL_MAP_VERBOSE") ? 100000 : 150;
                        std::printf("%4g %6g %4g levels%-5g FAIL %.*s  %7.2f\n", ratio, M, L, lv, width, e.what(), t);
                    }
                    std::fflush(stdout);
                }
    std::printf("# %d of %d solves failed; peak RSS %.1f MB\n", failed, total, peak_rss_kb() / 1024.0);
    return failed ? 1 : 0;
}

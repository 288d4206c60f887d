// Warm start of the steady point-contact solver from a neighbouring converged solution (see warm_start.hpp).
#include "tribodyn/ehl/warm_start.hpp"

#include <algorithm>
#include <cmath>

#include "tribodyn/ehl/multigrid.hpp"
#include "tribodyn/ehl/point_contact.hpp"
#include "tribodyn/ehl/reynolds.hpp"

namespace tribodyn::ehl {
namespace {

/// Same grid (node count, origin and spacing in Hertz half-widths) up to rounding.
bool same_grid(const PointContactState& s, const Level& F) {
    return s.nx == F.nx && s.ny == F.ny && std::abs(s.h - F.h) <= 1e-12 * F.h && std::abs(s.x0 - F.x0) <= 1e-9 * F.h &&
           std::abs(s.y0 - F.y0) <= 1e-9 * F.h;
}

/// src (the state's grid, `stride` values per node) onto F's nodes: a copy on the same grid, else bilinear in
/// the dimensionless coordinates, `outside` beyond the state's domain.
void map_field(const PointContactState& s, const std::vector<double>& src, int stride, const Level& F, double outside,
               std::vector<double>& dst) {
    const std::size_t n = F.size() * static_cast<std::size_t>(stride);
    if (same_grid(s, F)) {
        dst = src;
        return;
    }
    dst.assign(n, outside);
    for (int j = 0; j < F.ny; ++j)
        for (int i = 0; i < F.nx; ++i) {
            const double fx = (F.x(i) - s.x0) / s.h, fy = (F.y(j) - s.y0) / s.h;
            if (!(fx >= 0.0 && fy >= 0.0 && fx <= s.nx - 1 && fy <= s.ny - 1)) continue;
            const int i0 = std::min(static_cast<int>(fx), s.nx - 2), j0 = std::min(static_cast<int>(fy), s.ny - 2);
            const double a = fx - i0, b = fy - j0;
            const std::size_t k00 = static_cast<std::size_t>(j0) * s.nx + i0, k10 = k00 + 1, k01 = k00 + s.nx, k11 = k01 + 1;
            for (int z = 0; z < stride; ++z) {
                auto v = [&](std::size_t k) { return src[k * stride + z]; };
                dst[F.idx(i, j) * stride + z] =
                    (1 - a) * (1 - b) * v(k00) + a * (1 - b) * v(k10) + (1 - a) * b * v(k01) + a * b * v(k11);
            }
        }
}

}  // namespace

bool warm_start_compatible(const PointContactState& s, const PointContactInput& in) {
    const PointContactInput& a = s.input;
    return !s.empty() && a.thermal == in.thermal && a.non_newtonian == in.non_newtonian && a.mixed == in.mixed &&
           a.points_across_film == in.points_across_film;
}

void apply_warm_start(const PointContactState& s, Level& F, const Scales& sc, const PointContactInput& in,
                      ThermalState& thermal) {
    map_field(s, s.P, 1, F, 0.0, F.P);
    for (int j = 0; j < F.ny; ++j) F.P[F.idx(0, j)] = F.P[F.idx(F.nx - 1, j)] = 0.0;
    for (int i = 0; i < F.nx; ++i) F.P[F.idx(i, 0)] = F.P[F.idx(i, F.ny - 1)] = 0.0;
    if (!s.eps_factor.empty()) {
        map_field(s, s.eps_factor, 1, F, 1.0, F.eps_factor);
        map_field(s, s.rho_factor, 1, F, 1.0, F.rho_factor);
        map_field(s, s.eps_factor_slope, 1, F, 0.0, F.eps_factor_slope);
        map_field(s, s.factor_P, 1, F, 0.0, F.factor_P);
    }
    if (!s.Pa.empty()) map_field(s, s.Pa, 1, F, 0.0, F.Pa);
    thermal = ThermalState{};
    if (!s.thermal.T.empty()) {
        const double T0 = in.fluid.temperature_K;
        thermal.nz = s.thermal.nz;
        map_field(s, s.thermal.T, s.thermal.nz, F, T0, thermal.T);
        map_field(s, s.thermal.surface_1_K, 1, F, T0, thermal.surface_1_K);
        map_field(s, s.thermal.surface_2_K, 1, F, T0, thermal.surface_2_K);
        map_field(s, s.thermal.mid_K, 1, F, T0, thermal.mid_K);
    }
    // Film constant: the old central film scaled by the ratio of the Nijenbanning estimates (the film's
    // dependence on load, speed and radii), in the new film units.
    F.H00 = s.H00;
    F.load_rhs = sc.load;
    std::fill(F.f.begin(), F.f.end(), 0.0);
    update_film_and_coefficients(F, sc, in.fluid);
    const double target_m = s.central_film_m * nijenbanning_estimate_m(in, sc) / nijenbanning_estimate_m(s.input, s.scales);
    F.H00 += target_m / sc.film_scale_m() - central_film(F);
    update_film_and_coefficients(F, sc, in.fluid);
}

}  // namespace tribodyn::ehl

#pragma once
// Blok's flash temperature of a thermal EHL result (tests of the thermal solver): the maximum surface
// temperature rise on the centre row against Blok's band-source estimate with the row's own heat (traction x
// sliding speed, averaged over the Hertz width 2a) shared for equal flash temperatures,
// theta_B = 1.11 q_mean sqrt(2a) / (sqrt(rho c k) (sqrt(u1) + sqrt(u2)))
// (Blok 1937; Jaeger 1942: fast-moving band source with the semi-elliptic distribution); and each surface
// against Jaeger's band source with that surface's own share of the heat (the solver's partition, from the heat
// into each solid over the whole contact), theta_i = 1.11 f_i q_mean sqrt(2a / (rho c k u_i)): at a large speed
// ratio the film between the surfaces shares the heat nearly equally instead of equalizing their temperatures.
// Solid 1's properties are used for both solids (the tests' solids are equal steels).
#include <algorithm>
#include <cmath>
#include <cstddef>

#include "tribodyn/ehl/point_contact.hpp"

namespace tribodyn::test {

struct BlokComparison {
    double blok_K = 0, rise_1_K = 0, rise_2_K = 0;  ///< Blok's estimate; the solver's centre-row maxima
    double jaeger_1_K = 0, jaeger_2_K = 0;          ///< Jaeger's estimate of each surface with its share of the heat
    double mean_ratio() const { return 0.5 * (rise_1_K + rise_2_K) / blok_K; }
};

inline BlokComparison blok_flash_temperature(const ehl::PointContactResult& r, const ehl::PointContactInput& in) {
    BlokComparison b;
    const double a = r.hertz_half_width_x_m, du = std::abs(in.speed_1_m_s - in.speed_2_m_s);
    const double dx = r.x_m[1] - r.x_m[0], T0 = in.fluid.temperature_K;
    const std::size_t row = static_cast<std::size_t>((r.ny - 1) / 2) * r.nx;
    double heat_per_length = 0.0;
    for (int i = 0; i < r.nx; ++i) {
        heat_per_length += std::abs(r.traction_Pa[row + i]) * du * dx;
        b.rise_1_K = std::max(b.rise_1_K, r.temperature_surface_1_K[row + i] - T0);
        b.rise_2_K = std::max(b.rise_2_K, r.temperature_surface_2_K[row + i] - T0);
    }
    const tribology::Solid& s = in.solid_1;
    const double q_mean = heat_per_length / (2.0 * a);
    const double band = 1.11 * q_mean * std::sqrt(2.0 * a / (s.density_kg_m3 * s.heat_capacity_J_kgK * s.conductivity_W_mK));
    b.blok_K = band / (std::sqrt(in.speed_1_m_s) + std::sqrt(in.speed_2_m_s));
    const double share_1 = r.heat_to_solid_1_W / (r.heat_to_solid_1_W + r.heat_to_solid_2_W);
    b.jaeger_1_K = band * share_1 / std::sqrt(in.speed_1_m_s);
    b.jaeger_2_K = band * (1.0 - share_1) / std::sqrt(in.speed_2_m_s);
    return b;
}

}  // namespace tribodyn::test

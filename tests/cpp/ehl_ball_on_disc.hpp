#pragma once
// The ball on disc of cases/ehl_srr_sweep.toml (w = 200 N, R = 19.05 mm, steel, eta0 = 0.04 Pa s, alpha = 2e-8 1/Pa,
// Roelands S0 = 1.1, T0 = 313.15 K, tau0 = 5 MPa), isothermal Ree-Eyring unless the caller switches the energy
// equation on. Shared by tests/cpp/test_ehl_traction.cpp and benchmarks/ehl/bench_ehl_thermal_speed.cpp.
#include "tribodyn/ehl/point_contact.hpp"

namespace tribodyn::test {

inline ehl::PointContactInput ball_on_disc(double mean_speed_m_s, double slide_to_roll, double tau0_Pa = 5e6) {
    ehl::PointContactInput in;
    in.load_N = 200.0;
    in.radius_x_m = in.radius_y_m = 19.05e-3;
    in.reduced_modulus_Pa = 200e9 / (1.0 - 0.3 * 0.3);
    in.speed_1_m_s = mean_speed_m_s * (1.0 + 0.5 * slide_to_roll);
    in.speed_2_m_s = mean_speed_m_s * (1.0 - 0.5 * slide_to_roll);
    in.fluid.viscosity_Pa_s = 0.04;
    in.fluid.pressure_viscosity_per_Pa = 2e-8;
    in.fluid.roelands_S0 = 1.1;
    in.fluid.temperature_K = 313.15;
    in.fluid.thermal_expansion_per_K = 6.5e-4;
    in.fluid.eyring_stress_Pa = tau0_Pa;
    in.non_newtonian = true;
    return in;
}

}  // namespace tribodyn::test

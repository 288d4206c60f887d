#pragma once
// The thermal Ree-Eyring timing case of issue 3 / 13 (benchmarks/ehl/README.md): w = 100 N, Rx = Ry = 10 mm,
// E' = 220 GPa, eta0 = 0.04 Pa s, alpha = 2e-8 1/Pa, u_m = 5 m/s, SRR 0.5, 7 points across the film; on 129^2
// (GridOptions levels 3). Shared by bench_ehl_thermal_eyring.cpp and bench_ehl_warm_start.cpp.
#include "tribodyn/ehl/point_contact.hpp"

inline tribodyn::ehl::PointContactInput thermal_eyring_case(bool thermal = true) {
    tribodyn::ehl::PointContactInput in;
    in.load_N = 100.0;
    in.radius_x_m = in.radius_y_m = 0.01;
    in.reduced_modulus_Pa = 2.2e11;
    in.speed_1_m_s = 5.0 * 1.25;
    in.speed_2_m_s = 5.0 * 0.75;
    in.fluid.viscosity_Pa_s = 0.04;
    in.fluid.pressure_viscosity_per_Pa = 2e-8;
    in.thermal = in.non_newtonian = thermal;
    in.points_across_film = 7;
    return in;
}

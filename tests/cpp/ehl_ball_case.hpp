#pragma once
// The steel ball-like EHL contact of the thermal tests (test_ehl_thermal.cpp, test_ehl_warm_start.cpp): w = 100 N,
// Rx = Ry = 10 mm, E' = 220 GPa, eta0 = 0.04 Pa s, alpha = 2e-8 1/Pa, u_m = 5 m/s (M ~ 92, L ~ 16), isothermal
// Newtonian unless the caller switches the models on.
#include "tribodyn/ehl/point_contact.hpp"

namespace tribodyn::test {

inline ehl::PointContactInput steel_ball_contact(double slide_to_roll, double load_N = 100.0) {
    ehl::PointContactInput in;
    in.load_N = load_N;
    in.radius_x_m = in.radius_y_m = 0.01;
    in.reduced_modulus_Pa = 2.2e11;
    in.speed_1_m_s = 5.0 * (1.0 + 0.5 * slide_to_roll);
    in.speed_2_m_s = 5.0 * (1.0 - 0.5 * slide_to_roll);
    in.fluid.viscosity_Pa_s = 0.04;
    in.fluid.pressure_viscosity_per_Pa = 2e-8;
    return in;
}

}  // namespace tribodyn::test

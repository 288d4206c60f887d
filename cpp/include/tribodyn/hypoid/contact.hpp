#pragma once
// Analytical mixed-EHL point contact of one hypoid tooth pair (hypoid paper eqs. 10-13), SI units:
//
//   Hertz with the relative principal radii R_x (minor axis), R_y: semi-axes a, b, area A = pi a b, mean
//       pressure pbar = F / A. The exact solution (elliptic integrals, film_formulas.hpp) costs ~0.2 ms, too
//       much for every right-hand side; since a = a1(R_y/R_x) (F R_x / E')^(1/3) (and b alike), the unit
//       semi-axes a1, b1 are tabulated once per model at 512 log-spaced ratios 1 .. 1e4 and interpolated
//       linearly in (ln ratio, ln a1): within 2e-6 of the exact solution (tests/cpp/test_hypoid_friction.cpp).
//   film: Chittenden, Dowson, Dunn & Taylor (1985) angled entrainment (eq. 13 and its minimum-film
//       companion), entrainment at angle theta to the minor axis, U and W built on
//       1/R_e = cos^2 theta / R_x + sin^2 theta / R_y (film_formulas.hpp)
//   optional inlet thermal reduction (case switch tribology.inlet_thermal_reduction): both films times
//       Gupta, Cheng, Zhu & Wedeven (1992) phi_T(L*, p_h / E', SRR), L* = beta eta0 u^2 / k_f with the
//       lubricant's beta and k_f, SRR = v_s / u (film_formulas.hpp). Chittenden's fit is isothermal;
//       shear heating in the inlet lowers the viscosity that builds the film.
//   lambda = h_c / sigma;  Greenwood-Tripp asperity load W_a and boundary friction f_b on the area A
//   viscous: Evans-Johnson (dimensionally consistent form, evans_johnson.hpp) with R = R_e and the mean
//       pressure pbar, clamped at 0 (`viscous_clamped`); f_v = mu_v (F - W_a)  (the film's share)
//   f = f_v + f_b (eq. 11), power loss PL = f * sliding speed.
// Zero load = no contact: forces and loss 0, film and lambda NaN.
#include <utility>
#include <vector>

#include "tribodyn/tribology/evans_johnson.hpp"
#include "tribodyn/tribology/greenwood_tripp.hpp"
#include "tribodyn/tribology/materials.hpp"

namespace tribodyn::hypoid {

struct PointContactInput {
    double load_N = 0;
    double radius_x_m = 0, radius_y_m = 0;
    double entrainment_angle_rad = 0;
    double entrainment_speed_m_s = 0, sliding_speed_m_s = 0;
};

struct PointContactResult {
    double film_central_m = 0, film_minimum_m = 0, lambda = 0;
    double max_pressure_Pa = 0, mean_pressure_Pa = 0, area_m2 = 0;
    double asperity_load_N = 0, viscous_friction_N = 0, boundary_friction_N = 0, friction_N = 0;
    double friction_coefficient = 0, power_loss_W = 0;
    double thermal_reduction = 1.0;  ///< factor applied to the isothermal films (1 when switched off)
    bool viscous_clamped = false;
};

class PointContactModel {
public:
    PointContactModel(tribology::Lubricant lubricant, tribology::Solid pinion, tribology::Solid gear,
                      tribology::Roughness roughness, bool inlet_thermal_reduction = false);
    PointContactResult evaluate(const PointContactInput& in) const;
    /// Hertz semi-axes (along R_x, along R_y) [m] from the table.
    std::pair<double, double> hertz_semi_axes(double load_N, double radius_x_m, double radius_y_m) const;

private:
    tribology::Lubricant lub_;
    tribology::Roughness rough_;
    tribology::EvansJohnson ej_;
    double E_;
    tribology::GreenwoodTripp gt_;
    bool thermal_;
    std::vector<double> ln_a1_, ln_b1_;  ///< unit semi-axes at ln(ratio) = i * step
    double step_ = 0;
};

}  // namespace tribodyn::hypoid

#include "tribodyn/hypoid/contact.hpp"

#include <cmath>
#include <limits>

#include "tribodyn/errors.hpp"
#include "tribodyn/tribology/film_formulas.hpp"

namespace tribodyn::hypoid {

PointContactModel::PointContactModel(tribology::Lubricant lub, tribology::Solid a, tribology::Solid b,
                                     tribology::Roughness r, bool inlet_thermal_reduction)
    : lub_(lub), rough_(r), ej_(tribology::EvansJohnsonParameters::from(lub, a, b)),
      E_(tribology::reduced_modulus(a, b)), gt_(r, lub, E_), thermal_(inlet_thermal_reduction) {
    require(r.sigma_m > 0, "point contact: roughness sigma expected > 0 m");
    const int n = 512;
    step_ = std::log(1e4) / (n - 1);
    for (int i = 0; i < n; ++i) {
        const auto hz = tribology::hertz_point_contact(1.0, 1.0, 1.0, std::exp(i * step_));
        ln_a1_.push_back(std::log(hz.semi_axis_x_m));
        ln_b1_.push_back(std::log(hz.semi_axis_y_m));
    }
}

std::pair<double, double> PointContactModel::hertz_semi_axes(double F, double rx, double ry) const {
    const bool swap = ry < rx;  // the table has R_y >= R_x
    const double r0 = swap ? ry : rx, ratio = swap ? rx / ry : ry / rx;
    const double x = std::log(ratio) / step_;
    if (!(x <= double(ln_a1_.size() - 1) + 1e-9))  // not require(): its message would be built on every call
        throw InputError("point contact: radius ratio " + std::to_string(ratio) + " beyond the tabulated 1e4");
    const size_t i = std::min(size_t(x), ln_a1_.size() - 2);
    const double w = x - double(i);
    const double scale = std::cbrt(F * r0 / E_);
    const double a = scale * std::exp(ln_a1_[i] + w * (ln_a1_[i + 1] - ln_a1_[i]));
    const double b = scale * std::exp(ln_b1_[i] + w * (ln_b1_[i + 1] - ln_b1_[i]));
    return swap ? std::make_pair(b, a) : std::make_pair(a, b);
}

PointContactResult PointContactModel::evaluate(const PointContactInput& in) const {
    PointContactResult r;
    const double F = in.load_N;
    require(F >= 0 && std::isfinite(F), "point contact: load expected >= 0 N");
    require(in.radius_x_m > 0 && in.radius_y_m > 0, "point contact: radii expected > 0 m");
    require(in.entrainment_speed_m_s >= 0 && in.sliding_speed_m_s >= 0, "point contact: speeds expected >= 0 m/s");
    if (F == 0.0) {
        r.film_central_m = r.film_minimum_m = r.lambda = std::numeric_limits<double>::quiet_NaN();
        return r;
    }
    const auto [ax, ay] = hertz_semi_axes(F, in.radius_x_m, in.radius_y_m);
    r.area_m2 = M_PI * ax * ay;
    r.mean_pressure_Pa = F / r.area_m2;
    r.max_pressure_Pa = 1.5 * r.mean_pressure_Pa;
    const double u = in.entrainment_speed_m_s, th = in.entrainment_angle_rad;
    const double c = std::cos(th), s = std::sin(th);
    const double Re = 1.0 / (c * c / in.radius_x_m + s * s / in.radius_y_m);
    if (u > 0) {
        const auto films = tribology::chittenden_films_m(F, u, lub_.viscosity_Pa_s, lub_.pressure_viscosity_per_Pa, E_,
                                                         in.radius_x_m, in.radius_y_m, th);
        r.film_central_m = films.central_m;
        r.film_minimum_m = films.minimum_m;
        if (thermal_) {
            r.thermal_reduction = tribology::gupta_thermal_reduction(
                lub_.temperature_viscosity_per_K, lub_.viscosity_Pa_s, u, lub_.conductivity_W_mK,
                r.max_pressure_Pa, E_, in.sliding_speed_m_s / u);
            r.film_central_m *= r.thermal_reduction;
            r.film_minimum_m *= r.thermal_reduction;
        }
    }
    r.lambda = r.film_central_m / rough_.sigma_m;
    const auto ac = gt_.contact(r.area_m2, r.lambda);
    r.asperity_load_N = ac.load_N;
    r.boundary_friction_N = ac.friction_N;
    const double Wh = std::max(F - ac.load_N, 0.0);
    if (u > 0 && Wh > 0) {
        const auto ej = ej_.coefficient(r.mean_pressure_Pa, r.film_central_m, Re, u);
        r.viscous_clamped = ej.clamped;
        r.viscous_friction_N = ej.coefficient * Wh;
    }
    r.friction_N = r.viscous_friction_N + r.boundary_friction_N;
    r.friction_coefficient = r.friction_N / F;
    r.power_loss_W = r.friction_N * in.sliding_speed_m_s;
    return r;
}

}  // namespace tribodyn::hypoid

#include "tribodyn/tribology/evans_johnson.hpp"

#include <cmath>
#include <sstream>

#include "tribodyn/errors.hpp"

namespace tribodyn::tribology {
namespace {
constexpr double kPi = 3.14159265358979323846;

void require_positive(double v, const char* fn, const char* name, const char* unit) {
    if (!(std::isfinite(v) && v > 0.0)) {
        std::ostringstream os;
        os << fn << ": " << name << " = " << v << " must be finite and > 0 [" << unit << "]";
        throw InputError(os.str());
    }
}

void require_solid_elastic(const Solid& s, const char* fn, const char* which) {
    std::ostringstream os;
    if (!(std::isfinite(s.youngs_modulus_Pa) && s.youngs_modulus_Pa > 0.0)) {
        os << fn << ": " << which << ": Solid.youngs_modulus_Pa = " << s.youngs_modulus_Pa << " must be finite and > 0 [Pa]";
        throw InputError(os.str());
    }
    if (!(std::isfinite(s.poisson_ratio) && s.poisson_ratio > -1.0 && s.poisson_ratio < 0.5)) {
        os << fn << ": " << which << ": Solid.poisson_ratio = " << s.poisson_ratio << " must lie in (-1, 0.5)";
        throw InputError(os.str());
    }
}
}  // namespace

EvansJohnsonParameters EvansJohnsonParameters::from(const Lubricant& lub, const Solid& a, const Solid& b) {
    const char* fn = "EvansJohnsonParameters::from";
    require_positive(lub.pressure_viscosity_per_Pa, fn, "Lubricant.pressure_viscosity_per_Pa", "1/Pa");
    require_positive(lub.eyring_stress_Pa, fn, "Lubricant.eyring_stress_Pa", "Pa");
    require_positive(lub.conductivity_W_mK, fn, "Lubricant.conductivity_W_mK", "W/(m K)");
    require_positive(lub.viscosity_Pa_s, fn, "Lubricant.viscosity_Pa_s", "Pa s");
    require_positive(lub.temperature_viscosity_per_K, fn, "Lubricant.temperature_viscosity_per_K", "1/K");
    require_positive(a.density_kg_m3, fn, "solid a: Solid.density_kg_m3", "kg/m^3");
    require_positive(a.conductivity_W_mK, fn, "solid a: Solid.conductivity_W_mK", "W/(m K)");
    require_positive(a.heat_capacity_J_kgK, fn, "solid a: Solid.heat_capacity_J_kgK", "J/(kg K)");
    require_positive(b.density_kg_m3, fn, "solid b: Solid.density_kg_m3", "kg/m^3");
    require_positive(b.conductivity_W_mK, fn, "solid b: Solid.conductivity_W_mK", "W/(m K)");
    require_positive(b.heat_capacity_J_kgK, fn, "solid b: Solid.heat_capacity_J_kgK", "J/(kg K)");
    require_solid_elastic(a, fn, "solid a");
    require_solid_elastic(b, fn, "solid b");
    EvansJohnsonParameters p{};
    p.pressure_viscosity_per_Pa = lub.pressure_viscosity_per_Pa;
    p.eyring_stress_Pa = lub.eyring_stress_Pa;
    p.oil_conductivity_W_mK = lub.conductivity_W_mK;
    p.viscosity_Pa_s = lub.viscosity_Pa_s;
    p.temperature_viscosity_per_K = lub.temperature_viscosity_per_K;
    p.reduced_modulus_Pa = reduced_modulus(a, b);
    p.solid_thermal_inertia = 0.5 * (a.conductivity_W_mK * a.density_kg_m3 * a.heat_capacity_J_kgK +
                                     b.conductivity_W_mK * b.density_kg_m3 * b.heat_capacity_J_kgK);
    return p;
}

EvansJohnson::EvansJohnson(const EvansJohnsonParameters& p, EvansJohnsonForm form) {
    const char* fn = "evans_johnson_coefficient";
    require_positive(p.eyring_stress_Pa, fn, "EvansJohnsonParameters.eyring_stress_Pa", "Pa");
    require_positive(p.oil_conductivity_W_mK, fn, "EvansJohnsonParameters.oil_conductivity_W_mK", "W/(m K)");
    require_positive(p.viscosity_Pa_s, fn, "EvansJohnsonParameters.viscosity_Pa_s", "Pa s");
    require_positive(p.reduced_modulus_Pa, fn, "EvansJohnsonParameters.reduced_modulus_Pa", "Pa");
    require_positive(p.solid_thermal_inertia, fn, "EvansJohnsonParameters.solid_thermal_inertia", "W^2 s/(m^4 K^2)");
    if (form == EvansJohnsonForm::Consistent)
        require_positive(p.temperature_viscosity_per_K, fn, "EvansJohnsonParameters.temperature_viscosity_per_K", "1/K");
    const double tau0 = p.eyring_stress_Pa, K = p.oil_conductivity_W_mK;
    const double beta = form == EvansJohnsonForm::Consistent ? p.temperature_viscosity_per_K : 1.0;
    zeta_factor_ = 4.0 / kPi * K / std::sqrt(p.reduced_modulus_Pa * p.solid_thermal_inertia);
    log_factor_ = 1.2 / tau0 * std::sqrt(2.0 * K * p.viscosity_Pa_s / beta);
    pressure_term_ = 0.87 * p.pressure_viscosity_per_Pa * tau0;
    log_term_ = 1.74 * tau0;
}

EvansJohnsonResult EvansJohnson::coefficient(double mean_pressure_Pa, double film_m, double reduced_radius_m,
                                             double entrainment_speed_m_s) const {
    // One comparison each on the way through; the message only on failure.
    auto check = [](double v, const char* name, const char* unit) {
        if (!(std::isfinite(v) && v > 0.0)) require_positive(v, "evans_johnson_coefficient", name, unit);
    };
    check(mean_pressure_Pa, "argument 'mean_pressure_Pa'", "Pa");
    check(film_m, "argument 'film_m'", "m");
    check(reduced_radius_m, "argument 'reduced_radius_m'", "m");
    check(entrainment_speed_m_s, "argument 'entrainment_speed_m_s'", "m/s");
    const double pbar = mean_pressure_Pa, R = reduced_radius_m, h = film_m;
    EvansJohnsonResult r;
    // eq. 17: zeta = (4/pi) K (R/h) sqrt(pbar / (E' R K'rho'c' U))
    r.zeta = zeta_factor_ * (R / h) * std::sqrt(pbar / (R * entrainment_speed_m_s));
    // eq. 16's argument (1.2 / (tau0 h)) sqrt(2 K eta0 / (beta (1 + 9.6 zeta))) and the coefficient
    r.log_argument = log_factor_ / (h * std::sqrt(1.0 + 9.6 * r.zeta));
    r.unclamped_coefficient = pressure_term_ + log_term_ / pbar * std::log(r.log_argument);
    r.clamped = r.unclamped_coefficient < 0.0;
    r.coefficient = r.clamped ? 0.0 : r.unclamped_coefficient;
    return r;
}

EvansJohnsonResult evans_johnson_coefficient(const EvansJohnsonParameters& p, double mean_pressure_Pa,
                                             double film_m, double reduced_radius_m,
                                             double entrainment_speed_m_s, EvansJohnsonForm form) {
    return EvansJohnson(p, form).coefficient(mean_pressure_Pa, film_m, reduced_radius_m, entrainment_speed_m_s);
}

}  // namespace tribodyn::tribology

#include "tribodyn/tribology/line_contact.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "tribodyn/errors.hpp"
#include "tribodyn/tribology/film_formulas.hpp"
#include "tribodyn/tribology/greenwood_tripp.hpp"

namespace tribodyn::tribology {
namespace {
constexpr double kPi = 3.14159265358979323846;

[[noreturn]] void fail(const char* fn, const char* name, double v, const char* expected) {
    std::ostringstream os;
    os << fn << ": " << name << " = " << v << " " << expected;
    throw InputError(os.str());
}
void positive(double v, const char* fn, const char* name, const char* unit) {
    if (!(std::isfinite(v) && v > 0.0)) {
        std::ostringstream e;
        e << "must be finite and > 0 [" << unit << "]";
        fail(fn, name, v, e.str().c_str());
    }
}
void non_negative(double v, const char* fn, const char* name, const char* unit) {
    if (!(std::isfinite(v) && v >= 0.0)) {
        std::ostringstream e;
        e << "must be finite and >= 0 [" << unit << "]";
        fail(fn, name, v, e.str().c_str());
    }
}
}  // namespace

double hertz_line_half_width(double load_N, double face_width_m, double reduced_radius_m, double reduced_modulus_Pa) {
    const char* fn = "hertz_line_half_width";
    non_negative(load_N, fn, "argument 'load_N'", "N");
    positive(face_width_m, fn, "argument 'face_width_m'", "m");
    positive(reduced_radius_m, fn, "argument 'reduced_radius_m'", "m");
    positive(reduced_modulus_Pa, fn, "argument 'reduced_modulus_Pa'", "Pa");
    return std::sqrt(8.0 * load_N * reduced_radius_m / (kPi * face_width_m * reduced_modulus_Pa));
}

namespace {
// h0 = C U^a R^b (F/L)^c of each film formula, with every material constant in C (tested against the
// formulas as written in test_line_contact):
//  eq. 19: 2.5 R (U eta0 alpha / R)^0.7 (alpha E')^0.1 (alpha pbar)^-0.26 with alpha pbar =
//          alpha sqrt(pi E' / 32) (F / (L R))^0.5 (Hertz b): a = 0.7, b = 0.43, c = -0.13;
//  Dowson-Higginson: 2.65 R U*^0.7 G^0.54 W*^-0.13, U* = eta0 U / (E' R), W* = F / (E' R L): same exponents;
//  Dowson-Toyoda: 3.06 R U*^0.69 G^0.56 W*^-0.10: a = 0.69, b = 0.41, c = -0.10.
FilmPowerLaw film_power_law(FilmFormula f, double eta0, double alpha, double E) {
    switch (f) {
        case FilmFormula::PaperEq19:
            return {2.5 * std::pow(eta0 * alpha, 0.7) * std::pow(alpha * E, 0.1) *
                        std::pow(alpha * std::sqrt(kPi * E / 32.0), -0.26), 0.7, 0.43, -0.13};
        case FilmFormula::DowsonHigginsonMinimum:
            return {2.65 * std::pow(eta0 / E, 0.7) * std::pow(alpha * E, 0.54) * std::pow(E, 0.13), 0.7, 0.43, -0.13};
        case FilmFormula::DowsonToyodaCentral:
            return {3.06 * std::pow(eta0 / E, 0.69) * std::pow(alpha * E, 0.56) * std::pow(E, 0.10), 0.69, 0.41, -0.10};
    }
    throw InputError("LineContactModel: LineContactOptions.film has an unknown value");
}

// The model's own checks, before its members validate their parts (so that the messages name its keys).
const Roughness& validated(const Lubricant& lubricant, const Roughness& roughness, const LineContactOptions& opt) {
    const char* fn = "LineContactModel";
    positive(roughness.sigma_m, fn, "Roughness.sigma_m", "m");
    positive(roughness.roughness_parameter, fn, "Roughness.roughness_parameter (xi*beta*sigma)", "-");
    positive(roughness.sigma_over_beta, fn, "Roughness.sigma_over_beta", "-");
    non_negative(lubricant.pressure_shear_coefficient, fn, "Lubricant.pressure_shear_coefficient", "-");
    if (opt.thermal_inlet_reduction)
        positive(lubricant.temperature_viscosity_per_K, fn, "Lubricant.temperature_viscosity_per_K", "1/K");
    if (std::isnan(opt.asperity_lambda_cutoff))
        fail(fn, "LineContactOptions.asperity_lambda_cutoff", opt.asperity_lambda_cutoff, "must not be NaN (use +inf for no cutoff)");
    non_negative(opt.slip_smoothing_speed_m_s, fn, "LineContactOptions.slip_smoothing_speed_m_s", "m/s");
    return roughness;
}
}  // namespace

LineContactModel::LineContactModel(const Lubricant& lubricant, const Solid& a, const Solid& b,
                                   const Roughness& roughness, LineContactOptions options)
    : lub_(lubricant), rough_(validated(lubricant, roughness, options)), opt_(options),
      ej_(EvansJohnsonParameters::from(lubricant, a, b), options.evans_johnson), E_(reduced_modulus(a, b)),
      gt_(roughness, lubricant, E_, options.asperity_lambda_cutoff),
      film_(film_power_law(opt_.film, lub_.viscosity_Pa_s, lub_.pressure_viscosity_per_Pa, E_)) {}

double LineContactModel::film(double F, double L, double R, double U) const {
    if (U == 0.0) return 0.0;
    return film_.C * std::exp(film_.a * std::log(U) + film_.b * std::log(R) + film_.c * std::log(F / L));
}

double LineContactModel::isothermal_film(double F, double L, double R, double U) const {
    const char* fn = "LineContactModel::isothermal_film";
    positive(F, fn, "argument 'load_N'", "N");
    positive(L, fn, "argument 'face_width_m'", "m");
    positive(R, fn, "argument 'reduced_radius_m'", "m");
    non_negative(U, fn, "argument 'entrainment_speed_m_s'", "m/s");
    return film(F, L, R, U);
}

LineContactResult LineContactModel::evaluate(const LineContactInput& in) const {
    // One comparison per input on the way through; the checks that build the message only on failure.
    const char* fn = "LineContactModel::evaluate";
    if (!(in.load_N >= 0.0 && std::isfinite(in.load_N))) non_negative(in.load_N, fn, "LineContactInput.load_N", "N");
    if (!(in.face_width_m > 0.0 && std::isfinite(in.face_width_m)))
        positive(in.face_width_m, fn, "LineContactInput.face_width_m", "m");
    if (!(in.reduced_radius_m > 0.0 && std::isfinite(in.reduced_radius_m)))
        positive(in.reduced_radius_m, fn, "LineContactInput.reduced_radius_m", "m");
    if (!(in.entrainment_speed_m_s >= 0.0 && std::isfinite(in.entrainment_speed_m_s)))
        non_negative(in.entrainment_speed_m_s, fn, "LineContactInput.entrainment_speed_m_s (magnitude)", "m/s");
    if (!(in.sliding_speed_m_s >= 0.0 && std::isfinite(in.sliding_speed_m_s)))
        non_negative(in.sliding_speed_m_s, fn, "LineContactInput.sliding_speed_m_s (magnitude |u1-u2|)", "m/s");

    LineContactResult r;
    if (in.load_N == 0.0) {  // no contact: no force, no loss; film and coefficient undefined
        const double nan = std::numeric_limits<double>::quiet_NaN();
        r.film_central_m = nan;
        r.lambda = nan;
        r.friction_coefficient = nan;
        return r;
    }
    const double F = in.load_N, L = in.face_width_m, R = in.reduced_radius_m;
    const double U = in.entrainment_speed_m_s, dV = in.sliding_speed_m_s;

    // Hertz (hertz_line_half_width, its arguments checked above)
    r.half_width_m = std::sqrt(8.0 * F * R / (kPi * L * E_));
    r.mean_pressure_Pa = F / (2.0 * r.half_width_m * L);
    r.max_pressure_Pa = 4.0 / kPi * r.mean_pressure_Pa;
    const double area = 2.0 * r.half_width_m * L;

    // Film
    double h = film(F, L, R, U);
    if (opt_.thermal_inlet_reduction && U > 0.0) {
        // Gupta et al. (1992), film_formulas.hpp; throws InputError outside the correlation's range.
        r.thermal_film_factor = std::min(1.0, gupta_thermal_reduction(lub_.temperature_viscosity_per_K, lub_.viscosity_Pa_s, U,
                                                                      lub_.conductivity_W_mK, r.max_pressure_Pa, E_, dV / U));
        h *= r.thermal_film_factor;
    }
    r.film_central_m = h;
    r.lambda = h / rough_.sigma_m;

    // Asperities (Greenwood-Tripp): they carry W_a; the film carries the rest.
    const AsperityContact ac = gt_.contact(area, r.lambda);
    r.asperity_load_N = ac.load_N;
    r.asperity_area_m2 = ac.area_m2;
    r.boundary_friction_N = ac.friction_N;
    r.asperity_overload = ac.load_N > F;
    r.hydrodynamic_load_N = std::max(F - ac.load_N, 0.0);

    // Viscous shear of the film (Evans-Johnson), only where there is a film.
    if (h > 0.0) {
        const EvansJohnsonResult ej = ej_.coefficient(r.mean_pressure_Pa, h, R, U);        r.viscous_coefficient = ej.coefficient;
        r.viscous_coefficient_unclamped = ej.unclamped_coefficient;
        r.thermal_parameter_zeta = ej.zeta;
        r.viscous_clamped = ej.clamped;
        const double carried = opt_.viscous_load == ViscousLoad::TotalLoad ? F : r.hydrodynamic_load_N;
        r.viscous_friction_N = ej.coefficient * carried;
    }

    r.friction_N = r.viscous_friction_N + r.boundary_friction_N;
    if (opt_.slip_smoothing_speed_m_s > 0.0) {
        const double s = std::tanh(dV / opt_.slip_smoothing_speed_m_s);
        r.viscous_friction_N *= s;
        r.boundary_friction_N *= s;
        r.friction_N *= s;
    }
    r.friction_coefficient = r.friction_N / F;
    r.power_loss_W = r.friction_N * dV;
    return r;
}

}  // namespace tribodyn::tribology

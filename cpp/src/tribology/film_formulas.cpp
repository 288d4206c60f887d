// Analytical EHL film formulas: see film_formulas.hpp and shared/reference/formulas.md.
#include "tribodyn/tribology/film_formulas.hpp"

#include <cmath>
#include <sstream>
#include <string>

#include "tribodyn/errors.hpp"

namespace tribodyn::tribology {
namespace {

constexpr double kPi = 3.14159265358979323846;

void require_positive(double value, const char* name) {
    if (!(value > 0.0) || !std::isfinite(value)) {
        std::ostringstream os;
        os << name << " = " << value << ": expected a finite positive value";
        throw InputError(os.str());
    }
}

void require_nonnegative(double value, const char* name) {
    if (!(value >= 0.0) || !std::isfinite(value)) {
        std::ostringstream os;
        os << name << " = " << value << ": expected a finite value >= 0";
        throw InputError(os.str());
    }
}

/// Checks shared by every dimensional film formula.
void check_film_inputs(double load_N, double speed_m_s, double viscosity_Pa_s, double alpha_per_Pa,
                       double modulus_Pa, double radius_x_m) {
    require_positive(load_N, "load_N");
    require_positive(speed_m_s, "speed_m_s (entrainment speed)");
    require_positive(viscosity_Pa_s, "viscosity_Pa_s");
    require_nonnegative(alpha_per_Pa, "pressure_viscosity_per_Pa");
    require_positive(modulus_Pa, "reduced_modulus_Pa");
    require_positive(radius_x_m, "radius_x_m");
}

/// Common power-law part U^a G^b W^c of the Hamrock-Dowson-type formulas, on radius R.
double power_group(double load_N, double speed_m_s, double viscosity_Pa_s, double alpha_per_Pa,
                   double modulus_Pa, double radius_m, double eu, double eg, double ew) {
    const double U = viscosity_Pa_s * speed_m_s / (modulus_Pa * radius_m);
    const double G = alpha_per_Pa * modulus_Pa;
    const double W = load_N / (modulus_Pa * radius_m * radius_m);
    return std::pow(U, eu) * std::pow(G, eg) * std::pow(W, ew);
}

/// Radii along (R_e) and across (R_s) an entrainment at angle theta to the x (minor) axis.
void entrainment_radii(double rx, double ry, double theta, double& re, double& rs) {
    const double c = std::cos(theta), s = std::sin(theta);
    re = 1.0 / (c * c / rx + s * s / ry);
    rs = 1.0 / (s * s / rx + c * c / ry);
}

}  // namespace

double ellipticity_hamrock_brewe(double radius_x_m, double radius_y_m) {
    require_positive(radius_x_m, "radius_x_m");
    require_positive(radius_y_m, "radius_y_m");
    return 1.0339 * std::pow(radius_y_m / radius_x_m, 0.636);
}

double elliptic_K(double m) {
    if (!(m >= 0.0 && m < 1.0)) throw InputError("elliptic_K: parameter m must be in [0, 1)");
    double a = 1.0, b = std::sqrt(1.0 - m);
    for (int i = 0; i < 60 && std::abs(a - b) > 1e-16 * a; ++i) {
        const double an = 0.5 * (a + b);
        b = std::sqrt(a * b);
        a = an;
    }
    return kPi / (2.0 * a);
}

double elliptic_E(double m) {
    if (!(m >= 0.0 && m < 1.0)) throw InputError("elliptic_E: parameter m must be in [0, 1)");
    // AGM with the sum of 2^(n-1) c_n^2 (Abramowitz & Stegun 17.6).
    double a = 1.0, b = std::sqrt(1.0 - m), c2sum = 0.5 * m, pow2 = 0.5;
    for (int i = 0; i < 60; ++i) {
        const double c = 0.5 * (a - b);
        const double an = 0.5 * (a + b);
        b = std::sqrt(a * b);
        a = an;
        pow2 *= 2.0;
        c2sum += pow2 * c * c;
        if (std::abs(c) < 1e-16) break;
    }
    return kPi / (2.0 * a) * (1.0 - c2sum);
}

HertzPointContact hertz_point_contact(double load_N, double reduced_modulus_Pa, double radius_x_m,
                                      double radius_y_m) {
    require_positive(load_N, "load_N");
    require_positive(reduced_modulus_Pa, "reduced_modulus_Pa");
    require_positive(radius_x_m, "radius_x_m");
    require_positive(radius_y_m, "radius_y_m");
    const double r_small = std::fmin(radius_x_m, radius_y_m);
    const double r_large = std::fmax(radius_x_m, radius_y_m);
    const double ratio = r_large / r_small;  // = A/B, curvature ratio >= 1
    // Solve [E/(1-m) - K]/(K - E) = ratio for m = e^2 (left side grows monotonically from 1).
    auto f = [&](double m) {
        const double K = elliptic_K(m), E = elliptic_E(m);
        return (E / (1.0 - m) - K) / (K - E) - ratio;
    };
    double m = 0.0;
    if (ratio > 1.0 + 1e-12) {
        double lo = 1e-12, hi = 1.0 - 1e-15;
        for (int i = 0; i < 200; ++i) {
            const double mid = 0.5 * (lo + hi);
            (f(mid) > 0.0 ? hi : lo) = mid;
        }
        m = 0.5 * (lo + hi);
    }
    const double K = elliptic_K(m), E = elliptic_E(m);
    const double k = 1.0 / std::sqrt(1.0 - m);  // major / minor
    const double R = 1.0 / (1.0 / radius_x_m + 1.0 / radius_y_m);
    const double minor = std::cbrt(6.0 * E * load_N * R / (kPi * k * reduced_modulus_Pa));
    const double major = k * minor;
    HertzPointContact h;
    // The minor axis lies along the smaller radius (larger curvature).
    h.semi_axis_x_m = radius_x_m <= radius_y_m ? minor : major;
    h.semi_axis_y_m = radius_x_m <= radius_y_m ? major : minor;
    h.ellipticity = h.semi_axis_y_m / h.semi_axis_x_m;
    h.max_pressure_Pa = 3.0 * load_N / (2.0 * kPi * minor * major);
    const double q = load_N / (kPi * k * reduced_modulus_Pa);
    h.approach_m = K * std::cbrt(9.0 / (2.0 * E * R) * q * q);
    return h;
}

double hamrock_dowson_central_film_m(double load_N, double mean_speed_m_s, double viscosity_Pa_s,
                                     double pressure_viscosity_per_Pa, double reduced_modulus_Pa,
                                     double radius_x_m, double ellipticity_k) {
    check_film_inputs(load_N, mean_speed_m_s, viscosity_Pa_s, pressure_viscosity_per_Pa,
                      reduced_modulus_Pa, radius_x_m);
    require_positive(ellipticity_k, "ellipticity_k");
    return radius_x_m * 2.69 *
           power_group(load_N, mean_speed_m_s, viscosity_Pa_s, pressure_viscosity_per_Pa,
                       reduced_modulus_Pa, radius_x_m, 0.67, 0.53, -0.067) *
           (1.0 - 0.61 * std::exp(-0.73 * ellipticity_k));
}

double hamrock_dowson_minimum_film_m(double load_N, double mean_speed_m_s, double viscosity_Pa_s,
                                     double pressure_viscosity_per_Pa, double reduced_modulus_Pa,
                                     double radius_x_m, double ellipticity_k) {
    check_film_inputs(load_N, mean_speed_m_s, viscosity_Pa_s, pressure_viscosity_per_Pa,
                      reduced_modulus_Pa, radius_x_m);
    require_positive(ellipticity_k, "ellipticity_k");
    return radius_x_m * 3.63 *
           power_group(load_N, mean_speed_m_s, viscosity_Pa_s, pressure_viscosity_per_Pa,
                       reduced_modulus_Pa, radius_x_m, 0.68, 0.49, -0.073) *
           (1.0 - std::exp(-0.68 * ellipticity_k));
}

MoesGroups moes_groups(double load_N, double sum_speed_m_s, double viscosity_Pa_s,
                       double pressure_viscosity_per_Pa, double reduced_modulus_Pa, double radius_x_m) {
    check_film_inputs(load_N, sum_speed_m_s, viscosity_Pa_s, pressure_viscosity_per_Pa,
                      reduced_modulus_Pa, radius_x_m);
    MoesGroups g;
    g.speed_parameter_sum = viscosity_Pa_s * sum_speed_m_s / (reduced_modulus_Pa * radius_x_m);
    const double W = load_N / (reduced_modulus_Pa * radius_x_m * radius_x_m);
    g.M = W * std::pow(g.speed_parameter_sum, -0.75);
    g.L = pressure_viscosity_per_Pa * reduced_modulus_Pa * std::pow(g.speed_parameter_sum, 0.25);
    return g;
}

double moes_film_from_H_m(double H, double sum_speed_m_s, double viscosity_Pa_s,
                          double reduced_modulus_Pa, double radius_x_m) {
    require_nonnegative(H, "H");
    require_positive(sum_speed_m_s, "sum_speed_m_s");
    require_positive(viscosity_Pa_s, "viscosity_Pa_s");
    require_positive(reduced_modulus_Pa, "reduced_modulus_Pa");
    require_positive(radius_x_m, "radius_x_m");
    const double Us = viscosity_Pa_s * sum_speed_m_s / (reduced_modulus_Pa * radius_x_m);
    return H * radius_x_m * std::sqrt(Us);
}

double moes_H_from_film(double film_m, double sum_speed_m_s, double viscosity_Pa_s,
                        double reduced_modulus_Pa, double radius_x_m) {
    require_nonnegative(film_m, "film_m");
    return film_m / moes_film_from_H_m(1.0, sum_speed_m_s, viscosity_Pa_s, reduced_modulus_Pa,
                                       radius_x_m);
}

double nijenbanning_central_H(double M, double L, double radius_ratio_D) {
    require_positive(M, "M");
    require_nonnegative(L, "L");
    require_positive(radius_ratio_D, "radius_ratio_D (Rx/Ry)");
    const double D = radius_ratio_D;
    const double q = 1.0 + 0.006 * std::log(D) + 0.63 * std::pow(D, 4.0 / 7.0);
    const double H_RI = 145.0 * std::pow(1.0 + 0.796 * std::pow(D, 14.0 / 15.0), -15.0 / 7.0) / D / (M * M);
    const double H_EI = 3.18 * std::pow(q, -14.0 / 25.0) * std::pow(D, -1.0 / 15.0) * std::pow(M, -2.0 / 15.0);
    const double H_RP = 1.29 * std::pow(1.0 + 0.691 * D, -2.0 / 3.0) * std::pow(L, 2.0 / 3.0);
    const double H_EP = 1.48 * std::pow(q, -7.0 / 20.0) * std::pow(D, -1.0 / 24.0) * std::pow(M, -1.0 / 12.0) *
                        std::pow(L, 0.75);
    const double H00 = 1.8 / D;
    const double s = 1.5 * (1.0 + std::exp(-1.2 * H_EI / H_RI));
    const double viscous =
        std::pow(std::pow(H_RI, 1.5) + std::pow(std::pow(H_EI, -4.0) + std::pow(H00, -4.0), -3.0 / 8.0),
                 2.0 * s / 3.0);
    // Piezoviscous part (H_RP^-8 + H_EP^-8)^(-s/8); zero when L = 0.
    const double piezo = L > 0.0 ? std::pow(std::pow(H_RP, -8.0) + std::pow(H_EP, -8.0), -s / 8.0) : 0.0;
    return std::pow(viscous + piezo, 1.0 / s);
}

double nijenbanning_central_film_m(double load_N, double sum_speed_m_s, double viscosity_Pa_s,
                                   double pressure_viscosity_per_Pa, double reduced_modulus_Pa,
                                   double radius_x_m, double radius_y_m) {
    require_positive(radius_y_m, "radius_y_m");
    const MoesGroups g = moes_groups(load_N, sum_speed_m_s, viscosity_Pa_s, pressure_viscosity_per_Pa,
                                     reduced_modulus_Pa, radius_x_m);
    const double H = nijenbanning_central_H(g.M, g.L, radius_x_m / radius_y_m);
    return H * radius_x_m * std::sqrt(g.speed_parameter_sum);
}

ChittendenFilms chittenden_films_m(double load_N, double mean_speed_m_s, double viscosity_Pa_s,
                                   double pressure_viscosity_per_Pa, double reduced_modulus_Pa, double radius_x_m,
                                   double radius_y_m, double entrainment_angle_rad) {
    // Chittenden et al. (1985): h = R_e C U^0.68 G^0.49 W^-0.073 [1 - exp(-c (R_s/R_e)^(2/3))] with
    // C, c = 4.31, 1.23 (central) and 3.68, 0.67 (minimum).
    check_film_inputs(load_N, mean_speed_m_s, viscosity_Pa_s, pressure_viscosity_per_Pa, reduced_modulus_Pa,
                      radius_x_m);
    require_positive(radius_y_m, "radius_y_m");
    double re = 0, rs = 0;
    entrainment_radii(radius_x_m, radius_y_m, entrainment_angle_rad, re, rs);
    const double h = re * power_group(load_N, mean_speed_m_s, viscosity_Pa_s, pressure_viscosity_per_Pa,
                                      reduced_modulus_Pa, re, 0.68, 0.49, -0.073);
    const double side = std::pow(rs / re, 2.0 / 3.0);
    return {4.31 * h * (1.0 - std::exp(-1.23 * side)), 3.68 * h * (1.0 - std::exp(-0.67 * side))};
}

double chittenden_central_film_m(double load_N, double mean_speed_m_s, double viscosity_Pa_s,
                                 double pressure_viscosity_per_Pa, double reduced_modulus_Pa,
                                 double radius_x_m, double radius_y_m, double entrainment_angle_rad) {
    return chittenden_films_m(load_N, mean_speed_m_s, viscosity_Pa_s, pressure_viscosity_per_Pa, reduced_modulus_Pa,
                              radius_x_m, radius_y_m, entrainment_angle_rad).central_m;
}

double chittenden_minimum_film_m(double load_N, double mean_speed_m_s, double viscosity_Pa_s,
                                 double pressure_viscosity_per_Pa, double reduced_modulus_Pa,
                                 double radius_x_m, double radius_y_m, double entrainment_angle_rad) {
    return chittenden_films_m(load_N, mean_speed_m_s, viscosity_Pa_s, pressure_viscosity_per_Pa, reduced_modulus_Pa,
                              radius_x_m, radius_y_m, entrainment_angle_rad).minimum_m;
}

double thermal_loading(double temperature_viscosity_per_K, double viscosity_Pa_s, double mean_speed_m_s,
                       double oil_conductivity_W_mK) {
    require_nonnegative(temperature_viscosity_per_K, "temperature_viscosity_per_K");
    require_positive(viscosity_Pa_s, "viscosity_Pa_s");
    require_nonnegative(mean_speed_m_s, "mean_speed_m_s");
    require_positive(oil_conductivity_W_mK, "oil_conductivity_W_mK");
    return temperature_viscosity_per_K * viscosity_Pa_s * mean_speed_m_s * mean_speed_m_s /
           oil_conductivity_W_mK;
}

double gupta_thermal_reduction(double temperature_viscosity_per_K, double viscosity_Pa_s,
                               double mean_speed_m_s, double oil_conductivity_W_mK,
                               double max_hertz_pressure_Pa, double reduced_modulus_Pa,
                               double slide_to_roll_ratio) {
    require_positive(max_hertz_pressure_Pa, "max_hertz_pressure_Pa");
    require_positive(reduced_modulus_Pa, "reduced_modulus_Pa");
    require_nonnegative(slide_to_roll_ratio, "slide_to_roll_ratio (|u1-u2|/u_m)");
    const double Ls = thermal_loading(temperature_viscosity_per_K, viscosity_Pa_s, mean_speed_m_s,
                                      oil_conductivity_W_mK);
    const double num = 1.0 - 13.2 * (max_hertz_pressure_Pa / reduced_modulus_Pa) * std::pow(Ls, 0.42);
    if (!(num > 0.0)) {
        std::ostringstream os;
        os << "gupta_thermal_reduction: thermal loading L* = " << Ls << " with p_h/E' = "
           << max_hertz_pressure_Pa / reduced_modulus_Pa
           << " is outside the correlation's range (numerator <= 0)";
        throw InputError(os.str());
    }
    const double den = 1.0 + 0.213 * (1.0 + 2.23 * std::pow(slide_to_roll_ratio, 0.83)) * std::pow(Ls, 0.64);
    return num / den;
}

double murch_wilson_thermal_reduction(double thermal_loading_L) {
    require_nonnegative(thermal_loading_L, "thermal_loading_L");
    return 3.94 / (3.94 + std::pow(thermal_loading_L, 0.62));
}

}  // namespace tribodyn::tribology

#pragma once
// Greenwood & Tripp (1970) asperity contact of two rough surfaces with a Gaussian summit-height
// distribution: the statistical integrals F_n(lambda) and the asperity load, area and boundary friction
// of the planetary HEV paper's eqs. 10, 12, 14 and 15. SI units throughout.
//
// F_n(lambda) = integral_lambda^inf (s - lambda)^n phi(s) ds, phi the standard normal density.
//   * F_2 has the closed form (1 + lambda^2) Phi_c(lambda) - lambda phi(lambda)  (Phi_c = 1 - Phi).
//   * Any n >= 0 (used for n = 5/2) is evaluated by quadrature: with s = lambda + u^2,
//       F_n(lambda) = integral_0^inf 2 u^(2n+1) phi(lambda + u^2) du,
//     a smooth integrand (no sqrt singularity), integrated by composite Gauss-Legendre (4 panels x 16
//     points, 64 evaluations, ~2.3 us for F_5/2) on [0, u_max], u_max^2 = -lambda +
//     sqrt(max(lambda,0)^2 + 2*60), beyond which the integrand is below e^-60 of its scale. Relative
//     accuracy ~1e-14 for -5 <= lambda <= 30 (checked against 30-50 digit mpmath quadrature at
//     lambda = -5 ... 30; tests/cpp/test_greenwood_tripp.cpp holds the reference values).
// Both are positive, strictly decreasing (dF_n/dlambda = -n F_(n-1)) and go to zero smoothly for large
// lambda (they underflow to exactly 0 only near lambda ~ 38). There is NO cutoff at lambda = 3: the
// paper's polynomial fits (eqs. 11 and 13) and their "0 for lambda > 3" switch are not used (see
// /work/shared/papers/README.md errata: eq. 13 goes negative beyond 2, eq. 11 rises again towards 3).
// A cutoff can still be requested explicitly with `lambda_cutoff` (e.g. 3 to mimic the paper).
#include <limits>

#include "tribodyn/tribology/materials.hpp"

namespace tribodyn::tribology {

/// F_2(lambda): for -3 <= lambda <= 10 from a quintic Hermite table of ln F_2 built once by the quadrature
/// (1e-13 relative, one exponential), elsewhere the closed form (lambda < -3) or the quadrature
/// (lambda > 10, where the closed form's two terms cancel).
double greenwood_tripp_F2(double lambda);
/// F_5/2(lambda): 0.616634, 0.0805623, 0.00542371 at lambda = 0, 1, 2. For -3 <= lambda <= 10 from a
/// quintic Hermite table of ln F_5/2 built once by the quadrature (1e-13 relative, ~20x cheaper), by
/// the quadrature elsewhere; greenwood_tripp_Fn(2.5, lambda) is always the quadrature.
double greenwood_tripp_F52(double lambda);
struct GreenwoodTrippIntegrals {
    double f52 = 0.0, f2 = 0.0;
};
/// F_5/2 and F_2 together (one table position for both): the values of the two functions above.
GreenwoodTrippIntegrals greenwood_tripp_F52_F2(double lambda);
/// General F_n(lambda) for n >= 0 by quadrature (throws InputError for n < 0 or non-finite input).
double greenwood_tripp_Fn(double n, double lambda);

/// Asperity contact of one conjunction (Greenwood-Tripp).
struct AsperityContact {
    double load_N = 0.0;            ///< W_a, eq. 10
    double area_m2 = 0.0;           ///< A_a, eq. 12
    double pressure_Pa = 0.0;       ///< p_m = W_a / A_a (0 when A_a = 0)
    double limiting_shear_Pa = 0.0; ///< tau_L = tau0 + epsilon p_m, eq. 15
    double friction_N = 0.0;        ///< f_bo = tau_L A_a = tau0 A_a + epsilon W_a, eq. 14
};

/// W_a = (16 sqrt2 / 15) pi (xi beta sigma)^2 sqrt(sigma/beta) E' A F_5/2(lambda)   (eq. 10).
/// E' is the reduced modulus WITH the factor 2 (materials.hpp `reduced_modulus`), the one definition
/// used throughout tribodyn; A the apparent (Hertzian) contact area.
double asperity_load(const Roughness& r, double reduced_modulus_Pa, double apparent_area_m2, double lambda,
                     double lambda_cutoff = std::numeric_limits<double>::infinity());

/// A_a = pi^2 (xi beta sigma)^2 A F_2(lambda)   (eq. 12).
double asperity_area(const Roughness& r, double apparent_area_m2, double lambda,
                     double lambda_cutoff = std::numeric_limits<double>::infinity());

/// W_a, A_a and the boundary friction f_bo = (tau0 + epsilon W_a/A_a) A_a of eqs. 14-15, with tau0 the
/// lubricant's Eyring stress and epsilon its pressure-induced shear coefficient. f_bo is evaluated as
/// tau0 A_a + epsilon W_a, which has no 0/0 when A_a -> 0.
AsperityContact greenwood_tripp_contact(const Roughness& r, const Lubricant& lub, double reduced_modulus_Pa,
                                        double apparent_area_m2, double lambda,
                                        double lambda_cutoff = std::numeric_limits<double>::infinity());

/// greenwood_tripp_contact with the roughness, the modulus and the cutoff validated once and the constant
/// factors of eqs. 10 and 12 computed once: for the contact models, which evaluate it at every
/// right-hand side and quadrature node. contact() gives the same values as greenwood_tripp_contact.
class GreenwoodTripp {
public:
    /// InputError names the roughness field or argument that is out of range.
    GreenwoodTripp(const Roughness& r, const Lubricant& lub, double reduced_modulus_Pa,
                   double lambda_cutoff = std::numeric_limits<double>::infinity());
    /// InputError for a negative or non-finite area or a non-finite lambda.
    AsperityContact contact(double apparent_area_m2, double lambda) const;

private:
    double load_ = 0.0, area_ = 0.0;  // W_a / (A F_5/2) [Pa] and A_a / (A F_2) [-]
    double tau0_, epsilon_, cutoff_;
};

}  // namespace tribodyn::tribology

#pragma once
// Viscous (non-Newtonian, thermal) friction of an EHL line contact: the Evans & Johnson (1986, Proc.
// IMechE C 200:313) thermal-Eyring regression, printed as eqs. 16-17 of the planetary HEV paper.
//
// Form implemented (default, EvansJohnsonForm::Consistent):
//
//   mu_v = 0.87 alpha tau0 + 1.74 (tau0 / pbar) ln[ (1.2 / (tau0 h0)) (2 K eta0 / (beta (1 + 9.6 zeta)))^(1/2) ]
//   zeta = (4/pi) (K / (h0/R)) (pbar / (E' R K' rho' c' U))^(1/2)
//
//   alpha  pressure-viscosity coefficient [1/Pa]       tau0  Eyring stress [Pa]
//   K      oil thermal conductivity [W/(m K)]          eta0  ambient viscosity [Pa s]
//   beta   temperature-viscosity coefficient [1/K]     h0    central film [m]
//   pbar   mean Hertz pressure F/(2 b L) [Pa]          R     reduced radius [m]
//   E'     reduced modulus WITH the factor 2 [Pa]      U     entrainment speed (u1+u2)/2 [m/s]
//   K' rho' c'  thermal inertia (effusivity^2) of the solids [W^2 s/(m^4 K^2)]; for two different solids
//               the arithmetic mean of the two products is used (exact for identical solids, the case
//               Evans & Johnson fitted).
//
// Why beta: as printed in the paper (EvansJohnsonForm::AsPrinted, kept for comparison only) the
// logarithm's argument has units K^-1/2 -- the regression comes from a thermal Eyring analysis in which
// the viscosity falls as exp(-beta dT), and beta belongs under K eta0 (shared/papers/README.md errata).
// With beta the argument is dimensionless: [W/(m K) * Pa s / (1/K)]^(1/2) = Pa m, over tau0 h0 = Pa m.
// zeta is dimensionless as printed.
//
// Clamp policy: the regression is a fit, valid only in its fitted range; for thick films, low pressure
// or slow rolling the logarithm becomes negative enough that mu_v < 0. A negative viscous friction is
// unphysical: the coefficient is then clamped to 0 and `clamped` is set, so that callers can count how
// often it happened (LineContactResult::viscous_clamped). No upper bound is imposed.
#include "tribodyn/tribology/materials.hpp"

namespace tribodyn::tribology {

enum class EvansJohnsonForm {
    Consistent,  ///< beta under K eta0 (default, dimensionless argument)
    AsPrinted,   ///< the paper's eq. 16 literally (argument in K^-1/2 taken in SI numbers): comparison only
};

/// Property groups entering the regression, gathered from the lubricant and the two solids.
struct EvansJohnsonParameters {
    double pressure_viscosity_per_Pa;     ///< alpha
    double eyring_stress_Pa;              ///< tau0
    double oil_conductivity_W_mK;         ///< K
    double viscosity_Pa_s;                ///< eta0
    double temperature_viscosity_per_K;   ///< beta
    double reduced_modulus_Pa;            ///< E' (with the factor 2)
    double solid_thermal_inertia;         ///< K' rho' c' [W^2 s / (m^4 K^2)]

    /// From materials; validates every field (InputError names the field, the value and the expectation).
    static EvansJohnsonParameters from(const Lubricant& lub, const Solid& a, const Solid& b);
};

struct EvansJohnsonResult {
    double coefficient = 0.0;            ///< mu_v after the clamp (>= 0)
    double unclamped_coefficient = 0.0;  ///< the regression's raw value (may be negative)
    double zeta = 0.0;                   ///< thermal parameter, eq. 17
    double log_argument = 0.0;           ///< the logarithm's argument (dimensionless in the Consistent form)
    bool clamped = false;                ///< unclamped_coefficient < 0 and was set to 0
};

/// The regression with its parameters validated once and their constant groups computed once, for the
/// contact models that evaluate it at every right-hand side and quadrature node. coefficient() gives the
/// values of evans_johnson_coefficient.
class EvansJohnson {
public:
    /// InputError names a parameter that is not finite and > 0.
    explicit EvansJohnson(const EvansJohnsonParameters& p, EvansJohnsonForm form = EvansJohnsonForm::Consistent);
    /// mu_v for one contact; every argument must be finite and > 0 (InputError names the argument).
    EvansJohnsonResult coefficient(double mean_pressure_Pa, double film_m, double reduced_radius_m,
                                   double entrainment_speed_m_s) const;

private:
    double zeta_factor_ = 0.0;    // (4/pi) K / sqrt(E' K'rho'c')
    double log_factor_ = 0.0;     // (1.2 / tau0) sqrt(2 K eta0 / beta) [m]
    double pressure_term_ = 0.0;  // 0.87 alpha tau0
    double log_term_ = 0.0;       // 1.74 tau0 [Pa]
};

/// mu_v for one contact; every argument must be finite and > 0 (InputError names the argument).
EvansJohnsonResult evans_johnson_coefficient(const EvansJohnsonParameters& p, double mean_pressure_Pa,
                                             double film_m, double reduced_radius_m,
                                             double entrainment_speed_m_s,
                                             EvansJohnsonForm form = EvansJohnsonForm::Consistent);

}  // namespace tribodyn::tribology

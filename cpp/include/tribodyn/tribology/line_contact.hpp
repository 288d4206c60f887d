#pragma once
// Analytical mixed-EHL line contact of one tooth pair: the tribological model of the planetary HEV paper
// (Mohammadpour, Theodossiades & Rahnejat, eqs. 9-21) with its errata applied (shared/papers/README.md).
// SI units throughout. What is computed, in order:
//
//   E'   = 2 / [(1-nu1^2)/E1 + (1-nu2^2)/E2]        reduced modulus WITH the factor 2 (eq. 20 omits it;
//                                                   one definition is used everywhere, materials.hpp)
//   b    = sqrt(8 F R / (pi L E'))                  Hertz line-contact half-width with this E' (eq. 21)
//   pbar = F / (2 b L),  pmax = (4/pi) pbar         mean and maximum Hertz pressure
//   h0   film, FilmFormula (default: eq. 19 as printed, see below), optionally x phi_T (thermal inlet)
//   lambda = h0 / sigma
//   A    = 2 b L                                    apparent contact area
//   W_a, A_a                                        Greenwood-Tripp, eqs. 10 and 12 (exact F_5/2, F_2)
//   f_bo = (tau0 + eps W_a/A_a) A_a                 boundary friction, eqs. 14-15
//   W_h  = max(F - W_a, 0)                          load carried by the fluid film
//   mu_v = Evans-Johnson (eqs. 16-17, with beta: evans_johnson.hpp), clamped at 0 (viscous_clamped)
//   f_v  = mu_v W_h                                 viscous friction (eq. 16 multiplies F; the film only
//                                                   carries W_h -- ViscousLoad::TotalLoad restores eq. 16)
//   f    = f_v + f_bo (eq. 9),  mu = f / F,  PL = f dV (eq. 18)
//
// Who carries the load: the asperity summits that reach through the film carry W_a (Greenwood-Tripp for
// the gap h0); the pressurised film carries the rest, W_h. The film thickness and the Hertz pressure are
// computed from the whole load F (the usual decoupled mixed-EHL approximation: W_a is a few per cent of F
// at gear lambdas). If W_a > F (very rough, lightly loaded) W_h = 0 and `asperity_overload` is set.
//
// Eq. 19 as printed, h0 = 2.5 R (U eta0 alpha / R)^0.7 (alpha E')^0.1 (F alpha / (2 L b))^-0.26, is
// dimensionally sound: U eta0 alpha / R, alpha E' and alpha pbar are all dimensionless. With the Hertz b
// above, alpha pbar = G sqrt(pi W / 32), so eq. 19 is exactly
//     h0/R = 2.5 (32/pi)^0.13 U*^0.7 G^0.54 W*^-0.13 = 3.381 U*^0.7 G^0.54 W*^-0.13,
// (U* = eta0 U/(E'R), G = alpha E', W* = F/(E' R L)), i.e. the Dowson-Higginson exponents with a
// coefficient 3.381 instead of 2.65: eq. 19 is 1.276 x Dowson-Higginson at ANY condition. That ratio is
// the usual central/minimum film ratio of a line contact: Dowson-Higginson 2.65 is the minimum film, eq. 19
// gives the central film h_c0 the paper uses for lambda. (Had eq. 20's E* = E'/2 been used in both
// eq. 19 and eq. 21, b grows by sqrt2 and the film by 2^-0.1 * 2^0.13 = 2^0.03, i.e. 2 % only.)
// The Dowson-Toyoda (1979) central film 3.06 U*^0.69 G^0.56 W*^-0.10 is offered as a second alternative.
//
// Zero load means "no contact": every force, area and loss is 0, and the film, lambda and friction
// coefficient are NaN (undefined). Zero entrainment (U = 0) gives no film: h0 = 0, lambda = 0, all load on
// asperities, no viscous friction (not counted as a clamp).
//
// Friction is returned as a magnitude; the mesh element applies the sign of the sliding velocity
// (u1 - u2). The Evans-Johnson regression is the plateau of the thermal-Eyring traction curve and does
// not depend on dV, so f does not vanish at the pitch point (only PL does); set
// `slip_smoothing_speed_m_s` > 0 to scale f by tanh(dV / v_s) if a continuous friction is wanted.
#include <limits>

#include "tribodyn/tribology/evans_johnson.hpp"
#include "tribodyn/tribology/greenwood_tripp.hpp"
#include "tribodyn/tribology/materials.hpp"

namespace tribodyn::tribology {

struct LineContactInput {
    double load_N = 0.0;                 ///< normal load on this tooth pair (>= 0; 0 means no contact)
    double face_width_m = 0.0;           ///< L
    double reduced_radius_m = 0.0;       ///< R(X), radius of relative curvature (> 0)
    double entrainment_speed_m_s = 0.0;  ///< U = (u1 + u2)/2 (>= 0, magnitude)
    double sliding_speed_m_s = 0.0;      ///< dV = |u1 - u2| (>= 0)
};

struct LineContactResult {
    double film_central_m = 0.0;        ///< h0 [m]
    double lambda = 0.0;                ///< h0 / sigma
    double half_width_m = 0.0;          ///< Hertz b [m]
    double mean_pressure_Pa = 0.0;      ///< pbar = F / (2 b L)
    double max_pressure_Pa = 0.0;       ///< pmax = 4 pbar / pi
    double asperity_load_N = 0.0;       ///< W_a
    double asperity_area_m2 = 0.0;      ///< A_a
    double viscous_friction_N = 0.0;    ///< f_v
    double boundary_friction_N = 0.0;   ///< f_bo
    double friction_N = 0.0;            ///< f = f_v + f_bo (magnitude)
    double friction_coefficient = 0.0;  ///< f / F
    double power_loss_W = 0.0;          ///< PL = f dV
    bool viscous_clamped = false;       ///< the Evans-Johnson regression went negative and was clamped to 0
    // diagnostics
    double hydrodynamic_load_N = 0.0;           ///< W_h = max(F - W_a, 0)
    double viscous_coefficient = 0.0;           ///< mu_v after the clamp
    double viscous_coefficient_unclamped = 0.0; ///< raw Evans-Johnson value
    double thermal_parameter_zeta = 0.0;        ///< eq. 17
    double thermal_film_factor = 1.0;           ///< phi_T applied to the film (1 unless thermal option)
    bool asperity_overload = false;             ///< W_a > F (W_h clamped to 0)
};

enum class FilmFormula {
    PaperEq19,               ///< eq. 19 as printed (= 3.381 U^0.7 G^0.54 W^-0.13, central film)
    DowsonHigginsonMinimum,  ///< h_min/R = 2.65 U^0.7 G^0.54 W^-0.13
    DowsonToyodaCentral,     ///< h_c/R = 3.06 U^0.69 G^0.56 W^-0.10
};

enum class ViscousLoad {
    HydrodynamicShare,  ///< f_v = mu_v (F - W_a): the film shears only the load it carries (default)
    TotalLoad,          ///< f_v = mu_v F: eq. 16 as printed
};

struct LineContactOptions {
    FilmFormula film = FilmFormula::PaperEq19;
    /// Multiply the film by the Gupta et al. (1992) thermal inlet factor
    /// phi_T = [1 - 13.2 (pmax/E') L*^0.42] / [1 + 0.213 (1 + 2.23 SRR^0.83) L*^0.64],
    /// L* = beta eta0 U^2 / K, SRR = dV/U (film_formulas.hpp: gupta_thermal_reduction, which throws
    /// InputError outside the correlation's range); capped at 1. The paper's model is isothermal (off).
    bool thermal_inlet_reduction = false;
    EvansJohnsonForm evans_johnson = EvansJohnsonForm::Consistent;
    ViscousLoad viscous_load = ViscousLoad::HydrodynamicShare;
    /// Asperity contact switched off for lambda above this; +inf = never (exact F_n). 3 mimics the paper.
    double asperity_lambda_cutoff = std::numeric_limits<double>::infinity();
    /// > 0: scale the friction by tanh(dV / v_s) [m/s]; 0 = the paper's slip-independent magnitude.
    double slip_smoothing_speed_m_s = 0.0;
};

/// h0 = C U^a R^b (F/L)^c [m]: the film formulas above with their material constants gathered in C.
struct FilmPowerLaw {
    double C = 0.0, a = 0.0, b = 0.0, c = 0.0;
};

class LineContactModel {
public:
    /// Validates the materials (InputError names the field, the value and the expectation).
    LineContactModel(const Lubricant& lubricant, const Solid& a, const Solid& b, const Roughness& roughness,
                     LineContactOptions options = {});

    /// One tooth pair; throws InputError on bad input, naming the argument.
    LineContactResult evaluate(const LineContactInput& in) const;

    const Lubricant& lubricant() const { return lub_; }
    const Roughness& roughness() const { return rough_; }
    const LineContactOptions& options() const { return opt_; }
    double reduced_modulus_Pa() const { return E_; }

    /// Film thickness h0 [m] of the chosen formula (before the thermal factor) for load F on face width L.
    double isothermal_film(double load_N, double face_width_m, double reduced_radius_m,
                           double entrainment_speed_m_s) const;

private:
    /// The film formula without the argument checks (evaluate checks its inputs once).
    double film(double load_N, double face_width_m, double reduced_radius_m, double entrainment_speed_m_s) const;

    Lubricant lub_;
    Roughness rough_;
    LineContactOptions opt_;
    EvansJohnson ej_;
    double E_;
    GreenwoodTripp gt_;
    FilmPowerLaw film_;
};

/// Hertz half-width b = sqrt(8 F R / (pi L E')) [m] (E' with the factor 2).
double hertz_line_half_width(double load_N, double face_width_m, double reduced_radius_m, double reduced_modulus_Pa);

}  // namespace tribodyn::tribology

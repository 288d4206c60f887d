#pragma once
// Analytical EHL film-thickness formulas and the Hertz point contact, SI units throughout.
// Sources and checked worked numbers: shared/reference/formulas.md.
//
// Conventions: E' = 2 / [(1-nu1^2)/E1 + (1-nu2^2)/E2]; u_m = (u1+u2)/2 the mean entrainment speed;
// Rx the reduced radius along the entrainment, Ry across it. Every function throws tribodyn::InputError
// (naming the argument) for a non-positive load, speed, viscosity, modulus or radius; none returns NaN.
namespace tribodyn::tribology {

/// Hamrock-Brewe approximation of the ellipticity k = b/a (transverse over entrainment-direction
/// semi-axis): k = 1.0339 (Ry/Rx)^0.636. Note it gives 1.0339, not 1, for a circular contact.
double ellipticity_hamrock_brewe(double radius_x_m, double radius_y_m);

/// Dry Hertz contact of two bodies with principal reduced radii Rx, Ry (aligned axes).
struct HertzPointContact {
    double semi_axis_x_m = 0;       ///< a, semi-axis along x (the Rx direction)
    double semi_axis_y_m = 0;       ///< b, semi-axis along y
    double max_pressure_Pa = 0;     ///< p_h = 3 w / (2 pi a b)
    double approach_m = 0;          ///< mutual approach (rigid-body interference) delta
    double ellipticity = 1;         ///< k = b / a (exact, from the complete elliptic integrals)
};
/// Exact Hertz solution (complete elliptic integrals by AGM, eccentricity by bisection).
HertzPointContact hertz_point_contact(double load_N, double reduced_modulus_Pa, double radius_x_m,
                                      double radius_y_m);

/// Complete elliptic integrals of the first and second kind, K(m), E(m), parameter m = e^2 in [0, 1).
double elliptic_K(double m);
double elliptic_E(double m);

/// Hamrock & Dowson (1977) central film thickness h_c [m]:
/// hc/Rx = 2.69 U^0.67 G^0.53 W^-0.067 (1 - 0.61 exp(-0.73 k)), U = eta0 u_m/(E'Rx), G = alpha E',
/// W = w/(E'Rx^2). `ellipticity_k` = b/a; pass ellipticity_hamrock_brewe(Rx, Ry) as in the paper.
double hamrock_dowson_central_film_m(double load_N, double mean_speed_m_s, double viscosity_Pa_s,
                                     double pressure_viscosity_per_Pa, double reduced_modulus_Pa,
                                     double radius_x_m, double ellipticity_k);
/// Hamrock & Dowson (1977) minimum film thickness h_min [m]:
/// hmin/Rx = 3.63 U^0.68 G^0.49 W^-0.073 (1 - exp(-0.68 k)).
double hamrock_dowson_minimum_film_m(double load_N, double mean_speed_m_s, double viscosity_Pa_s,
                                     double pressure_viscosity_per_Pa, double reduced_modulus_Pa,
                                     double radius_x_m, double ellipticity_k);

/// Moes dimensionless groups built on the SUM speed u_s = u1 + u2 = 2 u_m:
/// U_s = eta0 u_s/(E'Rx), M = W U_s^-3/4, L = G U_s^1/4, and H = (h/Rx) U_s^-1/2.
struct MoesGroups {
    double M = 0;
    double L = 0;
    double speed_parameter_sum = 0;  ///< U_s
};
MoesGroups moes_groups(double load_N, double sum_speed_m_s, double viscosity_Pa_s,
                       double pressure_viscosity_per_Pa, double reduced_modulus_Pa, double radius_x_m);
/// Film thickness [m] from the Moes dimensionless H: h = H Rx U_s^1/2.
double moes_film_from_H_m(double H, double sum_speed_m_s, double viscosity_Pa_s,
                          double reduced_modulus_Pa, double radius_x_m);
/// Moes dimensionless H from a film thickness [m].
double moes_H_from_film(double film_m, double sum_speed_m_s, double viscosity_Pa_s,
                        double reduced_modulus_Pa, double radius_x_m);

/// Nijenbanning, Venner & Moes (1994), Wear 176:217, dimensionless central film H_c(M, L, D),
/// D = Rx/Ry (D = 1 circular, D < 1 for contacts wide across the entrainment). A fit to numerical
/// solutions: a few per cent scatter, more at low M.
double nijenbanning_central_H(double M, double L, double radius_ratio_D);
/// Same, dimensional: central film [m]. `sum_speed_m_s` is u1 + u2.
double nijenbanning_central_film_m(double load_N, double sum_speed_m_s, double viscosity_Pa_s,
                                   double pressure_viscosity_per_Pa, double reduced_modulus_Pa,
                                   double radius_x_m, double radius_y_m);

/// Chittenden, Dowson, Dunn & Taylor (1985): entrainment at angle theta to the minor axis (the Rx
/// direction). 1/R_e = cos^2/Rx + sin^2/Ry along the entrainment, R_s perpendicular; U, W on R_e:
/// Hc = 4.31 U^0.68 G^0.49 W^-0.073 [1 - exp(-1.23 (R_s/R_e)^(2/3))], h = Hc R_e.
double chittenden_central_film_m(double load_N, double mean_speed_m_s, double viscosity_Pa_s,
                                 double pressure_viscosity_per_Pa, double reduced_modulus_Pa,
                                 double radius_x_m, double radius_y_m, double entrainment_angle_rad);
/// Hmin = 3.68 U^0.68 G^0.49 W^-0.073 [1 - exp(-0.67 (R_s/R_e)^(2/3))], h = Hmin R_e.
double chittenden_minimum_film_m(double load_N, double mean_speed_m_s, double viscosity_Pa_s,
                                 double pressure_viscosity_per_Pa, double reduced_modulus_Pa,
                                 double radius_x_m, double radius_y_m, double entrainment_angle_rad);

struct ChittendenFilms {
    double central_m = 0.0, minimum_m = 0.0;
};
/// Both Chittenden films at once: they share R_e, R_s, the power group U^0.68 G^0.49 W^-0.073 and
/// (R_s/R_e)^(2/3) (for the contact models that need both at every right-hand side). The values of the
/// two functions above.
ChittendenFilms chittenden_films_m(double load_N, double mean_speed_m_s, double viscosity_Pa_s,
                                   double pressure_viscosity_per_Pa, double reduced_modulus_Pa, double radius_x_m,
                                   double radius_y_m, double entrainment_angle_rad);

/// Thermal loading L* = beta eta0 u_m^2 / k_f (dimensionless).
double thermal_loading(double temperature_viscosity_per_K, double viscosity_Pa_s, double mean_speed_m_s,
                       double oil_conductivity_W_mK);
/// Gupta, Cheng, Zhu & Wedeven (1992) thermal reduction factor of the inlet film:
/// phi_T = [1 - 13.2 (p_h/E') L*^0.42] / [1 + 0.213 (1 + 2.23 SRR^0.83) L*^0.64], SRR = |u1-u2|/u_m.
/// Clipped below at 0 would hide misuse: throws InputError if the numerator is not positive.
double gupta_thermal_reduction(double temperature_viscosity_per_K, double viscosity_Pa_s,
                               double mean_speed_m_s, double oil_conductivity_W_mK,
                               double max_hertz_pressure_Pa, double reduced_modulus_Pa,
                               double slide_to_roll_ratio);
/// Murch & Wilson (1975), pure rolling: phi_T = 3.94 / (3.94 + L*^0.62).
double murch_wilson_thermal_reduction(double thermal_loading_L);

}  // namespace tribodyn::tribology

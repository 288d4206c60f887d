// Mixed-EHL line contact of one tooth pair (planetary HEV paper eqs. 9-21 with the errata):
// cpp/include/tribodyn/tribology/line_contact.hpp.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "tribodyn/errors.hpp"
#include "tribodyn/tribology/line_contact.hpp"

using namespace tribodyn::tribology;

namespace {
// The materials.hpp defaults are the paper's Table 2 (fluid K and c as corrected by the errata),
// beta = 0.03 1/K (not in the paper), roughness xi beta sigma = 0.055, sigma/beta = 1e-3 and
// sigma = sqrt2 * 1.25 * Ra with Ra = 0.6 um; MaterialDefaultsAreTable2 pins them, because every hand
// value below was computed with them.
Lubricant table2_oil() { return Lubricant{}; }
Solid steel() { return Solid{}; }
Roughness table2_rough() { return Roughness{}; }
LineContactModel model(LineContactOptions o = {}) { return LineContactModel(table2_oil(), steel(), steel(), table2_rough(), o); }

// Reference case: sun-planet pitch point of Table 1 (r_s = 24 mm, r_p = 16 mm, pressure angle 21.34 deg):
// R = r_s r_p sin(phi) / (r_s + r_p) = 3.49346 mm; F = 1000 N on L = 15 mm (face width not in the
// paper), U = 5 m/s, dV = 1 m/s.
const double kR = 0.024 * 0.016 * std::sin(21.34 * M_PI / 180.0) / 0.040;
LineContactInput reference() { return {1000.0, 0.015, kR, 5.0, 1.0}; }

std::string message_of(const LineContactModel& m, const LineContactInput& in) {
    try {
        m.evaluate(in);
    } catch (const tribodyn::InputError& e) {
        return e.what();
    }
    return "no throw";
}
}  // namespace

TEST(LineContact, MaterialDefaultsAreTable2) {
    const Lubricant l;
    EXPECT_EQ(l.viscosity_Pa_s, 0.08);
    EXPECT_EQ(l.pressure_viscosity_per_Pa, 2.1e-8);
    EXPECT_EQ(l.eyring_stress_Pa, 2.3e6);
    EXPECT_EQ(l.conductivity_W_mK, 0.14);
    EXPECT_EQ(l.heat_capacity_J_kgK, 2000.0);
    EXPECT_EQ(l.temperature_viscosity_per_K, 0.03);
    EXPECT_EQ(l.pressure_shear_coefficient, 0.047);
    const Solid s;
    EXPECT_EQ(s.youngs_modulus_Pa, 200e9);
    EXPECT_EQ(s.poisson_ratio, 0.3);
    EXPECT_EQ(s.density_kg_m3, 7850.0);
    EXPECT_EQ(s.conductivity_W_mK, 46.0);
    EXPECT_EQ(s.heat_capacity_J_kgK, 470.0);
    const Roughness r;
    EXPECT_DOUBLE_EQ(r.sigma_m, 0.6e-6 * 1.25 * std::sqrt(2.0));
    EXPECT_EQ(r.roughness_parameter, 0.055);
    EXPECT_EQ(r.sigma_over_beta, 1e-3);
}

TEST(LineContact, HandComputedReferenceCase) {
    // Hand computation (Python, double precision, F_n by mpmath), step by step:
    //   E'   = 2 / (2 * 0.91 / 200e9)                    = 2.197802e11 Pa
    //   b    = sqrt(8 * 1000 * 3.493455e-3 / (pi * 0.015 * 2.197802e11)) = 5.194667e-5 m
    //   pbar = 1000 / (2 * 5.194667e-5 * 0.015)         = 641.6837 MPa,  pmax = 4/pi pbar = 817.0171 MPa
    //   h0   = 2.5 R (U eta0 alpha / R)^0.7 (alpha E')^0.1 (alpha pbar)^-0.26            (eq. 19)
    //        = 2.5 * 3.493455e-3 * (2.404499e-9)^0.7 * (4615.38)^0.1 * (13.47536)^-0.26 = 1.204072 um
    //   lambda = 1.204072 / 1.060660 = 1.135210;  F_5/2 = 0.05828894, F_2 = 0.05551750
    //   A    = 2 b L = 1.558400e-6 m^2
    //   W_a  = 4.739075 * 0.055^2 * sqrt(1e-3) * E' A F_5/2 = 9.050502 N    (eq. 10)
    //   A_a  = pi^2 0.055^2 A F_2 = 2.583057e-9 m^2                          (eq. 12)
    //   f_bo = 2.3e6 A_a + 0.047 W_a = 0.4313146 N                            (eqs. 14-15)
    //   mu_v = 0.0354427 (test_evans_johnson.cpp);  W_h = 1000 - 9.050502 = 990.9495 N
    //   f_v  = mu_v W_h = 35.12194 N;  f = 35.55326 N;  mu = 0.03555326;  PL = f * 1 m/s = 35.55326 W
    // Tolerance 1e-9 relative (same arithmetic; F_n agree to 1e-12).
    const LineContactResult r = model().evaluate(reference());
    const double tol = 1e-9;
    EXPECT_NEAR(r.half_width_m / 5.194667041024331e-05, 1.0, tol);
    EXPECT_NEAR(r.mean_pressure_Pa / 641683731.9906527, 1.0, tol);
    EXPECT_NEAR(r.max_pressure_Pa / 817017102.7837389, 1.0, tol);
    EXPECT_NEAR(r.film_central_m / 1.2040717542546313e-06, 1.0, tol);
    EXPECT_NEAR(r.lambda / 1.1352097366248426, 1.0, tol);
    EXPECT_NEAR(r.asperity_load_N / 9.050502452206253, 1.0, tol);
    EXPECT_NEAR(r.asperity_area_m2 / 2.5830570283350134e-09, 1.0, tol);
    EXPECT_NEAR(r.boundary_friction_N / 0.4313146464188644, 1.0, tol);
    EXPECT_NEAR(r.hydrodynamic_load_N / 990.9494975477937, 1.0, tol);
    EXPECT_NEAR(r.viscous_friction_N / 35.121944344266566, 1.0, tol);
    EXPECT_NEAR(r.friction_N / 35.55325899068543, 1.0, tol);
    EXPECT_NEAR(r.friction_coefficient / 0.03555325899068543, 1.0, tol);
    EXPECT_NEAR(r.power_loss_W / 35.55325899068543, 1.0, tol);
    EXPECT_FALSE(r.viscous_clamped);
    EXPECT_FALSE(r.asperity_overload);
    EXPECT_EQ(r.thermal_film_factor, 1.0);
}

TEST(LineContact, Eq19IsDowsonHigginsonTimes1276) {
    // With the Hertz b, alpha pbar = G sqrt(pi W/32), so eq. 19 = 2.5 (32/pi)^0.13 U^0.7 G^0.54 W^-0.13
    // = 1.2756577 x Dowson-Higginson (H_min = 2.65 U^0.7 G^0.54 W^-0.13, Dowson & Higginson 1977) at any
    // condition -- the usual central/minimum film ratio of a line contact. Identity: tolerance 1e-12.
    LineContactOptions dh;
    dh.film = FilmFormula::DowsonHigginsonMinimum;
    const LineContactModel m19 = model(), mdh = model(dh);
    const double ratio = 2.5 / 2.65 * std::pow(32.0 / M_PI, 0.13);
    EXPECT_NEAR(ratio, 1.2756577, 1e-7);
    for (double F : {50.0, 1000.0, 8000.0})
        for (double U : {0.3, 5.0, 30.0}) {
            const LineContactInput in{F, 0.015, kR, U, 0.0};
            EXPECT_NEAR(m19.evaluate(in).film_central_m / mdh.evaluate(in).film_central_m / ratio, 1.0, 1e-12);
        }
    // Hand value of Dowson-Higginson at the reference case: U* = 5.209513e-12, G = 4615.38,
    // W* = 8.683209e-5 -> h_min = 0.9438831 um (Python).
    EXPECT_NEAR(mdh.evaluate(reference()).film_central_m / 9.438831215571726e-07, 1.0, 1e-9);
}

TEST(LineContact, FilmFormulasAsPrintedAtAnyLoadSpeedRadiusAndWidth) {
    // The model evaluates each film formula as C U^a R^b (F/L)^c with the material constants gathered in
    // C once (line_contact.cpp); here they are written out as printed: eq. 19 with the Hertz b and pbar,
    // Dowson-Higginson and Dowson-Toyoda with U* = eta0 U / (E' R), G = alpha E', W* = F / (E' R L).
    // Same formula, different rounding: tolerance 1e-12.
    const Lubricant oil = table2_oil();
    const double eta0 = oil.viscosity_Pa_s, alpha = oil.pressure_viscosity_per_Pa;
    const double E = reduced_modulus(steel(), steel());
    LineContactOptions dh, dt;
    dh.film = FilmFormula::DowsonHigginsonMinimum;
    dt.film = FilmFormula::DowsonToyodaCentral;
    const LineContactModel m19 = model(), mdh = model(dh), mdt = model(dt);
    for (double F : {20.0, 1000.0, 9000.0})
        for (double U : {0.2, 5.0, 40.0})
            for (double R : {1e-3, kR, 2e-2})
                for (double L : {0.005, 0.03}) {
                    const double b = std::sqrt(8 * F * R / (M_PI * L * E)), pbar = F / (2 * L * b);
                    const double h19 = 2.5 * R * std::pow(U * eta0 * alpha / R, 0.7) * std::pow(alpha * E, 0.1) *
                                       std::pow(alpha * pbar, -0.26);
                    const double Us = eta0 * U / (E * R), G = alpha * E, W = F / (E * R * L);
                    const double hdh = 2.65 * R * std::pow(Us, 0.7) * std::pow(G, 0.54) * std::pow(W, -0.13);
                    const double hdt = 3.06 * R * std::pow(Us, 0.69) * std::pow(G, 0.56) * std::pow(W, -0.10);
                    const LineContactInput in{F, L, R, U, 0.0};
                    EXPECT_NEAR(m19.evaluate(in).film_central_m / h19, 1.0, 1e-12) << F << " " << U << " " << R << " " << L;
                    EXPECT_NEAR(mdh.isothermal_film(F, L, R, U) / hdh, 1.0, 1e-12) << F << " " << U << " " << R << " " << L;
                    EXPECT_NEAR(mdt.isothermal_film(F, L, R, U) / hdt, 1.0, 1e-12) << F << " " << U << " " << R << " " << L;
                }
}

TEST(LineContact, Eq19WithinTenPercentOfDowsonToyodaCentralFilm) {
    // Dowson & Toyoda (1979) central line-contact film H_c = 3.06 U^0.69 G^0.56 W^-0.10 has slightly
    // different exponents: eq. 19 / Dowson-Toyoda measured 0.9977 at the reference case (hand: Dowson-
    // Toyoda 1.206896 um) and between 0.914 and 1.102 over F = 100-6000 N on 15 mm, U = 0.5-20 m/s,
    // R = 2-8 mm (pbar 130-2080 MPa), i.e. typical gear conditions: tolerance 11 %.
    LineContactOptions dt;
    dt.film = FilmFormula::DowsonToyodaCentral;
    const LineContactModel m19 = model(), mdt = model(dt);
    EXPECT_NEAR(mdt.evaluate(reference()).film_central_m / 1.2068956369850702e-06, 1.0, 1e-9);
    for (double F : {100.0, 300.0, 1000.0, 3000.0, 6000.0})
        for (double U : {0.5, 2.0, 5.0, 20.0})
            for (double R : {2e-3, kR, 8e-3}) {
                const LineContactInput in{F, 0.015, R, U, 0.0};
                EXPECT_NEAR(m19.evaluate(in).film_central_m / mdt.evaluate(in).film_central_m, 1.0, 0.11)
                    << F << " N, " << U << " m/s, R " << R;
            }
}

TEST(LineContact, ThickFilmCarriesNoAsperityLoad) {
    // Very smooth surfaces (sigma = 10 nm): lambda = 120, F_5/2 underflows to 0 -> W_a = A_a = f_bo = 0,
    // the film carries the whole load and the friction is purely viscous.
    Roughness smooth = table2_rough();
    smooth.sigma_m = 1e-8;
    const LineContactModel m(table2_oil(), steel(), steel(), smooth);
    const LineContactResult r = m.evaluate(reference());
    EXPECT_GT(r.lambda, 100.0);
    EXPECT_EQ(r.asperity_load_N, 0.0);
    EXPECT_EQ(r.asperity_area_m2, 0.0);
    EXPECT_EQ(r.boundary_friction_N, 0.0);
    EXPECT_EQ(r.hydrodynamic_load_N, 1000.0);
    EXPECT_DOUBLE_EQ(r.friction_N, r.viscous_friction_N);
}

TEST(LineContact, PureRollingHasNoPowerLoss) {
    // dV = 0 (pitch point): PL = f dV = 0 exactly. The paper's friction magnitude does not depend on dV
    // (Evans-Johnson is the traction plateau), so f stays at its reference value 35.55 N; with the
    // tanh slip smoothing option the friction itself vanishes at dV = 0.
    LineContactInput in = reference();
    in.sliding_speed_m_s = 0.0;
    const LineContactResult r = model().evaluate(in);
    EXPECT_EQ(r.power_loss_W, 0.0);
    EXPECT_NEAR(r.friction_N / 35.55325899068543, 1.0, 1e-9);
    LineContactOptions smooth;
    smooth.slip_smoothing_speed_m_s = 0.05;
    const LineContactResult s = model(smooth).evaluate(in);
    EXPECT_EQ(s.friction_N, 0.0);
    EXPECT_EQ(s.power_loss_W, 0.0);
    in.sliding_speed_m_s = 1.0;  // tanh(20) = 1 to 1e-17
    EXPECT_NEAR(model(smooth).evaluate(in).friction_N / 35.55325899068543, 1.0, 1e-12);
}

TEST(LineContact, ZeroLoadMeansNoContact) {
    LineContactInput in = reference();
    in.load_N = 0.0;
    const LineContactResult r = model().evaluate(in);
    EXPECT_EQ(r.friction_N, 0.0);
    EXPECT_EQ(r.viscous_friction_N, 0.0);
    EXPECT_EQ(r.boundary_friction_N, 0.0);
    EXPECT_EQ(r.power_loss_W, 0.0);
    EXPECT_EQ(r.asperity_load_N, 0.0);
    EXPECT_EQ(r.half_width_m, 0.0);
    EXPECT_TRUE(std::isnan(r.film_central_m));  // undefined without contact
    EXPECT_TRUE(std::isnan(r.friction_coefficient));
    EXPECT_FALSE(r.viscous_clamped);
}

TEST(LineContact, ZeroEntrainmentIsBoundaryLubrication) {
    // U = 0: no film (h0 = 0, lambda = 0): asperities carry W_a = 4.5e-4 E' A F_5/2(0) (eq. 10), no
    // viscous friction (not a clamp). Hand: W_a = 4.739075*0.055^2*sqrt(1e-3)*E'*A*0.6166342 = 95.7446 N.
    LineContactInput in = reference();
    in.entrainment_speed_m_s = 0.0;
    const LineContactResult r = model().evaluate(in);
    EXPECT_EQ(r.film_central_m, 0.0);
    EXPECT_EQ(r.lambda, 0.0);
    EXPECT_EQ(r.viscous_friction_N, 0.0);
    EXPECT_FALSE(r.viscous_clamped);
    const double Wa = 16.0 * std::sqrt(2.0) / 15.0 * M_PI * 0.055 * 0.055 * std::sqrt(1e-3) * (200e9 / 0.91) *
                      1.5584001123072993e-06 * 0.61663421899684391;
    EXPECT_NEAR(Wa, 95.7446, 1e-3);
    EXPECT_NEAR(r.asperity_load_N / Wa, 1.0, 1e-9);
    EXPECT_NEAR(r.friction_N / (2.3e6 * r.asperity_area_m2 + 0.047 * Wa), 1.0, 1e-12);
}

TEST(LineContact, ClampAtLightLoadsIsRareWithBetaAndCommonAsPrinted) {
    // Sweep of light-to-moderate road loads: F = 10-1000 N on L = 15 mm (pbar 64-642 MPa) at the
    // reference radius, U = 0.5-20 m/s, dV = 1 m/s. Measured clamp counts (of 7 x 6 = 42 points):
    // consistent form (beta = 0.03) 10, all at pbar <= 203 MPa (64 MPa: U >= 2 m/s; 91: U >= 5;
    // 143: U >= 10; 203: U = 20); as printed 24: every point at pbar <= 143 MPa, and up to 287 MPa
    // at U >= 10 m/s -- the errata's "negative below roughly 230 MPa".
    LineContactOptions printed;
    printed.evans_johnson = EvansJohnsonForm::AsPrinted;
    const LineContactModel mc = model(), mp = model(printed);
    int nc = 0, np = 0;
    for (double F : {10.0, 20.0, 50.0, 100.0, 200.0, 500.0, 1000.0})
        for (double U : {0.5, 1.0, 2.0, 5.0, 10.0, 20.0}) {
            const LineContactInput in{F, 0.015, kR, U, 1.0};
            const LineContactResult a = mc.evaluate(in), b = mp.evaluate(in);
            nc += a.viscous_clamped;
            np += b.viscous_clamped;
            for (const LineContactResult* r : {&a, &b}) {
                ASSERT_GE(r->viscous_friction_N, 0.0);
                ASSERT_GE(r->viscous_coefficient, 0.0);
                if (r->viscous_clamped) {
                    EXPECT_LT(r->viscous_coefficient_unclamped, 0.0);
                    EXPECT_EQ(r->viscous_friction_N, 0.0);
                }
            }
        }
    EXPECT_EQ(nc, 10);
    EXPECT_EQ(np, 24);
    EXPECT_FALSE(mc.evaluate({200.0, 0.015, kR, 20.0, 1.0}).viscous_clamped);  // mu_v = 0.0118
    EXPECT_TRUE(mp.evaluate({200.0, 0.015, kR, 20.0, 1.0}).viscous_clamped);   // raw -0.0127
}

TEST(LineContact, OptionsCutoffTotalLoadAndThermalFactor) {
    // Cutoff at lambda = 3 (paper's switch) removes the asperity share of a lambda = 3.3 contact.
    LineContactInput thick{200.0, 0.015, kR, 20.0, 1.0};
    const LineContactResult base = model().evaluate(thick);
    ASSERT_GT(base.lambda, 3.0);
    EXPECT_GT(base.asperity_load_N, 0.0);
    LineContactOptions cut;
    cut.asperity_lambda_cutoff = 3.0;
    EXPECT_EQ(model(cut).evaluate(thick).asperity_load_N, 0.0);

    // Eq. 16 as printed multiplies the whole flank load: f_v = mu_v F = 0.0354427 * 1000 = 35.4427 N.
    LineContactOptions total;
    total.viscous_load = ViscousLoad::TotalLoad;
    EXPECT_NEAR(model(total).evaluate(reference()).viscous_friction_N / 35.442718757292296, 1.0, 1e-9);

    // Gupta et al. (1992) thermal factor, shared/reference/formulas.md worked example: beta = 0.03,
    // eta0 = 0.04, U = 10 m/s, K = 0.13, pmax = 1.5 GPa, E' = 220 GPa -> L* = 0.923, phi_T = 0.759
    // (SRR = 0) and 0.627 (SRR = 0.5); tolerance 1e-3 (the published 3 digits).
    Lubricant oil = table2_oil();
    oil.viscosity_Pa_s = 0.04;
    oil.conductivity_W_mK = 0.13;
    Solid s = steel();
    s.youngs_modulus_Pa = 220e9 * 0.91;  // E' = 220 GPa
    LineContactOptions th;
    th.thermal_inlet_reduction = true;
    const LineContactModel m(oil, s, s, table2_rough(), th);
    const double L = 0.015, pmax = 1.5e9;
    const double F = 2.0 * M_PI * kR * L * pmax * pmax / 220e9;  // pmax = sqrt(F E' / (2 pi R L))
    const LineContactResult r0 = m.evaluate({F, L, kR, 10.0, 0.0});
    EXPECT_NEAR(r0.max_pressure_Pa / pmax, 1.0, 1e-12);
    EXPECT_NEAR(r0.thermal_film_factor, 0.759, 1e-3);
    EXPECT_NEAR(m.evaluate({F, L, kR, 10.0, 5.0}).thermal_film_factor, 0.627, 1e-3);
    EXPECT_NEAR(r0.film_central_m / (0.759 * m.isothermal_film(F, L, kR, 10.0)), 1.0, 2e-3);
}

TEST(LineContact, BadInputNamesTheArgument) {
    const LineContactModel m = model();
    LineContactInput in = reference();
    in.load_N = -1.0;
    EXPECT_NE(message_of(m, in).find("load_N"), std::string::npos);
    in = reference();
    in.face_width_m = 0.0;
    EXPECT_NE(message_of(m, in).find("face_width_m"), std::string::npos);
    in = reference();
    in.reduced_radius_m = -1e-3;
    EXPECT_NE(message_of(m, in).find("reduced_radius_m"), std::string::npos);
    in = reference();
    in.entrainment_speed_m_s = NAN;
    EXPECT_NE(message_of(m, in).find("entrainment_speed_m_s"), std::string::npos);
    in = reference();
    in.sliding_speed_m_s = -2.0;
    const std::string msg = message_of(m, in);
    EXPECT_NE(msg.find("sliding_speed_m_s"), std::string::npos);
    EXPECT_NE(msg.find("-2"), std::string::npos);  // the value is quoted
    Roughness bad = table2_rough();
    bad.sigma_m = 0.0;
    try {
        LineContactModel(table2_oil(), steel(), steel(), bad);
        FAIL() << "no throw";
    } catch (const tribodyn::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("sigma_m"), std::string::npos);
    }
}

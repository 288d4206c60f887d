// Ree-Eyring traction curve of the point-contact solver against references built independently of its
// generalized Reynolds / cross-film solution:
//  - Couette integrals over the solved pressure and film: the Newtonian one, F_N = int eta(p) |du| / h dA
//    (linear region), and the Ree-Eyring one, F_E = int tau0 asinh(eta(p) |du| / (h tau0)) dA (the Eyring
//    stress of a film sheared by the sliding alone; Johnson & Tevaarwerk 1977, formulas.md);
//  - the Eyring limiting behaviour: where eta gamma_dot >> tau0 the stress is tau0 ln(2 eta gamma_dot / tau0),
//    so a doubling of the sliding speed adds tau0 ln 2 over that area A_eff, and the traction there is
//    proportional to tau0 up to the logarithm (Johnson & Tevaarwerk 1977; Evans & Johnson 1986: the
//    "Eyring" / "plastic-elastic" regimes of the traction map at high pressure and slip).
// Contact: the ball on disc of cases/ehl_srr_sweep.toml (w = 200 N, R = 19.05 mm, steel, eta0 = 0.04 Pa s,
// alpha = 2e-8 1/Pa, Roelands S0 = 1.1, tau0 = 5 MPa), isothermal, at u_m = 5 m/s, 129 x 113 nodes.
#include <gtest/gtest.h>

#include <cmath>

#include "ehl_ball_on_disc.hpp"
#include "ehl_blok_estimate.hpp"
#include "tribodyn/ehl/point_contact.hpp"

using namespace tribodyn::ehl;

namespace {

using tribodyn::test::ball_on_disc;

GridOptions grid_129() {
    GridOptions g;
    g.levels = 3;
    return g;
}

/// Couette integrals over the solved fields: Newtonian, Ree-Eyring, and the area where eta |du| / h
/// exceeds `plateau_ratio` tau0 (the logarithmic part of the Eyring law).
struct CouetteReference {
    double newtonian_N = 0, eyring_N = 0, plateau_area_m2 = 0;
};

CouetteReference couette_reference(const PointContactResult& r, const PointContactInput& in, double plateau_ratio) {
    CouetteReference c;
    const double du = std::abs(in.speed_2_m_s - in.speed_1_m_s), tau0 = in.fluid.eyring_stress_Pa;
    const double dA = (r.x_m[1] - r.x_m[0]) * (r.y_m[1] - r.y_m[0]);
    for (std::size_t k = 0; k < r.pressure_Pa.size(); ++k) {
        const double eta = in.fluid.viscosity_Pa_s * viscosity_ratio(in.fluid, r.pressure_Pa[k], in.fluid.temperature_K);
        const double stress = eta * du / r.film_m[k];
        c.newtonian_N += stress * dA;
        c.eyring_N += tau0 * std::asinh(stress / tau0) * dA;
        if (stress > plateau_ratio * tau0) c.plateau_area_m2 += dA;
    }
    return c;
}

}  // namespace

TEST(EhlTraction, LinearRegionMatchesNewtonianCouetteIntegral) {
    // SRR 1e-6 (|du| = 5 um/s): eta gamma_dot < 0.1 tau0 everywhere, so the traction is the Newtonian Couette
    // shear. The solver's traction is the mean of the two surface stresses of the Ree-Eyring film; it falls
    // below eta |du| / h where the Poiseuille stress passes tau0 (the inlet and the exit constriction), which
    // lowers the Couette stiffness by about 1/<cosh(tau_p/tau0)>. Measured ratio 0.997; tolerance 3 %.
    const PointContactInput in = ball_on_disc(5.0, 1e-6);
    const PointContactResult r = solve_point_contact(in, grid_129());
    const CouetteReference c = couette_reference(r, in, 0.1);
    EXPECT_EQ(c.plateau_area_m2, 0.0);  // really linear
    EXPECT_NEAR(r.friction_force_N / c.newtonian_N, 1.0, 0.03);
    // Linearity itself: twice the sliding, twice the traction (1 %).
    const PointContactResult r2 = solve_point_contact(ball_on_disc(5.0, 2e-6), grid_129());
    EXPECT_NEAR(r2.friction_force_N / r.friction_force_N, 2.0, 0.02);
}

TEST(EhlTraction, EyringRegionFollowsTheEyringStress) {
    // SRR 0.5, 1, 2 at u_m = 5 m/s (|du| = 2.5, 5, 10 m/s): eta gamma_dot / tau0 ~ 1e6 over the Hertz zone.
    //  - the traction equals the Eyring Couette integral F_E of its own fields (the Poiseuille stress adds
    //    only in the inlet and at the exit); tolerance 3 % (measured 0.997);
    //  - plateau: the increment per doubling of the sliding speed is tau0 ln 2 A_eff, A_eff the area where
    //    eta gamma_dot > 10 tau0 (asinh(2x) - asinh(x) = ln 2 within 0.3 % there), plus what the thinner film
    //    and the changed pressure of the faster sliding add, D = dF_E - tau0 ln 2 A_eff (the film falls from
    //    826 to 747 nm between SRR 0.5 and 2). Checked: dF - D against tau0 ln 2 A_eff, 15 % (measured 1.00 and
    //    0.99; D is 0.22 and 0.35 N of the increments 0.95 and 1.11 N);
    //  - the log-log slope of mu(SRR) is far below the linear region's 1: < 0.2 (measured 0.14-0.15).
    const double srr[] = {0.5, 1.0, 2.0}, tau0 = 5e6;
    PointContactResult r[3];
    CouetteReference c[3];
    for (int k = 0; k < 3; ++k) {
        const PointContactInput in = ball_on_disc(5.0, srr[k]);
        r[k] = solve_point_contact(in, grid_129());
        c[k] = couette_reference(r[k], in, 10.0);
        EXPECT_NEAR(r[k].friction_force_N / c[k].eyring_N, 1.0, 0.03) << srr[k];
    }
    for (int k = 1; k < 3; ++k) {
        const double plateau = tau0 * std::log(2.0) * c[k - 1].plateau_area_m2;
        const double field_change = (c[k].eyring_N - c[k - 1].eyring_N) - plateau;
        const double dF = r[k].friction_force_N - r[k - 1].friction_force_N;
        EXPECT_NEAR((dF - field_change) / plateau, 1.0, 0.15) << srr[k];
        EXPECT_GT(plateau, 0.5 * dF) << srr[k];  // the log law carries most of the increment
        EXPECT_LT(std::log(r[k].friction_coefficient / r[k - 1].friction_coefficient) / std::log(2.0), 0.2) << srr[k];
    }
}

TEST(EhlTraction, EyringTractionScalesWithTheEyringStress) {
    // Halving tau0 at SRR 1 (Eyring region): F = int tau0 ln(2 eta gamma_dot / tau0) dA predicts
    // F(tau0 / 2) / F(tau0) = 1/2 + tau0 ln 2 A_eff / (2 F(tau0)) = 0.538 here, not 1/2 nor 1; the ratio of the
    // solver's tractions (measured 0.551) is checked against the ratio of the Eyring Couette integrals of the
    // two solutions (0.556; 3 %), each traction against its own integral (3 %), and lies in (0.5, 0.6).
    PointContactInput in = ball_on_disc(5.0, 1.0);
    const PointContactResult full = solve_point_contact(in, grid_129());
    const CouetteReference cf = couette_reference(full, in, 10.0);
    in.fluid.eyring_stress_Pa = 2.5e6;
    const PointContactResult half = solve_point_contact(in, grid_129());
    const CouetteReference ch = couette_reference(half, in, 10.0);
    EXPECT_NEAR(half.friction_force_N / ch.eyring_N, 1.0, 0.03);
    EXPECT_NEAR((half.friction_force_N / full.friction_force_N) / (ch.eyring_N / cf.eyring_N), 1.0, 0.03);
    EXPECT_GT(half.friction_force_N / full.friction_force_N, 0.5);
    EXPECT_LT(half.friction_force_N / full.friction_force_N, 0.6);
}

TEST(EhlTraction, ThermalTractionPassesAMaximumAndFalls) {
    // With the energy equation (nz = 7, steel solids of the case) the shear heating lowers the viscosity and
    // the traction passes a maximum and falls (thermal softening; Johnson & Tevaarwerk 1977, Evans & Johnson
    // 1986), where the isothermal Eyring traction keeps rising (test above). 2 m/s, SRR 0.1, 0.3, 1: measured
    // mu 0.0324, 0.0336, 0.0286 (temperature rise 8, 24, 65 K) against 0.0494 isothermal at SRR 1. Checked:
    // the maximum lies inside (mu(0.3) above both ends) and mu(1) < 0.7 x isothermal mu(1).
    auto thermal = [](double srr) {
        PointContactInput in = ball_on_disc(2.0, srr);
        in.thermal = true;  // oil (0.13 W/mK, 2000 J/kgK, 870 kg/m3) and steel solids: the defaults, as in the case
        return solve_point_contact(in, grid_129());
    };
    const PointContactResult a = thermal(0.1), b = thermal(0.3), c = thermal(1.0);
    const PointContactResult iso = solve_point_contact(ball_on_disc(2.0, 1.0), grid_129());
    EXPECT_GT(b.friction_coefficient, a.friction_coefficient);
    EXPECT_GT(b.friction_coefficient, c.friction_coefficient);
    EXPECT_LT(c.friction_coefficient, 0.7 * iso.friction_coefficient);
    EXPECT_GT(c.max_temperature_rise_K, b.max_temperature_rise_K);
}

TEST(EhlTraction, ThermalReeEyringAt10MetresPerSecondAndSrr1Converges) {
    // Issue 11: the thermal Ree-Eyring iteration raised "temperature diverged" at 10 m/s from SRR 0.3 (exit
    // constriction): the flux control of the energy equation rescaled the pressure gradient by one
    // Newtonian step, which overshoots the exponential Eyring flux (now solved for the flux, thermal.cpp),
    // and the surface temperatures were updated explicitly against a wall flux that falls as they rise (now
    // implicit in the moving source's own cell). Coarse grid (33 x 29: the test checks the iteration, not the
    // film). SRR 0.3 against conservation: heat generated = into both solids + convected, 1 % (measured
    // 0.9993, +100 K). SRR 1 against conservation, 1 % (measured 0.9961; before the energy equation's shear
    // heat was linearized in T it closed to 0.42, the temperatures of that iteration not converged: mu 0.0239,
    // +257 K, 12 outer iterations) and thermal softening: mu below 0.7 x the isothermal Eyring mu of the same
    // contact and grid (measured 0.0132 against 0.0523, +179 K, 8 outer iterations).
    GridOptions g;
    g.levels = 2;
    g.coarse_intervals_x = 16;
    PointContactInput low = ball_on_disc(10.0, 0.3);
    low.thermal = true;
    const PointContactResult a = solve_point_contact(low, g);
    const double sources = a.heat_generated_W + a.heat_compression_W;
    const double sinks = a.heat_to_solid_1_W + a.heat_to_solid_2_W + a.heat_convected_W + a.heat_sideways_W;
    EXPECT_NEAR(sinks / sources, 1.0, 0.01);
    EXPECT_GT(a.max_temperature_rise_K, 20.0);
    PointContactInput in = ball_on_disc(10.0, 1.0);
    in.thermal = true;
    const PointContactResult r = solve_point_contact(in, g);
    const double r_sources = r.heat_generated_W + r.heat_compression_W;
    const double r_sinks = r.heat_to_solid_1_W + r.heat_to_solid_2_W + r.heat_convected_W + r.heat_sideways_W;
    EXPECT_NEAR(r_sinks / r_sources, 1.0, 0.01);
    const PointContactResult iso = solve_point_contact(ball_on_disc(10.0, 1.0), g);
    EXPECT_LT(r.friction_coefficient, 0.7 * iso.friction_coefficient);
    EXPECT_GT(r.max_temperature_rise_K, a.max_temperature_rise_K);
    EXPECT_LT(r.max_temperature_rise_K, 1000.0);
}

namespace {

/// Issue 11 item 3: thermal Ree-Eyring at SRR 1.5 and u_m = `mean_speed_m_s` on 65 x 57 (before the shear heat
/// of the energy equation was linearized in T, 20 m/s passed 2000 K in its first energy solve), with SRR 0.1
/// and the isothermal Eyring solve of SRR 1.5 on the same grid, against references independent of the iteration:
///  - conservation: heat generated + compression = into both solids + convected + sideways, 1 % (measured
///    0.9963 at 10 m/s, 0.9909 at 20 m/s; 0.9981 / 0.9952 on 129 x 113, benchmarks/ehl/results_thermal_speed.txt);
///  - thermal softening (Johnson & Tevaarwerk 1977; Evans & Johnson 1986, the thermal regime of the traction
///    map at high sliding speed): mu(1.5) < 0.7 mu(0.1), past the maximum (measured 0.49, 0.57), and
///    < 0.35 x the isothermal Eyring mu of SRR 1.5 (measured 0.19, 0.13);
///  - the centre-row surface temperatures against Jaeger's fast band source with each surface's share of the
///    heat (tribodyn::test::blok_flash_temperature), in the 25 % band of EhlThermal.SurfaceFlashTemperatureFollowsBlok
///    (measured fast / slow surface 0.99 / 1.15 at 10 m/s, 1.02 / 1.19 at 20 m/s; the heat splits 0.53 / 0.47).
///    Blok's equal-temperature partition does not hold at this speed ratio (u1 / u2 = 7): the film between the
///    surfaces shares the heat nearly equally, and the mean of the two rises is 1.34 / 1.39 x Blok's estimate,
///    as an equal split predicts ((sqrt u1 + sqrt u2)^2 / (4 sqrt(u1 u2)) = 1.26).
void check_thermal_srr_1_5(double mean_speed_m_s) {
    GridOptions g;
    g.levels = 2;
    PointContactInput in = ball_on_disc(mean_speed_m_s, 1.5);
    in.thermal = true;
    const PointContactResult r = solve_point_contact(in, g);
    const double sources = r.heat_generated_W + r.heat_compression_W;
    const double sinks = r.heat_to_solid_1_W + r.heat_to_solid_2_W + r.heat_convected_W + r.heat_sideways_W;
    EXPECT_NEAR(sinks / sources, 1.0, 0.01);
    PointContactInput low = ball_on_disc(mean_speed_m_s, 0.1);
    low.thermal = true;
    const PointContactResult a = solve_point_contact(low, g);
    const PointContactResult iso = solve_point_contact(ball_on_disc(mean_speed_m_s, 1.5), g);
    EXPECT_LT(r.friction_coefficient, 0.7 * a.friction_coefficient);
    EXPECT_LT(r.friction_coefficient, 0.35 * iso.friction_coefficient);
    const tribodyn::test::BlokComparison b = tribodyn::test::blok_flash_temperature(r, in);
    EXPECT_NEAR(b.rise_1_K / b.jaeger_1_K, 1.0, 0.25);
    EXPECT_NEAR(b.rise_2_K / b.jaeger_2_K, 1.0, 0.25);
    EXPECT_GT(r.max_temperature_rise_K, a.max_temperature_rise_K);
}

}  // namespace

TEST(EhlTraction, ThermalReeEyringAt10MetresPerSecondAndSrr15Converges) {
    check_thermal_srr_1_5(10.0);
}

TEST(EhlTraction, ThermalReeEyringAt20MetresPerSecondAndSrr15Converges) {
    check_thermal_srr_1_5(20.0);
}

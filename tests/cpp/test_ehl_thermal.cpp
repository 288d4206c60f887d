// Thermal and non-Newtonian parts of the EHL solver.
// References: Reynolds (1886) Newtonian film flow; Ree-Eyring tau = tau0 asinh(eta gamma_dot / tau0)
// (formulas.md, Johnson & Tevaarwerk 1977); Carslaw & Jaeger (1959) sec. 10.7 / Jaeger (1942):
// fast-moving plane source, surface temperature 2 q sqrt(s / (pi rho c k u)) at distance s behind the
// leading edge of a uniform flux q.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ehl_ball_case.hpp"
#include "ehl_progress_record.hpp"
#include "tribodyn/errors.hpp"
#include "tribodyn/ehl/point_contact.hpp"
#include "tribodyn/ehl/thermal.hpp"
#include "tribodyn/tribology/greenwood_tripp.hpp"

using namespace tribodyn;
using namespace tribodyn::ehl;

namespace {
constexpr double kPi = 3.14159265358979323846;

PointContactInput gear_like_case(double slide_to_roll) { return test::steel_ball_contact(slide_to_roll); }
}  // namespace

TEST(EhlThermal, CrossFilmNewtonianLimitIsClassicalReynolds) {
    // Uniform viscosity across the film: eps = rho h^3 / (12 eta), Couette flux = rho h u_m,
    // tau1 = eta (u2 - u1)/h - px h/2 (exact with Simpson's rule; 1e-12).
    Fluid f;
    const int nz = 7;
    std::vector<double> T(nz, f.temperature_K), u(nz), q(nz);
    const double h = 5e-7, p = 3e8, px = -2e13, u1 = 3.0, u2 = 5.0;
    const CrossFilm c = cross_film(p, h, px, T.data(), nz, u1, u2, f, false, u.data(), q.data());
    const double eta = f.viscosity_Pa_s * viscosity_ratio(f, p, f.temperature_K), rho = density_ratio(f, p, f.temperature_K);
    EXPECT_NEAR(c.eps / (rho * h * h * h / (12 * eta)), 1.0, 1e-12);
    EXPECT_NEAR(c.couette / (rho * h * 0.5 * (u1 + u2)), 1.0, 1e-12);
    EXPECT_NEAR(c.tau1 / (eta * (u2 - u1) / h - 0.5 * px * h), 1.0, 1e-12);
    EXPECT_NEAR(u[0], u1, 1e-12);
    EXPECT_NEAR(u[nz - 1], u2, 1e-12);
}

TEST(EhlThermal, CrossFilmHeatIsCouettePlusPoiseuille) {
    // Newtonian film of uniform viscosity under sliding and a pressure gradient: tau(z) = tau1 + px z, so
    // the dissipation tau^2 / eta integrates across the film to the Couette part eta du^2 / h plus the
    // Poiseuille part px^2 h^3 / (12 eta) (the cross term vanishes). The sliding heat of the inlet is this
    // Couette part; a lost or mis-signed sliding term fails here. The integrand is quadratic in z:
    // Simpson's rule over the nz = 7 points is exact (1e-12).
    Fluid f;
    const int nz = 7;
    std::vector<double> T(nz, f.temperature_K), u(nz), q(nz);
    const double h = 1e-6, p = 7e7, px = 2e12, u1 = 6.25, u2 = 3.75;
    cross_film(p, h, px, T.data(), nz, u1, u2, f, false, u.data(), q.data());
    const double eta = f.viscosity_Pa_s * viscosity_ratio(f, p, f.temperature_K);
    double heat = 0.0;
    for (int z = 0; z < nz; ++z) heat += (z == 0 || z == nz - 1 ? 1.0 : (z % 2 ? 4.0 : 2.0)) * q[z] * h / (3.0 * (nz - 1));
    const double couette = eta * (u2 - u1) * (u2 - u1) / h, poiseuille = px * px * h * h * h / (12.0 * eta);
    EXPECT_NEAR(heat / (couette + poiseuille), 1.0, 1e-12);
    // The same film in pure rolling carries only the Poiseuille part.
    cross_film(p, h, px, T.data(), nz, 5.0, 5.0, f, false, u.data(), q.data());
    heat = 0.0;
    for (int z = 0; z < nz; ++z) heat += (z == 0 || z == nz - 1 ? 1.0 : (z % 2 ? 4.0 : 2.0)) * q[z] * h / (3.0 * (nz - 1));
    EXPECT_NEAR(heat / poiseuille, 1.0, 1e-12);
}

TEST(EhlThermal, SlidingDirectionMirrorSymmetry) {
    // Equal steel solids: exchanging the surface speeds (SRR +0.5 -> -0.5) mirrors the film across its
    // mid-plane, so the film and friction are unchanged and the heat into solid 1 and solid 2 swap
    // (1e-6 relative). Fails if a solid's flux is paired with the other solid's speed in the moving-source
    // formula, or if the sliding heat or the wall fluxes depend on which wall is faster. 65 x 57, nz = 7.
    auto solve = [](double srr) {
        PointContactInput in = gear_like_case(srr);
        in.thermal = in.non_newtonian = true;
        GridOptions g;
        g.levels = 2;
        return solve_point_contact(in, g);
    };
    const PointContactResult a = solve(0.5), b = solve(-0.5);
    EXPECT_NEAR(b.central_film_m / a.central_film_m, 1.0, 1e-6);
    EXPECT_NEAR(b.minimum_film_m / a.minimum_film_m, 1.0, 1e-6);
    EXPECT_NEAR(b.friction_force_N / a.friction_force_N, 1.0, 1e-6);
    EXPECT_NEAR(b.heat_to_solid_1_W / a.heat_to_solid_2_W, 1.0, 1e-6);
    EXPECT_NEAR(b.heat_to_solid_2_W / a.heat_to_solid_1_W, 1.0, 1e-6);
    EXPECT_GT(a.heat_to_solid_1_W, a.heat_to_solid_2_W);  // the faster solid takes more (Blok's partition)
}

TEST(EhlThermal, CrossFilmEyringCouetteAndPoiseuilleLimits) {
    Fluid f;
    f.eyring_stress_Pa = 5e6;
    const int nz = 9;
    std::vector<double> T(nz, f.temperature_K);
    const double h = 5e-7, p = 1e9;
    const double eta = f.viscosity_Pa_s * viscosity_ratio(f, p, f.temperature_K);
    // Pure sliding, no pressure gradient: uniform stress tau0 asinh(eta du / (h tau0)) (Ree-Eyring).
    const CrossFilm c = cross_film(p, h, 0.0, T.data(), nz, 4.0, 5.0, f, true, nullptr, nullptr);
    EXPECT_NEAR(c.tau1 / (f.eyring_stress_Pa * std::asinh(eta * 1.0 / (h * f.eyring_stress_Pa))), 1.0, 1e-9);
    // Pure rolling with a pressure gradient: antisymmetric stress, tau1 = -px h / 2.
    const CrossFilm r = cross_film(p, h, 1e14, T.data(), nz, 5.0, 5.0, f, true, nullptr, nullptr);
    EXPECT_NEAR(r.tau1 / (-0.5 * 1e14 * h), 1.0, 1e-9);
    // Shear thinning raises the Poiseuille coefficient above the Newtonian one.
    const CrossFilm n = cross_film(p, h, 1e14, T.data(), nz, 5.0, 5.0, f, false, nullptr, nullptr);
    EXPECT_GT(r.eps, 1.5 * n.eps);
}

TEST(EhlThermal, MovingHeatSourceMatchesCarslawJaeger) {
    // Uniform flux over the first 40 of 64 cells, steel at 10 m/s: inside the source the exact
    // cell-integrated discretisation equals 2 q sqrt(s / (pi rho c k u)), s = (i + 1/2) dx (1e-12);
    // behind it the temperature decays as 2q/sqrt(pi rho c k u) (sqrt(s) - sqrt(s - 2b)).
    tribology::Solid steel;
    const int n = 64;
    const double dx = 1e-5, u = 10.0, q = 1e8;
    std::vector<double> flux(n, 0.0), rise(n);
    for (int i = 0; i < 40; ++i) flux[i] = q;
    moving_source_temperature(flux.data(), n, dx, u, steel, rise.data());
    const double c = 2.0 * q / std::sqrt(kPi * steel.density_kg_m3 * steel.heat_capacity_J_kgK * steel.conductivity_W_mK * u);
    for (int i : {0, 10, 39}) EXPECT_NEAR(rise[i] / (c * std::sqrt((i + 0.5) * dx)), 1.0, 1e-12);
    for (int i : {45, 63}) {
        const double s = (i + 0.5) * dx;
        EXPECT_NEAR(rise[i] / (c * (std::sqrt(s) - std::sqrt(s - 40 * dx))), 1.0, 1e-12);
    }
}

TEST(EhlNonNewtonian, LargeEyringStressRecoversNewtonianSolution) {
    // tau0 -> infinity: the Ree-Eyring generalized solver must reproduce the Newtonian isothermal
    // film (same discrete problem; both iterated well below the discretisation error): 0.5 %.
    PointContactInput in = gear_like_case(0.5);
    GridOptions g;
    g.levels = 3;
    SolverOptions tight;
    tight.algebraic_fraction = 0.01;
    tight.max_cycles_per_level = 30;
    const PointContactResult newton = solve_point_contact(in, g, tight);
    in.non_newtonian = true;
    in.fluid.eyring_stress_Pa = 1e12;
    const PointContactResult eyring = solve_point_contact(in, g);
    EXPECT_NEAR(eyring.central_film_m / newton.central_film_m, 1.0, 5e-3);
    EXPECT_NEAR(eyring.minimum_film_m / newton.minimum_film_m, 1.0, 1e-2);
}

TEST(EhlNonNewtonian, TractionCurveLinearNonlinearAndEyringRegions) {
    // Isothermal Ree-Eyring traction versus slide-to-roll ratio (Johnson & Tevaarwerk 1977 regions):
    //  - linear (Newtonian) at small SRR: mu(2 s)/mu(s) = 2 within 5 %;
    //  - nonlinear: the log-log slope falls from ~1 to well below 1;
    //  - Eyring region: mu grows like (tau0 A / w) ln SRR, A = pi a b the Hertz area; the increment
    //    from SRR 0.1 to 0.5 equals (tau0 A / w) ln 5 within 25 % (the stress is not uniform and part of
    //    the contact is not in the Eyring regime; measured 0.91).
    const double srr[] = {1e-7, 2e-7, 1e-4, 1e-2, 0.1, 0.5};
    double mu[6];
    GridOptions g;
    g.levels = 3;
    PointContactResult last;
    for (int k = 0; k < 6; ++k) {
        PointContactInput in = gear_like_case(srr[k]);
        in.non_newtonian = true;
        last = solve_point_contact(in, g);
        mu[k] = last.friction_coefficient;
        ASSERT_TRUE(std::isfinite(mu[k]));
    }
    EXPECT_NEAR(mu[1] / mu[0], 2.0, 0.1);
    const double slope_low = std::log(mu[1] / mu[0]) / std::log(2.0);
    const double slope_high = std::log(mu[5] / mu[4]) / std::log(5.0);
    EXPECT_GT(slope_low, 0.95);
    EXPECT_LT(slope_high, 0.3);
    for (int k = 1; k < 6; ++k) EXPECT_GT(mu[k], mu[k - 1]);
    const PointContactInput in = gear_like_case(0.5);
    const double area = kPi * last.hertz_half_width_x_m * last.hertz_half_width_y_m;
    const double eyring_increment = in.fluid.eyring_stress_Pa * area / in.load_N * std::log(5.0);
    EXPECT_NEAR((mu[5] - mu[4]) / eyring_increment, 1.0, 0.25);
}

TEST(EhlThermal, ThermalSolutionHeatsTheFilmAndThinsIt) {
    // Qualitative checks of the thermal Ree-Eyring solution (SRR = 0.5, 7 points across the film):
    // the film is thinner than the isothermal one, temperatures rise above the inlet temperature,
    // the surfaces are hotter at the outlet than at the inlet, and friction falls below the
    // isothermal Eyring value (thermal softening). The film reduction against Gupta et al. (1992) is a
    // known gap (hc / hc_iso,Newtonian = 0.936 at SRR 0 and 0.942 at SRR 0.5 against phi_T = 0.86 and 0.78
    // at L* = 0.31, no SRR trend): see test_ehl_thermal_validation.cpp and docs/ehl.md.
    PointContactInput in = gear_like_case(0.5);
    in.non_newtonian = true;
    GridOptions g;
    g.levels = 3;
    const PointContactResult iso = solve_point_contact(in, g);
    in.thermal = true;
    const PointContactResult th = solve_point_contact(in, g);
    EXPECT_LT(th.central_film_m, iso.central_film_m);
    EXPECT_GT(th.max_temperature_rise_K, 10.0);
    EXPECT_LT(th.max_temperature_rise_K, 500.0);
    EXPECT_LT(th.friction_coefficient, iso.friction_coefficient);
    ASSERT_EQ(th.temperature_surface_1_K.size(), th.pressure_Pa.size());
    const std::size_t row = static_cast<std::size_t>((th.ny - 1) / 2) * th.nx;
    EXPECT_GT(th.temperature_surface_1_K[row + th.nx - 2], th.temperature_surface_1_K[row + 1]);
    for (double t : th.temperature_mid_K) ASSERT_TRUE(std::isfinite(t) && t >= in.fluid.temperature_K - 1e-6);
}

TEST(EhlThermal, CycleHookCoversTheOuterIterations) {
    // SolverOptions::on_cycle through a thermal solve (ProgressEstimate's outer-iteration branch): the
    // isothermal pass maps to at most 15 % of the fraction, the outer iterations (numbered from 1) follow,
    // the fraction never falls and stays <= 0.99, and the hook leaves the films bit-identical.
    PointContactInput in = gear_like_case(0.5);  // ThermalSolutionHeatsTheFilmAndThinsIt's case (Ree-Eyring, 129 nodes)
    in.thermal = true;
    in.non_newtonian = true;
    GridOptions g;
    g.levels = 3;
    const test::RecordedSolve r = test::solve_recording_progress(in, g);  // same bits, fraction in [0, 0.99], rising
    EXPECT_EQ(r.with.max_temperature_rise_K, r.without.max_temperature_rise_K);
    const std::vector<SolveProgress>& seen = r.seen;
    ASSERT_FALSE(seen.empty());
    int outer = 0;
    for (const SolveProgress& p : seen) {
        EXPECT_GE(p.outer_iteration, outer);  // outer iterations only go forward
        outer = p.outer_iteration;
        if (outer == 0) EXPECT_LE(p.fraction, 0.15);
    }
    EXPECT_GE(outer, 1);
    EXPECT_GT(seen.back().fraction, 0.15);
}

TEST(EhlThermal, ThermalNeedsBothSurfacesMoving) {
    PointContactInput in = gear_like_case(2.0);  // u2 = 0
    in.thermal = true;
    GridOptions g;
    g.levels = 2;
    EXPECT_THROW(solve_point_contact(in, g), InputError);
    in = gear_like_case(0.5);
    in.thermal = true;
    in.points_across_film = 6;  // must be odd
    EXPECT_THROW(solve_point_contact(in, g), InputError);
}

TEST(EhlMixed, GreenwoodTrippAsperityShare) {
    // Statistical mixed lubrication (Greenwood & Tripp 1970 via tribology/greenwood_tripp.hpp):
    //  - a smooth surface (sigma = 1 nm, lambda > 100) carries no asperity load and leaves the film as is;
    //  - with sigma = 0.1 um the asperity share grows as the speed (film, lambda) falls;
    //  - fluid + asperity load balance the applied load (2e-3);
    //  - at the centre node the asperity pressure is the Greenwood-Tripp pressure of the local film
    //    (fixed point of the relaxed outer iteration, 3 %).
    auto make = [](double um, double sigma) {
        PointContactInput in;
        in.load_N = 100.0;
        in.radius_x_m = in.radius_y_m = 0.01;
        in.reduced_modulus_Pa = 2.2e11;
        in.speed_1_m_s = in.speed_2_m_s = um;
        in.fluid.viscosity_Pa_s = 0.04;
        in.fluid.pressure_viscosity_per_Pa = 2e-8;
        in.mixed = true;
        in.roughness.sigma_m = sigma;
        return in;
    };
    GridOptions g;
    g.levels = 3;
    PointContactInput smooth_in = make(1.0, 1e-9);
    const PointContactResult smooth = solve_point_contact(smooth_in, g);
    EXPECT_EQ(smooth.asperity_load_N, 0.0);
    smooth_in.mixed = false;
    SolverOptions tight;  // the mixed path iterates further than the plain FMG stop: compare converged films
    tight.algebraic_fraction = 0.01;
    tight.max_cycles_per_level = 40;
    EXPECT_NEAR(smooth.central_film_m / solve_point_contact(smooth_in, g, tight).central_film_m, 1.0, 5e-3);
    double last_share = 0.0;
    for (double um : {2.0, 1.0, 0.5}) {
        const PointContactInput in = make(um, 0.1e-6);
        const PointContactResult r = solve_point_contact(in, g);
        EXPECT_GT(r.asperity_load_share, last_share) << um;
        last_share = r.asperity_load_share;
        EXPECT_NEAR(r.load_integral_N / in.load_N, 1.0, 2e-3);
        const int i0 = static_cast<int>(std::lround(-r.x_m[0] / (r.x_m[1] - r.x_m[0])));
        const std::size_t k = static_cast<std::size_t>((r.ny - 1) / 2) * r.nx + i0;
        const double pa = tribology::asperity_load(in.roughness, in.reduced_modulus_Pa, 1.0, r.film_m[k] / in.roughness.sigma_m);
        EXPECT_NEAR(r.asperity_pressure_Pa[k] / pa, 1.0, 0.03) << um;
        EXPECT_GT(r.asperity_friction_N, 0.0);
    }
    EXPECT_GT(last_share, 1e-3);  // lambda ~ 1.1 at u_m = 0.5 m/s
}

TEST(EhlThermal, TwoThreadsInsideTheSolveGiveTheSerialResultBitForBit) {
    // SolverOptions::threads splits the cross-film and energy updates by rows, which share nothing: the
    // thermal Ree-Eyring result must not depend on the thread count at all (exact equality).
    PointContactInput in = gear_like_case(0.5);
    in.thermal = in.non_newtonian = true;
    GridOptions g;
    g.levels = 2;
    SolverOptions two;
    two.threads = 2;
    const PointContactResult a = solve_point_contact(in, g), b = solve_point_contact(in, g, two);
    EXPECT_EQ(a.central_film_m, b.central_film_m);
    EXPECT_EQ(a.minimum_film_m, b.minimum_film_m);
    EXPECT_EQ(a.friction_force_N, b.friction_force_N);
    EXPECT_EQ(a.max_temperature_rise_K, b.max_temperature_rise_K);
    EXPECT_EQ(a.temperature_mid_K, b.temperature_mid_K);
    EXPECT_EQ(a.thermal_iterations, b.thermal_iterations);
    SolverOptions bad;
    bad.threads = 0;
    EXPECT_THROW(solve_point_contact(in, g, bad), InputError);
}

// Transient point-contact EHL (backward Euler inside the FAS multigrid, ehl/transient.hpp).
// References (at each test): the steady solver (steady limit); the Reynolds squeeze film between a rigid
// sphere and a flat, solved exactly for a circular domain; limits of the amplitude reduction of a moving
// waviness (Venner, Couhier, Lubrecht & Greenwood 1997).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "tribodyn/errors.hpp"
#include "tribodyn/ehl/transient.hpp"
#include "input_error_message.hpp"

using namespace tribodyn;
using namespace tribodyn::ehl;

namespace {
constexpr double kPi = 3.14159265358979323846;

/// f() throws an InputError whose message contains `name`.
template <class F>
void expect_input_error(F&& f, const std::string& name) {
    const std::string msg = input_error_message(f);
    EXPECT_NE(msg.find(name), std::string::npos) << msg;
}

/// Squeeze force of a rigid sphere (radius R) approaching a flat at speed V with central gap h0, isoviscous,
/// p = 0 on the circle where the gap is hm: from (1/r) d/dr(r h^3/(12 eta) dp/dr) = -V with h = h0 + r^2/2R,
/// p = 3 eta V R (1/h^2 - 1/hm^2) and W = 6 pi eta V R^2 [1/h0 - 1/hm - (hm - h0)/hm^2]
/// (-> 6 pi eta V R^2 / h0 for hm >> h0, Reynolds 1886).
double squeeze_force(double eta, double V, double R, double h0, double r_edge) {
    const double hm = h0 + r_edge * r_edge / (2.0 * R);
    return 6.0 * kPi * eta * V * R * R * (1.0 / h0 - 1.0 / hm - (hm - h0) / (hm * hm));
}
/// Pure-squeeze case: sphere R = 10 mm, W = 10 N, isoviscous (Barus, alpha = 0), incompressible.
PointContactInput rigid_sphere_on_flat() {
    PointContactInput in;
    in.load_N = 10.0;
    in.radius_x_m = in.radius_y_m = 0.01;
    in.reduced_modulus_Pa = 2.2e11;  // sets the length scale a only (the runs are rigid)
    in.fluid.viscosity_model = ViscosityModel::Barus;
    in.fluid.pressure_viscosity_per_Pa = 0.0;
    in.fluid.compressible = false;
    return in;
}

/// Square domain +-3 a around the contact (the squeeze pressure is centred).
GridOptions squeeze_domain(int levels) {
    GridOptions g;
    g.levels = levels;
    g.inlet = g.outlet = 3.0;
    g.side_margin = 2.0;
    return g;
}
}  // namespace

TEST(EhlTransient, ConstantInputsStepToTheSteadySolution) {
    // Start from the steady solution at 70 % of the load, then hold the load: backward Euler with dT = 5
    // (dt u_m / a) must settle on the steady solution of the full load (same grid, same discretisation:
    // tolerance 0.5 % on hc and hmin, 1e-3 on the load).
    PointContactInput in = input_from_moes(20.0, 10.0, 2.2e11, 0.01, 0.01, 0.04, 2e-8);
    GridOptions g;
    g.levels = 2;
    const PointContactResult steady = solve_point_contact(in, g);
    PointContactInput start = in;
    start.load_N *= 0.7;
    TransientPointContact tc(start, 0.0, g);
    const double um = 0.5 * (in.speed_1_m_s + in.speed_2_m_s);
    const double dt = 5.0 * tc.current().hertz_half_width_x_m / um;
    EXPECT_LT(tc.current().central_film_m, steady.central_film_m * 1.2);
    for (int n = 1; n <= 8; ++n) tc.step_to(in, n * dt);
    const PointContactResult& r = tc.current();
    EXPECT_NEAR(r.central_film_m / steady.central_film_m, 1.0, 5e-3);
    EXPECT_NEAR(r.minimum_film_m / steady.minimum_film_m, 1.0, 5e-3);
    EXPECT_NEAR(r.load_integral_N / in.load_N, 1.0, 1e-3);
}

TEST(EhlTransient, VaryingLoadSpeedRadiiAndAngleEndOnTheSteadySolution) {
    // Load +20 %, speeds -20 %, Rx +10 %, Ry/Rx 1 -> 1.3 and the entrainment angle 0 -> 15 deg, ramped over
    // 30 steps of dT = 1 and then held for 10: the film must end on the steady solution of the final input.
    // Reference: the steady solver, which builds its grid from the final input (Hertz half-width 8 % larger)
    // while the transient keeps the first input's; both carry a ~3 % discretisation error at 65 nodes
    // (212.5 nm converged against 206.5 nm at M = 20), mostly common: tolerance 2 % on hc and hmin.
    // Measured: hc 194.96 / 195.11 nm, hmin 134.72 / 135.43 nm (transient / steady).
    const PointContactInput first = input_from_moes(20.0, 10.0, 2.2e11, 0.01, 0.01, 0.04, 2e-8);
    auto input_at = [&](double s) {  // s in [0, 1]: ramp fraction
        PointContactInput in = first;
        in.load_N *= 1.0 + 0.2 * s;
        in.speed_1_m_s *= 1.0 - 0.2 * s;
        in.speed_2_m_s *= 1.0 - 0.2 * s;
        in.radius_x_m *= 1.0 + 0.1 * s;
        in.radius_y_m = in.radius_x_m * (1.0 + 0.3 * s);
        in.entrainment_angle_rad = s * 15.0 * kPi / 180.0;
        return in;
    };
    GridOptions g;
    g.levels = 2;
    TransientPointContact tc(first, 0.0, g);
    const double dt = tc.current().hertz_half_width_x_m / first.speed_1_m_s;  // dT = 1
    for (int n = 1; n <= 40; ++n) tc.step_to(input_at(std::min(1.0, n / 30.0)), n * dt);
    const PointContactInput last = input_at(1.0);
    const PointContactResult steady = solve_point_contact(last, g);
    const PointContactResult& r = tc.current();
    EXPECT_NEAR(r.central_film_m / steady.central_film_m, 1.0, 0.02);
    EXPECT_NEAR(r.minimum_film_m / steady.minimum_film_m, 1.0, 0.02);
    EXPECT_NEAR(r.load_integral_N / last.load_N, 1.0, 1e-3);
    std::printf("hc %.2f / %.2f nm, hmin %.2f / %.2f nm (transient / steady)\n", r.central_film_m * 1e9,
                steady.central_film_m * 1e9, r.minimum_film_m * 1e9, steady.minimum_film_m * 1e9);
}

TEST(EhlTransient, RigidSphereSqueezeFilmMatchesReynolds) {
    // Pure squeeze (no entrainment), rigid, isoviscous, incompressible: a sphere R = 10 mm under a constant
    // load W = 10 N approaches a flat from h0 = 0.22 um. In each step the film constant drops uniformly, so
    // the discrete problem is the steady squeeze film with V the scheme's approach speed (BE, then BDF2).
    // The square domain (half-side s = 3 a, a the Hertz radius used as length scale) lies between its
    // inscribed and circumscribed circles: by the comparison principle of this elliptic problem the exact
    // force lies between squeeze_force(r_edge = s) and squeeze_force(r_edge = sqrt2 s). Test: the applied
    // load lies in that band widened by 2 % (discretisation, 129 x 129 nodes, ~16 nodes per sqrt(2 R h0)),
    // and within 12 % of the infinite-domain 6 pi eta V R^2/h.
    const PointContactInput in = rigid_sphere_on_flat();
    const double eta = in.fluid.viscosity_Pa_s, R = in.radius_x_m;
    const GridOptions g = squeeze_domain(3);
    SolverOptions o;
    o.elastic = false;
    TransientOptions t;
    t.initial_gap_m = 0.22e-6;
    t.reference_speed_m_s = 1.0;
    TransientPointContact tc(in, 0.0, g, o, t);
    const double s = 3.0 * tc.current().hertz_half_width_x_m;
    const double tau = 6.0 * kPi * eta * R * R / in.load_N;  // h(t) = h0 exp(-t/tau) on an infinite domain
    const double dt = 0.1 * tau;
    double h_prev = tc.current().central_film_m, h_prev2 = 0.0;
    EXPECT_NEAR(h_prev, t.initial_gap_m, 1e-12);
    for (int n = 1; n <= 4; ++n) {
        const PointContactResult& r = tc.step_to(in, n * dt);
        // Approach speed of the scheme: backward Euler on the first step, BDF2 (constant step) after.
        const double h = r.central_film_m;
        const double V = n == 1 ? (h_prev - h) / dt : (2.0 * h_prev - 0.5 * h_prev2 - 1.5 * h) / dt;
        ASSERT_GT(V, 0.0);
        const double lo = squeeze_force(eta, V, R, h, s), hi = squeeze_force(eta, V, R, h, std::sqrt(2.0) * s);
        EXPECT_GT(in.load_N, 0.98 * lo) << "step " << n;
        EXPECT_LT(in.load_N, 1.02 * hi) << "step " << n;
        EXPECT_NEAR(in.load_N / (6.0 * kPi * eta * V * R * R / h), 1.0, 0.12) << "step " << n;
        EXPECT_NEAR(r.load_integral_N / in.load_N, 1.0, 1e-3);
        std::printf("step %d: h = %.4f um, W / W_inf = %.4f, band [%.4f, %.4f]\n", n, h * 1e6,
                    in.load_N / (6.0 * kPi * eta * V * R * R / h), lo / (6.0 * kPi * eta * V * R * R / h),
                    hi / (6.0 * kPi * eta * V * R * R / h));
        h_prev2 = h_prev;
        h_prev = h;
    }
}

TEST(EhlTransient, TimeDiscretisationOrder) {
    // The rigid-sphere squeeze of RigidSphereSqueezeFilmMatchesReynolds (65 x 65 nodes), integrated to
    // t = tau/2 (h falls to ~0.6 h0) with dt = tau/8, tau/16, tau/32: the spatial discretisation is the same
    // in the three runs, so the differences of h(tau) measure the time error. Observed order: BDF2 (first step
    // backward Euler) expected 2, accepted [1.6, 2.6]; backward Euler throughout expected 1, accepted [0.8, 1.3].
    // Measured: 2.41 and 0.90 (2.14 and 0.92 on 129 x 129).
    const PointContactInput in = rigid_sphere_on_flat();
    const GridOptions g = squeeze_domain(2);
    SolverOptions o;
    o.elastic = false;
    const double tau = 6.0 * kPi * in.fluid.viscosity_Pa_s * 1e-4 / in.load_N;
    for (bool bdf2 : {true, false}) {
        TransientOptions t;
        t.initial_gap_m = 0.22e-6;
        t.reference_speed_m_s = 1.0;
        t.second_order = bdf2;
        double h[3];
        for (int k = 0; k < 3; ++k) {
            TransientPointContact tc(in, 0.0, g, o, t);
            const int n = 4 << k;
            for (int s = 1; s <= n; ++s) tc.step_to(in, 0.5 * s * tau / n);
            h[k] = tc.current().central_film_m;
        }
        const double order = std::log2((h[0] - h[1]) / (h[1] - h[2]));
        std::printf("%s: h(tau/2) = %.5f, %.5f, %.5f um, order %.2f\n", bdf2 ? "BDF2" : "BE", h[0] * 1e6, h[1] * 1e6,
                    h[2] * 1e6, order);
        if (bdf2) {
            EXPECT_GT(order, 1.6);
            EXPECT_LT(order, 2.6);
        } else {
            EXPECT_GT(order, 0.8);
            EXPECT_LT(order, 1.3);
        }
    }
}

TEST(EhlTransient, BadInputRaisesNamedErrors) {
    PointContactInput in = input_from_moes(20.0, 10.0, 2.2e11, 0.01, 0.01, 0.04, 2e-8);
    GridOptions g;
    g.levels = 2;
    TransientPointContact tc(in, 0.0, g);
    EXPECT_THROW(tc.step_to(in, 0.0), InputError);  // not later than the current time
    PointContactInput bad = in;
    bad.load_N = -1.0;
    EXPECT_THROW(tc.step_to(bad, 1e-3), InputError);
    bad = in;
    bad.thermal = true;  // the switches of a run are fixed
    expect_input_error([&] { tc.step_to(bad, 1e-3); }, "PointContactInput.thermal/non_newtonian/mixed");
    bad = in;
    bad.speed_1_m_s = bad.speed_2_m_s = 0.0;  // steady start without entrainment
    EXPECT_THROW(TransientPointContact(bad, 0.0, g), InputError);
    // Thermal / non-Newtonian / mixed need entrainment at every time (pure squeeze is isothermal Newtonian).
    bad.non_newtonian = true;
    TransientOptions squeeze;
    squeeze.initial_gap_m = 1e-6;
    squeeze.reference_speed_m_s = 1.0;
    expect_input_error([&] { TransientPointContact(bad, 0.0, g, {}, squeeze); }, "PointContactInput.speed_1_m_s + speed_2_m_s");
    bad = in;
    bad.thermal = true;
    bad.points_across_film = 4;  // named by the shared coupling (odd, 3..65)
    expect_input_error([&] { TransientPointContact(bad, 0.0, g); }, "PointContactInput.points_across_film");
    bad = in;
    bad.mixed = true;
    bad.roughness.sigma_m = 0.0;
    expect_input_error([&] { TransientPointContact(bad, 0.0, g); }, "PointContactInput.roughness");
}

namespace {
/// Circular contact M = 20, L = 10 (u_m = 0.73 m/s, w = 5.7 N, p_h = 0.51 GPa) at slide-to-roll ratio srr.
PointContactInput moes_case_at_srr(double srr) {
    PointContactInput in = input_from_moes(20.0, 10.0, 2.2e11, 0.01, 0.01, 0.04, 2e-8);
    const double um = in.speed_1_m_s;
    in.speed_1_m_s = um * (1.0 + 0.5 * srr);
    in.speed_2_m_s = um * (1.0 - 0.5 * srr);
    return in;
}

/// The 65 x 57 grid of the switch tests.
GridOptions grid_65() {
    GridOptions g;
    g.levels = 2;
    return g;
}

/// Mixed lubrication at M = 20, L = 10: composite sigma = 0.12 um (lambda ~ 1.7 at the centre, share 0.77 %).
PointContactInput mixed_case() {
    PointContactInput in = moes_case_at_srr(0.0);
    in.mixed = true;
    in.roughness.sigma_m = 0.12e-6;
    return in;
}

/// From the steady state of `in` (the grid of its load), the load drops to 0.7 w for 2 steps of dT = 5 and is
/// then held at w for 8 more; returns the last result.
PointContactResult dip_and_hold(const PointContactInput& in, const GridOptions& g) {
    PointContactInput dip = in;
    dip.load_N *= 0.7;
    TransientPointContact tc(in, 0.0, g);
    const double dt = 5.0 * tc.current().hertz_half_width_x_m / (0.5 * (in.speed_1_m_s + in.speed_2_m_s));
    for (int n = 1; n <= 10; ++n) tc.step_to(n <= 2 ? dip : in, n * dt);
    return tc.current();
}
}  // namespace

TEST(EhlTransient, ThermalNonNewtonianConstantInputsReachTheSteadySolution) {
    // The switches of the steady solver in time: thermal + Ree-Eyring, SRR = 0.5, from the steady coupled state
    // at w, 2 steps of dT = 5 at 0.7 w, then w held for 8 steps. Reference: solve_point_contact on the same grid
    // (65 x 57; the transient's scales are those of its first input), whose
    // outer iteration stops at a 1e-3 film change: tolerance 0.5 % on hc, hmin, 1 % on the friction coefficient
    // and on the maximum temperature rise, load 1e-3.
    const PointContactInput in = [] {
        PointContactInput c = moes_case_at_srr(0.5);
        c.thermal = c.non_newtonian = true;
        return c;
    }();
    GridOptions g;
    g.levels = 2;
    const PointContactResult steady = solve_point_contact(in, g);
    const PointContactResult r = dip_and_hold(in, g);
    std::printf("thermal Eyring: hc %.2f / %.2f nm, hmin %.2f / %.2f nm, mu %.5f / %.5f, dT_max %.3f / %.3f K\n",
                r.central_film_m * 1e9, steady.central_film_m * 1e9, r.minimum_film_m * 1e9, steady.minimum_film_m * 1e9,
                r.friction_coefficient, steady.friction_coefficient, r.max_temperature_rise_K, steady.max_temperature_rise_K);
    EXPECT_NEAR(r.central_film_m / steady.central_film_m, 1.0, 5e-3);
    EXPECT_NEAR(r.minimum_film_m / steady.minimum_film_m, 1.0, 5e-3);
    EXPECT_NEAR(r.friction_coefficient / steady.friction_coefficient, 1.0, 0.01);
    EXPECT_NEAR(r.max_temperature_rise_K / steady.max_temperature_rise_K, 1.0, 0.01);
    EXPECT_NEAR(r.load_integral_N / in.load_N, 1.0, 1e-3);
    EXPECT_GT(steady.max_temperature_rise_K, 1.0);  // the thermal path is exercised
    ASSERT_EQ(r.temperature_mid_K.size(), r.pressure_Pa.size());
}

TEST(EhlTransient, MixedConstantInputsReachTheSteadySolution) {
    // Greenwood-Tripp share in time (mixed_case), from the steady mixed state at w, 2 steps at 0.7 w, then w held
    // for 8: reference solve_point_contact (same grid); tolerance 0.5 % on hc, hmin, 2 % on the asperity share
    // (the relaxed outer iteration stops at a 1e-3 change of p_a), fluid + asperity load 2e-3.
    const PointContactInput in = mixed_case();
    const GridOptions g = grid_65();
    const PointContactResult steady = solve_point_contact(in, g);
    const PointContactResult r = dip_and_hold(in, g);
    std::printf("mixed: hc %.2f / %.2f nm, share %.5f / %.5f\n", r.central_film_m * 1e9, steady.central_film_m * 1e9,
                r.asperity_load_share, steady.asperity_load_share);
    EXPECT_GT(steady.asperity_load_share, 1e-3);
    EXPECT_NEAR(r.central_film_m / steady.central_film_m, 1.0, 5e-3);
    EXPECT_NEAR(r.minimum_film_m / steady.minimum_film_m, 1.0, 5e-3);
    EXPECT_NEAR(r.asperity_load_share / steady.asperity_load_share, 1.0, 0.02);
    EXPECT_NEAR(r.load_integral_N / in.load_N, 1.0, 2e-3);
}


namespace {
/// Deformed / initial amplitude of a transverse waviness A_i cos(2 pi x / lambda) (A_i = 0.1 hc) on
/// surface 1 moving through a circular contact at pure rolling: half the peak-to-peak of the central film
/// over the last passing period, after 6 a of travel (the start-up transient leaves the contact).
/// 65 x 57 nodes (h = 0.094 a), one node of travel per step.
double waviness_amplitude_ratio(double M, double L, double lambda_a) {
    const PointContactInput in = input_from_moes(M, L, 2.2e11, 0.01, 0.01, 0.04, 2e-8);
    GridOptions g;
    g.levels = 2;
    const PointContactResult smooth = solve_point_contact(in, g);
    const double a = smooth.hertz_half_width_x_m, dx = smooth.x_m[1] - smooth.x_m[0];
    const double um = 0.5 * (in.speed_1_m_s + in.speed_2_m_s), Ai = 0.1 * smooth.central_film_m;
    const double lambda = lambda_a * a, travel = 6.0 * a + lambda, dp = lambda / 24.0;
    TransientOptions t;
    // At M = 10, L = 20 the 15th step (the first crest entering the inlet) settles through a slowly decaying
    // film oscillation whose length depends on rounding alone: 34 cycles with the former radix-2 FFT, 43 with
    // the direct sum, 55 with FFTW (measured; the step's film agrees to 1e-4, below step_tolerance 2e-4
    // times the 2-cycle window): the default 40 is too tight a cap for this step, 80 leaves room.
    t.max_cycles_per_step = 80;
    SurfaceProfile& w = t.surface_1_profile;
    const int n = static_cast<int>((travel + 7.0 * a) / dp) + 1;
    for (int i = 0; i < n; ++i) {
        w.x_m.push_back(-5.0 * a - travel + i * dp);
        w.gap_m.push_back(Ai * std::cos(2.0 * kPi * w.x_m.back() / lambda));
    }
    w.y_m = {-20.0 * a, 20.0 * a};
    w.gap_m.insert(w.gap_m.end(), w.gap_m.begin(), w.gap_m.end());  // the same row at both y ends
    TransientPointContact tc(in, 0.0, g, {}, t);
    const double dt = dx / um;
    const int steps = static_cast<int>(travel / dx) + 1;
    double hmax = -1.0, hmin = 1e9;
    for (int s = 1; s <= steps; ++s) {
        const double h = tc.step_to(in, s * dt).central_film_m;
        if (s * dt * um > 6.0 * a) {
            hmax = std::max(hmax, h);
            hmin = std::min(hmin, h);
        }
    }
    const double ratio = 0.5 * (hmax - hmin) / Ai;
    std::printf("M = %g, L = %g, lambda/a = %.2f, nabla = %.2f: A_d/A_i = %.3f\n", M, L, lambda_a,
                lambda_a * std::pow(M, 0.75) / std::sqrt(L), ratio);
    return ratio;
}
}  // namespace

TEST(EhlTransient, MovingWavinessAmplitudeReductionLimits) {
    // Venner, Couhier, Lubrecht & Greenwood (1997): A_d/A_i is a single decreasing function of
    // nabla = (lambda/a) M^(3/4) / L^(1/2) for all (M, L): short waves pass almost undeformed (-> 1), long
    // ones are flattened (-> 0). The published curve is not pinned here (docs/ehl.md); tested: the trend over
    // nabla = 1.9, 4.5, 18 across two (M, L), short waves mostly kept (> 0.75) and long ones mostly
    // flattened (< 0.35). Measured: 0.809, 0.728, 0.266 (65 x 57 nodes, 16 and 64 nodes per wavelength; radix-2
    // FFT), 0.808, 0.728, 0.267 (FFTW).
    const double r1 = waviness_amplitude_ratio(10.0, 20.0, 1.5);
    const double r2 = waviness_amplitude_ratio(20.0, 10.0, 1.5);
    const double r3 = waviness_amplitude_ratio(20.0, 10.0, 6.0);
    EXPECT_GT(r1, r2);
    EXPECT_GT(r2, r3);
    EXPECT_GT(r1, 0.75);
    EXPECT_LT(r3, 0.35);
}

TEST(EhlTransient, FilmTemperatureAfterASlidingStepRelaxesAtTheConductionRate) {
    // The film's heat capacity against an independent result. Rheology independent of the temperature
    // (Roelands S0 = 0, no thermal expansion) and Newtonian: the pressure problem stays exactly the isothermal
    // one (factors 1), so a step of the sliding speed at constant u_m (SRR 0 -> 0.1) changes only the shear heat.
    // Solids of 1e4 x steel's conductivity hold the surfaces at T0 (fast-moving-source rise 100 x smaller), so
    // each film column obeys rho c (T_t + u T_x) = k T_zz + q between fixed walls. Its distance from the new steady
    // state, A(x) sin(pi z/h) exp(-lambda t), decays at lambda = lambda1 + u_m d ln A/dx with
    // lambda1 = pi^2 k / (rho c h^2) (Carslaw & Jaeger 1959, sec. 3.3: first mode of a slab between walls at a
    // fixed temperature; the other modes of a uniform source decay 9x faster; the Couette u weighted by sin^2 is
    // u_m). The oil's conductivity is lowered 100x (and SRR kept at 0.1, so the rise stays ~40 K) to make
    // 1/lambda1 = 6.6 us long enough for time steps the multigrid takes (dT = 0.017; at the real k, dT = 2e-4
    // fell into a period-2 H00 oscillation); convection then shifts lambda by ~8 % at the centre (measured
    // 1.082 lambda1 there), so lambda is measured at the centre-line node where A(x) peaks (d ln A/dx ~ 0, the
    // first-order convection term drops out). BDF2, dt = 0.25/lambda1: increments shrink by r per step with
    // lambda dt = (2 r - 1/2)/r^2 - 3/2. Tolerance 2 % (nz = 11: the discrete first mode is 0.8 % slower; the
    // upwind convection at the peak node, whose backward difference of ln A is not zero, +0.4 %). Measured
    // 1.011. Also: monotone heating, and after lambda1 t = 10 on the steady thermal solution at SRR 0.1 within
    // 1 % of its rise (measured 38.94 / 38.95 K).
    PointContactInput in = moes_case_at_srr(0.0);
    in.thermal = true;
    in.points_across_film = 11;
    in.fluid.roelands_S0 = 0.0;
    in.fluid.thermal_expansion_per_K = 0.0;
    in.fluid.conductivity_W_mK *= 0.01;
    in.solid_1.conductivity_W_mK *= 1e4;
    in.solid_2.conductivity_W_mK *= 1e4;
    GridOptions g;
    g.levels = 2;
    TransientOptions t;
    t.temperature_tolerance_K = 1e-3;  // increments of ~1 K are compared
    TransientPointContact tc(in, 0.0, g, {}, t);
    const PointContactResult r0 = tc.current();
    const int nx = r0.nx, i0 = static_cast<int>(std::lround(-r0.x_m[0] / (r0.x_m[1] - r0.x_m[0])));
    const std::size_t row = static_cast<std::size_t>((r0.ny - 1) / 2) * nx;
    auto lambda1_at = [&](std::size_t k) {
        const double rho = in.fluid.density_kg_m3 * density_ratio(in.fluid, r0.pressure_Pa[k], in.fluid.temperature_K);
        return kPi * kPi * in.fluid.conductivity_W_mK / (rho * in.fluid.heat_capacity_J_kgK * r0.film_m[k] * r0.film_m[k]);
    };
    const double dt = 0.25 / lambda1_at(row + i0);
    const PointContactInput sliding = moes_case_at_srr(0.1);
    PointContactInput step = in;
    step.speed_1_m_s = sliding.speed_1_m_s;
    step.speed_2_m_s = sliding.speed_2_m_s;
    std::vector<std::vector<double>> T{std::vector<double>(r0.temperature_mid_K.begin() + row, r0.temperature_mid_K.begin() + row + nx)};
    for (int n = 1; n <= 40; ++n) {
        const PointContactResult& r = tc.step_to(step, n * dt);
        T.emplace_back(r.temperature_mid_K.begin() + row, r.temperature_mid_K.begin() + row + nx);
        if (n == 1) EXPECT_GT(tc.quasi_steady_solid_ratio(), 1.0);  // a step: the solids are not quasi-steady
        if (n == 2) EXPECT_EQ(tc.quasi_steady_solid_ratio(), 0.0);  // constant inputs
        EXPECT_GT(T[n][i0], T[n - 1][i0]) << "step " << n;          // monotone heating
    }
    auto A = [&](int i) { return T.back()[i] - T.front()[i]; };
    int ip = i0;
    for (int i = i0 - 8; i <= i0 + 8; ++i)
        if (A(i) > A(ip)) ip = i;
    const double lambda1 = lambda1_at(row + ip);
    auto measured = [&](int i) {  // lambda from the increments of steps 6..8 at centre-line node i
        const double r = (T[8][i] - T[7][i]) / (T[7][i] - T[6][i]);
        return ((2.0 * r - 0.5) / (r * r) - 1.5) / dt;
    };
    const PointContactResult steady = solve_point_contact(step, g);
    const double rise_steady = steady.temperature_mid_K[row + i0] - in.fluid.temperature_K;
    std::printf("peak of A at x = %.3f a (h %.2f nm): lambda1 = %.4g 1/s, measured %.4g (%.4f); centre: %.4f of its "
                "lambda1; T_mid rise %.3f K, steady %.3f K\n", r0.x_m[ip] / r0.hertz_half_width_x_m,
                r0.film_m[row + ip] * 1e9, lambda1, measured(ip), measured(ip) / lambda1,
                measured(i0) / lambda1_at(row + i0), T.back()[i0] - in.fluid.temperature_K, rise_steady);
    EXPECT_NEAR(measured(ip) / lambda1, 1.0, 0.02);
    EXPECT_GT(rise_steady, 1.0);
    EXPECT_NEAR((T.back()[i0] - in.fluid.temperature_K) / rise_steady, 1.0, 0.01);
}

TEST(EhlTransient, MixedLoadStepRaisesTheAsperityShareTowardsTheNewSteadyValue) {
    // Greenwood-Tripp share in time: from the steady mixed state at w (mixed_case), the load steps to 1.5 w and is held for 16 steps of dT = 0.5 (8 a of travel). Reference: the
    // steady solutions at w and 1.5 w (solve_point_contact). The steady share falls slightly with the load (the
    // Hertz area grows faster than the film falls: 0.767 % -> 0.736 %), while the asperity load rises. In time:
    // right after the step the film is still that of w (the squeeze term carries the extra load), so the share
    // drops below both steady values (0.603 %); from the third step on it rises monotonically as the film
    // squeezes down (dT ~ 3) and ends within 3 % of the steady share at 1.5 w (the steady solver builds its grid
    // from 1.5 w, a 14 % larger Hertz half-width: hc within 1 %; measured share 0.726 % / 0.736 %, hc 201.65 /
    // 200.55 nm).
    const PointContactInput in = mixed_case();
    const GridOptions g = grid_65();
    PointContactInput heavy = in;
    heavy.load_N *= 1.5;
    const PointContactResult steady_w = solve_point_contact(in, g), steady_15w = solve_point_contact(heavy, g);
    TransientPointContact tc(in, 0.0, g);
    const double dt = 0.5 * tc.current().hertz_half_width_x_m / in.speed_1_m_s;
    std::vector<double> share{tc.current().asperity_load_share};
    const double asperity_load_start = tc.current().asperity_load_N;
    for (int n = 1; n <= 16; ++n) share.push_back(tc.step_to(heavy, n * dt).asperity_load_share);
    for (double v : share) std::printf("%.5f ", v);
    std::printf("\nshare steady %.5f -> %.5f; transient end %.5f, hc %.2f / %.2f nm\n", steady_w.asperity_load_share,
                steady_15w.asperity_load_share, share.back(), tc.current().central_film_m * 1e9,
                steady_15w.central_film_m * 1e9);
    EXPECT_NEAR(share.front() / steady_w.asperity_load_share, 1.0, 0.02);
    EXPECT_GT(steady_15w.asperity_load_N, 1.2 * steady_w.asperity_load_N);
    EXPECT_LT(share[1], 0.9 * std::min(steady_w.asperity_load_share, steady_15w.asperity_load_share));
    for (int n = 3; n <= 8; ++n) EXPECT_GT(share[n], share[n - 1]) << "step " << n;  // step 2: flat (0.603 %)
    EXPECT_GT(tc.current().asperity_load_N, 1.2 * asperity_load_start);
    EXPECT_NEAR(share.back() / steady_15w.asperity_load_share, 1.0, 0.03);
    EXPECT_NEAR(tc.current().central_film_m / steady_15w.central_film_m, 1.0, 0.01);
}

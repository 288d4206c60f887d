// Isothermal Newtonian point-contact EHL solver (FMG/FAS multigrid, DC-FFT deformation with FFTW3).
// Independent references (sources and tolerances at each test):
//  - Hertz (1881) dry contact, via tribology::hertz_point_contact (itself checked against Johnson 1985).
//  - Nijenbanning, Venner & Moes (1994), Wear 176:217: curve fit of numerical central films (formulas.md).
//    Its data were computed with the Barus viscosity and an incompressible lubricant, so the comparison
//    uses that fluid; it is a fit with a few per cent scatter (more at low M).
//  - Chittenden, Dowson, Dunn & Taylor (1985) for entrainment at an angle.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "ehl_progress_record.hpp"
#include "tribodyn/errors.hpp"
#include "tribodyn/ehl/point_contact.hpp"
#include "tribodyn/tribology/film_formulas.hpp"

using namespace tribodyn;
using namespace tribodyn::ehl;

namespace {
constexpr double kE = 2.2e11, kRx = 0.01, kEta = 0.04, kAlpha = 2e-8;

PointContactInput moes_case(double M, double L, double ry_over_rx, bool barus_incompressible) {
    PointContactInput in = input_from_moes(M, L, kE, kRx, kRx * ry_over_rx, kEta, kAlpha);
    if (barus_incompressible) {
        in.fluid.viscosity_model = ViscosityModel::Barus;
        in.fluid.compressible = false;
    }
    return in;
}

/// Moes dimensionless central film of a result (on the entrainment radius and sum speed).
double moes_H(const PointContactResult& r, const PointContactInput& in, double film_m) {
    return tribology::moes_H_from_film(film_m, in.speed_1_m_s + in.speed_2_m_s, in.fluid.viscosity_Pa_s, kE,
                                       r.scales.radius_m);
}

double at_centre(const PointContactResult& r, const std::vector<double>& field) {
    const int i0 = static_cast<int>(std::lround(-r.x_m[0] / (r.x_m[1] - r.x_m[0])));
    return field[static_cast<std::size_t>((r.ny - 1) / 2) * r.nx + i0];
}

void expect_physical(const PointContactResult& r, const PointContactInput& in) {
    EXPECT_NEAR(r.load_integral_N / in.load_N, 1.0, 2e-3);  // load balance at convergence
    EXPECT_GT(r.minimum_film_m, 0.0);
    EXPECT_LT(r.minimum_film_m, r.central_film_m);
    for (double p : r.pressure_Pa) ASSERT_TRUE(std::isfinite(p) && p >= 0.0);  // cavitation: p >= 0, no NaN
}
}  // namespace

TEST(EhlSolver, CircularAgainstNijenbanningOverMoesGrid) {
    // Reference: Nijenbanning et al. (1994) central film, D = 1. Tolerance 8 % over M in [10, 200],
    // L in [5, 10]: the fit's own scatter is a few per cent and our 129-node grid adds < 1 %
    // (see EhlSolver.SecondOrderGridConvergence). Measured H/H_fit (129 x 113): M,L = 10,5: 0.939;
    // 20,5: 0.986; 20,10: 1.012; 50,5: 0.997; 50,10: 1.016; 100,5: 0.985; 200,10: 0.963 (docs/ehl.md).
    // Below M ~ 10 the agreement degrades (M = 5, L = 5: 0.79, not improved by a larger domain; not yet
    // understood, see docs/ehl.md) and the comparison is not made.
    GridOptions g;
    g.levels = 3;
    for (auto [M, L] : {std::pair{10.0, 5.0}, {20.0, 5.0}, {20.0, 10.0}, {50.0, 5.0}, {50.0, 10.0}, {100.0, 5.0}, {200.0, 10.0}}) {
        const PointContactInput in = moes_case(M, L, 1.0, true);
        const PointContactResult r = solve_point_contact(in, g);
        expect_physical(r, in);
        EXPECT_NEAR(r.moes_M, M, 1e-9 * M);
        EXPECT_NEAR(r.moes_L, L, 1e-9 * L);
        const double H = moes_H(r, in, r.central_film_m);
        EXPECT_NEAR(H / tribology::nijenbanning_central_H(M, L, 1.0), 1.0, 0.08) << "M = " << M << ", L = " << L;
    }
}

TEST(EhlSolver, CircularAgainstHamrockDowson) {
    // Reference: Hamrock & Dowson (1977) central and minimum film (formulas.md), k = 1.0339 (their fit).
    // Their fit is from coarse 1970s solutions and is known to sit ~5-15 % from modern ones in this
    // range (e.g. Venner & Lubrecht 2000 ch. 10): tolerance 15 % for hc and 20 % for hmin.
    GridOptions g;
    g.levels = 3;
    for (auto [M, L] : {std::pair{20.0, 10.0}, {100.0, 10.0}}) {
        const PointContactInput in = moes_case(M, L, 1.0, true);
        const PointContactResult r = solve_point_contact(in, g);
        const double um = 0.5 * (in.speed_1_m_s + in.speed_2_m_s);
        const double hc = tribology::hamrock_dowson_central_film_m(in.load_N, um, kEta, kAlpha, kE, kRx, 1.0339);
        const double hm = tribology::hamrock_dowson_minimum_film_m(in.load_N, um, kEta, kAlpha, kE, kRx, 1.0339);
        EXPECT_NEAR(r.central_film_m / hc, 1.0, 0.15) << M;
        EXPECT_NEAR(r.minimum_film_m / hm, 1.0, 0.20) << M;
    }
}

TEST(EhlSolver, GridOfNoPowerOfTwoConvergesAndMatchesHamrockDowson) {
    // coarse_intervals_x = 40 (5 x 2^3): the finest grid is 161 x 137 nodes, neither 2^k + 1, and its DC-FFT
    // transforms are 320 x 280 (padded from 2 x 136). Same reference and tolerances as CircularAgainstHamrockDowson
    // (Hamrock & Dowson 1977, 15 % hc, 20 % hmin); converged = the finest residual reached its truncation error
    // (SolverOptions::residual_fraction = 1) with the load balanced (expect_physical).
    GridOptions g;
    g.levels = 3;
    g.coarse_intervals_x = 40;
    const PointContactInput in = moes_case(20.0, 10.0, 1.0, true);
    const PointContactResult r = solve_point_contact(in, g);
    ASSERT_EQ(r.nx, 161);
    ASSERT_EQ(r.ny, 137);
    expect_physical(r, in);
    EXPECT_GT(r.stats.cycles_on_finest, 0);
    EXPECT_LE(r.stats.final_residual, r.stats.truncation_error);
    const double um = 0.5 * (in.speed_1_m_s + in.speed_2_m_s);
    const double hc = tribology::hamrock_dowson_central_film_m(in.load_N, um, kEta, kAlpha, kE, kRx, 1.0339);
    const double hm = tribology::hamrock_dowson_minimum_film_m(in.load_N, um, kEta, kAlpha, kE, kRx, 1.0339);
    EXPECT_NEAR(r.central_film_m / hc, 1.0, 0.15);
    EXPECT_NEAR(r.minimum_film_m / hm, 1.0, 0.20);
}

TEST(EhlSolver, DryLimitApproachesHertz) {
    // Reference: Hertz. As M grows at fixed L the EHL pressure tends to the Hertz ellipsoid: the centre
    // pressure tends to p_h (measured 0.986, 0.994, 0.997 at M = 200, 500, 1000) and the pressurised
    // width across the entrainment to the Hertz semi-axis b (Ry/Rx = 3 here).
    GridOptions g;
    g.levels = 3;
    double last_gap = 1.0;
    for (double M : {200.0, 500.0, 1000.0}) {
        const PointContactInput in = moes_case(M, 10.0, 3.0, false);
        const PointContactResult r = solve_point_contact(in, g);
        const double pc = at_centre(r, r.pressure_Pa) / r.hertz_pressure_Pa;
        EXPECT_LT(std::abs(pc - 1.0), last_gap) << M;  // monotone approach
        last_gap = std::abs(pc - 1.0);
        const auto hz = tribology::hertz_point_contact(in.load_N, kE, in.radius_x_m, in.radius_y_m);
        const int i0 = static_cast<int>(std::lround(-r.x_m[0] / (r.x_m[1] - r.x_m[0])));
        double y_edge = 0;
        for (int j = 0; j < r.ny; ++j)
            if (r.pressure_Pa[static_cast<std::size_t>(j) * r.nx + i0] > 0.05 * r.hertz_pressure_Pa)
                y_edge = std::max(y_edge, std::abs(r.y_m[j]));
        // Hertz: p > 0.05 p_h for |y| < 0.9987 b; allow 2 grid cells.
        EXPECT_NEAR(y_edge, 0.9987 * hz.semi_axis_y_m, 2.0 * (r.y_m[1] - r.y_m[0])) << M;
    }
    EXPECT_LT(last_gap, 0.01);
}

TEST(EhlSolver, SecondOrderGridConvergence) {
    // Second-order upwind wedge + second-order Poiseuille: the differences of the central film between
    // successive grids (65, 129, 257 nodes in x) fall by ~4 (measured order 1.82; accepted [1.5, 3.5]).
    // The centre pressure is already within a few 0.1 % on 65 nodes and its differences (-0.31 %, +0.20 %,
    // 0.00 % up to 513 nodes) are at the level of the algebraic tolerance, so no order is measured from
    // them (it was 1.52 or 0.63 depending on the stopping rule): each change must stay below 1 %.
    // Roelands/Dowson-Higginson fluid, M = 20, L = 10.
    const PointContactInput in = moes_case(20.0, 10.0, 1.0, false);
    double hc[3], pc[3];
    for (int k = 0; k < 3; ++k) {
        GridOptions g;
        g.coarse_intervals_x = 16;
        g.levels = 3 + k;
        const PointContactResult r = solve_point_contact(in, g);
        hc[k] = r.central_film_m;
        pc[k] = at_centre(r, r.pressure_Pa);
    }
    const double order_h = std::log2(std::abs(hc[0] - hc[1]) / std::abs(hc[1] - hc[2]));
    EXPECT_GT(order_h, 1.5);
    EXPECT_LT(order_h, 3.5);
    EXPECT_LT(std::abs(pc[0] - pc[1]) / pc[2], 0.01);
    EXPECT_LT(std::abs(pc[1] - pc[2]) / pc[2], 0.01);
    EXPECT_LT(std::abs(hc[2] - hc[1]) / hc[2], 0.01);  // 257 nodes: within 1 % of the 129-node value
}

TEST(EhlSolver, GridOfThreeTimesAPowerOfTwoLiesWithinTheGridConvergenceOfItsNeighbours) {
    // FFTW takes any transform length, so coarse_intervals_x need not be a power of two: 48 x 2^2 + 1 = 193
    // nodes (3 2^6 + 1) between 129 and 257 (32 x 2^2 + 1, 32 x 2^3 + 1). The central and minimum films
    // converge monotonically at about second order (SecondOrderGridConvergence), so the 193-node films
    // must lie between the neighbours' and within 25 % of their difference of the second-order
    // interpolation f(n) = f_inf - C / (n - 1)^2 through them (the measured order is 1.8, not 2).
    // side_margin 1.6: the three grids cover the same y span, +-2.625 Hertz half-widths (21 coarse intervals
    // of 1/8 at 48, 14 of 3/16 at 32), so that only the spacing differs.
    const PointContactInput in = moes_case(20.0, 10.0, 1.0, false);
    auto solve = [&](int coarse, int levels) {
        GridOptions g;
        g.coarse_intervals_x = coarse;
        g.levels = levels;
        g.side_margin = 1.6;
        return solve_point_contact(in, g);
    };
    const PointContactResult a = solve(32, 3), m = solve(48, 3), b = solve(32, 4);
    ASSERT_EQ(m.nx, 193);
    ASSERT_EQ(m.ny, 169);
    ASSERT_EQ(a.ny, 113);
    ASSERT_EQ(b.ny, 225);
    auto check = [](double fa, double fm, double fb, const char* what) {
        const double ia = 1.0 / (128.0 * 128.0), im = 1.0 / (192.0 * 192.0), ib = 1.0 / (256.0 * 256.0);
        const double predicted = fb + (fa - fb) * (im - ib) / (ia - ib);
        EXPECT_GT((fm - fa) * (fb - fm), 0.0) << what << ": " << fa << " " << fm << " " << fb;
        EXPECT_LT(std::abs(fm - predicted), 0.25 * std::abs(fb - fa)) << what << ": predicted " << predicted << ", got " << fm;
    };
    check(a.central_film_m, m.central_film_m, b.central_film_m, "central film");
    check(a.minimum_film_m, m.minimum_film_m, b.minimum_film_m, "minimum film");
    expect_physical(m, in);
}

TEST(EhlSolver, CycleHookReportsANonDecreasingFractionAndLeavesTheSolveUnchanged) {
    // SolverOptions::on_cycle (progress bars): one call per recorded cycle, fraction in [0, 0.99] and never
    // falling, the last cycles on the finest grid; the films identical to the solve without the hook.
    const PointContactInput in = moes_case(20.0, 10.0, 1.0, false);
    GridOptions g;
    g.levels = 3;
    const test::RecordedSolve r = test::solve_recording_progress(in, g);  // same bits, fraction in [0, 0.99], rising
    const std::vector<SolveProgress>& seen = r.seen;
    ASSERT_EQ(seen.size(), r.with.stats.history.size());
    for (const SolveProgress& p : seen) {
        EXPECT_EQ(p.levels, 3);
        EXPECT_EQ(p.outer_iteration, 0);
    }
    EXPECT_EQ(seen.back().level, 2);
    EXPECT_GT(seen.back().target, 0.0);
    EXPECT_GT(seen.back().fraction, 0.5);  // the finest grid's cycles are most of the work
    // An exception from the hook ends the solve (a front end's Ctrl-C).
    SolverOptions o;
    o.on_cycle = [](const SolveProgress&) { throw std::runtime_error("stop"); };
    EXPECT_THROW(solve_point_contact(in, g, o), std::runtime_error);
}

TEST(EhlSolver, EllipticalAgainstNijenbanning) {
    // Nijenbanning et al. (1994) with D = Rx/Ry. Tolerance 8 %. The M must keep the contact in the EHL
    // regime for the elongated ellipse (the Hertz-sized inlet of 4.5 half-widths is too short for a
    // lightly loaded narrow contact): Ry/Rx = 5 at M = 20 and Ry/Rx = 20 at M = 200 (inlet 10.5).
    // Measured: 0.945 and 0.943.
    {
        const PointContactInput in = moes_case(20.0, 10.0, 5.0, true);
        GridOptions g;
        g.levels = 3;
        const PointContactResult r = solve_point_contact(in, g);
        expect_physical(r, in);
        EXPECT_NEAR(moes_H(r, in, r.central_film_m) / tribology::nijenbanning_central_H(20.0, 10.0, 0.2), 1.0, 0.08);
    }
    {
        const PointContactInput in = moes_case(200.0, 10.0, 20.0, true);
        GridOptions g;
        g.levels = 3;
        g.inlet = 10.5;
        const PointContactResult r = solve_point_contact(in, g);
        expect_physical(r, in);
        EXPECT_NEAR(moes_H(r, in, r.central_film_m) / tribology::nijenbanning_central_H(200.0, 10.0, 0.05), 1.0, 0.08);
    }
}

TEST(EhlSolver, NarrowEllipseRatio50Solves) {
    // Crowned helical teeth: Ry/Rx = 50 (Hertz ellipticity ~ 13). With the Roelands/Dowson-Higginson
    // fluid the circular film is ~13 % below the Barus-incompressible fit (measured at M = 20, L = 10),
    // so allow 30 % against Nijenbanning with D = 0.02; the solution must be physical and converged.
    // Default grid and options (issue 11): the default Auto relaxation takes x-lines here. The point scheme on
    // 129 x 293 (2 levels, coarsest 64, inlet 10.5 a: this test's grid before) and x-lines on that grid
    // (residual 0.96 per cycle) do not reach the truncation error in 40 cycles.
    PointContactInput in = moes_case(500.0, 10.0, 50.0, false);
    GridOptions g;
    g.levels = 3;
    const PointContactResult r = solve_point_contact(in, g);
    expect_physical(r, in);
    EXPECT_GT(r.hertz_half_width_y_m / r.hertz_half_width_x_m, 10.0);
    EXPECT_NEAR(moes_H(r, in, r.central_film_m) / tribology::nijenbanning_central_H(500.0, 10.0, 0.02), 1.0, 0.30);
}

TEST(EhlSolver, AngledEntrainmentSymmetricAndNearChittenden) {
    // Entrainment at 30 degrees to the Rx axis of an Ry/Rx = 5 contact. Mirror symmetry: +30 and -30
    // degrees give the same films (to the algebraic tolerance, 0.5 %). Chittenden et al. (1985)
    // central film (a Hamrock-Dowson-type fit of coarse solutions): 20 %.
    PointContactInput in = moes_case(50.0, 10.0, 5.0, true);
    GridOptions g;
    g.levels = 3;
    const double th = 30.0 * 3.14159265358979323846 / 180.0;
    in.entrainment_angle_rad = th;
    const PointContactResult rp = solve_point_contact(in, g);
    in.entrainment_angle_rad = -th;
    const PointContactResult rm = solve_point_contact(in, g);
    expect_physical(rp, in);
    EXPECT_NEAR(rp.central_film_m / rm.central_film_m, 1.0, 5e-3);
    EXPECT_NEAR(rp.minimum_film_m / rm.minimum_film_m, 1.0, 5e-3);
    const double um = 0.5 * (in.speed_1_m_s + in.speed_2_m_s);
    const double hc = tribology::chittenden_central_film_m(in.load_N, um, kEta, kAlpha, kE, in.radius_x_m,
                                                          in.radius_y_m, th);
    EXPECT_NEAR(rp.central_film_m / hc, 1.0, 0.20);
}

TEST(EhlSolver, MultigridMatchesSingleGridDirect) {
    // The multigrid (DC-FFT) and the plain single-grid relaxation with the direct O(N^2) deformation
    // solve the same discrete problem: same central film to the algebraic tolerance (0.5 %).
    const PointContactInput in = moes_case(20.0, 10.0, 1.0, false);
    GridOptions g;
    g.coarse_intervals_x = 16;
    g.levels = 2;  // 33 nodes in x (the direct sum makes the single grid slow)
    const PointContactResult mg = solve_point_contact(in, g);
    SolverOptions single;
    single.multigrid = false;
    single.deformation = DeformationMethod::Direct;
    const PointContactResult sg = solve_point_contact(in, g, single);
    EXPECT_NEAR(mg.central_film_m / sg.central_film_m, 1.0, 5e-3);
    EXPECT_NEAR(mg.minimum_film_m / sg.minimum_film_m, 1.0, 1e-2);
    EXPECT_GT(sg.stats.fine_sweeps, 10 * mg.stats.fine_sweeps);
}

TEST(EhlSolver, BadInputRaisesNamedErrors) {
    PointContactInput in = moes_case(20.0, 10.0, 1.0, false);
    auto expect_input_error = [](PointContactInput bad, const std::string& name, GridOptions g = {}) {
        try {
            solve_point_contact(bad, g);
            ADD_FAILURE() << "accepted bad " << name;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
        }
    };
    PointContactInput b = in;
    b.load_N = -1.0;
    expect_input_error(b, "load_N");
    b = in;
    b.radius_x_m = 0.0;
    expect_input_error(b, "radius_x_m");
    b = in;
    b.speed_1_m_s = b.speed_2_m_s = 0.0;
    expect_input_error(b, "speed");
    b = in;
    b.fluid.viscosity_Pa_s = -1.0;
    expect_input_error(b, "viscosity_Pa_s");
    // Grid too coarse for the ellipse.
    GridOptions coarse;
    coarse.levels = 1;
    coarse.coarse_intervals_x = 8;
    expect_input_error(in, "GridOptions", coarse);
    // Any coarse_intervals_x >= 4 (finest nx = coarse_intervals_x 2^(levels-1) + 1); fewer is named.
    GridOptions three;
    three.coarse_intervals_x = 3;
    expect_input_error(in, "coarse_intervals_x", three);
    // Ellipse narrow across the entrainment (Ry/Rx = 0.2): too few coarse nodes across it.
    expect_input_error(moes_case(20.0, 10.0, 0.2, false), "coarse_intervals_x");
}

TEST(EhlSolver, NonConvergenceRaisesSolverErrorWithHistory) {
    // One cycle cannot bring the finest grid to an algebraic change below 1e-6 of the discretisation error.
    const PointContactInput in = moes_case(20.0, 10.0, 1.0, false);
    GridOptions g;
    g.levels = 3;
    SolverOptions o;
    o.max_cycles_per_level = 1;
    o.algebraic_fraction = 1e-6;
    try {
        solve_point_contact(in, g, o);
        FAIL() << "no SolverError";
    } catch (const SolverError& e) {
        EXPECT_NE(std::string(e.what()).find("residual history"), std::string::npos);
    }
}

TEST(EhlSolver, SurfaceProfileOffsetIsAbsorbedAndDentOpensTheFilm) {
    // A uniform profile c only shifts the film constant: the discrete problem is identical with
    // H00 -> H00 - c, so the film field is unchanged (to the algebraic tolerance, 1e-3 relative).
    PointContactInput in = moes_case(20.0, 10.0, 1.0, false);
    GridOptions g;
    g.levels = 3;
    const PointContactResult smooth = solve_point_contact(in, g);
    const double a = smooth.hertz_half_width_x_m;
    in.profile.x_m = {-10 * a, 10 * a};
    in.profile.y_m = {-10 * a, 10 * a};
    in.profile.gap_m = {50e-9, 50e-9, 50e-9, 50e-9};
    const PointContactResult shifted = solve_point_contact(in, g);
    EXPECT_NEAR(shifted.central_film_m / smooth.central_film_m, 1.0, 1e-3);
    EXPECT_NEAR(shifted.minimum_film_m / smooth.minimum_film_m, 1.0, 1e-3);
    EXPECT_NEAR(shifted.load_integral_N / in.load_N, 1.0, 2e-3);
    // A wear groove along x through the centre (depth 0.2 hc, half-width 0.2 a): the film at the centre
    // opens by a fraction of the depth (elastic flattening takes up the rest) and the load is kept.
    const int n = 81;
    in.profile.x_m.resize(n);
    in.profile.y_m.resize(n);
    in.profile.gap_m.assign(n * n, 0.0);
    for (int k = 0; k < n; ++k) in.profile.x_m[k] = in.profile.y_m[k] = (-2.0 + 4.0 * k / (n - 1)) * a;
    const double depth = 0.2 * smooth.central_film_m;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const double y = in.profile.y_m[j] / (0.2 * a);
            in.profile.gap_m[j * n + i] = depth * std::exp(-y * y);
        }
    const PointContactResult dent = solve_point_contact(in, g);
    EXPECT_GT(dent.central_film_m, smooth.central_film_m + 0.1 * depth);
    EXPECT_LT(dent.central_film_m, smooth.central_film_m + depth);
    EXPECT_NEAR(dent.load_integral_N / in.load_N, 1.0, 2e-3);
    // Bad profile: sizes that do not match.
    in.profile.gap_m.pop_back();
    EXPECT_THROW(solve_point_contact(in, g), InputError);
}

// Warm start of the steady EHL solver from a neighbouring converged solution (ehl/warm_start.hpp) and the
// numerical contact model's store of such states (ehl/contact_model.hpp).
// Reference: the cold solve of the same conditions (FMG start). Both stop on the solver's own tests, so they
// agree within the tolerances those tests guarantee: the FMG algebraic stop leaves at most
// algebraic_fraction x the grid change in each film, the outer iteration at most thermal_tolerance (error
// estimate); the bound used is the sum of both solves' allowances.
#include <gtest/gtest.h>

#include <cmath>

#include "ehl_ball_case.hpp"
#include "tribodyn/ehl/contact_model.hpp"
#include "tribodyn/ehl/point_contact.hpp"
#include "tribodyn/errors.hpp"

using namespace tribodyn;
using namespace tribodyn::ehl;

namespace {

PointContactInput ball(double load_N, double slide_to_roll, bool thermal) {
    PointContactInput in = test::steel_ball_contact(slide_to_roll, load_N);
    in.thermal = in.non_newtonian = thermal;
    return in;
}

GridOptions grid(int levels) {
    GridOptions g;
    g.levels = levels;
    return g;
}

/// Cycles run on the finest grid (FMG finest-grid cycles plus the outer iteration's).
int finest_cycles(const PointContactResult& r, int levels) {
    int n = 0;
    for (const auto& h : r.stats.history) n += h.level == levels - 1;
    return n;
}

/// Allowed relative difference of a film between two solves (see the header comment).
double allowance(const PointContactResult& a, const PointContactResult& b, const SolverOptions& o, bool outer) {
    const double algebraic = o.algebraic_fraction * (a.stats.grid_change_central + b.stats.grid_change_central);
    return algebraic + (outer ? 2.0 * o.thermal_tolerance : 0.0);
}

}  // namespace

TEST(EhlWarmStart, IsothermalWarmSolveEqualsTheColdOneInFewerCycles) {
    const int levels = 3;  // 129 x 129 (32 coarse intervals over the default 6 x 6 half-widths)
    const SolverOptions o;
    PointContactState state;
    const PointContactResult first = solve_point_contact(ball(100.0, 0.0, false), grid(levels), o, nullptr, &state);
    ASSERT_FALSE(state.empty());
    for (double factor : {1.02, 1.05}) {
        const PointContactInput in = ball(100.0 * factor, 0.0, false);
        const PointContactResult cold = solve_point_contact(in, grid(levels), o);
        const PointContactResult warm = solve_point_contact(in, grid(levels), o, &state, nullptr);
        EXPECT_TRUE(warm.warm_started);
        EXPECT_FALSE(cold.warm_started);
        const double tol = allowance(cold, warm, o, false);
        EXPECT_NEAR(warm.central_film_m / cold.central_film_m, 1.0, tol) << "load x " << factor;
        EXPECT_NEAR(warm.minimum_film_m / cold.minimum_film_m, 1.0, tol + o.algebraic_fraction * (cold.stats.grid_change_minimum +
                                                                                               warm.stats.grid_change_minimum));
        EXPECT_NEAR(warm.load_integral_N / in.load_N, 1.0, 1e-3);  // the load balance of the stop
        EXPECT_LT(warm.stats.work_units, cold.stats.work_units) << "load x " << factor;
        EXPECT_LE(finest_cycles(warm, levels), finest_cycles(cold, levels)) << "load x " << factor;
    }
    (void)first;
}

TEST(EhlWarmStart, ThermalReeEyringWarmSolveEqualsTheColdOneInFewerOuterIterations) {
    const int levels = 3;
    const SolverOptions o;
    PointContactState state;
    solve_point_contact(ball(100.0, 0.5, true), grid(levels), o, nullptr, &state);
    ASSERT_FALSE(state.thermal.T.empty());
    const PointContactInput in = ball(102.0, 0.5, true);
    const PointContactResult cold = solve_point_contact(in, grid(levels), o);
    const PointContactResult warm = solve_point_contact(in, grid(levels), o, &state, nullptr);
    ASSERT_TRUE(warm.warm_started);
    const double tol = allowance(cold, warm, o, true);
    EXPECT_NEAR(warm.central_film_m / cold.central_film_m, 1.0, tol);
    EXPECT_NEAR(warm.friction_coefficient / cold.friction_coefficient, 1.0, 10.0 * o.thermal_tolerance);
    EXPECT_NEAR(warm.max_temperature_rise_K / cold.max_temperature_rise_K, 1.0, 10.0 * o.thermal_tolerance);
    // At least 3x fewer cycles on the finest grid (issue 13's target for a neighbouring solution).
    EXPECT_LE(3 * finest_cycles(warm, levels), finest_cycles(cold, levels))
        << "warm " << finest_cycles(warm, levels) << " cold " << finest_cycles(cold, levels);
    EXPECT_LT(warm.thermal_iterations, cold.thermal_iterations);
}

TEST(EhlWarmStart, IncompatibleStateStartsCold) {
    PointContactState state;
    solve_point_contact(ball(100.0, 0.0, false), grid(3), SolverOptions{}, nullptr, &state);
    PointContactInput in = ball(100.0, 0.0, false);
    in.non_newtonian = true;  // the state holds no Ree-Eyring factors
    EXPECT_FALSE(warm_start_compatible(state, in));
    const PointContactResult r = solve_point_contact(in, grid(3), SolverOptions{}, &state, nullptr);
    EXPECT_FALSE(r.warm_started);
}

TEST(EhlWarmStart, FarStateStillConvergesToTheColdSolution) {
    // A state at a third of the load (Hertz scales 0.69x): far outside the model's limits, but a direct warm
    // start must still end on the same solution (or raise); it converges here.
    const int levels = 3;
    const SolverOptions o;
    PointContactState state;
    solve_point_contact(ball(33.0, 0.0, false), grid(levels), o, nullptr, &state);
    const PointContactInput in = ball(100.0, 0.0, false);
    const PointContactResult cold = solve_point_contact(in, grid(levels), o);
    const PointContactResult warm = solve_point_contact(in, grid(levels), o, &state, nullptr);
    EXPECT_NEAR(warm.central_film_m / cold.central_film_m, 1.0, allowance(cold, warm, o, false));
}

TEST(EhlWarmStart, ContactModelWarmStartsNearbyConditionsAndSolvesFarOnesCold) {
    PointContactInput base = ball(100.0, 0.0, false);
    const NumericalPointContact model(base, grid(3));
    NumericalPointContact off(base, grid(3), SolverOptions{}, WarmStartOptions{false});
    tribology::ContactConditions c;
    c.load_N = 100.0;
    c.radius_x_m = c.radius_y_m = 0.01;
    c.entrainment_speed_m_s = 5.0;
    model.evaluate(c);
    EXPECT_EQ(model.warm_start_statistics().cold, 1u);
    c.load_N = 105.0;  // within the 15 % load limit: warm
    const auto warm = model.evaluate(c);
    const auto cold = off.evaluate(c);
    EXPECT_EQ(model.warm_start_statistics().warm, 1u);
    EXPECT_EQ(model.warm_start_statistics().stored, 1u);  // the new state replaced the one it started from
    EXPECT_NEAR(warm.central_film_m / cold.central_film_m, 1.0, 0.01);  // 129^2: grid change ~2-4 %, 1/4 of it each
    c.load_N = 300.0;  // far: cold, stored beside the other
    model.evaluate(c);
    EXPECT_EQ(model.warm_start_statistics().cold, 2u);
    EXPECT_EQ(model.warm_start_statistics().stored, 2u);
    c.entrainment_speed_m_s = 5.0 * 1.02;  // 2 % speed change: warm from the 300 N state
    model.evaluate(c);
    EXPECT_EQ(model.warm_start_statistics().warm, 2u);
    EXPECT_EQ(off.warm_start_statistics().stored, 0u);
    EXPECT_EQ(off.warm_start_statistics().warm, 0u);
}

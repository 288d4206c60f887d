// Extremes and integrals from the integrator's dense output (StepObserver, DenseStatistics) against closed
// forms: a preloaded undamped gear pair oscillates as DTE = d_s + d0 cos(w t) (always in contact).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "tribodyn/dynamics/dense_statistics.hpp"
#include "tribodyn/dynamics/gear_mesh.hpp"
#include "tribodyn/dynamics/integrator.hpp"
#include "tribodyn/errors.hpp"

using namespace tribodyn::dynamics;

namespace {
const double rb1 = 0.02, rb2 = 0.04, I1 = 1e-4, I2 = 6e-4, k = 2e8, eps = 1.6, T = 20.0;
const double m1 = I1 / (rb1 * rb1), m2 = I2 / (rb2 * rb2);

struct Oscillator {
    System s;
    double ds, d0, w;  // static deflection, amplitude [m], angular frequency [rad/s]
    Eigen::VectorXd q0 = Eigen::VectorXd::Zero(2), v0 = Eigen::VectorXd::Zero(2);
    explicit Oscillator(StiffnessModel model = StiffnessModel::Constant) {
        const int a = s.add_body("pinion", {"theta"}, {I1}, {rb1});
        const int b = s.add_body("gear", {"theta"}, {I2}, {rb2});
        MeshDamping none;
        none.coefficient = 0.0;
        s.add(std::make_unique<GearMesh>("mesh", Projection{{{a, rb1}, {b, rb2}}}, MeshStiffness(model, k, eps), none,
                                         1000.0, 0.0, 50e-6, 1));
        // Equal and opposite mesh-force torques: the pair's centre of mass does not accelerate.
        s.add(std::make_unique<TimeLoad>("drive", a, T));
        s.add(std::make_unique<TimeLoad>("brake", b, T * rb2 / rb1));
        ds = T / rb1 / (k * eps);
        d0 = 0.5 * ds;
        w = std::sqrt(k * eps * (1 / m1 + 1 / m2));
        q0[0] = (ds + d0) / rb1;  // released from the compressed extreme
    }
    double dte(const Eigen::VectorXd& q) const { return rb1 * q[0] + rb2 * q[1]; }
};

DenseStatistics::Function dte_functions(const Oscillator& o) {
    return [&o](double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v, double* out) {
        out[0] = o.dte(q);
        out[1] = o.dte(v);              // its rate
        out[2] = out[0] * out[0];       // for the mean square
        out[3] = std::pow(t * 1e3, 5);  // a function of time alone: exact integral known
    };
}
using X = DenseStatistics::Extremes;

// rtol 1e-10 (displacements to 1e-18 m, velocities to 1e-14 m/s): the integration error far below the
// statistics' tolerances.
IntegratorOptions precise() {
    IntegratorOptions opt;
    opt.rtol = 1e-10;
    opt.atol_displacement_m = 1e-18;
    opt.atol_velocity_m_s = 1e-14;
    return opt;
}
}  // namespace

TEST(DenseStatistics, ExtremesAndMeansOfAnOscillatorDoNotComeFromTheSamples) {
    // 10 periods sampled only twice: the samples cannot see the extremes; the dense output must.
    // Tolerances: extremes 1e-7 d_s, means 1e-7 (rtol 1e-10 integration; quadrature rtol 1e-9).
    Oscillator o;
    Integrator integ(o.s, precise());
    const double period = 2 * M_PI / o.w, tend = 10 * period;
    DenseStatistics st(1e-9);
    const int c = st.add_group(dte_functions(o), {{X::RateRoots, true, 1}, {}, {X::AtSteps, true}, {X::None, true}});
    const Trajectory tr = integ.run(0.0, o.q0, o.v0, {0.37 * period, tend},
                                    {}, [&](const DenseOutput& d) { st.observe(d); });
    EXPECT_NEAR(st.duration(), tend, 1e-15);
    EXPECT_NEAR(st.max(c) / o.ds, 1.5, 1e-7);
    EXPECT_NEAR(st.min(c) / o.ds, 0.5, 1e-7);
    EXPECT_NEAR(st.mean(c) / o.ds, 1.0, 1e-7);
    // DTE^2 by the parabola vertices: max (d_s + d0)^2, min (d_s - d0)^2, mean d_s^2 + d0^2 / 2
    EXPECT_NEAR(st.max(c + 2) / (o.ds * o.ds), 2.25, 1e-7);
    EXPECT_NEAR(st.min(c + 2) / (o.ds * o.ds), 0.25, 1e-7);
    EXPECT_NEAR(st.mean(c + 2) / (o.ds * o.ds), 1.125, 1e-7);
    // Integral of (1e3 t)^5: (1e3)^5 t^6 / 6, a degree the 7/15-point rule integrates exactly.
    EXPECT_NEAR(st.integral(c + 3) / (std::pow(1e3, 5) * std::pow(tend, 6) / 6), 1.0, 1e-12);
    EXPECT_LT(st.integral_error(c + 3), 1e-9 * std::abs(st.integral(c + 3)));
    // The samples themselves are untouched: the second one is at 10 periods, on the compressed extreme.
    EXPECT_NEAR(o.dte(tr.q.row(1).transpose()) / o.ds, 1.5, 1e-7);
}

TEST(DenseStatistics, ObserverSeesEveryStepOnceAndDoesNotChangeTheTrajectory) {
    // Pairs-in-contact stiffness: jumps at scheduled breakpoints, where the pieces must begin and end.
    Oscillator o(StiffnessModel::PairsInContact);
    std::vector<double> ts;
    for (int i = 1; i <= 50; ++i) ts.push_back(i * 1.1e-4);
    Integrator plain(o.s, {}), observed(o.s, {});
    const Trajectory a = plain.run(0.0, o.q0, o.v0, ts);
    double covered = 0.0, last_end = 0.0;
    long pieces = 0, segments = 0, ends = 0;
    bool tiled = true;
    const Trajectory b = observed.run(0.0, o.q0, o.v0, ts, {}, [&](const DenseOutput& d) {
        tiled = tiled && d.t_begin() == last_end && d.t_end() > d.t_begin();
        last_end = d.t_end();
        covered += d.t_end() - d.t_begin();
        ++pieces;
        segments += d.starts_segment();
        ends += d.ends_segment();
        Eigen::VectorXd q, v;
        d.at(0.5 * (d.t_begin() + d.t_end()), q, v);  // inside: fine
        EXPECT_THROW(d.at(d.t_end() + 1e-3, q, v), tribodyn::SolverError);  // outside the step: refused
    });
    EXPECT_TRUE(tiled);
    EXPECT_EQ(last_end, ts.back());
    EXPECT_NEAR(covered, ts.back(), 1e-15);
    EXPECT_EQ(segments, b.stats.restarts + 1);  // the start and every restart
    EXPECT_EQ(ends, b.stats.restarts + 1);      // every restart and the end
    EXPECT_GT(pieces, 10 * segments);
    EXPECT_EQ(a.q, b.q);  // bitwise: the observer only reads the dense output
    EXPECT_EQ(a.stats.steps, b.stats.steps);
}

TEST(DenseStatistics, JumpsAtBreakpointsAreTakenOnEachSide) {
    // A quantity that jumps at every stiffness change (the pair stiffness itself, eps = 1.6: 2k for 0.6 of
    // a cycle, k for 0.4): its extremes are exactly k and 2k, its mean k eps, with no sample at all.
    Oscillator o(StiffnessModel::PairsInContact);
    const auto& mesh = static_cast<const GearMesh&>(o.s.element("mesh"));
    DenseStatistics st;
    const int c = st.add_group([&](double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v, double* out) {
        out[0] = mesh.state(t, q, v).stiffness_N_m;
    }, {{X::AtSteps, true}});
    Integrator integ(o.s, {});
    integ.run(0.0, o.q0, o.v0, {0.02}, {}, [&](const DenseOutput& d) { st.observe(d); });  // 20 mesh cycles
    EXPECT_EQ(st.min(c), k);
    EXPECT_EQ(st.max(c), 2 * k);
    EXPECT_NEAR(st.mean(c) / (k * eps), 1.0, 1e-9);
}

TEST(DenseStatistics, InvalidChannelsAreInputErrors) {
    DenseStatistics st;
    auto f = [](double, const Eigen::VectorXd&, const Eigen::VectorXd&, double* out) { out[0] = out[1] = 0; };
    EXPECT_THROW(st.add_group(f, {{X::RateRoots, false, 0}, {}}), tribodyn::InputError);  // its own rate
    EXPECT_THROW(st.add_group(f, {{X::RateRoots, false, 2}, {}}), tribodyn::InputError);  // outside the group
    EXPECT_THROW(st.add_group({}, {{}}), tribodyn::InputError);
    EXPECT_THROW(DenseStatistics(0.0), tribodyn::InputError);
}

namespace {
// Channels (t / t_end)^k, k = 0 .. kmax, of a run of the oscillator over [0, t_end].
struct PolynomialRun {
    Oscillator o;
    double tend = 0.0;
    DenseStatistics st;
    int c = 0;
    PolynomialRun(int kmax, int max_depth, double rtol) : st(rtol) {
        tend = 10 * 2 * M_PI / o.w;
        const double T = tend;
        c = st.add_group([kmax, T](double t, const Eigen::VectorXd&, const Eigen::VectorXd&, double* out) {
            for (int k = 0; k <= kmax; ++k) out[k] = std::pow(t / T, k);
        }, std::vector<DenseStatistics::Channel>(kmax + 1, {X::None, true}));
        st.set_max_depth(max_depth);
        Integrator integ(o.s, {});
        integ.run(0.0, o.q0, o.v0, {tend}, {}, [&](const DenseOutput& d) { st.observe(d); });
    }
};
}  // namespace

TEST(DenseStatistics, QuadratureRulesAreExactForPolynomials) {
    // Exact integrals t_end / (k + 1). The 7/15 rule (taken directly where no bisection is allowed) is exact
    // to degree 22; with bisection allowed, the 3/7 rule is tried first: exact to degree 10, and accepted
    // alone where its 3-point Gauss part (exact to degree 5) agrees, i.e. for degree <= 5 with 7 evaluations
    // per piece instead of 15. Tolerance 1e-12: rounding of the sums over the pieces.
    PolynomialRun k15(22, 0, 1e-9);
    for (int k = 0; k <= 22; ++k) EXPECT_NEAR(k15.st.integral(k15.c + k) / (k15.tend / (k + 1)), 1.0, 1e-12) << k;
    PolynomialRun k7(5, 3, 1e-9), k15_low(5, 0, 1e-9);
    for (int k = 0; k <= 5; ++k) {
        EXPECT_NEAR(k7.st.integral(k7.c + k) / (k7.tend / (k + 1)), 1.0, 1e-12) << k;
        EXPECT_LT(k7.st.integral_error(k7.c + k), 1e-12 * k7.tend) << k;
    }
    EXPECT_EQ(15 * k7.st.evaluations(), 7 * k15_low.st.evaluations());  // same pieces, 7 instead of 15 nodes
    // Degrees 6-10: the 3/7 rule is exact but its error estimate |K7 - G3| is not zero, so it is not
    // accepted on trust: the panels are bisected and finish with the 7/15 rule; still exact.
    PolynomialRun mid(10, 3, 1e-9);
    for (int k = 6; k <= 10; ++k) EXPECT_NEAR(mid.st.integral(mid.c + k) / (mid.tend / (k + 1)), 1.0, 1e-12) << k;
}

TEST(DenseStatistics, AcceptedQuadratureErrorsBoundTheTrueErrors) {
    // A smooth non-polynomial integrand, exp(t / tau) with tau = t_end / 8, and the DTE^2 of the oscillator
    // (mean d_s^2 + d0^2 / 2 over whole periods): at rtol 1e-6 the sum of the accepted error estimates bounds
    // the true error and stays within rtol of the integral.
    Oscillator o;
    const double period = 2 * M_PI / o.w, tend = 10 * period, tau = tend / 8;
    DenseStatistics st(1e-6);
    const int c = st.add_group([&](double t, const Eigen::VectorXd& q, const Eigen::VectorXd&, double* out) {
        out[0] = std::exp(t / tau);
        out[1] = o.dte(q) * o.dte(q);
    }, {{X::None, true}, {X::None, true}});
    Integrator integ(o.s, precise());
    integ.run(0.0, o.q0, o.v0, {tend}, {}, [&](const DenseOutput& d) { st.observe(d); });
    const double exact = tau * (std::exp(tend / tau) - 1.0);
    EXPECT_LE(std::abs(st.integral(c) - exact), st.integral_error(c) + 1e-14 * exact);
    EXPECT_LE(st.integral_error(c), 1e-6 * exact);
    const double exact2 = (o.ds * o.ds + 0.5 * o.d0 * o.d0) * tend;
    // plus the integration error of the DTE itself (rtol 1e-10)
    EXPECT_LE(std::abs(st.integral(c + 1) - exact2), st.integral_error(c + 1) + 1e-8 * exact2);
    EXPECT_LE(st.integral_error(c + 1), 1e-6 * exact2);
}

// GearMesh keeps the time-dependent part of its state (static error, its rate, stiffness, lines in contact)
// for the last t: the kept copy must be bit for bit what a fresh evaluation gives, must not outlive a change
// of the profile deviation, and must stay right when several threads evaluate one mesh (issue 10 speed-up).
#include <gtest/gtest.h>

#include <cmath>
#include <thread>
#include <vector>

#include "tribodyn/dynamics/gear_mesh.hpp"

using namespace tribodyn::dynamics;

namespace {
const double pb = 11.0e-3, b = 0.06;
// A one-DOF helical mesh (delta = q0) with eccentricity harmonics and a profile deviation: every term of the
// time part is non-trivial.
GearMesh helical_mesh() {
    GearMesh m("mesh", Projection{{{0, 1.0}}}, MeshStiffness(ContactLines(pb, 1.55, b, std::atan(2.7 * pb / b)), 1.3e10),
               MeshDamping{}, 530.0, 0.17, 1e-4, 1, {{2e-6, 19.6, 0.3}, {1.5e-6, 14.7, -1.1}});
    m.set_profile_deviation({0.0, 0.004, 0.009, 0.0171}, {1e-6, -2e-7, 0.0, 3e-6});
    return m;
}

// The reference: the uncached public functions of the mesh and its stiffness and path.
struct Reference {
    double static_error, rate, stiffness;
    int segments;
    double first_begin;
};
Reference reference(const GearMesh& m, double t) {
    ContactLineSegment seg[64];
    const int n = m.path()->segments(m.cycle(t), seg, 64);
    return {m.static_error_m(t), m.static_error_rate_m_s(t), m.stiffness().at(m.cycle(t)), n, seg[0].begin_m};
}

bool same(const MeshTimeState& ts, const Reference& r) {
    return ts.static_error_m == r.static_error && ts.static_error_rate_m_s == r.rate &&
           ts.stiffness_N_m == r.stiffness && ts.segment_count == r.segments && ts.segments[0].begin_m == r.first_begin;
}
}  // namespace

TEST(MeshTimeState, KeptCopyIsBitForBitAFreshEvaluation) {
    const GearMesh m = helical_mesh();
    MeshTimeState ts;
    // Alternating times (t1, t2, t1, t1 ...): hits and misses of the kept copy, compared with ==.
    for (double t : {1.0e-4, 3.7e-3, 1.0e-4, 1.0e-4, 8.85e-3, 3.7e-3}) {
        m.time_state(t, ts);
        EXPECT_TRUE(same(ts, reference(m, t))) << t;
        EXPECT_EQ(ts.t, t);
    }
    // The force from the kept part equals the one from the definition, F = k DTE + c DTE'.
    Eigen::VectorXd q(1), v(1);
    q[0] = 2e-5;
    v[0] = 1e-3;
    const double t = 3.7e-3;
    const MeshState s = m.state(t, q, v);
    const double dte = q[0] - m.static_error_m(t), rate = v[0] - m.static_error_rate_m_s(t);
    EXPECT_EQ(s.force_N, s.stiffness_N_m * dte + s.damping_N_s_m * rate);
}

TEST(MeshTimeState, ChangingTheProfileDeviationDropsTheKeptCopy) {
    GearMesh m = helical_mesh();
    MeshTimeState ts;
    const double t = 2.2e-3;
    m.time_state(t, ts);
    const double before = ts.static_error_m;
    const double d = 4e-6;  // a uniform deviation d adds d to the static error (profile_deviation.hpp)
    m.set_profile_deviation({0.0, 0.0171}, {d, d});
    m.time_state(t, ts);
    EXPECT_TRUE(same(ts, reference(m, t)));
    EXPECT_NE(ts.static_error_m, before);
    EXPECT_NEAR(ts.static_error_m - m.static_error_m(t), 0.0, 0.0);
}

TEST(MeshTimeState, ThreadsSharingOneMeshGetTheirOwnTimes) {
    // Two threads evaluate one mesh at interleaved times: whichever holds the kept copy, each gets the values
    // of its own t (a thread finding the copy in use computes its own).
    const GearMesh m = helical_mesh();
    std::vector<double> times;
    for (int i = 0; i < 400; ++i) times.push_back(1e-5 * (i + 1));
    std::vector<Reference> ref;
    for (double t : times) ref.push_back(reference(m, t));
    int failures[2] = {0, 0};
    auto work = [&](int id) {
        MeshTimeState ts;
        for (int rep = 0; rep < 50; ++rep)
            for (size_t i = id; i < times.size(); i += 2) {
                m.time_state(times[i], ts);
                if (!same(ts, ref[i])) ++failures[id];
            }
    };
    std::thread other(work, 1);
    work(0);
    other.join();
    EXPECT_EQ(failures[0], 0);
    EXPECT_EQ(failures[1], 0);
}

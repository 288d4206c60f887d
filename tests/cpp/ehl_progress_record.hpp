#pragma once
// The cycle-hook tests' common part (test_ehl_solver.cpp, test_ehl_thermal.cpp): one solve with
// SolverOptions::on_cycle recording every report, one without, and the checks every report must pass.
#include <gtest/gtest.h>

#include <vector>

#include "tribodyn/ehl/point_contact.hpp"

namespace tribodyn::test {

struct RecordedSolve {
    ehl::PointContactResult with, without;   ///< with the hook, and without it
    std::vector<ehl::SolveProgress> seen;    ///< every report, in order
};

/// Solves twice (with and without a recording hook) and checks: the hook changes no bit of the films, and the
/// fraction never falls and stays <= 0.99.
inline RecordedSolve solve_recording_progress(const ehl::PointContactInput& in, const ehl::GridOptions& g) {
    RecordedSolve r;
    ehl::SolverOptions o;
    o.on_cycle = [&r](const ehl::SolveProgress& p) { r.seen.push_back(p); };
    r.with = ehl::solve_point_contact(in, g, o);
    r.without = ehl::solve_point_contact(in, g);
    EXPECT_EQ(r.with.central_film_m, r.without.central_film_m);
    EXPECT_EQ(r.with.minimum_film_m, r.without.minimum_film_m);
    EXPECT_FALSE(r.seen.empty());
    for (std::size_t k = 0; k < r.seen.size(); ++k) {
        EXPECT_GE(r.seen[k].fraction, k ? r.seen[k - 1].fraction : 0.0) << "report " << k;
        EXPECT_LE(r.seen[k].fraction, 0.99) << "report " << k;
    }
    return r;
}

}  // namespace tribodyn::test

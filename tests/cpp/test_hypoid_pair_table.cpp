// Pair-table interpolation (pair_table.hpp): the monotone cubic reproduces linear data exactly, keeps
// monotone data monotone without overshoot, has a continuous first derivative (the linear option does not),
// converges at third order on smooth monotone data (Fritsch & Carlson 1980: O(h^3) with O(h^2) node slopes),
// and on the shipped light-truck tables keeps the load-share partition of unity within the table's accuracy.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "tribodyn/errors.hpp"
#include "tribodyn/hypoid/mesh_data.hpp"
#include "tribodyn/hypoid/pair_table.hpp"

using tribodyn::InputError;
using tribodyn::hypoid::MeshData;
using tribodyn::hypoid::PairInterpolation;
using tribodyn::hypoid::PairTable;

namespace {
/// A non-uniform grid on [0, 2] (interval lengths vary by 3x).
std::vector<double> uneven_grid() { return {0.0, 0.1, 0.25, 0.3, 0.6, 0.75, 1.0, 1.2, 1.5, 1.6, 2.0}; }

PairTable table_of(const std::vector<double>& u, double (*f)(double), PairInterpolation kind) {
    PairTable t(u, kind);
    std::vector<double> y;
    for (double x : u) y.push_back(f(x));
    t.add(y);
    return t;
}

double max_error(double (*f)(double), int intervals) {
    std::vector<double> u;
    for (int i = 0; i <= intervals; ++i) u.push_back(2.0 * i / intervals);
    const PairTable t = table_of(u, f, PairInterpolation::MonotoneCubic);
    double e = 0;
    for (int k = 0; k <= 2000; ++k) e = std::max(e, std::abs(t.at(0, 2.0 * k / 2000) - f(2.0 * k / 2000)));
    return e;
}
}  // namespace

TEST(HypoidPairTable, MonotoneCubicReproducesLinearDataExactly) {
    const PairTable t = table_of(uneven_grid(), [](double x) { return 0.3 - 1.7 * x; }, PairInterpolation::MonotoneCubic);
    for (int k = 0; k <= 400; ++k) {
        const double x = 2.0 * k / 400;
        EXPECT_NEAR(t.at(0, x), 0.3 - 1.7 * x, 1e-14) << x;
        EXPECT_NEAR(t.derivative(0, x), -1.7, 1e-12) << x;
    }
}

TEST(HypoidPairTable, MonotoneDataStayMonotoneWithoutOvershoot) {
    // A ramp with flat stretches and a steep step: a C1 spline through these overshoots; the monotone
    // cubic must stay within each interval's end values and never decrease.
    const std::vector<double> u = uneven_grid();
    const std::vector<double> y = {0.0, 0.0, 0.0, 0.1, 0.9, 1.0, 1.0, 1.0, 1.4, 3.0, 3.0};
    PairTable t(u, PairInterpolation::MonotoneCubic);
    t.add(y);
    double last = -1;
    for (int k = 0; k <= 4000; ++k) {
        const double x = 2.0 * k / 4000;
        const double v = t.at(0, x);
        EXPECT_GE(v, last - 1e-14) << x;  // rounding only
        const auto i = std::min<size_t>(std::upper_bound(u.begin(), u.end(), x) - u.begin(), u.size() - 1);
        EXPECT_GE(v, y[i - 1] - 1e-14) << x;
        EXPECT_LE(v, y[i] + 1e-14) << x;
        last = v;
    }
}

TEST(HypoidPairTable, FirstDerivativeIsContinuousAtTheNodesUnlikeLinear) {
    auto f = [](double x) { return std::exp(-3 * (x - 0.8) * (x - 0.8)); };  // a bell, like a load share
    const std::vector<double> u = uneven_grid();
    std::vector<double> y;
    for (double x : u) y.push_back(f(x));
    PairTable cubic(u, PairInterpolation::MonotoneCubic), linear(u, PairInterpolation::Linear);
    cubic.add(y);
    linear.add(y);
    double cubic_jump = 0, linear_jump = 0;
    for (size_t i = 1; i + 1 < u.size(); ++i) {
        const double e = 1e-9;
        cubic_jump = std::max(cubic_jump, std::abs(cubic.derivative(0, u[i] + e) - cubic.derivative(0, u[i] - e)));
        linear_jump = std::max(linear_jump, std::abs(linear.derivative(0, u[i] + e) - linear.derivative(0, u[i] - e)));
        EXPECT_NEAR(cubic.at(0, u[i]), y[i], 1e-15);  // interpolates
        EXPECT_NEAR(linear.at(0, u[i]), y[i], 1e-15);
    }
    EXPECT_LT(cubic_jump, 1e-7);   // O(e) from the second derivative
    EXPECT_GT(linear_jump, 0.1);   // the check can see a kink
    // The linear option is the chord between nodes.
    EXPECT_NEAR(linear.at(0, 0.45), y[3] + (0.45 - 0.3) / 0.3 * (y[4] - y[3]), 1e-15);
}

TEST(HypoidPairTable, ThirdOrderConvergenceOnSmoothMonotoneData) {
    auto f = [](double x) { return std::tanh(2 * x - 1.5); };
    const double e16 = max_error(f, 16), e32 = max_error(f, 32), e64 = max_error(f, 64);
    EXPECT_GT(e16 / e32, 6.0) << e16 << " " << e32;   // 8 asymptotically
    EXPECT_GT(e32 / e64, 6.5) << e32 << " " << e64;
    EXPECT_LT(e64, 1e-5);
}

TEST(HypoidPairTable, ZeroOutsideTheGridAndNamesABadOption) {
    const PairTable t = table_of(uneven_grid(), [](double x) { return 1.0 + x; }, PairInterpolation::MonotoneCubic);
    EXPECT_EQ(t.at(0, -1e-12), 0.0);
    EXPECT_EQ(t.at(0, 2.0 + 1e-12), 0.0);
    EXPECT_NEAR(t.at(0, 2.0), 3.0, 1e-15);
    try {
        tribodyn::hypoid::pair_interpolation_from_name("cubic", "mesh.interpolation");
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("mesh.interpolation"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("monotone_cubic"), std::string::npos) << e.what();
    }
}

TEST(HypoidPairTable, LightTruckSharesStayAPartitionOfUnityAndEnterSmoothly) {
    // Between the table nodes the cubic's raw shares no longer sum to 1 exactly (the linear ones do), so
    // MeshData divides by their sum: the pairs' shares are a partition of unity at every phase. The raw
    // sum's drift must be within the table's own accuracy (below what the choice of interpolation changes
    // in a share), and it is what the normalisation corrects.
    const std::string path = std::string(TRIBODYN_SOURCE_DIR) + "/cases/data/hypoid_mesh_light_truck.toml";
    const MeshData cubic = MeshData::from_file(path);
    const MeshData linear = MeshData::from_file(path, PairInterpolation::Linear);
    double worst_sum = 0, worst_raw = 0, linear_vs_cubic = 0, pairs_vs_pair = 0;
    std::vector<tribodyn::hypoid::PairState> all(cubic.max_pairs());
    for (int k = 0; k < 2000; ++k) {
        const double s = (k + 0.5) / 2000;
        double sum = 0, raw = 0;
        cubic.pairs(s, all.data());  // all pairs at once: the same states as pair() one by one
        for (int j = 0; j < cubic.max_pairs(); ++j) {
            const tribodyn::hypoid::PairState p = cubic.pair(s, j);
            pairs_vs_pair = std::max({pairs_vs_pair, std::abs(all[j].load_share - p.load_share),
                                      std::abs(all[j].radius_x_m - p.radius_x_m) / p.radius_x_m,
                                      (all[j].sliding_direction - p.sliding_direction).norm()});
            sum += cubic.pair(s, j).load_share;
            raw += cubic.pair_table().at(0, s + j);
            linear_vs_cubic = std::max(linear_vs_cubic, std::abs(cubic.pair(s, j).load_share - linear.pair(s, j).load_share));
        }
        worst_sum = std::max(worst_sum, std::abs(sum - 1.0));
        worst_raw = std::max(worst_raw, std::abs(raw - 1.0));
    }
    EXPECT_LT(worst_sum, 1e-14);
    EXPECT_LT(pairs_vs_pair, 1e-15);           // rounding of the engagement only
    EXPECT_GT(worst_raw, 1e-8);                // there is something to correct ...
    EXPECT_LT(worst_raw, 1e-3);                // ... within the loader's tolerance
    EXPECT_LT(worst_raw, linear_vs_cubic);     // and below the difference the interpolation choice makes
    // Entering contact: the share rises from 0 with (nearly) zero slope, not the linear table's kink.
    const auto& t = cubic.pair_table();
    EXPECT_LT(std::abs(t.derivative(0, 1e-9)), 1e-6);
    EXPECT_GT(cubic.pair_table().derivative(0, 0.2), 0.1);
}

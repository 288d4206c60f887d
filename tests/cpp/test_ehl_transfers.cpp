// Multigrid transfers and deformation operators made without fields of the grid's size (issue 13, memory): each
// against the whole-field computation it replaced, which is the reference (bit for bit: the same sums in the same
// order), and the shared kernel table against the cell kernel itself.
#include <gtest/gtest.h>

#include <random>

#include "tribodyn/ehl/deformation.hpp"
#include "tribodyn/ehl/grid.hpp"
#include "tribodyn/ehl/multigrid.hpp"
#include "tribodyn/ehl/point_contact.hpp"
#include "tribodyn/ehl/reynolds.hpp"

using namespace tribodyn::ehl;

namespace {
/// Two levels of the benchmark contact (M 20, L 10) with a random pressure (a third of the nodes cavitated), the
/// film and coefficients of that pressure, and a random FAS right-hand side.
std::vector<Level> random_levels(const Scales& sc, const Fluid& fluid) {
    GridOptions g;
    g.levels = 2;
    g.coarse_intervals_x = 16;
    std::vector<Level> levels = build_levels(sc, g, DeformationMethod::Fft);
    std::mt19937 gen(3);
    std::uniform_real_distribution<double> u(-0.5, 1.0);
    for (Level& L : levels) {
        for (std::size_t k = 0; k < L.size(); ++k) {
            L.P[k] = std::max(u(gen), 0.0);
            L.f[k] = 0.1 * u(gen);
        }
        L.H00 = 0.5;
        update_film_and_coefficients(L, sc, fluid);
    }
    return levels;
}
}  // namespace

TEST(EhlTransfers, RestrictedResidualEqualsFullWeightingOfTheResidualField) {
    const PointContactInput in = input_from_moes(20.0, 10.0, 2.2e11, 0.01, 0.01, 0.04, 2e-8);
    const Scales sc = make_scales(in);
    std::vector<Level> levels = random_levels(sc, in.fluid);
    const Level &C = levels[0], &F = levels[1];
    for (int order : {1, 2}) {
        std::vector<double> r(F.size()), whole, by_rows;
        for (int j = 0; j < F.ny; ++j) residual_row(F, j, order, &r[F.idx(0, j)]);
        restrict_full_weighting(F, C, r, whole);
        restrict_residual(F, C, order, by_rows);
        EXPECT_EQ(whole, by_rows) << "wedge order " << order;
        double nonzero = 0.0;
        for (double v : by_rows) nonzero += v != 0.0;
        EXPECT_GT(nonzero, 0.5 * static_cast<double>(C.size()));  // the test sees real residuals
    }
}

TEST(EhlTransfers, AddedCorrectionEqualsProlongatedFieldAddedWherePressurised) {
    const PointContactInput in = input_from_moes(20.0, 10.0, 2.2e11, 0.01, 0.01, 0.04, 2e-8);
    const Scales sc = make_scales(in);
    std::vector<Level> levels = random_levels(sc, in.fluid);
    const Level& C = levels[0];
    Level& F = levels[1];
    std::mt19937 gen(5);
    std::uniform_real_distribution<double> u(-0.3, 0.3);
    std::vector<double> correction(C.size());
    for (double& v : correction) v = u(gen);
    std::vector<double> expected = F.P, field;
    prolongate(C, F, correction, field, false);
    for (std::size_t k = 0; k < F.size(); ++k)
        if (expected[k] > 0.0) expected[k] = std::max(expected[k] + field[k], 0.0);
    add_correction(C, F, correction);
    EXPECT_EQ(F.P, expected);
}

TEST(EhlTransfers, KernelValuesBeyondTheTableAreTheCellKernel) {
    // The operators tabulate K for the first rows only (Deformation::kNearRows); beyond, cell_influence itself.
    const double h = 0.05;
    FftDeformation f(40, 30, h, h);
    DirectDeformation d(40, 30, h, h);  // full table
    for (int dj : {0, 1, 3, 4, 7, 29})
        for (int di : {0, 2, 39}) {
            EXPECT_EQ(f.K(di, dj), cell_influence(di * h, dj * h, h, h)) << di << ", " << dj;
            EXPECT_EQ(f.K(-di, -dj), d.K(di, dj)) << di << ", " << dj;
        }
}

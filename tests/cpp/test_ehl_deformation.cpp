// Elastic deformation: DC-FFT (FFTW3) against the direct O(N^2) sum, its determinism, and the cell kernel against
// closed-form Hertz results.
// References: Johnson, "Contact Mechanics" (1985) eq. 3.25 (uniform pressure on a rectangle) and
// eq. 3.41 / 4.22 (Hertz pressure p0 sqrt(1 - r^2/a^2) on a circle gives the displacement
// u(r) = pi p0 (2a^2 - r^2) / (4 a E*) inside r <= a).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tribodyn/ehl/deformation.hpp"
#include "tribodyn/errors.hpp"

using namespace tribodyn::ehl;

namespace {
constexpr double kPi = 3.14159265358979323846;
}

TEST(EhlDeformation, CellKernelMatchesNumericalQuadrature) {
    // Far from the cell, the integral of 1/r tends to area / distance; at distance 5h within 0.5 %.
    const double h = 0.1;
    EXPECT_NEAR(cell_influence(5 * h, 0, h, h) / (h * h / (5 * h)), 1.0, 5e-3);
    // At the centre of a square: 4 h asinh(1) (closed form of the double integral).
    EXPECT_NEAR(cell_influence(0, 0, h, h), 4 * h * std::asinh(1.0), 1e-14);
    // Brute-force midpoint quadrature of an adjacent cell (400 x 400 points): agreement to 1e-5.
    double s = 0;
    const int n = 400;
    for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b) {
            const double x = h + (a + 0.5) / n * h - 0.5 * h, y = (b + 0.5) / n * h - 0.5 * h;
            s += 1.0 / std::hypot(x, y);
        }
    s *= (h / n) * (h / n);
    EXPECT_NEAR(cell_influence(h, 0, h, h) / s, 1.0, 1e-5);
}

TEST(EhlDeformation, FftEqualsDirectSum) {
    // DC-FFT is an exact evaluation of the same discrete convolution: equal to rounding.
    std::mt19937 gen(42);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    // Power-of-two and other sizes (FFTW: any nx, ny; 25 = 3 * 8 + 1, 23 - 1 = 2 * 11 padded to 24; 37 x 53:
    // 53 - 1 = 52 padded to 54; 100 x 150: transforms of 200 x 300, neither a power of two). Tolerance 1e-12 of
    // the largest deflection: both sums are exact in exact arithmetic, the FFT's rounding is ~1e-15 log N.
    for (auto [nx, ny] : {std::pair{17, 17}, std::pair{33, 21}, std::pair{17, 65}, std::pair{9, 10}, std::pair{25, 19},
                          std::pair{23, 31}, std::pair{2, 2}, std::pair{37, 53}, std::pair{100, 150}}) {
        std::vector<double> P(static_cast<std::size_t>(nx) * ny), W1, W2;
        for (double& p : P) p = u(gen);
        DirectDeformation d(nx, ny, 0.1, 0.1);
        FftDeformation f(nx, ny, 0.1, 0.1);
        d.apply(P, W1);
        f.apply(P, W2);
        double mx = 0, err = 0;
        for (std::size_t k = 0; k < P.size(); ++k) {
            mx = std::max(mx, std::abs(W1[k]));
            err = std::max(err, std::abs(W1[k] - W2[k]));
        }
        EXPECT_LT(err / mx, 1e-12) << nx << "x" << ny;
    }
}

namespace {
/// p = sqrt(1 - r^2) on the unit circle, E* = 1: u(r) = pi (2 - r^2) / 4 (Johnson eq. 3.41).
/// The kernel here is the integral of 1/r, so u = K * P / pi. Piecewise-constant cells: error O(h),
/// checked at 1 % on an n^2 grid covering [-1.5, 1.5]^2 (n odd: the centre is a node).
void expect_hertz_displacement(int n) {
    const double h = 3.0 / (n - 1);
    const int c = (n - 1) / 2;
    std::vector<double> P(n * n), W;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const double x = -1.5 + i * h, y = -1.5 + j * h, q = 1 - x * x - y * y;
            P[j * n + i] = q > 0 ? std::sqrt(q) : 0.0;
        }
    FftDeformation f(n, n, h, h);
    f.apply(P, W);
    for (int i : {c, c + c / 4, c + c / 2}) {
        const double r = std::abs(-1.5 + i * h);
        EXPECT_NEAR(W[c * n + i] / kPi / (kPi * (2 - r * r) / 4), 1.0, 0.01) << "n " << n << ", r " << r;
    }
}
}  // namespace

TEST(EhlDeformation, HertzPressureGivesHertzDisplacement) {
    expect_hertz_displacement(129);
    expect_hertz_displacement(97);  // 3 * 2^5 + 1: not a power of two plus one (FFTW sizes 192 x 192)
}

TEST(EhlDeformation, FftIsBitIdenticalRunToRunAndEqualToRoundingAcrossThreads) {
    // FFTW_ESTIMATE plans: no timing in the planner, so the same bits every run at a fixed thread count;
    // 1 and 2 FFTW threads may order the sums differently (equal to rounding, 1e-13 of the maximum).
    const int nx = 193, ny = 161;
    std::mt19937 gen(7);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<double> P(static_cast<std::size_t>(nx) * ny);
    for (double& p : P) p = u(gen);
    for (int threads : {1, 2}) {
        std::vector<double> first, again, other;
        FftDeformation(nx, ny, 0.05, 0.05, threads).apply(P, first);
        FftDeformation f(nx, ny, 0.05, 0.05, threads);
        f.apply(P, again);
        EXPECT_EQ(first, again) << threads << " threads: a second operator differs";
        f.apply(P, again);  // the work array reused
        EXPECT_EQ(first, again) << threads << " threads: a second call differs";
        FftDeformation(nx, ny, 0.05, 0.05, 3 - threads).apply(P, other);
        double mx = 0, err = 0;
        for (std::size_t k = 0; k < P.size(); ++k) {
            mx = std::max(mx, std::abs(first[k]));
            err = std::max(err, std::abs(first[k] - other[k]));
        }
        EXPECT_LT(err / mx, 1e-13);
    }
}

TEST(EhlDeformation, FftSizesAreTheFastSizesAtLeastTwiceTheGrid) {
    EXPECT_EQ(fft_friendly_size(1), 1u);
    EXPECT_EQ(fft_friendly_size(11), 12u);
    EXPECT_EQ(fft_friendly_size(97), 98u);   // 2 * 7^2
    EXPECT_EQ(fft_friendly_size(256), 256u);
    EXPECT_EQ(fft_friendly_size(1537), 1568u);  // 2^5 * 7^2
    FftDeformation f(97, 23, 0.1, 0.1);
    EXPECT_EQ(f.fft_nx(), 192u);
    EXPECT_EQ(f.fft_ny(), 48u);  // 2 * (2 * 11 -> 24)
}

TEST(EhlDeformation, RejectsBadGrid) {
    EXPECT_THROW(FftDeformation(1, 17, 0.1, 0.1), tribodyn::InputError);
    EXPECT_THROW(FftDeformation(17, 17, 0.1, 0.1, 0), tribodyn::InputError);  // threads
    EXPECT_THROW(DirectDeformation(1, 17, 0.1, 0.1), tribodyn::InputError);
}

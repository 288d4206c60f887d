// Greenwood-Tripp statistical integrals and asperity contact (planetary HEV paper eqs. 10, 12, 14, 15).
#include <gtest/gtest.h>

#include "input_error_message.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "tribodyn/errors.hpp"
#include "tribodyn/tribology/greenwood_tripp.hpp"

using namespace tribodyn::tribology;

namespace {
// Reference values of F_n(lambda) = int_lambda^inf (s-lambda)^n phi(s) ds computed with mpmath 1.3
// (30 significant digits, mp.quad split at 0, 1, 3, 10, inf; for lambda >= 10 on the substitution
// s = lambda + u^2 with the Gaussian factored out), rounded here to 17 digits.
struct Ref {
    double lambda, f52, f2;
};
constexpr Ref kRef[] = {
    {0.0, 0.61663421899684391, 0.5},
    {0.5, 0.24040157067407211, 0.20963926002533388},
    {1.0, 0.080562335570811469, 0.075339783343770753},
    {2.0, 0.0054237051974844139, 0.0057687267145199321},
    {3.0, 0.00017087299621442437, 0.00020343508048692374},
    {4.0, 2.3533810525876061e-6, 3.0902081034972542e-6},
    {6.0, 3.1429685319198841e-11, 4.8445767455118284e-11},
    {10.0, 7.5012440039247267e-26, 1.4529276957119808e-25},
};
}  // namespace

TEST(GreenwoodTripp, F52MatchesPublishedTable) {
    // shared/reference/formulas.md: F_5/2 = 0.61663, 0.08056, 0.00542 at lambda = 0, 1, 2 (5 decimals).
    // The table is rounded to 5 decimal places, so the tolerance is half a unit of the last digit
    // (5e-6 absolute); at lambda = 2 that is 1e-3 relative: the exact value is 0.0054237, and a 1e-4
    // relative match is checked against the exact reference below instead.
    EXPECT_NEAR(greenwood_tripp_F52(0.0), 0.61663, 5e-6);
    EXPECT_NEAR(greenwood_tripp_F52(1.0), 0.08056, 5e-6);
    EXPECT_NEAR(greenwood_tripp_F52(2.0), 0.00542, 5e-6);
}

TEST(GreenwoodTripp, F52MatchesHighPrecisionQuadrature) {
    // Exact values: mpmath (see kRef). Tolerance 1e-12 relative (measured: < 2e-15 for these points).
    for (const Ref& r : kRef) EXPECT_NEAR(greenwood_tripp_F52(r.lambda) / r.f52, 1.0, 1e-12) << "lambda = " << r.lambda;
    // F_5/2(0) = E[max(Z,0)^2.5] = 2^(5/4) Gamma(7/4) / (2 sqrt(pi)) exactly.
    EXPECT_NEAR(greenwood_tripp_F52(0.0), std::pow(2.0, 1.25) * std::tgamma(1.75) / (2.0 * std::sqrt(M_PI)), 1e-14);
    // Far tail: mpmath on the substitution gives 3.282961968135...e-201 at lambda = 30.
    EXPECT_NEAR(greenwood_tripp_F52(30.0) / 3.282961968135747e-201, 1.0, 1e-9);
}

TEST(GreenwoodTripp, F2MatchesQuadratureAndExact) {
    // F_2 (the table of ln F_2 on [-3, 10], the closed form (1 + l^2) Phi_c(l) - l phi(l) below, the
    // quadrature above) vs the general quadrature F_n(2, l) and mpmath. Tolerance 1e-11 relative (the
    // closed form loses ~ lambda^4 ulps to cancellation near lambda = 3, measured 5e-14 at 3; the table
    // ~1e-13).
    for (const Ref& r : kRef) {
        EXPECT_NEAR(greenwood_tripp_F2(r.lambda) / r.f2, 1.0, 1e-11) << "lambda = " << r.lambda;
        EXPECT_NEAR(greenwood_tripp_Fn(2.0, r.lambda) / r.f2, 1.0, 1e-12) << "lambda = " << r.lambda;
    }
    for (double l = -5.0; l <= 3.0; l += 0.125)
        EXPECT_NEAR(greenwood_tripp_F2(l), greenwood_tripp_Fn(2.0, l), 1e-13 * greenwood_tripp_F2(l)) << l;
    // Exact small orders: F_0 = Phi_c, F_1 = phi - l Phi_c (tolerance 1e-12 relative).
    for (double l : {0.0, 0.7, 2.0, 4.5}) {
        const double tail = 0.5 * std::erfc(l / std::sqrt(2.0));
        const double pdf = std::exp(-0.5 * l * l) / std::sqrt(2.0 * M_PI);
        EXPECT_NEAR(greenwood_tripp_Fn(0.0, l) / tail, 1.0, 1e-12) << l;
        EXPECT_NEAR(greenwood_tripp_Fn(1.0, l) / (pdf - l * tail), 1.0, 1e-10) << l;
    }
}

TEST(GreenwoodTripp, MonotonePositiveAndSmoothToZero) {
    // dF_n/dlambda = -n F_(n-1) < 0: strictly decreasing and positive on a fine grid, across the F_2
    // closed-form/quadrature switch at 3, and no cutoff at lambda = 3 (the paper's fits stop there).
    double prev52 = greenwood_tripp_F52(-2.0), prev2 = greenwood_tripp_F2(-2.0);
    for (double l = -2.0 + 0.01; l <= 25.0; l += 0.01) {
        const double f52 = greenwood_tripp_F52(l), f2 = greenwood_tripp_F2(l);
        ASSERT_GT(f52, 0.0) << l;
        ASSERT_GT(f2, 0.0) << l;
        ASSERT_LT(f52, prev52) << l;
        ASSERT_LT(f2, prev2) << l;
        prev52 = f52;
        prev2 = f2;
    }
    EXPECT_GT(greenwood_tripp_F52(3.2), 0.0);  // would be 0 with the paper's switch
    // Asymptotics: F_n(l) ~ Gamma(n+1) phi(l) / l^(n+1) as l -> inf; at l = 25 the next term is
    // -(n+1)(n+2)/(2 l^2) ~ 1.4 % for n = 5/2: tolerance 2 %.
    const double l = 25.0, pdf = std::exp(-0.5 * l * l) / std::sqrt(2.0 * M_PI);
    EXPECT_NEAR(greenwood_tripp_F52(l) / (std::tgamma(3.5) * pdf / std::pow(l, 3.5)), 1.0, 0.02);
    EXPECT_EQ(greenwood_tripp_F52(60.0), 0.0);  // underflow, not negative
}

TEST(GreenwoodTripp, PaperPolynomialFitsAreOnlyGoodBelowTwo) {
    // Documents why the exact integrals are used: eq. 11 at lambda = 3 gives 0.0920 (exact 0.000171)
    // and eq. 13 is -0.0272 at lambda = 2.5 (exact F_2 = 0.00120). On [0, 1.5] the fits are close to
    // the exact values (measured max |error| 0.00061 for eq. 11, 0.0027 for eq. 13): tolerance 0.004.
    auto eq11 = [](double x) {
        return -0.004 * std::pow(x, 5) + 0.057 * std::pow(x, 4) - 0.296 * std::pow(x, 3) + 0.784 * x * x - 1.078 * x + 0.617;
    };
    auto eq13 = [](double x) {
        return -0.002 * std::pow(x, 5) + 0.028 * std::pow(x, 4) - 0.173 * std::pow(x, 3) + 0.526 * x * x - 0.804 * x + 0.5;
    };
    EXPECT_NEAR(eq11(3.0), 0.092, 1e-9);
    EXPECT_LT(eq13(2.5), 0.0);
    EXPECT_GT(greenwood_tripp_F2(2.5), 0.0);
    for (double x = 0.0; x <= 1.5; x += 0.05) {
        EXPECT_NEAR(eq11(x), greenwood_tripp_F52(x), 4e-3) << x;
        EXPECT_NEAR(eq13(x), greenwood_tripp_F2(x), 4e-3) << x;
    }
}

TEST(GreenwoodTripp, AsperityLoadAreaAndBoundaryFrictionByHand) {
    // Table 2 roughness data: xi beta sigma = 0.055, sigma/beta = 1e-3; E' = 200e9/0.91 Pa (steel on
    // steel, nu = 0.3, with the factor 2); A = 1e-6 m^2; lambda = 1.
    // eq. 10: W_a = (16 sqrt2/15) pi 0.055^2 sqrt(1e-3) E' A F_5/2(1)
    //        = 4.73908 * 3.025e-3 * 0.0316228 * 2.19780e11 * 1e-6 * 0.0805623 = 8.02675 N
    // eq. 12: A_a = pi^2 0.055^2 A F_2(1) = 9.8696 * 3.025e-3 * 1e-6 * 0.0753398 = 2.24931e-9 m^2
    // eqs. 14-15: f_bo = tau0 A_a + eps W_a = 2.3e6 * 2.24931e-9 + 0.047 * 8.02675 = 0.005173 + 0.377257 N
    // Tolerance 1e-9 relative (same arithmetic).
    Roughness r;
    r.roughness_parameter = 0.055;
    r.sigma_over_beta = 1e-3;
    Lubricant lub;  // tau0 = 2.3 MPa, eps = 0.047
    const double Ep = 200e9 / 0.91, A = 1e-6;
    const double Wa = 16.0 * std::sqrt(2.0) / 15.0 * M_PI * 0.055 * 0.055 * std::sqrt(1e-3) * Ep * A * 0.080562335570811469;
    const double Aa = M_PI * M_PI * 0.055 * 0.055 * A * 0.075339783343770753;
    EXPECT_NEAR(Wa, 8.02675, 1e-5);  // the hand value above
    const AsperityContact c = greenwood_tripp_contact(r, lub, Ep, A, 1.0);
    EXPECT_NEAR(c.load_N / Wa, 1.0, 1e-9);
    EXPECT_NEAR(c.area_m2 / Aa, 1.0, 1e-9);
    EXPECT_NEAR(c.pressure_Pa / (Wa / Aa), 1.0, 1e-9);
    EXPECT_NEAR(c.limiting_shear_Pa / (2.3e6 + 0.047 * Wa / Aa), 1.0, 1e-9);
    EXPECT_NEAR(c.friction_N / (2.3e6 * Aa + 0.047 * Wa), 1.0, 1e-9);
    EXPECT_NEAR(asperity_load(r, Ep, A, 1.0), c.load_N, 0.0);
    EXPECT_NEAR(asperity_area(r, A, 1.0), c.area_m2, 0.0);
}

TEST(GreenwoodTripp, LargeLambdaCarriesNoLoadAndOptionalCutoff) {
    Roughness r;
    Lubricant lub;
    const double Ep = 200e9 / 0.91, A = 1e-6;
    // lambda = 8: W_a = 4.5e-4 E' A F_5/2(8), F_5/2(8) = 1.03e-17 (scipy quad) -> ~1e-15 N; lambda = 40: exactly 0.
    EXPECT_LT(asperity_load(r, Ep, A, 8.0), 1e-12);
    EXPECT_GT(asperity_load(r, Ep, A, 8.0), 0.0);
    const AsperityContact far = greenwood_tripp_contact(r, lub, Ep, A, 40.0);
    EXPECT_EQ(far.load_N, 0.0);
    EXPECT_EQ(far.area_m2, 0.0);
    EXPECT_EQ(far.pressure_Pa, 0.0);  // no 0/0
    EXPECT_EQ(far.friction_N, 0.0);
    // Explicit paper-like cutoff at 3 (documented option only).
    EXPECT_GT(asperity_load(r, Ep, A, 3.1), 0.0);
    EXPECT_EQ(asperity_load(r, Ep, A, 3.1, 3.0), 0.0);
    EXPECT_EQ(asperity_area(r, A, 3.1, 3.0), 0.0);
    EXPECT_GT(asperity_area(r, A, 2.9, 3.0), 0.0);
}

TEST(GreenwoodTripp, BadInputNamesTheArgument) {
    auto message = [](auto&& f) { return input_error_message(f); };
    EXPECT_NE(message([] { greenwood_tripp_F52(std::nan("")); }).find("lambda"), std::string::npos);
    EXPECT_NE(message([] { greenwood_tripp_F2(INFINITY); }).find("lambda"), std::string::npos);
    EXPECT_NE(message([] { greenwood_tripp_Fn(-1.0, 0.0); }).find("'n'"), std::string::npos);
    Roughness r;
    EXPECT_NE(message([&] { asperity_load(r, -1.0, 1e-6, 1.0); }).find("reduced_modulus_Pa"), std::string::npos);
    EXPECT_NE(message([&] { asperity_area(r, -1e-6, 1.0); }).find("apparent_area_m2"), std::string::npos);
    r.roughness_parameter = 0.0;
    EXPECT_NE(message([&] { asperity_area(r, 1e-6, 1.0); }).find("roughness_parameter"), std::string::npos);
}

TEST(GreenwoodTripp, TablesMatchTheQuadratureEverywhere) {
    // The tabulated F_5/2 and F_2 (quintic Hermite in ln F, h = 1/32 on [-3, 10]) against the quadrature
    // they were built from, at 13 001 points including the nodes, the midpoints and both ends of the table:
    // 1e-12 relative (the error bound h^6/46080 max|g^(6)| is ~1e-13), continuous where they meet the
    // quadrature (F_5/2) or the closed form (F_2 below -3). The joint lookup gives the same values.
    double worst52 = 0, worst2 = 0;
    for (int k = 0; k <= 13000; ++k) {
        const double l = -3.0 + 13.0 * k / 13000 + (k % 7) * 1e-4;
        if (l > 10.0) continue;
        worst52 = std::max(worst52, std::abs(greenwood_tripp_F52(l) / greenwood_tripp_Fn(2.5, l) - 1.0));
        worst2 = std::max(worst2, std::abs(greenwood_tripp_F2(l) / greenwood_tripp_Fn(2.0, l) - 1.0));
        const GreenwoodTrippIntegrals both = greenwood_tripp_F52_F2(l);
        ASSERT_EQ(both.f52, greenwood_tripp_F52(l)) << l;
        ASSERT_EQ(both.f2, greenwood_tripp_F2(l)) << l;
    }
    EXPECT_LT(worst52, 1e-12);
    EXPECT_LT(worst2, 1e-12);
    for (double l : {-3.0, 10.0})
        for (double e : {-1e-9, 1e-9}) {
            EXPECT_NEAR(greenwood_tripp_F52(l + e) / greenwood_tripp_Fn(2.5, l + e), 1.0, 1e-12) << l + e;
            EXPECT_NEAR(greenwood_tripp_F2(l + e) / greenwood_tripp_Fn(2.0, l + e), 1.0, 1e-12) << l + e;
            EXPECT_EQ(greenwood_tripp_F52_F2(l + e).f2, greenwood_tripp_F2(l + e)) << l + e;
        }
}

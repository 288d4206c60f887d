#include "tribodyn/tribology/greenwood_tripp.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <vector>

#include "tribodyn/errors.hpp"

namespace tribodyn::tribology {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kNodes = 16;   // Gauss-Legendre points per panel
constexpr int kPanels = 4;   // uniform panels on [0, u_max] (64 points: ~1e-15 relative, see the tests)
constexpr double kDecay = 60.0;  // integrate until the Gaussian factor has fallen by e^-60

struct GaussLegendre {
    std::array<double, kNodes> x{};  // nodes on [-1, 1]
    std::array<double, kNodes> w{};
    GaussLegendre() {
        // Newton iteration on P_n from the Chebyshev-like initial guess (Numerical Recipes' gauleg idea,
        // written from the recurrence (k+1) P_{k+1} = (2k+1) x P_k - k P_{k-1}).
        const int n = kNodes;
        for (int i = 0; i < (n + 1) / 2; ++i) {
            double z = std::cos(kPi * (i + 0.75) / (n + 0.5));
            double dp = 0.0;
            for (int it = 0; it < 100; ++it) {
                double p0 = 1.0, p1 = 0.0;
                for (int k = 0; k < n; ++k) {
                    const double p2 = p1;
                    p1 = p0;
                    p0 = ((2.0 * k + 1.0) * z * p1 - k * p2) / (k + 1.0);
                }
                dp = n * (z * p0 - p1) / (z * z - 1.0);
                const double dz = p0 / dp;
                z -= dz;
                if (std::abs(dz) < 1e-16) break;
            }
            x[i] = -z;
            x[n - 1 - i] = z;
            w[i] = w[n - 1 - i] = 2.0 / ((1.0 - z * z) * dp * dp);
        }
    }
};

const GaussLegendre& gauss_legendre() {
    static const GaussLegendre gl;
    return gl;
}

double normal_pdf(double s) { return std::exp(-0.5 * s * s) / std::sqrt(2.0 * kPi); }

// integral_0^inf 2 u^(2n+1) phi(lambda + u^2) du  (= F_n(lambda), s = lambda + u^2).
double fn_quadrature(double n, double lambda) {
    const double lp = lambda > 0.0 ? lambda : 0.0;
    const double t_max = -lambda + std::sqrt(lp * lp + 2.0 * kDecay);
    const double u_max = std::sqrt(t_max);
    const double h = u_max / kPanels;
    const GaussLegendre& gl = gauss_legendre();
    const double p = 2.0 * n + 1.0;
    // u^(2n+1) by repeated multiplication when 2n+1 is a small integer (n = 2, 5/2: std::pow would
    // dominate the cost), std::pow otherwise.
    const int ip = static_cast<int>(p);
    const bool integer_power = p == static_cast<double>(ip) && ip <= 16;
    double sum = 0.0;
    for (int k = 0; k < kPanels; ++k) {
        const double mid = (k + 0.5) * h;
        double panel = 0.0;
        for (int i = 0; i < kNodes; ++i) {
            const double u = mid + 0.5 * h * gl.x[i];
            double up = 1.0;
            if (integer_power) {
                for (int j = 0; j < ip; ++j) up *= u;
            } else {
                up = std::pow(u, p);
            }
            const double s = lambda + u * u;
            panel += gl.w[i] * up * std::exp(-0.5 * s * s);
        }
        sum += panel;
    }
    return h * sum / std::sqrt(2.0 * kPi);
}

// F_n on [kTableLo, kTableHi] (n = 5/2 and 2) from tables of g = ln F_n and its first two derivatives
// (g' = F'/F, g'' = F''/F - g'^2 with F' = -n F_(n-1), F'' = n (n-1) F_(n-2), all by the quadrature above),
// interpolated by quintic Hermite polynomials: error <= h^6/46080 max|g^(6)|, below 1e-13 relative at
// h = 1/32 (the tests compare them with the quadrature on a dense grid). Why: the line and point contacts
// evaluate F_5/2 and F_2 at every quadrature node and right-hand side; the quadrature's 64 exponentials
// were ~45 % of the planetary sweep's time, F_2's closed form (erfc and exp, the quadrature beyond
// lambda = 3) another ~9 % (benchmarks/planetary/results.md); a table needs one exponential.
constexpr double kTableLo = -3.0, kTableHi = 10.0, kTableStep = 1.0 / 32;

struct FnTable {
    std::vector<double> g, g1, g2;  // ln F and its derivatives times h, h^2 (per interval unit)
    explicit FnTable(double n) {
        const int count = static_cast<int>(std::lround((kTableHi - kTableLo) / kTableStep)) + 1;
        for (int i = 0; i < count; ++i) {
            const double l = kTableLo + i * kTableStep;
            const double f = fn_quadrature(n, l), d1 = -n * fn_quadrature(n - 1, l) / f;
            const double d2 = n * (n - 1) * fn_quadrature(n - 2, l) / f - d1 * d1;
            g.push_back(std::log(f));
            g1.push_back(d1 * kTableStep);
            g2.push_back(d2 * kTableStep * kTableStep);
        }
    }
};

// The quintic Hermite basis at one lambda of the table range, shared by the F_5/2 and F_2 tables.
struct HermiteBasis {
    size_t i;
    double h0, h1, h2, h3, h4, h5;
    explicit HermiteBasis(double lambda, size_t size) {
        const double x = (lambda - kTableLo) / kTableStep;
        i = std::min(static_cast<size_t>(x), size - 2);
        const double t = x - static_cast<double>(i), t2 = t * t, t3 = t2 * t, t4 = t3 * t, t5 = t4 * t;
        h0 = 1 - 10 * t3 + 15 * t4 - 6 * t5, h5 = 1 - h0;
        h1 = t - 6 * t3 + 8 * t4 - 3 * t5, h4 = -4 * t3 + 7 * t4 - 3 * t5;
        h2 = 0.5 * (t2 - 3 * t3 + 3 * t4 - t5), h3 = 0.5 * (t3 - 2 * t4 + t5);
    }
    double operator()(const FnTable& f) const {
        return std::exp(h0 * f.g[i] + h1 * f.g1[i] + h2 * f.g2[i] + h3 * f.g2[i + 1] + h4 * f.g1[i + 1] +
                        h5 * f.g[i + 1]);
    }
};

const FnTable& f52_table() {
    static const FnTable t(2.5);
    return t;
}
const FnTable& f2_table() {
    static const FnTable t(2.0);
    return t;
}
bool in_table(double lambda) { return lambda >= kTableLo && lambda <= kTableHi; }

// F_2 outside the table: closed form below it, quadrature above (no cancellation there).
double f2_untabulated(double lambda) {
    if (lambda <= 3.0) {
        const double tail = 0.5 * std::erfc(lambda / std::sqrt(2.0));
        return (1.0 + lambda * lambda) * tail - lambda * normal_pdf(lambda);
    }
    return fn_quadrature(2.0, lambda);
}

void require_lambda(double lambda, const char* fn) {
    if (!std::isfinite(lambda)) {
        std::ostringstream os;
        os << fn << ": argument 'lambda' = " << lambda << " must be finite (film parameter h/sigma)";
        throw InputError(os.str());
    }
}

}  // namespace

double greenwood_tripp_Fn(double n, double lambda) {
    if (!(std::isfinite(n) && n >= 0.0)) {
        std::ostringstream os;
        os << "greenwood_tripp_Fn: argument 'n' = " << n << " must be finite and >= 0";
        throw InputError(os.str());
    }
    require_lambda(lambda, "greenwood_tripp_Fn");
    return fn_quadrature(n, lambda);
}

double greenwood_tripp_F2(double lambda) {
    require_lambda(lambda, "greenwood_tripp_F2");
    if (!in_table(lambda)) return f2_untabulated(lambda);
    const FnTable& t = f2_table();
    return HermiteBasis(lambda, t.g.size())(t);
}

double greenwood_tripp_F52(double lambda) {
    require_lambda(lambda, "greenwood_tripp_F52");
    if (!in_table(lambda)) return fn_quadrature(2.5, lambda);
    const FnTable& t = f52_table();
    return HermiteBasis(lambda, t.g.size())(t);
}

GreenwoodTrippIntegrals greenwood_tripp_F52_F2(double lambda) {
    require_lambda(lambda, "greenwood_tripp_F52_F2");
    if (!in_table(lambda)) return {fn_quadrature(2.5, lambda), f2_untabulated(lambda)};
    const FnTable &t52 = f52_table(), &t2 = f2_table();
    const HermiteBasis basis(lambda, t52.g.size());
    return {basis(t52), basis(t2)};
}

namespace {
[[noreturn]] void fail(const char* fn, const char* name, double v, const char* expected) {
    std::ostringstream os;
    os << fn << ": " << name << " = " << v << " " << expected;
    throw InputError(os.str());
}
void require_area(double apparent_area_m2, const char* fn) {
    if (!(std::isfinite(apparent_area_m2) && apparent_area_m2 >= 0.0))
        fail(fn, "argument 'apparent_area_m2'", apparent_area_m2, "must be finite and >= 0 [m^2]");
}
void require_roughness(const Roughness& r, const char* fn) {
    if (!(std::isfinite(r.roughness_parameter) && r.roughness_parameter > 0.0))
        fail(fn, "Roughness.roughness_parameter (xi*beta*sigma)", r.roughness_parameter, "must be > 0 (0.03-0.07 for steel)");
    if (!(std::isfinite(r.sigma_over_beta) && r.sigma_over_beta > 0.0))
        fail(fn, "Roughness.sigma_over_beta", r.sigma_over_beta, "must be > 0 (1e-4 - 1e-2)");
}
void require_modulus(double reduced_modulus_Pa, const char* fn) {
    if (!(std::isfinite(reduced_modulus_Pa) && reduced_modulus_Pa > 0.0))
        fail(fn, "argument 'reduced_modulus_Pa'", reduced_modulus_Pa, "must be > 0 [Pa]");
}
// The constant factors of eqs. 10 (times E') and 12.
double load_factor(const Roughness& r, double reduced_modulus_Pa) {
    return 16.0 * std::sqrt(2.0) / 15.0 * kPi * r.roughness_parameter * r.roughness_parameter *
           std::sqrt(r.sigma_over_beta) * reduced_modulus_Pa;
}
double area_factor(const Roughness& r) { return kPi * kPi * r.roughness_parameter * r.roughness_parameter; }
}  // namespace

double asperity_load(const Roughness& r, double reduced_modulus_Pa, double apparent_area_m2, double lambda,
                     double lambda_cutoff) {
    const char* fn = "asperity_load";
    require_area(apparent_area_m2, fn);
    require_roughness(r, fn);
    require_lambda(lambda, fn);
    require_modulus(reduced_modulus_Pa, fn);
    if (lambda > lambda_cutoff) return 0.0;
    return load_factor(r, reduced_modulus_Pa) * apparent_area_m2 * greenwood_tripp_F52(lambda);
}

double asperity_area(const Roughness& r, double apparent_area_m2, double lambda, double lambda_cutoff) {
    const char* fn = "asperity_area";
    require_area(apparent_area_m2, fn);
    require_roughness(r, fn);
    require_lambda(lambda, fn);
    if (lambda > lambda_cutoff) return 0.0;
    return area_factor(r) * apparent_area_m2 * greenwood_tripp_F2(lambda);
}

GreenwoodTripp::GreenwoodTripp(const Roughness& r, const Lubricant& lub, double reduced_modulus_Pa,
                               double lambda_cutoff)
    : tau0_(lub.eyring_stress_Pa), epsilon_(lub.pressure_shear_coefficient), cutoff_(lambda_cutoff) {
    const char* fn = "GreenwoodTripp";
    require_roughness(r, fn);
    require_modulus(reduced_modulus_Pa, fn);
    if (std::isnan(lambda_cutoff)) fail(fn, "lambda_cutoff", lambda_cutoff, "must not be NaN (+inf for no cutoff)");
    load_ = load_factor(r, reduced_modulus_Pa);
    area_ = area_factor(r);
}

AsperityContact GreenwoodTripp::contact(double apparent_area_m2, double lambda) const {
    // The checks' failing branches are out of line: a comparison each on the way through.
    if (!(std::isfinite(apparent_area_m2) && apparent_area_m2 >= 0.0)) require_area(apparent_area_m2, "GreenwoodTripp::contact");
    if (!std::isfinite(lambda)) require_lambda(lambda, "GreenwoodTripp::contact");
    AsperityContact c;
    if (!(lambda > cutoff_)) {
        const GreenwoodTrippIntegrals f = greenwood_tripp_F52_F2(lambda);
        c.load_N = load_ * apparent_area_m2 * f.f52;
        c.area_m2 = area_ * apparent_area_m2 * f.f2;
    }
    c.pressure_Pa = c.area_m2 > 0.0 ? c.load_N / c.area_m2 : 0.0;
    c.limiting_shear_Pa = tau0_ + epsilon_ * c.pressure_Pa;
    c.friction_N = tau0_ * c.area_m2 + epsilon_ * c.load_N;
    return c;
}

AsperityContact greenwood_tripp_contact(const Roughness& r, const Lubricant& lub, double reduced_modulus_Pa,
                                        double apparent_area_m2, double lambda, double lambda_cutoff) {
    require_area(apparent_area_m2, "greenwood_tripp_contact");
    return GreenwoodTripp(r, lub, reduced_modulus_Pa, lambda_cutoff).contact(apparent_area_m2, lambda);
}

}  // namespace tribodyn::tribology

// x-line relaxation of the Reynolds equation (see line_relaxation.hpp).
#include "tribodyn/ehl/line_relaxation.hpp"

#include <algorithm>
#include <cmath>

#include "tribodyn/ehl/reynolds.hpp"
#include "tribodyn/errors.hpp"

namespace tribodyn::ehl {

bool solve_banded(int n, int lower, int upper, std::vector<double>& band, std::vector<double>& rhs) {
    const int w = 2 * lower + upper + 1, reach = lower + upper;
    auto at = [&](int i, int j) -> double& { return band[static_cast<std::size_t>(i) * w + (j - i + lower)]; };
    for (int k = 0; k < n; ++k) {
        const int last_row = std::min(n - 1, k + lower), last_col = std::min(n - 1, k + reach);
        int p = k;
        for (int i = k + 1; i <= last_row; ++i)
            if (std::abs(at(i, k)) > std::abs(at(p, k))) p = i;
        if (at(p, k) == 0.0) return false;
        if (p != k) {
            for (int j = k; j <= last_col; ++j) std::swap(at(k, j), at(p, j));
            std::swap(rhs[k], rhs[p]);
        }
        const double inv = 1.0 / at(k, k);
        for (int i = k + 1; i <= last_row; ++i) {
            const double l = at(i, k) * inv;
            if (l == 0.0) continue;
            for (int j = k + 1; j <= last_col; ++j) at(i, j) -= l * at(k, j);
            rhs[i] -= l * rhs[k];
        }
    }
    for (int k = n - 1; k >= 0; --k) {
        double s = rhs[k];
        for (int j = k + 1; j <= std::min(n - 1, k + reach); ++j) s -= at(k, j) * rhs[j];
        rhs[k] = s / at(k, k);
    }
    return true;
}

namespace {

/// Film response along the line of a unit change at offset 0: G(n) = sum over the change pattern of
/// K(n - a, b), for the undistributed (Gauss-Seidel) and the distributed (Jacobi) pattern, n in [-m, m].
struct LineKernels {
    int m = 0;
    std::vector<double> gs, jac;
    double g(bool distributed, int n) const {
        return std::abs(n) > m ? 0.0 : (distributed ? jac : gs)[static_cast<std::size_t>(n + m)];
    }
};

LineKernels line_kernels(const Level& L, int m) {
    LineKernels k;
    k.m = m;
    k.gs.resize(2 * m + 1);
    k.jac.resize(2 * m + 1);
    const Deformation& d = *L.deform;
    for (int n = -m; n <= m; ++n) {
        k.gs[n + m] = d.K(n, 0);
        k.jac[n + m] = d.K(n, 0) - 0.25 * (d.K(n - 1, 0) + d.K(n + 1, 0)) - 0.5 * d.K(n, 1);
    }
    return k;
}

/// Pressure change pattern weight at offset (a, b) of a unit change: 1 at the node; distributed: -1/4 at
/// the four neighbours.
inline double pattern(bool distributed, int a, int b) {
    if (a == 0 && b == 0) return 1.0;
    return distributed && std::abs(a) + std::abs(b) == 1 ? -0.25 : 0.0;
}

}  // namespace

int relax_x_lines(Level& L, const Scales& sc, const Fluid& fluid, const SolverOptions& opt) {
    if (opt.line_kernel_band < 2 || opt.line_kernel_band > 64)
        throw InputError("SolverOptions.line_kernel_band = " + std::to_string(opt.line_kernel_band) + ": expected 2..64");
    if (!(opt.line_omega_gauss_seidel > 0 && opt.line_omega_gauss_seidel <= 1.5) || !(opt.line_omega_jacobi > 0 && opt.line_omega_jacobi <= 1.0))
        throw InputError("SolverOptions.line_omega_gauss_seidel / line_omega_jacobi: expected (0, 1.5] and (0, 1]");
    const int nx = L.nx, ny = L.ny, order = opt.wedge_order, B = opt.line_kernel_band;
    const int n = nx - 2;                 // unknowns of a line: i = 1 .. nx-2
    const int lower = B + 2, upper = B;   // the upwind wedge reaches two columns further back
    const int w = 2 * lower + upper + 1;
    const double kap = sc.kappa, ih = 1.0 / L.h, ih2 = ih * ih;
    const LineKernels G = line_kernels(L, B + 3);
    std::vector<double> band(static_cast<std::size_t>(n) * w), rhs(n), r(n), A(n);
    std::vector<char> dist(n), frozen(n);
    std::vector<double> dP(static_cast<std::size_t>(3) * nx);  // actual changes on rows j-1, j, j+1
    int n_jac = 0;
    for (int j = 1; j < ny - 1; ++j) {
        // Residuals, the node type (same coefficient ratio as the point scheme) and frozen cavitated nodes.
        bool any = false;
        for (int q = 0; q < n; ++q) {
            const int i = q + 1;
            const std::size_t k = L.idx(i, j);
            double ew, ee, es, en;
            face_coefficients(L, k, ew, ee, es, en);
            A[q] = (ew + ee + es + en) * ih2;
            r[q] = ehl::rhs(L, k) - reynolds_operator(L, i, j, order);
            double c0, c1, c2;
            wedge_weights(i, order, c0, c1, c2);
            const double b_gs = kap * ((c0 * L.rho[k] * L.K00 + c1 * L.rho[k - 1] * L.K10 +
                                        (c2 != 0.0 ? c2 * L.rho[k - 2] * L.K20 : 0.0)) * L.wedge_factor * ih +
                                       L.squeeze * L.rho[k] * L.K00);
            dist[q] = A[q] < opt.switch_ratio * b_gs;
            // A node at P = 0 whose own (point) update would be negative stays cavitated.
            frozen[q] = L.P[k] <= 0.0 && r[q] / (-(A[q] + b_gs)) <= 0.0;
            any = any || !frozen[q];
        }
        if (!any) continue;
        // Line system: row q = d(L_i)/d(change of column m) for |i - m| within the band.
        std::fill(band.begin(), band.end(), 0.0);
        auto at = [&](int row, int col) -> double& { return band[static_cast<std::size_t>(row) * w + (col - row + lower)]; };
        for (int q = 0; q < n; ++q) {
            const int i = q + 1;
            if (frozen[q]) {
                at(q, q) = 1.0;
                rhs[q] = 0.0;
                continue;
            }
            const std::size_t k = L.idx(i, j);
            double ew, ee, es, en;
            face_coefficients(L, k, ew, ee, es, en);
            double c0, c1, c2;
            wedge_weights(i, order, c0, c1, c2);
            const double rho0 = L.rho[k], rho1 = L.rho[k - 1], rho2 = c2 != 0.0 ? L.rho[k - 2] : 0.0;
            const double wf = L.wedge_factor * ih;
            for (int mq = std::max(0, q - lower); mq <= std::min(n - 1, q + upper); ++mq) {
                if (frozen[mq]) continue;
                const bool dm = dist[mq];
                const int a = i - (mq + 1);  // offset of this node from the change's column
                const double pois = (ew * pattern(dm, a - 1, 0) + ee * pattern(dm, a + 1, 0) + es * pattern(dm, a, -1) +
                                     en * pattern(dm, a, 1) - (ew + ee + es + en) * pattern(dm, a, 0)) * ih2;
                const double wedge = kap * (wf * (c0 * rho0 * G.g(dm, a) + c1 * rho1 * G.g(dm, a - 1) + c2 * rho2 * G.g(dm, a - 2)) +
                                            L.squeeze * rho0 * G.g(dm, a));
                at(q, mq) = pois - wedge;
            }
            rhs[q] = r[q];
        }
        if (!solve_banded(n, lower, upper, band, rhs)) continue;  // singular line (e.g. all coefficients zero): skip it
        // Apply the changes (relaxed; pattern for distributed nodes), projecting P >= 0.
        std::fill(dP.begin(), dP.end(), 0.0);
        for (int q = 0; q < n; ++q) {
            if (frozen[q] || rhs[q] == 0.0) continue;
            const int i = q + 1;
            const double d = (dist[q] ? opt.line_omega_jacobi : opt.line_omega_gauss_seidel) * rhs[q];
            if (dist[q]) {
                ++n_jac;
                for (int b = -1; b <= 1; ++b)
                    for (int a = -1; a <= 1; ++a) {
                        const double wgt = pattern(true, a, b);
                        if (wgt != 0.0) dP[static_cast<std::size_t>(b + 1) * nx + i + a] += wgt * d;
                    }
            } else {
                dP[static_cast<std::size_t>(nx) + i] += d;
            }
        }
        for (int b = -1; b <= 1; ++b) {
            const int jj = j + b;
            if (jj <= 0 || jj >= ny - 1) {
                for (int i = 0; i < nx; ++i) dP[static_cast<std::size_t>(b + 1) * nx + i] = 0.0;
                continue;
            }
            for (int i = 0; i < nx; ++i) {
                double& d = dP[static_cast<std::size_t>(b + 1) * nx + i];
                if (d == 0.0) continue;
                if (i == 0 || i == nx - 1) { d = 0.0; continue; }
                const std::size_t k = L.idx(i, jj);
                const double pn = std::max(0.0, L.P[k] + d);
                d = pn - L.P[k];
                L.P[k] = pn;
            }
        }
        // Local film update on the rows still to be solved and their upwind neighbours (j .. j+2), within
        // the band; the full film follows after the sweep.
        for (int b = -1; b <= 1; ++b)
            for (int ip = 1; ip < nx - 1; ++ip) {
                const double d = dP[static_cast<std::size_t>(b + 1) * nx + ip];
                if (d == 0.0) continue;
                const int jp = j + b;
                for (int jj = std::max(j, 1); jj <= std::min(j + 2, ny - 2); ++jj)
                    for (int i = std::max(0, ip - B); i <= std::min(nx - 1, ip + B); ++i)
                        L.H[L.idx(i, jj)] += kap * L.deform->K(i - ip, jj - jp) * d;
            }
    }
    update_film_and_coefficients(L, sc, fluid);
    return n_jac;
}

}  // namespace tribodyn::ehl

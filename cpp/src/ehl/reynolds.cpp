// Reynolds equation: discretisation, residual and relaxation (see reynolds.hpp).
#include "tribodyn/ehl/reynolds.hpp"

#include <algorithm>
#include <cmath>

#include "tribodyn/ehl/line_relaxation.hpp"

namespace tribodyn::ehl {
namespace {

inline double poiseuille_sum(const Level& L, int i, int j, double& A) {
    const std::size_t k = L.idx(i, j);
    double ew, ee, es, en;
    face_coefficients(L, k, ew, ee, es, en);
    const double ih2 = 1.0 / (L.h * L.h);
    A = (ew + ee + es + en) * ih2;
    const double p = L.P[k];
    return (ew * (L.P[k - 1] - p) + ee * (L.P[k + 1] - p) + es * (L.P[k - L.nx] - p) + en * (L.P[k + L.nx] - p)) * ih2;
}

inline double wedge(const Level& L, int i, int j, int order) {
    double c0, c1, c2;
    wedge_weights(i, order, c0, c1, c2);
    const std::size_t k = L.idx(i, j);
    double w = c0 * L.rho[k] * L.H[k] + c1 * L.rho[k - 1] * L.H[k - 1];
    if (c2 != 0.0) w += c2 * L.rho[k - 2] * L.H[k - 2];
    return L.wedge_factor * w / L.h + L.squeeze * L.rho[k] * L.H[k];
}

}  // namespace

double wedge_term(const Level& L, int i, int j, int order) { return wedge(L, i, j, order); }

void update_coefficients(Level& L, const Scales& sc, const Fluid& fluid) {
    const double ph = sc.hertz_pressure_Pa;
    const double inv_lambda = 1.0 / sc.lambda;
    const IsothermalRheology rh(fluid);
    const bool store_eta = !L.eta.empty();  // empty: not kept (isothermal solves, Level::eta)
    for (std::size_t k = 0; k < L.size(); ++k) {
        const double p = ph * L.P[k];
        double eta = 1.0;
        if (p > 0.0) {
            L.rho[k] = rh.density_ratio(p);
            eta = rh.viscosity_ratio(p);
        } else {
            L.rho[k] = 1.0;
        }
        if (store_eta) L.eta[k] = eta;
        const double Hc = std::max(L.H[k], 0.0);
        L.eps[k] = L.rho[k] * Hc * Hc * Hc / eta * inv_lambda;
    }
    if (!L.eps_factor.empty())
        for (std::size_t k = 0; k < L.size(); ++k) {
            L.eps[k] *= L.eps_factor[k] * factor_pressure_term(L, k);
            L.rho[k] *= L.rho_factor[k];
        }
}

void update_film_and_coefficients(Level& L, const Scales& sc, const Fluid& fluid) {
    // W = K P is computed into H, then H = H00 + Hgeo + kappa W in place (no field for W).
    if (L.Pa.empty()) {
        L.deform->apply(L.P, L.H);
    } else {  // the solids deform under fluid and asperity pressure together
        thread_local std::vector<double> total;
        total.resize(L.size());
        for (std::size_t k = 0; k < L.size(); ++k) total[k] = L.P[k] + L.Pa[k];
        L.deform->apply(total, L.H);
    }
    for (std::size_t k = 0; k < L.size(); ++k) L.H[k] = L.H00 + L.Hgeo[k] + sc.kappa * L.H[k];
    update_coefficients(L, sc, fluid);
}

double reynolds_operator(const Level& L, int i, int j, int wedge_order) {
    double A;
    return poiseuille_sum(L, i, j, A) - wedge(L, i, j, wedge_order);
}

void residual_row(const Level& L, int j, int wedge_order, double* r) {
    std::fill(r, r + L.nx, 0.0);
    if (j <= 0 || j >= L.ny - 1) return;
    for (int i = 1; i < L.nx - 1; ++i) {
        const std::size_t k = L.idx(i, j);
        if (L.P[k] <= 0.0) continue;
        r[i] = rhs(L, k) - reynolds_operator(L, i, j, wedge_order);
    }
}

double residual_norm(const Level& L, int wedge_order, double kappa) {
    double s = 0.0;
    std::size_t n = 0;
    for (int j = 1; j < L.ny - 1; ++j)
        for (int i = 1; i < L.nx - 1; ++i) {
            const std::size_t k = L.idx(i, j);
            double A;
            const double r = rhs(L, k) - (poiseuille_sum(L, i, j, A) - wedge(L, i, j, wedge_order));
            // Natural residual of the complementarity problem P >= 0: the residual of the projected Newton
            // step, D (P - max(0, P + r / D)) with D the Gauss-Seidel diagonal magnitude. It is r where the
            // step keeps P > 0, D P where it would cross zero, 0 at cavitated nodes the step keeps at zero.
            double c0, c1, c2;
            wedge_weights(i, wedge_order, c0, c1, c2);
            const double D = A + std::abs(kappa * c0 * L.rho[k] * L.K00 * L.wedge_factor / L.h) + 1e-300;
            const double p = L.P[k];
            const double rn = D * (std::max(0.0, p - r / D) - p);
            if (rn == 0.0 && p <= 0.0) continue;
            s += rn * rn;
            ++n;
        }
    return n ? std::sqrt(s / static_cast<double>(n)) : 0.0;
}

int relax(Level& L, const Scales& sc, const Fluid& fluid, const SolverOptions& opt) {
    if (opt.relaxation == RelaxationScheme::XLine) return relax_x_lines(L, sc, fluid, opt);
    const int nx = L.nx, ny = L.ny, order = opt.wedge_order;
    const double kap = sc.kappa, ih = 1.0 / L.h;
    // Distributive Jacobi changes of three rows (row r in slot r % 3): a row's new P needs the changes of its
    // own and its two neighbour rows, so it is made once the next row is relaxed. The same P as when all changes
    // were stored and applied after the sweep (the relaxation of row j reads P of rows j-1..j+1 only, and the
    // pending rows are j-1 and j), without two fields of the grid's size per sweep.
    const std::size_t snx = static_cast<std::size_t>(nx);
    std::vector<double> dj(3 * snx, 0.0);
    std::vector<char> is_jac(3 * snx, 0);
    int row_jac[3] = {0, 0, 0};
    int n_jac = 0;
    auto slot = [](int row) { return row % 3; };
    auto clear_row = [&](int row) {
        const int s = slot(row);
        if (row_jac[s] == 0) return;
        std::fill_n(dj.begin() + static_cast<std::ptrdiff_t>(s * snx), snx, 0.0);
        std::fill_n(is_jac.begin() + static_cast<std::ptrdiff_t>(s * snx), snx, 0);
        row_jac[s] = 0;
    };
    auto apply_row = [&](int m) {  // in place: each new P reads only its own old value and the changes
        if (row_jac[slot(m - 1)] + row_jac[slot(m)] + row_jac[slot(m + 1)] == 0) return;
        const double* dn = &dj[slot(m - 1) * snx];
        const double* mid = &dj[slot(m) * snx];
        const double* up = &dj[slot(m + 1) * snx];
        const char* jm = &is_jac[slot(m) * snx];
        for (int i = 1; i < nx - 1; ++i) {
            const std::size_t k = L.idx(i, m);
            const double spread = 0.25 * (mid[i - 1] + mid[i + 1] + dn[i] + up[i]);
            if (jm[i] || spread != 0.0) L.P[k] = std::max(0.0, L.P[k] + mid[i] - spread);
        }
    };
    // Local film update after a Gauss-Seidel change (exact within the stencil; H is recomputed
    // globally at the end of the sweep).
    auto local_film = [&](int i, int j, double d) {
        for (int b = -1; b <= 1; ++b) {
            const int jj = j + b;
            if (jj < 0 || jj >= ny) continue;
            for (int a = -2; a <= 2; ++a) {
                const int ii = i + a;
                if (ii < 0 || ii >= nx) continue;
                L.H[L.idx(ii, jj)] += kap * L.Kloc[b + 1][a + 2] * d;
            }
        }
    };
    for (int j = 1; j < ny - 1; ++j) {
        clear_row(j);
        double* djr = &dj[slot(j) * snx];
        char* jr = &is_jac[slot(j) * snx];
        for (int i = 1; i < nx - 1; ++i) {
            const std::size_t k = L.idx(i, j);
            double A;
            const double pois = poiseuille_sum(L, i, j, A);
            const double r = rhs(L, k) - (pois - wedge(L, i, j, order));
            double c0, c1, c2;
            wedge_weights(i, order, c0, c1, c2);
            const double rho0 = L.rho[k], rho1 = L.rho[k - 1], rho2 = c2 != 0.0 ? L.rho[k - 2] : 0.0;
            const double wf = L.wedge_factor * ih, sq = L.squeeze;
            const double b_gs = kap * ((c0 * rho0 * L.K00 + c1 * rho1 * L.K10 + c2 * rho2 * L.K20) * wf + sq * rho0 * L.K00);
            if (A >= opt.switch_ratio * b_gs) {
                const double d = opt.omega_gauss_seidel * r / (-(A + b_gs));
                const double pn = std::max(0.0, L.P[k] + d);
                const double dd = pn - L.P[k];
                L.P[k] = pn;
                if (dd != 0.0) local_film(i, j, dd);
            } else {
                const double b_j =
                    kap * (wf * (c0 * rho0 * (L.K00 - L.K10) + c1 * rho1 * (L.K10 - 0.25 * (L.K00 + L.K20 + 2.0 * L.K11)) +
                                 c2 * rho2 * (L.K20 - 0.25 * (L.K10 + L.K30 + 2.0 * L.K21))) +
                           sq * rho0 * (L.K00 - L.K10));
                double d = opt.omega_jacobi * r / (-(1.25 * A + b_j));
                if (L.P[k] + d < 0.0) d = -L.P[k];
                djr[i] = d;
                jr[i] = 1;
                ++row_jac[slot(j)];
                ++n_jac;
            }
        }
        if (j >= 2) apply_row(j - 1);
    }
    if (ny >= 3) {
        clear_row(ny - 1);  // the boundary row: no changes
        apply_row(ny - 2);
    }
    update_film_and_coefficients(L, sc, fluid);
    return n_jac;
}

}  // namespace tribodyn::ehl

// Thermal, non-Newtonian generalized Reynolds coefficients and the film / solid energy balance.
#include "tribodyn/ehl/thermal.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "tribodyn/ehl/parallel_rows.hpp"
#include "tribodyn/errors.hpp"

namespace tribodyn::ehl {
namespace {

/// Viscosity [Pa s] and density (in rho0) at the nz film points: what the cross-film integrals of one node
/// share whatever the pressure gradient (the flux control and the factor slopes call them repeatedly).
struct FilmLayers {
    std::vector<double> eta, inv_eta, rho;
    void at(double p, const double* T, int nz, const Fluid& f) {
        eta.resize(nz);
        inv_eta.resize(nz);
        rho.resize(nz);
        viscosity_ratios(f, p, T, nz, eta.data());
        for (int k = 0; k < nz; ++k) {
            eta[k] *= f.viscosity_Pa_s;
            inv_eta[k] = 1.0 / eta[k];
            rho[k] = density_ratio(f, p, T[k]);
        }
    }
};

/// cross_film on prepared layers. tau1_guess (finite): the Newton start of the Ree-Eyring surface stress (a
/// neighbouring solve's); else the Eyring Couette estimate with the mean viscosity.
CrossFilm cross_film_layers(const FilmLayers& L, double h, double px, int nz, double u1, double u2, const Fluid& f,
                            bool eyring, double* u_out, double* heat_out, double tau1_guess = NAN) {
    thread_local std::vector<double> etas, A, B;
    etas.assign(L.eta.begin(), L.eta.end());
    A.resize(nz);
    B.resize(nz);
    const std::vector<double>& eta = L.eta;
    const std::vector<double>& rho = L.rho;
    const double dz = h / (nz - 1);
    double F0 = 0, F1 = 0, tau1 = 0;
    const double tau0 = f.eyring_stress_Pa;
    if (eyring) {
        // Shear stress tau(z) = tau1 + px z; the surface speed difference fixes tau1:
        // g(tau1) = int (tau0/eta) sinh(tau/tau0) dz - (u2 - u1) = 0, monotone increasing in tau1.
        // Safeguarded Newton on a bracket kept inside sinh's range. sinh and cosh from one expm1 (e = expm1(|x|):
        // sinh = e (1 + 1/(e + 1)) / 2, cosh = 1 + e (1 - 1/(e + 1)) / 2; no cancellation at small x, no
        // overflow up to the clip).
        const double lim = 600.0 * tau0;
        auto g = [&](double t1, double& dg) {
            double v = 0.0;
            dg = 0.0;
            for (int k = 0; k < nz; ++k) {
                const double x = std::clamp((t1 + px * k * dz) / tau0, -650.0, 650.0);
                const double w = (k == 0 || k == nz - 1) ? 0.5 * dz : dz;
                const double e = std::expm1(std::abs(x)), r = 1.0 / (e + 1.0);
                const double sh = std::copysign(0.5 * e * (1.0 + r), x), ch = 1.0 + 0.5 * e * (1.0 - r);
                v += w * tau0 * L.inv_eta[k] * sh;
                dg += w * L.inv_eta[k] * ch;
            }
            return v - (u2 - u1);
        };
        double lo = -lim - std::abs(px) * h, hi = lim + std::abs(px) * h;
        double t = tau1_guess;
        if (!(std::isfinite(t) && t > lo && t < hi)) {
            // Start from the Eyring Couette estimate with the mean viscosity.
            double etam = 0.0;
            for (int k = 0; k < nz; ++k) etam += eta[k] / nz;
            t = tau0 * std::asinh(etam * (u2 - u1) / (h * tau0)) - 0.5 * px * h;
        }
        for (int it = 0; it < 100; ++it) {
            double dg;
            const double v = g(t, dg);
            if (std::abs(v) <= 1e-12 * (std::abs(u1) + std::abs(u2) + 1e-30)) break;
            if (v > 0) hi = t; else lo = t;
            double tn = t - v / dg;
            if (!(tn > lo && tn < hi) || !std::isfinite(tn)) tn = 0.5 * (lo + hi);
            if (std::abs(tn - t) <= 1e-10 * (std::abs(t) + tau0) || hi - lo <= 1e-12 * tau0) {
                t = tn;
                break;
            }
            t = tn;
        }
        tau1 = t;
        for (int k = 0; k < nz; ++k) {
            const double x = std::clamp((tau1 + px * k * dz) / tau0, -650.0, 650.0);
            etas[k] = std::abs(x) < 1e-8 ? eta[k] : eta[k] * x / std::sinh(x);
        }
    }
    // Cumulative integrals with 1/eta* linear between the points (exact for constant eta*).
    A[0] = B[0] = 0.0;
    for (int k = 1; k < nz; ++k) {
        const double z0 = (k - 1) * dz, z1 = k * dz, f0 = 1.0 / etas[k - 1], f1 = 1.0 / etas[k];
        A[k] = A[k - 1] + 0.5 * dz * (f0 + f1);
        B[k] = B[k - 1] + dz * (z0 * (2.0 * f0 + f1) + z1 * (f0 + 2.0 * f1)) / 6.0;
    }
    F0 = A[nz - 1];
    F1 = B[nz - 1];
    if (!eyring) tau1 = ((u2 - u1) - px * F1) / F0;
    // Composite Simpson (nz odd): exact for the quadratic B of a uniform film, so the Newtonian
    // isothermal limit reproduces rho h^3 / (12 eta) and rho h u_m exactly.
    double R0 = 0, RA = 0, RB = 0;
    for (int k = 0; k < nz; ++k) {
        const double w = (k == 0 || k == nz - 1) ? 1.0 : (k % 2 ? 4.0 : 2.0);
        R0 += w * rho[k];
        RA += w * rho[k] * A[k];
        RB += w * rho[k] * B[k];
    }
    R0 *= dz / 3.0;
    RA *= dz / 3.0;
    RB *= dz / 3.0;
    if (u_out)
        for (int k = 0; k < nz; ++k) {
            u_out[k] = u1 + A[k] * (u2 - u1) / F0 + px * (B[k] - F1 * A[k] / F0);
            const double tau = tau1 + px * k * dz;
            heat_out[k] = tau * tau / etas[k];
        }
    CrossFilm c;
    c.eps = F1 * RA / F0 - RB;
    c.couette = R0 * u1 + (u2 - u1) * RA / F0;
    c.tau1 = tau1;
    return c;
}

}  // namespace

CrossFilm cross_film(double p, double h, double px, const double* T, int nz, double u1, double u2, const Fluid& f,
                     bool eyring, double* u_out, double* heat_out) {
    thread_local FilmLayers layers;
    layers.at(p, T, nz, f);
    return cross_film_layers(layers, h, px, nz, u1, u2, f, eyring, u_out, heat_out);
}

namespace {
/// Poiseuille coefficient rho h^3 / (12 eta) of the isothermal Newtonian film [m^3/(Pa s)], rho in rho0.
double isothermal_poiseuille(const Fluid& f, double p, double h) {
    return density_ratio(f, p, f.temperature_K) * h * h * h / (12.0 * f.viscosity_Pa_s * viscosity_ratio(f, p, f.temperature_K));
}
}  // namespace

void moving_source_temperature(const double* q, int nx, double dx, double u, const tribology::Solid& s, double* rise) {
    const double c = 1.0 / std::sqrt(3.14159265358979323846 * s.density_kg_m3 * s.heat_capacity_J_kgK * s.conductivity_W_mK * u);
    // Exact integral of (x_i - x')^-1/2 over the cell [x_m - dx/2, x_m + dx/2] (clipped at x_i): it depends
    // on i - m only, so it is tabulated once per call (the sum is then a plain convolution).
    thread_local std::vector<double> kernel;
    kernel.resize(nx);
    for (int d = 0; d < nx; ++d) {
        const double hi = d * dx + 0.5 * dx;
        const double lo = std::max(d * dx - 0.5 * dx, 0.0);
        kernel[d] = 2.0 * (std::sqrt(hi) - std::sqrt(lo));
    }
    for (int i = 0; i < nx; ++i) {
        double sum = 0.0;
        for (int m = 0; m <= i; ++m) sum += q[m] * kernel[i - m];
        rise[i] = c * sum;
    }
}

void update_generalized_factors(Level& L, const Scales& sc, const Fluid& f, double u1, double u2,
                                const ThermalInput& th, ThermalState& st, double relaxation) {
    const int nz = th.points_across_film, nx = L.nx, ny = L.ny;
    const std::size_t n = L.size();
    if (st.nz != nz || st.T.size() != n * nz) {
        st.nz = nz;
        st.T.assign(n * nz, f.temperature_K);
        st.surface_1_K.assign(n, f.temperature_K);
        st.surface_2_K.assign(n, f.temperature_K);
        st.mid_K.assign(n, f.temperature_K);
    }
    st.traction_Pa.assign(n, 0.0);
    st.dissipation_W_m2.assign(n, 0.0);
    const bool first = L.eps_factor.size() != n;  // the first update takes the full step (then limited as below)
    if (first) {
        L.eps_factor.assign(n, 1.0);
        L.rho_factor.assign(n, 1.0);
        L.eps_factor_slope.assign(n, 0.0);
        L.factor_P.assign(n, 0.0);
    }
    const double ph = sc.hertz_pressure_Pa, hs = sc.film_scale_m(), dx = L.h * sc.length_m;
    const double um = 0.5 * (u1 + u2);
    for_each_row(0, ny, th.threads, [&](int j, int) {  // the nodes are independent
        thread_local std::vector<double> u, heat;
        thread_local FilmLayers layers, layers_p2;
        u.resize(nz);
        heat.resize(nz);
        for (int i = 0; i < nx; ++i) {
            const std::size_t k = L.idx(i, j);
            const double h = std::max(L.H[k], 1e-6) * hs;
            const double p = std::max(L.P[k], 0.0) * ph;
            const double px = (i > 0 && i < nx - 1) ? (L.P[k + 1] - L.P[k - 1]) * ph / (2.0 * dx) : 0.0;
            layers.at(p, &st.T[k * nz], nz, f);
            const CrossFilm c = cross_film_layers(layers, h, px, nz, u1, u2, f, th.non_newtonian, u.data(), heat.data());
            const double rho_iso = density_ratio(f, p, f.temperature_K);
            const double eps_iso = isothermal_poiseuille(f, p, h);
            const double ef = c.eps / eps_iso, rf = c.couette / (h * um) / rho_iso;
            // Under-relaxation in log space, ln f <- ln f + w (ln f_new - ln f). The Ree-Eyring Poiseuille flux
            // q = eps(px) px grows like sinh(px h / 2 tau0): with the local flux exponent n = d ln q / d ln px,
            // the frozen-factor iteration at a fixed flux (the exit spike, where the pressure gradient adjusts
            // to carry the flow) maps ln f with slope 1 - w n, so w = 1/2 diverged in period 2 once n > 4
            // (measured: factor 1e3-1e4 at the spike). w = min(relaxation, 1/n) keeps that slope in [0, 1).
            double w = first ? 1.0 : relaxation;
            if (th.non_newtonian && px != 0.0) {
                constexpr double step = 1e-2;
                const CrossFilm c2 = cross_film_layers(layers, h, px * (1.0 + step), nz, u1, u2, f, true, nullptr, nullptr,
                                                       c.tau1 - 0.5 * step * px * h);
                const double exponent = 1.0 + std::log(c2.eps / c.eps) / std::log1p(step);
                if (exponent * w > 1.0) w = 1.0 / exponent;
            }
            // The factor at the current P as the cycles saw it (linearized about the P of its last update).
            const double held = L.eps_factor[k] * factor_pressure_term(L, k);
            L.eps_factor[k] = held * std::pow(ef / held, w);
            L.factor_P[k] = L.P[k];
            // Pressure sensitivity d ln f / dP (P = p / p_h), held with f during the cycles (reynolds.cpp):
            // f multiplies the isothermal coefficient, which falls like 1/eta(p), while the Ree-Eyring one
            // (eta* ~ tau / gamma_dot in the sliding Hertz zone) hardly depends on the viscosity. A frozen f
            // thus carried an error exp(alpha dp): measured ln f off by 1.7 after 3 cycles near the outlet at
            // SRR 1, 2 m/s. With the slope, SRR 1 at 10 m/s converges in 4 outer iterations instead of 12.
            L.eps_factor_slope[k] = 0.0;
            if (th.non_newtonian && p > 0.0) {
                constexpr double dP = 1e-3;
                const double p2 = p + dP * ph;
                layers_p2.at(p2, &st.T[k * nz], nz, f);
                const CrossFilm c2 = cross_film_layers(layers_p2, h, px, nz, u1, u2, f, true, nullptr, nullptr, c.tau1);
                L.eps_factor_slope[k] = std::log(c2.eps / isothermal_poiseuille(f, p2, h) / ef) / dP;
            }
            L.rho_factor[k] *= std::pow(rf / L.rho_factor[k], w);
            st.traction_Pa[k] = c.tau1 + 0.5 * px * h;
            double q = 0;
            for (int z = 1; z < nz; ++z) q += 0.5 * (heat[z - 1] + heat[z]) * h / (nz - 1);
            st.dissipation_W_m2[k] = q;
        }
    });
}

namespace {
/// Flow across the film at every node of row j, in finite-volume form on the mapped coordinate zeta = z/h:
/// node z is a layer of width w_z = dzeta (dzeta/2 at the walls) carrying the x mass flux m = rho u h per
/// unit zeta (rho in units of rho0) with face values M_(i+1/2) = (m_i + m_(i+1))/2; the vertical mass flux
/// rho h omega through the face between layers z and z+1 (`vertical[i * nz + z]`, omega = Dzeta/Dt) follows
/// from continuity and vanishes on both walls. The x-divergence of a row's flux does not vanish in total
/// where the flow turns sideways (the y-flux is not resolved in the energy equation): that part
/// (`side_source`, mass per unit area and time entering from the sides, rho0 m/s) is spread uniformly in zeta.
struct RowFlow {
    std::vector<double> u, heat, rho, m, vertical, side_source, h, px, p;  // [i * nz + z] or [i]
};

double layer_width(int z, int nz) { return (z == 0 || z == nz - 1 ? 0.5 : 1.0) / (nz - 1); }

/// The pressure gradient whose Poiseuille flux eps(px) px equals the pressure solution's, eps_used px0 (the
/// flux control of row_flow), with the cross-film velocities and heat at it in u_out, heat_out. Newtonian:
/// eps does not depend on px, so px0 eps_used / eps(px0) is exact. Ree-Eyring: the flux grows like
/// sinh(px h / 2 tau0), so that single step, taken where the temperature had fallen since the factors were
/// made, overshot the flux exponentially and its heat with it (thermal Ree-Eyring at 10 m/s, SRR 0.5-1.5:
/// temperatures diverging at the exit constriction, docs/ehl.md); solved here by Newton on ln(flux) against
/// ln(px), the slope from the last two iterates (>= 1: the flux grows at least linearly), bracketed, to 1e-4.
/// `layers` are the node's (FilmLayers::at), `tau1` the surface stress at px0 (the Newton start of the first
/// cross-film solve; each later one starts from the last, shifted by the change of px h / 2).
double flux_controlled_gradient(const FilmLayers& layers, double h, double px0, double eps0, double eps_used, double tau1,
                                int nz, double u1, double u2, const Fluid& f, bool eyring, double* u_out, double* heat_out) {
    double ls = std::log(eps_used / eps0);  // px = exp(ls) px0; the Newtonian answer, the start for Ree-Eyring
    if (!eyring || px0 == 0.0) {
        cross_film_layers(layers, h, std::exp(ls) * px0, nz, u1, u2, f, eyring, u_out, heat_out);
        return std::exp(ls) * px0;
    }
    double px_last = px0;
    auto solve = [&](double px) {
        const CrossFilm c = cross_film_layers(layers, h, px, nz, u1, u2, f, true, u_out, heat_out, tau1 - 0.5 * (px - px_last) * h);
        tau1 = c.tau1;
        px_last = px;
        return c;
    };
    const double target = std::log(eps_used);  // ln(flux / px0) wanted: ln(eps(exp(ls) px0)) + ls
    double ls_prev = 0.0, g_prev = std::log(eps0) - target;  // the state at ls = 0 (px0)
    double lo = g_prev > 0.0 ? -INFINITY : 0.0, hi = g_prev > 0.0 ? 0.0 : INFINITY;  // bracket of ls
    for (int it = 0; it < 20; ++it) {
        const double e = solve(std::exp(ls) * px0).eps;
        const double g = std::log(e) + ls - target;
        if (!(e > 0.0) || std::abs(g) < 1e-4) break;
        (g > 0.0 ? hi : lo) = ls;
        const double slope = std::max(ls != ls_prev ? (g - g_prev) / (ls - ls_prev) : 1.0, 1.0);
        double next = ls - g / slope;
        if (!(next > lo && next < hi)) next = std::isfinite(lo) && std::isfinite(hi) ? 0.5 * (lo + hi) : ls - g;
        ls_prev = ls;
        g_prev = g;
        ls = next;
        if (it == 19) solve(std::exp(ls) * px0);
    }
    return std::exp(ls) * px0;
}

void row_flow(const Level& L, const Scales& sc, const Fluid& f, double u1, double u2, bool eyring, const ThermalState& st,
              int j, RowFlow& r) {
    const int nz = st.nz, nx = L.nx;
    const double ph = sc.hertz_pressure_Pa, hs = sc.film_scale_m(), dx = L.h * sc.length_m;
    r.u.resize(nx * nz);
    r.heat.resize(nx * nz);
    r.rho.resize(nx * nz);
    r.m.resize(nx * nz);
    r.vertical.assign(nx * nz, 0.0);
    r.side_source.assign(nx, 0.0);
    r.h.resize(nx);
    r.px.resize(nx);
    r.p.resize(nx);
    thread_local FilmLayers layers;
    for (int i = 0; i < nx; ++i) {
        const std::size_t k = L.idx(i, j);
        r.h[i] = std::max(L.H[k], 1e-6) * hs;
        const double p = std::max(L.P[k], 0.0) * ph;
        r.p[i] = p;
        r.px[i] = (i > 0 && i < nx - 1) ? (L.P[k + 1] - L.P[k - 1]) * ph / (2.0 * dx) : 0.0;
        layers.at(p, &st.T[k * nz], nz, f);
        const CrossFilm c = cross_film_layers(layers, r.h[i], r.px[i], nz, u1, u2, f, eyring, &r.u[i * nz], &r.heat[i * nz]);
        // Flux control: the pressure solution fixes the Poiseuille flux eps_used px (eps_used from the factors
        // it was solved with), not px itself. Holding px while the temperature lowers the viscosity would
        // raise the flow and its heat without bound (measured: 230 m/s at the exit constriction), so px is
        // rescaled to keep that flux (one fixed-point step; exact for a Newtonian film). At convergence of
        // the outer iteration eps_used = eps and px is unchanged. Also for Ree-Eyring (one step; eps there
        // depends on px too): without it, sliding in a long ellipse (Ry/Rx 5, 300 N, 5 m/s, SRR 0.5) ran
        // away at the exit constriction (> 2000 K; SRR 0.2 still does); the circular SRR 0.5 film moves by 4e-4.
        if (c.eps > 0.0 && L.eps_factor.size() == L.size()) {
            const double used = L.eps_factor[k] * isothermal_poiseuille(f, p, r.h[i]);
            r.px[i] = flux_controlled_gradient(layers, r.h[i], r.px[i], c.eps, used, c.tau1, nz, u1, u2, f, eyring,
                                               &r.u[i * nz], &r.heat[i * nz]);
        }
        for (int z = 0; z < nz; ++z) {
            r.rho[i * nz + z] = layers.rho[z];
            r.m[i * nz + z] = r.rho[i * nz + z] * r.u[i * nz + z] * r.h[i];
        }
    }
    for (int i = 1; i < nx - 1; ++i) {
        double total = 0.0;
        for (int z = 0; z < nz; ++z) total += layer_width(z, nz) * (r.m[(i + 1) * nz + z] - r.m[(i - 1) * nz + z]) / (2.0 * dx);
        r.side_source[i] = total;
        double w = 0.0;
        for (int z = 0; z < nz - 1; ++z) {
            w -= layer_width(z, nz) * ((r.m[(i + 1) * nz + z] - r.m[(i - 1) * nz + z]) / (2.0 * dx) - total);
            r.vertical[i * nz + z] = w;
        }
    }
}

/// -d ln rho / dT of the Dowson-Higginson density with thermal expansion [1/K].
double thermal_expansivity(const Fluid& f, double T) {
    return f.compressible ? f.thermal_expansion_per_K / (1.0 - f.thermal_expansion_per_K * (T - f.temperature_K)) : 0.0;
}

/// Pressure change along the path of the fluid at film point z of node i, Dp/Dt [Pa/s], with the upwind
/// stencil of the convection (the pressure step a particle sees entering the cell): a central dp/dx at the
/// exit spike, where the pressure falls by ~1 GPa over a cell or two, cooled the film below 140 K.
double pressure_rate(const RowFlow& r, int nz, int i, int z, double dx) {
    const double mw = 0.5 * (r.m[(i - 1) * nz + z] + r.m[i * nz + z]);
    const double me = 0.5 * (r.m[i * nz + z] + r.m[(i + 1) * nz + z]);
    return (std::max(mw, 0.0) * (r.p[i] - r.p[i - 1]) + std::max(-me, 0.0) * (r.p[i] - r.p[i + 1])) /
           (r.rho[i * nz + z] * r.h[i] * dx);
}

/// Heat flux from the film into the solid at wall z = zw (0: solid 1, nz - 1: solid 2) at node i of row j
/// [W/m^2]: the energy balance of the wall half-layer (width dz/2, at the surface temperature) -- conduction
/// from the neighbouring film point plus what the half-layer generates and receives by convection. A plain
/// one-sided gradient left out the half-layer's heat, about half of the Poiseuille heat of the inlet at
/// nz = 7 (it peaks at the walls).
double wall_flux(const Level& L, const Fluid& f, const RowFlow& r, const ThermalState& st, int i, int j, int zw, double dx) {
    const int nz = st.nz;
    const int zn = zw == 0 ? 1 : nz - 2;  // film point next to the wall
    const double* T = &st.T[L.idx(i, j) * nz];
    const double h = r.h[i], dz = h / (nz - 1), rc0 = f.density_kg_m3 * f.heat_capacity_J_kgK;
    const double mw = 0.5 * (r.m[(i - 1) * nz + zw] + r.m[i * nz + zw]);
    const double me = 0.5 * (r.m[i * nz + zw] + r.m[(i + 1) * nz + zw]);
    const double Tw = st.T[L.idx(i - 1, j) * nz + zw], Te = st.T[L.idx(i + 1, j) * nz + zw];
    const double conv_x = rc0 / (h * dx) * (std::max(mw, 0.0) * (Tw - T[zw]) + std::max(-me, 0.0) * (Te - T[zw]));
    const double comp = thermal_expansivity(f, T[zw]) * T[zw] * pressure_rate(r, nz, i, zw, dx);
    const double V = zw == 0 ? -r.vertical[i * nz] : r.vertical[i * nz + nz - 2];  // towards the wall
    const double stored = st.time_coefficient_per_s > 0.0  // heat taken up by the half layer (transient)
                              ? rc0 * r.rho[i * nz + zw] * st.time_coefficient_per_s * (T[zw] - st.T_history_K[L.idx(i, j) * nz + zw])
                              : 0.0;
    return f.conductivity_W_mK * (T[zn] - T[zw]) / dz + 0.5 * dz * (r.heat[i * nz + zw] + comp + conv_x - stored) +
           rc0 * std::max(V, 0.0) * (T[zn] - T[zw]);
}

/// -d(wall_flux)/d(T at the wall) [W/(m^2 K)]: conduction, the half layer's inflow and the vertical inflow.
double wall_flux_slope(const Fluid& f, const RowFlow& r, int nz, int i, int zw, double dx) {
    const double h = r.h[i], dz = h / (nz - 1), rc0 = f.density_kg_m3 * f.heat_capacity_J_kgK;
    const double mw = 0.5 * (r.m[(i - 1) * nz + zw] + r.m[i * nz + zw]);
    const double me = 0.5 * (r.m[i * nz + zw] + r.m[(i + 1) * nz + zw]);
    const double V = zw == 0 ? -r.vertical[i * nz] : r.vertical[i * nz + nz - 2];
    return f.conductivity_W_mK / dz + 0.5 * dz * rc0 / (h * dx) * (std::max(mw, 0.0) + std::max(-me, 0.0)) +
           rc0 * std::max(V, 0.0);
}

/// -d ln(column shear heat) / dT [1/K] at node i of row r under a uniform shift of the column's temperatures,
/// at the row's pressure gradient (>= 0): the slope of the energy equation's source linearization.
double column_heat_slope(const RowFlow& r, int i, int nz, const Fluid& f, double u1, double u2, bool eyring,
                         const double* T) {
    constexpr double kShiftK = 1.0;
    thread_local FilmLayers shifted;
    thread_local std::vector<double> Ts, us, heat;
    Ts.resize(nz);
    us.resize(nz);
    heat.resize(nz);
    for (int z = 0; z < nz; ++z) Ts[z] = T[z] + kShiftK;
    shifted.at(r.p[i], Ts.data(), nz, f);
    cross_film_layers(shifted, r.h[i], r.px[i], nz, u1, u2, f, eyring, us.data(), heat.data());
    double q0 = 0.0, q1 = 0.0;
    for (int z = 0; z < nz; ++z) {
        q0 += layer_width(z, nz) * r.heat[i * nz + z];
        q1 += layer_width(z, nz) * heat[z];
    }
    return q0 > 0.0 && q1 > 0.0 ? std::max(-std::log(q1 / q0) / kShiftK, 0.0) : 0.0;
}
}  // namespace

double update_temperature(const Level& L, const Scales& sc, const Fluid& f, double u1, double u2, const ThermalInput& th,
                          ThermalState& st, double relaxation) {
    if (!(u1 > 0.0 && u2 > 0.0))
        throw InputError("thermal EHL: speed_1_m_s and speed_2_m_s must both be > 0 (both solids move through the contact; "
                         "the fast-moving heat source model is used for their surface temperatures)");
    const int nz = st.nz, nx = L.nx, ny = L.ny;
    const double dx = L.h * sc.length_m;
    const double T0 = f.temperature_K, kf = f.conductivity_W_mK, dzeta = 1.0 / (nz - 1);
    const double rc0 = f.density_kg_m3 * f.heat_capacity_J_kgK;
    // Rows are independent (the convection runs along x, the side flow enters as a source): on th.threads
    // threads with per-thread scratch, the same result for any thread count.
    struct Scratch {
        RowFlow r;
        std::vector<double> a, b, c, d, q1, q2, r1, r2, g1, g2, Tnew, slopes;
        double max_change = 0.0;
    };
    std::vector<Scratch> scratch(static_cast<std::size_t>(std::max(th.threads, 1)));
    for (Scratch& w : scratch) {
        w.a.resize(nz), w.b.resize(nz), w.c.resize(nz), w.d.resize(nz), w.Tnew.resize(nz);
        w.q1.resize(nx), w.q2.resize(nx), w.r1.resize(nx), w.r2.resize(nx);
        w.g1.assign(nx, 0.0), w.g2.assign(nx, 0.0), w.slopes.assign(nx, 0.0);
    }
    for_each_row(1, ny - 1, th.threads, [&](int j, int t) {
        Scratch& w = scratch[static_cast<std::size_t>(t)];
        RowFlow& r = w.r;
        std::vector<double>&a = w.a, &b = w.b, &c = w.c, &d = w.d, &q1 = w.q1, &q2 = w.q2, &r1 = w.r1, &r2 = w.r2,
        &g1 = w.g1, &g2 = w.g2, &Tnew = w.Tnew, &slopes = w.slopes;
        double& max_change = w.max_change;
        for (int outer = 0; outer < 3; ++outer) {
            row_flow(L, sc, f, u1, u2, th.non_newtonian, st, j, r);
            // Symmetric Gauss-Seidel in x: forward passes carry the entrained flow, backward ones the reverse
            // flow of the inlet (one-directional marching moved that information one cell per pass).
            const bool forward = outer % 2 == 0;
            for (int n = 1; n < nx - 1; ++n) {
                const int i = forward ? n : nx - 1 - n;
                const std::size_t k = L.idx(i, j);
                const double h = r.h[i];
                double* T = &st.T[k * nz];
                const double dz = h / (nz - 1), cz = kf / (dz * dz);
                T[0] = st.surface_1_K[k];
                T[nz - 1] = st.surface_2_K[k];
                // The slope of the first pass serves the call's three (it changes slowly; one cross-film solve per
                // node and call instead of per pass: the timing case of bench_ehl_thermal_eyring.cpp 2.9 -> 2.5 s
                // CPU, the same result).
                if (outer == 0) slopes[i] = column_heat_slope(r, i, nz, f, u1, u2, th.non_newtonian, T);
                const double slope = slopes[i];
                // rho c [u dT/dx|zeta + omega dT/dzeta] = k d2T/dz2 + tau gamma_dot + T D_T Dp/Dt. Convection in the
                // conservative upwind form (face flux times the upwind-minus-local temperature, i.e. the flux
                // divergence less T times the discrete continuity), so that the enthalpy balance closes; the
                // compressive term (D_T = -d ln rho/dT) is implicit where it cools.
                for (int z = 1; z < nz - 1; ++z) {
                    const double mw = 0.5 * (r.m[(i - 1) * nz + z] + r.m[i * nz + z]);
                    const double me = 0.5 * (r.m[i * nz + z] + r.m[(i + 1) * nz + z]);
                    const double cx = rc0 / (h * dx), cv = rc0 / (h * dzeta);
                    const double in_w = cx * std::max(mw, 0.0), in_e = cx * std::max(-me, 0.0);
                    const double in_b = cv * std::max(r.vertical[i * nz + z - 1], 0.0), in_t = cv * std::max(-r.vertical[i * nz + z], 0.0);
                    const double comp = thermal_expansivity(f, T[z]) * pressure_rate(r, nz, i, z, dx);
                    a[z] = -cz - in_b;
                    c[z] = -cz - in_t;
                    b[z] = 2.0 * cz + in_w + in_e + in_b + in_t + std::max(-comp, 0.0);
                    // Shear heat linearized in T (Patankar's source linearization S = S* - s S* (T - T*), slope
                    // <= 0; s = column_heat_slope): the heat falls steeply as the film warms (Roelands viscosity;
                    // Eyring stress tau0 ln(2 eta gamma_dot / tau0), Newtonian below tau0), and the lagged heat
                    // overshot (measured: 20 m/s, SRR 1.5, 65 x 57: from the isothermal heat the first pass reached
                    // 4100 K, the converged film peaks at +284 K). At convergence T = T*: the lagged scheme's solution.
                    const double sp = slope * r.heat[i * nz + z];
                    b[z] += sp;
                    d[z] = r.heat[i * nz + z] + sp * T[z] + in_w * st.T[(k - 1) * nz + z] + in_e * st.T[(k + 1) * nz + z] +
                           std::max(comp, 0.0) * T[z];
                    if (st.time_coefficient_per_s > 0.0) {  // transient: rho c dT/dt (see ThermalState)
                        const double ct = rc0 * r.rho[i * nz + z] * st.time_coefficient_per_s;
                        b[z] += ct;
                        d[z] += ct * st.T_history_K[k * nz + z];
                    }
                }
                d[1] -= a[1] * T[0];
                d[nz - 2] -= c[nz - 2] * T[nz - 1];
                for (int z = 2; z < nz - 1; ++z) {
                    const double w = a[z] / b[z - 1];
                    b[z] -= w * c[z - 1];
                    d[z] -= w * d[z - 1];
                }
                // Back substitution; the column then moves by `relaxation` of its change (OuterCoupling lowers it
                // when the sweeps stop contracting).
                Tnew[nz - 2] = d[nz - 2] / b[nz - 2];
                for (int z = nz - 3; z >= 1; --z) Tnew[z] = (d[z] - c[z] * Tnew[z + 1]) / b[z];
                for (int z = 1; z < nz - 1; ++z) {
                    const double dT = relaxation * (Tnew[z] - T[z]);
                    max_change = std::max(max_change, std::abs(dT));
                    T[z] += dT;
                }
                q1[i] = wall_flux(L, f, r, st, i, j, 0, dx);
                q2[i] = wall_flux(L, f, r, st, i, j, nz - 1, dx);
                g1[i] = wall_flux_slope(f, r, nz, i, 0, dx);
                g2[i] = wall_flux_slope(f, r, nz, i, nz - 1, dx);
            }
            q1[0] = q2[0] = q1[nx - 1] = q2[nx - 1] = 0.0;
            moving_source_temperature(q1.data(), nx, dx, u1, th.solid_1, r1.data());
            moving_source_temperature(q2.data(), nx, dx, u2, th.solid_2, r2.data());
            // The wall flux falls as the surface warms (slope g, conduction plus the wall half layer's inflow);
            // taken implicitly through the moving source's own-cell weight w0, T_s = (T0 + r + w0 g T_s,old) /
            // (1 + w0 g). Explicitly, w0 g reached ~3 where the gap is thick (the domain corners of a long
            // ellipse at an angle, ~1 mm: a double-helical tooth contact), and the surface temperatures there
            // diverged (1e21-1e25 K) although no heat is generated. The converged state is unchanged.
            const double w1 = 2.0 * std::sqrt(0.5 * dx) / std::sqrt(3.14159265358979323846 * th.solid_1.density_kg_m3 *
                                                                       th.solid_1.heat_capacity_J_kgK * th.solid_1.conductivity_W_mK * u1);
            const double w2 = 2.0 * std::sqrt(0.5 * dx) / std::sqrt(3.14159265358979323846 * th.solid_2.density_kg_m3 *
                                                                       th.solid_2.heat_capacity_J_kgK * th.solid_2.conductivity_W_mK * u2);
            for (int i = 0; i < nx; ++i) {
                const std::size_t k = L.idx(i, j);
                const double s1 = (T0 + r1[i] + w1 * g1[i] * st.surface_1_K[k]) / (1.0 + w1 * g1[i]);
                const double s2 = (T0 + r2[i] + w2 * g2[i] * st.surface_2_K[k]) / (1.0 + w2 * g2[i]);
                max_change = std::max({max_change, std::abs(s1 - st.surface_1_K[k]), std::abs(s2 - st.surface_2_K[k])});
                st.surface_1_K[k] = 0.5 * (st.surface_1_K[k] + s1);
                st.surface_2_K[k] = 0.5 * (st.surface_2_K[k] + s2);
            }
        }
    });
    double max_change = 0.0;
    for (const Scratch& w : scratch) max_change = std::max(max_change, w.max_change);
    for (std::size_t k = 0; k < L.size(); ++k) st.mid_K[k] = st.T[k * nz + nz / 2];
    for (std::size_t q = 0; q < st.T.size(); ++q)
        if (!std::isfinite(st.T[q]) || st.T[q] > 2000.0) {
            const std::size_t node = q / nz;
            std::ostringstream os;
            os << "thermal EHL: the temperature diverged (" << st.T[q] << " K at x = " << L.x(static_cast<int>(node % nx))
               << " a, y = " << L.y(static_cast<int>(node / nx)) << " a, film point " << q % nz << " of " << nz
               << ", P = " << L.P[node] << ", H = " << L.H[node] << ")";
            throw SolverError(os.str());
        }
    return max_change;
}


ThermalBalance thermal_energy_balance(const Level& L, const Scales& sc, const Fluid& f, double u1, double u2,
                                      const ThermalInput& th, const ThermalState& st) {
    const int nz = st.nz, nx = L.nx, ny = L.ny;
    const double dx = L.h * sc.length_m, dA = dx * dx, T0 = f.temperature_K;
    const double rc0 = f.density_kg_m3 * f.heat_capacity_J_kgK;
    ThermalBalance bal;
    RowFlow r;
    // Trapezoidal rule across the film of g(z) times the film thickness h.
    auto across = [nz](const std::vector<double>& g, double h) {
        double v = 0.0;
        for (int z = 1; z < nz; ++z) v += 0.5 * (g[z - 1] + g[z]);
        return v * h / (nz - 1);
    };
    std::vector<double> g(nz);
    for (int j = 1; j < ny - 1; ++j) {
        row_flow(L, sc, f, u1, u2, th.non_newtonian, st, j, r);
        for (int i = 1; i < nx - 1; ++i) {
            const double* T = &st.T[L.idx(i, j) * nz];
            const double h = r.h[i];
            for (int z = 0; z < nz; ++z) g[z] = r.heat[i * nz + z];
            bal.generated_W += across(g, h) * dA;
            for (int z = 0; z < nz; ++z) g[z] = thermal_expansivity(f, T[z]) * T[z] * pressure_rate(r, nz, i, z, dx);
            bal.compression_W += across(g, h) * dA;
            bal.to_solid_1_W += wall_flux(L, f, r, st, i, j, 0, dx) * dA;
            bal.to_solid_2_W += wall_flux(L, f, r, st, i, j, nz - 1, dx) * dA;
            for (int z = 0; z < nz; ++z) bal.sideways_W -= layer_width(z, nz) * rc0 * (T[z] - T0) * r.side_source[i] * dA;
        }
        // Enthalpy carried out through the inlet face (reverse flow) and the outlet face, upwind as in the scheme.
        for (int side = 0; side < 2; ++side) {
            const int i = side == 0 ? 0 : nx - 2;  // face between nodes i and i + 1
            for (int z = 0; z < nz; ++z) {
                const double M = 0.5 * (r.m[i * nz + z] + r.m[(i + 1) * nz + z]);
                const double Tup = st.T[L.idx(M > 0.0 ? i : i + 1, j) * nz + z];
                const double out = side == 0 ? std::max(-M, 0.0) : std::max(M, 0.0);
                bal.convected_W += layer_width(z, nz) * rc0 * out * (Tup - T0) * dx;
            }
        }
    }
    return bal;
}
}  // namespace tribodyn::ehl

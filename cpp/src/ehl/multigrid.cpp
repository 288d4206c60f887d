// FAS multigrid cycle and FMG driver (Brandt 1977; Venner & Lubrecht 2000 ch. 3, 9).
#include "tribodyn/ehl/multigrid.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "tribodyn/ehl/load_balance.hpp"
#include "tribodyn/ehl/reynolds.hpp"
#include "tribodyn/errors.hpp"

namespace tribodyn::ehl {

void inject(const Level& F, Level& C, const std::vector<double>& src, std::vector<double>& dst) {
    dst.assign(C.size(), 0.0);
    for (int J = 0; J < C.ny; ++J)
        for (int I = 0; I < C.nx; ++I) dst[C.idx(I, J)] = src[F.idx(2 * I, 2 * J)];
}

namespace {
/// Full weighting onto the interior coarse nodes; row(j) gives fine row j (rows 2J-1, 2J, 2J+1 valid together).
template <class Rows>
void restrict_rows(const Level& C, Rows&& row, std::vector<double>& dst) {
    dst.assign(C.size(), 0.0);
    for (int J = 1; J < C.ny - 1; ++J) {
        const double* lo = row(2 * J - 1);
        const double* mid = row(2 * J);
        const double* hi = row(2 * J + 1);
        for (int I = 1; I < C.nx - 1; ++I) {
            const int i = 2 * I;
            dst[C.idx(I, J)] = (4.0 * mid[i] + 2.0 * (mid[i - 1] + mid[i + 1] + lo[i] + hi[i]) + lo[i - 1] + lo[i + 1] +
                                hi[i - 1] + hi[i + 1]) /
                               16.0;
        }
    }
}

/// Calls at(k, v) for every fine node k with v the bilinear interpolation of the coarse field src there.
template <class At>
void for_each_prolongated(const Level& C, const Level& F, const std::vector<double>& src, At&& at) {
    for (int j = 0; j < F.ny; ++j) {
        const int J0 = j / 2, J1 = (j + 1) / 2;
        for (int i = 0; i < F.nx; ++i) {
            const int I0 = i / 2, I1 = (i + 1) / 2;
            at(F.idx(i, j), 0.25 * (src[C.idx(I0, J0)] + src[C.idx(I1, J0)] + src[C.idx(I0, J1)] + src[C.idx(I1, J1)]));
        }
    }
}
}  // namespace

void restrict_full_weighting(const Level& F, const Level& C, const std::vector<double>& r, std::vector<double>& dst) {
    restrict_rows(C, [&](int j) { return &r[F.idx(0, j)]; }, dst);
}

void restrict_residual(const Level& F, const Level& C, int wedge_order, std::vector<double>& dst) {
    const std::size_t n = static_cast<std::size_t>(F.nx);
    std::vector<double> rows(3 * n);
    int held[3] = {-1, -1, -1};  // fine row in each slot (row j in slot j % 3)
    restrict_rows(C, [&](int j) {
        double* r = &rows[static_cast<std::size_t>(j % 3) * n];
        if (held[j % 3] != j) {
            residual_row(F, j, wedge_order, r);
            held[j % 3] = j;
        }
        return static_cast<const double*>(r);
    }, dst);
}

void prolongate(const Level& C, const Level& F, const std::vector<double>& src, std::vector<double>& dst, bool add) {
    if (!add) dst.assign(F.size(), 0.0);
    for_each_prolongated(C, F, src, [&](std::size_t k, double v) { dst[k] += v; });
}

void add_correction(const Level& C, Level& F, const std::vector<double>& correction) {
    // v, not 0 + v as prolongate into a zeroed field gives: the same for every v (0 + v == v, and the sign of a zero
    // does not matter where P > 0).
    for_each_prolongated(C, F, correction, [&](std::size_t k, double v) {
        if (F.P[k] > 0.0) F.P[k] = std::max(F.P[k] + v, 0.0);
    });
}

double central_film(const Level& L) {
    const int i0 = static_cast<int>(std::lround(-L.x0 / L.h));
    const int j0 = (L.ny - 1) / 2;
    return L.H[L.idx(i0, j0)];
}

double minimum_film(const Level& L) { return *std::min_element(L.H.begin(), L.H.end()); }

std::string summarize(const std::vector<ConvergenceRecord>& hist) {
    std::ostringstream os;
    os << "residual history (level, cycle, residual, truncation error, load error, H_central):";
    const std::size_t n = hist.size();
    for (std::size_t k = 0; k < n; ++k) {
        if (n > 12 && k >= 4 && k + 8 < n) {
            if (k == 4) os << " ...";
            continue;
        }
        const auto& h = hist[k];
        os << " [" << h.level << "," << h.cycle << "," << h.residual << "," << h.truncation_error << "," << h.load_error << "," << h.central_film << "]";
    }
    return os.str();
}

void halve_relaxation_factors(SolverOptions& o) {
    o.omega_gauss_seidel *= 0.5;
    o.omega_jacobi *= 0.5;
    o.line_omega_gauss_seidel *= 0.5;
    o.line_omega_jacobi *= 0.5;
}

namespace {

struct Context {
    std::vector<Level>& levels;
    const Scales& sc;
    const Fluid& fluid;
    SolverOptions opt;  ///< a copy: the relaxation factors are lowered when a cycle diverges
    MultigridStats& stats;
    /// Coarse-size scratch: the restricted residual, the truncation estimate's work array, then the correction.
    std::vector<double> rc;
    int top = 0;  ///< finest grid of the current FMG stage
    double load_step = 0.1;  ///< H00 relaxation factor actually used (see load_step_for)
    double truncation = 0;   ///< estimated truncation error of the top grid, from its last visit of the coarser one
};

/// RMS of the FAS relative truncation error tau_h^H = f_H - I f_h over the coarse nodes with P > 0, divided by
/// 2^2 - 1: the estimate of the fine grid's own truncation error for a second-order scheme.
double truncation_estimate(const Level& F, const Level& C, std::vector<double>& work) {
    if (F.f.empty())
        work.assign(C.size(), 0.0);
    else
        restrict_full_weighting(F, C, F.f, work);
    double s = 0.0;
    std::size_t n = 0;
    for (int J = 1; J < C.ny - 1; ++J)
        for (int I = 1; I < C.nx - 1; ++I) {
            const std::size_t k = C.idx(I, J);
            if (C.P[k] <= 0.0) continue;
            const double t = C.f[k] - work[k];
            s += t * t;
            ++n;
        }
    return n ? std::sqrt(s / static_cast<double>(n)) / 3.0 : 0.0;
}

/// H00 relaxation factor: the option scaled by min(1, 4 Hc/delta) (film over Hertz approach, both in film
/// units), because the load stiffens against H00 as the contact approaches the dry Hertz one.
double load_step_for(const SolverOptions& o, const Scales& sc, double central) {
    if (!o.adaptive_load_relaxation) return o.load_relaxation;
    const double delta = sc.hertz_approach_m / sc.film_scale_m();
    return o.load_relaxation * std::clamp(4.0 * central / delta, 0.02, 1.0);
}

void count_sweep(Context& c, const Level& L) {
    const Level& finest = c.levels.back();
    c.stats.work_units += static_cast<double>(L.size()) / static_cast<double>(finest.size());
    if (&L == &finest) ++c.stats.fine_sweeps;
}

void shift_film(Level& L, double dH, const Scales& sc, const Fluid& fluid) {
    for (double& h : L.H) h += dH;
    update_coefficients(L, sc, fluid);
}

void check_finite(const Context& c, const Level& L) {
    bool ok = std::isfinite(L.H00);
    for (std::size_t k = 0; ok && k < L.size(); ++k) ok = std::isfinite(L.P[k]);
    if (!ok)
        throw SolverError("EHL multigrid diverged (non-finite pressure or film constant) on the " +
                          std::to_string(L.nx) + "x" + std::to_string(L.ny) + " grid; " + summarize(c.stats.history));
}

/// Options of level l: the coarse grids may use their own wedge order (SolverOptions::coarse_wedge_order).
SolverOptions level_options(const Context& c, int l) {
    SolverOptions o = c.opt;
    if (c.opt.coarse_wedge_order > 0 && l < static_cast<int>(c.levels.size()) - 1) o.wedge_order = c.opt.coarse_wedge_order;
    return o;
}

void relax_with_load(Context& c, Level& L, int sweeps, int l) {
    const SolverOptions o = level_options(c, l);
    for (int s = 0; s < sweeps; ++s) {
        relax(L, c.sc, c.fluid, o);
        count_sweep(c, L);
        const double h00 = L.H00;
        const double cap = c.opt.max_film_constant_step > 0 ? c.opt.max_film_constant_step * std::abs(central_film(L)) : 1e300;
        update_film_constant(L, c.load_step, cap);
        shift_film(L, L.H00 - h00, c.sc, c.fluid);
    }
}

void cycle(Context& c, int l) {
    Level& F = c.levels[l];
    if (l == 0) {
        relax_with_load(c, F, c.opt.coarsest_sweeps, 0);
        return;
    }
    const SolverOptions of = level_options(c, l), oc = level_options(c, l - 1);
    for (int s = 0; s < c.opt.pre_sweeps; ++s) {
        relax(F, c.sc, c.fluid, of);
        count_sweep(c, F);
    }
    Level& C = c.levels[l - 1];
    inject(F, C, F.P, C.P);
    C.H00 = F.H00;
    update_film_and_coefficients(C, c.sc, c.fluid);
    restrict_residual(F, C, of.wedge_order, c.rc);
    std::fill(C.f.begin(), C.f.end(), 0.0);
    for (int J = 1; J < C.ny - 1; ++J)
        for (int I = 1; I < C.nx - 1; ++I) {
            const std::size_t k = C.idx(I, J);
            C.f[k] = reynolds_operator(C, I, J, oc.wedge_order) + c.rc[k];
        }
    C.load_rhs = load_integral(C) + (F.load_rhs - load_integral(F));
    if (l == c.top) c.truncation = truncation_estimate(F, C, c.rc);  // rc is free again (in C.f now)
    const double H00c = C.H00;
    // Optionally the top grid visits the coarser grids once (V at the top, W below): about half the
    // coarse-grid work, but slower convergence per cycle (the per-cycle-change stop then comes early).
    const int gamma = (l == c.top && c.opt.top_single_visit) ? 1 : c.opt.cycle_index;
    for (int g = 0; g < gamma; ++g) cycle(c, l - 1);
    // The correction: the change of C.P, whose start was injected from F.P (which the coarser cycles leave alone),
    // so the start is read back from F (no copy of C.P kept).
    std::vector<double>& correction = c.rc;
    correction.resize(C.size());
    for (int J = 0; J < C.ny; ++J)
        for (int I = 0; I < C.nx; ++I) correction[C.idx(I, J)] = C.P[C.idx(I, J)] - F.P[F.idx(2 * I, 2 * J)];
    // The coarse-grid correction is added only where the fine grid is pressurised: interpolated into the
    // cavitated region next to the contact edge it made the cycles oscillate (M = 100, L = 10: period-2
    // residual on 257^2 and 513^2, issue 11); the relaxation moves the edge.
    add_correction(C, F, correction);
    for (int j = 0; j < F.ny; ++j) F.P[F.idx(0, j)] = F.P[F.idx(F.nx - 1, j)] = 0.0;
    for (int i = 0; i < F.nx; ++i) F.P[F.idx(i, 0)] = F.P[F.idx(i, F.ny - 1)] = 0.0;
    F.H00 += C.H00 - H00c;
    update_film_and_coefficients(F, c.sc, c.fluid);
    const bool fine = F.nx - 1 >= c.opt.fine_grid_intervals && of.relaxation == RelaxationScheme::Point;
    const int post = fine ? c.opt.fine_post_sweeps : c.opt.post_sweeps;
    for (int s = 0; s < post; ++s) {
        relax(F, c.sc, c.fluid, of);
        count_sweep(c, F);
    }
}

ConvergenceRecord record(Context& c, int l, int cyc) {
    const Level& L = c.levels[l];
    ConvergenceRecord r;
    r.level = l;
    r.cycle = cyc;
    r.residual = residual_norm(L, level_options(c, l).wedge_order, c.sc.kappa);
    r.load_error = (L.load_rhs - load_integral(L)) / L.load_rhs;
    r.central_film = central_film(L);
    r.minimum_film = minimum_film(L);
    r.H00 = L.H00;
    r.truncation_error = l > 0 ? c.truncation : 0.0;
    c.stats.history.push_back(r);
    check_finite(c, L);
    if (c.opt.on_cycle) {
        SolveProgress p;
        p.level = l;
        p.levels = static_cast<int>(c.levels.size());
        p.cycle = cyc;
        p.residual = r.residual;
        p.target = l == p.levels - 1 ? c.opt.residual_fraction * r.truncation_error : 0.0;
        c.opt.on_cycle(p);
    }
    return r;
}

/// What the finest grid's change is measured against (the algebraic stop, SolverOptions::algebraic_fraction):
/// the films of the next coarser grid, or (warm start, relative_* >= 0) a grid change carried over.
struct DiscretisationReference {
    double central = 0, minimum = 0;
    double relative_central = -1, relative_minimum = -1;
};

/// Cycles grid l (the top of the current FMG stage, already initialised) until its stop: at most two cycles
/// on an intermediate grid, on the finest until the algebraic error is below the discretisation error
/// (SolverError otherwise). A divergent cycle is undone and repeated with halved relaxation factors.
void converge_level(Context& c, int l, const DiscretisationReference& ref) {
    std::vector<Level>& levels = c.levels;
    const Scales& sc = c.sc;
    const Fluid& fluid = c.fluid;
    const SolverOptions& opt = c.opt;
    MultigridStats& stats = c.stats;
    const int nl = static_cast<int>(levels.size());
    Level& F = levels[l];
    double prev = central_film(F), prev_min = minimum_film(F);
    bool done = false;
    // Intermediate FMG grids get at most two cycles (their solution only seeds the next grid);
    // the finest is cycled until the algebraic change is below a fraction of the discretisation error.
    const int max_cycles = l == nl - 1 ? opt.max_cycles_per_level : 2;
    const double delta_film = sc.hertz_approach_m / sc.film_scale_m();  // Hertz approach in film units
    double best_residual = INFINITY, last_dc = 0.0, last_dm = 0.0;
    int backoffs = 0;
    c.top = l;
    // Warm start: a divergent cycle goes back to the best state so far (lowest residual), not to the last one.
    // Measured (cases/ehl_ball_on_disc.toml, M 201, 257 x 225, load +2 %): the point relaxation's residual grew
    // 0.069 -> 0.073 -> 0.30 -> 0.60 over three accepted cycles before one diverged, and four halvings from the
    // last state all diverged; the FMG finest grid of a cold solve does the same if cycled past its stop, and
    // recovers with one halving from an earlier state.
    const bool warm = ref.relative_central >= 0.0;
    std::vector<double> best_P;
    double best_H00 = F.H00;
    std::vector<double> P_save;  // allocated once, refilled each cycle
    for (int k = 1; k <= max_cycles && !done; ++k) {
        P_save = F.P;
        const double H00_save = F.H00;
        bool bad = false;
        ConvergenceRecord r;
        try {
            cycle(c, l);
            r = record(c, l, k);
            // Divergence: the residual grows tenfold AND the film jumps. The residual alone is noisy at
            // high M (nodes of the inlet meniscus and the outlet flip between P = 0 and P > 0; measured
            // 0.003 -> 0.034 between two cycles while the central film moved 0.7 %).
            const double jump = std::abs(r.central_film - prev) / std::max(std::abs(prev), 1e-12);
            bad = (r.residual > 10.0 * best_residual && jump > 0.05) || !std::isfinite(r.residual) ||
                  !std::isfinite(r.central_film);
        } catch (const SolverError&) {
            bad = true;
        }
        if (bad) {
            // Divergent cycle: restore, halve the relaxation factors and repeat (at most 4 times).
            if (++backoffs > 4)
                throw SolverError("EHL multigrid diverged on the " + std::to_string(F.nx) + "x" + std::to_string(F.ny) +
                                  " grid after lowering the relaxation factors 4 times; " + summarize(stats.history));
            F.P = warm && !best_P.empty() ? best_P : P_save;
            F.H00 = warm && !best_P.empty() ? best_H00 : H00_save;
            update_film_and_coefficients(F, sc, fluid);
            halve_relaxation_factors(c.opt);
            --k;
            continue;
        }
        if (warm && r.residual < best_residual) {
            best_P = F.P;
            best_H00 = F.H00;
        }
        best_residual = std::min(best_residual, r.residual);
        if (l == nl - 1) stats.cycles_on_finest = k;
        const double disc = ref.relative_central >= 0.0 ? ref.relative_central * std::abs(r.central_film)
                                                      : std::abs(r.central_film - ref.central);
        const double disc_min = ref.relative_minimum >= 0.0 ? ref.relative_minimum * std::abs(r.minimum_film)
                                                            : std::abs(r.minimum_film - ref.minimum);
        // Algebraic error estimate from the change per cycle and the observed contraction rho:
        // e = change * rho / (1 - rho) (rho clipped to [0.2, 0.9]; 0.5 before two changes are known).
        const double dc = std::abs(r.central_film - prev), dm = std::abs(r.minimum_film - prev_min);
        auto estimate = [](double d, double d_last) {
            const double rho = d_last > 0 ? std::clamp(d / d_last, 0.2, 0.9) : 0.5;
            return d * rho / (1.0 - rho);
        };
        // The load error moves the film through the elastic approach delta (dry-contact sensitivity
        // dW/W = 1.5 d(delta)/delta): at high M a 1e-3 load error is a per-cent film error, so the load
        // is held to the film tolerance too.
        const double film_from_load = delta_film * std::abs(r.load_error) / 1.5;
        // Film steady (algebraic error below a fraction of the change from the coarser grid), load balanced,
        // AND the residual down to the estimated truncation error of this grid (Brandt's stop): without the
        // last test a period-2 oscillation of the cycles could pass the film test by chance (issue 11).
        const double ec = estimate(dc, last_dc), em = estimate(dm, last_dm);
        done = ec < std::min(opt.algebraic_fraction * disc, opt.film_tolerance * r.central_film) &&
               em < std::min(opt.algebraic_fraction * disc_min, opt.film_tolerance * r.minimum_film) &&
               std::abs(r.load_error) < 1e-3 && film_from_load < opt.film_tolerance * r.minimum_film &&
               (l < nl - 1 || r.residual <= opt.residual_fraction * r.truncation_error);
        if (l == nl - 1) {
            if (k == 1) stats.first_residual = r.residual;
            stats.final_residual = r.residual;
            stats.truncation_error = r.truncation_error;
            stats.algebraic_error_central = ec / std::abs(r.central_film);
            stats.algebraic_error_minimum = em / std::abs(r.minimum_film);
            stats.grid_change_central = disc / std::abs(r.central_film);
            stats.grid_change_minimum = disc_min / std::abs(r.minimum_film);
        }
        last_dc = k > 1 ? dc : 0.0;  // the first change includes the FMG interpolation error
        last_dm = k > 1 ? dm : 0.0;
        prev = r.central_film;
        prev_min = r.minimum_film;
    }
    if (!done && l == nl - 1)
        throw SolverError("EHL multigrid did not reach the discretisation error on the " + std::to_string(F.nx) + "x" +
                          std::to_string(F.ny) + " grid in " + std::to_string(opt.max_cycles_per_level) +
                          " cycles (stop: residual <= " + std::to_string(opt.residual_fraction) +
                          " x the estimated truncation error, film steady, load balanced); " + summarize(stats.history));
}

}  // namespace

MultigridStats solve_fmg(std::vector<Level>& levels, const Scales& sc, const Fluid& fluid, const SolverOptions& opt) {
    MultigridStats stats;
    Context c{levels, sc, fluid, opt, stats, {}};
    const int nl = static_cast<int>(levels.size());
    Level& L0 = levels[0];
    L0.load_rhs = sc.load;
    std::fill(L0.f.begin(), L0.f.end(), 0.0);
    update_film_and_coefficients(L0, sc, fluid);
    c.load_step = load_step_for(opt, sc, central_film(L0));  // L0 starts from the Nijenbanning film estimate
    // Coarsest grid: relax with load balance until the central film and the load settle.
    double last = central_film(L0);
    bool settled = false;
    for (int it = 0; it < 100 && !settled; ++it) {
        relax_with_load(c, L0, opt.coarsest_sweeps, 0);
        const ConvergenceRecord r = record(c, 0, it);
        settled = std::abs(r.central_film - last) < 1e-4 * std::abs(r.central_film) && std::abs(r.load_error) < 1e-4;
        last = r.central_film;
    }
    // An unsettled coarsest grid only gives a poorer FMG start: the finest grid's stop decides (and throws).
    (void)settled;
    // The finest grid's right-hand side is zero and never a coarse grid's FAS one: not stored during the pass
    // (Level::f empty), given back as zeros after it (a transient solve writes it).
    struct ZeroRhsBack {  // also when the pass throws (a transient solve keeps its levels)
        Level& F;
        ~ZeroRhsBack() { F.f.assign(F.size(), 0.0); }
    } zero_rhs_back{levels.back()};
    if (nl > 1) std::vector<double>().swap(levels.back().f);
    for (int l = 1; l < nl; ++l) {
        Level& F = levels[l];
        Level& C = levels[l - 1];
        // FMG interpolation of the solution of the coarser problem (which is already solved).
        prolongate(C, F, C.P, F.P, false);
        F.H00 = C.H00;
        F.load_rhs = sc.load;
        std::fill(F.f.begin(), F.f.end(), 0.0);
        update_film_and_coefficients(F, sc, fluid);
        converge_level(c, l, DiscretisationReference{central_film(C), minimum_film(C)});
    }
    c.rc = {};  // freed before the finest f is given back
    return stats;
}

MultigridStats solve_finest(std::vector<Level>& levels, const Scales& sc, const Fluid& fluid, const SolverOptions& opt,
                            double grid_change_central, double grid_change_minimum) {
    MultigridStats stats;
    Context c{levels, sc, fluid, opt, stats, {}};
    Level& F = levels.back();
    F.load_rhs = sc.load;
    std::fill(F.f.begin(), F.f.end(), 0.0);
    update_film_and_coefficients(F, sc, fluid);
    c.load_step = load_step_for(opt, sc, central_film(F));
    const int l = static_cast<int>(levels.size()) - 1;
    if (l == 0) {  // one grid: relaxed with the load balance as the coarsest grid of an FMG pass
        relax_with_load(c, F, opt.coarsest_sweeps, 0);
        record(c, 0, 1);
        return stats;
    }
    c.top = l;
    converge_level(c, l, DiscretisationReference{0.0, 0.0, std::max(grid_change_central, 0.0), std::max(grid_change_minimum, 0.0)});
    return stats;
}

void cycle_finest(std::vector<Level>& levels, const Scales& sc, const Fluid& fluid, SolverOptions& opt,
                  MultigridStats& stats, int cycles) {
    const int l = static_cast<int>(levels.size()) - 1;
    Level& F = levels[l];
    int backoffs = 0;
    for (int k = 0; k < cycles; ++k) {
        Context c{levels, sc, fluid, opt, stats, {}, l};
        // The outer (thermal / rheology / mixed) iterations run 3 cycles each and need the load to follow
        // quickly: they keep the unscaled factor (validated range M <= 200).
        c.load_step = opt.load_relaxation;
        const std::vector<double> P_save = F.P;
        const double H00_save = F.H00;
        try {
            update_film_and_coefficients(F, sc, fluid);
            if (l == 0)
                relax_with_load(c, F, opt.coarsest_sweeps, 0);
            else
                cycle(c, l);
            record(c, l, k + 1);
        } catch (const SolverError&) {
            // Divergent cycle: restore and continue with halved relaxation factors (kept for later calls).
            if (++backoffs > 4) throw;
            F.P = P_save;
            F.H00 = H00_save;
            halve_relaxation_factors(opt);
            --k;
        }
    }
    update_film_and_coefficients(F, sc, fluid);
}

MultigridStats solve_single_grid(Level& L, const Scales& sc, const Fluid& fluid, const SolverOptions& opt) {
    MultigridStats stats;
    L.load_rhs = sc.load;
    std::fill(L.f.begin(), L.f.end(), 0.0);
    update_film_and_coefficients(L, sc, fluid);
    double last = central_film(L);
    for (int s = 0; s < opt.max_single_grid_sweeps; s += 100) {
        for (int t = 0; t < 100; ++t) {
            relax(L, sc, fluid, opt);
            ++stats.fine_sweeps;
            const double h00 = L.H00;
            update_film_constant(L, load_step_for(opt, sc, central_film(L)));
            shift_film(L, L.H00 - h00, sc, fluid);
        }
        ConvergenceRecord r;
        r.cycle = s / 100;
        r.residual = residual_norm(L, opt.wedge_order, sc.kappa);
        r.load_error = (L.load_rhs - load_integral(L)) / L.load_rhs;
        r.central_film = central_film(L);
        r.H00 = L.H00;
        stats.history.push_back(r);
        if (!std::isfinite(r.central_film) || !std::isfinite(r.residual))
            throw SolverError("EHL single-grid relaxation diverged; " + summarize(stats.history));
        if (std::abs(r.central_film - last) < opt.single_grid_tolerance * std::abs(r.central_film) &&
            std::abs(r.load_error) < 1e-4) {
            stats.work_units = stats.fine_sweeps;
            return stats;
        }
        last = r.central_film;
    }
    throw SolverError("EHL single-grid relaxation did not converge; " + summarize(stats.history));
}

}  // namespace tribodyn::ehl

// Point-contact EHL driver: initial guess, multigrid solve, dimensional results.
#include "tribodyn/ehl/point_contact.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "tribodyn/ehl/load_balance.hpp"
#include "tribodyn/ehl/outer_coupling.hpp"
#include "tribodyn/ehl/reynolds.hpp"
#include "tribodyn/errors.hpp"
#include "tribodyn/tribology/film_formulas.hpp"

namespace tribodyn::ehl {

/// Hertz pressure (dimensionless) on a grid, for the rotated ellipse of the input.
void hertz_guess(Level& L, const PointContactInput& in, const Scales& sc) {
    const auto hz = tribology::hertz_point_contact(in.load_N, in.reduced_modulus_Pa, in.radius_x_m, in.radius_y_m);
    const double a = hz.semi_axis_x_m / sc.length_m, b = hz.semi_axis_y_m / sc.length_m;
    const double c = std::cos(in.entrainment_angle_rad), s = std::sin(in.entrainment_angle_rad);
    for (int j = 0; j < L.ny; ++j)
        for (int i = 0; i < L.nx; ++i) {
            const double X = L.x(i), Y = L.y(j);
            const double xi = X * c - Y * s, et = X * s + Y * c;
            const double q = 1.0 - (xi / a) * (xi / a) - (et / b) * (et / b);
            L.P[L.idx(i, j)] = q > 0 ? std::sqrt(q) : 0.0;
        }
    for (int j = 0; j < L.ny; ++j) L.P[L.idx(0, j)] = L.P[L.idx(L.nx - 1, j)] = 0.0;
    for (int i = 0; i < L.nx; ++i) L.P[L.idx(i, 0)] = L.P[L.idx(i, L.ny - 1)] = 0.0;
    // Scale to the load so that the first load balance step is small.
    const double integral = load_integral(L);
    if (integral > 0)
        for (double& p : L.P) p *= sc.load / integral;
}

/// Nijenbanning et al. central film of the input (shared by the cold start and the warm start's film shift).
double nijenbanning_estimate_m(const PointContactInput& in, const Scales& sc) {
    const double rs = 1.0 / gap_curvature(in.radius_x_m, in.radius_y_m, in.entrainment_angle_rad).yy;  // across the entrainment
    return tribology::nijenbanning_central_film_m(in.load_N, 2.0 * sc.mean_speed_m_s, in.fluid.viscosity_Pa_s,
                                                  std::max(in.fluid.pressure_viscosity_per_Pa, 0.0), in.reduced_modulus_Pa,
                                                  sc.radius_m, rs);
}

/// Film constant giving a central film equal to the Nijenbanning et al. estimate.
void film_constant_guess(Level& L, const PointContactInput& in, const Scales& sc) {
    L.H00 = 0.0;
    update_film_and_coefficients(L, sc, in.fluid);
    L.H00 = nijenbanning_estimate_m(in, sc) / sc.film_scale_m() - central_film(L);
}

void fill_isothermal_result(const Level& F, const PointContactInput& in, const Scales& sc, PointContactResult& res) {
    res.nx = F.nx;
    res.ny = F.ny;
    res.scales = sc;
    const double l = sc.length_m, ph = sc.hertz_pressure_Pa, hs = sc.film_scale_m();
    for (int i = 0; i < F.nx; ++i) res.x_m.push_back(F.x(i) * l);
    for (int j = 0; j < F.ny; ++j) res.y_m.push_back(F.y(j) * l);
    res.pressure_Pa.resize(F.size());
    res.film_m.resize(F.size());
    res.minimum_film_m = INFINITY;
    const double du = in.speed_2_m_s - in.speed_1_m_s;
    const double dA = F.h * F.h * l * l;
    const IsothermalRheology rh(in.fluid);  // eta at P as update_coefficients makes it, where F.eta is not kept
    for (std::size_t k = 0; k < F.size(); ++k) {
        res.pressure_Pa[k] = F.P[k] * ph;
        res.film_m[k] = F.H[k] * hs;
        res.minimum_film_m = std::min(res.minimum_film_m, res.film_m[k]);
        res.max_pressure_Pa = std::max(res.max_pressure_Pa, res.pressure_Pa[k]);
        if (F.P[k] > 0 && res.film_m[k] > 0) {
            const double eta = in.fluid.viscosity_Pa_s * (F.eta.empty() ? rh.viscosity_ratio(ph * F.P[k]) : F.eta[k]);
            const double tau = eyring_shear_stress(eta, std::abs(du) / res.film_m[k], in.fluid.eyring_stress_Pa);
            res.friction_force_N += tau * dA;
            res.heat_generated_W += tau * std::abs(du) * dA;
        }
    }
    res.central_film_m = central_film(F) * hs;
    res.load_integral_N = load_integral(F) * ph * l * l;
    res.hertz_pressure_Pa = ph;
    res.hertz_half_width_x_m = l;
    res.hertz_half_width_y_m = sc.hertz_half_width_y_m;
    const auto g = tribology::moes_groups(in.load_N, 2.0 * sc.mean_speed_m_s, in.fluid.viscosity_Pa_s,
                                          in.fluid.pressure_viscosity_per_Pa, in.reduced_modulus_Pa, sc.radius_m);
    res.moes_M = g.M;
    res.moes_L = g.L;
    res.film_constant = F.H00;
    res.friction_coefficient = res.friction_force_N / in.load_N;
}

PointContactInput input_from_moes(double M, double L, double reduced_modulus_Pa, double radius_x_m, double radius_y_m,
                                  double viscosity_Pa_s, double pressure_viscosity_per_Pa) {
    require(M > 0, "input_from_moes: M must be > 0");
    require(L > 0, "input_from_moes: L must be > 0");
    require(pressure_viscosity_per_Pa > 0, "input_from_moes: pressure_viscosity_per_Pa must be > 0");
    const double G = pressure_viscosity_per_Pa * reduced_modulus_Pa;
    const double Us = std::pow(L / G, 4.0);
    const double us = Us * reduced_modulus_Pa * radius_x_m / viscosity_Pa_s;
    PointContactInput in;
    in.load_N = M * std::pow(Us, 0.75) * reduced_modulus_Pa * radius_x_m * radius_x_m;
    in.speed_1_m_s = in.speed_2_m_s = 0.5 * us;
    in.radius_x_m = radius_x_m;
    in.radius_y_m = radius_y_m;
    in.reduced_modulus_Pa = reduced_modulus_Pa;
    in.fluid.viscosity_Pa_s = viscosity_Pa_s;
    in.fluid.pressure_viscosity_per_Pa = pressure_viscosity_per_Pa;
    return in;
}

PointContactResult solve_point_contact(const PointContactInput& in, const GridOptions& grid, const SolverOptions& options) {
    return solve_point_contact(in, grid, options, nullptr, nullptr);
}

namespace {

/// A warm start's cycles begin this many times less damped than the state's ended (capped at the options').
constexpr double kWarmDampingRelease = 2.0;

/// The converged state of the finest grid for a later warm start (warm_start.hpp).
void save_state(const Level& F, const Scales& sc, const PointContactInput& in, const OuterCoupling& outer,
                double cycle_damping, const PointContactResult& res, PointContactState& s) {
    s = PointContactState{};
    s.input = in;
    s.input.profile = SurfaceProfile{};  // the profile is the input's, not part of the state
    s.scales = sc;
    s.nx = F.nx;
    s.ny = F.ny;
    s.x0 = F.x0;
    s.y0 = F.y0;
    s.h = F.h;
    s.P = F.P;
    s.Pa = F.Pa;
    s.eps_factor = F.eps_factor;
    s.rho_factor = F.rho_factor;
    s.eps_factor_slope = F.eps_factor_slope;
    s.factor_P = F.factor_P;
    s.H00 = F.H00;
    s.central_film_m = res.central_film_m;
    const ThermalState& t = outer.state();
    s.thermal.nz = t.nz;
    s.thermal.T = t.T;
    s.thermal.surface_1_K = t.surface_1_K;
    s.thermal.surface_2_K = t.surface_2_K;
    s.thermal.mid_K = t.mid_K;
    s.outer_relaxation = outer.relaxation();
    s.cycle_damping = cycle_damping;
    s.grid_change_central = res.stats.grid_change_central;
    s.grid_change_minimum = res.stats.grid_change_minimum;
}

}  // namespace

PointContactResult solve_point_contact(const PointContactInput& in, const GridOptions& grid, const SolverOptions& options,
                                       const PointContactState* warm_start, PointContactState* final_state) {
    require(options.wedge_order == 1 || options.wedge_order == 2, "SolverOptions.wedge_order: expected 1 or 2");
    require(options.omega_gauss_seidel > 0 && options.omega_gauss_seidel <= 1.5, "SolverOptions.omega_gauss_seidel: expected (0, 1.5]");
    require(options.omega_jacobi > 0 && options.omega_jacobi <= 1.0, "SolverOptions.omega_jacobi: expected (0, 1]");
    require(options.cycle_index == 1 || options.cycle_index == 2, "SolverOptions.cycle_index: expected 1 (V) or 2 (W)");
    require(options.pre_sweeps >= 0 && options.post_sweeps >= 0 && options.pre_sweeps + options.post_sweeps >= 1,
            "SolverOptions.pre_sweeps/post_sweeps: expected >= 0 with at least one sweep");
    require(options.fine_post_sweeps >= 0 && options.pre_sweeps + options.fine_post_sweeps >= 1,
            "SolverOptions.fine_post_sweeps: expected >= 0 with at least one sweep (with pre_sweeps)");
    require(options.fine_grid_intervals >= 1, "SolverOptions.fine_grid_intervals: expected >= 1");
    require(options.load_relaxation > 0, "SolverOptions.load_relaxation: expected > 0");
    require(options.threads >= 1 && options.threads <= 64, "SolverOptions.threads: expected 1..64");
    const auto t0 = std::chrono::steady_clock::now();
    Scales sc = make_scales(in);
    SolverOptions opt = resolve_relaxation(options, sc);
    if (!opt.elastic) sc.kappa = 0.0;
    OuterCoupling outer(in, opt);
    // Only the thermal / non-Newtonian coupling reads eta per level (not kept otherwise: memory, issue 13).
    std::vector<Level> levels =
        build_levels(sc, grid, opt.deformation, opt.multigrid ? 0 : 1, in.profile, opt.threads, outer.active());
    PointContactResult res;
    Level* fine = &levels.back();
    // The caller's cycle hook gets the fraction done (and the outer iteration) filled in.
    ProgressEstimate progress(opt.max_cycles_per_level, outer.active());
    int outer_iteration = 0;
    if (options.on_cycle)
        opt.on_cycle = [&progress, &outer_iteration, &options](const SolveProgress& raw) {
            SolveProgress p = raw;
            p.outer_iteration = outer_iteration;
            options.on_cycle(progress.update(p));
        };
    SolverOptions outer_opt = opt;  // the cycles' options of the outer iteration (its damping lowers the factors)
    res.warm_started = warm_start && opt.multigrid && warm_start_compatible(*warm_start, in);
    if (res.warm_started) {
        const PointContactState& w = *warm_start;
        ThermalState thermal;
        apply_warm_start(w, *fine, sc, in, thermal);
        if (outer.active()) {
            // The outer iteration continues from the state's factors, temperatures and factor relaxation; the
            // isothermal cycles of the cold start (the FMG pass) are skipped. The cycles start one halving less
            // damped than the state's iteration ended (its damping, OuterCoupling::converged). Measured: with the
            // options' undamped factors the double-helical ring-planet root (mixed, 257 x 369, load +2 %; the
            // state ended at 1/8) oscillated (minimum film x30 in the first outer iteration, damped again
            // from there: 19 outer iterations against 26 cold); with the state's own damping the thermal
            // Ree-Eyring 129^2 case (load +2 %) took 12 finest-grid cycles instead of 6 (residual falling
            // 0.77 per cycle).
            outer.restore(std::move(thermal), w.outer_relaxation);
            const double damping = std::min(1.0, kWarmDampingRelease * w.cycle_damping);
            outer_opt.omega_gauss_seidel *= damping;
            outer_opt.omega_jacobi *= damping;
            outer_opt.line_omega_gauss_seidel *= damping;
            outer_opt.line_omega_jacobi *= damping;
            res.stats.grid_change_central = w.grid_change_central;
            res.stats.grid_change_minimum = w.grid_change_minimum;
        } else {
            res.stats = solve_finest(levels, sc, in.fluid, opt, w.grid_change_central, w.grid_change_minimum);
        }
    } else if (opt.multigrid) {
        hertz_guess(levels[0], in, sc);
        film_constant_guess(levels[0], in, sc);
        res.stats = solve_fmg(levels, sc, in.fluid, opt);
    } else {
        hertz_guess(*fine, in, sc);
        film_constant_guess(*fine, in, sc);
        res.stats = solve_single_grid(*fine, sc, in.fluid, opt);
    }
    if (outer.active()) {
        Level& F = *fine;
        double prev_c = central_film(F);
        outer.start(prev_c, minimum_film(F), opt, res.warm_started);
        bool converged = false;
        int backoffs = 0;
        for (int it = 1; it <= opt.max_thermal_iterations && !converged; ++it) {
            outer_iteration = it;
            const std::vector<double> P_save = F.P;
            const double H00_save = F.H00;
            const double pa_change = outer.update(levels, sc, in, sc.load);
            cycle_finest(levels, sc, in.fluid, outer_opt, res.stats, 3);
            const double c = central_film(F), m = minimum_film(F);
            const double load_err = (F.load_rhs - load_integral(F)) / F.load_rhs;
            res.thermal_iterations = it;
            // Divergence of the cycles on the new factors (film halved or doubled in one outer iteration,
            // measured at 10 m/s, SRR 2: 1e100 after one): undone and repeated with halved relaxation factors.
            if (!std::isfinite(c) || !(m > 0.0) || std::abs(load_err) > 0.05 || c > 2.0 * prev_c || c < 0.5 * prev_c) {
                if (++backoffs > 4)
                    throw SolverError("EHL outer (thermal / non-Newtonian / mixed) iteration diverged at outer iteration " +
                                      std::to_string(it) + " after lowering the relaxation factors 4 times (central film " +
                                      std::to_string(c) + ", load error " + std::to_string(load_err) + "); " +
                                      summarize(res.stats.history));
                F.P = P_save;
                F.H00 = H00_save;
                update_film_and_coefficients(F, sc, in.fluid);
                halve_relaxation_factors(outer_opt);
                continue;
            }
            // The outer films settled AND the last cycle's residual at the discretisation error (as the FMG stop).
            const ConvergenceRecord& last = res.stats.history.back();
            res.stats.final_residual = last.residual;
            res.stats.truncation_error = last.truncation_error;
            converged = outer.converged(c, m, pa_change, opt.thermal_tolerance, outer_opt) &&
                        last.residual <= opt.residual_fraction * last.truncation_error;
            prev_c = c;
        }
        if (!converged)
            throw SolverError("EHL outer (thermal / non-Newtonian / mixed) iteration did not converge in " +
                              std::to_string(opt.max_thermal_iterations) + " outer iterations; " + summarize(res.stats.history));
    }
    const Level& F = *fine;
    // The domain must hold the pressure: a pressure build-up at the inlet or side boundary means the
    // contact is not in the EHL regime the Hertz-sized domain was made for (e.g. rigid-isoviscous).
    double pmax = 0.0, pedge = 0.0;
    for (int j = 0; j < F.ny; ++j)
        for (int i = 0; i < F.nx; ++i) {
            const double p = F.P[F.idx(i, j)];
            pmax = std::max(pmax, p);
            if (i <= 2 || j <= 2 || j >= F.ny - 3) pedge = std::max(pedge, p);
        }
    if (pedge > 0.02 * pmax)
        throw SolverError("EHL pressure reaches the domain boundary (" + std::to_string(pedge / pmax) +
                          " of its maximum): raise GridOptions.inlet / side_margin, or the contact is not elastohydrodynamic "
                          "(Moes M = " + std::to_string(tribology::moes_groups(in.load_N, 2.0 * sc.mean_speed_m_s,
                          in.fluid.viscosity_Pa_s, in.fluid.pressure_viscosity_per_Pa, in.reduced_modulus_Pa, sc.radius_m).M) + ")");
    // The deformation operators (kernel spectra and FFT work arrays, ~40 % of the memory at 1025^2) are not
    // needed for the result: released before its fields are allocated, which lowers the peak.
    for (Level& L : levels) L.deform.reset();
    fill_isothermal_result(F, in, sc, res);
    if (!(res.minimum_film_m > 0))
        throw SolverError("EHL solution has a non-positive film (" + std::to_string(res.minimum_film_m) +
                          " m): the contact is outside the full-film range of this solver; " + summarize(res.stats.history));
    if (final_state) save_state(*fine, sc, in, outer, outer_opt.omega_gauss_seidel / opt.omega_gauss_seidel, res, *final_state);
    outer.fill_result(*fine, sc, in, res);
    res.solve_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return res;
}

}  // namespace tribodyn::ehl

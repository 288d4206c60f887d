// Transient point-contact EHL: BDF2 time stepping inside the FAS multigrid, with the steady solver's
// thermal / non-Newtonian / mixed coupling (OuterCoupling) settled within each step (see transient.hpp).
#include "tribodyn/ehl/transient.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "tribodyn/ehl/load_balance.hpp"
#include "tribodyn/ehl/reynolds.hpp"
#include "tribodyn/errors.hpp"
#include "tribodyn/tribology/film_formulas.hpp"

namespace tribodyn::ehl {
namespace {

void check_step_input(const PointContactInput& in, const PointContactInput& first) {
    require(in.thermal == first.thermal && in.non_newtonian == first.non_newtonian && in.mixed == first.mixed &&
                in.points_across_film == first.points_across_film,
            "PointContactInput.thermal/non_newtonian/mixed/points_across_film: must stay those of the first input "
            "(the switches of a transient run are fixed)");
    require(!(in.thermal || in.non_newtonian || in.mixed) || in.speed_1_m_s + in.speed_2_m_s > 0,
            "PointContactInput.speed_1_m_s + speed_2_m_s: thermal / non-Newtonian / mixed need a positive entrainment "
            "speed [m/s] at every time");
    require(in.load_N > 0 && std::isfinite(in.load_N), "PointContactInput.load_N: expected a positive load [N]");
    require(in.radius_x_m > 0 && in.radius_y_m > 0 && std::isfinite(in.radius_x_m) && std::isfinite(in.radius_y_m),
            "PointContactInput.radius_x_m/radius_y_m: expected positive radii [m]");
    require(std::isfinite(in.speed_1_m_s) && std::isfinite(in.speed_2_m_s) && in.speed_1_m_s + in.speed_2_m_s >= 0,
            "PointContactInput.speed_1_m_s + speed_2_m_s: expected a finite, non-negative entrainment speed [m/s] "
            "(the upwind wedge term is written for entrainment along +x)");
    require(std::isfinite(in.entrainment_angle_rad), "PointContactInput.entrainment_angle_rad: expected a finite angle");
    require(in.reduced_modulus_Pa == first.reduced_modulus_Pa,
            "PointContactInput.reduced_modulus_Pa: must stay that of the first input (it sets the grid scales)");
}

/// Largest relative change of the inputs that set the heat source and the contact between two times.
double relative_input_change(const PointContactInput& a, const PointContactInput& b) {
    auto rel = [](double x, double y) { return std::abs(x - y) / std::max(std::abs(x), std::abs(y)); };
    return std::max({rel(a.load_N, b.load_N), rel(a.speed_1_m_s, b.speed_1_m_s), rel(a.speed_2_m_s, b.speed_2_m_s),
                     rel(a.radius_x_m, b.radius_x_m), rel(a.radius_y_m, b.radius_y_m)});
}

/// Largest |ln(after/before)| of a correction factor over the pressurised nodes of F.
double factor_change(const Level& F, const std::vector<double>& before, const std::vector<double>& after) {
    double c = 0.0;
    if (before.size() != after.size()) return INFINITY;
    for (std::size_t k = 0; k < after.size(); ++k)
        if (F.P[k] > 0.0 && before[k] > 0.0 && after[k] > 0.0) c = std::max(c, std::abs(std::log(after[k] / before[k])));
    return c;
}

}  // namespace

TransientPointContact::TransientPointContact(const PointContactInput& first, double t0_s, const GridOptions& grid,
                                             const SolverOptions& options, const TransientOptions& transient)
    : first_(first), grid_(grid), opt_(options), topt_(transient), outer_(first, options), last_in_(first), t_(t0_s) {
    check_step_input(first, first);
    require(std::isfinite(t0_s), "t0_s: expected a finite time [s]");
    require(transient.initial_gap_m >= 0 && std::isfinite(transient.initial_gap_m),
            "TransientOptions.initial_gap_m: expected >= 0 [m]");
    require(transient.reference_speed_m_s >= 0 && std::isfinite(transient.reference_speed_m_s),
            "TransientOptions.reference_speed_m_s: expected >= 0 [m/s]");
    require(transient.max_cycles_per_step >= 1, "TransientOptions.max_cycles_per_step: expected >= 1");
    require(transient.step_tolerance > 0, "TransientOptions.step_tolerance: expected > 0");
    require(transient.cycles_per_update >= 1, "TransientOptions.cycles_per_update: expected >= 1");
    require(transient.coupled_tolerance > 0, "TransientOptions.coupled_tolerance: expected > 0");
    require(transient.temperature_tolerance_K > 0, "TransientOptions.temperature_tolerance_K: expected > 0 [K]");
    require(options.multigrid, "SolverOptions.multigrid: the transient solver needs multigrid = true");
    const double um = 0.5 * (first.speed_1_m_s + first.speed_2_m_s);
    PointContactInput scale_in = first;
    if (transient.reference_speed_m_s > 0) scale_in.speed_1_m_s = scale_in.speed_2_m_s = transient.reference_speed_m_s;
    sc_ = make_scales(scale_in);  // InputError (naming the field) when the first input has no entrainment speed
    opt_ = resolve_relaxation(opt_, sc_);
    opt_.on_cycle = nullptr;  // its fraction is that of one steady solve (solve_point_contact): not reported here
    if (!opt_.elastic) sc_.kappa = 0.0;
    levels_ = build_levels(sc_, grid_, opt_.deformation, 0, {}, opt_.threads);
    total_load_ = sc_.load;
    u1_ = first.speed_1_m_s;
    u2_ = first.speed_2_m_s;
    set_geometry_and_speed(first, 0.0);
    if (transient.initial_gap_m > 0) {
        for (Level& L : levels_) {
            std::fill(L.P.begin(), L.P.end(), 0.0);
            L.H00 = transient.initial_gap_m / sc_.film_scale_m();
            update_film_and_coefficients(L, sc_, first.fluid);
        }
    } else {
        require(um > 0, "PointContactInput.speed_1_m_s + speed_2_m_s: the steady initial state needs entrainment "
                        "(or set TransientOptions.initial_gap_m)");
        hertz_guess(levels_[0], first, sc_);
        film_constant_guess(levels_[0], first, sc_);
        result_.stats = solve_fmg(levels_, sc_, first.fluid, opt_);  // the steady solver's own options
        if (outer_.active()) {  // the coupled steady state, as solve_point_contact: 3 cycles per update
            SolverOptions steady_opt = opt_;
            MultigridStats s = settle(first, steady_opt, opt_.thermal_tolerance, opt_.max_thermal_iterations, 3,
                                      "EHL transient: the steady coupled initial state");
            result_.stats.history.insert(result_.stats.history.end(), s.history.begin(), s.history.end());
        }
    }
    // Time steps: in the Hertz zone the squeeze term pins rho H to its transported old value, so the load is as
    // stiff against H00 as in a dry contact (load-stiffness-scaled H00 step); first-order coarse grids (see
    // SolverOptions::coarse_wedge_order); Gauss-Seidel only where the Poiseuille coefficient reaches the
    // wedge + squeeze one (switch ratio 1): the squeeze term couples every node to the whole deformation,
    // which a point Gauss-Seidel sweep does not see (with 0.3 a moving waviness on 129^2 fell into a
    // period-2 oscillation; with 1 it runs, measured 40 steps).
    opt_.adaptive_load_relaxation = true;
    if (opt_.coarse_wedge_order == 0) opt_.coarse_wedge_order = 1;
    opt_.switch_ratio = std::max(opt_.switch_ratio, 1.0);
    // Thermal / Ree-Eyring factors raise the Poiseuille coefficient in the contact (shear thinning), and with
    // ratio 1 the 129^2 thermal Eyring steps (SRR 0.5, load +-10 %, one node of travel per step) fell into the
    // same period-2 oscillation at step 5 (film +-0.07 %); with 10 they run (20 steps, 7-11 cycles each).
    if (outer_.generalized()) opt_.switch_ratio = std::max(opt_.switch_ratio, 10.0);
    if (opt_.max_film_constant_step <= 0) opt_.max_film_constant_step = 0.01;  // see SolverOptions
    const Level& F = levels_.back();
    rhoH_old_.resize(F.size());
    for (std::size_t k = 0; k < F.size(); ++k) rhoH_old_[k] = F.rho[k] * F.H[k];
    if (first.thermal)  // the initial film temperature (T0 everywhere for a start from separated surfaces)
        T_old_ = outer_.state().T.empty() ? std::vector<double>(F.size() * first.points_across_film, first.fluid.temperature_K)
                                          : outer_.state().T;
    make_result(first);
}

PointContactInput TransientPointContact::effective(const PointContactInput& in) const {
    PointContactInput e = in;
    e.fluid = first_.fluid;
    e.solid_1 = first_.solid_1;
    e.solid_2 = first_.solid_2;
    return e;
}

double TransientPointContact::update_coupled(const PointContactInput& in) {
    Level& F = levels_.back();
    const std::vector<double> eps0 = F.eps_factor, rho0 = F.rho_factor, T0 = outer_.state().T;
    double change = outer_.update(levels_, sc_, in, total_load_);
    ++coupled_updates_;
    if (outer_.generalized())
        change = std::max({change, factor_change(F, eps0, F.eps_factor), factor_change(F, rho0, F.rho_factor)});
    if (in.thermal) {
        const std::vector<double>& T = outer_.state().T;
        double dT = T0.size() == T.size() ? 0.0 : INFINITY;
        for (std::size_t q = 0; q < T0.size() && q < T.size(); ++q) dT = std::max(dT, std::abs(T[q] - T0[q]));
        // in units of the tolerances, so that one number decides
        change = std::max(change / topt_.coupled_tolerance, dT / topt_.temperature_tolerance_K) * topt_.coupled_tolerance;
    }
    return change;
}

MultigridStats TransientPointContact::settle(const PointContactInput& in, SolverOptions& opt, double film_tolerance,
                                             int max_groups, int cycles_per_update, const std::string& where) {
    Level& F = levels_.back();
    MultigridStats stats;
    double prev_c = central_film(F), prev_m = minimum_film(F), prev2_c = prev_c, prev2_m = prev_m;
    bool done = false;
    double last_err = 0.0;
    coupled_updates_ = 0;
    for (int k = 0; k < max_groups && !done; ++k) {
        const double coupled = outer_.active() ? update_coupled(in) : 0.0;
        cycle_finest(levels_, sc_, first_.fluid, opt, stats, cycles_per_update);
        const double cc = central_film(F), mm = minimum_film(F);
        const double load_err = (F.load_rhs - load_integral(F)) / F.load_rhs;
        // The squeeze term stiffens the load against H00 (more so for short steps): a load error that
        // flips sign without shrinking is the H00 loop overshooting (measured: a period-2 oscillation of
        // 0.1 % in the film at dT = 0.047); halve its factor for this and later steps.
        if (load_err * last_err < 0 && std::abs(load_err) > 0.5 * std::abs(last_err))
            opt.load_relaxation = std::max(0.5 * opt.load_relaxation, 1e-3);
        last_err = load_err;
        if (!std::isfinite(cc) || !std::isfinite(mm)) throw SolverError(where + " diverged; " + summarize(stats.history));
        // Converged: the change over two cycles below the tolerance (short waves leave a decaying period-2
        // mode, measured 2.5e-4 relative per cycle at 129 nodes, lambda = 0.375 a) and each change below 10x it.
        const double tol_c = film_tolerance * std::abs(cc), tol_m = film_tolerance * std::abs(mm);
        done = k >= 1 && std::abs(cc - prev2_c) < tol_c && std::abs(mm - prev2_m) < tol_m &&
               std::abs(cc - prev_c) < 10 * tol_c && std::abs(mm - prev_m) < 10 * tol_m && std::abs(load_err) < 1e-3 &&
               coupled <= topt_.coupled_tolerance;
        prev2_c = prev_c;
        prev2_m = prev_m;
        prev_c = cc;
        prev_m = mm;
    }
    if (!done)
        throw SolverError(where + " did not converge in " + std::to_string(max_groups * cycles_per_update) + " cycles; " +
                          summarize(stats.history));
    return stats;
}

void TransientPointContact::set_geometry_and_speed(const PointContactInput& in, double squeeze) {
    const double R = sc_.radius_m, l = sc_.length_m, hs = sc_.film_scale_m();
    // Curvatures at this time in film units (H = gxx X^2 + gyy Y^2 + gxy XY), relative to the reference R.
    const GapCurvature k = gap_curvature(in.radius_x_m, in.radius_y_m, in.entrainment_angle_rad);
    const double gxx = 0.5 * R * k.xx, gyy = 0.5 * R * k.yy, gxy = 0.5 * R * k.xy;
    const double um = 0.5 * (in.speed_1_m_s + in.speed_2_m_s);
    for (Level& L : levels_) {
        for (int j = 0; j < L.ny; ++j)
            for (int i = 0; i < L.nx; ++i) {
                const double X = L.x(i), Y = L.y(j), x = X * l, y = Y * l;
                const double rough = in.profile.at(x, y) + topt_.surface_1_profile.at(x - shift_1_m_, y) +
                                     topt_.surface_2_profile.at(x - shift_2_m_, y);
                L.Hgeo[L.idx(i, j)] = gxx * X * X + gyy * Y * Y + gxy * X * Y + rough / hs;
            }
        L.wedge_factor = um / sc_.mean_speed_m_s;
        L.squeeze = squeeze;
    }
}

const PointContactResult& TransientPointContact::step_to(const PointContactInput& given, double t_s) {
    check_step_input(given, first_);
    require(std::isfinite(t_s) && t_s > t_, "step_to: t_s must be later than the current time " + std::to_string(t_) + " s");
    const PointContactInput in = effective(given);
    const double dt = t_s - t_;
    // Surfaces (and their roughness) move by the trapezoidal integral of their speeds.
    shift_1_m_ += 0.5 * (u1_ + in.speed_1_m_s) * dt;
    shift_2_m_ += 0.5 * (u2_ + in.speed_2_m_s) * dt;
    // d(rho H)/dT = [c0 (rho H)^{n+1} - c1 (rho H)^n + c2 (rho H)^{n-1}] / dT; BDF2 for the step ratio
    // w = dt/dt_prev: c0 = (1 + 2w)/(1 + w), c1 = 1 + w, c2 = w^2/(1 + w); backward Euler: 1, 1, 0.
    const double dT = dt * sc_.mean_speed_m_s / sc_.length_m;
    double c0 = 1.0, c1 = 1.0, c2 = 0.0;
    if (topt_.second_order && !rhoH_older_.empty()) {
        const double w = dt / dt_prev_;
        c0 = (1.0 + 2.0 * w) / (1.0 + w);
        c1 = 1.0 + w;
        c2 = w * w / (1.0 + w);
    }
    set_geometry_and_speed(in, c0 / dT);
    Level& F = levels_.back();
    std::fill(F.f.begin(), F.f.end(), 0.0);
    for (int j = 1; j < F.ny - 1; ++j)
        for (int i = 1; i < F.nx - 1; ++i) {
            const std::size_t k = F.idx(i, j);
            F.f[k] = -(c1 * rhoH_old_[k] - (c2 != 0.0 ? c2 * rhoH_older_[k] : 0.0)) / dT;
        }
    total_load_ = in.load_N / (sc_.hertz_pressure_Pa * sc_.length_m * sc_.length_m);
    F.load_rhs = total_load_;
    if (in.thermal) {  // the film's heat capacity with the same BDF2 weights: c0/dt (T - (c1 T^n - c2 T^{n-1})/c0)
        std::vector<double> history(T_old_.size());
        for (std::size_t q = 0; q < history.size(); ++q)
            history[q] = (c1 * T_old_[q] - (c2 != 0.0 ? c2 * T_older_[q] : 0.0)) / c0;
        outer_.set_time_derivative(c0 / dt, std::move(history));
    }
    update_film_and_coefficients(F, sc_, in.fluid);
    char when[48];
    std::snprintf(when, sizeof when, "%.6g", t_s);
    const std::string where = std::string("EHL transient step to t = ") + when + " s";
    const int group = outer_.active() ? topt_.cycles_per_update : 1;
    MultigridStats stats = settle(in, opt_, topt_.step_tolerance, (topt_.max_cycles_per_step + group - 1) / group, group, where);
    if (!(minimum_film(F) > 0))
        throw SolverError(where + ": non-positive film (the surfaces touch; outside the full-film range); " +
                          summarize(stats.history));
    rhoH_older_.swap(rhoH_old_);
    rhoH_old_.resize(F.size());
    for (std::size_t k = 0; k < F.size(); ++k) rhoH_old_[k] = F.rho[k] * F.H[k];
    if (in.thermal) {
        T_older_.swap(T_old_);
        T_old_ = outer_.state().T;
        const double u_slow = std::min(in.speed_1_m_s, in.speed_2_m_s);
        solid_ratio_ = sc_.length_m / u_slow * relative_input_change(last_in_, in) / dt;
    }
    dt_prev_ = dt;
    t_ = t_s;
    u1_ = in.speed_1_m_s;
    u2_ = in.speed_2_m_s;
    last_in_ = in;
    make_result(in);
    result_.stats = std::move(stats);
    return result_;
}

void TransientPointContact::make_result(const PointContactInput& in) {
    PointContactResult res;
    res.stats = std::move(result_.stats);
    fill_isothermal_result(levels_.back(), in, sc_, res);
    outer_.fill_result(levels_.back(), sc_, in, res);
    res.thermal_iterations = coupled_updates_;
    const double sum_speed = in.speed_1_m_s + in.speed_2_m_s;
    res.moes_M = res.moes_L = 0.0;  // no Moes groups without entrainment
    if (sum_speed > 0 && in.fluid.pressure_viscosity_per_Pa > 0) {
        const auto g = tribology::moes_groups(in.load_N, sum_speed, in.fluid.viscosity_Pa_s,
                                              in.fluid.pressure_viscosity_per_Pa, in.reduced_modulus_Pa, sc_.radius_m);
        res.moes_M = g.M;
        res.moes_L = g.L;
    }
    result_ = std::move(res);
}

std::vector<PointContactResult> solve_point_contact_transient(
    const std::function<PointContactInput(double)>& input_at_s, const std::vector<double>& times_s,
    const GridOptions& grid, const SolverOptions& options, const TransientOptions& transient) {
    require(!times_s.empty(), "times_s: expected at least one time [s]");
    TransientPointContact tc(input_at_s(times_s[0]), times_s[0], grid, options, transient);
    std::vector<PointContactResult> out{tc.current()};
    for (std::size_t n = 1; n < times_s.size(); ++n) out.push_back(tc.step_to(input_at_s(times_s[n]), times_s[n]));
    return out;
}

}  // namespace tribodyn::ehl

// Runs the points of an [ehl] contact case and lays their results out for both front ends.
#include <cmath>
#include <cstdio>
#include <functional>
#include <mutex>
#include <stdexcept>

#include "tribodyn/errors.hpp"
#include "tribodyn/studies/ehl_contact.hpp"
#include "tribodyn/studies/parallel_points.hpp"
#include "tribodyn/tribology/film_formulas.hpp"

namespace tribodyn::studies {

using ehl::PointContactResult;

namespace {
std::string describe_point(const EhlContactCase& c, std::size_t i) {
    const EhlOperatingPoint& p = c.points[i];
    char buf[160];
    std::snprintf(buf, sizeof buf, "point %zu (load %.6g N, u1 %.6g m/s, u2 %.6g m/s, SRR %.4g)", i, p.load_N,
                  p.speed_1_m_s, p.speed_2_m_s, p.slide_roll_ratio());
    return buf;
}
}  // namespace

ehl::PointContactInput ehl_contact_input(const EhlContactCase& c, std::size_t i) {
    if (i >= c.points.size())
        throw InputError("point index " + std::to_string(i) + " out of range: the case has " +
                         std::to_string(c.points.size()) + " points");
    ehl::PointContactInput in = c.contact;
    in.load_N = c.points[i].load_N;
    in.speed_1_m_s = c.points[i].speed_1_m_s;
    in.speed_2_m_s = c.points[i].speed_2_m_s;
    return in;
}

PointContactResult run_ehl_contact_point(const EhlContactCase& c, std::size_t i, const ehl::CycleHook& on_cycle) {
    const ehl::PointContactInput in = ehl_contact_input(c, i);
    ehl::SolverOptions options = c.solver;
    options.on_cycle = on_cycle;
    try {
        return ehl::solve_point_contact(in, c.grid, options);
    } catch (const SolverError& e) {
        throw SolverError(c.source_name + ": " + describe_point(c, i) + ": " + e.what());
    } catch (const InputError& e) {
        throw InputError(c.source_name + ": " + describe_point(c, i) + ": " + e.what());
    }
}

std::vector<PointContactResult> run_ehl_contact_case(const EhlContactCase& c, unsigned threads,
                                                     const std::function<void(double, std::size_t)>& progress) {
    std::vector<PointContactResult> out(c.points.size());
    if (!progress) {
        for_each_point(c.points.size(), threads, [&](std::size_t i) { out[i] = run_ehl_contact_point(c, i); });
        return out;
    }
    // Fractions done of every point (1 once finished), reported together; one lock for the fractions and the
    // caller's callback (for_each_point's own lock covers only its per-point call).
    std::vector<double> fraction(c.points.size(), 0.0);
    std::mutex m;
    double reported = 0.0;
    auto report = [&](std::size_t i, double f, bool always) {
        std::lock_guard<std::mutex> lock(m);
        fraction[i] = f;
        double done = 0.0;
        for (double x : fraction) done += x;
        // At most ~100 calls per case whatever the cycle rate (and the same calls in every serial run).
        if (!always && done - reported < 0.01 * double(c.points.size())) return;
        reported = done;
        progress(done, c.points.size());
    };
    for_each_point(c.points.size(), threads, [&](std::size_t i) {
        out[i] = run_ehl_contact_point(c, i, [&, i](const ehl::SolveProgress& p) { report(i, p.fraction, false); });
        report(i, 1.0, true);
    });
    return out;
}

ResultSet ehl_contact_results(const EhlContactCase& c, const std::vector<PointContactResult>& res,
                              const std::string& producer) {
    if (res.size() != c.points.size() || res.empty())
        throw std::logic_error("ehl_contact_results: one result per point expected");
    const PointContactResult& r0 = res.front();
    for (const auto& r : res)  // the grid is fixed in Hertz half-widths, so every point shares it
        if (r.nx != r0.nx || r.ny != r0.ny) throw std::logic_error("ehl_contact_results: points on different grids");
    const std::size_t n = res.size(), cells = std::size_t(r0.nx) * std::size_t(r0.ny);
    ResultSet s;
    s.dimension("point", n);
    s.dimension("y", std::size_t(r0.ny));
    s.dimension("x", std::size_t(r0.nx));
    std::vector<long long> index;
    for (std::size_t i = 0; i < n; ++i) index.push_back((long long)i);
    s.add_integers("point", {"point"}, index, "1", "operating point (see sweep_variable)");
    std::vector<double> X, Y;
    for (double x : r0.x_m) X.push_back(x / r0.hertz_half_width_x_m);
    for (double y : r0.y_m) Y.push_back(y / r0.hertz_half_width_x_m);
    s.add("x", {"x"}, X, "1", "x / a along the entrainment (a: Hertz half-width along x; a = hertz_half_width_x)");
    s.add("y", {"y"}, Y, "1", "y / a across the entrainment");

    auto per_point = [&](const char* name, const char* units, const char* ln,
                         const std::function<double(std::size_t)>& get) {
        std::vector<double> d;
        for (std::size_t i = 0; i < n; ++i) d.push_back(get(i));
        s.add(name, {"point"}, d, units, ln);
    };
    auto field = [&](const char* name, const char* units, const char* ln,
                     const std::vector<double> PointContactResult::*member) {
        if ((r0.*member).empty()) return;  // the model does not compute it (thermal / mixed only)
        std::vector<double> d;
        d.reserve(n * cells);
        for (const auto& r : res) d.insert(d.end(), (r.*member).begin(), (r.*member).end());
        s.add(name, {"point", "y", "x"}, d, units, ln);
    };
    const auto& P = c.points;
    per_point("normal_load", "N", "normal load w", [&](auto i) { return P[i].load_N; });
    per_point("speed_1", "m/s", "surface 1 speed along the entrainment", [&](auto i) { return P[i].speed_1_m_s; });
    per_point("speed_2", "m/s", "surface 2 speed along the entrainment", [&](auto i) { return P[i].speed_2_m_s; });
    per_point("mean_speed", "m/s", "mean entrainment speed (u1 + u2)/2", [&](auto i) { return P[i].mean_speed_m_s(); });
    per_point("slide_roll_ratio", "1", "(u1 - u2) / u_m", [&](auto i) { return P[i].slide_roll_ratio(); });

    field("pressure", "Pa", "pressure", &PointContactResult::pressure_Pa);
    field("film", "m", "film thickness", &PointContactResult::film_m);
    field("traction", "Pa", "mean surface shear stress", &PointContactResult::traction_Pa);
    field("asperity_pressure", "Pa", "Greenwood-Tripp asperity pressure", &PointContactResult::asperity_pressure_Pa);
    field("temperature_mid", "K", "mid-film temperature", &PointContactResult::temperature_mid_K);
    field("temperature_surface_1", "K", "surface 1 temperature", &PointContactResult::temperature_surface_1_K);
    field("temperature_surface_2", "K", "surface 2 temperature", &PointContactResult::temperature_surface_2_K);

    using R = PointContactResult;
    const std::tuple<const char*, const char*, const char*, double R::*> scalars[] = {
        {"central_film", "m", "film at the Hertz centre", &R::central_film_m},
        {"minimum_film", "m", "minimum film over the grid", &R::minimum_film_m},
        {"max_pressure", "Pa", "maximum pressure", &R::max_pressure_Pa},
        {"load_integral", "N", "integral of the pressure (fluid + asperity)", &R::load_integral_N},
        {"friction_force", "N", "friction force (thermal / non-Newtonian: integral of the surface shear)", &R::friction_force_N},
        {"friction_coefficient", "1", "friction_force / load", &R::friction_coefficient},
        {"heat_generated", "W", "shear dissipation", &R::heat_generated_W},
        {"max_temperature_rise", "K", "maximum temperature rise over film and surfaces (thermal only)", &R::max_temperature_rise_K},
        {"asperity_load", "N", "Greenwood-Tripp asperity load (mixed only)", &R::asperity_load_N},
        {"asperity_load_share", "1", "asperity load / applied load (mixed only)", &R::asperity_load_share},
        {"asperity_friction", "N", "boundary friction of the asperities (mixed only)", &R::asperity_friction_N},
        {"hertz_pressure", "Pa", "dry Hertz maximum pressure", &R::hertz_pressure_Pa},
        {"hertz_half_width_x", "m", "Hertz half-width a along the entrainment", &R::hertz_half_width_x_m},
        {"hertz_half_width_y", "m", "Hertz half-width b across the entrainment", &R::hertz_half_width_y_m},
        {"moes_M", "1", "Moes load parameter (sum speed)", &R::moes_M},
        {"moes_L", "1", "Moes lubricant parameter (sum speed)", &R::moes_L},
        {"film_constant", "1", "dimensionless film constant H00", &R::film_constant},
        {"solve_seconds", "s", "wall time of the solve", &R::solve_seconds},
    };
    for (const auto& [name, units, ln, m] : scalars) per_point(name, units, ln, [&, m = m](auto i) { return res[i].*m; });
    per_point("thermal_iterations", "1", "outer temperature iterations (thermal / non-Newtonian)",
              [&](auto i) { return double(res[i].thermal_iterations); });
    per_point("fine_sweeps", "1", "relaxation sweeps on the finest grid", [&](auto i) { return double(res[i].stats.fine_sweeps); });
    per_point("work_units", "1", "relaxation work in finest-grid sweeps", [&](auto i) { return res[i].stats.work_units; });
    per_point("cycles_on_finest", "1", "multigrid cycles on the finest grid", [&](auto i) { return double(res[i].stats.cycles_on_finest); });
    // Convergence reached by each point (issue 11): the grid-convergence estimate and the residual against the
    // truncation error the stop test required it to reach.
    using St = ehl::MultigridStats;
    const std::tuple<const char*, const char*, double St::*> convergence[] = {
        {"grid_change_central", "relative change of the central film from the next coarser grid (grid-convergence estimate)",
         &St::grid_change_central},
        {"grid_change_minimum", "relative change of the minimum film from the next coarser grid", &St::grid_change_minimum},
        {"final_residual", "RMS Reynolds residual of the finest grid at the stop", &St::final_residual},
        {"truncation_error", "estimated RMS truncation error of the finest grid (FAS tau / 3)", &St::truncation_error},
        {"algebraic_error_central", "estimated relative algebraic error left in the central film", &St::algebraic_error_central},
    };
    for (const auto& [name, ln, m] : convergence) per_point(name, "1", ln, [&, m = m](auto i) { return res[i].stats.*m; });
    // Independent reference: the isothermal Hamrock-Dowson (1977) fit (meaningful for entrainment along
    // Rx, angle 0), with the exact Hertz ellipticity k = b/a (1 for a circle, as in formulas.md's worked
    // example; the Hamrock-Brewe approximation would give 1.0339 and a 1 % thicker film).
    auto hd = [&](auto formula) {
        return [&, formula](std::size_t i) {
            const double k = tribology::hertz_point_contact(P[i].load_N, c.contact.reduced_modulus_Pa,
                                                            c.contact.radius_x_m, c.contact.radius_y_m).ellipticity;
            return formula(P[i].load_N, P[i].mean_speed_m_s(), c.contact.fluid.viscosity_Pa_s,
                           c.contact.fluid.pressure_viscosity_per_Pa, c.contact.reduced_modulus_Pa,
                           c.contact.radius_x_m, k);
        };
    };
    per_point("hamrock_dowson_central_film", "m", "Hamrock-Dowson (1977) isothermal central film, same inputs",
              hd(tribology::hamrock_dowson_central_film_m));
    per_point("hamrock_dowson_minimum_film", "m", "Hamrock-Dowson (1977) isothermal minimum film, same inputs",
              hd(tribology::hamrock_dowson_minimum_film_m));

    add_case_attributes(s, "ehl_contact", c.title, c.text, c.source_name, producer);
    s.attribute("sweep_variable", c.sweep_variable);
    s.attribute("reduced_modulus", c.contact.reduced_modulus_Pa);
    s.attribute("radius_x", c.contact.radius_x_m);
    s.attribute("radius_y", c.contact.radius_y_m);
    s.attribute("entrainment_angle", c.contact.entrainment_angle_rad);
    s.attribute_integer("thermal", c.contact.thermal ? 1 : 0);
    s.attribute_integer("non_newtonian", c.contact.non_newtonian ? 1 : 0);
    s.attribute_integer("mixed", c.contact.mixed ? 1 : 0);
    s.attribute("residual_fraction", c.solver.residual_fraction);
    s.attribute("algebraic_fraction", c.solver.algebraic_fraction);
    s.attribute("film_tolerance", c.solver.film_tolerance);
    s.attribute("thermal_tolerance", c.solver.thermal_tolerance);
    s.attribute("convergence",
                "each point stopped when its finest-grid residual was <= residual_fraction x the estimated truncation "
                "error, the estimated algebraic film error < algebraic_fraction x the change from the next coarser "
                "grid (and < film_tolerance x the film) and the load balanced to 1e-3; grid_change_* is that change");
    return s;
}

}  // namespace tribodyn::studies

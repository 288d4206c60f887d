// Python bindings of the engine's tribology interface (tribology/contact_model.hpp): the three contact
// models behind it and their evaluation along a path of contact (studies/contact_path.hpp) on C++ threads
// with the GIL released. Models are C++ objects only (no Python subclasses), so the threads never call back
// into Python.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "expose.hpp"
#include "tribodyn/ehl/contact_model.hpp"
#include "tribodyn/errors.hpp"
#include "tribodyn/hypoid/contact_model.hpp"
#include "tribodyn/studies/contact_path.hpp"
#include "tribodyn/studies/ehl_contact.hpp"
#include "tribodyn/tribology/contact_model.hpp"

namespace py = pybind11;
using namespace pybind11::literals;

namespace tribodyn::bindings {
namespace {
namespace tr = tribodyn::tribology;
using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// One argument of evaluate_contact_path: its name, its array and the field of the conditions it fills.
struct ConditionArgument {
    const char* name;
    const Array& values;
    double tr::ContactConditions::*field;
};

/// Conditions from equal-length (or length-1, broadcast) 1-D arrays; InputError names the argument.
std::vector<tr::ContactConditions> read_conditions(const std::vector<ConditionArgument>& args) {
    std::size_t n = 1;
    for (const auto& a : args) {
        if (a.values.ndim() > 1) throw InputError(std::string(a.name) + ": expected a number or a 1-D array");
        const std::size_t m = static_cast<std::size_t>(a.values.size());
        if (m != 1 && n != 1 && m != n)
            throw InputError(std::string(a.name) + ": length " + std::to_string(m) + " does not match the other arrays (" +
                             std::to_string(n) + ")");
        if (m != 1) n = m;
    }
    std::vector<tr::ContactConditions> out(n);
    for (const auto& a : args)
        for (std::size_t i = 0; i < n; ++i) out[i].*a.field = a.values.data()[a.values.size() == 1 ? 0 : i];
    return out;
}

/// evaluate_contact_path's gap_profiles: None, or one None / (s_m, gap_m) per position.
std::vector<ehl::AxisGapProfile> read_gap_profiles(const py::object& profiles, std::size_t n) {
    std::vector<ehl::AxisGapProfile> out;
    if (profiles.is_none()) return out;
    const auto list = profiles.cast<py::sequence>();
    if (static_cast<std::size_t>(list.size()) != n)
        throw InputError("gap_profiles: expected one entry per position (" + std::to_string(n) + "), got " +
                         std::to_string(list.size()));
    out.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const py::object item = list[i];
        if (item.is_none()) continue;
        const auto pair = item.cast<std::pair<std::vector<double>, std::vector<double>>>();
        out[i] = ehl::AxisGapProfile{pair.first, pair.second};
        out[i].validate();
    }
    return out;
}

py::dict responses_dict(const std::vector<tr::ContactResponse>& r) {
    const py::ssize_t n = static_cast<py::ssize_t>(r.size());
    py::dict out;
    auto column = [&](const char* name, double tr::ContactResponse::*field) {
        py::array_t<double> a(n);
        for (py::ssize_t i = 0; i < n; ++i) a.mutable_at(i) = r[static_cast<std::size_t>(i)].*field;
        out[name] = a;
    };
    column("central_film_m", &tr::ContactResponse::central_film_m);
    column("minimum_film_m", &tr::ContactResponse::minimum_film_m);
    column("lambda", &tr::ContactResponse::lambda);
    column("max_pressure_Pa", &tr::ContactResponse::max_pressure_Pa);
    column("friction_N", &tr::ContactResponse::friction_N);
    column("friction_coefficient", &tr::ContactResponse::friction_coefficient);
    column("asperity_load_share", &tr::ContactResponse::asperity_load_share);
    column("power_loss_W", &tr::ContactResponse::power_loss_W);
    column("max_temperature_rise_K", &tr::ContactResponse::max_temperature_rise_K);
    return out;
}

}  // namespace

void expose_contact_models(py::module_& m) {
    py::class_<tr::ContactModel, std::shared_ptr<tr::ContactModel>>(
        m, "ContactModel", "One tooth contact: conditions in, film / friction / loss out (the engine's tribology interface).")
        .def_property_readonly("name", &tr::ContactModel::name);
    py::class_<tr::LineContactAdapter, tr::ContactModel, std::shared_ptr<tr::LineContactAdapter>>(
        m, "LineContact", "The planetary paper's analytical mixed-EHL line contact behind ContactModel.")
        .def(py::init([](const tr::Lubricant& l, const tr::Solid& a, const tr::Solid& b, const tr::Roughness& r,
                         const tr::LineContactOptions& o) { return tr::LineContactAdapter(tr::LineContactModel(l, a, b, r, o)); }),
             "lubricant"_a, "solid_1"_a, "solid_2"_a, "roughness"_a, "options"_a = tr::LineContactOptions{});
    py::class_<hypoid::AnalyticalPointContact, tr::ContactModel, std::shared_ptr<hypoid::AnalyticalPointContact>>(
        m, "AnalyticalPointContact", "The hypoid paper's analytical mixed-EHL point contact behind ContactModel.")
        .def(py::init([](const tr::Lubricant& l, const tr::Solid& a, const tr::Solid& b, const tr::Roughness& r, bool thermal) {
                 return hypoid::AnalyticalPointContact(hypoid::PointContactModel(l, a, b, r, thermal));
             }),
             "lubricant"_a, "solid_1"_a, "solid_2"_a, "roughness"_a, "inlet_thermal_reduction"_a = false);
    py::class_<ehl::NumericalPointContact, tr::ContactModel, std::shared_ptr<ehl::NumericalPointContact>>(
        m, "NumericalPointContact",
        "The multigrid EHL point contact behind ContactModel; lubricant, solids, switches, grid and solver options "
        "from an [ehl] case (its load and speeds are replaced by each position's).")
        .def(py::init([](const studies::EhlContactCase& c, bool warm_start) {
                 ehl::WarmStartOptions w;
                 w.enabled = warm_start;
                 return std::make_shared<ehl::NumericalPointContact>(c.contact, c.grid, c.solver, w);
             }),
             "case"_a, "warm_start"_a = true,
             "warm_start: start each solve from the stored converged state of the nearest previous conditions when they "
             "are close (the same contact in the next coupled iteration; docs/ehl.md \"Warm start\").")
        .def_property(
            "warm_start", [](const ehl::NumericalPointContact& m) { return m.warm_start_options().enabled; },
            &ehl::NumericalPointContact::set_warm_start, "Warm start on / off (off also drops the stored states).")
        .def_property(
            "warm_start_limits",
            [](const ehl::NumericalPointContact& m) {
                const auto& w = m.warm_start_options();
                return py::dict("load"_a = w.max_load_change, "radius"_a = w.max_radius_change,
                                "speed"_a = w.max_speed_change, "sliding"_a = w.max_sliding_change,
                                "angle_rad"_a = w.max_angle_change_rad, "capacity"_a = w.capacity);
            },
            [](ehl::NumericalPointContact& m, const py::dict& d) {
                ehl::WarmStartOptions w = m.warm_start_options();
                for (const auto& [key, value] : d) {
                    const std::string k = py::str(key);
                    if (k == "load") w.max_load_change = value.cast<double>();
                    else if (k == "radius") w.max_radius_change = value.cast<double>();
                    else if (k == "speed") w.max_speed_change = value.cast<double>();
                    else if (k == "sliding") w.max_sliding_change = value.cast<double>();
                    else if (k == "angle_rad") w.max_angle_change_rad = value.cast<double>();
                    else if (k == "capacity") w.capacity = value.cast<std::size_t>();
                    else
                        throw InputError("warm_start_limits: unknown key '" + k +
                                         "' (expected load, radius, speed, sliding, angle_rad, capacity)");
                }
                m.set_warm_start_options(w);
            },
            "When a stored state may start a solve (ehl/contact_model.hpp WarmStartOptions): a dict of the largest "
            "|ln(w/w0)| (load), |ln(R/R0)| (radius, Rx and Ry), |ln(u/u0)| (speed), |(u1-u2) - (u1-u2)0| / u_m "
            "(sliding), angle change [rad] (angle_rad) and the states kept (capacity); assign a dict with any of them.")
        .def(
            "copy", [](const ehl::NumericalPointContact& m) { return std::make_shared<ehl::NumericalPointContact>(m); },
            "An independent model with the same configuration and (shared, read-only) stored states and statistics.")
        .def(
            "solve",
            [](const ehl::NumericalPointContact& model, double load_N, double radius_x_m, double radius_y_m,
               double entrainment_speed_m_s, double sliding_speed_m_s, double entrainment_angle_rad,
               const std::vector<double>& gap_s_m, const std::vector<double>& gap_m) {
                tr::ContactConditions c;
                c.load_N = load_N;
                c.radius_x_m = radius_x_m;
                c.radius_y_m = radius_y_m;
                c.entrainment_speed_m_s = entrainment_speed_m_s;
                c.sliding_speed_m_s = sliding_speed_m_s;
                c.entrainment_angle_rad = entrainment_angle_rad;
                const ehl::AxisGapProfile gap{gap_s_m, gap_m};
                ehl::PointContactResult r;
                {
                    py::gil_scoped_release release;
                    r = model.solve(c, gap);
                }
                const auto field = [&](const std::vector<double>& v) {
                    py::array_t<double> a({py::ssize_t(r.ny), py::ssize_t(r.nx)});
                    std::copy(v.begin(), v.end(), a.mutable_data());
                    return a;
                };
                int finest = 0, cycles = 0;
                for (const auto& h : r.stats.history) finest = std::max(finest, h.level);
                for (const auto& h : r.stats.history) cycles += h.level == finest;
                return py::dict("x_m"_a = r.x_m, "y_m"_a = r.y_m, "pressure_Pa"_a = field(r.pressure_Pa),
                                "film_m"_a = field(r.film_m), "central_film_m"_a = r.central_film_m,
                                "minimum_film_m"_a = r.minimum_film_m, "max_pressure_Pa"_a = r.max_pressure_Pa,
                                "friction_coefficient"_a = r.friction_coefficient,
                                "hertz_half_width_x_m"_a = r.hertz_half_width_x_m, "warm_started"_a = r.warm_started,
                                "cycles_on_finest"_a = cycles, "outer_iterations"_a = r.thermal_iterations,
                                "solve_seconds"_a = r.solve_seconds);
            },
            "load_N"_a, "radius_x_m"_a, "radius_y_m"_a, "entrainment_speed_m_s"_a, "sliding_speed_m_s"_a = 0.0,
            "entrainment_angle_rad"_a = 0.0, "gap_s_m"_a = std::vector<double>{}, "gap_m"_a = std::vector<double>{},
            "One evaluation (warm start as evaluate) with its fields: x_m (nx,), y_m (ny,), pressure_Pa and film_m "
            "(ny, nx), central / minimum film, max pressure, friction coefficient, the Hertz half-width along x, "
            "warm_started, cycles_on_finest, outer_iterations, solve_seconds. gap_s_m, gap_m: a gap change along the "
            "Rx axis (AxisGapProfile; empty: none).")
        .def("clear_warm_start", &ehl::NumericalPointContact::clear_warm_start,
             "Drop the stored states and zero the warm-start statistics.")
        .def_property_readonly(
            "warm_start_statistics",
            [](const ehl::NumericalPointContact& m) {
                const ehl::WarmStartStatistics s = m.warm_start_statistics();
                py::dict d;
                d["warm"] = s.warm;
                d["cold"] = s.cold;
                d["fallbacks"] = s.fallbacks;
                d["stored"] = s.stored;
                d["warm_cycles"] = s.warm_cycles;
                d["cold_cycles"] = s.cold_cycles;
                d["warm_outer_iterations"] = s.warm_outer_iterations;
                d["cold_outer_iterations"] = s.cold_outer_iterations;
                d["warm_seconds"] = s.warm_seconds;
                d["cold_seconds"] = s.cold_seconds;
                return d;
            },
            "Solves since construction / clear_warm_start(): warm (from a stored state), cold, fallbacks (warm solves "
            "that failed and were repeated cold, also counted in cold), stored (states held); totals of the converged warm / "
            "cold solves: *_cycles (finest grid), *_outer_iterations, *_seconds (wall).");
    m.def(
        "evaluate_contact_path",
        [](const tr::ContactModel& model, const Array& load_N, const Array& radius_x_m, const Array& radius_y_m,
           const Array& entrainment_speed_m_s, const Array& sliding_speed_m_s, const Array& entrainment_angle_rad,
           const Array& face_width_m, unsigned threads, const py::object& gap_profiles) {
            using C = tr::ContactConditions;
            const auto conditions = read_conditions({{"load_N", load_N, &C::load_N},
                                                     {"radius_x_m", radius_x_m, &C::radius_x_m},
                                                     {"radius_y_m", radius_y_m, &C::radius_y_m},
                                                     {"entrainment_speed_m_s", entrainment_speed_m_s, &C::entrainment_speed_m_s},
                                                     {"sliding_speed_m_s", sliding_speed_m_s, &C::sliding_speed_m_s},
                                                     {"entrainment_angle_rad", entrainment_angle_rad, &C::entrainment_angle_rad},
                                                     {"face_width_m", face_width_m, &C::face_width_m}});
            const auto gaps = read_gap_profiles(gap_profiles, conditions.size());
            const auto* numerical = dynamic_cast<const ehl::NumericalPointContact*>(&model);
            if (!gaps.empty() && !numerical)
                throw InputError("gap_profiles: only the numerical EHL point contact (NumericalPointContact) has a gap; "
                                 "got " + model.name());
            std::vector<tr::ContactResponse> r;
            {
                py::gil_scoped_release release;
                r = gaps.empty() ? studies::evaluate_along_path(model, conditions, threads)
                                 : studies::evaluate_along_path(conditions, threads, [&](std::size_t i) {
                                       return numerical->evaluate(conditions[i], gaps[i]);
                                   });
            }
            return responses_dict(r);
        },
        "model"_a, "load_N"_a, "radius_x_m"_a, "radius_y_m"_a, "entrainment_speed_m_s"_a, "sliding_speed_m_s"_a,
        "entrainment_angle_rad"_a = 0.0, "face_width_m"_a = 0.0, "threads"_a = 0, "gap_profiles"_a = py::none(),
        R"(Evaluate a ContactModel at every position (1-D arrays of equal length, or scalars broadcast).

Speeds: u_m = (u1 + u2)/2 >= 0 and the sliding speed u1 - u2 (signed) [m/s]; radii [m] (radius_y_m = inf for
a line contact, which needs face_width_m > 0); angle between the entrainment and the Rx axis [rad]. Runs on
`threads` C++ threads (0: all cores) with the GIL released. Returns a dict of arrays: central_film_m,
minimum_film_m, lambda, max_pressure_Pa, friction_N, friction_coefficient, asperity_load_share, power_loss_W,
max_temperature_rise_K (NaN where a model does not compute a quantity). InputError / SolverError name the
failing position and its conditions. gap_profiles (NumericalPointContact only): None, or per position None or
(s_m, gap_m) arrays, a gap change [m] along the Rx axis, s [m] from the Hertz centre in the entrainment's sense
(ehl/contact_model.hpp AxisGapProfile).)");
}

}  // namespace tribodyn::bindings

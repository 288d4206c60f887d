// Python bindings of the double-helical coupled iteration's building blocks (studies/double_helical_path.hpp,
// double_helical_point.hpp): the Python coordinator (tribodyn.double_helical) runs the same steps as
// tribodyn-run, with any contact model.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "expose.hpp"
#include "tribodyn/errors.hpp"
#include "tribodyn/studies/double_helical_point.hpp"
#include "tribodyn/studies/double_helical_results.hpp"
#include "tribodyn/studies/double_helical_wear_gap.hpp"

namespace py = pybind11;
using namespace pybind11::literals;

namespace tribodyn::bindings {

using dynamics::DoubleHelicalPlanetaryModel;
using studies::DoubleHelicalCase;
using studies::mesh_type_from_name;
using Vec = std::vector<double>;

namespace {

py::array_t<double> array(const Vec& v) { return py::array_t<double>(py::ssize_t(v.size()), v.data()); }

py::array_t<double> rows(const std::vector<Vec>& m) {  // [mesh][sample] -> (sample, mesh)
    const size_t nm = m.size(), ns = nm ? m[0].size() : 0;
    py::array_t<double> a({py::ssize_t(ns), py::ssize_t(nm)});
    auto r = a.mutable_unchecked<2>();
    for (size_t i = 0; i < nm; ++i)
        for (size_t k = 0; k < ns; ++k) r(py::ssize_t(k), py::ssize_t(i)) = m[i][k];
    return a;
}

py::dict conditions_dict(const studies::PathConditions& c) {
    return py::dict("load_N"_a = array(c.load_N), "radius_x_m"_a = array(c.radius_x_m),
                    "radius_y_m"_a = array(c.radius_y_m), "entrainment_speed_m_s"_a = array(c.entrainment_speed_m_s),
                    "sliding_speed_m_s"_a = array(c.sliding_speed_m_s),
                    "entrainment_angle_rad"_a = array(c.entrainment_angle_rad),
                    "surface_speed_1_m_s"_a = array(c.surface_speed_1_m_s),
                    "surface_speed_2_m_s"_a = array(c.surface_speed_2_m_s));
}

}  // namespace

void expose_double_helical_study(py::module_& m) {
    m.attr("double_helical_amplitude_tolerance") = studies::double_helical_amplitude_tolerance;
    m.def(
        "double_helical_positions",
        [](const DoubleHelicalPlanetaryModel& model, const std::string& type, int count) {
            return array(studies::path_positions(model, mesh_type_from_name(type), count));
        },
        "model"_a, "mesh_type"_a, "count"_a, "`count` path positions [m]: the centres of equal bins of the path.");
    m.def(
        "double_helical_path_loads",
        [](const dynamics::ContactLines& lines, const Vec& force, const Vec& cycle, const Vec& x) {
            studies::PathLoads p;
            {
                py::gil_scoped_release release;
                p = studies::path_loads(lines, force, cycle, x);
            }
            return py::dict("q_mean"_a = array(p.q_mean_N_m), "q_max"_a = array(p.q_max_N_m),
                            "w_mean"_a = array(p.w_mean_N), "w_max"_a = array(p.w_max_N));
        },
        "lines"_a, "force_N"_a, "cycle"_a, "x_m"_a,
        "Mean and largest line load q [N/m] and pair load W [N] at path positions x [m] over the samples of one "
        "half-mesh's force and cycle (uniform load per unit line length).");
    m.def(
        "double_helical_path_conditions",
        [](const DoubleHelicalPlanetaryModel& model, const std::string& type, const Vec& x, const Vec& load,
           double ellipse_ratio, const Vec& curvature) {
            return conditions_dict(
                studies::path_conditions(model, mesh_type_from_name(type), x, load, ellipse_ratio, curvature));
        },
        "model"_a, "mesh_type"_a, "x_m"_a, "load_N"_a, "ellipse_ratio"_a, "wear_curvature_per_m"_a = Vec{},
        "Contact conditions of the crowned tooth pairs at path positions (studies/double_helical_path.hpp).");
    m.def(
        "double_helical_thermal_deviation",
        [](const DoubleHelicalCase& c, const Vec& radius_x, const Vec& entrainment, const Vec& q, const Vec& dT) {
            studies::PathConditions pc;
            pc.radius_x_m = radius_x;
            pc.entrainment_speed_m_s = entrainment;
            require(entrainment.size() == radius_x.size(), "thermal deviation: one entrainment speed per radius");
            return array(studies::thermal_deviation(c, pc, q, dT));
        },
        "data"_a, "radius_x_m"_a, "entrainment_speed_m_s"_a, "line_load_N_m"_a, "temperature_rise_K"_a,
        "Thermal expansion of both flanks as a (negative) profile deviation [m] per position.");
    m.def(
        "double_helical_set_friction",
        [](const DoubleHelicalPlanetaryModel& model, const std::string& type, const Vec& x, const Vec& mu) {
            studies::set_path_friction(model, mesh_type_from_name(type), x, mu);
        },
        "model"_a, "mesh_type"_a, "x_m"_a, "mu"_a, "mu(x) into every friction table of the mesh type.");
    m.def(
        "double_helical_set_deviation",
        [](const DoubleHelicalPlanetaryModel& model, const std::string& type, const Vec& x, const Vec& e) {
            studies::set_path_deviation(model, mesh_type_from_name(type), x, e);
        },
        "model"_a, "mesh_type"_a, "x_m"_a, "e_m"_a, "Profile deviation e(x) [m] on every half-mesh of the type.");
    m.def(
        "double_helical_path_per_flank_arc",
        [](const DoubleHelicalPlanetaryModel& model, const std::string& type, double x) {
            const auto k = studies::path_per_flank_arc(model, mesh_type_from_name(type), x);
            return py::make_tuple(k[0], k[1]);
        },
        "model"_a, "mesh_type"_a, "x_m"_a,
        "(k_1, k_2): path length per flank arc length v / u_f of the two flanks at path position x [m] "
        "(studies/double_helical_wear_gap.hpp).");
    m.def(
        "double_helical_wear_gap_profiles",
        [](const DoubleHelicalPlanetaryModel& model, const std::string& type, const Vec& x, const Vec& d1, const Vec& d2,
           int nodes) {
            const auto p = studies::wear_gap_profiles(model, mesh_type_from_name(type), {x, d1, d2}, nodes);
            py::list out;
            for (const auto& g : p)
                out.append(g.empty() ? py::object(py::none()) : py::object(py::make_tuple(array(g.s_m), array(g.gap_m))));
            return out;
        },
        "model"_a, "mesh_type"_a, "x_m"_a, "depth_1_m"_a, "depth_2_m"_a, "nodes"_a = 4097,
        "The worn flanks' gap change along the Rx axis at each position x [m] from the depths [m] of flank 1 (gear 1) "
        "and flank 2 (gear 2) there: a list of (s_m, gap_m) arrays, None where the gap is zero "
        "(studies/double_helical_wear_gap.hpp; the gap_profiles of evaluate_contact_path).");
    m.def(
        "double_helical_wear_gap_curvature",
        [](const DoubleHelicalPlanetaryModel& model, const std::string& type, const Vec& x, const Vec& d1, const Vec& d2) {
            return array(studies::wear_gap_curvature(model, mesh_type_from_name(type), {x, d1, d2}));
        },
        "model"_a, "mesh_type"_a, "x_m"_a, "depth_1_m"_a, "depth_2_m"_a,
        "Curvature [1/m] of the same gap at each position (the wear_curvature_per_m of double_helical_path_conditions).");
    m.def(
        "double_helical_dynamics",
        [](const DoubleHelicalPlanetaryModel& model, const DoubleHelicalCase& c, int samples_per_cycle) {
            studies::DoubleHelicalRecord r;
            {
                py::gil_scoped_release release;
                r = studies::run_double_helical_dynamics(model, c, samples_per_cycle);
            }
            return py::dict("mesh"_a = r.mesh_names, "time"_a = array(r.time_s), "force"_a = rows(r.force_N),
                            "cycle"_a = rows(r.cycle), "dte_min"_a = array(r.dte_min_m), "dte_max"_a = array(r.dte_max_m),
                            "acceleration_min"_a = array(r.acceleration_min_m_s2),
                            "acceleration_max"_a = array(r.acceleration_max_m_s2),
                            "force_mean"_a = array(r.force_mean_N), "steps"_a = r.stats.steps,
                            "rhs_evaluations"_a = r.stats.rhs_evaluations);
        },
        "model"_a, "data"_a, "samples_per_cycle"_a = 0,
        "Settle + record mesh cycles of the data's simulation: mesh force and cycle at the samples (sample, mesh) "
        "and per mesh the DTE / acceleration extremes and the mean force from the dense output.");
}

}  // namespace tribodyn::bindings

// Python bindings of the planetary HEV study: case loading/validation, one operating point, modes.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "expose.hpp"
#include "result_set.hpp"
#include "tribodyn/dynamics/modal.hpp"
#include "tribodyn/errors.hpp"
#include "tribodyn/studies/planetary_hev.hpp"
#include "tribodyn/studies/planetary_results.hpp"

namespace py = pybind11;
using namespace pybind11::literals;

namespace tribodyn::bindings {
namespace {
using studies::PlanetaryHevCase;

// The equations of one operating point as a first-order ODE y' = f(t, y), y = [q_free; v_free], for
// comparing integrators (benchmarks/planetary: SciPy's solve_ivp on the same right-hand side).
struct PlanetaryOde {
    dynamics::PlanetaryModel model;
    std::vector<int> free;
    Eigen::VectorXd q, v, f;
    PlanetaryOde(const PlanetaryHevCase& c, const std::string& mode, double speed)
        : model(studies::build_planetary_hev_model(c, mode, speed)), free(model.system.free_dofs()) {
        q.setZero(model.system.n_dof()); v = q; f = q;
    }
    Eigen::VectorXd rhs(double t, const Eigen::VectorXd& y) {
        const int nf = static_cast<int>(free.size());
        if (y.size() != 2 * nf) throw InputError("PlanetaryOde.rhs: y must have " + std::to_string(2 * nf) + " entries");
        for (int i = 0; i < nf; ++i) { q[free[i]] = y[i]; v[free[i]] = y[nf + i]; }
        model.system.forces(t, q, v, f);
        Eigen::VectorXd d(2 * nf);
        for (int i = 0; i < nf; ++i) {
            d[i] = y[nf + i];
            d[nf + i] = f[free[i]] / model.system.dofs()[free[i]].inertia;
        }
        return d;
    }
};
}  // namespace

void expose_planetary(py::module_& m) {
    py::class_<PlanetaryHevCase>(m, "PlanetaryHevCase",
                                 "A validated planetary HEV case (read-only view; build with load/parse).")
        .def_readonly("title", &PlanetaryHevCase::title)
        .def_readonly("source_name", &PlanetaryHevCase::source_name)
        .def_readonly("text", &PlanetaryHevCase::text, "the case file's TOML text")
        .def_readonly("modes", &PlanetaryHevCase::modes)
        .def_readonly("speeds", &PlanetaryHevCase::speeds_m_s, "vehicle speeds of the sweep [m/s]")
        .def_readonly("continuation", &PlanetaryHevCase::continuation,
                      "sweep.continuation: \"none\" (independent points), \"up\" or \"down\" (each speed from the previous one's state)")
        .def_property_readonly("backlash", [](const PlanetaryHevCase& c) { return c.design.backlash_m; },
                               "backlash along the line of action [m]")
        .def_property_readonly("pair_stiffness", [](const PlanetaryHevCase& c) {
                return py::make_tuple(c.design.sun_planet_pair_stiffness_N_m, c.design.ring_planet_pair_stiffness_N_m);
            }, "(sun-planet, ring-planet) stiffness of one tooth pair [N/m]");

    m.def("load_planetary_hev_case", &studies::load_planetary_hev_case, "path"_a,
          "Read and validate a planetary HEV case file; InputError names file, line, key and expectation.");
    m.def("parse_planetary_hev_case", &studies::parse_planetary_hev_case, "text"_a, "source_name"_a,
          "Validate case text (source_name is used in error messages).");
    m.def("planetary_hev_schema_markdown",
          [] { return io::schema_markdown(studies::planetary_hev_schema()); },
          "Markdown table of every case key: meaning, unit, default, allowed values.");
    m.def(
        "run_planetary_hev_point",
        [](const PlanetaryHevCase& c, const std::string& mode, double speed) {
            py::gil_scoped_release release;  // long solve: other Python threads may run
            return studies::planetary_hev_point_results(studies::run_planetary_hev_point(c, mode, speed));
        },
        "case"_a, "mode"_a, "vehicle_speed"_a,
        "Run one operating point (mode in case.modes' vocabulary, vehicle_speed in m/s). Returns the point's "
        "results as a picklable ResultSet, r[name]: the sweep's variables (docs/results.md) without the mode "
        "and vehicle_speed dimensions, e.g. time (samples,) [s], dte (2, samples) [m] for sun_planet_1 and "
        "ring_planet_1, power_loss_total [W] a number.");
    m.def(
        "run_planetary_hev_mode",
        [](const PlanetaryHevCase& c, const std::string& mode) {
            std::vector<studies::PlanetaryPointResult> chain;
            {
                py::gil_scoped_release release;
                chain = studies::run_planetary_hev_mode(c, mode);
            }
            std::vector<studies::ResultSet> out;
            for (const auto& r : chain) out.push_back(studies::planetary_hev_point_results(r));
            return out;
        },
        "case"_a, "mode"_a,
        "Every speed of one mode in the order case.continuation asks (each from the previous speed's end state "
        "for \"up\" / \"down\"); a list of point ResultSets in increasing speed order.");
    m.def(
        "planetary_hev_results",
        [](const PlanetaryHevCase& c, const std::vector<studies::ResultSet>& points) {
            return result_set_dict(studies::planetary_hev_results(c, points, "Python front end"));
        },
        "case"_a, "points"_a,
        "The sweep's results layout (the one tribodyn-run writes; tribodyn.results.dataset_from_result_set "
        "makes the Dataset) from the points' ResultSets in mode-major order, as run_planetary_hev_point "
        "returns them. InputError if their count, order or layout does not match the case.");
    py::class_<PlanetaryOde>(m, "PlanetaryOde",
                             "Right-hand side of one operating point, y = [q_free; v_free] (rad, rad/s).")
        .def(py::init<const PlanetaryHevCase&, const std::string&, double>(), "case"_a, "mode"_a, "vehicle_speed"_a)
        .def("rhs", &PlanetaryOde::rhs, "t"_a, "y"_a, "dy/dt at time t [s]")
        .def_property_readonly("size", [](const PlanetaryOde& o) { return 2 * o.free.size(); })
        .def("initial_state", [](const PlanetaryOde& o) {
                const Eigen::VectorXd q0 = studies::static_deflection(o.model);
                Eigen::VectorXd y = Eigen::VectorXd::Zero(2 * o.free.size());
                for (size_t i = 0; i < o.free.size(); ++i) y[i] = q0[o.free[i]];
                return y;
            }, "the static-deflection start state used by the study")
        .def_property_readonly("mesh_frequency", [](const PlanetaryOde& o) { return o.model.mesh_frequency_Hz; });
    m.def(
        "planetary_hev_modes",
        [](const PlanetaryHevCase& c, const std::string& mode, double speed) {
            const auto model = studies::build_planetary_hev_model(c, mode, speed);
            const auto modes = dynamics::modal_analysis(model.system);
            std::vector<std::string> names;
            for (int i : modes.dofs) names.push_back(model.system.dofs()[i].name);
            return py::make_tuple(modes.frequencies_Hz, modes.shapes, names, model.mesh_frequency_Hz);
        },
        "case"_a, "mode"_a, "vehicle_speed"_a,
        "Modal analysis of the linearised set (cycle-mean mesh stiffness): (frequencies_Hz (n,), "
        "mass-normalised shapes (n, n), coordinate names (n,), mesh frequency [Hz]).");
}

}  // namespace tribodyn::bindings

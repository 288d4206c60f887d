// Python bindings of the hypoid differential study: case parsing/validation, the transient, modes.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "expose.hpp"
#include "result_set.hpp"
#include "tribodyn/dynamics/modal.hpp"
#include "tribodyn/errors.hpp"
#include "tribodyn/studies/hypoid.hpp"
#include "tribodyn/studies/hypoid_results.hpp"

namespace py = pybind11;
using namespace pybind11::literals;

namespace tribodyn::bindings {
namespace {
using studies::HypoidCase;
using studies::HypoidResult;

py::dict hypoid_result_dict(const HypoidResult& r) {
    py::dict d;
    const std::pair<const char*, const Eigen::VectorXd*> series[] = {
        {"time", &r.time_s}, {"pinion_speed", &r.pinion_speed_rad_s}, {"vehicle_speed", &r.vehicle_speed_m_s},
        {"engine_torque", &r.engine_torque_N_m}, {"mesh_phase", &r.mesh_phase}, {"dte", &r.dte_m},
        {"mesh_force", &r.mesh_force_N}, {"mesh_stiffness", &r.mesh_stiffness_N_m},
        {"total_power_loss", &r.total_power_loss_W}, {"input_power", &r.input_power_W},
        {"efficiency", &r.efficiency}};
    for (const auto& [k, v] : series) d[k] = *v;
    const std::pair<const char*, const Eigen::MatrixXd*> tables[] = {
        {"displacement", &r.displacement_m}, {"bearing_force", &r.bearing_force_N}, {"pair_load", &r.pair_load_N},
        {"film_central", &r.film_central_m}, {"film_minimum", &r.film_minimum_m}, {"lambda_ratio", &r.lambda},
        {"friction", &r.friction_N}, {"power_loss", &r.power_loss_W}};
    for (const auto& [k, v] : tables) d[k] = *v;
    d["mesh_order"] = r.mesh_order;
    d["engine_speed_per_pinion"] = r.engine_speed_per_pinion;
    d["teeth_separated"] = r.teeth_separated;
    d["back_flank_contact"] = r.back_flank_contact;
    d["viscous_clamped_samples"] = r.viscous_clamped_samples;
    d["integrator_steps"] = r.stats.steps;
    d["rhs_evaluations"] = r.stats.rhs_evaluations;
    d["restarts"] = r.stats.restarts;
    d["wall_time"] = r.wall_time_s;
    return d;
}

// The transient's progress reports (~1 % of it each) as safe points: Ctrl-C or SIGTERM (their Python handlers
// run in the main thread) or an exception `progress` raises ends the run there, not when it is over.
std::function<void(double)> interruptible(py::object progress) {
    return [progress = std::move(progress)](double fraction) {
        py::gil_scoped_acquire gil;
        if (PyErr_CheckSignals() != 0) throw py::error_already_set();
        if (!progress.is_none()) progress(fraction);
    };
}

// The study's equations as y' = f(t, y), y = [q_free; v_free] (perturbation coordinates about the nominal
// motion), for integrator baselines (benchmarks/hypoid: SciPy solve_ivp on the same right-hand side).
class HypoidOde {
public:
    explicit HypoidOde(const HypoidCase& c) : model_(studies::build_hypoid_case_model(c, &q0_)) {
        free_ = model_.system.free_dofs();
        for (int j : free_) inverse_inertia_.push_back(1.0 / model_.system.dofs()[j].inertia);
        q_ = Eigen::VectorXd::Zero(model_.system.n_dof());
        v_ = q_;
        f_ = q_;
    }
    Eigen::Index size() const { return 2 * Eigen::Index(free_.size()); }
    Eigen::VectorXd rhs(double t, const Eigen::VectorXd& y) {
        const Eigen::Index nf = Eigen::Index(free_.size());
        if (y.size() != 2 * nf) throw InputError("HypoidOde.rhs: y expected with " + std::to_string(2 * nf) + " entries");
        for (Eigen::Index i = 0; i < nf; ++i) {
            q_[free_[i]] = y[i];
            v_[free_[i]] = y[nf + i];
        }
        model_.system.forces(t, q_, v_, f_);
        Eigen::VectorXd dy(2 * nf);
        dy.head(nf) = y.tail(nf);
        for (Eigen::Index i = 0; i < nf; ++i) dy[nf + i] = f_[free_[i]] * inverse_inertia_[i];
        return dy;
    }
    Eigen::VectorXd initial_state() const {
        Eigen::VectorXd y = Eigen::VectorXd::Zero(size());
        for (size_t i = 0; i < free_.size(); ++i) y[Eigen::Index(i)] = q0_[free_[i]];
        return y;
    }
    /// Absolute tolerances per state entry as the CVODE integrator uses them.
    Eigen::VectorXd absolute_tolerance(double atol_m, double atol_m_s) const {
        Eigen::VectorXd a(size());
        const Eigen::Index nf = Eigen::Index(free_.size());
        for (Eigen::Index i = 0; i < nf; ++i) {
            const double L = model_.system.dofs()[free_[i]].length_scale_m;
            a[i] = atol_m / L;
            a[nf + i] = atol_m_s / L;
        }
        return a;
    }
    double dte(double t, const Eigen::VectorXd& y) {
        rhs(t, y);  // scatters y into q_, v_
        return model_.mesh->state(t, q_, v_).dte_m;
    }

private:
    Eigen::VectorXd q0_;
    hypoid::HypoidModel model_;
    std::vector<int> free_;
    std::vector<double> inverse_inertia_;
    Eigen::VectorXd q_, v_, f_;
};
}  // namespace

void expose_hypoid(py::module_& m) {
    py::class_<HypoidCase>(m, "HypoidCase", "A validated hypoid case (read-only view; build with parse/load).")
        .def_readonly("title", &HypoidCase::title)
        .def_readonly("source_name", &HypoidCase::source_name)
        .def_readonly("text", &HypoidCase::text, "the case file's TOML text")
        .def_readonly("mesh_data_path", &HypoidCase::mesh_data_path, "resolved mesh data file")
        .def_property_readonly("model_type",
                               [](const HypoidCase& c) { return c.design.torsional_only ? "torsional" : "complete"; })
        .def_property_readonly("duration", [](const HypoidCase& c) { return c.simulation.duration_s; },
                               "length of the transient [s]")
        .def_property_readonly("sample_rate", [](const HypoidCase& c) { return c.simulation.sample_rate_Hz; },
                               "recorded samples per second [Hz]")
        .def_property_readonly("backlash", [](const HypoidCase& c) { return c.design.backlash_m; },
                               "backlash along the line of action [m]");

    m.def("parse_hypoid_case", &studies::parse_hypoid_case, "text"_a, "source_name"_a,
          "Validate hypoid case text; source_name is used in error messages and to resolve the relative "
          "mesh.data path. InputError names file, line, key and expectation.");
    m.def("load_hypoid_case", &studies::load_hypoid_case, "path"_a, "Read and validate a hypoid case file.");
    m.def("hypoid_schema_markdown", [] { return io::schema_markdown(studies::hypoid_schema()); },
          "Markdown table of every hypoid case key: meaning, unit, default, allowed values.");
    m.def(
        "run_hypoid_case_results",
        [](const HypoidCase& c, const py::object& progress) {
            const auto report = interruptible(progress);  // made and destroyed with the GIL held
            HypoidResult r;
            {
                py::gil_scoped_release release;
                r = studies::run_hypoid_case(c, report);
            }
            return result_set_dict(studies::hypoid_result_set(c, r, "Python front end"));
        },
        "case"_a, "progress"_a = py::none(),
        "Run the transient and return its results layout (the one tribodyn-run writes; "
        "tribodyn.results.dataset_from_result_set makes the Dataset): dims time, dof, pair; units in attrs. "
        "progress: None or a callable(fraction of the simulated time done, 0-1), called up to ~100 times; "
        "Ctrl-C takes effect at these reports (KeyboardInterrupt), not only when the run ends.");
    m.def(
        "run_hypoid_case",
        [](const HypoidCase& c) {
            const auto report = interruptible(py::none());
            HypoidResult r;
            {
                py::gil_scoped_release release;  // long solve: other Python threads may run
                r = studies::run_hypoid_case(c, report);
            }
            return hypoid_result_dict(r);
        },
        "case"_a,
        "Run the transient. Returns a dict of NumPy arrays: time, pinion_speed [rad/s], vehicle_speed [m/s], "
        "engine_torque [N m], mesh_phase [cycles], dte [m], mesh_force [N], mesh_stiffness [N/m], "
        "total_power_loss, input_power [W], efficiency [-], each (samples,); displacement [m] and "
        "bearing_force [N] (samples, 6) in the order pinion x, y, z, gear x, y, z (global frame: gear axis z, "
        "pinion axis x; bearing force transmitted to the housing, eq. 15); pair_load [N], film_central, "
        "film_minimum [m], lambda_ratio [-], friction [N], power_loss [W] (samples, pairs); scalars: "
        "mesh_order, engine_speed_per_pinion, teeth_separated, back_flank_contact, integrator counters, "
        "wall_time [s].");
    m.def(
        "hypoid_modes",
        [](const HypoidCase& c) {
            const hypoid::HypoidModel model = studies::build_hypoid_case_model(c);
            return dynamics::modal_analysis(model.system).frequencies_Hz;
        },
        "case"_a,
        "Undamped natural frequencies [Hz] of the model linearised at the static start (mean mesh stiffness, "
        "bearing tangent stiffness at the initial load); the first is the rigid-body rotation (0).");
    py::class_<HypoidOde>(m, "HypoidOde",
                          "Right-hand side of a hypoid case, y = [q_free; v_free] (m, rad; m/s, rad/s), "
                          "perturbations about the nominal rigid-driveline motion.")
        .def(py::init<const HypoidCase&>(), "case"_a)
        .def("rhs", &HypoidOde::rhs, "t"_a, "y"_a, "dy/dt at time t [s]")
        .def_property_readonly("size", &HypoidOde::size)
        .def("initial_state", &HypoidOde::initial_state, "the static-equilibrium start state of the study")
        .def("absolute_tolerance", &HypoidOde::absolute_tolerance, "atol_displacement"_a = 1e-12,
             "atol_velocity"_a = 1e-9, "per-entry absolute tolerances as CVODE uses them [m, m/s scaled]")
        .def("dte", &HypoidOde::dte, "t"_a, "y"_a, "dynamic transmission error [m] of state y at t");
}

}  // namespace tribodyn::bindings

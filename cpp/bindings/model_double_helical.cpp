// Python bindings of the double-helical planetary: its design and builder (model API) and the study's data
// (cases/data/double_helical_planetary.toml, read by the C++ schema with file:line:key errors).
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "expose.hpp"
#include "tribodyn/dynamics/double_helical_planetary.hpp"
#include "tribodyn/io/case_reader.hpp"
#include "tribodyn/studies/double_helical.hpp"

namespace py = pybind11;
using namespace pybind11::literals;

namespace tribodyn::bindings {

using namespace dynamics;

void expose_model_double_helical(py::module_& m) {
    py::class_<RigidBodyProperties>(m, "RigidBodyProperties", "Rigid body of one helical half (SI).")
        .def(py::init<>())
        .def_readwrite("mass", &RigidBodyProperties::mass_kg, "[kg]")
        .def_readwrite("polar_inertia", &RigidBodyProperties::polar_inertia_kg_m2, "[kg m^2] about z")
        .def_readwrite("diametral_inertia", &RigidBodyProperties::diametral_inertia_kg_m2, "[kg m^2] about x, y");
    py::class_<SupportStiffness>(m, "SupportStiffness", "Support stiffnesses; 0 omits the spring.")
        .def(py::init<>())
        .def_readwrite("radial", &SupportStiffness::radial_N_m, "[N/m] each of x, y")
        .def_readwrite("axial", &SupportStiffness::axial_N_m, "[N/m]")
        .def_readwrite("tilt", &SupportStiffness::tilt_N_m_rad, "[N m/rad] each of theta_x, theta_y")
        .def_readwrite("torsional", &SupportStiffness::torsional_N_m_rad, "[N m/rad]");
    py::class_<DoubleHelicalPlanetaryDesign>(m, "DoubleHelicalPlanetaryDesign",
                                             "Design of a double-helical planetary (SI; see the C++ header).")
        .def(py::init<>())
        .def_readwrite("sun_teeth", &DoubleHelicalPlanetaryDesign::sun_teeth)
        .def_readwrite("planet_teeth", &DoubleHelicalPlanetaryDesign::planet_teeth)
        .def_readwrite("ring_teeth", &DoubleHelicalPlanetaryDesign::ring_teeth)
        .def_readwrite("planets", &DoubleHelicalPlanetaryDesign::planets)
        .def_readwrite("normal_module", &DoubleHelicalPlanetaryDesign::normal_module_m, "[m]")
        .def_readwrite("normal_pressure_angle", &DoubleHelicalPlanetaryDesign::normal_pressure_angle_rad, "[rad]")
        .def_readwrite("helix_angle", &DoubleHelicalPlanetaryDesign::helix_angle_rad, "[rad]")
        .def_readwrite("face_width", &DoubleHelicalPlanetaryDesign::face_width_m, "of one half [m]")
        .def_readwrite("gap", &DoubleHelicalPlanetaryDesign::gap_m, "[m]")
        .def_readwrite("backlash", &DoubleHelicalPlanetaryDesign::backlash_m, "[m]")
        .def_readwrite("sun_planet_line_stiffness", &DoubleHelicalPlanetaryDesign::sun_planet_line_stiffness_N_per_m2, "[N/m^2]")
        .def_readwrite("ring_planet_line_stiffness", &DoubleHelicalPlanetaryDesign::ring_planet_line_stiffness_N_per_m2, "[N/m^2]")
        .def_readwrite("sun_eccentricity", &DoubleHelicalPlanetaryDesign::sun_eccentricity_m, "[m]")
        .def_readwrite("planet_eccentricity", &DoubleHelicalPlanetaryDesign::planet_eccentricity_m, "[m]")
        .def_readwrite("half_stagger", &DoubleHelicalPlanetaryDesign::half_stagger_cycles, "[mesh cycles]")
        .def_readwrite("mesh_friction", &DoubleHelicalPlanetaryDesign::mesh_friction)
        .def_readwrite("friction_bins", &DoubleHelicalPlanetaryDesign::friction_bins)
        .def_readwrite("sun_half", &DoubleHelicalPlanetaryDesign::sun_half)
        .def_readwrite("planet_half", &DoubleHelicalPlanetaryDesign::planet_half)
        .def_readwrite("ring_half", &DoubleHelicalPlanetaryDesign::ring_half)
        .def_readwrite("carrier", &DoubleHelicalPlanetaryDesign::carrier)
        .def_readwrite("input_inertia", &DoubleHelicalPlanetaryDesign::input_inertia_kg_m2, "[kg m^2]")
        .def_readwrite("spline", &DoubleHelicalPlanetaryDesign::spline)
        .def_readwrite("planet_bearing", &DoubleHelicalPlanetaryDesign::planet_bearing)
        .def_readwrite("carrier_bearing", &DoubleHelicalPlanetaryDesign::carrier_bearing)
        .def_readwrite("ring_support", &DoubleHelicalPlanetaryDesign::ring_support)
        .def_readwrite("support_damping_ratio", &DoubleHelicalPlanetaryDesign::support_damping_ratio);
    py::class_<DoubleHelicalOperatingPoint>(m, "DoubleHelicalOperatingPoint", "Input speed and torque (SI).")
        .def(py::init<>())
        .def_readwrite("input_speed", &DoubleHelicalOperatingPoint::input_speed_rad_s, "[rad/s]")
        .def_readwrite("input_torque", &DoubleHelicalOperatingPoint::input_torque_N_m, "[N m]")
        .def_readwrite("carrier_held", &DoubleHelicalOperatingPoint::carrier_held);
    py::class_<DoubleHelicalPlanetaryModel>(m, "DoubleHelicalPlanetaryModel", "A built double-helical set; owns its System.")
        .def_readonly("system", &DoubleHelicalPlanetaryModel::system)
        .def_readonly("sun_planet_geometry", &DoubleHelicalPlanetaryModel::sun_planet_transverse, "transverse section")
        .def_readonly("ring_planet_geometry", &DoubleHelicalPlanetaryModel::ring_planet_transverse, "transverse section")
        .def_readonly("base_helix_angle", &DoubleHelicalPlanetaryModel::base_helix_angle_rad, "[rad]")
        .def_readonly("transverse_pressure_angle", &DoubleHelicalPlanetaryModel::transverse_pressure_angle_rad, "[rad]")
        .def_readonly("overlap_ratio", &DoubleHelicalPlanetaryModel::overlap_ratio)
        .def_readonly("speeds", &DoubleHelicalPlanetaryModel::speed_rad_s, "absolute sun, ring, carrier [rad/s]")
        .def_readonly("planet_speed", &DoubleHelicalPlanetaryModel::planet_speed_rad_s, "absolute planet spin [rad/s]")
        .def_readonly("mesh_frequency", &DoubleHelicalPlanetaryModel::mesh_frequency_Hz, "[Hz]")
        .def_readonly("member_torques", &DoubleHelicalPlanetaryModel::member_torque_N_m, "sun, ring, carrier [N m]")
        .def_property_readonly("sun_meshes", [](const DoubleHelicalPlanetaryModel& d) { return d.sun_meshes; },
                               py::return_value_policy::reference_internal, "[planet][half] GearMesh")
        .def_property_readonly("ring_meshes", [](const DoubleHelicalPlanetaryModel& d) { return d.ring_meshes; },
                               py::return_value_policy::reference_internal, "[planet][half] GearMesh")
        .def_property_readonly("sun_friction", [](const DoubleHelicalPlanetaryModel& d) { return d.sun_friction; },
                               py::return_value_policy::reference_internal, "[planet][half] SpatialMeshFriction")
        .def_property_readonly("ring_friction", [](const DoubleHelicalPlanetaryModel& d) { return d.ring_friction; },
                               py::return_value_policy::reference_internal, "[planet][half] SpatialMeshFriction");
    m.def("build_double_helical_planetary", &build_double_helical_planetary, "design"_a, "operating_point"_a,
          "Build the double-helical planetary (sun input, ring held, carrier output); InputError names the field.");

    using studies::DoubleHelicalCase;
    py::class_<DoubleHelicalCase>(m, "DoubleHelicalCase", "The double-helical study's validated data (read-only).")
        .def_readonly("title", &DoubleHelicalCase::title)
        .def_readonly("source_name", &DoubleHelicalCase::source_name)
        .def_readonly("text", &DoubleHelicalCase::text)
        .def_readonly("design", &DoubleHelicalCase::design)
        .def_readonly("nominal", &DoubleHelicalCase::nominal)
        .def_readonly("sweep_speeds", &DoubleHelicalCase::sweep_speeds_rad_s, "[rad/s]")
        .def_readonly("sweep_torques", &DoubleHelicalCase::sweep_torques_N_m, "[N m]")
        .def_readonly("lubricant", &DoubleHelicalCase::lubricant)
        .def_readonly("solid", &DoubleHelicalCase::solid)
        .def_readonly("roughness", &DoubleHelicalCase::roughness)
        .def_readonly("thermal_expansion", &DoubleHelicalCase::thermal_expansion_per_K, "[1/K]")
        .def_readonly("oil_temperature", &DoubleHelicalCase::oil_temperature_K, "[K]")
        .def_property_readonly("tribology", [](const DoubleHelicalCase& c) {
                const auto& t = c.tribology;
                return py::dict("contact_model"_a = t.contact_model, "positions"_a = t.positions,
                                "ellipse_ratio"_a = t.ellipse_ratio, "boundary_friction"_a = t.boundary_friction,
                                "thermal"_a = t.thermal, "mixed"_a = t.mixed, "load_tolerance"_a = t.load_tolerance,
                                "max_iterations"_a = t.max_iterations, "relaxation"_a = t.relaxation,
                                "ehl_levels"_a = t.ehl_levels, "ehl_coarse_intervals_x"_a = t.ehl_coarse_intervals_x,
                                "ehl_relaxation"_a = t.ehl_relaxation, "ehl_inlet"_a = t.ehl_inlet,
                                "ehl_outlet"_a = t.ehl_outlet, "ehl_side_margin"_a = t.ehl_side_margin,
                                "ehl_min_coarse_intervals_minor_axis"_a = t.ehl_min_coarse_intervals_minor_axis,
                                "ehl_min_fine_intervals_minor_axis"_a = t.ehl_min_fine_intervals_minor_axis,
                                "ehl_size_by_minor_axis"_a = t.ehl_size_by_minor_axis,
                                "ehl_adaptive_load_relaxation"_a = t.ehl_adaptive_load_relaxation,
                                "ehl_max_cycles_per_level"_a = t.ehl_max_cycles_per_level,
                                "contact_maps"_a = t.contact_maps, "wear_gap"_a = t.wear_gap,
                                "ehl_path_continuation"_a = t.ehl_path_continuation);
            })
        .def_property_readonly("wear", [](const DoubleHelicalCase& c) {
                py::list stages;
                for (const auto& s : c.wear.stages)
                    stages.append(py::dict("name"_a = s.name, "end_cycles"_a = s.end_cycles,
                                           "archard_coefficient"_a = s.archard_coefficient_m2_N,
                                           "final_roughness"_a = s.final_roughness_m));
                return py::dict("enabled"_a = c.wear.enabled, "update_cycles"_a = c.wear.update_cycles,
                                "total_cycles"_a = c.wear.total_cycles, "stages"_a = stages);
            })
        .def_property_readonly("simulation", [](const DoubleHelicalCase& c) {
                const auto& s = c.simulation;
                return py::dict("settle_cycles"_a = s.settle_cycles, "record_cycles"_a = s.record_cycles,
                                "samples_per_cycle"_a = s.samples_per_cycle);
            })
        .def_property_readonly("integrator", [](const DoubleHelicalCase& c) { return c.simulation.integrator; });
    m.def("load_double_helical_case", &studies::load_double_helical_case, "path"_a,
          "Read and validate double-helical study data; InputError names file, line, key and expectation.");
    m.def("parse_double_helical_case", &studies::parse_double_helical_case, "text"_a, "source_name"_a,
          "Validate double-helical study data text (source_name appears in errors).");
    m.def("double_helical_schema_markdown", [] { return io::schema_markdown(studies::double_helical_schema()); },
          "Markdown table of every key of the double-helical data.");
}

}  // namespace tribodyn::bindings

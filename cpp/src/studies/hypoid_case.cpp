// Case-file schema and reader of the hypoid differential study.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "tribodyn/errors.hpp"
#include "tribodyn/io/material_sections.hpp"
#include "tribodyn/io/text_file.hpp"
#include "tribodyn/studies/hypoid.hpp"

namespace tribodyn::studies {

using io::KeyKind;
using io::KeySpec;

namespace {
constexpr double kInf = 1e300;

/// Number key with a closed range [lo, hi] (lo exclusive when `positive`).
KeySpec real(const char* key, const char* unit, const char* def, double lo, double hi, const char* meaning,
             bool positive = false) {
    KeySpec s{key, KeyKind::Number, unit, meaning, def, lo, hi};
    s.min_exclusive = positive;
    return s;
}

void add_bearing(std::vector<KeySpec>& v, const std::string& who, const char* k, const char* clearance) {
    auto key = [&](const char* leaf) { return "bearing." + who + "." + leaf; };
    v.push_back({key("rolling_elements"), KeyKind::Integer, "-", "rolling elements per row Z", "16", 3, 200});
    v.push_back(real(key("contact_constant").c_str(), "N/m^n", k, 0, kInf,
                     "K of one rolling element, Q = K delta^n (Palmgren line contact: 1.9e9 for 15 mm rollers)", true));
    v.push_back(real(key("exponent").c_str(), "-", "1.1111111111111112", 1, 2,
                     "n: 3/2 point contact (balls), 10/9 line contact (rollers)"));
    v.push_back(real(key("diametral_clearance").c_str(), "m", clearance, -1e-3, 1e-3,
                     "c_d, negative = radial preload"));
    v.push_back(real(key("axial_contact_constant").c_str(), "N/m^n", "1.9e10", 0, kInf,
                     "K_a of one row (all its elements), duplex axial pair"));
    v.push_back(real(key("axial_preload").c_str(), "m", "10e-6", 0, 1e-3, "axial preload deflection of each row"));
}

std::vector<KeySpec> make_schema() {
    std::vector<KeySpec> v = {
        {"schema", KeyKind::Integer, "-", "case-file schema version", "", 1, 1},
        {"study", KeyKind::String, "-", "which study this case runs", "", -kInf, kInf, false, false, {"hypoid"}},
        {"title", KeyKind::String, "-", "free text shown in results and plots", "\"\""},
        {"mesh.data", KeyKind::String, "-", "mesh data file (TOML, docs/hypoid.md), relative to the case file", ""},
        real("mesh.backlash", "m", "120e-6", 0, 1e-2, "backlash B along the line of action (dead zone, eq. 4)"),
        real("mesh.initial_phase", "cycles", "0.0", 0, 1, "mesh phase at t = 0"),
        {"mesh.interpolation", KeyKind::String, "-",
         "interpolation of the per-pair tables in the engagement: C1 monotone cubic, or linear (slope kinks at "
         "the nodes cost CVODE steps; earlier results)", "\"monotone_cubic\"", -kInf, kInf, false, false,
         {"monotone_cubic", "linear"}},
        {"model.type", KeyKind::String, "-", "complete (8 DOF) or torsional (2 rotations)", "\"complete\"", -kInf,
         kInf, false, false, {"complete", "torsional"}},
        real("pinion.inertia", "kg m^2", "1734e-6", 0, kInf, "pinion polar inertia (paper Table 1)", true),
        real("pinion.mass", "kg", "12.0", 0, kInf, "pinion mass (paper Table 1)", true),
        real("gear.inertia", "kg m^2", "5.81e-2", 0, kInf, "gear polar inertia (paper Table 1)", true),
        real("gear.mass", "kg", "49.9", 0, kInf, "gear mass (paper Table 1)", true),
        real("damping.torsional_ratio", "-", "0.03", 0, 1, "modal damping ratio of the mesh mode (paper: 3 %)"),
        real("damping.lateral_ratio", "-", "0.02", 0, 1, "modal damping ratio of the bearing modes (paper: 2 %)"),
        real("engine.initial_torque", "N m", "98.0", 0, 1e5, "mean pinion torque at t = 0 (paper: 98)"),
        real("engine.final_torque", "N m", "145.0", 0, 1e5, "mean pinion torque after the ramp (paper: 145)"),
        real("engine.ramp_time", "s", "0.5", 0, 1e3, "duration of the linear torque ramp (paper: 0.5)"),
        real("engine.gearbox_ratio", "-", "1.0", 0, 20, "engine speed / pinion speed (1: direct drive)", true),
        real("engine.order_2", "-", "0.0", 0, 5, "relative torque amplitude at engine order 2 (4-cyl firing)"),
        real("engine.order_4", "-", "0.0", 0, 5, "relative torque amplitude at engine order 4"),
        real("engine.order_6", "-", "0.0", 0, 5, "relative torque amplitude at engine order 6"),
        real("vehicle.mass", "kg", "1300.0", 0, 1e6, "vehicle mass M (paper Table 2)", true),
        real("vehicle.frontal_area", "m^2", "2.2", 0, 100, "frontal area (paper Table 2)"),
        real("vehicle.drag_coefficient", "-", "0.33", 0, 5, "aerodynamic drag coefficient (paper Table 2)"),
        real("vehicle.air_density", "kg/m^3", "1.22", 0, 10, "air density (paper Table 2)"),
        real("vehicle.rolling_resistance", "-", "0.0166", 0, 1, "rolling resistance coefficient (paper Table 2)"),
        real("vehicle.tyre_radius", "m", "", 0, 2, "dynamic tyre radius r_t", true),
        real("vehicle.gradient", "rad", "0.0", -0.5, 0.5, "road gradient"),
        real("vehicle.wheels_inertia", "kg m^2", "0.0", 0, 1e4, "inertia of the driven wheels, half-shafts, at the gear"),
        real("vehicle.initial_speed", "m/s", "", 0.1, 100,
             "vehicle speed at t = 0 (from 0.1 m/s: the transient starts in motion, the films entrained)"),
        real("simulation.duration", "s", "10.5", 0, 1e3, "length of the transient (paper: 0.5 s ramp + 10 s)", true),
        real("simulation.sample_rate", "Hz", "10000.0", 0, 1e7, "recorded samples per second", true),
        real("simulation.nominal_step", "s", "1e-3", 0, 1, "RK4 step of the rigid-driveline nominal motion", true),
        real("simulation.rtol", "-", "1e-6", 1e-12, 0.1, "CVODE relative tolerance (1e-12: near round-off)"),
        {"tribology.friction_feedback", KeyKind::Boolean, "-",
         "flank friction forces and moments in the equations of motion (eqs. 7, 10); false: tribology after the fact",
         "true"},
        {"tribology.inlet_thermal_reduction", KeyKind::Boolean, "-",
         "Gupta et al. (1992) inlet thermal reduction of the (isothermal) Chittenden films", "false"},
        {"simulation.stiff", KeyKind::Boolean, "-", "BDF + Newton (true) or Adams + fixed point (false)", "true"},
    };
    // Shared sections with the hypoid paper's Table 3 as defaults (its fluid conductivity and heat
    // capacity swapped back, errata).
    tribology::Lubricant oil;
    oil.viscosity_Pa_s = 0.0171;
    oil.pressure_viscosity_per_Pa = 2.383e-8;
    oil.temperature_viscosity_per_K = 0.03;
    oil.eyring_stress_Pa = 2.3e6;
    oil.conductivity_W_mK = 0.14;
    oil.heat_capacity_J_kgK = 2000.0;
    oil.density_kg_m3 = 870.0;
    oil.pressure_shear_coefficient = 0.047;
    tribology::Solid steel;
    steel.youngs_modulus_Pa = 210e9;
    steel.poisson_ratio = 0.3;
    steel.density_kg_m3 = 7850.0;
    steel.conductivity_W_mK = 46.0;
    steel.heat_capacity_J_kgK = 470.0;
    tribology::Roughness surface;  // xi beta sigma = 0.055, sigma / beta = 1e-3 as the planetary paper
    io::add_lubricant_keys(v, &oil);
    v.push_back({"lubricant.temperature", io::KeyKind::Number, "K",
                 "operating oil temperature: sets eta, alpha and rho of a data-sheet oil (Table 3's viscosity holds at 100 C)",
                 "373.15", 138, 800, true});
    io::add_solid_keys(v, "solid", &steel);
    io::add_surface_keys(v, &surface);
    add_bearing(v, "pinion", "1.9e9", "-10e-6");
    add_bearing(v, "gear", "1.9e9", "-10e-6");
    return v;
}

const KeySpec& spec(const std::string& key) { return io::find_spec(hypoid_schema(), key); }

std::string num(double x) {
    std::ostringstream s;
    s.precision(6);
    s << x;
    return s.str();
}

/// What the run will need, checked on the values read (each against the keys that set it): memory for
/// the recorded samples and the nominal motion's table, and the start the friction loss is computed at.
void check_run_limits(const io::CaseReader& r, const HypoidCase& c) {
    const auto& sim = c.simulation;
    const double samples = sim.duration_s * sim.sample_rate_Hz;
    if (samples > kMaxHypoidSamples)
        r.report("simulation.sample_rate",
                 "duration x sample_rate = " + num(samples) + " samples; at most " + num(kMaxHypoidSamples) +
                     " (about " + num(kMaxHypoidSamples * kHypoidBytesPerSample / 1e9) +
                     " GB of results): lower simulation.sample_rate or simulation.duration",
                 {"simulation.duration"});
    const double steps = (sim.duration_s + 10 * sim.nominal_step_s) / sim.nominal_step_s;
    if (steps >= 1e7)
        r.report("simulation.nominal_step",
                 num(sim.nominal_step_s) + " s gives " + num(steps) + " steps of the nominal motion over " +
                     "simulation.duration; expected fewer than 1e7 (a larger step)",
                 {"simulation.duration"});
    // The torque at t = 0 is the initial one, or the final one without a ramp (EngineTorque::mean).
    const std::string start_torque = c.engine.ramp_time_s > 0 ? "engine.initial_torque" : "engine.final_torque";
    if (c.friction_feedback && !(c.engine.mean(0.0) > 0))
        r.report(start_torque,
                 "0 N m at t = 0 with tribology.friction_feedback = true: expected > 0 (the friction loss of the "
                 "start is evaluated at this torque)",
                 {"tribology.friction_feedback", "engine.ramp_time"});
}
}  // namespace

const std::vector<KeySpec>& hypoid_schema() {
    static const std::vector<KeySpec> schema = make_schema();
    return schema;
}

HypoidCase read_hypoid_case(io::CaseReader& r) {
    auto N = [&](const std::string& k) { return r.number(spec(k)); };
    HypoidCase c;
    c.source_name = r.source_name();
    c.text = r.text();
    r.integer(spec("schema"));
    r.string(spec("study"));
    c.title = r.string(spec("title"));
    std::filesystem::path data = r.string(spec("mesh.data"));
    if (data.is_relative()) data = std::filesystem::path(c.source_name).parent_path() / data;
    c.mesh_data_path = data.string();
    c.pair_interpolation = hypoid::pair_interpolation_from_name(r.string(spec("mesh.interpolation")),
                                                                "mesh.interpolation");
    if (r.valid({"mesh.data", "mesh.interpolation"})) {
        // Read and checked with the case (validation sees every problem a run would), a line per problem.
        try {
            c.mesh_data_text = io::read_text_file(c.mesh_data_path, "the mesh data file");
            c.mesh_data = std::make_shared<const hypoid::MeshData>(
                hypoid::MeshData::from_string(c.mesh_data_text, c.mesh_data_path, c.pair_interpolation));
        } catch (const InputError& e) {
            r.report_data_problems("mesh.data", e.what());
        }
    }
    auto& d = c.design;
    d.torsional_only = r.string(spec("model.type")) == "torsional";
    auto& v = c.vehicle;
    auto& e = c.engine;
    const std::pair<const char*, double*> numbers[] = {
        {"mesh.backlash", &d.backlash_m}, {"mesh.initial_phase", &d.initial_phase_cycles},
        {"pinion.inertia", &d.pinion_inertia_kg_m2}, {"pinion.mass", &d.pinion_mass_kg},
        {"gear.inertia", &d.gear_inertia_kg_m2}, {"gear.mass", &d.gear_mass_kg},
        {"damping.torsional_ratio", &d.torsional_damping_ratio}, {"damping.lateral_ratio", &d.lateral_damping_ratio},
        {"engine.initial_torque", &e.initial_torque_N_m}, {"engine.final_torque", &e.final_torque_N_m},
        {"engine.ramp_time", &e.ramp_time_s}, {"engine.gearbox_ratio", &e.gearbox_ratio},
        {"vehicle.mass", &v.mass_kg}, {"vehicle.frontal_area", &v.frontal_area_m2},
        {"vehicle.drag_coefficient", &v.drag_coefficient}, {"vehicle.air_density", &v.air_density_kg_m3},
        {"vehicle.rolling_resistance", &v.rolling_resistance}, {"vehicle.tyre_radius", &v.tyre_radius_m},
        {"vehicle.gradient", &v.gradient_rad}, {"vehicle.wheels_inertia", &c.wheels_inertia_kg_m2},
        {"vehicle.initial_speed", &c.initial_vehicle_speed_m_s},
        {"simulation.duration", &c.simulation.duration_s}, {"simulation.sample_rate", &c.simulation.sample_rate_Hz},
        {"simulation.nominal_step", &c.simulation.nominal_step_s}, {"simulation.rtol", &c.simulation.integrator.rtol},
    };
    for (const auto& [key, dst] : numbers) *dst = N(key);
    c.lubricant = io::read_lubricant(r, hypoid_schema());
    c.solid = io::read_solid(r, hypoid_schema(), "solid");
    c.roughness = io::read_surface(r, hypoid_schema());
    for (int k : {2, 4, 6}) {
        const double a = N("engine.order_" + std::to_string(k));
        if (a > 0) e.orders.push_back({double(k), a, 0.0});
    }
    c.simulation.integrator.stiff = r.boolean(spec("simulation.stiff"));
    c.friction_feedback = r.boolean(spec("tribology.friction_feedback"));
    c.inlet_thermal_reduction = r.boolean(spec("tribology.inlet_thermal_reduction"));
    for (auto [who, b] : {std::pair<std::string, hypoid::BearingParameters*>{"pinion", &d.pinion_bearing},
                          {"gear", &d.gear_bearing}}) {
        const std::string p = "bearing." + who + ".";
        b->rolling_elements = int(r.integer(spec(p + "rolling_elements")));
        b->contact_constant = N(p + "contact_constant");
        b->exponent = N(p + "exponent");
        b->diametral_clearance_m = N(p + "diametral_clearance");
        b->axial_contact_constant = N(p + "axial_contact_constant");
        b->axial_preload_m = N(p + "axial_preload");
    }
    check_run_limits(r, c);
    r.reject_unknown_keys(hypoid_schema());
    if (r.clean()) check_hypoid_case_builds(c);  // what the model's builders check, before any run
    return c;
}

HypoidCase parse_hypoid_case(const std::string& text, const std::string& source_name) {
    io::CaseReader r = io::CaseReader::from_string(text, source_name);
    return read_hypoid_case(r);
}

HypoidCase load_hypoid_case(const std::string& path) {
    io::CaseReader r = io::CaseReader::from_file(path);
    return read_hypoid_case(r);
}

}  // namespace tribodyn::studies

// Case-file schema and reader of the planetary HEV study.
#include <cmath>

#include "tribodyn/errors.hpp"
#include "tribodyn/geometry/iso6336.hpp"
#include "tribodyn/io/material_sections.hpp"
#include "tribodyn/studies/planetary_hev.hpp"
#include "tribodyn/studies/planetary_teeth.hpp"

namespace tribodyn::studies {

using io::KeyKind;
using io::KeySpec;

namespace {
const double inf = 1e300;

KeySpec num(std::string key, std::string unit, std::string meaning, std::string def, double lo, double hi,
            bool lo_open = false, bool hi_open = false) {
    return {std::move(key), KeyKind::Number, std::move(unit), std::move(meaning), std::move(def), lo, hi,
            lo_open, hi_open, {}};
}
KeySpec pos(std::string key, std::string unit, std::string meaning, std::string def = "", double hi = inf) {
    return num(std::move(key), std::move(unit), std::move(meaning), std::move(def), 0.0, hi, true, false);
}
KeySpec integer(std::string key, std::string meaning, std::string def, double lo, double hi) {
    return {std::move(key), KeyKind::Integer, "-", std::move(meaning), std::move(def), lo, hi, false, false, {}};
}
KeySpec choice(std::string key, std::string meaning, std::string def, std::vector<std::string> choices,
               KeyKind kind = KeyKind::String) {
    return {std::move(key), kind, "-", std::move(meaning), std::move(def), -inf, inf, false, false,
            std::move(choices)};
}
KeySpec flag(std::string key, std::string meaning, std::string def) {
    return {std::move(key), KeyKind::Boolean, "-", std::move(meaning), std::move(def), -inf, inf, false, false, {}};
}

std::vector<KeySpec> make_schema() {
    std::vector<KeySpec> v = {
        integer("schema", "case-file schema version", "", 1, 1),
        choice("study", "which study this case runs", "", {"planetary_hev"}),
        {"title", KeyKind::String, "-", "free text shown in results and plots", "\"\"", -inf, inf, false, false, {}},
        // gear set
        integer("planetary.planets", "number of planets, equally spaced", "3", 1, 12),
        integer("planetary.sun_teeth", "sun teeth Z_s", "", 6, 500),
        integer("planetary.planet_teeth", "planet teeth Z_p", "", 6, 500),
        integer("planetary.ring_teeth", "ring teeth Z_r (must equal Z_s + 2 Z_p)", "", 6, 1000),
        pos("planetary.module", "m", "module m (pitch radius r = m Z / 2)", "", 0.05),
        num("planetary.pressure_angle_deg", "deg", "pressure angle", "20.0", 5.0, 35.0, true, true),
        num("planetary.addendum_coefficient", "-", "tip height / module", "1.0", 0.0, 2.0, true),
        num("planetary.dedendum_coefficient", "-", "root depth / module", "1.25", 0.0, 2.5, true),
        pos("planetary.face_width", "m", "face width L of every mesh", "", 0.5),
        num("planetary.backlash", "m", "backlash B along the line of action, every mesh", "", 0.0, 1e-3),
        choice("planetary.model", "torsional (paper) or translational-torsional (Lin & Parker)", "\"torsional\"",
               {"torsional", "translational_torsional"}),
        choice("planetary.phasing", "planet mesh phasing: none (paper) or sequential (Parker & Lin 2004)",
               "\"in_phase\"", {"in_phase", "sequential"}),
        num("planetary.ring_sun_phase", "cycles", "mesh phase of the ring-planet relative to the sun-planet meshes",
            "0.0", 0.0, 1.0, false, true),
        num("planetary.runout.sun", "m", "sun runout (eccentricity of its teeth); 0: none (paper)", "0.0", 0.0, 1e-3),
        num("planetary.runout.planet", "m", "runout of every planet; 0: none (paper)", "0.0", 0.0, 1e-3),
        num("planetary.runout.ring", "m", "ring runout; 0: none (paper)", "0.0", 0.0, 1e-3),
        pos("planetary.inertia.sun_equivalent_mass", "kg", "I_s / r_s^2 (Table 1)"),
        pos("planetary.inertia.planet_equivalent_mass", "kg", "I_p / r_p^2 (Table 1)"),
        pos("planetary.inertia.ring_equivalent_mass", "kg", "I_r / r_r^2 (Table 1)"),
        pos("planetary.inertia.carrier_equivalent_mass", "kg", "I_c / r_c^2 with r_c = r_s + r_p (Table 1)"),
        choice("planetary.mesh.stiffness_source",
               "pair stiffness from the keys below (paper) or from ISO 6336-1 method B (c' times face width)",
               "\"given\"", {"given", "iso6336"}),
        pos("planetary.mesh.sun_planet_stiffness", "N/m", "stiffness of one sun-planet tooth pair k_sp (source \"given\")", "2e8"),
        pos("planetary.mesh.ring_planet_stiffness", "N/m", "stiffness of one ring-planet tooth pair k_rp (source \"given\")", "2e8"),
        choice("planetary.mesh.stiffness_model", "mesh stiffness over the cycle", "\"pairs_in_contact\"",
               {"pairs_in_contact", "constant", "smooth"}),
        integer("planetary.mesh.smooth_harmonics", "harmonics of the smooth stiffness model", "5", 1, 50),
        choice("planetary.mesh.damping_model", "eq. 8 (c = coefficient k / f_m) or a damping ratio",
               "\"stiffness_proportional\"", {"stiffness_proportional", "ratio"}),
        num("planetary.mesh.damping_coefficient", "-", "coefficient of eq. 8", "0.009", 0.0, 1.0),
        num("planetary.mesh.damping_ratio", "-", "mesh damping ratio (damping_model = \"ratio\")", "0.05", 0.0, 1.0),
        pos("planetary.translational.sun_mass", "kg", "sun mass (translational model)", "0.5"),
        pos("planetary.translational.ring_mass", "kg", "ring mass (translational model)", "1.5"),
        pos("planetary.translational.carrier_mass", "kg", "carrier mass (translational model)", "2.0"),
        pos("planetary.translational.planet_mass", "kg", "planet mass (translational model)", "0.2"),
        pos("planetary.translational.sun_bearing_stiffness", "N/m", "sun bearing stiffness, x and y", "1e8"),
        pos("planetary.translational.ring_bearing_stiffness", "N/m", "ring support stiffness, x and y", "1e8"),
        pos("planetary.translational.carrier_bearing_stiffness", "N/m", "carrier bearing stiffness, x and y", "1e8"),
        pos("planetary.translational.planet_bearing_stiffness", "N/m", "planet bearing stiffness, radial and tangential", "1e8"),
        num("planetary.translational.bearing_damping_ratio", "-", "bearing damping ratio", "0.02", 0.0, 1.0),
        // the shared lubricant, material and surface sections are added by make_schema()
        pos("lubricant.temperature", "K", "operating oil (inlet) temperature: sets eta, alpha and rho of a data-sheet oil; a directly stated viscosity holds at it", "353.15"),
        pos("surface.roughness_ra", "m", "arithmetic mean roughness Ra of each flank (Table 2)", "", 1e-4),
        choice("tribology.film_formula", "central film formula", "\"paper_eq19\"",
               {"paper_eq19", "dowson_higginson_minimum", "dowson_toyoda_central"}),
        flag("tribology.thermal_inlet_reduction", "apply the Gupta et al. thermal inlet film factor", "false"),
        choice("tribology.viscous_load", "load the viscous friction acts on", "\"hydrodynamic_share\"",
               {"hydrodynamic_share", "total_load"}),
        choice("tribology.friction_coupling",
               "friction back into the dynamics: ring torque T_fr = PL / w_r (paper, eqs. 28-29) or tooth friction moments",
               "\"ring_torque\"", {"ring_torque", "mesh_moments"}),
        // vehicle
        pos("vehicle.mass", "kg", "vehicle mass (W = m g in eq. 27)"),
        pos("vehicle.frontal_area", "m^2", "frontal area A_f"),
        pos("vehicle.drag_coefficient", "-", "drag coefficient C_D"),
        pos("vehicle.air_density", "kg/m^3", "air density"),
        num("vehicle.rolling_resistance", "-", "rolling resistance coefficient f_rl", "", 0.0, 0.2),
        pos("vehicle.tyre_radius", "m", "laden dynamic tyre radius r_t"),
        num("vehicle.gradient_deg", "deg", "road gradient (0: flat road)", "0.0", -30.0, 30.0),
        pos("vehicle.reducer_ratio", "-", "reducer ratio R_red (ring speed / reducer output speed)"),
        pos("vehicle.differential_ratio", "-", "differential ratio R_dif"),
        pos("vehicle.gravity", "m/s^2", "gravitational acceleration", "9.81"),
        // drive and sweep
        choice("drive.modes", "drive modes to run", "[\"electric\", \"engine\"]",
               {"electric", "engine", "power_split"}, KeyKind::StringList),
        pos("drive.power_split_carrier_speed", "rad/s", "engine (carrier) speed in power-split mode", "200.0"),
        pos("sweep.speed_min", "m/s", "lowest vehicle speed"),
        pos("sweep.speed_max", "m/s", "highest vehicle speed"),
        integer("sweep.speed_count", "number of equally spaced speeds from min to max", "", 1, 10000),
        choice("sweep.continuation",
               "start each speed from its static deflection (none: independent points) or from the state the next "
               "lower (up) / higher (down) speed ended in, to follow a branch of the response (jumps, hysteresis)",
               "\"none\"", {"none", "up", "down"}),
        integer("simulation.settle_cycles", "mesh cycles discarded as start-up transient", "60", 1, 100000),
        integer("simulation.record_cycles", "mesh cycles recorded", "256", 1, 100000),
        integer("simulation.samples_per_cycle", "output samples per mesh cycle", "20", 4, 1000),
        num("simulation.rtol", "-", "CVODE relative tolerance", "1e-6", 1e-12, 1e-2),
        pos("simulation.atol_displacement", "m", "CVODE absolute tolerance on displacements along the line of action", "1e-12"),
        pos("simulation.atol_velocity", "m/s", "CVODE absolute tolerance on velocities", "1e-9"),
        flag("simulation.stiff", "BDF with Newton (true) or Adams (false)", "true"),
        integer("simulation.max_steps", "CVODE step limit between two output samples (CV_TOO_MUCH_WORK beyond)",
                "500000", 1, 1e9),
        flag("simulation.restart_at_discontinuities",
             "restart CVODE at stiffness jumps and contact changes (false: step across them, for comparison)", "true"),
        integer("simulation.friction_iterations", "max dynamics runs per point for the friction torque", "4", 1, 50),
        integer("simulation.friction_record_cycles", "mesh cycles recorded by the friction fixed-point runs", "32", 1, 100000),
        integer("simulation.periodic_probe_cycles",
                "cycles integrated before testing for a mesh-periodic steady state (0: always integrate the whole record)",
                "0", 0, 100000),
        pos("simulation.periodic_tolerance", "-", "relative cycle-to-cycle difference accepted as periodic", "1e-6", 1e-2),
        pos("simulation.friction_tolerance", "-", "relative change of mean power loss that ends the iteration", "1e-3"),
    };
    // Shared sections: everything required here (the paper's Table 2 gives them; the case states them).
    io::add_solid_keys(v, "materials", nullptr);
    io::add_lubricant_keys(v, nullptr);
    io::add_surface_keys(v, nullptr);
    return v;
}
}  // namespace

const std::vector<KeySpec>& planetary_hev_schema() {
    static const std::vector<KeySpec> schema = make_schema();
    return schema;
}

namespace {
const KeySpec& spec(const std::string& key) { return io::find_spec(planetary_hev_schema(), key); }
}  // namespace

PlanetaryHevCase read_planetary_hev_case(io::CaseReader& r) {
    auto N = [&](const char* k) { return r.number(spec(k)); };
    auto I = [&](const char* k) { return static_cast<int>(r.integer(spec(k))); };
    auto S = [&](const char* k) { return r.string(spec(k)); };
    const double deg = M_PI / 180.0;
    PlanetaryHevCase c;
    c.source_name = r.source_name();
    c.text = r.text();
    I("schema");
    S("study");
    c.title = S("title");

    auto& d = c.design;
    // The paper's set is not checked for equally spaced assembly (its Table 1 gives the teeth only).
    const PlanetaryTeeth z = read_planetary_teeth(r, planetary_hev_schema(), "planetary", false);
    d.planets = z.planets;
    d.sun_teeth = z.sun;
    d.planet_teeth = z.planet;
    d.ring_teeth = z.ring;
    d.module_m = N("planetary.module");
    d.pressure_angle_rad = N("planetary.pressure_angle_deg") * deg;
    d.addendum_coefficient = N("planetary.addendum_coefficient");
    d.dedendum_coefficient = N("planetary.dedendum_coefficient");
    d.face_width_m = N("planetary.face_width");
    d.backlash_m = N("planetary.backlash");
    d.translational = S("planetary.model") == "translational_torsional";
    d.phasing = dynamics::parse_phasing(S("planetary.phasing"));
    d.ring_sun_phase_cycles = N("planetary.ring_sun_phase");
    d.sun_runout_m = N("planetary.runout.sun");
    d.planet_runout_m = N("planetary.runout.planet");
    d.ring_runout_m = N("planetary.runout.ring");
    d.sun_equivalent_mass_kg = N("planetary.inertia.sun_equivalent_mass");
    d.planet_equivalent_mass_kg = N("planetary.inertia.planet_equivalent_mass");
    d.ring_equivalent_mass_kg = N("planetary.inertia.ring_equivalent_mass");
    d.carrier_equivalent_mass_kg = N("planetary.inertia.carrier_equivalent_mass");
    d.sun_planet_pair_stiffness_N_m = N("planetary.mesh.sun_planet_stiffness");
    d.ring_planet_pair_stiffness_N_m = N("planetary.mesh.ring_planet_stiffness");
    const bool iso_stiffness = S("planetary.mesh.stiffness_source") == "iso6336";
    d.stiffness_model = dynamics::parse_stiffness_model(S("planetary.mesh.stiffness_model"));
    d.stiffness_harmonics = I("planetary.mesh.smooth_harmonics");
    d.damping.kind = S("planetary.mesh.damping_model") == "ratio" ? dynamics::MeshDamping::Kind::Ratio
                                                                  : dynamics::MeshDamping::Kind::StiffnessProportional;
    d.damping.coefficient = N("planetary.mesh.damping_coefficient");
    d.damping.ratio = N("planetary.mesh.damping_ratio");
    d.member_mass_kg = {N("planetary.translational.sun_mass"), N("planetary.translational.ring_mass"),
                        N("planetary.translational.carrier_mass")};
    d.planet_mass_kg = N("planetary.translational.planet_mass");
    d.bearing_stiffness_N_m = {N("planetary.translational.sun_bearing_stiffness"),
                               N("planetary.translational.ring_bearing_stiffness"),
                               N("planetary.translational.carrier_bearing_stiffness")};
    d.planet_bearing_stiffness_N_m = N("planetary.translational.planet_bearing_stiffness");
    d.bearing_damping_ratio = N("planetary.translational.bearing_damping_ratio");
    // Geometry consistency (contact ratio in (1, 2), no interference) with the file's line numbers.
    const std::vector<std::string> geometry_keys{"planetary.planets", "planetary.sun_teeth", "planetary.planet_teeth",
                                                 "planetary.ring_teeth", "planetary.module", "planetary.pressure_angle_deg",
                                                 "planetary.addendum_coefficient", "planetary.dedendum_coefficient"};
    const auto meshes = planetary_meshes(r, "planetary", "gear geometry is inconsistent: ", geometry_keys, z, d.module_m,
                                         d.pressure_angle_rad, d.addendum_coefficient, d.dedendum_coefficient);
    try {
        if (iso_stiffness && meshes && r.valid({"planetary.face_width"})) {
            // ISO 6336-1 single-pair stiffness c' per unit face width, times the face width.
            const geometry::SpurMesh &sp = meshes->sun_planet, &rp = meshes->ring_planet;
            const double hfp = d.dedendum_coefficient;
            d.sun_planet_pair_stiffness_N_m = d.face_width_m *
                geometry::iso6336_stiffness(d.sun_teeth, d.planet_teeth, 0, 0, d.pressure_angle_rad, 0, hfp,
                                            sp.contact_ratio()).single_pair_N_per_m2;
            d.ring_planet_pair_stiffness_N_m = d.face_width_m *
                geometry::iso6336_stiffness(d.planet_teeth, -d.ring_teeth, 0, 0, d.pressure_angle_rad, 0, hfp,
                                            rp.contact_ratio()).single_pair_N_per_m2;
        }
    } catch (const InputError& e) {
        r.report("planetary", std::string("gear geometry is inconsistent: ") + e.what());
    }

    c.solid = io::read_solid(r, planetary_hev_schema(), "materials");
    c.lubricant = io::read_lubricant(r, planetary_hev_schema());
    N("surface.roughness_ra");   // documents where sigma comes from
    c.roughness = io::read_surface(r, planetary_hev_schema());
    const std::string film = S("tribology.film_formula");
    c.contact.film = film == "paper_eq19" ? tribology::FilmFormula::PaperEq19
                   : film == "dowson_higginson_minimum" ? tribology::FilmFormula::DowsonHigginsonMinimum
                                                        : tribology::FilmFormula::DowsonToyodaCentral;
    c.contact.thermal_inlet_reduction = r.boolean(spec("tribology.thermal_inlet_reduction"));
    c.contact.viscous_load = S("tribology.viscous_load") == "total_load" ? tribology::ViscousLoad::TotalLoad
                                                                         : tribology::ViscousLoad::HydrodynamicShare;

    c.friction_coupling = S("tribology.friction_coupling") == "mesh_moments" ? FrictionCoupling::MeshMoments
                                                                             : FrictionCoupling::RingTorque;
    auto& v = c.vehicle;
    v.mass_kg = N("vehicle.mass");
    v.frontal_area_m2 = N("vehicle.frontal_area");
    v.drag_coefficient = N("vehicle.drag_coefficient");
    v.air_density_kg_m3 = N("vehicle.air_density");
    v.rolling_resistance = N("vehicle.rolling_resistance");
    v.tyre_radius_m = N("vehicle.tyre_radius");
    v.gradient_rad = N("vehicle.gradient_deg") * deg;
    v.reducer_ratio = N("vehicle.reducer_ratio");
    v.differential_ratio = N("vehicle.differential_ratio");
    v.gravity_m_s2 = N("vehicle.gravity");

    c.modes = r.string_list(spec("drive.modes"));
    c.power_split_carrier_speed_rad_s = N("drive.power_split_carrier_speed");
    const double vmin = N("sweep.speed_min"), vmax = N("sweep.speed_max");
    const int count = I("sweep.speed_count");
    if (vmax < vmin) r.report("sweep.speed_max", "must be >= sweep.speed_min");
    if (count > 1 && vmax == vmin) r.report("sweep.speed_count", "several speeds need speed_max > speed_min", {"sweep.speed_min", "sweep.speed_max"});
    for (int i = 0; i < count; ++i)
        c.speeds_m_s.push_back(count == 1 ? vmin : vmin + (vmax - vmin) * i / (count - 1));
    c.continuation = S("sweep.continuation");

    auto& s = c.simulation;
    s.settle_cycles = I("simulation.settle_cycles");
    s.record_cycles = I("simulation.record_cycles");
    s.samples_per_cycle = I("simulation.samples_per_cycle");
    // Every point's record stays in memory until the results are written (about 50 doubles per sample over
    // the meshes and variables): bound the total before anything is allocated, 3e7 samples ~ 12 GB.
    const double samples = double(s.record_cycles) * s.samples_per_cycle * double(c.speeds_m_s.size()) *
                           double(c.modes.size());
    if (samples > 3e7)
        r.report("simulation.record_cycles", "record_cycles x samples_per_cycle x speeds x modes = " +
                                               std::to_string((long long)samples) +
                                               " samples exceeds the 3e7 the results can hold in memory",
                 {"simulation.samples_per_cycle", "sweep.speed_count", "drive.modes"});
    s.integrator.rtol = N("simulation.rtol");
    s.integrator.atol_displacement_m = N("simulation.atol_displacement");
    s.integrator.atol_velocity_m_s = N("simulation.atol_velocity");
    s.integrator.stiff = r.boolean(spec("simulation.stiff"));
    s.integrator.max_steps_per_sample = r.integer(spec("simulation.max_steps"));
    s.integrator.restart_at_discontinuities = r.boolean(spec("simulation.restart_at_discontinuities"));
    s.friction_iterations = I("simulation.friction_iterations");
    s.friction_tolerance = N("simulation.friction_tolerance");
    s.friction_record_cycles = I("simulation.friction_record_cycles");
    s.periodic_probe_cycles = I("simulation.periodic_probe_cycles");
    s.periodic_tolerance = N("simulation.periodic_tolerance");
    if (s.periodic_probe_cycles == 1) r.report("simulation.periodic_probe_cycles", "must be 0 or at least 2 (two cycles are compared)");
    r.reject_unknown_keys(planetary_hev_schema());
    return c;
}

PlanetaryHevCase load_planetary_hev_case(const std::string& path) {
    io::CaseReader r = io::CaseReader::from_file(path);
    return read_planetary_hev_case(r);
}

PlanetaryHevCase parse_planetary_hev_case(const std::string& text, const std::string& source_name) {
    io::CaseReader r = io::CaseReader::from_string(text, source_name);
    return read_planetary_hev_case(r);
}

}  // namespace tribodyn::studies

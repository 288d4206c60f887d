// Case-file schema and reader of the double-helical planetary study.
#include <cmath>

#include "tribodyn/dynamics/mesh_stiffness.hpp"
#include "tribodyn/errors.hpp"
#include "tribodyn/geometry/involute.hpp"
#include "tribodyn/geometry/iso6336.hpp"
#include "tribodyn/io/key_specs.hpp"
#include "tribodyn/io/material_sections.hpp"
#include "tribodyn/studies/double_helical.hpp"
#include "tribodyn/studies/planetary_teeth.hpp"

namespace tribodyn::studies {

using io::KeySpec;
namespace k = io::keys;

namespace {

void add_body_keys(std::vector<KeySpec>& v, const std::string& body, const std::string& what) {
    v.push_back(k::positive("bodies." + body + ".mass", "kg", "mass of " + what));
    v.push_back(k::positive("bodies." + body + ".polar_inertia", "kg m^2", "moment of inertia of " + what + " about its axis"));
    v.push_back(k::positive("bodies." + body + ".diametral_inertia", "kg m^2",
                            "moment of inertia of " + what + " about a diameter through its centre"));
}

void add_support_keys(std::vector<KeySpec>& v, const std::string& name, const std::string& what, bool torsion) {
    const std::string s = "supports." + name;
    v.push_back(k::non_negative(s + ".radial", "N/m", what + ": radial stiffness, each of x and y (0: none)"));
    v.push_back(k::non_negative(s + ".axial", "N/m", what + ": axial stiffness (0: none, floating)"));
    v.push_back(k::non_negative(s + ".tilt", "N m/rad", what + ": tilting stiffness about x and y (0: none)"));
    if (torsion) v.push_back(k::non_negative(s + ".torsional", "N m/rad", what + ": torsional stiffness"));
}

std::vector<KeySpec> make_schema() {
    std::vector<KeySpec> v = {
        k::integer("schema", "case-file schema version", "", 1, 1),
        k::choice("study", "which study this data file is for", "", {"double_helical_planetary"}),
        k::text("title", "free text shown in results and plots", "\"\""),
        // gear set
        k::integer("gear_set.planets", "number of planets, equally spaced", "", 3, 5),
        k::integer("gear_set.sun_teeth", "sun teeth Z_s", "", 6, 500),
        k::integer("gear_set.planet_teeth", "planet teeth Z_p", "", 6, 500),
        k::integer("gear_set.ring_teeth", "ring teeth Z_r (= Z_s + 2 Z_p; (Z_s + Z_r) / planets an integer)", "", 6, 1000),
        k::positive("gear_set.normal_module", "m", "normal module m_n", "", 0.1),
        k::number("gear_set.normal_pressure_angle_deg", "deg", "normal pressure angle alpha_n", "", 10.0, 30.0, true, true),
        k::number("gear_set.helix_angle_deg", "deg", "reference helix angle beta of each half", "", 5.0, 45.0, false, false),
        k::number("gear_set.addendum_coefficient", "-", "tip height / normal module", "1.0", 0.0, 2.0, true),
        k::number("gear_set.dedendum_coefficient", "-", "root depth / normal module (also h_fP of ISO 6336)", "1.25", 0.0, 2.5, true),
        k::positive("gear_set.face_width", "m", "face width of one helical half", "", 1.0),
        k::non_negative("gear_set.gap", "m", "axial gap (relief groove) between the halves", "", 1.0),
        k::choice("gear_set.sun_left_hand", "hand of the sun's left half (the right half has the other)", "\"right\"",
                  {"right", "left"}),
        k::number("gear_set.backlash", "m", "normal backlash of every mesh", "", 0.0, 5e-3),
        k::choice("gear_set.phasing", "planet mesh phasing", "\"sequential\"", {"in_phase", "sequential"}),
        k::number("gear_set.ring_sun_phase", "cycles", "ring-planet mesh phase relative to the sun-planet meshes", "0.0", 0.0, 1.0, false, true),
        k::number("gear_set.half_stagger", "cycles", "mesh phase of the right halves relative to the left (0: apex aligned)", "0.0",
                  0.0, 1.0, false, true),
        // meshes
        k::choice("mesh.stiffness_source", "line stiffness from ISO 6336-1 c_gamma_alpha or given", "\"iso6336\"", {"iso6336", "given"}),
        k::positive("mesh.sun_planet_line_stiffness", "N/m^2", "sun-planet normal stiffness per metre of contact line (source \"given\")", "1e10"),
        k::positive("mesh.ring_planet_line_stiffness", "N/m^2", "ring-planet normal stiffness per metre of contact line (source \"given\")", "1e10"),
        k::choice("mesh.damping_model", "mesh damping: ratio or c = coefficient k / f_mesh", "\"ratio\"", {"ratio", "stiffness_proportional"}),
        k::number("mesh.damping_ratio", "-", "mesh damping ratio", "0.05", 0.0, 1.0),
        k::number("mesh.damping_coefficient", "-", "coefficient of c = coefficient k / f_mesh", "0.009", 0.0, 1.0),
        k::flag("mesh.breakpoints_at_kinks", "restart the integrator at the slope kinks of the contact-line stiffness", "false"),
        // errors
        k::number("errors.sun_eccentricity", "m", "eccentricity of the sun's teeth", "0.0", 0.0, 1e-3),
        k::number("errors.planet_eccentricity", "m", "eccentricity of every planet's teeth", "0.0", 0.0, 1e-3),
        k::number("errors.sun_eccentricity_phase_deg", "deg", "angle of the sun's eccentricity at t = 0 (carrier frame)", "0.0", -360, 360),
        k::number("errors.planet_eccentricity_phase_deg", "deg", "angle of the planets' eccentricity at t = 0", "0.0", -360, 360),
        // bodies
        k::positive("bodies.input_inertia", "kg m^2", "input shaft and driver about their axis"),
        // couplings of the halves
        k::positive("couplings.sun_outer_diameter", "m", "sun between its halves: outer diameter"),
        k::non_negative("couplings.sun_inner_diameter", "m", "sun between its halves: bore"),
        k::positive("couplings.planet_outer_diameter", "m", "planet between its halves: outer diameter"),
        k::non_negative("couplings.planet_inner_diameter", "m", "planet between its halves: bore"),
        k::positive("couplings.ring_outer_diameter", "m", "ring between its halves: outer diameter"),
        k::non_negative("couplings.ring_inner_diameter", "m", "ring between its halves: inner diameter"),
        k::non_negative("couplings.damping", "s", "beta of the couplings' C = beta K", "0.0", 1e-2),
        k::number("supports.damping_ratio", "-", "damping ratio of every support and bearing", "0.02", 0.0, 1.0, false, true),
        // operating points
        k::positive("operating.input_speed", "rad/s", "nominal input (sun) speed"),
        k::number("operating.input_torque", "N m", "nominal input torque (> 0: the sun drives in its positive sense)", "", -1e8, 1e8),
        k::choice("operating.carrier", "carrier output: loaded by the equilibrium torque or held", "\"loaded\"", {"loaded", "held"}),
        k::positive("sweep.speed_min", "rad/s", "lowest input speed of the speed sweep (at the nominal torque)"),
        k::positive("sweep.speed_max", "rad/s", "highest input speed"),
        k::integer("sweep.speed_count", "equally spaced speeds", "", 1, 10000),
        k::positive("sweep.torque_min", "N m", "lowest input torque of the torque sweep (at the nominal speed)"),
        k::positive("sweep.torque_max", "N m", "highest input torque"),
        k::integer("sweep.torque_count", "equally spaced torques", "", 1, 10000),
        // tribology and wear
        k::choice("tribology.contact_model", "tooth contact model of the coupled iteration", "\"numerical\"", {"numerical", "analytical"}),
        k::integer("tribology.positions", "sampled positions along each path of contact", "9", 2, 200),
        k::number("tribology.ellipse_ratio", "-", "Ry / Rx of the crowned-tooth contact ellipse", "", 1.0, 1000.0),
        k::number("tribology.boundary_friction", "-", "friction coefficient of the boundary-lubrication state", "", 0.0, 1.0, true, true),
        k::flag("tribology.thermal", "thermal EHL (energy equation)", "true"),
        k::flag("tribology.mixed", "mixed lubrication (Greenwood-Tripp asperity load) where lambda is low", "true"),
        k::positive("tribology.load_tolerance", "-", "relative change of the dynamic mesh load that ends the iteration", "0.01", 1.0),
        k::integer("tribology.max_iterations", "coupled iterations before a SolverError", "8", 1, 1000),
        k::number("tribology.relaxation", "-", "under-relaxation of the friction coefficients (1: none)", "0.5", 0.0, 1.0, true),
        k::integer("tribology.ehl_levels", "multigrid levels of the numerical EHL solves", "4", 2, 7),
        k::integer("tribology.ehl_coarse_intervals_x", "intervals of the coarsest EHL grid along x", "16", 4, 64),
        k::choice("tribology.ehl_relaxation", "EHL relaxation: x-line (long ellipses) or point", "\"xline\"", {"xline", "point"}),
        k::number("tribology.ehl_inlet", "Hertz half-widths", "EHL domain starts at x = -inlet", "4.5", 0.5, 50.0),
        k::number("tribology.ehl_outlet", "Hertz half-widths", "EHL domain ends at x = +outlet", "1.5", 0.5, 20.0),
        k::number("tribology.ehl_side_margin", "Hertz half-widths", "EHL domain half-width in y beyond the Hertz b", "1.5", 0.25, 20.0),
        k::number("tribology.ehl_min_coarse_intervals_minor_axis", "-", "coarsest EHL grid intervals across the minor Hertz semi-axis (0: off)", "0", 0.0, 64.0),
        k::number("tribology.ehl_min_fine_intervals_minor_axis", "-", "finest EHL grid intervals across the minor Hertz semi-axis (0: off)", "0", 0.0, 1024.0),
        k::flag("tribology.ehl_size_by_minor_axis", "refine the EHL grid until the two minima hold (else an error)", "false"),
        k::flag("tribology.ehl_adaptive_load_relaxation", "EHL: scale the film-constant step at gear loads", "false"),
        k::integer("tribology.ehl_max_cycles_per_level", "EHL multigrid cycles allowed per grid", "12", 1, 200),
        k::flag("tribology.ehl_path_continuation", "numerical EHL: solve each path's positions in order, each started from the previous one's state", "true"),
        k::choice("tribology.wear_gap", "how the worn flanks enter the numerical EHL gap: the profile itself, or its curvature as an Rx correction (the analytical model: always the curvature)", "\"profile\"", {"profile", "curvature"}),
        k::flag("tribology.contact_maps", "pressure / film / temperature maps of the most loaded contact (numerical EHL)", "true"),
        k::flag("wear.enabled", "run the wear update steps", "true"),
        k::positive("wear.update_cycles", "cycles", "c_k: sun cycles per wear update step"),
        k::positive("wear.total_cycles", "cycles", "sun cycles to run"),
        k::positive("wear.running_in.end_cycles", "cycles", "end of running-in"),
        k::positive("wear.running_in.archard_coefficient", "m^2/N", "Archard k during running-in"),
        k::positive("wear.running_in.final_roughness", "m", "composite rms roughness at the end of running-in"),
        k::positive("wear.stable.end_cycles", "cycles", "end of stable wear (start of severe wear)"),
        k::positive("wear.stable.archard_coefficient", "m^2/N", "Archard k in stable wear"),
        k::positive("wear.severe.archard_coefficient", "m^2/N", "Archard k in severe wear"),
        // simulation
        k::integer("simulation.settle_cycles", "mesh cycles discarded as start-up transient", "40", 1, 100000),
        k::integer("simulation.record_cycles", "mesh cycles recorded", "64", 1, 100000),
        k::integer("simulation.samples_per_cycle", "output samples per mesh cycle", "20", 4, 1000),
        k::number("simulation.rtol", "-", "CVODE relative tolerance", "1e-6", 1e-12, 1e-2),
        k::positive("simulation.atol_displacement", "m", "CVODE absolute tolerance on displacements", "1e-12"),
        k::positive("simulation.atol_velocity", "m/s", "CVODE absolute tolerance on velocities", "1e-9"),
        k::flag("simulation.stiff", "BDF with Newton (true) or Adams (false)", "true"),
        k::integer("simulation.max_steps", "CVODE step limit between two output samples", "500000", 1, 1e9),
    };
    add_body_keys(v, "sun_half", "one sun half");
    add_body_keys(v, "planet_half", "one planet half");
    add_body_keys(v, "ring_half", "one ring half");
    add_body_keys(v, "carrier", "the carrier (with the planet pins)");
    add_support_keys(v, "spline", "spline, sun to the input shaft (shared by the halves; torsional: shaft to sun)", true);
    add_support_keys(v, "planet_bearing", "bearing of each planet half on the carrier", false);
    add_support_keys(v, "carrier_bearing", "carrier bearings to the housing", false);
    add_support_keys(v, "ring", "support of each ring half in the housing", true);
    io::add_solid_keys(v, "materials", nullptr);
    v.push_back(k::number("lubricant.temperature", "K", "oil inlet (bulk) temperature at which the viscosity is given",
                          "", 200.0, 500.0));
    v.push_back(k::positive("materials.thermal_expansion", "1/K",
                            "linear thermal expansion coefficient of the teeth (thermal profile deviation)", "11.5e-6", 1e-3));
    io::add_lubricant_keys(v, nullptr);
    io::add_surface_keys(v, nullptr);
    return v;
}

const KeySpec& spec(const std::string& key) { return io::find_spec(double_helical_schema(), key); }

std::vector<double> sweep(io::CaseReader& r, const std::string& what) {
    const double lo = r.number(spec("sweep." + what + "_min")), hi = r.number(spec("sweep." + what + "_max"));
    const int n = static_cast<int>(r.integer(spec("sweep." + what + "_count")));
    const std::string min = "sweep." + what + "_min", max = "sweep." + what + "_max";
    if (hi < lo) r.report(max, "must be >= " + min);
    if (n > 1 && hi == lo) r.report("sweep." + what + "_count", "several points need " + what + "_max > " + what + "_min", {min, max});
    std::vector<double> out;
    for (int i = 0; i < n; ++i) out.push_back(n == 1 ? lo : lo + (hi - lo) * i / (n - 1));
    return out;
}

}  // namespace

const std::vector<KeySpec>& double_helical_schema() {
    static const std::vector<KeySpec> schema = make_schema();
    return schema;
}

DoubleHelicalCase read_double_helical_case(io::CaseReader& r) {
    auto N = [&](const std::string& key) { return r.number(spec(key)); };
    auto I = [&](const std::string& key) { return static_cast<int>(r.integer(spec(key))); };
    auto S = [&](const std::string& key) { return r.string(spec(key)); };
    auto B = [&](const std::string& key) { return r.boolean(spec(key)); };
    const double deg = M_PI / 180.0;
    DoubleHelicalCase c;
    c.source_name = r.source_name();
    c.text = r.text();
    I("schema");
    S("study");
    c.title = S("title");

    auto& d = c.design;
    const PlanetaryTeeth z = read_planetary_teeth(r, double_helical_schema(), "gear_set", true);
    d.planets = z.planets;
    d.sun_teeth = z.sun;
    d.planet_teeth = z.planet;
    d.ring_teeth = z.ring;
    d.normal_module_m = N("gear_set.normal_module");
    d.normal_pressure_angle_rad = N("gear_set.normal_pressure_angle_deg") * deg;
    d.helix_angle_rad = N("gear_set.helix_angle_deg") * deg;
    d.addendum_coefficient = N("gear_set.addendum_coefficient");
    d.dedendum_coefficient = N("gear_set.dedendum_coefficient");
    d.face_width_m = N("gear_set.face_width");
    d.gap_m = N("gear_set.gap");
    d.sun_left_hand = S("gear_set.sun_left_hand") == "right" ? 1 : -1;
    d.backlash_m = N("gear_set.backlash");
    d.phasing = dynamics::parse_phasing(S("gear_set.phasing"));
    d.ring_sun_phase_cycles = N("gear_set.ring_sun_phase");
    d.half_stagger_cycles = N("gear_set.half_stagger");

    // Transverse geometry (the builder's): contact ratios, and the geometry errors with the file's line.
    const double cb = std::cos(d.helix_angle_rad), at = std::atan(std::tan(d.normal_pressure_angle_rad) / cb);
    const double bb = std::atan(std::tan(d.helix_angle_rad) * std::cos(at));
    const auto transverse = planetary_meshes(
        r, "gear_set.sun_teeth", "transverse geometry of the set: ",
        {"gear_set.planets", "gear_set.sun_teeth", "gear_set.planet_teeth", "gear_set.ring_teeth", "gear_set.normal_module",
         "gear_set.normal_pressure_angle_deg", "gear_set.helix_angle_deg", "gear_set.addendum_coefficient",
         "gear_set.dedendum_coefficient"},
        z, d.normal_module_m / cb, at, d.addendum_coefficient * cb, d.dedendum_coefficient * cb);
    const double eps_sp = transverse ? transverse->sun_planet.contact_ratio() : 0.0;  // used only with `transverse`
    const double eps_rp = transverse ? transverse->ring_planet.contact_ratio() : 0.0;
    const bool iso = S("mesh.stiffness_source") == "iso6336";
    d.sun_planet_line_stiffness_N_per_m2 = N("mesh.sun_planet_line_stiffness");
    d.ring_planet_line_stiffness_N_per_m2 = N("mesh.ring_planet_line_stiffness");
    if (iso && transverse) {
        // ISO 6336-1 method B c_gamma_alpha per unit face width (helical: virtual teeth, c' cos(beta)), on the
        // helical normal per metre of contact line (mesh_stiffness.hpp).
        const double hfp = d.dedendum_coefficient, an = d.normal_pressure_angle_rad, b = d.helix_angle_rad;
        const double cg_sp = geometry::iso6336_stiffness(d.sun_teeth, d.planet_teeth, 0, 0, an, b, hfp, eps_sp).mesh_N_per_m2;
        const double cg_rp = geometry::iso6336_stiffness(d.planet_teeth, -d.ring_teeth, 0, 0, an, b, hfp, eps_rp).mesh_N_per_m2;
        d.sun_planet_line_stiffness_N_per_m2 = dynamics::line_stiffness_from_iso6336(cg_sp, eps_sp, bb);
        d.ring_planet_line_stiffness_N_per_m2 = dynamics::line_stiffness_from_iso6336(cg_rp, eps_rp, bb);
    }
    const bool ratio = S("mesh.damping_model") == "ratio";
    d.damping.kind = ratio ? dynamics::MeshDamping::Kind::Ratio : dynamics::MeshDamping::Kind::StiffnessProportional;
    d.damping.ratio = N("mesh.damping_ratio");
    d.damping.coefficient = N("mesh.damping_coefficient");
    d.breakpoints_at_kinks = B("mesh.breakpoints_at_kinks");
    d.sun_eccentricity_m = N("errors.sun_eccentricity");
    d.planet_eccentricity_m = N("errors.planet_eccentricity");
    d.sun_eccentricity_phase_rad = N("errors.sun_eccentricity_phase_deg") * deg;
    d.planet_eccentricity_phase_rad = N("errors.planet_eccentricity_phase_deg") * deg;

    const auto body = [&](const std::string& name) {
        return dynamics::RigidBodyProperties{N("bodies." + name + ".mass"), N("bodies." + name + ".polar_inertia"),
                                             N("bodies." + name + ".diametral_inertia")};
    };
    d.sun_half = body("sun_half");
    d.planet_half = body("planet_half");
    d.ring_half = body("ring_half");
    d.carrier = body("carrier");
    d.input_inertia_kg_m2 = N("bodies.input_inertia");
    const auto coupling = [&](const std::string& name) {
        const std::string outer = "couplings." + name + "_outer_diameter", inner = "couplings." + name + "_inner_diameter";
        dynamics::HalfCoupling h{N(outer), N(inner)};
        if (h.inner_diameter_m >= h.outer_diameter_m) r.report(inner, "must be smaller than " + outer);
        return h;
    };
    d.sun_coupling = coupling("sun");
    d.planet_coupling = coupling("planet");
    d.ring_coupling = coupling("ring");
    d.coupling_damping_s = N("couplings.damping");
    const auto support = [&](const std::string& name, bool torsion) {
        const std::string s = "supports." + name;
        return dynamics::SupportStiffness{N(s + ".radial"), N(s + ".axial"), N(s + ".tilt"), torsion ? N(s + ".torsional") : 0.0};
    };
    d.spline = support("spline", true);
    d.planet_bearing = support("planet_bearing", false);
    d.carrier_bearing = support("carrier_bearing", false);
    d.ring_support = support("ring", true);
    d.support_damping_ratio = N("supports.damping_ratio");

    c.solid = io::read_solid(r, double_helical_schema(), "materials");
    c.thermal_expansion_per_K = N("materials.thermal_expansion");
    c.oil_temperature_K = N("lubricant.temperature");
    c.lubricant = io::read_lubricant(r, double_helical_schema());
    c.roughness = io::read_surface(r, double_helical_schema());
    d.youngs_modulus_Pa = c.solid.youngs_modulus_Pa;
    d.poisson_ratio = c.solid.poisson_ratio;

    c.nominal.input_speed_rad_s = N("operating.input_speed");
    c.nominal.input_torque_N_m = N("operating.input_torque");
    if (c.nominal.input_torque_N_m == 0) r.report("operating.input_torque", "must be non-zero (it sets the loaded flank)");
    c.nominal.carrier_held = S("operating.carrier") == "held";
    c.sweep_speeds_rad_s = sweep(r, "speed");
    c.sweep_torques_N_m = sweep(r, "torque");

    auto& t = c.tribology;
    t.contact_model = S("tribology.contact_model");
    t.positions = I("tribology.positions");
    t.ellipse_ratio = N("tribology.ellipse_ratio");
    t.boundary_friction = N("tribology.boundary_friction");
    t.thermal = B("tribology.thermal");
    t.mixed = B("tribology.mixed");
    t.load_tolerance = N("tribology.load_tolerance");
    t.max_iterations = I("tribology.max_iterations");
    t.relaxation = N("tribology.relaxation");
    t.ehl_levels = I("tribology.ehl_levels");
    t.ehl_coarse_intervals_x = I("tribology.ehl_coarse_intervals_x");
    t.ehl_relaxation = S("tribology.ehl_relaxation");
    t.ehl_inlet = N("tribology.ehl_inlet");
    t.ehl_outlet = N("tribology.ehl_outlet");
    t.ehl_side_margin = N("tribology.ehl_side_margin");
    t.ehl_min_coarse_intervals_minor_axis = N("tribology.ehl_min_coarse_intervals_minor_axis");
    t.ehl_min_fine_intervals_minor_axis = N("tribology.ehl_min_fine_intervals_minor_axis");
    t.ehl_size_by_minor_axis = B("tribology.ehl_size_by_minor_axis");
    t.ehl_adaptive_load_relaxation = B("tribology.ehl_adaptive_load_relaxation");
    t.ehl_max_cycles_per_level = I("tribology.ehl_max_cycles_per_level");
    t.contact_maps = B("tribology.contact_maps");
    t.wear_gap = S("tribology.wear_gap");
    t.ehl_path_continuation = B("tribology.ehl_path_continuation");

    auto& w = c.wear;
    w.enabled = B("wear.enabled");
    w.update_cycles = N("wear.update_cycles");
    w.total_cycles = N("wear.total_cycles");
    w.stages = {{"running_in", N("wear.running_in.end_cycles"), N("wear.running_in.archard_coefficient"),
                 N("wear.running_in.final_roughness")},
                {"stable", N("wear.stable.end_cycles"), N("wear.stable.archard_coefficient"), 0.0},
                {"severe", w.total_cycles, N("wear.severe.archard_coefficient"), 0.0}};
    if (w.stages[0].final_roughness_m > c.roughness.sigma_m)
        r.report("wear.running_in.final_roughness", "must not exceed surface.composite_rms_roughness (running-in smooths)");
    w.stages[1].final_roughness_m = w.stages[2].final_roughness_m = w.stages[0].final_roughness_m;
    if (w.stages[1].end_cycles <= w.stages[0].end_cycles)
        r.report("wear.stable.end_cycles", "must exceed wear.running_in.end_cycles");
    if (w.total_cycles < w.stages[1].end_cycles) r.report("wear.total_cycles", "must be >= wear.stable.end_cycles");
    if (w.update_cycles > w.total_cycles) r.report("wear.update_cycles", "must not exceed wear.total_cycles");

    auto& s = c.simulation;
    s.settle_cycles = I("simulation.settle_cycles");
    s.record_cycles = I("simulation.record_cycles");
    s.samples_per_cycle = I("simulation.samples_per_cycle");
    s.integrator.rtol = N("simulation.rtol");
    s.integrator.atol_displacement_m = N("simulation.atol_displacement");
    s.integrator.atol_velocity_m_s = N("simulation.atol_velocity");
    s.integrator.stiff = B("simulation.stiff");
    s.integrator.max_steps_per_sample = r.integer(spec("simulation.max_steps"));
    // The builder's own checks (e.g. a zero-inertia body) with the source named, from values that were all read.
    if (r.clean()) {
        try {
            dynamics::build_double_helical_planetary(d, c.nominal);
        } catch (const InputError& e) {
            throw InputError(r.source_name() + ": " + e.what());
        }
    }
    r.reject_unknown_keys(double_helical_schema());
    return c;
}

DoubleHelicalCase load_double_helical_case(const std::string& path) {
    io::CaseReader r = io::CaseReader::from_file(path);
    return read_double_helical_case(r);
}

DoubleHelicalCase parse_double_helical_case(const std::string& text, const std::string& source_name) {
    io::CaseReader r = io::CaseReader::from_string(text, source_name);
    return read_double_helical_case(r);
}

}  // namespace tribodyn::studies

// Schemas and readers of the model API's gear-system data files (gear pair, planetary).
#include "tribodyn/studies/system_data.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <tuple>
#include <utility>

#include "tribodyn/errors.hpp"
#include "tribodyn/io/key_specs.hpp"
#include "tribodyn/io/material_sections.hpp"

namespace tribodyn::studies {

using io::KeySpec;
namespace k = io::keys;
using dynamics::GearPairDesign;
using dynamics::PlanetaryDesign;

namespace {

constexpr double kDeg = M_PI / 180.0;

/// A design default as TOML text: the shortest decimal that reads back to the same double.
std::string num(double x) {
    char buf[32];
    // Plain decimals between 1e-3 and 1e6 (20.0, not 2e+01), exponents outside.
    const double a = std::abs(x);
    const int first = a >= 1.0 && a < 1e6 ? static_cast<int>(std::floor(std::log10(a))) + 1 : 1;
    for (int digits = first; digits <= 17; ++digits) {
        std::snprintf(buf, sizeof buf, "%.*g", digits, x);
        if (std::strtod(buf, nullptr) == x) break;
    }
    std::string s(buf);
    if (s.find_first_of(".en") == std::string::npos) s += ".0";  // a TOML float, not an integer
    return s;
}
std::string integer_text(int x) { return std::to_string(x); }
std::string bool_text(bool b) { return b ? "true" : "false"; }
std::string quoted(const std::string& s) { return "\"" + s + "\""; }

const char* stiffness_model_name(dynamics::StiffnessModel m) {
    return m == dynamics::StiffnessModel::PairsInContact ? "pairs_in_contact"
         : m == dynamics::StiffnessModel::Constant       ? "constant" : "smooth";
}
const char* damping_name(dynamics::MeshDamping::Kind k) {
    return k == dynamics::MeshDamping::Kind::Ratio ? "ratio" : "stiffness_proportional";
}

KeySpec header_system(const std::string& kind) {
    return k::choice("system", "which gear system this data file describes", "", {kind});
}

// Rows shared by both schemas: header, tooth proportions and mesh model (defaults of the given design).
template <class Design>
void add_common_keys(std::vector<KeySpec>& v, const std::string& kind, const Design& d) {
    v.push_back(k::integer("schema", "data-file schema version", "", 1, 1));
    v.push_back(header_system(kind));
    v.push_back(k::text("title", "free text", "\"\""));
    v.push_back(k::number("gear_set.addendum_coefficient", "-", "tip height / module", num(d.addendum_coefficient), 0.0, 2.0, true));
    v.push_back(k::number("gear_set.dedendum_coefficient", "-", "root depth / module", num(d.dedendum_coefficient), 0.0, 2.5, true));
    v.push_back(k::positive("gear_set.face_width", "m", "face width", "", 1.0));
    v.push_back(k::number("gear_set.backlash", "m", "backlash along the line of action", num(d.backlash_m), 0.0, 5e-3));
    v.push_back(k::choice("mesh.stiffness_model",
                          "pairs_in_contact: pair stiffness x pairs in contact; constant: the cycle mean; smooth: Fourier series",
                          quoted(stiffness_model_name(d.stiffness_model)), {"pairs_in_contact", "constant", "smooth"}));
    v.push_back(k::integer("mesh.stiffness_harmonics", "harmonics of the smooth stiffness model", integer_text(d.stiffness_harmonics), 1, 100));
    v.push_back(k::choice("mesh.damping_model", "ratio: c = 2 zeta sqrt(k_mean m_eq); stiffness_proportional: c = coefficient k / f_mesh",
                          quoted(damping_name(d.damping.kind)), {"ratio", "stiffness_proportional"}));
    v.push_back(k::number("mesh.damping_ratio", "-", "zeta of the ratio damping model", num(d.damping.ratio), 0.0, 1.0));
    v.push_back(k::number("mesh.damping_coefficient", "-", "coefficient of the stiffness_proportional model",
                          num(d.damping.coefficient), 0.0, 1.0));
    v.push_back(k::flag("mesh.friction", "add tooth-friction moments (coefficients start at 0, set from Python)", bool_text(d.mesh_friction)));
}

template <class Design>
void read_common(io::CaseReader& r, const std::vector<KeySpec>& schema, Design& d, std::string& title) {
    auto spec = [&](const std::string& key) -> const KeySpec& { return io::find_spec(schema, key); };
    r.integer(spec("schema"));
    r.string(spec("system"));
    title = r.string(spec("title"));
    d.addendum_coefficient = r.number(spec("gear_set.addendum_coefficient"));
    d.dedendum_coefficient = r.number(spec("gear_set.dedendum_coefficient"));
    d.face_width_m = r.number(spec("gear_set.face_width"));
    d.backlash_m = r.number(spec("gear_set.backlash"));
    d.stiffness_model = dynamics::parse_stiffness_model(r.string(spec("mesh.stiffness_model")));
    d.stiffness_harmonics = static_cast<int>(r.integer(spec("mesh.stiffness_harmonics")));
    d.damping.kind = r.string(spec("mesh.damping_model")) == "ratio" ? dynamics::MeshDamping::Kind::Ratio
                                                                      : dynamics::MeshDamping::Kind::StiffnessProportional;
    d.damping.ratio = r.number(spec("mesh.damping_ratio"));
    d.damping.coefficient = r.number(spec("mesh.damping_coefficient"));
    d.mesh_friction = r.boolean(spec("mesh.friction"));
}

/// A mesh stiffness stated per tooth pair or as the cycle mean (exactly one of the two keys, > 0): returns
/// (pair, mean) with the other 0; the pair stiffness of a mean follows once the contact ratio is known.
std::pair<double, double> pair_or_mean(io::CaseReader& r, const std::vector<KeySpec>& schema, const std::string& pair_key,
                                       const std::string& mean_key) {
    const bool has_pair = r.has(pair_key), has_mean = r.has(mean_key);
    if (has_pair == has_mean)
        r.report(has_pair ? mean_key : pair_key, has_pair ? "give the pair stiffness or the mean, not both"
                                                        : "missing; expected " + pair_key + " (one tooth pair) or " + mean_key +
                                                              " (cycle mean) > 0 N/m");
    const double pair = r.number(io::find_spec(schema, pair_key)), mean = r.number(io::find_spec(schema, mean_key));
    if (pair + mean <= 0) r.report(has_pair ? pair_key : mean_key, "expected > 0 N/m", {pair_key, mean_key});
    return {pair, mean};
}

/// The builder's own checks with the file named (they name the design field).
template <class F>
void check_with_builder(const io::CaseReader& r, F&& build) {
    try {
        build();
    } catch (const InputError& e) {
        throw InputError(r.source_name() + ": " + e.what());
    }
}

/// Rows grouped by table in the order of `sections` (the first part of each key), for the reference page.
std::vector<KeySpec> by_section(std::vector<KeySpec> v, const std::vector<std::string>& sections) {
    auto rank = [&](const KeySpec& s) {
        const std::string head = s.key.substr(0, s.key.find('.'));
        for (std::size_t i = 0; i < sections.size(); ++i)
            if (sections[i] == head) return i;
        return sections.size();
    };
    std::stable_sort(v.begin(), v.end(), [&](const KeySpec& a, const KeySpec& b) { return rank(a) < rank(b); });
    return v;
}

std::vector<KeySpec> make_gear_pair_schema() {
    const GearPairDesign d;
    std::vector<KeySpec> v;
    add_common_keys(v, "gear_pair", d);
    const std::vector<KeySpec> rows = {
        k::integer("gear_set.pinion_teeth", "teeth of the pinion (gear 1, driving)", "", 6, 1000),
        k::integer("gear_set.gear_teeth", "teeth of the gear (gear 2)", "", 6, 10000),
        k::positive("gear_set.normal_module", "m", "normal module", "", 0.1),
        k::number("gear_set.normal_pressure_angle_deg", "deg", "normal pressure angle", num(d.pressure_angle_rad / kDeg), 0.0, 45.0, true, true),
        k::number("gear_set.helix_angle_deg", "deg", "reference helix angle (0: spur; sign: hand of the pinion)",
                  num(d.helix_angle_rad / kDeg), -60.0, 60.0, true, true),
        k::non_negative("mesh.pair_stiffness", "N/m", "stiffness of ONE tooth pair along the line of action (or mesh.mean_stiffness)", "0.0"),
        k::non_negative("mesh.mean_stiffness", "N/m", "the cycle mean instead: pair stiffness = mean / contact ratio", "0.0"),
        k::numbers("static_error.amplitudes", "m", "static transmission error along the line of action: harmonic amplitudes", "[]", 0.0, 1e-3),
        k::numbers("static_error.frequencies", "Hz", "their frequencies (one per amplitude)", "[]", 0.0, 1e9),
        k::numbers("static_error.phases_deg", "deg", "their phases, A sin(2 pi f t + phase) (one per amplitude)", "[]", -360.0, 360.0),
        k::choice("model.coordinates", "torsional: theta_z; lateral: x, y, theta_z on radial bearings; spatial: all six",
                  "\"torsional\"", {"torsional", "lateral", "spatial"}),
        k::positive("pinion.inertia", "kg m^2", "pinion's moment of inertia about its axis"),
        k::positive("gear.inertia", "kg m^2", "gear's moment of inertia about its axis"),
        k::positive("pinion.mass", "kg", "pinion's mass (lateral, spatial)", num(d.pinion_mass_kg)),
        k::positive("gear.mass", "kg", "gear's mass (lateral, spatial)", num(d.gear_mass_kg)),
        k::positive("pinion.tilt_inertia", "kg m^2", "pinion's inertia about x and y (spatial)", num(d.pinion_tilt_inertia_kg_m2)),
        k::positive("gear.tilt_inertia", "kg m^2", "gear's inertia about x and y (spatial)", num(d.gear_tilt_inertia_kg_m2)),
        k::positive("bearings.stiffness", "N/m", "radial (spatial: and axial) stiffness of each gear's bearings", num(d.bearing_stiffness_N_m)),
        k::positive("bearings.tilt_stiffness", "N m/rad", "tilting stiffness of each gear's bearings (spatial)", num(d.tilt_stiffness_N_m_rad)),
        k::number("bearings.damping_ratio", "-", "damping ratio of each bearing coordinate with its gear's mass",
                  num(d.bearing_damping_ratio), 0.0, 1.0),
        k::positive("operating.pinion_speed", "rad/s", "nominal pinion speed (the gear turns the other way)"),
        k::number("operating.pinion_torque", "N m", "driving torque on the pinion (> 0 loads the drive flank)", "", -1e9, 1e9),
    };
    v.insert(v.end(), rows.begin(), rows.end());
    return by_section(v, {"schema", "system", "title", "gear_set", "mesh", "static_error", "model", "pinion", "gear",
                          "bearings", "operating"});
}

const char* kMembers[] = {"sun", "ring", "carrier"};

void add_member_keys(std::vector<KeySpec>& v, const PlanetaryDesign& d, int i) {
    const std::string m = kMembers[i];
    const double eq[] = {d.sun_equivalent_mass_kg, d.ring_equivalent_mass_kg, d.carrier_equivalent_mass_kg};
    v.push_back(k::non_negative(m + ".inertia", "kg m^2", "moment of inertia about the axis (or " + m + ".equivalent_mass)", "0.0"));
    v.push_back(k::positive(m + ".equivalent_mass", "kg",
                            std::string("I / r^2 on the PITCH radius") + (i == 2 ? " r_s + r_p" : "") +
                                ", used when inertia is 0 (the literature often uses the base radius: convert)",
                            num(eq[i])));
    v.push_back(k::positive(m + ".mass", "kg", "mass (translational model)", num(d.member_mass_kg[i])));
    v.push_back(k::positive(m + ".bearing_stiffness", "N/m", "bearing stiffness, each of x and y (translational model)",
                            num(d.bearing_stiffness_N_m[i])));
    v.push_back(k::non_negative(m + ".torsional_support_stiffness", "N m/rad", "rotation to the housing (0: none)",
                                num(d.torsional_support_stiffness_N_m_rad[i])));
    v.push_back(k::non_negative(m + ".torsional_support_damping", "N m s/rad", "damping of that support",
                                num(d.torsional_support_damping_N_m_s_rad[i])));
    v.push_back(k::number(m + ".speed", "rad/s", "nominal speed (not for the member named by operating.solve_speed_of)", "0.0", -1e6, 1e6));
    v.push_back(k::flag(m + ".held", "the member is held (no rotation coordinate)", "false"));
}

std::vector<KeySpec> make_planetary_schema() {
    const PlanetaryDesign d;
    std::vector<KeySpec> v;
    add_common_keys(v, "planetary", d);
    const std::vector<KeySpec> rows = {
        k::integer("gear_set.sun_teeth", "sun teeth Z_s", "", 6, 1000),
        k::integer("gear_set.planet_teeth", "planet teeth Z_p", "", 6, 1000),
        k::integer("gear_set.ring_teeth", "ring teeth Z_r", "", 6, 10000),
        k::integer("gear_set.planets", "number of planets, equally spaced", "", 1, 12),
        k::positive("gear_set.module", "m", "module", "", 0.1),
        k::number("gear_set.pressure_angle_deg", "deg", "pressure angle", num(d.pressure_angle_rad / kDeg), 0.0, 45.0, true, true),
        k::choice("gear_set.phasing", "planet mesh phasing: in_phase or sequential (Parker & Lin 2004)", "\"in_phase\"",
                  {"in_phase", "sequential"}),
        k::number("gear_set.ring_sun_phase", "cycles", "ring-planet mesh phase relative to the sun-planet meshes",
                  num(d.ring_sun_phase_cycles), 0.0, 1.0, false, true),
        k::non_negative("mesh.sun_planet_pair_stiffness", "N/m", "ONE sun-planet tooth pair along the line of action (or the mean)", "0.0"),
        k::non_negative("mesh.sun_planet_mean_stiffness", "N/m", "the cycle mean instead: pair stiffness = mean / contact ratio", "0.0"),
        k::non_negative("mesh.ring_planet_pair_stiffness", "N/m", "ONE ring-planet tooth pair along the line of action (or the mean)", "0.0"),
        k::non_negative("mesh.ring_planet_mean_stiffness", "N/m", "the cycle mean instead: pair stiffness = mean / contact ratio", "0.0"),
        k::flag("model.translational", "translational-torsional model (Lin & Parker 1999); false: torsional", bool_text(d.translational)),
        k::non_negative("planet.inertia", "kg m^2", "one planet's moment of inertia about its axis (or planet.equivalent_mass)", "0.0"),
        k::positive("planet.equivalent_mass", "kg", "I / r_pitch^2 of one planet, used when inertia is 0", num(d.planet_equivalent_mass_kg)),
        k::positive("planet.mass", "kg", "one planet's mass (translational model)", num(d.planet_mass_kg)),
        k::positive("planet.bearing_stiffness", "N/m", "planet bearing to the carrier, radial and tangential (translational)",
                    num(d.planet_bearing_stiffness_N_m)),
        k::non_negative("sun.runout", "m", "eccentricity of the sun's teeth", num(d.sun_runout_m), 1e-3),
        k::non_negative("ring.runout", "m", "eccentricity of the ring's teeth", num(d.ring_runout_m), 1e-3),
        k::non_negative("planet.runout", "m", "eccentricity of every planet's teeth", num(d.planet_runout_m), 1e-3),
        k::number("bearings.damping_ratio", "-", "damping ratio of every bearing (translational model)",
                  num(d.bearing_damping_ratio), 0.0, 1.0),
        k::choice("operating.solve_speed_of", "member whose speed follows from the Willis equation (none: all given)",
                  "\"none\"", {"none", "sun", "ring", "carrier"}),
        k::choice("operating.load_member", "member carrying operating.load_torque", "", {"sun", "ring", "carrier"}),
        k::number("operating.load_torque", "N m", "equilibrium torque on the load member (the others: ideal equilibrium)", "", -1e9, 1e9),
    };
    v.insert(v.end(), rows.begin(), rows.end());
    for (int i = 0; i < 3; ++i) add_member_keys(v, d, i);
    return by_section(v, {"schema", "system", "title", "gear_set", "mesh", "model", "sun", "ring", "carrier", "planet",
                          "bearings", "operating"});
}

}  // namespace

const std::vector<KeySpec>& gear_pair_schema() {
    static const std::vector<KeySpec> schema = make_gear_pair_schema();
    return schema;
}

const std::vector<KeySpec>& planetary_schema() {
    static const std::vector<KeySpec> schema = make_planetary_schema();
    return schema;
}

std::string system_kind(io::CaseReader& r) {
    if (!r.has("system") && r.has("study")) return "double_helical_planetary";  // its schema checks `study`
    static const KeySpec kind = k::choice(
        "system", "which gear system the file describes (a double-helical planetary's data has study = \"double_helical_planetary\")",
        "", {"gear_pair", "planetary"});
    const std::string name = r.string(kind);
    r.throw_problems();   // the kind chooses the schema: nothing else can be read without it
    return name;
}

GearPairData read_gear_pair_data(io::CaseReader& r) {
    const auto& schema = gear_pair_schema();
    auto N = [&](const std::string& key) { return r.number(io::find_spec(schema, key)); };
    auto I = [&](const std::string& key) { return static_cast<int>(r.integer(io::find_spec(schema, key))); };
    GearPairData out;
    out.source_name = r.source_name();
    GearPairDesign& d = out.design;
    read_common(r, schema, d, out.title);
    d.pinion_teeth = I("gear_set.pinion_teeth");
    d.gear_teeth = I("gear_set.gear_teeth");
    d.module_m = N("gear_set.normal_module");
    d.pressure_angle_rad = N("gear_set.normal_pressure_angle_deg") * kDeg;
    d.helix_angle_rad = N("gear_set.helix_angle_deg") * kDeg;
    double pair_k = 0, mean_k = 0;  // plain variables: C++17 lambdas cannot capture structured bindings
    std::tie(pair_k, mean_k) = pair_or_mean(r, schema, "mesh.pair_stiffness", "mesh.mean_stiffness");
    d.pair_stiffness_N_m = pair_k > 0 ? pair_k : 1.0;  // a mean is converted below
    const auto a = r.number_list(io::find_spec(schema, "static_error.amplitudes"));
    const auto f = r.number_list(io::find_spec(schema, "static_error.frequencies"));
    const auto p = r.number_list(io::find_spec(schema, "static_error.phases_deg"));
    const std::string per_amplitude = "expected one per amplitude (" + std::to_string(a.size()) + ")";
    if (f.size() != a.size()) r.report("static_error.frequencies", per_amplitude, {"static_error.amplitudes"});
    if (p.size() != a.size()) r.report("static_error.phases_deg", per_amplitude, {"static_error.amplitudes"});
    if (f.size() == a.size() && p.size() == a.size())
        for (std::size_t i = 0; i < a.size(); ++i) d.static_error_m.push_back({a[i], f[i], p[i] * kDeg});
    d.coordinates = dynamics::parse_pair_coordinates(r.string(io::find_spec(schema, "model.coordinates")));
    d.pinion_inertia_kg_m2 = N("pinion.inertia");
    d.gear_inertia_kg_m2 = N("gear.inertia");
    d.pinion_mass_kg = N("pinion.mass");
    d.gear_mass_kg = N("gear.mass");
    d.pinion_tilt_inertia_kg_m2 = N("pinion.tilt_inertia");
    d.gear_tilt_inertia_kg_m2 = N("gear.tilt_inertia");
    d.bearing_stiffness_N_m = N("bearings.stiffness");
    d.tilt_stiffness_N_m_rad = N("bearings.tilt_stiffness");
    d.bearing_damping_ratio = N("bearings.damping_ratio");
    out.pinion_speed_rad_s = N("operating.pinion_speed");
    out.pinion_torque_N_m = N("operating.pinion_torque");
    if (r.clean())   // the builder's checks need every value as written
        check_with_builder(r, [&] {
            if (mean_k > 0)
                d.pair_stiffness_N_m = mean_k / dynamics::build_gear_pair(d, out.pinion_speed_rad_s, 0.0).geometry.contact_ratio();
            dynamics::build_gear_pair(d, out.pinion_speed_rad_s, out.pinion_torque_N_m);
        });
    r.reject_unknown_keys(schema);
    return out;
}

PlanetaryData read_planetary_data(io::CaseReader& r) {
    const auto& schema = planetary_schema();
    auto N = [&](const std::string& key) { return r.number(io::find_spec(schema, key)); };
    auto I = [&](const std::string& key) { return static_cast<int>(r.integer(io::find_spec(schema, key))); };
    auto S = [&](const std::string& key) { return r.string(io::find_spec(schema, key)); };
    auto B = [&](const std::string& key) { return r.boolean(io::find_spec(schema, key)); };
    PlanetaryData out;
    out.source_name = r.source_name();
    PlanetaryDesign& d = out.design;
    read_common(r, schema, d, out.title);
    d.sun_teeth = I("gear_set.sun_teeth");
    d.planet_teeth = I("gear_set.planet_teeth");
    d.ring_teeth = I("gear_set.ring_teeth");
    d.planets = I("gear_set.planets");
    d.module_m = N("gear_set.module");
    d.pressure_angle_rad = N("gear_set.pressure_angle_deg") * kDeg;
    d.phasing = dynamics::parse_phasing(S("gear_set.phasing"));
    d.ring_sun_phase_cycles = N("gear_set.ring_sun_phase");
    double sp_pair = 0, sp_mean = 0, rp_pair = 0, rp_mean = 0;
    std::tie(sp_pair, sp_mean) = pair_or_mean(r, schema, "mesh.sun_planet_pair_stiffness", "mesh.sun_planet_mean_stiffness");
    std::tie(rp_pair, rp_mean) = pair_or_mean(r, schema, "mesh.ring_planet_pair_stiffness", "mesh.ring_planet_mean_stiffness");
    d.sun_planet_pair_stiffness_N_m = sp_pair > 0 ? sp_pair : 1.0;  // a mean is converted below
    d.ring_planet_pair_stiffness_N_m = rp_pair > 0 ? rp_pair : 1.0;
    d.translational = B("model.translational");
    // Inertia [kg m^2] or the pitch-radius equivalent mass: one of them must be stated (no silent default).
    auto inertia = [&](const std::string& body, double& inertia_out, double& equivalent_out) {
        if (!r.has(body + ".inertia") && !r.has(body + ".equivalent_mass"))
            r.report(body + ".inertia", "missing; expected the moment of inertia about the axis [kg m^2] (or " + body +
                                          ".equivalent_mass, I / r_pitch^2 [kg])");
        inertia_out = N(body + ".inertia");
        equivalent_out = N(body + ".equivalent_mass");
    };
    inertia("sun", d.member_inertia_kg_m2[0], d.sun_equivalent_mass_kg);
    inertia("ring", d.member_inertia_kg_m2[1], d.ring_equivalent_mass_kg);
    inertia("carrier", d.member_inertia_kg_m2[2], d.carrier_equivalent_mass_kg);
    inertia("planet", d.planet_inertia_kg_m2, d.planet_equivalent_mass_kg);
    d.planet_mass_kg = N("planet.mass");
    d.planet_bearing_stiffness_N_m = N("planet.bearing_stiffness");
    d.sun_runout_m = N("sun.runout");
    d.ring_runout_m = N("ring.runout");
    d.planet_runout_m = N("planet.runout");
    d.bearing_damping_ratio = N("bearings.damping_ratio");
    const std::string solved = S("operating.solve_speed_of");
    auto& op = out.operating;
    for (int i = 0; i < 3; ++i) {
        const std::string m = kMembers[i];
        d.member_mass_kg[i] = N(m + ".mass");
        d.bearing_stiffness_N_m[i] = N(m + ".bearing_stiffness");
        d.torsional_support_stiffness_N_m_rad[i] = N(m + ".torsional_support_stiffness");
        d.torsional_support_damping_N_m_s_rad[i] = N(m + ".torsional_support_damping");
        if (solved == m && r.has(m + ".speed"))
            r.report(m + ".speed", "follows from the Willis equation (operating.solve_speed_of = \"" + m + "\"): remove it");
        op.speed_rad_s[i] = N(m + ".speed");
        op.fixed[i] = B(m + ".held");
    }
    op.load_member = dynamics::parse_member(S("operating.load_member"));
    op.load_torque_N_m = N("operating.load_torque");
    // The builder's checks that a key can be blamed for, with its line; the rest name the file below.
    if (d.ring_teeth != d.sun_teeth + 2 * d.planet_teeth)
        r.report("gear_set.ring_teeth", std::to_string(d.ring_teeth) + " must equal sun_teeth + 2 x planet_teeth = " +
                                          std::to_string(d.sun_teeth + 2 * d.planet_teeth),
                 {"gear_set.sun_teeth", "gear_set.planet_teeth"});
    for (int i = 0; i < 3; ++i)
        if (op.fixed[i] && op.speed_rad_s[i] != 0.0)
            r.report(std::string(kMembers[i]) + ".speed", "a held member does not turn: expected 0 rad/s",
                     {std::string(kMembers[i]) + ".held"});
    if (solved == "none" && r.clean()) {
        const auto w = dynamics::planetary_speeds(d, dynamics::Member::Carrier, op.speed_rad_s);
        const double scale = 1 + std::abs(w[0]) + std::abs(w[1]) + std::abs(w[2]);
        if (std::abs(w[2] - op.speed_rad_s[2]) > 1e-9 * scale)
            r.report("carrier.speed", "the speeds violate the Willis equation: with the sun and ring speeds given the carrier "
                                    "turns at " + num(w[2]) + " rad/s (or name the member to solve in operating.solve_speed_of)");
    }
    if (r.clean())   // the builder's checks need every value as written
        check_with_builder(r, [&] {
            if (solved != "none") op.speed_rad_s = dynamics::planetary_speeds(d, dynamics::parse_member(solved), op.speed_rad_s);
            if (sp_mean > 0 || rp_mean > 0) {
                const dynamics::PlanetaryModel probe = dynamics::build_planetary(d, op);
                if (sp_mean > 0) d.sun_planet_pair_stiffness_N_m = sp_mean / probe.sun_planet_geometry.contact_ratio();
                if (rp_mean > 0) d.ring_planet_pair_stiffness_N_m = rp_mean / probe.ring_planet_geometry.contact_ratio();
            }
            dynamics::build_planetary(d, op);
        });
    r.reject_unknown_keys(schema);
    return out;
}

}  // namespace tribodyn::studies

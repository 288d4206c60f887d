// Case-file schema and reader of the [ehl] contact study (docs/cases.md is generated from the table).
#include <cmath>
#include <optional>
#include <sstream>

#include "tribodyn/errors.hpp"
#include "tribodyn/io/material_sections.hpp"
#include "tribodyn/studies/ehl_contact.hpp"

namespace tribodyn::studies {

using io::KeyKind;
using io::KeySpec;

namespace {
constexpr double kInf = 1e300;
constexpr double kPi = 3.14159265358979323846;

KeySpec real(const char* key, const char* unit, const char* def, double lo, double hi, const char* meaning,
             bool positive = false) {
    KeySpec s{key, KeyKind::Number, unit, meaning, def, lo, hi};
    s.min_exclusive = positive;
    return s;
}
KeySpec integer(const char* key, const char* def, double lo, double hi, const char* meaning) {
    return {key, KeyKind::Integer, "-", meaning, def, lo, hi};
}
KeySpec flag(const char* key, const char* def, const char* meaning) { return {key, KeyKind::Boolean, "-", meaning, def}; }
KeySpec choice(const char* key, const char* def, std::vector<std::string> choices, const char* meaning) {
    return {key, KeyKind::String, "-", meaning, def, -kInf, kInf, false, false, std::move(choices)};
}

std::vector<KeySpec> make_schema() {
    std::vector<KeySpec> v = {
        {"schema", KeyKind::Integer, "-", "case-file schema version", "", 1, 1},
        choice("study", "", {"ehl_contact"}, "which study this case runs"),
        {"title", KeyKind::String, "-", "free text shown in results and plots", "\"\""},
        real("contact.load", "N", "", 0, 1e7, "normal load w (required unless sweep.variable = \"load\")", true),
        real("contact.mean_speed", "m/s", "", 0, 100,
             "mean (entrainment) speed u_m = (u1 + u2)/2 (required unless contact.speed_1/speed_2 are given or it is swept)", true),
        real("contact.slide_roll_ratio", "-", "0.0", -2, 2,
             "SRR = (u1 - u2)/u_m with u_m: u1 = u_m (1 + SRR/2), u2 = u_m (1 - SRR/2)"),
        real("contact.speed_1", "m/s", "", -100, 100,
             "surface 1 speed along the entrainment (alternative to mean_speed + slide_roll_ratio, with speed_2)"),
        real("contact.speed_2", "m/s", "", -100, 100, "surface 2 speed along the entrainment (with speed_1)"),
        real("contact.radius_x", "m", "", 0, 10, "reduced radius of curvature Rx (1/Rx = 1/R1x + 1/R2x)", true),
        real("contact.radius_y", "m", "", 0, 1e3, "reduced radius of curvature Ry", true),
        real("contact.entrainment_angle_deg", "deg", "0.0", -90, 90,
             "angle between the entrainment and the Rx principal axis"),
        choice("lubricant.viscosity_model", "\"roelands\"", {"roelands", "barus"},
               "pressure-viscosity law: Roelands (index from alpha and S0) or Barus exp(alpha p)"),
        real("lubricant.roelands_S0", "-", "1.1", 0, 5,
             "Roelands temperature-viscosity index S0 (thermal, Roelands); with the data sheet, default: its curve's S0 at T0"),
        real("lubricant.temperature", "K", "313.15", 200, 600,
             "inlet (bulk) temperature T0: sets eta0, alpha and rho of a data-sheet oil; a directly stated viscosity holds at it", true),
        flag("lubricant.compressible", "true", "Dowson-Higginson density (false: constant density)"),
        flag("model.thermal", "false", "energy equation across the film and conduction into both solids (EXPERIMENTAL, docs/ehl.md)"),
        flag("model.non_newtonian", "false", "Ree-Eyring fluid (lubricant.eyring_stress) through the generalized Reynolds equation"),
        flag("model.mixed", "false", "Greenwood-Tripp asperity load share and boundary friction ([surface] required)"),
        integer("model.points_across_film", "7", 3, 41, "nodes across the film of the cross-film integrals (odd)"),
        integer("grid.levels", "4", 2, 7, "grids; the finest has coarse_intervals_x 2^(levels-1) intervals in x"),
        integer("grid.coarse_intervals_x", "32", 4, 256,
                "intervals in x on the coarsest grid (any integer: the finest grid has coarse_intervals_x 2^(levels-1) + 1 nodes in x)"),
        real("grid.inlet", "a", "4.5", 0.5, 50, "domain starts at x = -inlet Hertz half-widths a", true),
        real("grid.outlet", "a", "1.5", 0.5, 20, "domain ends at x = +outlet", true),
        real("grid.side_margin", "a", "1.5", 0.25, 20, "domain half-width in y = Hertz half-width b + side_margin a"),
        real("grid.min_coarse_intervals_minor_axis", "-", "0", 0, 64,
             "error unless the coarsest grid has this many intervals across the minor Hertz semi-axis (0: off)"),
        real("grid.min_fine_intervals_minor_axis", "-", "0", 0, 1024,
             "error unless the finest grid has this many intervals across the minor Hertz semi-axis (0: off)"),
        flag("grid.size_by_minor_axis", "false",
             "true: raise coarse_intervals_x, then levels, to meet the two minima instead of the error"),
        choice("solver.deformation", "\"fft\"", {"fft", "direct"}, "elastic deformation: DC-FFT or direct O(N^2) sum"),
        flag("solver.elastic", "true", "false: rigid surfaces (checks of the hydrodynamic part)"),
        integer("solver.wedge_order", "2", 1, 2, "upwind order of the wedge term"),
        integer("solver.cycle_index", "2", 1, 2, "1: V-cycles, 2: W-cycles"),
        real("solver.omega_gauss_seidel", "-", "0.6", 0, 1.5, "relaxation factor of Gauss-Seidel lines", true),
        real("solver.omega_jacobi", "-", "0.3", 0, 1, "relaxation factor of distributive Jacobi", true),
        real("solver.switch_ratio", "-", "0.3", 0, 100, "Gauss-Seidel where Poiseuille/wedge coefficient >= this", true),
        choice("solver.relaxation", "\"auto\"", {"auto", "point", "xline"},
               "auto: x-lines for long ellipses (Hertz b >= 5 a), else point; or point / x-lines with the elastic kernel band (docs/ehl.md)"),
        integer("solver.line_kernel_band", "8", 2, 64, "xline: kernel offsets along x inside each line's system"),
        real("solver.line_omega_gauss_seidel", "-", "0.3", 0, 1.5, "xline: relaxation factor of Gauss-Seidel nodes", true),
        real("solver.line_omega_jacobi", "-", "0.15", 0, 1, "xline: relaxation factor of distributed nodes", true),
        integer("solver.pre_sweeps", "2", 0, 20, "relaxations before the coarse-grid correction"),
        integer("solver.post_sweeps", "1", 0, 20, "relaxations after it (grids coarser than solver.fine_grid_intervals)"),
        integer("solver.fine_post_sweeps", "3", 0, 20,
                "relaxations after it on grids with at least solver.fine_grid_intervals intervals in x (docs/ehl.md)"),
        integer("solver.fine_grid_intervals", "512", 1, 65536, "intervals in x from which solver.fine_post_sweeps apply"),
        integer("solver.coarsest_sweeps", "10", 1, 1000, "relaxations on the coarsest grid"),
        real("solver.load_relaxation", "-", "0.1", 0, 1, "H00 -= c (w* - integral of P) on the coarsest grid", true),
        flag("solver.adaptive_load_relaxation", "false",
             "gear loads: scale the H00 step by min(1, 4 Hc / Hertz approach) (docs/ehl.md \"Gear loads\")"),
        integer("solver.max_cycles_per_level", "12", 1, 200, "FMG cycles allowed per grid before SolverError"),
        real("solver.algebraic_fraction", "-", "0.25", 0, 1,
             "stop when the algebraic error of the films < this x their change from the coarser grid", true),
        integer("solver.max_thermal_iterations", "40", 1, 500, "outer temperature / rheology / pressure iterations"),
        real("solver.thermal_tolerance", "-", "1e-3", 0, 0.1, "estimated relative film error (change x contraction) that ends them", true),
        choice("sweep.variable", "\"none\"", {"none", "load", "mean_speed", "slide_roll_ratio"},
               "operating value swept (replaces its contact key); none: one point"),
        real("sweep.min", "N, m/s or -", "", -kInf, kInf, "first value of the swept variable (required with a sweep)"),
        real("sweep.max", "N, m/s or -", "", -kInf, kInf, "last value (required with a sweep)"),
        integer("sweep.count", "", 1, 1000, "number of points from min to max (required with a sweep)"),
        choice("sweep.spacing", "\"linear\"", {"linear", "log"}, "equal steps or equal ratios between points"),
    };
    // Shared sections. The lubricant has no defaults: every case states its oil. Both solids default to a
    // bearing steel (E = 200 GPa, nu = 0.3: the formulas.md worked example).
    io::add_lubricant_keys(v, nullptr);
    tribology::Solid steel;
    steel.youngs_modulus_Pa = 200e9;
    steel.poisson_ratio = 0.3;
    for (const char* s : {"solid_1", "solid_2"}) {
        const size_t first = v.size();
        io::add_solid_keys(v, s, &steel);
        for (size_t k = first; k < v.size(); ++k)  // the shared wording speaks of gears
            v[k].meaning = std::string(s == std::string("solid_1") ? "surface 1" : "surface 2") + ": " +
                           v[k].key.substr(v[k].key.find('.') + 1);
    }
    io::add_surface_keys(v, nullptr);
    for (auto& s : v)
        if (s.key.rfind("surface.", 0) == 0) s.meaning += " (read with model.mixed = true only)";
    return v;
}

const KeySpec& spec(const std::string& key) { return io::find_spec(ehl_contact_schema(), key); }

std::string format(double x) {
    std::ostringstream o;
    o << x;
    return o.str();
}

/// The swept values, checked against the range of the variable they replace.
std::vector<double> sweep_values(io::CaseReader& r, const std::string& variable) {
    const double lo = r.number(spec("sweep.min")), hi = r.number(spec("sweep.max"));
    const long n = r.integer(spec("sweep.count"));
    const bool log = r.string(spec("sweep.spacing")) == "log";
    const KeySpec& target = spec("contact." + variable);
    for (auto [key, x] : {std::pair<const char*, double>{"sweep.min", lo}, {"sweep.max", hi}}) {
        const bool ok = (target.min_exclusive ? x > target.min : x >= target.min) && x <= target.max;
        if (!ok)
            r.report(key, "value " + format(x) + " is out of the range of contact." + variable + " (" +
                            (target.min_exclusive ? "(" : "[") + format(target.min) + ", " + format(target.max) + "])");
    }
    if (n > 1 && hi == lo) r.report("sweep.max", "several points need sweep.max != sweep.min");
    if (log && (lo <= 0 || hi <= 0)) r.report("sweep.spacing", "\"log\" needs positive sweep.min and sweep.max");
    std::vector<double> out;
    for (long i = 0; i < n; ++i) {
        const double f = n == 1 ? 0.0 : double(i) / double(n - 1);
        out.push_back(log ? lo * std::pow(hi / lo, f) : lo + (hi - lo) * f);
    }
    return out;
}

void read_grid_and_solver(io::CaseReader& r, EhlContactCase& c) {
    auto I = [&](const char* k) { return int(r.integer(spec(k))); };
    auto N = [&](const char* k) { return r.number(spec(k)); };
    auto& g = c.grid;
    g.levels = I("grid.levels");
    g.coarse_intervals_x = I("grid.coarse_intervals_x");
    g.inlet = N("grid.inlet");
    g.outlet = N("grid.outlet");
    g.side_margin = N("grid.side_margin");
    g.min_coarse_intervals_minor_axis = N("grid.min_coarse_intervals_minor_axis");
    g.min_fine_intervals_minor_axis = N("grid.min_fine_intervals_minor_axis");
    g.size_by_minor_axis = r.boolean(spec("grid.size_by_minor_axis"));
    auto& o = c.solver;
    o.deformation = r.string(spec("solver.deformation")) == "direct" ? ehl::DeformationMethod::Direct
                                                                     : ehl::DeformationMethod::Fft;
    o.elastic = r.boolean(spec("solver.elastic"));
    o.wedge_order = I("solver.wedge_order");
    o.cycle_index = I("solver.cycle_index");
    o.omega_gauss_seidel = N("solver.omega_gauss_seidel");
    o.omega_jacobi = N("solver.omega_jacobi");
    o.switch_ratio = N("solver.switch_ratio");
    const std::string relaxation = r.string(spec("solver.relaxation"));
    o.relaxation = relaxation == "xline" ? ehl::RelaxationScheme::XLine
                   : relaxation == "point" ? ehl::RelaxationScheme::Point : ehl::RelaxationScheme::Auto;
    o.line_kernel_band = I("solver.line_kernel_band");
    o.line_omega_gauss_seidel = N("solver.line_omega_gauss_seidel");
    o.line_omega_jacobi = N("solver.line_omega_jacobi");
    o.pre_sweeps = I("solver.pre_sweeps");
    o.post_sweeps = I("solver.post_sweeps");
    o.fine_post_sweeps = I("solver.fine_post_sweeps");
    o.fine_grid_intervals = I("solver.fine_grid_intervals");
    o.coarsest_sweeps = I("solver.coarsest_sweeps");
    o.load_relaxation = N("solver.load_relaxation");
    o.adaptive_load_relaxation = r.boolean(spec("solver.adaptive_load_relaxation"));
    o.max_cycles_per_level = I("solver.max_cycles_per_level");
    o.algebraic_fraction = N("solver.algebraic_fraction");
    o.max_thermal_iterations = I("solver.max_thermal_iterations");
    o.thermal_tolerance = N("solver.thermal_tolerance");
}

void read_fluid_and_solids(io::CaseReader& r, EhlContactCase& c) {
    const auto& schema = ehl_contact_schema();
    std::optional<tribology::LubricantModel> model;  // set for a data-sheet oil
    const tribology::Lubricant oil = io::read_lubricant(r, schema, &model);
    auto& in = c.contact;
    auto& f = in.fluid;
    f.viscosity_model = r.string(spec("lubricant.viscosity_model")) == "barus" ? ehl::ViscosityModel::Barus
                                                                              : ehl::ViscosityModel::Roelands;
    f.viscosity_Pa_s = oil.viscosity_Pa_s;
    f.pressure_viscosity_per_Pa = oil.pressure_viscosity_per_Pa;
    f.temperature_viscosity_per_K = oil.temperature_viscosity_per_K;
    f.eyring_stress_Pa = oil.eyring_stress_Pa;
    f.conductivity_W_mK = oil.conductivity_W_mK;
    f.heat_capacity_J_kgK = oil.heat_capacity_J_kgK;
    f.density_kg_m3 = oil.density_kg_m3;
    f.temperature_K = r.number(spec("lubricant.temperature"));
    f.roelands_S0 = model && !r.has("lubricant.roelands_S0") ? model->roelands_temperature_index(f.temperature_K)
                                                              : r.number(spec("lubricant.roelands_S0"));
    f.compressible = r.boolean(spec("lubricant.compressible"));
    f.thermal_expansion_per_K = r.number(spec("lubricant.thermal_expansion"));
    in.asperity_shear_coefficient = oil.pressure_shear_coefficient;
    in.solid_1 = io::read_solid(r, schema, "solid_1");
    in.solid_2 = io::read_solid(r, schema, "solid_2");
    in.reduced_modulus_Pa = tribology::reduced_modulus(in.solid_1, in.solid_2);
    try {
        if (r.valid({"lubricant"})) ehl::validate(f);
    } catch (const InputError& e) {
        r.report("lubricant", e.what());
    }
}

/// Speeds of the base point and the operating points of the sweep.
void read_operating_points(io::CaseReader& r, EhlContactCase& c) {
    const std::string var = r.string(spec("sweep.variable"));
    c.sweep_variable = var;
    auto forbid = [&](const char* key, const std::string& why) {
        if (r.has(key)) r.report(key, why, {"sweep.variable"});
    };
    const bool surface_speeds = r.has("contact.speed_1") || r.has("contact.speed_2");
    double load = 0.0, um = 0.0, srr = 0.0, u1 = 0.0, u2 = 0.0;
    if (var == "load") forbid("contact.load", "is swept (sweep.variable = \"load\"): remove it or the sweep");
    else load = r.number(spec("contact.load"));
    std::vector<std::string> relative;   // mean_speed / slide_roll_ratio given beside the surface speeds
    for (const char* k : {"contact.mean_speed", "contact.slide_roll_ratio"})
        if (surface_speeds && r.has(k)) relative.push_back(k);
    if (!relative.empty()) {   // one mistake, one line: which speeds were meant is unknown, so none is read
        r.report(relative[0], "give either contact.speed_1 and speed_2 or mean_speed and slide_roll_ratio, not both");
        for (const char* k : {"contact.mean_speed", "contact.slide_roll_ratio", "contact.speed_1", "contact.speed_2"})
            r.set_aside(k);
    } else if (surface_speeds) {
        if (var == "mean_speed" || var == "slide_roll_ratio")
            r.report("sweep.variable", "\"" + var + "\" needs contact.mean_speed / slide_roll_ratio, not surface speeds");
        u1 = r.number(spec("contact.speed_1"));
        u2 = r.number(spec("contact.speed_2"));
        if (u1 + u2 <= 0) r.report("contact.speed_2", "the mean speed (speed_1 + speed_2)/2 must be positive", {"contact.speed_1"});
    } else {
        if (var == "mean_speed") forbid("contact.mean_speed", "is swept (sweep.variable = \"mean_speed\"): remove it or the sweep");
        else um = r.number(spec("contact.mean_speed"));
        if (var == "slide_roll_ratio")
            forbid("contact.slide_roll_ratio", "is swept (sweep.variable = \"slide_roll_ratio\"): remove it or the sweep");
        else srr = r.number(spec("contact.slide_roll_ratio"));
    }
    std::vector<double> values{0.0};
    if (var != "none") values = sweep_values(r, var);
    else
        for (const char* k : {"sweep.min", "sweep.max", "sweep.count", "sweep.spacing"})
            forbid(k, "has no effect without sweep.variable");
    for (double x : values) {
        if (var == "load") load = x;
        if (var == "mean_speed") um = x;
        if (var == "slide_roll_ratio") srr = x;
        EhlOperatingPoint p{load, u1, u2};
        if (!surface_speeds) {
            p.speed_1_m_s = um * (1.0 + 0.5 * srr);
            p.speed_2_m_s = um * (1.0 - 0.5 * srr);
        }
        c.points.push_back(p);
    }
}
}  // namespace

const std::vector<KeySpec>& ehl_contact_schema() {
    static const std::vector<KeySpec> schema = make_schema();
    return schema;
}

EhlContactCase read_ehl_contact_case(io::CaseReader& r) {
    EhlContactCase c;
    c.source_name = r.source_name();
    c.text = r.text();
    r.integer(spec("schema"));
    r.string(spec("study"));
    c.title = r.string(spec("title"));
    auto& in = c.contact;
    in.radius_x_m = r.number(spec("contact.radius_x"));
    in.radius_y_m = r.number(spec("contact.radius_y"));
    in.entrainment_angle_rad = r.number(spec("contact.entrainment_angle_deg")) * kPi / 180.0;
    read_fluid_and_solids(r, c);
    in.thermal = r.boolean(spec("model.thermal"));
    in.non_newtonian = r.boolean(spec("model.non_newtonian"));
    in.mixed = r.boolean(spec("model.mixed"));
    in.points_across_film = int(r.integer(spec("model.points_across_film")));
    if (in.points_across_film % 2 == 0)
        r.report("model.points_across_film", std::to_string(in.points_across_film) + " is even; expected an odd number");
    if (in.mixed) in.roughness = io::read_surface(r, ehl_contact_schema());
    else if (r.has("surface")) r.report("surface", "is read only with model.mixed = true", {"model.mixed"});
    read_grid_and_solver(r, c);
    read_operating_points(r, c);
    // Whatever the solver itself would reject (it names its own fields) is reported against the contact,
    // from values that were all read.
    for (size_t i = 0; i < c.points.size() && r.clean(); ++i) {
        try {
            ehl::make_scales(ehl_contact_input(c, i));
        } catch (const InputError& e) {
            r.report(c.sweep_variable == "none" ? "contact" : "sweep",
                     (c.points.size() > 1 ? "point " + std::to_string(i) + ": " : std::string()) + e.what());
        }
    }
    r.reject_unknown_keys(ehl_contact_schema());
    return c;
}

EhlContactCase parse_ehl_contact_case(const std::string& text, const std::string& source_name) {
    io::CaseReader r = io::CaseReader::from_string(text, source_name);
    return read_ehl_contact_case(r);
}

EhlContactCase load_ehl_contact_case(const std::string& path) {
    io::CaseReader r = io::CaseReader::from_file(path);
    return read_ehl_contact_case(r);
}

}  // namespace tribodyn::studies

#include "tribodyn/io/material_sections.hpp"

#include <sstream>
#include <stdexcept>

#include "tribodyn/errors.hpp"

namespace tribodyn::io {

const KeySpec& find_spec(const std::vector<KeySpec>& schema, const std::string& key) {
    for (const auto& s : schema)
        if (s.key == key) return s;
    throw std::logic_error("case schema has no key " + key);
}

namespace {
std::string text(double v) {
    std::ostringstream o;
    o.precision(17);
    o << v;
    std::string s = o.str();
    if (s.find_first_of(".eE") == std::string::npos) s += ".0";  // a TOML float, not an integer
    return s;
}

// A number key; lo exclusive when `positive`; default from `value` when `has_default`.
KeySpec number(std::string key, const char* unit, const char* meaning, bool has_default, double value,
               double lo, double hi, bool positive, bool hi_open = false) {
    KeySpec s{std::move(key), KeyKind::Number, unit, meaning, has_default ? text(value) : "", lo, hi};
    s.min_exclusive = positive;
    s.max_exclusive = hi_open;
    return s;
}

double N(CaseReader& r, const std::vector<KeySpec>& schema, const std::string& key) {
    return r.number(find_spec(schema, key));
}
}  // namespace

void add_lubricant_keys(std::vector<KeySpec>& v, const tribology::Lubricant* d) {
    const bool def = d != nullptr;
    const tribology::Lubricant x = def ? *d : tribology::Lubricant{};
    // The oil is stated either directly at lubricant.temperature (a paper's values) or by its data sheet,
    // from which tribology::LubricantModel gives eta, alpha and rho at lubricant.temperature.
    v.push_back(number("lubricant.viscosity", "Pa s", "dynamic viscosity eta0 at lubricant.temperature, given directly (no temperature law); required unless the data-sheet kinematic viscosities are given", def, x.viscosity_Pa_s, 0, 10, true));
    v.push_back(number("lubricant.pressure_viscosity", "1/Pa", "pressure-viscosity coefficient alpha at lubricant.temperature, given directly (with lubricant.viscosity)", def, x.pressure_viscosity_per_Pa, 0, 1e-6, true));
    v.push_back(number("lubricant.kinematic_viscosity_40C", "m^2/s", "data sheet: kinematic viscosity at 40 C (ASTM D341 / Walther curve through it and the 100 C value; instead of lubricant.viscosity)", false, 0, 0, 1, true));
    v.push_back(number("lubricant.kinematic_viscosity_100C", "m^2/s", "data sheet: kinematic viscosity at 100 C (< the 40 C value, >= 2e-6)", false, 0, 0, 1, true));
    v.push_back(number("lubricant.roelands_pressure_index", "-", "with the data sheet: Roelands pressure index Z, alpha(T) = Z (ln eta(T) + 9.67) / 1.96e8 Pa (instead of lubricant.pressure_viscosity)", false, 0, 0, 5, true));
    v.push_back(number("lubricant.temperature_viscosity", "1/K", "temperature-viscosity coefficient beta (Evans-Johnson, consistent form); with the data sheet optional, default -d ln eta/dT of its curve at lubricant.temperature", def, x.temperature_viscosity_per_K, 0, 1, true));
    v.push_back(number("lubricant.eyring_stress", "Pa", "Eyring shear stress tau0", def, x.eyring_stress_Pa, 0, 1e9, true));
    v.push_back(number("lubricant.conductivity", "W/(m K)", "oil thermal conductivity K", def, x.conductivity_W_mK, 0, 10, true));
    v.push_back(number("lubricant.heat_capacity", "J/(kg K)", "oil specific heat", def, x.heat_capacity_J_kgK, 0, 1e5, true));
    // Density: every paper leaves it out, so it always has the typical gear-oil default.
    v.push_back(number("lubricant.density", "kg/m^3", "oil density at lubricant.density_temperature", true, def ? x.density_kg_m3 : 870.0, 0, 1e4, true));
    v.push_back(number("lubricant.density_temperature", "K", "temperature at which lubricant.density holds (data sheets: 288.15 K); default: lubricant.temperature", false, 0, 138, 800, true));
    v.push_back(number("lubricant.thermal_expansion", "1/K", "D in rho(T) = rho (1 - D (T - density_temperature)), also the thermal EHL's", true, 6.5e-4, 0, 1e-2, false, true));
    v.push_back(number("lubricant.pressure_shear_coefficient", "-", "epsilon in tau_L = tau0 + epsilon p (boundary layer)", def, x.pressure_shear_coefficient, 0, 1, false));
}

void add_solid_keys(std::vector<KeySpec>& v, const std::string& sec, const tribology::Solid* d) {
    const bool def = d != nullptr;
    const tribology::Solid x = def ? *d : tribology::Solid{};
    v.push_back(number(sec + ".youngs_modulus", "Pa", "Young's modulus of both gears", def, x.youngs_modulus_Pa, 0, 1e13, true));
    v.push_back(number(sec + ".poisson_ratio", "-", "Poisson's ratio", def, x.poisson_ratio, 0, 0.5, false, true));
    v.push_back(number(sec + ".density", "kg/m^3", "density of the gear material", def, x.density_kg_m3, 0, 1e5, true));
    v.push_back(number(sec + ".conductivity", "W/(m K)", "thermal conductivity K' of the gear material", def, x.conductivity_W_mK, 0, 1e4, true));
    v.push_back(number(sec + ".heat_capacity", "J/(kg K)", "specific heat c' of the gear material", def, x.heat_capacity_J_kgK, 0, 1e5, true));
}

void add_surface_keys(std::vector<KeySpec>& v, const tribology::Roughness* d) {
    // sigma is always required: it depends on the finishing of the teeth, which each case must state.
    v.push_back(number("surface.composite_rms_roughness", "m", "composite rms roughness sigma used in lambda = h / sigma", false, 0, 0, 1e-4, true));
    const bool def = d != nullptr;
    const tribology::Roughness x = def ? *d : tribology::Roughness{};
    v.push_back(number("surface.roughness_parameter", "-", "xi beta sigma (Greenwood-Tripp)", def, x.roughness_parameter, 0, 1, true));
    v.push_back(number("surface.asperity_slope", "-", "sigma / beta (Greenwood-Tripp)", def, x.sigma_over_beta, 0, 1, true));
}

tribology::Lubricant read_lubricant(CaseReader& r, const std::vector<KeySpec>& s,
                                    std::optional<tribology::LubricantModel>* model_out) {
    const std::string nu40 = "lubricant.kinematic_viscosity_40C", nu100 = "lubricant.kinematic_viscosity_100C";
    const bool sheet = r.has(nu40) || r.has(nu100);
    const double T = N(r, s, "lubricant.temperature");
    tribology::Lubricant l;
    l.eyring_stress_Pa = N(r, s, "lubricant.eyring_stress");
    l.conductivity_W_mK = N(r, s, "lubricant.conductivity");
    l.heat_capacity_J_kgK = N(r, s, "lubricant.heat_capacity");
    l.pressure_shear_coefficient = N(r, s, "lubricant.pressure_shear_coefficient");
    tribology::OilDataSheet oil;
    oil.density_kg_m3 = N(r, s, "lubricant.density");
    oil.density_temperature_K = r.has("lubricant.density_temperature") ? N(r, s, "lubricant.density_temperature") : T;
    oil.thermal_expansion_per_K = N(r, s, "lubricant.thermal_expansion");
    l.density_kg_m3 = tribology::thermal_expansion_density(oil, T);
    if (!(l.density_kg_m3 > 0))
        r.report("lubricant.temperature", "gives a non-positive density with lubricant.thermal_expansion",
                 {"lubricant.density", "lubricant.density_temperature"});
    if (!sheet) {   // a missing lubricant.viscosity is reported by its getter (its meaning names the data sheet)
        if (r.has("lubricant.roelands_pressure_index"))
            r.report("lubricant.roelands_pressure_index", "is read only with the data-sheet kinematic viscosities");
        l.viscosity_Pa_s = N(r, s, "lubricant.viscosity");
        l.pressure_viscosity_per_Pa = N(r, s, "lubricant.pressure_viscosity");
        l.temperature_viscosity_per_K = N(r, s, "lubricant.temperature_viscosity");
        if (model_out) model_out->reset();
        return l;
    }
    for (const std::string& k : {nu40, nu100})
        if (!r.has(k)) r.report(k, "missing: the data sheet needs both lubricant.kinematic_viscosity_40C and _100C");
    for (const char* k : {"lubricant.viscosity", "lubricant.pressure_viscosity"})
        if (r.has(k)) r.report(k, std::string("give either ") + k + " or the data-sheet kinematic viscosities, not both");
    oil.kinematic_viscosity_40C_m2_s = N(r, s, nu40);
    oil.kinematic_viscosity_100C_m2_s = N(r, s, nu100);
    if (!(oil.kinematic_viscosity_100C_m2_s < oil.kinematic_viscosity_40C_m2_s) && r.valid({nu40, nu100})) {
        std::ostringstream m;
        m << "value " << oil.kinematic_viscosity_100C_m2_s << " is not less than " << nu40 << " = "
          << oil.kinematic_viscosity_40C_m2_s << "; expected a viscosity that falls with temperature";
        r.report(nu100, m.str());
    }
    if (!r.has("lubricant.roelands_pressure_index"))
        r.report("lubricant.roelands_pressure_index", "missing; expected the Roelands pressure index Z (mineral oils 0.6-0.8) with the data sheet");
    oil.roelands_pressure_index = N(r, s, "lubricant.roelands_pressure_index");
    // An optional beta overrides the curve's slope; read before the curve so that it is checked (and known)
    // even when the curve cannot be made.
    const std::string beta = "lubricant.temperature_viscosity";
    const bool stated_beta = r.has(beta);
    if (stated_beta) l.temperature_viscosity_per_K = N(r, s, beta);
    std::optional<tribology::LubricantModel> model;
    // The curve through the data sheet, only from values that were read (else the stand-ins' oil).
    if (!r.valid({nu40, nu100, "lubricant.roelands_pressure_index", "lubricant.density", "lubricant.density_temperature",
                  "lubricant.thermal_expansion", "lubricant.temperature"})) {
        if (model_out) model_out->reset();
        return l;
    }
    try {
        model.emplace(oil);
    } catch (const InputError& e) {
        r.report(nu100, e.what());
        if (model_out) model_out->reset();
        return l;
    }
    try {
        const double stated = l.temperature_viscosity_per_K;
        l = model->at(T, l);
        l.temperature_viscosity_per_K = stated_beta ? stated : model->temperature_viscosity_per_K(T);
    } catch (const InputError& e) {
        r.report("lubricant.temperature", e.what());
    }
    if (model_out) *model_out = std::move(model);
    return l;
}

tribology::Solid read_solid(CaseReader& r, const std::vector<KeySpec>& s, const std::string& sec) {
    tribology::Solid m;
    m.youngs_modulus_Pa = N(r, s, sec + ".youngs_modulus");
    m.poisson_ratio = N(r, s, sec + ".poisson_ratio");
    m.density_kg_m3 = N(r, s, sec + ".density");
    m.conductivity_W_mK = N(r, s, sec + ".conductivity");
    m.heat_capacity_J_kgK = N(r, s, sec + ".heat_capacity");
    return m;
}

tribology::Roughness read_surface(CaseReader& r, const std::vector<KeySpec>& s) {
    tribology::Roughness g;
    g.sigma_m = N(r, s, "surface.composite_rms_roughness");
    g.roughness_parameter = N(r, s, "surface.roughness_parameter");
    g.sigma_over_beta = N(r, s, "surface.asperity_slope");
    return g;
}

}  // namespace tribodyn::io

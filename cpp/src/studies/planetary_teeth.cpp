#include "tribodyn/studies/planetary_teeth.hpp"

#include "tribodyn/errors.hpp"
#include "tribodyn/io/material_sections.hpp"

namespace tribodyn::studies {

PlanetaryTeeth read_planetary_teeth(io::CaseReader& r, const std::vector<io::KeySpec>& schema,
                                    const std::string& section, bool equally_spaced) {
    auto I = [&](const std::string& key) { return static_cast<int>(r.integer(io::find_spec(schema, section + "." + key))); };
    PlanetaryTeeth z{I("planets"), I("sun_teeth"), I("planet_teeth"), I("ring_teeth")};
    const std::string sun = section + ".sun_teeth", planet = section + ".planet_teeth", ring = section + ".ring_teeth";
    if (z.ring != z.sun + 2 * z.planet)
        r.report(ring, std::to_string(z.ring) + " must equal sun_teeth + 2 x planet_teeth = " + std::to_string(z.sun + 2 * z.planet),
                 {sun, planet});
    if (equally_spaced && z.planets > 0 && (z.sun + z.ring) % z.planets != 0)
        r.report(section + ".planets", "(sun_teeth + ring_teeth) / planets = " + std::to_string(z.sun + z.ring) + " / " +
                                           std::to_string(z.planets) + " must be an integer to assemble equally spaced planets",
                 {sun, ring});
    return z;
}

std::optional<PlanetaryMeshes> planetary_meshes(const io::CaseReader& r, const std::string& key, const std::string& what,
                                                const std::vector<std::string>& depends_on, const PlanetaryTeeth& z,
                                                double module_m, double pressure_angle_rad,
                                                double addendum_coefficient, double dedendum_coefficient) {
    if (!r.valid(depends_on)) return std::nullopt;
    try {
        const geometry::GearTeeth s{z.sun, addendum_coefficient, dedendum_coefficient};
        const geometry::GearTeeth p{z.planet, addendum_coefficient, dedendum_coefficient};
        const geometry::GearTeeth g{z.ring, addendum_coefficient, dedendum_coefficient};
        return PlanetaryMeshes{geometry::SpurMesh(s, p, module_m, pressure_angle_rad, false),
                               geometry::SpurMesh(p, g, module_m, pressure_angle_rad, true)};
    } catch (const InputError& e) {
        r.report(key, what + e.what(), depends_on);
        return std::nullopt;
    }
}

}  // namespace tribodyn::studies

#pragma once
// The tooth counts and transverse meshes of a planetary set as the case readers take them from a file
// (planetary_hev, double_helical_planetary): one place for the checks, with the file's line in the error.
#include <optional>
#include <string>
#include <vector>

#include "tribodyn/geometry/involute.hpp"
#include "tribodyn/io/case_reader.hpp"

namespace tribodyn::studies {

struct PlanetaryTeeth {
    int planets = 0, sun = 0, planet = 0, ring = 0;
};

/// Reads <section>.planets, .sun_teeth, .planet_teeth, .ring_teeth; a problem (file:line: key) unless
/// ring = sun + 2 planet, and, with `equally_spaced`, unless (sun + ring) / planets is an integer (the
/// condition for assembling equally spaced planets).
PlanetaryTeeth read_planetary_teeth(io::CaseReader& r, const std::vector<io::KeySpec>& schema,
                                    const std::string& section, bool equally_spaced);

/// The sun-planet (external) and planet-ring (internal) meshes of the set in the plane they are given in
/// (module, pressure angle and tooth-height coefficients of that plane). A geometry that does not mesh
/// (contact ratio, interference, tips) is a problem at `key` that starts with `what` (nullopt returned);
/// nullopt without one when a key of `depends_on` (the keys the geometry is made of) failed.
struct PlanetaryMeshes {
    geometry::SpurMesh sun_planet, ring_planet;
};
std::optional<PlanetaryMeshes> planetary_meshes(const io::CaseReader& r, const std::string& key, const std::string& what,
                                                const std::vector<std::string>& depends_on, const PlanetaryTeeth& z,
                                                double module_m, double pressure_angle_rad,
                                                double addendum_coefficient, double dedendum_coefficient);

}  // namespace tribodyn::studies

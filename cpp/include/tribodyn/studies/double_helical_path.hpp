#pragma once
// The building blocks of the double-helical coupled iteration along each path of contact, shared by the
// Python coordinator (tribodyn.double_helical) and tribodyn-run: the sampled positions, the tooth-pair loads
// from a dynamics record, the contact conditions of the crowned teeth, the thermal profile deviation, and
// the friction / deviation tables set back into the model. docs/double_helical.md ("The coupled study").
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "tribodyn/dynamics/contact_lines.hpp"
#include "tribodyn/dynamics/double_helical_planetary.hpp"
#include "tribodyn/studies/double_helical.hpp"
#include "tribodyn/tribology/contact_model.hpp"

namespace tribodyn::studies {

/// The two distinct mesh types of the set, in results order.
enum class DoubleHelicalMesh { SunPlanet = 0, RingPlanet = 1 };
inline const char* mesh_type_name(DoubleHelicalMesh m) { return m == DoubleHelicalMesh::SunPlanet ? "sun_planet" : "ring_planet"; }
/// "sun_planet" / "ring_planet"; InputError otherwise.
DoubleHelicalMesh mesh_type_from_name(const std::string& name);

/// Every half-mesh of the type, [planet][half] flattened (planet 1 left, planet 1 right, planet 2 left, ...).
std::vector<dynamics::GearMesh*> meshes_of(const dynamics::DoubleHelicalPlanetaryModel& m, DoubleHelicalMesh type);
const geometry::SpurMesh& transverse_geometry(const dynamics::DoubleHelicalPlanetaryModel& m, DoubleHelicalMesh type);

/// Angular speeds of the mesh type's gear 1 and gear 2 relative to the carrier [rad/s] (sun and planet, or
/// planet and ring).
std::array<double, 2> relative_speeds_rad_s(const dynamics::DoubleHelicalPlanetaryModel& m, DoubleHelicalMesh type);

/// `count` path positions [m]: the centres of equal bins of the path of contact.
std::vector<double> path_positions(const dynamics::DoubleHelicalPlanetaryModel& m, DoubleHelicalMesh type, int count);

/// Line load q [N/m] and pair load W [N] at path positions over a record of one half-mesh: its contact
/// lines carry the normal force F with a uniform load per unit line length q = F / L(t); a position covered
/// by a line sees q and that line's load W = q l (l its length). Means over the (sample, covering line)
/// pairs (with eps_beta > 1 several lines cross a position at other face widths; 0 where none did), and
/// largest values.
struct PathLoads {
    std::vector<double> q_mean_N_m, q_max_N_m, w_mean_N, w_max_N;
};
/// force_N, cycle: samples of the mesh force and mesh cycle (equal sizes); x_m: path positions.
PathLoads path_loads(const dynamics::ContactLines& lines, const std::vector<double>& force_N,
                     const std::vector<double>& cycle, const std::vector<double>& x_m);

/// Contact conditions of the tooth pairs at path positions: Rx from the transverse involute radii /
/// cos(beta_b) (normal section), corrected by the worn flanks' gap curvature kappa [1/m] along the Rx axis when
/// given (1/R' = 1/R + kappa, at least R/20; kappa from wear_gap_curvature, double_helical_wear_gap.hpp),
/// Ry = ellipse_ratio Rx, speeds relative to the carrier, entrainment at beta_b to the Rx axis.
struct PathConditions {
    std::vector<double> load_N, radius_x_m, radius_y_m, entrainment_speed_m_s, sliding_speed_m_s,
        entrainment_angle_rad, surface_speed_1_m_s, surface_speed_2_m_s;
    std::vector<tribology::ContactConditions> contacts() const;  ///< one per position
};
PathConditions path_conditions(const dynamics::DoubleHelicalPlanetaryModel& m, DoubleHelicalMesh type,
                               const std::vector<double>& x_m, const std::vector<double>& load_N, double ellipse_ratio,
                               const std::vector<double>& wear_curvature_per_m = {});

/// Thermal expansion of both flanks as a negative profile deviation [m] at each position: the flash
/// temperature rise dT (NaN: 0) penetrates the steel to l = sqrt(kappa t_c) during the contact time
/// t_c = 2 b / u_m (b the Hertz half-width of the line load q); each flank grows by alpha dT l (a
/// documented choice: the paper gives no formula).
std::vector<double> thermal_deviation(const DoubleHelicalCase& c, const PathConditions& pc,
                                      const std::vector<double>& line_load_N_m,
                                      const std::vector<double>& temperature_rise_K);

/// mu(x) at the path positions into every friction table of the type (linear between positions, constant
/// beyond, clipped to [0, 0.999]).
void set_path_friction(const dynamics::DoubleHelicalPlanetaryModel& m, DoubleHelicalMesh type,
                       const std::vector<double>& x_m, const std::vector<double>& mu);
/// Profile deviation e(x) [m] on every half-mesh of the type.
void set_path_deviation(const dynamics::DoubleHelicalPlanetaryModel& m, DoubleHelicalMesh type,
                        const std::vector<double>& x_m, const std::vector<double>& e_m);

/// The study's analytical tooth contact (Chittenden film, Evans-Johnson + Greenwood-Tripp friction) at the
/// composite roughness sigma_m (<= 0: the new surfaces').
std::unique_ptr<tribology::ContactModel> double_helical_analytical_contact(const DoubleHelicalCase& c, double sigma_m = 0);

}  // namespace tribodyn::studies

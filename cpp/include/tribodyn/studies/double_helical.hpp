#pragma once
// The double-helical planetary study's data (cases/data/double_helical_planetary.toml, study =
// "double_helical_planetary"): the gear set (dynamics::DoubleHelicalPlanetaryDesign), the operating points,
// and the tribology, EHL and wear settings of the coupled iteration (run by the Python case file). One C++
// schema (KeySpec table), read with file:line:key errors like the other studies.
#include <string>
#include <vector>

#include "tribodyn/dynamics/double_helical_planetary.hpp"
#include "tribodyn/dynamics/integrator.hpp"
#include "tribodyn/io/case_reader.hpp"
#include "tribodyn/tribology/materials.hpp"

namespace tribodyn::studies {

/// A wear stage: Archard coefficient until `end_cycles` (cycles of the sun; every member's own count follows
/// from the speeds) and the composite roughness reached at its end (running-in lowers it).
struct WearStage {
    std::string name;                       ///< "running_in", "stable", "severe"
    double end_cycles = 0;
    double archard_coefficient_m2_N = 0;    ///< dimensional k of dh = k p ds
    double final_roughness_m = 0;           ///< composite rms roughness at the end of the stage
};

struct DoubleHelicalTribology {
    std::string contact_model = "numerical";  ///< "numerical" (multigrid thermal EHL) or "analytical"
    int positions = 9;                        ///< sampled positions along each path of contact
    double ellipse_ratio = 50;                ///< Ry / Rx of the crowned-tooth contact ellipse
    double boundary_friction = 0.1;           ///< mu of the boundary-lubrication state
    bool thermal = true, mixed = true;
    double load_tolerance = 0.01;             ///< relative change of the dynamic mesh load ending the iteration
    int max_iterations = 8;
    double relaxation = 0.5;                  ///< under-relaxation of the friction coefficients
    int ehl_levels = 4, ehl_coarse_intervals_x = 16;  ///< numerical EHL grid (finest: coarse x 2^(levels-1))
    std::string ehl_relaxation = "xline";     ///< "xline" (long ellipses) or "point"
    // Domain and resolution of the numerical EHL solves (the ehl_contact case's [grid] / [solver] keys of the
    // same names; docs/ehl.md "Double-helical tooth contacts" gives the configuration that converges here).
    double ehl_inlet = 4.5, ehl_outlet = 1.5, ehl_side_margin = 1.5;  ///< [Hertz half-widths along x]
    double ehl_min_coarse_intervals_minor_axis = 0, ehl_min_fine_intervals_minor_axis = 0;
    bool ehl_size_by_minor_axis = false, ehl_adaptive_load_relaxation = false;
    int ehl_max_cycles_per_level = 12;
    bool contact_maps = true;                 ///< numerical EHL maps at the nominal point's most loaded position
    /// How the worn flanks enter the numerical EHL gap: "profile" (the gap change along the Rx axis,
    /// double_helical_wear_gap.hpp) or "curvature" (its curvature as a correction of Rx; the analytical model
    /// always uses the curvature: it has no gap).
    std::string wear_gap = "profile";
    /// Numerical EHL: the positions of each path solved in order, each warm-started from the previous position's
    /// state (limits widened for it: tribodyn.double_helical.contacts.PATH_CONTINUATION_LIMITS), the two paths
    /// side by side; false: every position on its own (cold unless the same contact was solved before).
    bool ehl_path_continuation = true;
};

struct DoubleHelicalWear {
    bool enabled = true;
    double update_cycles = 0;                 ///< c_k: sun cycles per wear update step
    double total_cycles = 0;
    std::vector<WearStage> stages;            ///< running_in, stable, severe (ascending end_cycles)
};

struct DoubleHelicalSimulation {
    int settle_cycles = 40, record_cycles = 64, samples_per_cycle = 20;  ///< mesh cycles
    dynamics::IntegratorOptions integrator;
};

struct DoubleHelicalCase {
    std::string title, source_name, text;
    dynamics::DoubleHelicalPlanetaryDesign design;
    dynamics::DoubleHelicalOperatingPoint nominal;   ///< the nominal operating point
    std::vector<double> sweep_speeds_rad_s;          ///< speed sweep at the nominal torque
    std::vector<double> sweep_torques_N_m;           ///< torque sweep at the nominal speed
    tribology::Lubricant lubricant;
    tribology::Solid solid;                          ///< every gear (and the half couplings)
    double thermal_expansion_per_K = 11.5e-6;        ///< of the teeth (thermal profile deviation)
    double oil_temperature_K = 343.15;               ///< inlet temperature at which the viscosity is given
    tribology::Roughness roughness;                  ///< new surfaces (start of running-in)
    DoubleHelicalTribology tribology;
    DoubleHelicalWear wear;
    DoubleHelicalSimulation simulation;
};

const std::vector<io::KeySpec>& double_helical_schema();
DoubleHelicalCase read_double_helical_case(io::CaseReader& reader);
/// InputError "file:line: key 'k': ..." for a bad or missing key, an unknown key or an inconsistent set.
DoubleHelicalCase load_double_helical_case(const std::string& path);
DoubleHelicalCase parse_double_helical_case(const std::string& text, const std::string& source_name);

}  // namespace tribodyn::studies

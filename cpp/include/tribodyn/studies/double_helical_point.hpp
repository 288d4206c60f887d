#pragma once
// One operating point of the double-helical study: the dynamics record (samples for the path loads,
// extremes and means from the integrator's dense output), and the coupled iteration with a contact model
// that runs in C++ (tribodyn-run; the Python coordinator, tribodyn.double_helical.coupling, runs the same
// steps with the blocks of double_helical_path.hpp and any model, e.g. the numerical EHL).
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "tribodyn/dynamics/integrator.hpp"
#include "tribodyn/studies/double_helical_path.hpp"

namespace tribodyn::studies {

/// Settle + record mesh cycles of the data's simulation from the static deflection: mesh force and cycle of
/// every half-mesh at the record's samples (samples_per_cycle per mesh cycle), and per half-mesh the DTE
/// extremes (at the roots of the DTE rate), the extremes of the relative acceleration along the line of
/// action (at the steps, with the parabola vertex) and the mean force (Gauss-Kronrod), from the dense output
/// of the record: they do not depend on the sampling.
struct DoubleHelicalRecord {
    std::vector<std::string> mesh_names;  ///< sun meshes [planet][half], then ring meshes
    std::vector<double> time_s;
    std::vector<std::vector<double>> force_N, cycle;  ///< [mesh][sample]
    std::vector<double> dte_min_m, dte_max_m, acceleration_min_m_s2, acceleration_max_m_s2, force_mean_N;
    dynamics::IntegratorStats stats;
};
DoubleHelicalRecord run_double_helical_dynamics(const dynamics::DoubleHelicalPlanetaryModel& m,
                                                const DoubleHelicalCase& c, int samples_per_cycle = 0);

/// Vibration amplitudes of one mesh type (half the peak-to-peak of the largest half-mesh) and its mean force.
struct MeshAmplitudes {
    double displacement_m = 0, acceleration_m_s2 = 0, mean_force_N = 0;
};
MeshAmplitudes mesh_amplitudes(const dynamics::DoubleHelicalPlanetaryModel& m, const DoubleHelicalRecord& r,
                               DoubleHelicalMesh type);

struct CouplingIteration {
    int iteration = 0;
    double residual = 0, seconds = 0, mean_mu = 0, mean_line_load_N_m = 0;
    double friction_change = 0;  ///< largest relative |mu(model at the run's loads) - mu(used)| (NaN: fixed mu)
};

/// A coupled operating point: per mesh type (index DoubleHelicalMesh) the positions, the mean loads over the
/// half-meshes, the conditions and contact responses of the last iteration, the friction and thermal
/// deviation the last dynamics ran with; the last record and the history.
struct DoubleHelicalPoint {
    std::array<std::vector<double>, 2> x_m, q_mean_N_m, w_mean_N, mu, thermal_deviation_m;
    std::array<PathConditions, 2> conditions;
    std::array<std::vector<tribology::ContactResponse>, 2> contacts;  ///< empty for a fixed friction
    DoubleHelicalRecord record;
    std::vector<CouplingIteration> history;
    double input_speed_rad_s = 0, mesh_frequency_Hz = 0;
};

/// The coupled iteration at the model's operating point: iteration 1 runs frictionless and takes the
/// start model's friction (not relaxed; `start`, default the data's analytical model at the new surfaces'
/// roughness); then each iteration sets mu(x) and the thermal deviation, runs the dynamics, compares the
/// mean line load with the previous iteration and evaluates `contact` for the next, relaxed by
/// tribology.relaxation. Converged when the relative change < tribology.load_tolerance under friction
/// from `contact` itself: from iteration 2 on when start == contact, else from iteration 3; otherwise
/// SolverError naming the iteration and the residuals. fixed_mu: one run at that coefficient (boundary
/// lubrication; contact unused).
DoubleHelicalPoint couple_double_helical_point(const DoubleHelicalCase& c, dynamics::DoubleHelicalPlanetaryModel& m,
                                               const tribology::ContactModel* contact,
                                               std::optional<double> fixed_mu = std::nullopt, unsigned threads = 1,
                                               const tribology::ContactModel* start = nullptr);

/// The set at (speed, torque) of the data (the nominal carrier condition).
dynamics::DoubleHelicalPlanetaryModel build_double_helical_point(const DoubleHelicalCase& c, double input_speed_rad_s,
                                                                 double input_torque_N_m);

}  // namespace tribodyn::studies

#pragma once
// The hypoid differential study (Mohammadpour, Theodossiades & Rahnejat, "Tribo-dynamics of differential
// hypoid gears"): an 8-DOF (or torsional-only) hypoid pair with representative mesh data and nonlinear
// bearings, driven by the engine torque ramp 98 -> 145 N m in 0.5 s with firing-order harmonics against
// the vehicle's road load and inertia, so that the vehicle accelerates. Per tooth pair, point-contact
// mixed-EHL tribology (Chittenden film, Evans-Johnson, Greenwood-Tripp) along the transient.
//
// Coupling: the friction forces of eqs. 7 and 10 (on the translations, and their moments on the rotations)
// act in the equations of motion, evaluated from the
// instantaneous pair loads at every right-hand side (friction.hpp) -- the converged limit of the paper's
// dynamics <-> tribology iteration; `tribology.friction_feedback = false` gives the one-way coupling.
#include <Eigen/Dense>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "tribodyn/dynamics/integrator.hpp"
#include "tribodyn/dynamics/vehicle.hpp"
#include "tribodyn/hypoid/loads.hpp"
#include "tribodyn/hypoid/mesh_data.hpp"
#include "tribodyn/hypoid/pair.hpp"
#include "tribodyn/io/case_reader.hpp"
#include "tribodyn/tribology/materials.hpp"

namespace tribodyn::studies {

struct HypoidSimulation {
    double duration_s = 10.5;
    double sample_rate_Hz = 10000.0;
    double nominal_step_s = 1e-3;   ///< RK4 step of the rigid-driveline nominal motion
    dynamics::IntegratorOptions integrator;
};

struct HypoidCase {
    std::string title, source_name, text;
    std::string mesh_data_path;            ///< resolved (relative paths: to the case file's folder)
    std::string mesh_data_text;            ///< the mesh data file's text as read with the case (kept in the results)
    std::shared_ptr<const hypoid::MeshData> mesh_data;  ///< parsed and checked from mesh_data_text with the case
    hypoid::PairInterpolation pair_interpolation = hypoid::PairInterpolation::MonotoneCubic;
    hypoid::HypoidDesign design;
    hypoid::EngineTorque engine;
    dynamics::Vehicle vehicle;
    double wheels_inertia_kg_m2 = 0.0;
    double initial_vehicle_speed_m_s = 8.0;
    tribology::Lubricant lubricant;
    tribology::Solid solid;
    tribology::Roughness roughness;
    bool friction_feedback = true;         ///< friction forces in the dynamics (false: one-way coupling)
    bool inlet_thermal_reduction = false;  ///< Gupta et al. (1992) factor on the Chittenden films
    HypoidSimulation simulation;
};

/// Recorded samples (duration x sample_rate) a case may ask for, and the memory one takes in the run (the
/// trajectory's positions and speeds and the results' per-sample arrays, ~60 doubles).
inline constexpr double kMaxHypoidSamples = 1e7;
inline constexpr double kHypoidBytesPerSample = 480;

const std::vector<io::KeySpec>& hypoid_schema();
HypoidCase read_hypoid_case(io::CaseReader& reader);
HypoidCase parse_hypoid_case(const std::string& text, const std::string& source_name);
HypoidCase load_hypoid_case(const std::string& path);

struct HypoidResult {
    Eigen::VectorXd time_s, pinion_speed_rad_s, vehicle_speed_m_s, engine_torque_N_m;
    Eigen::VectorXd mesh_phase, dte_m, mesh_force_N, mesh_stiffness_N_m;
    Eigen::MatrixXd displacement_m;     ///< samples x 6: pinion x, y, z, gear x, y, z (global frame)
    Eigen::MatrixXd bearing_force_N;    ///< samples x 6: transmitted to the housing (eq. 15), same order
    Eigen::MatrixXd pair_load_N, film_central_m, film_minimum_m, lambda, friction_N, power_loss_W;  ///< samples x pairs
    Eigen::VectorXd total_power_loss_W, input_power_W, efficiency;
    double mesh_order = 0.0;            ///< mesh frequency / pinion rotation frequency (= pinion teeth)
    double engine_speed_per_pinion = 1.0;
    bool teeth_separated = false, back_flank_contact = false;
    long viscous_clamped_samples = 0;
    double nominal_efficiency = 1.0;    ///< mesh efficiency used by the nominal rigid motion
    dynamics::IntegratorStats stats;
    double wall_time_s = 0.0;
};

/// InputError "file: ..." if the model's builders reject the case (they check what the reader may not);
/// read_hypoid_case calls it on a case without other problems, so validation sees it.
void check_hypoid_case_builds(const HypoidCase& c);

/// Builds the model of a case (exposed for modal analysis and tests); also returns the static start state.
hypoid::HypoidModel build_hypoid_case_model(const HypoidCase& c, Eigen::VectorXd* q0 = nullptr);

/// The transient; progress(fraction) may be empty. Throws InputError or SolverError.
HypoidResult run_hypoid_case(const HypoidCase& c, const std::function<void(double)>& progress = {});

}  // namespace tribodyn::studies

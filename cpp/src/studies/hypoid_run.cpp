// Runner of the hypoid differential study: build, static start, transient, per-pair tribology.
#include <chrono>
#include <cmath>
#include <limits>

#include "tribodyn/errors.hpp"
#include "tribodyn/hypoid/friction.hpp"
#include "tribodyn/studies/hypoid.hpp"

namespace tribodyn::studies {

namespace {
struct Built {
    hypoid::HypoidModel model;
    hypoid::HypoidDesign design;
    const hypoid::EngineTorqueLoad* engine = nullptr;
    hypoid::PointContactModel contact;
    double nominal_efficiency = 1.0;
};

Built build(const HypoidCase& c) {
    Built b{{}, c.design, nullptr, hypoid::PointContactModel(c.lubricant, c.solid, c.solid, c.roughness,
                                                                 c.inlet_thermal_reduction)};
    // The data read with the case: the results keep exactly the data the run used (no second read of the file).
    auto data = c.mesh_data ? c.mesh_data
                            : std::make_shared<const hypoid::MeshData>(hypoid::MeshData::from_string(
                                  c.mesh_data_text, c.mesh_data_path, c.pair_interpolation));
    b.design.extra_gear_inertia_kg_m2 = hypoid::vehicle_inertia_at_gear(c.vehicle, c.wheels_inertia_kg_m2);
    const double ratio = data->ratio();
    if (c.friction_feedback)  // the nominal motion carries the mean friction loss at the start
        b.nominal_efficiency = hypoid::quasi_static_efficiency(
            *data, b.contact, c.engine.mean(0.0) / data->pinion_arm().mean(),
            c.initial_vehicle_speed_m_s * ratio / c.vehicle.tyre_radius_m);
    auto motion = std::make_shared<const hypoid::NominalMotion>(hypoid::rigid_driveline_motion(
        c.engine, c.vehicle, b.design.pinion_inertia_kg_m2,
        b.design.gear_inertia_kg_m2 + b.design.extra_gear_inertia_kg_m2, ratio, c.initial_vehicle_speed_m_s,
        c.simulation.duration_s + 10 * c.simulation.nominal_step_s, c.simulation.nominal_step_s,
        b.nominal_efficiency));
    b.model = hypoid::build_hypoid_pair(b.design, data, motion);
    auto& m = b.model;
    if (c.friction_feedback)
        m.system.add(std::make_unique<hypoid::FlankFriction>("flank_friction", m.mesh, b.contact, motion));
    b.engine = static_cast<const hypoid::EngineTorqueLoad*>(
        &m.system.add(std::make_unique<hypoid::EngineTorqueLoad>("engine", c.engine, motion, m.dofs[0])));
    m.system.add(std::make_unique<hypoid::RoadLoad>("road", c.vehicle, motion, m.dofs[4], ratio));
    return b;
}

Eigen::VectorXd static_start(Built& b) {
    auto& m = b.model;
    Eigen::VectorXd q = Eigen::VectorXd::Zero(m.system.n_dof());
    const double Rp = m.data->pinion_arm().mean();
    // guess: the mean mesh force on the drive flank, T / R_p / k
    q[m.dofs[0]] = (b.engine->engine().mean(0.0) / Rp / m.data->stiffness().mean() + m.data->at(0).static_error_m +
                    1e-6) / Rp;
    q = hypoid::static_equilibrium(m, 0.0, q);
    hypoid::set_bearing_damping_at(m, b.design, q);
    return q;
}
}  // namespace

void check_hypoid_case_builds(const HypoidCase& c) {
    try {
        build(c);
    } catch (const InputError& e) {  // a check the case reader lacks: the file at least is named
        throw InputError(c.source_name + ": the case's values are rejected by the model: " + e.what());
    }
}

hypoid::HypoidModel build_hypoid_case_model(const HypoidCase& c, Eigen::VectorXd* q0) {
    Built b = build(c);
    const Eigen::VectorXd q = static_start(b);
    if (q0) *q0 = q;
    return std::move(b.model);
}

HypoidResult run_hypoid_case(const HypoidCase& c, const std::function<void(double)>& progress) {
    const auto wall0 = std::chrono::steady_clock::now();
    Built b = build(c);
    const Eigen::VectorXd q0 = static_start(b);
    const auto& m = b.model;
    const auto& data = *m.data;
    const auto& motion = *m.motion;
    const double ratio = data.ratio();

    const long n = long(std::floor(c.simulation.duration_s * c.simulation.sample_rate_Hz + 1e-9)) + 1;
    std::vector<double> times(n);
    for (long i = 0; i < n; ++i) times[i] = double(i) / c.simulation.sample_rate_Hz;
    dynamics::Integrator integ(m.system, c.simulation.integrator);
    const dynamics::Trajectory tr = integ.run(0.0, q0, Eigen::VectorXd::Zero(q0.size()), times, progress);

    HypoidResult r;
    r.stats = tr.stats;
    r.nominal_efficiency = b.nominal_efficiency;
    r.mesh_order = data.pinion_teeth();
    r.engine_speed_per_pinion = c.engine.gearbox_ratio;
    const int P = data.max_pairs();
    r.time_s = tr.t;
    for (Eigen::VectorXd* x : {&r.pinion_speed_rad_s, &r.vehicle_speed_m_s, &r.engine_torque_N_m, &r.mesh_phase,
                               &r.dte_m, &r.mesh_force_N, &r.mesh_stiffness_N_m, &r.total_power_loss_W,
                               &r.input_power_W, &r.efficiency})
        x->setZero(n);
    r.displacement_m.setZero(n, 6);
    r.bearing_force_N.setZero(n, 6);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (Eigen::MatrixXd* x : {&r.pair_load_N, &r.friction_N, &r.power_loss_W}) x->setZero(n, P);
    for (Eigen::MatrixXd* x : {&r.film_central_m, &r.film_minimum_m, &r.lambda}) x->setConstant(n, P, nan);

    for (long i = 0; i < n; ++i) {
        const double t = tr.t[i];
        const Eigen::VectorXd q = tr.q.row(i).transpose(), v = tr.v.row(i).transpose();
        const hypoid::HypoidMeshState s = m.mesh->state(t, q, v);
        const double wp = motion.speed(t) + v[m.dofs[0]];
        r.pinion_speed_rad_s[i] = wp;
        r.vehicle_speed_m_s[i] = c.vehicle.tyre_radius_m * (motion.speed(t) / ratio + v[m.dofs[4]]);
        r.engine_torque_N_m[i] = b.engine->engine().value(t, motion.angle(t) + q[m.dofs[0]]);
        r.mesh_phase[i] = s.phase;
        r.dte_m[i] = s.dte_m;
        r.mesh_force_N[i] = s.force_N;
        r.mesh_stiffness_N_m[i] = s.stiffness_N_m;
        if (s.dte_m <= 0) r.teeth_separated = true;
        if (s.dte_m < -m.mesh->backlash_m()) r.back_flank_contact = true;
        for (int k = 0; k < 3; ++k) {
            r.displacement_m(i, k) = q[m.dofs[1 + k]];
            r.displacement_m(i, 3 + k) = q[m.dofs[5 + k]];
        }
        if (m.pinion_bearing) {  // pinion bearing coordinates are (y, z, x)
            const Eigen::Vector3d fp = m.pinion_bearing->transmitted_force(q, v);
            const Eigen::Vector3d fg = m.gear_bearing->transmitted_force(q, v);
            r.bearing_force_N.row(i) << fp[2], fp[0], fp[1], fg[0], fg[1], fg[2];
        }
        double loss = 0.0;
        const auto pairs = hypoid::evaluate_pairs(*m.mesh, b.contact, motion, t, q, v);
        for (int j = 0; j < P; ++j) {
            const hypoid::PairContact& pc = pairs[j];
            r.pair_load_N(i, j) = pc.load_N;
            if (pc.load_N <= 0) continue;
            const hypoid::PointContactResult& cr = pc.contact;
            r.film_central_m(i, j) = cr.film_central_m;
            r.film_minimum_m(i, j) = cr.film_minimum_m;
            r.lambda(i, j) = cr.lambda;
            r.friction_N(i, j) = cr.friction_N;
            r.power_loss_W(i, j) = cr.power_loss_W;
            if (cr.viscous_clamped) ++r.viscous_clamped_samples;
            loss += cr.power_loss_W;
        }
        r.total_power_loss_W[i] = loss;
        r.input_power_W[i] = r.engine_torque_N_m[i] * wp;
        r.efficiency[i] = r.input_power_W[i] > 0 ? 1.0 - loss / r.input_power_W[i] : nan;
    }
    r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    return r;
}

}  // namespace tribodyn::studies

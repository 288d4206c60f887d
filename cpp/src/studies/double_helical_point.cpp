#include "tribodyn/studies/double_helical_point.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>

#include "tribodyn/dynamics/dense_statistics.hpp"
#include "tribodyn/dynamics/statics.hpp"
#include "tribodyn/errors.hpp"
#include "tribodyn/studies/contact_path.hpp"

namespace tribodyn::studies {

using dynamics::DoubleHelicalPlanetaryModel;
using dynamics::GearMesh;
constexpr std::array<DoubleHelicalMesh, 2> kTypes{DoubleHelicalMesh::SunPlanet, DoubleHelicalMesh::RingPlanet};

dynamics::DoubleHelicalPlanetaryModel build_double_helical_point(const DoubleHelicalCase& c, double input_speed_rad_s,
                                                                 double input_torque_N_m) {
    dynamics::DoubleHelicalOperatingPoint op = c.nominal;
    op.input_speed_rad_s = input_speed_rad_s;
    op.input_torque_N_m = input_torque_N_m;
    return dynamics::build_double_helical_planetary(c.design, op);
}

DoubleHelicalRecord run_double_helical_dynamics(const DoubleHelicalPlanetaryModel& m, const DoubleHelicalCase& c,
                                                int samples_per_cycle) {
    const auto& sim = c.simulation;
    const int n = samples_per_cycle > 0 ? samples_per_cycle : sim.samples_per_cycle;
    const dynamics::System& s = m.system;
    std::vector<const GearMesh*> meshes;
    for (auto type : kTypes)
        for (const GearMesh* g : meshes_of(m, type)) meshes.push_back(g);
    const int nm = static_cast<int>(meshes.size());

    // Dense-output statistics of the record: per mesh DTE (extremes at the roots of its rate) and force
    // (mean); relative accelerations (one force evaluation for all meshes) at the steps.
    using Ch = dynamics::DenseStatistics::Channel;
    using X = dynamics::DenseStatistics::Extremes;
    dynamics::DenseStatistics stats;
    std::vector<Ch> kin;
    for (int i = 0; i < nm; ++i) kin.insert(kin.end(), {Ch{X::RateRoots, false, 3 * i + 1}, Ch{}, Ch{X::None, true}});
    const int kin0 = stats.add_group(
        [&meshes](double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v, double* out) {
            for (size_t i = 0; i < meshes.size(); ++i) {
                const auto st = meshes[i]->state(t, q, v);
                out[3 * i] = st.dte_m;
                out[3 * i + 1] = st.dte_rate_m_s;
                out[3 * i + 2] = st.force_N;
            }
        },
        kin);
    Eigen::VectorXd f(s.n_dof());
    const int acc0 = stats.add_group(
        [&](double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v, double* out) {
            s.forces(t, q, v, f);
            for (int i = 0; i < nm; ++i) {
                double a = 0.0;
                for (const auto& [j, cj] : meshes[i]->projection().terms)
                    if (!s.dofs()[j].fixed) a += cj * f[j] / s.dofs()[j].inertia;
                out[i] = meshes[i]->flank_sign() * a;
            }
        },
        std::vector<Ch>(nm, Ch{X::AtSteps, false}));

    const double fm = m.mesh_frequency_Hz, t_settle = sim.settle_cycles / fm;
    dynamics::Integrator integ(s, sim.integrator);
    const Eigen::VectorXd q0 = dynamics::static_equilibrium(s, 0.0), v0 = Eigen::VectorXd::Zero(s.n_dof());
    const dynamics::Trajectory settle = integ.run(0.0, q0, v0, {t_settle});
    const int ns = sim.record_cycles * n;
    std::vector<double> times(ns);
    for (int k = 0; k < ns; ++k) times[k] = t_settle + (k + 1) / (n * fm);
    const dynamics::Trajectory tr = integ.run(t_settle, settle.q.row(0).transpose(), settle.v.row(0).transpose(), times,
                                              {}, [&stats](const dynamics::DenseOutput& d) { stats.observe(d); });

    DoubleHelicalRecord r;
    r.time_s = times;
    r.stats = tr.stats;
    r.stats.steps += settle.stats.steps;
    r.stats.rhs_evaluations += settle.stats.rhs_evaluations;
    r.stats.restarts += settle.stats.restarts;
    r.force_N.assign(nm, std::vector<double>(ns));
    r.cycle.assign(nm, std::vector<double>(ns));
    for (int k = 0; k < ns; ++k) {
        const Eigen::VectorXd q = tr.q.row(k).transpose(), v = tr.v.row(k).transpose();
        for (int i = 0; i < nm; ++i) {
            r.force_N[i][k] = meshes[i]->state(times[k], q, v).force_N;
            r.cycle[i][k] = meshes[i]->cycle(times[k]);
        }
    }
    for (int i = 0; i < nm; ++i) {
        r.mesh_names.push_back(meshes[i]->name());
        r.dte_min_m.push_back(stats.min(kin0 + 3 * i));
        r.dte_max_m.push_back(stats.max(kin0 + 3 * i));
        r.force_mean_N.push_back(stats.mean(kin0 + 3 * i + 2));
        r.acceleration_min_m_s2.push_back(stats.min(acc0 + i));
        r.acceleration_max_m_s2.push_back(stats.max(acc0 + i));
    }
    return r;
}

MeshAmplitudes mesh_amplitudes(const DoubleHelicalPlanetaryModel& m, const DoubleHelicalRecord& r, DoubleHelicalMesh type) {
    const size_t first = type == DoubleHelicalMesh::SunPlanet ? 0 : meshes_of(m, DoubleHelicalMesh::SunPlanet).size();
    const size_t count = meshes_of(m, type).size();
    MeshAmplitudes a;
    for (size_t i = first; i < first + count; ++i) {
        a.displacement_m = std::max(a.displacement_m, 0.5 * (r.dte_max_m[i] - r.dte_min_m[i]));
        a.acceleration_m_s2 = std::max(a.acceleration_m_s2, 0.5 * (r.acceleration_max_m_s2[i] - r.acceleration_min_m_s2[i]));
        a.mean_force_N += r.force_mean_N[i] / double(count);
    }
    return a;
}

namespace {

double mean(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0) / double(v.size()); }

// Mean over the half-meshes of a type of the record's path loads.
void mean_path_loads(const DoubleHelicalPlanetaryModel& m, const DoubleHelicalRecord& r, DoubleHelicalMesh type,
                     const std::vector<double>& x, std::vector<double>& q, std::vector<double>& w) {
    const auto meshes = meshes_of(m, type);
    const size_t first = type == DoubleHelicalMesh::SunPlanet ? 0 : meshes_of(m, DoubleHelicalMesh::SunPlanet).size();
    q.assign(x.size(), 0.0);
    w.assign(x.size(), 0.0);
    for (size_t i = 0; i < meshes.size(); ++i) {
        const PathLoads p = path_loads(*meshes[i]->path(), r.force_N[first + i], r.cycle[first + i], x);
        for (size_t j = 0; j < x.size(); ++j) {
            q[j] += p.q_mean_N_m[j];
            w[j] += p.w_mean_N[j];
        }
    }
    for (size_t j = 0; j < x.size(); ++j) {
        q[j] /= double(meshes.size());
        w[j] /= double(meshes.size());
    }
}

std::string residuals_text(const std::vector<CouplingIteration>& h) {
    std::string s = "[";
    for (size_t i = 1; i < h.size(); ++i) {
        char b[32];
        std::snprintf(b, sizeof b, "%s%.4g", i > 1 ? ", " : "", h[i].residual);
        s += b;
    }
    return s + "]";
}

// Largest relative difference between the friction the run used and the contact model's at its loads.
double friction_change(const DoubleHelicalPoint& p) {
    double change = 0.0;
    for (int i = 0; i < 2; ++i) {
        double largest = 1e-300, diff = 0.0;
        for (size_t j = 0; j < p.mu[i].size(); ++j) {
            largest = std::max(largest, std::abs(p.contacts[i][j].friction_coefficient));
            diff = std::max(diff, std::abs(p.contacts[i][j].friction_coefficient - p.mu[i][j]));
        }
        change = std::max(change, diff / largest);
    }
    return change;
}

}  // namespace

DoubleHelicalPoint couple_double_helical_point(const DoubleHelicalCase& c, DoubleHelicalPlanetaryModel& m,
                                               const tribology::ContactModel* contact, std::optional<double> fixed_mu,
                                               unsigned threads, const tribology::ContactModel* start) {
    const auto& t = c.tribology;
    require(fixed_mu || contact, "coupled point: expected a contact model or a fixed friction coefficient");
    DoubleHelicalPoint p;
    p.input_speed_rad_s = m.speed_rad_s[0];
    p.mesh_frequency_Hz = m.mesh_frequency_Hz;
    std::array<std::vector<double>, 2> deviation, previous;
    for (auto type : kTypes) {
        const int i = int(type);
        p.x_m[i] = path_positions(m, type, t.positions);
        deviation[i].assign(p.x_m[i].size(), 0.0);
        p.thermal_deviation_m[i].assign(p.x_m[i].size(), 0.0);
        p.mu[i].assign(p.x_m[i].size(), fixed_mu ? *fixed_mu : 0.0);
    }
    const bool analytical_start = !fixed_mu;
    const auto own_start = analytical_start && !start ? double_helical_analytical_contact(c) : nullptr;
    const tribology::ContactModel* start_model = start ? start : own_start.get();
    std::array<std::vector<double>, 2> next_mu;
    for (int k = 1; k <= t.max_iterations; ++k) {
        const auto started = std::chrono::steady_clock::now();
        for (auto type : kTypes) {
            const int i = int(type);
            set_path_friction(m, type, p.x_m[i], p.mu[i]);
            std::vector<double> e(p.x_m[i].size());
            for (size_t j = 0; j < e.size(); ++j) e[j] = deviation[i][j] + p.thermal_deviation_m[i][j];
            set_path_deviation(m, type, p.x_m[i], e);
        }
        p.record = run_double_helical_dynamics(m, c);
        double residual = k == 1 ? std::numeric_limits<double>::infinity() : 0.0;
        for (auto type : kTypes) {
            const int i = int(type);
            mean_path_loads(m, p.record, type, p.x_m[i], p.q_mean_N_m[i], p.w_mean_N[i]);
            if (k > 1) {
                double change = 0.0;
                for (size_t j = 0; j < p.x_m[i].size(); ++j)
                    change = std::max(change, std::abs(p.q_mean_N_m[i][j] - previous[i][j]));
                residual = std::max(residual, change / *std::max_element(previous[i].begin(), previous[i].end()));
            }
        }
        if (!fixed_mu)
            for (auto type : kTypes) {
                const int i = int(type);
                p.conditions[i] = path_conditions(m, type, p.x_m[i], p.w_mean_N[i], t.ellipse_ratio);
                const tribology::ContactModel& model = analytical_start && k == 1 ? *start_model : *contact;
                p.contacts[i] = evaluate_along_path(model, p.conditions[i].contacts(), threads);
            }
        CouplingIteration h;
        h.iteration = k;
        h.residual = residual;
        h.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        h.mean_mu = 0.5 * (mean(p.mu[0]) + mean(p.mu[1]));
        h.mean_line_load_N_m = 0.5 * (mean(p.q_mean_N_m[0]) + mean(p.q_mean_N_m[1]));
        h.friction_change = fixed_mu ? std::numeric_limits<double>::quiet_NaN() : friction_change(p);
        p.history.push_back(h);
        // Converged when the load stopped changing under friction from the contact model itself (a start
        // guess from another model does not count: the loads hardly depend on mu).
        const bool from_model = !(analytical_start && (k == 1 || (k == 2 && start_model != contact)));
        if (fixed_mu || (residual < t.load_tolerance && from_model)) return p;
        previous = p.q_mean_N_m;
        // No relaxation towards a start guess: while the run's friction was not the model's own (the analytical
        // start, and the first friction from the model after another model's guess) the new one is taken whole.
        const double omega = from_model ? t.relaxation : 1.0;
        for (auto type : kTypes) {
            const int i = int(type);
            std::vector<double> dT(p.x_m[i].size());
            for (size_t j = 0; j < dT.size(); ++j) {
                p.mu[i][j] += omega * (p.contacts[i][j].friction_coefficient - p.mu[i][j]);
                dT[j] = p.contacts[i][j].max_temperature_rise_K;
            }
            p.thermal_deviation_m[i] = thermal_deviation(c, p.conditions[i], p.q_mean_N_m[i], dT);
        }
    }
    char b[160];
    std::snprintf(b, sizeof b, "coupled iteration did not converge at input speed %.4g rad/s: iteration %d, relative "
                  "load change %.3g > tolerance %g (history: ", m.speed_rad_s[0], t.max_iterations,
                  p.history.back().residual, t.load_tolerance);
    throw SolverError(c.source_name + ": " + b + residuals_text(p.history) + ")");
}

}  // namespace tribodyn::studies

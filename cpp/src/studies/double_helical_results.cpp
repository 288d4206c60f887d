#include "tribodyn/studies/double_helical_results.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <optional>

#include "tribodyn/errors.hpp"
#include "tribodyn/studies/parallel_points.hpp"

namespace tribodyn::studies {

namespace {

constexpr std::array<DoubleHelicalMesh, 2> kTypes{DoubleHelicalMesh::SunPlanet, DoubleHelicalMesh::RingPlanet};

struct Amplitude {
    const char* key;
    double MeshAmplitudes::*value;
    const char* units;
    const char* meaning;
};
// tribodyn.double_helical.studies.AMPLITUDE_ATTRS
constexpr Amplitude kAmplitudes[] = {
    {"displacement_amplitude", &MeshAmplitudes::displacement_m, "m",
     "half the peak-to-peak DTE along the line of action (largest mesh of the type)"},
    {"acceleration_amplitude", &MeshAmplitudes::acceleration_m_s2, "m/s^2",
     "half the peak-to-peak relative acceleration along the line of action"},
    {"mean_force", &MeshAmplitudes::mean_force_N, "N", "mean normal mesh force of one half-mesh"},
};

// Path quantities of the nominal point along each mesh type's positions, and the iteration history.
void add_point(ResultSet& s, const DoubleHelicalPoint& p, const dynamics::DoubleHelicalPlanetaryModel& m) {
    for (auto type : kTypes) {
        const int i = int(type);
        const std::string n = mesh_type_name(type), pos = n + "_position";
        const size_t np = p.x_m[i].size();
        s.dimension(pos, np);
        s.add(pos, {pos}, p.x_m[i], "m", "position on the " + n + " path of contact");
        s.add(n + "_line_load", {pos}, p.q_mean_N_m[i], "N/m", "");
        s.add(n + "_friction_coefficient", {pos}, p.mu[i], "1", "");
        s.add(n + "_thermal_deviation", {pos}, p.thermal_deviation_m[i], "m", "");
        const std::tuple<const char*, double tribology::ContactResponse::*, const char*, const char*> responses[] = {
            {"central_film", &tribology::ContactResponse::central_film_m, "m", "central film thickness"},
            {"minimum_film", &tribology::ContactResponse::minimum_film_m, "m", "minimum film thickness"},
            {"lambda", &tribology::ContactResponse::lambda, "1", "central film / composite roughness"},
            {"max_pressure", &tribology::ContactResponse::max_pressure_Pa, "Pa", "maximum pressure"},
            {"flash_temperature", &tribology::ContactResponse::max_temperature_rise_K, "K",
             "largest temperature rise (thermal models; NaN otherwise)"},
        };
        for (const auto& [name, field, units, meaning] : responses) {
            std::vector<double> v;
            for (const auto& r : p.contacts[i]) v.push_back(r.*field);
            s.add(n + "_" + name, {pos}, v, units, meaning);
        }
        s.add(n + "_entrainment_speed", {pos}, p.conditions[i].entrainment_speed_m_s, "m/s", "");
        s.add(n + "_sliding_speed", {pos}, p.conditions[i].sliding_speed_m_s, "m/s", "");
        s.add(n + "_radius_x", {pos}, p.conditions[i].radius_x_m, "m", "");
        const MeshAmplitudes a = mesh_amplitudes(m, p.record, type);
        for (const auto& k : kAmplitudes) s.attribute("nominal_" + n + "_" + k.key, a.*k.value);
    }
    s.dimension("iteration", p.history.size());
    std::vector<long long> it;
    std::vector<double> res, sec, mu, dmu;
    for (const auto& h : p.history) {
        it.push_back(h.iteration);
        res.push_back(h.residual);
        sec.push_back(h.seconds);
        mu.push_back(h.mean_mu);
        dmu.push_back(h.friction_change);
    }
    s.add_integers("iteration", {"iteration"}, it, "", "");
    s.add("convergence_residual", {"iteration"}, res, "1", "relative change of the mean dynamic line load");
    s.add("iteration_seconds", {"iteration"}, sec, "s", "");
    s.add("iteration_mean_friction", {"iteration"}, mu, "1", "");
    s.add("iteration_friction_change", {"iteration"}, dmu, "1",
          "largest relative difference between the friction used by the run and the contact model's at its loads");
}

// What one sweep point reports (tribodyn.double_helical.studies._operating_point).
struct SweepPoint {
    std::array<MeshAmplitudes, 2> amplitudes;
    long long iterations = 0;
    double final_residual = 0, mean_friction = 0, mesh_frequency_Hz = 0;
};

SweepPoint sweep_point(const dynamics::DoubleHelicalPlanetaryModel& m, const DoubleHelicalPoint& p) {
    SweepPoint r;
    for (auto type : kTypes) r.amplitudes[int(type)] = mesh_amplitudes(m, p.record, type);
    r.iterations = static_cast<long long>(p.history.size());
    r.final_residual = p.history.back().residual;
    auto mean = [](const std::vector<double>& v) {
        double s = 0;
        for (double x : v) s += x;
        return s / double(v.size());
    };
    r.mean_friction = 0.5 * (mean(p.mu[0]) + mean(p.mu[1]));
    r.mesh_frequency_Hz = m.mesh_frequency_Hz;
    return r;
}

// One operating point coupled with the analytical contact (its own start guess), as the sweeps run it.
struct CoupledAt {
    dynamics::DoubleHelicalPlanetaryModel model;
    DoubleHelicalPoint point;
};
CoupledAt couple_analytical(const DoubleHelicalCase& c, double speed, double torque) {
    auto m = build_double_helical_point(c, speed, torque);
    const auto contact = double_helical_analytical_contact(c);
    DoubleHelicalPoint p = couple_double_helical_point(c, m, contact.get(), std::nullopt, 1, contact.get());
    return {std::move(m), std::move(p)};
}

bool same_value(double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(std::abs(a), std::abs(b)); }

void add_sweep(ResultSet& s, const std::string& prefix, const std::string& dim, const std::vector<double>& values,
               const char* units, const char* meaning, const std::vector<SweepPoint>& pts) {
    s.dimension(dim, values.size());
    s.add(dim, {dim}, values, units, meaning);
    for (auto type : kTypes)
        for (const auto& k : kAmplitudes) {
            std::vector<double> v;
            for (const auto& p : pts) v.push_back(p.amplitudes[int(type)].*k.value);
            const std::string key = std::string(mesh_type_name(type)) + "_" + k.key;
            s.add(prefix + key, {dim}, v, k.units, k.meaning);
        }
    std::vector<long long> it;
    std::vector<double> res, mu, fm;
    for (const auto& p : pts) {
        it.push_back(p.iterations);
        res.push_back(p.final_residual);
        mu.push_back(p.mean_friction);
        fm.push_back(p.mesh_frequency_Hz);
    }
    s.add_integers(prefix + "iterations", {dim}, it, "1", "iterations");
    s.add(prefix + "final_residual", {dim}, res, "1", "final_residual");
    s.add(prefix + "mean_friction_coefficient", {dim}, mu, "1", "mean_friction_coefficient");
    s.add(prefix + "mesh_frequency", {dim}, fm, "Hz", "mesh_frequency");
}

}  // namespace

ResultSet run_double_helical_study(const DoubleHelicalCase& c, unsigned threads, const std::string& producer,
                                   const std::function<void(std::size_t, std::size_t)>& progress) {
    if (c.tribology.contact_model != "analytical")
        throw InputError(c.source_name + ": key 'tribology.contact_model': tribodyn-run runs the analytical contact "
                         "model, got '" + c.tribology.contact_model +
                         "' (the numerical EHL study runs in the Python case file cases/double_helical_planetary.py)");
    const size_t ns = c.sweep_speeds_rad_s.size(), nt = c.sweep_torques_N_m.size(), total = 1 + ns + nt;
    const double speed0 = c.nominal.input_speed_rad_s, torque0 = c.nominal.input_torque_N_m;
    ResultSet s;
    // The nominal point and the sweep points are independent tasks on the threads. A sweep point at the
    // nominal speed and torque (the shipped speed sweep has one) is the nominal point itself: this front end
    // couples both with the analytical contact, so it is taken from the nominal point instead of run again.
    std::vector<size_t> sweep_tasks;
    std::optional<size_t> nominal_in_sweep;
    for (size_t i = 0; i < ns + nt; ++i) {
        const double speed = i < ns ? c.sweep_speeds_rad_s[i] : speed0;
        const double torque = i < ns ? torque0 : c.sweep_torques_N_m[i - ns];
        if (!nominal_in_sweep && same_value(speed, speed0) && same_value(torque, torque0))
            nominal_in_sweep = i;
        else
            sweep_tasks.push_back(i);
    }
    std::optional<CoupledAt> nominal;
    std::vector<SweepPoint> pts(ns + nt);
    size_t extra = 0;  // sweep points finished with the nominal one
    for_each_point(
        1 + sweep_tasks.size(), threads,
        [&](size_t task) {
            if (task == 0) {
                try {
                    nominal.emplace(couple_analytical(c, speed0, torque0));
                } catch (const SolverError& e) {
                    throw SolverError("nominal point: " + std::string(e.what()));
                }
                return;
            }
            const size_t i = sweep_tasks[task - 1];
            const double speed = i < ns ? c.sweep_speeds_rad_s[i] : speed0;
            const double torque = i < ns ? torque0 : c.sweep_torques_N_m[i - ns];
            try {
                const CoupledAt r = couple_analytical(c, speed, torque);
                pts[i] = sweep_point(r.model, r.point);
            } catch (const SolverError& e) {
                throw SolverError((i < ns ? "speed sweep" : "torque sweep") + std::string(" point ") +
                                  std::to_string(i < ns ? i : i - ns) + " (" + std::to_string(speed) + " rad/s, " +
                                  std::to_string(torque) + " N m): " + e.what());
            }
        },
        [&](size_t task, size_t done) {
            if (task == 0 && nominal_in_sweep) extra = 1;
            if (progress) progress(done + extra, total);
        });
    add_point(s, nominal->point, nominal->model);
    if (nominal_in_sweep) pts[*nominal_in_sweep] = sweep_point(nominal->model, nominal->point);
    add_sweep(s, "speed_sweep_", "speed", c.sweep_speeds_rad_s, "rad/s", "input (sun) speed",
              {pts.begin(), pts.begin() + ns});
    add_sweep(s, "torque_sweep_", "torque", c.sweep_torques_N_m, "N m", "input torque", {pts.begin() + ns, pts.end()});
    add_case_attributes(s, "double_helical_planetary", c.title, c.text, c.source_name, producer);
    s.attribute("nominal_contact_model", c.tribology.contact_model);
    s.attribute("sweep_contact_model", "analytical");
    s.attribute("coupling_tolerance", c.tribology.load_tolerance);
    s.attribute("nominal_input_torque_N_m", torque0);
    s.attribute("nominal_input_speed_rad_s", speed0);
    s.attribute("amplitude_definition",
                "half the peak-to-peak over the record of the largest mesh of each type (extremes from the "
                "integrator's dense output)");
    s.attribute("amplitude_tolerance", double_helical_amplitude_tolerance);
    s.attribute_integer("samples_per_mesh_cycle", c.simulation.samples_per_cycle);
    return s;
}

}  // namespace tribodyn::studies

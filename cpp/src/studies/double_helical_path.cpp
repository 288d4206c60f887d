#include "tribodyn/studies/double_helical_path.hpp"

#include <algorithm>
#include <cmath>

#include "tribodyn/errors.hpp"
#include "tribodyn/hypoid/contact_model.hpp"

namespace tribodyn::studies {

using dynamics::DoubleHelicalPlanetaryModel;

DoubleHelicalMesh mesh_type_from_name(const std::string& name) {
    if (name == "sun_planet") return DoubleHelicalMesh::SunPlanet;
    if (name == "ring_planet") return DoubleHelicalMesh::RingPlanet;
    throw InputError("mesh type '" + name + "': expected 'sun_planet' or 'ring_planet'");
}

std::vector<dynamics::GearMesh*> meshes_of(const DoubleHelicalPlanetaryModel& m, DoubleHelicalMesh type) {
    std::vector<dynamics::GearMesh*> out;
    for (const auto& planet : type == DoubleHelicalMesh::SunPlanet ? m.sun_meshes : m.ring_meshes)
        out.insert(out.end(), planet.begin(), planet.end());
    return out;
}

const geometry::SpurMesh& transverse_geometry(const DoubleHelicalPlanetaryModel& m, DoubleHelicalMesh type) {
    return type == DoubleHelicalMesh::SunPlanet ? m.sun_planet_transverse : m.ring_planet_transverse;
}

std::array<double, 2> relative_speeds_rad_s(const DoubleHelicalPlanetaryModel& m, DoubleHelicalMesh type) {
    const double ws = m.speed_rad_s[0], wr = m.speed_rad_s[1], wc = m.speed_rad_s[2], wp = m.planet_speed_rad_s;
    return type == DoubleHelicalMesh::SunPlanet ? std::array<double, 2>{ws - wc, wp - wc}
                                                : std::array<double, 2>{wp - wc, wr - wc};
}

std::vector<double> path_positions(const DoubleHelicalPlanetaryModel& m, DoubleHelicalMesh type, int count) {
    require(count >= 1, "positions: expected at least 1, got " + std::to_string(count));
    const double g = transverse_geometry(m, type).path_length_m();
    std::vector<double> x(count);
    for (int i = 0; i < count; ++i) x[i] = (i + 0.5) * g / count;
    return x;
}

PathLoads path_loads(const dynamics::ContactLines& lines, const std::vector<double>& force_N,
                     const std::vector<double>& cycle, const std::vector<double>& x_m) {
    require(force_N.size() == cycle.size(), "path loads: " + std::to_string(force_N.size()) + " force samples but " +
                                                std::to_string(cycle.size()) + " cycle samples (expected equal)");
    const size_t n = x_m.size();
    PathLoads p{std::vector<double>(n, 0.0), std::vector<double>(n, 0.0), std::vector<double>(n, 0.0),
                std::vector<double>(n, 0.0)};
    std::vector<double> count(n, 0.0);
    std::vector<dynamics::ContactLineSegment> seg(lines.max_lines() + 1);
    std::vector<double> length(seg.size());
    for (size_t k = 0; k < force_N.size(); ++k) {
        const int ns = lines.segments(cycle[k] - std::floor(cycle[k]), seg.data(), static_cast<int>(seg.size()));
        double total = 0.0;
        for (int s = 0; s < ns; ++s) total += length[s] = lines.line_length_m(seg[s]);
        if (total <= 0.0 || force_N[k] <= 0.0) continue;  // no line loaded (separation or back flank)
        const double q = force_N[k] / total;
        for (int s = 0; s < ns; ++s)
            for (size_t i = 0; i < n; ++i)
                if (x_m[i] >= seg[s].begin_m && x_m[i] <= seg[s].end_m) {
                    p.q_mean_N_m[i] += q;
                    p.w_mean_N[i] += q * length[s];
                    p.q_max_N_m[i] = std::max(p.q_max_N_m[i], q);
                    p.w_max_N[i] = std::max(p.w_max_N[i], q * length[s]);
                    count[i] += 1.0;
                }
    }
    for (size_t i = 0; i < n; ++i) {
        p.q_mean_N_m[i] /= std::max(count[i], 1.0);
        p.w_mean_N[i] /= std::max(count[i], 1.0);
    }
    return p;
}

std::vector<tribology::ContactConditions> PathConditions::contacts() const {
    std::vector<tribology::ContactConditions> out(load_N.size());
    for (size_t i = 0; i < out.size(); ++i) {
        auto& c = out[i];
        c.load_N = load_N[i];
        c.radius_x_m = radius_x_m[i];
        c.radius_y_m = radius_y_m[i];
        c.entrainment_angle_rad = entrainment_angle_rad[i];
        c.entrainment_speed_m_s = entrainment_speed_m_s[i];
        c.sliding_speed_m_s = sliding_speed_m_s[i];
    }
    return out;
}

PathConditions path_conditions(const DoubleHelicalPlanetaryModel& m, DoubleHelicalMesh type,
                               const std::vector<double>& x_m, const std::vector<double>& load_N, double ellipse_ratio,
                               const std::vector<double>& wear_curvature_per_m) {
    const size_t n = x_m.size();
    require(load_N.size() == n, "path conditions: " + std::to_string(load_N.size()) + " loads for " +
                                    std::to_string(n) + " positions");
    require(wear_curvature_per_m.empty() || wear_curvature_per_m.size() == n,
            "path conditions: wear curvature needs one value per position (" + std::to_string(n) + ")");
    require(ellipse_ratio > 0, "ellipse ratio: expected > 0");
    const auto& g = transverse_geometry(m, type);
    const auto [w1, w2] = relative_speeds_rad_s(m, type);
    const double cb = std::cos(m.base_helix_angle_rad);
    PathConditions pc;
    pc.load_N = load_N;
    for (size_t i = 0; i < n; ++i) {
        const auto u = g.surface_speeds_m_s(x_m[i], std::abs(w1), std::abs(w2));
        double rx = g.reduced_radius_m(x_m[i]) / cb;
        if (!wear_curvature_per_m.empty() && wear_curvature_per_m[i] != 0.0)  // gap h = s^2 / 2R + kappa s^2 / 2: 1/R' = 1/R + kappa
            rx = 1.0 / std::max(1.0 / rx + wear_curvature_per_m[i], 0.05 / rx);
        pc.radius_x_m.push_back(rx);
        pc.radius_y_m.push_back(ellipse_ratio * rx);
        pc.entrainment_speed_m_s.push_back(0.5 * (u[0] + u[1]));
        pc.sliding_speed_m_s.push_back(u[0] - u[1]);
        // Relative to the contact at a fixed face position both surfaces move along the profile tangent t,
        // which is the Rx axis (their common velocity along the contact line is the contact point's own
        // motion), so the entrainment is along Rx: angle 0, not beta_b (docs/double_helical.md, "Geometry
        // of the tooth contact"; docs/status.md, issue 10).
        pc.entrainment_angle_rad.push_back(0.0);
        pc.surface_speed_1_m_s.push_back(u[0]);
        pc.surface_speed_2_m_s.push_back(u[1]);
    }
    return pc;
}

std::vector<double> thermal_deviation(const DoubleHelicalCase& c, const PathConditions& pc,
                                      const std::vector<double>& line_load_N_m,
                                      const std::vector<double>& temperature_rise_K) {
    const size_t n = pc.radius_x_m.size();
    require(line_load_N_m.size() == n && temperature_rise_K.size() == n,
            "thermal deviation: expected one line load and one temperature rise per position (" + std::to_string(n) + ")");
    const auto& s = c.solid;
    const double e_reduced = s.youngs_modulus_Pa / (1 - s.poisson_ratio * s.poisson_ratio);
    const double kappa = s.conductivity_W_mK / (s.density_kg_m3 * s.heat_capacity_J_kgK);
    std::vector<double> e(n);
    for (size_t i = 0; i < n; ++i) {
        const double dT = std::isnan(temperature_rise_K[i]) ? 0.0 : temperature_rise_K[i];
        const double b = std::sqrt(8 * line_load_N_m[i] * pc.radius_x_m[i] / (M_PI * e_reduced));
        const double depth = std::sqrt(kappa * 2 * b / std::max(pc.entrainment_speed_m_s[i], 1e-6));
        e[i] = -2.0 * c.thermal_expansion_per_K * dT * depth;
    }
    return e;
}

namespace {
// Linear interpolation in increasing xs, constant beyond the ends (numpy.interp).
double interpolate(const std::vector<double>& xs, const std::vector<double>& ys, double x) {
    if (x <= xs.front()) return ys.front();
    if (x >= xs.back()) return ys.back();
    const size_t j = std::upper_bound(xs.begin(), xs.end(), x) - xs.begin();
    const double f = (x - xs[j - 1]) / (xs[j] - xs[j - 1]);
    return ys[j - 1] + f * (ys[j] - ys[j - 1]);
}
}  // namespace

void set_path_friction(const DoubleHelicalPlanetaryModel& m, DoubleHelicalMesh type, const std::vector<double>& x_m,
                       const std::vector<double>& mu) {
    require(!x_m.empty() && mu.size() == x_m.size(), "path friction: expected one coefficient per position");
    require(std::is_sorted(x_m.begin(), x_m.end()), "path friction: positions must increase");
    const double g = transverse_geometry(m, type).path_length_m();
    for (const auto& planet : type == DoubleHelicalMesh::SunPlanet ? m.sun_friction : m.ring_friction)
        for (auto* f : planet) {
            std::vector<double> table(f->bins());
            for (int i = 0; i < f->bins(); ++i)
                table[i] = std::clamp(interpolate(x_m, mu, (i + 0.5) * g / f->bins()), 0.0, 0.999);
            f->set_coefficients(std::move(table));
        }
}

void set_path_deviation(const DoubleHelicalPlanetaryModel& m, DoubleHelicalMesh type, const std::vector<double>& x_m,
                        const std::vector<double>& e_m) {
    for (auto* mesh : meshes_of(m, type)) mesh->set_profile_deviation(x_m, e_m);
}

std::unique_ptr<tribology::ContactModel> double_helical_analytical_contact(const DoubleHelicalCase& c, double sigma_m) {
    tribology::Roughness r = c.roughness;
    if (sigma_m > 0) r.sigma_m = sigma_m;
    return std::make_unique<hypoid::AnalyticalPointContact>(
        hypoid::PointContactModel(c.lubricant, c.solid, c.solid, r, c.tribology.thermal));
}

}  // namespace tribodyn::studies

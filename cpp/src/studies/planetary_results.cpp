#include "tribodyn/studies/planetary_results.hpp"

#include <algorithm>
#include <stdexcept>
#include <tuple>

#include "tribodyn/errors.hpp"

namespace tribodyn::studies {

ResultSet planetary_hev_point_results(const PlanetaryPointResult& r) {
    using R = PlanetaryPointResult;
    const std::size_t ns = std::size_t(r.time_s.size());
    ResultSet s;
    s.dimension("mesh", recorded_meshes.size());
    s.dimension("sample", ns);
    s.add_strings("mesh", "mesh", {recorded_meshes.begin(), recorded_meshes.end()});
    s.add("time", {"sample"}, {r.time_s.data(), r.time_s.data() + ns}, "s", "time since start of the run");
    auto rows = [](const Eigen::MatrixXd& m) {  // Eigen is column-major; the layout is (mesh, sample)
        std::vector<double> d;
        d.reserve(std::size_t(m.size()));
        for (Eigen::Index i = 0; i < m.rows(); ++i)
            for (Eigen::Index j = 0; j < m.cols(); ++j) d.push_back(m(i, j));
        return d;
    };
    const std::tuple<const char*, const Eigen::MatrixXd R::*, const char*, const char*> histories[] = {
        {"dte", &R::dte_m, "m", "dynamic transmission error (+ = loaded flank)"},
        {"mesh_force", &R::force_N, "N", "mesh contact force"},
        {"film_thickness", &R::film_m, "m", "lowest central film of the pairs in contact"},
        {"lambda_ratio", &R::lambda, "1", "film / composite roughness"},
        {"power_loss", &R::power_loss_W, "W", "friction power loss of the mesh"},
    };
    for (const auto& [name, m, units, ln] : histories) s.add(name, {"mesh", "sample"}, rows(r.*m), units, ln);
    const std::tuple<const char*, const std::array<double, 2> R::*, const char*, const char*> per_mesh[] = {
        {"dte_max", &R::dte_max_m, "m", "maximum DTE over the record (integrator dense output)"},
        {"dte_min", &R::dte_min_m, "m", "minimum DTE over the record (integrator dense output)"},
        {"film_min", &R::film_min_m, "m", "minimum central film over the record (integrator dense output)"},
        {"film_max", &R::film_max_m, "m", "maximum central film over the record (integrator dense output)"},
        {"lambda_min", &R::lambda_min, "1", "minimum lambda ratio over the record (integrator dense output)"},
        {"mesh_force_mean", &R::force_mean_N, "N", "time mean of the mesh force over the record (quadrature)"},
    };
    for (const auto& [name, a, units, ln] : per_mesh) s.add(name, {"mesh"}, {(r.*a).begin(), (r.*a).end()}, units, ln);
    const std::tuple<const char*, const std::array<bool, 2> R::*, const char*> flags[] = {
        {"separation", &R::separation, "tooth separation (DTE < 0)"},
        {"double_sided_impact", &R::double_sided_impact, "back-flank impact (DTE < -backlash)"},
    };
    for (const auto& [name, f, ln] : flags) s.add_flags(name, {"mesh"}, {(r.*f)[0], (r.*f)[1]}, ln);
    const double clamped = double(r.viscous_clamped_samples) / double(std::max<std::size_t>(1, ns));
    const std::tuple<const char*, double, const char*, const char*> scalars[] = {
        {"power_loss_total", r.power_loss_total_W, "W", "time mean of the friction power loss of all meshes (quadrature)"},
        {"power_loss_total_error", r.power_loss_error_W, "W", "quadrature error estimate of power_loss_total"},
        {"input_power", r.input_power_W, "W", "input power"},
        {"inefficiency", r.inefficiency, "1", "power loss / input power"},
        {"friction_torque", r.friction_torque_N_m, "N m", "friction torque on the ring (eq. 29)"},
        {"mesh_frequency", r.mesh_frequency_Hz, "Hz", "mesh frequency"},
        {"planet_rotation_frequency", r.planet_rotation_frequency_Hz, "Hz", "planet spin relative to the carrier"},
        {"ring_rotation_frequency", r.ring_rotation_frequency_Hz, "Hz", "ring rotation"},
        {"carrier_rotation_frequency", r.carrier_rotation_frequency_Hz, "Hz", "carrier rotation"},
        {"sun_rotation_frequency", r.sun_rotation_frequency_Hz, "Hz", "sun rotation"},
        {"friction_runs", double(r.friction_runs), "1", "integration windows: friction fixed point plus the record"},
        {"viscous_clamped_fraction", clamped, "1", "fraction of samples where Evans-Johnson was clamped at 0"},
        {"periodic_record", r.periodic_record ? 1.0 : 0.0, "1",
         "record completed by repeating a verified periodic mesh cycle (1) or integrated (0)"},
        {"integrator_steps", double(r.stats.steps), "1", "CVODE steps of the whole operating point"},
        {"rhs_evaluations", double(r.stats.rhs_evaluations), "1", "right-hand-side evaluations of the whole operating point"},
    };
    for (const auto& [name, value, units, ln] : scalars) s.add(name, {}, {value}, units, ln);
    s.attribute("mode", r.mode);
    s.attribute("vehicle_speed_m_s", r.vehicle_speed_m_s);
    return s;
}

namespace {

const ResultAttribute* find_attribute(const ResultSet& s, const std::string& name) {
    for (const auto& a : s.attributes())
        if (a.name == name) return &a;
    return nullptr;
}

// Stops a sweep assembled from points in another order or of another case (the Python front end gets
// them back from worker processes): each point names its mode and speed, and shares point 0's layout.
void check_points(const PlanetaryHevCase& c, const std::vector<ResultSet>& points) {
    const std::size_t nm = c.modes.size(), nv = c.speeds_m_s.size();
    const std::string where = "planetary_hev results: argument 'points': ";
    if (points.empty() || points.size() != nm * nv)
        throw InputError(where + "expected " + std::to_string(nm * nv) + " point results (" + std::to_string(nm) +
                         " modes x " + std::to_string(nv) + " speeds, mode-major), got " + std::to_string(points.size()));
    const ResultSet& first = points.front();
    for (std::size_t i = 0; i < points.size(); ++i) {
        const ResultSet& p = points[i];
        const ResultAttribute* mode = find_attribute(p, "mode");
        const ResultAttribute* speed = find_attribute(p, "vehicle_speed_m_s");
        if (!mode || !speed || mode->text != c.modes[i / nv] || speed->number != c.speeds_m_s[i % nv])
            throw InputError(where + "point " + std::to_string(i) + " is not " + c.modes[i / nv] + " at " +
                             std::to_string(c.speeds_m_s[i % nv]) + " m/s (expected mode-major order)");
        bool same = p.dimensions() == first.dimensions() && p.arrays().size() == first.arrays().size();
        for (std::size_t k = 0; same && k < p.arrays().size(); ++k) {
            const ResultArray &a = p.arrays()[k], &b = first.arrays()[k];
            same = a.name == b.name && a.dims == b.dims && a.type == b.type;
        }
        if (!same) throw InputError(where + "point " + std::to_string(i) + " has another layout than point 0");
    }
}

}  // namespace

ResultSet planetary_hev_results(const PlanetaryHevCase& c, const std::vector<ResultSet>& points,
                                const std::string& producer) {
    check_points(c, points);
    const ResultSet& first = points.front();
    ResultSet s;
    s.dimension("mode", c.modes.size());
    s.dimension("vehicle_speed", c.speeds_m_s.size());
    for (const auto& [name, size] : first.dimensions()) s.dimension(name, size);
    s.add_strings("mode", "mode", c.modes);
    s.add("vehicle_speed", {"vehicle_speed"}, c.speeds_m_s, "m/s", "vehicle speed");
    for (std::size_t k = 0; k < first.arrays().size(); ++k) {
        const ResultArray& a = first.arrays()[k];
        if (a.dims.size() == 1 && a.dims[0] == a.name) {  // a coordinate of a point dimension: the same everywhere
            if (a.type != ArrayType::String) throw std::logic_error("planetary point coordinate '" + a.name + "' is not text");
            s.add_strings(a.name, a.name, a.strings);
            continue;
        }
        std::vector<std::string> dims = {"mode", "vehicle_speed"};
        dims.insert(dims.end(), a.dims.begin(), a.dims.end());
        std::vector<double> values;
        std::vector<long long> integers;
        values.reserve(points.size() * a.values.size());
        integers.reserve(points.size() * a.integers.size());
        for (const auto& p : points) {
            const ResultArray& b = p.arrays()[k];
            values.insert(values.end(), b.values.begin(), b.values.end());
            integers.insert(integers.end(), b.integers.begin(), b.integers.end());
        }
        if (a.type == ArrayType::Double) s.add(a.name, dims, std::move(values), a.units, a.long_name);
        else if (a.type == ArrayType::Int64) s.add_integers(a.name, dims, std::move(integers), a.units, a.long_name);
        else if (a.type == ArrayType::Bool) s.add_flags(a.name, dims, std::move(integers), a.long_name);
        else throw std::logic_error("planetary point variable '" + a.name + "': text is only allowed as a coordinate");
    }
    s.attribute("backlash", c.design.backlash_m);
    // Extremes and means are taken from the integration (dense output, quadrature), not from the samples;
    // these are the relative tolerances they are verified to (tests/python/test_planetary_converged.py).
    s.attribute("extremes_tolerance", planetary_extremes_tolerance);
    s.attribute("means_tolerance", planetary_means_tolerance);
    s.attribute("continuation", c.continuation);
    add_case_attributes(s, "planetary_hev", c.title, c.text, c.source_name, producer);
    return s;
}

}  // namespace tribodyn::studies

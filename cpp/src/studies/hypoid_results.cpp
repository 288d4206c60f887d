#include "tribodyn/studies/hypoid_results.hpp"


namespace tribodyn::studies {

ResultSet hypoid_result_set(const HypoidCase& c, const HypoidResult& r, const std::string& producer) {
    const long long ns = r.time_s.size(), npair = r.pair_load_N.cols();
    ResultSet s;
    s.dimension("time", size_t(ns));
    s.dimension("dof", 6);
    s.dimension("pair", size_t(npair));
    auto vec = [](const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); };
    auto rows = [](const Eigen::MatrixXd& m) {  // Eigen is column-major; the file is (time, column)
        std::vector<double> d;
        d.reserve(size_t(m.size()));
        for (Eigen::Index i = 0; i < m.rows(); ++i)
            for (Eigen::Index j = 0; j < m.cols(); ++j) d.push_back(m(i, j));
        return d;
    };
    s.add("time", {"time"}, vec(r.time_s), "s", "");
    s.add_strings("dof", "dof", {"pinion_x", "pinion_y", "pinion_z", "gear_x", "gear_y", "gear_z"});
    std::vector<long long> pairs;
    for (long long k = 0; k < npair; ++k) pairs.push_back(k);
    s.add_integers("pair", {"pair"}, pairs, "", "");
    const std::tuple<const char*, const Eigen::VectorXd*, const char*, const char*> series[] = {
        {"pinion_speed", &r.pinion_speed_rad_s, "rad/s", "pinion speed"},
        {"vehicle_speed", &r.vehicle_speed_m_s, "m/s", "vehicle speed"},
        {"engine_torque", &r.engine_torque_N_m, "N m", "engine torque on the pinion"},
        {"mesh_phase", &r.mesh_phase, "cycles", "mesh phase"},
        {"dte", &r.dte_m, "m", "dynamic transmission error along the line of action"},
        {"mesh_force", &r.mesh_force_N, "N", "total mesh force (drive flank positive)"},
        {"mesh_stiffness", &r.mesh_stiffness_N_m, "N/m", "mesh stiffness"},
        {"total_power_loss", &r.total_power_loss_W, "W", "flank friction power loss, all pairs"},
        {"input_power", &r.input_power_W, "W", "engine power at the pinion"},
        {"efficiency", &r.efficiency, "1", "mesh efficiency 1 - loss / input"},
    };
    for (const auto& [name, v, units, ln] : series) s.add(name, {"time"}, vec(*v), units, ln);
    const std::tuple<const char*, const char*, const Eigen::MatrixXd*, const char*, const char*> tables[] = {
        {"displacement", "dof", &r.displacement_m, "m", "lateral displacement (global frame: gear axis z, pinion axis x)"},
        {"bearing_force", "dof", &r.bearing_force_N, "N", "force transmitted to the housing (eq. 15)"},
        {"pair_load", "pair", &r.pair_load_N, "N", "tooth pair load"},
        {"film_central", "pair", &r.film_central_m, "m", "central film thickness (Chittenden; x Gupta inlet thermal factor if enabled)"},
        {"film_minimum", "pair", &r.film_minimum_m, "m", "minimum film thickness (Chittenden; x Gupta inlet thermal factor if enabled)"},
        {"lambda_ratio", "pair", &r.lambda, "1", "central film / composite roughness"},
        {"friction", "pair", &r.friction_N, "N", "flank friction force along the sliding direction (viscous + boundary)"},
        {"power_loss", "pair", &r.power_loss_W, "W", "friction power loss per pair"},
    };
    for (const auto& [name, dim, m, units, ln] : tables) s.add(name, {"time", dim}, rows(*m), units, ln);
    add_case_attributes(s, "hypoid", c.title, c.text, c.source_name, producer);
    s.attribute("model_type", c.design.torsional_only ? "torsional" : "complete");
    s.attribute("backlash_m", c.design.backlash_m);
    s.attribute("mesh_order", r.mesh_order);
    s.attribute("engine_speed_per_pinion", r.engine_speed_per_pinion);
    s.attribute("mesh_interpolation", hypoid::pair_interpolation_name(c.pair_interpolation));
    s.attribute_integer("teeth_separated", r.teeth_separated ? 1 : 0);
    s.attribute_integer("back_flank_contact", r.back_flank_contact ? 1 : 0);
    s.attribute_integer("integrator_steps", (long long)r.stats.steps);
    s.attribute_integer("rhs_evaluations", (long long)r.stats.rhs_evaluations);
    s.attribute("wall_time_s", r.wall_time_s);
    s.attribute("comment", "mesh data: representative (scripts/make_hypoid_mesh_data.py), not measured");
    // The data file the case read (its tooth-contact data), named as a Python case's DATA file: a result can
    // be traced to (and rerun with) the data it used.
    s.attribute("case_data_source", c.mesh_data_path);
    s.attribute("case_data", c.mesh_data_text);
    return s;
}

}  // namespace tribodyn::studies

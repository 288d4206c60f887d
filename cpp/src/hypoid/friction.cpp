#include "tribodyn/hypoid/friction.hpp"

#include <algorithm>
#include <cmath>

#include "tribodyn/errors.hpp"

namespace tribodyn::hypoid {

namespace {
PointContactInput input(const PairState& p, double load, double wp, double sliding_speed) {
    return {load,
            p.radius_x_m,
            p.radius_y_m,
            p.entrainment_angle_rad,
            p.rolling_speed_per_rad_m * std::abs(wp),
            std::abs(sliding_speed)};
}

/// v_s = R_fp w_p - R_fg w_g + t . (u_p' - u_g') at the total (nominal + perturbation) velocities.
double kinematic_sliding_speed(const PairState& p, const std::array<int, 8>& d, const Eigen::VectorXd& v,
                               double wp, double wg) {
    const Eigen::Vector3d du(v[d[1]] - v[d[5]], v[d[2]] - v[d[6]], v[d[3]] - v[d[7]]);
    return p.pinion_friction_arm_m * wp - p.gear_friction_arm_m * wg + p.sliding_direction.dot(du);
}
}  // namespace

std::vector<PairContact> evaluate_pairs(const HypoidMesh& mesh, const PointContactModel& model,
                                        const NominalMotion& motion, double t, const Eigen::VectorXd& q,
                                        const Eigen::VectorXd& v) {
    const HypoidMeshState s = mesh.state(t, q, v);
    const auto& d = mesh.dofs();
    const MeshData& data = mesh.data();
    const double wp = motion.speed(t) + v[d[0]], wg = motion.speed(t) / data.ratio() + v[d[4]];
    std::vector<PairContact> out(data.max_pairs());
    std::vector<PairState> pairs(data.max_pairs());
    data.pairs(s.phase, pairs.data());
    for (int j = 0; j < data.max_pairs(); ++j) {
        PairContact& c = out[j];
        c.pair = pairs[j];
        c.load_N = c.pair.load_share * std::max(s.force_N, 0.0);
        if (c.load_N <= 0) continue;
        c.sliding_speed_m_s = kinematic_sliding_speed(c.pair, d, v, wp, wg);
        c.contact = model.evaluate(input(c.pair, c.load_N, wp, c.sliding_speed_m_s));
    }
    return out;
}

double quasi_static_efficiency(const MeshData& data, const PointContactModel& model, double F, double wp) {
    require(F > 0 && wp > 0, "quasi_static_efficiency: force and pinion speed expected > 0");
    const int n = 64;
    double loss = 0.0, power = 0.0;
    for (int i = 0; i < n; ++i) {
        const double s = (i + 0.5) / n;
        for (int j = 0; j < data.max_pairs(); ++j) {
            const PairState p = data.pair(s, j);
            const double vs = p.sliding_speed_per_rad_m * wp;  // rigid kinematics
            if (p.load_share > 0) loss += model.evaluate(input(p, p.load_share * F, wp, vs)).power_loss_W;
        }
        power += F * data.at(s).pinion_arm_m * wp;
    }
    return 1.0 - loss / power;
}

FlankFriction::FlankFriction(std::string name, const HypoidMesh* mesh, PointContactModel model,
                             std::shared_ptr<const NominalMotion> motion, bool declare_discontinuities)
    : Element(std::move(name)), mesh_(mesh), model_(std::move(model)), motion_(std::move(motion)),
      declare_(declare_discontinuities) {
    require(mesh_ != nullptr && motion_ != nullptr, this->name() + ": mesh and nominal motion expected");
}

double FlankFriction::tooth_engagement(double s, int k) const {
    const int P = mesh_->data().max_pairs();
    const double n = std::floor(s);
    const double r = std::fmod(std::fmod(n - k, double(P)) + P, double(P));  // n - entry, in [0, P)
    return s - (n - r);
}

int FlankFriction::n_roots() const { return declare_ ? mesh_->data().max_pairs() : 0; }

void FlankFriction::roots(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v, double* g) const {
    if (!declare_) return;
    const double s = mesh_->phase(t, q);
    const MeshData& data = mesh_->data();
    const auto& d = mesh_->dofs();
    const double wp = motion_->speed(t) + v[d[0]], wg = motion_->speed(t) / data.ratio() + v[d[4]];
    const int P = data.max_pairs();
    const double eps = data.contact_ratio();
    // sliding speed at engagement u, just inside [0, eps] where the sliding direction is defined
    auto vs = [&](double u) {
        u = std::clamp(u, 1e-9, eps - 1e-9);
        const int j = std::min(int(std::floor(u)), P - 1);
        return kinematic_sliding_speed(data.pair(u - j, j), d, v, wp, wg);
    };
    for (int k = 0; k < P; ++k) {
        const double u = tooth_engagement(s, k);
        if (u <= eps) {
            g[k] = vs(u);
        } else {  // idle: blend from the exit value to the next entry's, continuous (unloaded: no force)
            const double w = (u - eps) / (P - eps);
            g[k] = (1 - w) * vs(eps) + w * vs(0.0);
        }
    }
}

void FlankFriction::add_forces(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                               Eigen::VectorXd& f) const {
    const auto& d = mesh_->dofs();
    for (const PairContact& c : evaluate_pairs(*mesh_, model_, *motion_, t, q, v)) {
        if (c.load_N <= 0) continue;
        // the force opposes the pinion's sliding: f sign(v_s) along t
        const double fs = c.sliding_speed_m_s < 0 ? -c.contact.friction_N : c.contact.friction_N;
        const Eigen::Vector3d& tj = c.pair.sliding_direction;
        f[d[0]] -= fs * c.pair.pinion_friction_arm_m;
        f[d[4]] += fs * c.pair.gear_friction_arm_m;
        for (int k = 0; k < 3; ++k) {
            f[d[1 + k]] -= fs * tj[k];
            f[d[5 + k]] += fs * tj[k];
        }
    }
}

}  // namespace tribodyn::hypoid

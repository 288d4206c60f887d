#include "tribodyn/dynamics/spatial_mesh_friction.hpp"

#include <algorithm>
#include <cmath>

#include "tribodyn/errors.hpp"

namespace tribodyn::dynamics {

SpatialMeshFriction::SpatialMeshFriction(std::string name, const GearMesh& mesh, const geometry::SpurMesh& tr,
                                         const MeshFrame& fr, const SpatialDofs& b1, const SpatialDofs& b2,
                                         double w1, double w2, int bins)
    : ToothFriction(std::move(name), tr.path_length_m(), bins), mesh_(mesh), x_pitch_(tr.pitch_point_m()),
      g_(tr.path_length_m()), b1_(b1), b2_(b2), w1_(w1), w2_(w2) {
    const ContactLines* lines = mesh.path();
    require(lines != nullptr, this->name() + ": the mesh has no path of contact (GearMesh::set_path)");
    require(std::abs(lines->path_length_m() - g_) <= 1e-9 * g_,
            this->name() + ": the mesh's path length differs from the transverse geometry's");
    const Eigen::Vector3d ez(0, 0, 1), t = fr.profile_tangent;
    const auto point = [&](double x) { return fr.point_m(x - x_pitch_); };
    const auto slide = [&](double x) {
        const Eigen::Vector3d p = point(x);
        return (w1 * ez.cross(p) - w2 * ez.cross(p - fr.centre_2_m)).dot(t);
    };
    s0_ = slide(0.0);
    s1_ = (slide(g_) - s0_) / g_;
    p0_ = contact_projection(b1, point(0.0), b2, point(0.0) - fr.centre_2_m, t);
    pg_ = contact_projection(b1, point(g_), b2, point(g_) - fr.centre_2_m, t);
    if (lines->spur_limit())
        breaks_ = cycle_fractions_at(lines->base_pitch_m(), {0.0, x_pitch_, g_});
    coefficients_changed();
}

namespace {
// Two-point Gauss on [a, b] of mu(x) and x mu(x), mu linear through (x0, m0) and (x1, m1): exact.
void gauss(double a, double b, double x0, double m0, double x1, double m1, double& i0, double& i1) {
    const double h = 0.5 * (b - a), c = 0.5 * (a + b), r = 1.0 / std::sqrt(3.0);
    i0 = i1 = 0.0;
    for (double u : {-r, r}) {
        const double x = c + u * h, mu = m0 + (m1 - m0) * (x - x0) / (x1 - x0);
        i0 += mu * h;
        i1 += x * mu * h;
    }
}
}  // namespace

void SpatialMeshFriction::coefficients_changed() {
    knot_x_ = {0.0};
    for (int k = 0; k < bins(); ++k)
        if (mu_.centre_m(k) > 0.0 && mu_.centre_m(k) < g_) knot_x_.push_back(mu_.centre_m(k));
    if (x_pitch_ > 0.0 && x_pitch_ < g_) knot_x_.push_back(x_pitch_);
    knot_x_.push_back(g_);
    std::sort(knot_x_.begin(), knot_x_.end());
    knot_x_.erase(std::unique(knot_x_.begin(), knot_x_.end()), knot_x_.end());
    const size_t n = knot_x_.size();
    knot_mu_.resize(n);
    knot_g0_.assign(n, 0.0);
    knot_g1_.assign(n, 0.0);
    piece_sign_.assign(n - 1, 0.0);
    for (size_t k = 0; k < n; ++k) knot_mu_[k] = coefficient_at(knot_x_[k]);
    frictionless_ = std::all_of(knot_mu_.begin(), knot_mu_.end(), [](double m) { return m == 0.0; });
    for (size_t k = 0; k + 1 < n; ++k) {
        piece_sign_[k] = sliding_sign(sliding_speed_m_s(0.5 * (knot_x_[k] + knot_x_[k + 1])));
        double i0, i1;
        gauss(knot_x_[k], knot_x_[k + 1], knot_x_[k], knot_mu_[k], knot_x_[k + 1], knot_mu_[k + 1], i0, i1);
        knot_g0_[k + 1] = knot_g0_[k] + piece_sign_[k] * i0;
        knot_g1_[k + 1] = knot_g1_[k] + piece_sign_[k] * i1;
    }
}

void SpatialMeshFriction::cumulative(double x, double& g0, double& g1) const {
    x = std::clamp(x, 0.0, g_);
    const size_t n = knot_x_.size();
    size_t k = static_cast<size_t>(std::upper_bound(knot_x_.begin(), knot_x_.end(), x) - knot_x_.begin());
    k = std::min(k == 0 ? 0 : k - 1, n - 2);
    double i0, i1;
    gauss(knot_x_[k], x, knot_x_[k], knot_mu_[k], knot_x_[k + 1], knot_mu_[k + 1], i0, i1);
    g0 = knot_g0_[k] + piece_sign_[k] * i0;
    g1 = knot_g1_[k] + piece_sign_[k] * i1;
}

double SpatialMeshFriction::next_breakpoint(double t) const {
    return next_cycle_fraction_time(t, mesh_.cycle(t), mesh_.mesh_frequency_Hz(), breaks_);
}

void SpatialMeshFriction::add_forces(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                     Eigen::VectorXd& f) const {
    if (frictionless_) return;  // m0 = m1 = 0 below: the force would add exactly zero
    MeshTimeState ts;  // the mesh's lines in contact at t (GearMesh keeps them from its own force)
    const MeshState st = mesh_.state(t, q, v, ts);
    if (st.force_N == 0.0) return;
    const ContactLines& lines = *mesh_.path();
    const ContactLineSegment* seg = ts.segments;
    const int n = ts.segment_count;
    // m0 = int g dx, m1 = int x g dx with g(x) = mu(x) sgn(s(x)) over the lines (sums over pairs in the spur
    // limit); w the total weight (covered path length, or the number of pairs).
    double m0 = 0.0, m1 = 0.0, w = 0.0;
    for (int i = 0; i < n; ++i) {
        const double a = seg[i].begin_m, b = seg[i].end_m;
        if (lines.spur_limit()) {
            const double gb = coefficient_at(b) * sliding_sign(sliding_speed_m_s(b));
            m0 += gb;
            m1 += b * gb;
            w += 1.0;
            continue;
        }
        double a0, a1, b0, b1;
        cumulative(a, a0, a1);
        cumulative(b, b0, b1);
        m0 += b0 - a0;
        m1 += b1 - a1;
        w += b - a;
    }
    if (w == 0.0) return;
    // Generalized force int G(x) c(x) dx with G = -|F| g / w and c(x) = c0 (1 - x/g) + c_g x/g; apply(-G).
    const double scale = std::abs(st.force_N) / w;
    p0_.apply(scale * (m0 - m1 / g_), f);
    pg_.apply(scale * m1 / g_, f);
}

double SpatialMeshFriction::nominal_power(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v) const {
    Eigen::VectorXd f = Eigen::VectorXd::Zero(q.size()), w = Eigen::VectorXd::Zero(q.size());
    add_forces(t, q, v, f);
    // The nominal motion: each body spins about its own axis (translations of the centres are zero).
    if (b1_[5] >= 0) w[b1_[5]] += w1_;
    if (b2_[5] >= 0) w[b2_[5]] += w2_;
    return f.dot(w);
}

std::vector<OutputSpec> SpatialMeshFriction::output_spec() const {
    return {{"power", "W", "friction power at the nominal sliding speeds (negative: dissipated)"}};
}

void SpatialMeshFriction::outputs(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v, double* out) const {
    out[0] = nominal_power(t, q, v);
}

}  // namespace tribodyn::dynamics

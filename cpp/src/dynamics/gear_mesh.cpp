#include "tribodyn/dynamics/gear_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tribodyn/errors.hpp"

namespace tribodyn::dynamics {

GearMesh::GearMesh(std::string name, Projection p, MeshStiffness k, MeshDamping d, double fm,
                   double phase, double backlash, int sign, std::vector<Harmonic> e)
    : Element(std::move(name)), p_(std::move(p)), stiffness_(std::move(k)), damping_(d), fm_(fm),
      phase_(phase), backlash_(backlash), sign_(sign), e_(std::move(e)), jumps_(stiffness_.jumps()) {
    require(fm > 0, this->name() + ": mesh frequency expected > 0 Hz");
    require(backlash >= 0, this->name() + ": backlash expected >= 0 m");
    require(sign == 1 || sign == -1, this->name() + ": flank sign expected +1 or -1");
    if (d.kind == MeshDamping::Kind::Ratio)
        require(d.equivalent_mass_kg > 0 && d.ratio >= 0,
                this->name() + ": damping ratio needs ratio >= 0 and an equivalent mass > 0");
    const double eps = stiffness_.contact_ratio();
    if (eps > 0 && eps < 10) pairs_ = ContactLines::spur(1.0, eps, 1.0);
}

double GearMesh::damping(double k) const {
    if (damping_.kind == MeshDamping::Kind::StiffnessProportional) return damping_.coefficient * k / fm_;
    return 2.0 * damping_.ratio * std::sqrt(stiffness_.mean() * damping_.equivalent_mass_kg);
}

void MeshTimeState::copy_from(const MeshTimeState& o) {
    t = o.t;
    cycle = o.cycle;
    static_error_m = o.static_error_m;
    static_error_rate_m_s = o.static_error_rate_m_s;
    stiffness_N_m = o.stiffness_N_m;
    damping_N_s_m = o.damping_N_s_m;
    segment_count = o.segment_count;
    std::copy(o.segments, o.segments + o.segment_count, segments);
}

namespace {
// harmonics_value and harmonics_rate at once: one sincos per harmonic, the same expressions and sums.
void harmonics_value_and_rate(const std::vector<Harmonic>& h, double t, double& value, double& rate) {
    value = rate = 0.0;
    for (const auto& k : h) {
        double s, c;
        sincos(2 * M_PI * k.frequency_Hz * t + k.phase_rad, &s, &c);
        value += k.amplitude * s;
        rate += k.amplitude * 2 * M_PI * k.frequency_Hz * c;
    }
}
}  // namespace

void GearMesh::compute_time_state(double t, MeshTimeState& ts) const {
    ts.t = t;
    ts.cycle = cycle(t);
    const ContactLines* lines = path();
    ts.segment_count = lines ? lines->segments(ts.cycle, ts.segments, MeshTimeState::capacity) : 0;
    double e = 0.0, slope = 0.0;
    if (!profile_.empty()) profile_.effective(*lines, ts.segments, ts.segment_count, e, slope);
    // The same sums as static_error_m / static_error_rate_m_s.
    double h, hr;
    harmonics_value_and_rate(e_, t, h, hr);
    ts.static_error_m = profile_.empty() ? h : h + e;
    ts.static_error_rate_m_s = profile_.empty() ? hr : hr + fm_ * slope;
    ts.stiffness_N_m = stiffness_.at(ts.cycle);
    ts.damping_N_s_m = damping(ts.stiffness_N_m);
}

void GearMesh::time_state(double t, MeshTimeState& out) const {
    // One thread at a time uses the kept copy; another one meanwhile computes its own (never waits).
    if (!cache_.busy.exchange(true, std::memory_order_acquire)) {
        if (cache_.value.t == t) {
            out.copy_from(cache_.value);
            cache_.busy.store(false, std::memory_order_release);
            return;
        }
        compute_time_state(t, out);
        cache_.value.copy_from(out);
        cache_.busy.store(false, std::memory_order_release);
        return;
    }
    compute_time_state(t, out);
}

MeshState GearMesh::state(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v) const {
    MeshTimeState ts;
    return state(t, q, v, ts);
}

MeshState GearMesh::state(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v, MeshTimeState& ts) const {
    time_state(t, ts);
    MeshState s{};
    s.cycle = ts.cycle;
    s.dte_m = sign_ * p_.value(q) - ts.static_error_m;
    s.dte_rate_m_s = sign_ * p_.value(v) - ts.static_error_rate_m_s;
    s.stiffness_N_m = ts.stiffness_N_m;
    s.damping_N_s_m = ts.damping_N_s_m;
    if (s.dte_m > 0)
        s.force_N = s.stiffness_N_m * s.dte_m + s.damping_N_s_m * s.dte_rate_m_s;
    else if (s.dte_m < -backlash_)
        s.force_N = s.stiffness_N_m * (s.dte_m + backlash_) + s.damping_N_s_m * s.dte_rate_m_s;
    else
        s.force_N = 0.0;
    return s;
}

void GearMesh::add_forces(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                          Eigen::VectorXd& f) const {
    const MeshState s = state(t, q, v);
    if (s.force_N != 0.0) p_.apply(sign_ * s.force_N, f);
}

void GearMesh::add_linear(Eigen::MatrixXd& K, Eigen::MatrixXd& C) const {
    // Linearised about a loaded drive-flank contact with the cycle-mean stiffness.
    p_.add_outer(stiffness_.mean(), K);
    p_.add_outer(damping(stiffness_.mean()), C);
}

std::vector<OutputSpec> GearMesh::output_spec() const {
    std::vector<OutputSpec> spec = {{"force", "N", "contact force, positive on the drive flank, negative on the back flank"},
            {"dte", "m", "dynamic transmission error along the line of action (positive: drive flank loaded)"},
            {"dte_rate", "m/s", "time derivative of the DTE"},
            {"stiffness", "N/m", "mesh stiffness at this instant (all pairs in contact)"},
            {"cycle", "1", "mesh cycles since the phase origin"}};
    spec.push_back({"loaded_pairs", "1", "tooth pairs in the zone of contact while the flanks touch (0: teeth apart)"});
    if (const ContactLines* lines = path())
        for (int k = 0; k < lines->line_slots(); ++k)
            spec.push_back({"pair_position_" + std::to_string(k), "m",
                            "position of tooth pair " + std::to_string(k) +
                                " on the path of contact from its start (NaN: not in the zone)"});
    return spec;
}

void GearMesh::outputs(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v, double* out) const {
    const MeshState s = state(t, q, v);
    out[0] = s.force_N;
    out[1] = s.dte_m;
    out[2] = s.dte_rate_m_s;
    out[3] = s.stiffness_N_m;
    out[4] = s.cycle;
    const bool touching = s.dte_m > 0 || s.dte_m < -backlash_;
    const ContactLines* lines = path();
    const ContactLines* counted = lines ? lines : (pairs_ ? &*pairs_ : nullptr);
    ContactLineSegment seg[64];
    out[5] = !counted ? std::numeric_limits<double>::quiet_NaN() : touching ? counted->segments(s.cycle, seg, 64) : 0.0;
    if (!lines) return;
    for (int k = 0; k < lines->line_slots(); ++k) {
        ContactLineSegment line{};
        out[6 + k] = lines->line(s.cycle, k, line) ? 0.5 * (line.begin_m + line.end_m)
                                                   : std::numeric_limits<double>::quiet_NaN();
    }
}

void GearMesh::roots(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& /*v*/, double* g) const {
    MeshTimeState ts;
    time_state(t, ts);
    const double dte = sign_ * p_.value(q) - ts.static_error_m;
    g[0] = dte;              // leaving / re-entering the drive flank
    g[1] = dte + backlash_;  // reaching the back flank
}

double next_cycle_fraction_time(double t, double c, double fm, const std::vector<double>& fractions) {
    const double tiny = 1e-9;  // in cycles: a crossing just passed is not reported again
    double best = std::numeric_limits<double>::infinity();
    for (double j : fractions) {
        double cb = std::floor(c - j) + 1.0 + j;
        if (cb - c < tiny) cb += 1.0;
        best = std::min(best, t + (cb - c) / fm);
    }
    return best;
}

void GearMesh::set_path(const ContactLines& path) {
    require(stiffness_.contact_lines() == nullptr, name() + ": the stiffness model already defines the contact lines");
    path_ = path;
}

const ContactLines* GearMesh::path() const {
    if (const ContactLines* l = stiffness_.contact_lines()) return l;
    return path_ ? &*path_ : nullptr;
}

void GearMesh::set_profile_deviation(std::vector<double> x_m, std::vector<double> e_m) {
    require(x_m.empty() || path() != nullptr, name() + ": set_profile_deviation needs the path of contact (set_path)");
    try {
        profile_ = ProfileDeviation(std::move(x_m), std::move(e_m));
        cache_.clear();
    } catch (const InputError& e) {
        throw InputError(name() + ": " + e.what());
    }
}

double GearMesh::static_error_m(double t) const {
    const double e = harmonics_value(e_, t);
    return profile_.empty() ? e : e + profile_.effective_m(*path(), cycle(t));
}

double GearMesh::static_error_rate_m_s(double t) const {
    const double r = harmonics_rate(e_, t);
    return profile_.empty() ? r : r + fm_ * profile_.effective_slope_m(*path(), cycle(t));
}

void GearMesh::set_breakpoints_at_kinks(bool on) {
    jumps_ = stiffness_.jumps();
    if (on)
        for (double k : stiffness_.kinks()) jumps_.push_back(k);
}

double GearMesh::next_breakpoint(double t) const { return next_cycle_fraction_time(t, cycle(t), fm_, jumps_); }

}  // namespace tribodyn::dynamics

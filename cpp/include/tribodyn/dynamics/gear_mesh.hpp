#pragma once
// Gear mesh element: deflection along the line of action from a DOF projection, time-varying mesh
// stiffness, damping, backlash dead zone on both flanks, static transmission error and mesh phase.
#include <atomic>
#include <limits>
#include <optional>
#include <vector>

#include "tribodyn/dynamics/element.hpp"
#include "tribodyn/dynamics/mesh_stiffness.hpp"
#include "tribodyn/dynamics/profile_deviation.hpp"

namespace tribodyn::dynamics {

struct MeshDamping {
    enum class Kind { StiffnessProportional, Ratio } kind = Kind::StiffnessProportional;
    /// StiffnessProportional (planetary paper eq. 8): c(t) = coefficient * k(t) / f_mesh.
    double coefficient = 0.009;
    /// Ratio: c = 2 zeta sqrt(k_mean m_eq), m_eq the equivalent mass along the line of action.
    double ratio = 0.05;
    double equivalent_mass_kg = 0.0;
};

struct MeshState {
    double cycle;        ///< mesh cycles since the phase origin (fraction = position in the cycle)
    double dte_m;        ///< dynamic transmission error, positive on the loaded (drive) flank
    double dte_rate_m_s;
    double stiffness_N_m;
    double damping_N_s_m;
    double force_N;      ///< contact force, positive on the drive flank, negative on the back flank
};

/// The part of a mesh's state that depends on time alone: the cycle, the static transmission error and its
/// rate, the stiffness and damping, and the lines in contact (path segments at the cycle; none without a
/// path). The right-hand side needs it several times at one t (the mesh, its friction element, the root
/// functions), so GearMesh keeps the last one (GearMesh::time_state).
struct MeshTimeState {
    static constexpr int capacity = 64;  ///< segments kept (ContactLines::max_lines() <= 61)
    double t = std::numeric_limits<double>::quiet_NaN();
    double cycle = 0, static_error_m = 0, static_error_rate_m_s = 0, stiffness_N_m = 0, damping_N_s_m = 0;
    int segment_count = 0;
    ContactLineSegment segments[capacity];
    void copy_from(const MeshTimeState& o);  ///< the used segments only
};

/// Smallest time t_b > t at which the mesh cycle c(t) = cycle_at_t + f_mesh (t_b - t) reaches n + j for an
/// integer n and some j in `fractions` (cycle fractions in [0, 1)); infinity if `fractions` is empty.
/// A crossing within 1e-9 cycles after t counts as just passed and is not reported again.
double next_cycle_fraction_time(double t, double cycle_at_t, double mesh_frequency_Hz,
                                const std::vector<double>& fractions);

class GearMesh : public Element {
public:
    /// projection: geometric deflection delta = sum c_j q_j; flank_sign (+1/-1) orients it so that
    /// DTE = flank_sign * delta - e(t) is positive when the loaded flank is compressed; e(t) is the
    /// static transmission error along the line of action (profile errors at mesh harmonics, runout
    /// and eccentricity at rotation frequencies), a sum of harmonics in time.
    /// The dead zone follows the hypoid paper's eq. 4 (the planetary paper's eq. 6 with the erratum):
    /// F = k DTE + c DTE' for DTE > 0, 0 for -B < DTE < 0, k (DTE + B) + c DTE' for DTE < -B.
    GearMesh(std::string name, Projection projection, MeshStiffness stiffness, MeshDamping damping,
             double mesh_frequency_Hz, double phase_cycles, double backlash_m, int flank_sign,
             std::vector<Harmonic> static_error_m = {});
    const char* kind() const override { return "mesh"; }

    MeshState state(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v) const;
    /// The same, from the time part `ts` (time_state(t, ts) is called first).
    MeshState state(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v, MeshTimeState& ts) const;
    /// The time-dependent part at t into `out`: the last one computed is kept and returned again for the same
    /// t (bit for bit what a new evaluation gives; cleared when the profile deviation changes). Safe from
    /// several threads: a thread that finds the copy in use computes its own.
    void time_state(double t, MeshTimeState& out) const;
    double cycle(double t) const { return phase_ + fm_ * t; }
    double mesh_frequency_Hz() const { return fm_; }
    double backlash_m() const { return backlash_; }
    const MeshStiffness& stiffness() const { return stiffness_; }
    const Projection& projection() const { return p_; }
    int flank_sign() const { return sign_; }

    /// Path geometry of the tooth pairs (profile deviation, friction elements): the stiffness's contact
    /// lines (ContactLineLength model), else the one set here, e.g. ContactLines::spur(base pitch, contact
    /// ratio, face width) for a spur mesh; nullptr if neither. set_path throws InputError when the stiffness
    /// already has contact lines.
    void set_path(const ContactLines& path);
    const ContactLines* path() const;
    /// Profile deviation e(x) over the path of contact [m, m] (profile_deviation.hpp: wear of both flanks +
    /// thermal expansion, positive = material removed). Its effective value e_eff(cycle), the
    /// stiffness-weighted mean over the pairs in contact, is a static transmission error:
    /// DTE = flank_sign delta - e(t) - e_eff. Settable between runs; empty vectors remove it. Throws
    /// InputError without a path or for a bad table.
    void set_profile_deviation(std::vector<double> x_m, std::vector<double> e_m);
    const ProfileDeviation& profile_deviation() const { return profile_; }
    /// The whole static transmission error at t (harmonics + e_eff) [m] and its time derivative [m/s].
    double static_error_m(double t) const;
    double static_error_rate_m_s(double t) const;
    /// Also restart the integrator at the slope kinks of a continuous stiffness (ContactLineLength with
    /// eps_beta > 0). Off by default: see docs/double_helical.md for the measurement.
    void set_breakpoints_at_kinks(bool on);

    void add_forces(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                    Eigen::VectorXd& f) const override;
    void add_linear(Eigen::MatrixXd& K, Eigen::MatrixXd& C) const override;
    /// force, dte, dte_rate, stiffness, cycle; loaded_pairs (tooth pairs in the zone of contact while the
    /// flanks touch, 0 while the teeth are apart; from the path, else from the stiffness's contact ratio);
    /// with a path, pair_position_<k> for k = 0 .. path()->line_slots() - 1: where pair k touches along the
    /// path of contact [m] (0 where pairs enter; a helical line's midpoint; NaN outside the zone). Slot k
    /// advances one base pitch per mesh cycle, then the next pair takes it (ContactLines::line).
    std::vector<OutputSpec> output_spec() const override;
    void outputs(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v, double* out) const override;
    int n_roots() const override { return 2; }
    void roots(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v, double* g) const override;
    double next_breakpoint(double t) const override;

private:
    double damping(double k) const;
    void compute_time_state(double t, MeshTimeState& out) const;

    // The last time state (time_state). Copying or moving a mesh starts with an empty one.
    struct TimeCache {
        TimeCache() = default;
        TimeCache(const TimeCache&) {}
        TimeCache& operator=(const TimeCache&) { clear(); return *this; }
        void clear() { value.t = std::numeric_limits<double>::quiet_NaN(); }
        std::atomic<bool> busy{false};
        MeshTimeState value;
    };

    Projection p_;
    MeshStiffness stiffness_;
    MeshDamping damping_;
    double fm_, phase_, backlash_;
    int sign_;
    std::vector<Harmonic> e_;  // static transmission error [m]
    std::vector<double> jumps_;
    std::optional<ContactLines> path_;
    std::optional<ContactLines> pairs_;  // unit-pitch spur lines of the stiffness's contact ratio (no path)
    ProfileDeviation profile_;
    mutable TimeCache cache_;
};

}  // namespace tribodyn::dynamics

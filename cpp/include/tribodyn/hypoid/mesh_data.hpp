#pragma once
// Hypoid tooth-contact (mesh) data: the quantities a tooth contact analysis provides as functions of the
// pinion roll angle, in the form the hypoid paper uses (Fourier series), read from a TOML file with
// validated ranges, periodicity and consistency. Format: docs/hypoid.md; a representative data set is
// written by scripts/make_hypoid_mesh_data.py (cases/data/hypoid_mesh_light_truck.toml).
//
// Mesh phase s = Z_p * phi_p / (2 pi) (phi_p the pinion roll angle): period 1 per mesh cycle.
// Mesh-level series: stiffness k(s) [N/m], static (unloaded) transmission error e(s) [m] along the line
// of action, the line-of-action unit vector n(s) (mesh force direction on the pinion flank, global frame),
// and the moment arms R_p(s), R_g(s) [m] of that normal about the pinion and gear axes.
// Per-pair tables over one pair's engagement u in [0, contact_ratio] (mesh cycles since it entered
// contact): load share, relative principal radii, entrainment angle, rolling and sliding speeds per
// unit pinion speed, friction moment arms, unit sliding direction (schema 2). Pair j (j = 0, 1, ...) at
// mesh phase s is at u = frac(s) + j. The tables are interpolated by monotone cubics (default) or linearly
// (pair_table.hpp).
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "tribodyn/hypoid/pair_table.hpp"

namespace tribodyn::hypoid {

/// q(s) = cos[0] + sum_{n>=1} cos[n] cos(2 pi n s) + sin[n] sin(2 pi n s); sin[0] is unused (0).
struct FourierSeries {
    std::vector<double> cos, sin;
    double value(double s) const;
    double derivative(double s) const;  ///< dq/ds (per mesh cycle)
    double mean() const { return cos.empty() ? 0.0 : cos[0]; }
};

/// Everything about one tooth pair at one instant (interpolated from the pair tables).
struct PairState {
    double engagement = 0;         ///< u [mesh cycles]
    double load_share = 0;         ///< F_i / F (paper's eq. 14)
    double radius_x_m = 0, radius_y_m = 0;
    double entrainment_angle_rad = 0;
    double rolling_speed_per_rad_m = 0, sliding_speed_per_rad_m = 0;
    /// Moments about the pinion and gear axes of the unit sliding direction at the contact point [m].
    double pinion_friction_arm_m = 0, gear_friction_arm_m = 0;
    /// Unit direction of the pinion flank's sliding velocity relative to the gear flank (global frame);
    /// zero when the pair is out of contact.
    Eigen::Vector3d sliding_direction = Eigen::Vector3d::Zero();
};

struct MeshPoint {
    double stiffness_N_m, static_error_m, static_error_rate_m;  ///< rate: de/ds
    Eigen::Vector3d direction;     ///< unit line of action (normalised here)
    double pinion_arm_m, gear_arm_m;
};

class MeshData {
public:
    /// Reads and validates; InputError "file:line: key 'k': ..." names the key, value and expectation.
    static MeshData from_file(const std::string& path,
                              PairInterpolation interpolation = PairInterpolation::MonotoneCubic);
    static MeshData from_string(const std::string& text, const std::string& source_name,
                                PairInterpolation interpolation = PairInterpolation::MonotoneCubic);

    int pinion_teeth() const { return zp_; }
    int gear_teeth() const { return zg_; }
    double ratio() const { return double(zg_) / zp_; }
    double contact_ratio() const { return eps_; }
    /// Number of pairs that may be in contact at once: ceil(contact_ratio).
    int max_pairs() const;

    MeshPoint at(double s) const;
    /// Pair j at mesh phase s (u = frac(s) + j); load_share 0 when out of contact.
    PairState pair(double s, int j) const;
    /// All max_pairs() pairs at mesh phase s into out[0 .. max_pairs() - 1]: pair(s, j) for every j, with
    /// one table search per pair (pair() repeats the searches of the others for the cubic shares' sum).
    void pairs(double s, PairState* out) const;

    const FourierSeries& stiffness() const { return k_; }
    const FourierSeries& static_error() const { return e_; }
    const FourierSeries& pinion_arm() const { return rp_; }
    const FourierSeries& gear_arm() const { return rg_; }
    /// Tabulated mesh samples (s and the named quantity), as stored in the file.
    const std::vector<double>& sample_phase() const { return samples_s_; }
    const std::vector<double>& samples(const std::string& name) const;
    const std::string& source_name() const { return source_; }
    const PairTable& pair_table() const { return table_; }

private:
    MeshData() = default;
    std::string source_;
    int zp_ = 0, zg_ = 0;
    double eps_ = 0;
    FourierSeries k_, e_, nx_, ny_, nz_, rp_, rg_;
    std::vector<double> samples_s_;
    std::vector<std::pair<std::string, std::vector<double>>> samples_;
    PairTable table_;  ///< columns in the order of PairState's fields (mesh_data.cpp kPair)
    friend struct MeshDataReader;
};

}  // namespace tribodyn::hypoid

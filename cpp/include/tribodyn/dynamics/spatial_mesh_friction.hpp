#pragma once
// Sliding friction of the tooth pairs of one (spur or helical) mesh between two bodies of up to six DOFs
// (x, y, z, theta_x, theta_y, theta_z; contact_projection.hpp), the spatial counterpart of MeshFriction.
// At path position x the flanks meet at P(x) = pitch point + (x - x_pitch) d of the MeshFrame and slide
// along the profile tangent t = ez x d (in the transverse plane, perpendicular to the line of action) at
// s(x) = [w1 ez x (P - O1) - w2 ez x (P - O2)] . t, w_i the nominal speeds relative to the frame the DOFs
// are written in (e.g. the carrier). The friction force on body 1 is -mu(x) dF sgn(s(x)) t (and its
// opposite on body 2): it opposes the sliding, so its power is -mu dF |s| (virtual work), and it changes
// sign at the pitch point where s = 0. Its generalized forces follow from contact_projection along t at
// P(x): forces and moment arms about all three axes of both bodies (torsion arms rho_i(x)). The mesh's normal
// force F is shared along the contact lines of GearMesh::path() in proportion to their length (uniform
// load per unit line length), i.e. in proportion to covered path length (spur limit: F / n per pair).
// The axial position of the contact is lumped at the bodies' reference plane, as for the normal force of
// helical_contact. mu(x) is a FrictionCoefficients table set from outside (set_coefficients).
// The force, integrated over each contact line, is continuous in time for eps_beta > 0; in the spur limit
// it jumps at the pitch crossing and at pair entry and exit, which are declared as breakpoints.
#include <vector>

#include "tribodyn/dynamics/contact_projection.hpp"
#include "tribodyn/dynamics/friction_table.hpp"
#include "tribodyn/dynamics/gear_mesh.hpp"
#include "tribodyn/geometry/involute.hpp"

namespace tribodyn::dynamics {

class SpatialMeshFriction : public ToothFriction {
public:
    /// mesh: the normal force and the contact lines (mesh.path() required); transverse: the transverse
    /// involute geometry (pitch point position on the path, its path length must equal the mesh path's);
    /// frame: the mesh's MeshFrame (positions relative to gear 1's centre); body_1, body_2: their DOFs
    /// (-1 for an omitted coordinate); w1_rel, w2_rel: nominal speeds about +z [rad/s] relative to the
    /// frame of the DOFs; bins: resolution of the coefficient table over the path.
    SpatialMeshFriction(std::string name, const GearMesh& mesh, const geometry::SpurMesh& transverse,
                        const MeshFrame& frame, const SpatialDofs& body_1, const SpatialDofs& body_2,
                        double w1_rel_rad_s, double w2_rel_rad_s, int bins = 32);

    // set_coefficients, coefficients, bins, bin_of, coefficient_at: from ToothFriction.
    /// Sliding speed s(x) of flank 1 over flank 2 along the profile tangent [m/s].
    double sliding_speed_m_s(double x_m) const { return s0_ + s1_ * x_m; }
    /// Position of the pitch point on the path [m] (s = 0 there).
    double pitch_point_m() const { return x_pitch_; }

    void add_forces(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                    Eigen::VectorXd& f) const override;
    /// Friction power [W] of the generalized forces at (t, q, v) on the nominal speeds (negative).
    double nominal_power(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v) const;
    double next_breakpoint(double t) const override;
    std::vector<OutputSpec> output_spec() const override;
    void outputs(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v, double* out) const override;

private:
    void coefficients_changed() override;
    /// int_0^x g and int_0^x xi g with g = mu sgn(s), from the cumulative table (exact for the linear pieces).
    void cumulative(double x_m, double& g0, double& g1) const;

    const GearMesh& mesh_;
    double x_pitch_, g_;
    SpatialDofs b1_, b2_;
    double w1_, w2_;
    double s0_, s1_;        // s(x) = s0 + s1 x
    Projection p0_, pg_;    // projections along t at x = 0 and x = g (linear in x in between)
    std::vector<double> breaks_;
    // Pieces between the bin centres, the pitch point and the path ends: mu linear and sgn(s) constant on each.
    std::vector<double> knot_x_, knot_mu_, knot_g0_, knot_g1_, piece_sign_;
    bool frictionless_ = true;  // mu = 0 at every knot: no force (the coupled iteration's first run)
};

}  // namespace tribodyn::dynamics

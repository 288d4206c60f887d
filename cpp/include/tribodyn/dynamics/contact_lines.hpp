#pragma once
// Contact lines of a helical (or spur) involute mesh in its plane of contact. The plane of contact is the
// rectangle [0, g] x [0, b] (g = eps_alpha p_bt the transverse path of contact, b the face width); every
// contact line crosses the face at the base helix angle beta_b, so along the path it spans
// eps_beta p_bt (eps_beta = b tan(beta_b) / p_bt, the overlap ratio). Lines follow each other one
// transverse base pitch p_bt apart and advance one pitch per mesh cycle. With s the cycle fraction, line k
// covers the path positions [(s + k - eps_beta) p_bt, (s + k) p_bt] clipped to [0, g]: s = 0 is the
// instant a new line starts entering the zone at one face edge (the spur convention of MeshStiffness).
// A line of full face width has length b / cos(beta_b), i.e. b / (cos(beta_b) eps_beta p_bt) metres of line
// per metre of path: the total length is that density times the covered path length (piecewise linear in
// s, with slope kinks where a line end crosses a zone edge). eps_beta = 0 is the spur limit: each line is a
// point of the path carrying the full face width b.
// Mean over the cycle (derived: the covered path lengths of all lines sum, over one cycle, to
// eps_alpha eps_beta p_bt): L_mean = b eps_alpha / cos(beta_b) for every eps_beta.
#include <vector>

namespace tribodyn::dynamics {

/// The part of one contact line inside the zone, as path positions [m]: begin <= end, both in [0, g].
/// end_free / begin_free: that end of the line lies inside the zone (moves with the line), not on an edge.
struct ContactLineSegment {
    double begin_m, end_m;
    bool begin_free, end_free;
};

class ContactLines {
public:
    /// transverse_base_pitch_m p_bt > 0; eps_alpha in (0, 10) the transverse contact ratio; face_width_m
    /// b > 0 (of one helical half); base_helix_angle_rad |beta_b| < 90 deg (the hand is ignored here). The
    /// overlap ratio follows: eps_beta = b tan|beta_b| / p_bt (= b sin(beta) / (pi m_n)).
    ContactLines(double transverse_base_pitch_m, double eps_alpha, double face_width_m, double base_helix_angle_rad);
    /// A spur path: beta_b = 0, eps_beta = 0.
    static ContactLines spur(double base_pitch_m, double contact_ratio, double face_width_m);

    double base_pitch_m() const { return pb_; }
    double path_length_m() const { return eps_a_ * pb_; }
    double transverse_contact_ratio() const { return eps_a_; }
    double overlap_ratio() const { return eps_b_; }
    double face_width_m() const { return b_; }
    double base_helix_angle_rad() const { return beta_b_; }
    bool spur_limit() const { return eps_b_ == 0.0; }

    /// Segments of the lines in contact at cycle fraction s (any real; its fractional part is used),
    /// ordered by path position of the leading end; returns how many were written (<= capacity).
    int segments(double cycle_fraction, ContactLineSegment* out, int capacity) const;
    /// Line k alone (k = 0 .. max_lines() - 1, the line k pitches behind the newest): its segment at cycle
    /// fraction s, false when it is outside the zone. Over one cycle line k advances one base pitch; at the
    /// cycle's end the next tooth pair takes its place (the slot k of GearMesh's pair outputs).
    bool line(double cycle_fraction, int k, ContactLineSegment& out) const;
    /// Most lines that can be in contact at once (a capacity for segments()).
    int max_lines() const;
    /// Lines k = 0 .. line_slots() - 1 are in contact for some cycle fraction (spur: floor(eps_alpha) + 1,
    /// helical: ceil(eps_alpha + eps_beta)); the others never are.
    int line_slots() const;
    /// Metres of contact line carried by a segment (spur limit: b per line).
    double line_length_m(const ContactLineSegment& s) const;
    /// Total contact-line length L(s) [m].
    double total_length_m(double cycle_fraction) const;
    double mean_length_m() const;
    /// Cycle fractions in [0, 1) where L(s) has a slope kink (a line end meets a zone edge); in the spur
    /// limit these are the jumps of L.
    std::vector<double> kinks() const;

private:
    // Line k at a cycle fraction s already in [0, 1) (segments() reduces s once for all its lines).
    bool line_at_fraction(double s, int k, ContactLineSegment& out) const;

    double pb_, eps_a_, eps_b_, b_, beta_b_;
    // Derived once (the right-hand side asks for them at every line): cos(beta_b), max_lines().
    double cos_beta_b_ = 1.0;
    int max_lines_ = 1;
};

}  // namespace tribodyn::dynamics

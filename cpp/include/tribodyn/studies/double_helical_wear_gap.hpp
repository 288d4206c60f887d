#pragma once
// The worn tooth flanks in the numerical EHL gap of the double-helical study (docs/double_helical.md "Wear in
// the EHL gap"): the gap change along the Rx axis of each sampled tooth contact from the wear depths of its two
// flanks, and the curvature of that change (what the curvature option adds to 1/Rx).
//
// Geometry. The Rx axis of the tooth contact is the profile tangent t = e_z x d of the transverse plane (the
// normal section across the contact line; Rx = transverse reduced radius / cos(beta_b)). A flank point moves
// through the contact along t at its rolling speed u_f = |w_f| rho_f (relative to the carrier) while the contact
// moves along the path at v = |w1| r_b1: the flank point a distance s downstream of the contact (s along the
// entrainment's sense, AxisGapProfile) met the contact at the path position x - k_f s, k_f = v / u_f = r_bf /
// rho_f (the path runs ~2.4x faster than the flank arc at the pitch point: 1 / tan(alpha_t)). k_f is taken at the
// contact's own position (its change across the EHL domain, ~ a k_f / rho_f, a few per cent, is neglected).
// Wear depth table D_f between the positions: the cubic Hermite interpolant with the slopes of the parabola
// through three neighbouring positions (exact for linear and parabolic depths), continued along the end slopes beyond the ends (a linear depth stays a tilt exactly).
#include <array>
#include <vector>

#include "tribodyn/ehl/contact_model.hpp"
#include "tribodyn/studies/double_helical_path.hpp"

namespace tribodyn::studies {

/// Wear depths [m] (positive = material removed) of the two flanks of a mesh type at increasing path positions:
/// flank 1 of gear 1 (the sun on the sun-planet path, the planet on the ring-planet path), flank 2 of gear 2
/// (the planet, the ring).
struct FlankWearTable {
    std::vector<double> x_m, depth_1_m, depth_2_m;
};

/// k_f = v / u_f of the two flanks at path position x [m of path per m of flank arc].
std::array<double, 2> path_per_flank_arc(const dynamics::DoubleHelicalPlanetaryModel& m, DoubleHelicalMesh type,
                                         double x_m);

/// The gap change along the Rx axis of the contact at each table position x_c:
///     gap(s) = G(s) - G(0) - G'(0) s,   G(s) = sum_f D_f(x_c - k_f s),
/// the rigid approach G(0) and the tilt G'(0) s removed (the approach is the dynamics' static error, the load
/// balance takes it up; a tilt only moves the contact by G'(0) R along the flank). `nodes` values of s,
/// graded towards s = 0 (spacing ~3e-5 of the path there), over +-2 path lengths. A position whose gap stays
/// within 1e-12 of the largest depth (no wear; uniform or linear wear, whose gap is rounding) gets an empty
/// profile: the solve is then the unworn one exactly.
std::vector<ehl::AxisGapProfile> wear_gap_profiles(const dynamics::DoubleHelicalPlanetaryModel& m, DoubleHelicalMesh type,
                                                   const FlankWearTable& wear, int nodes = 4097);

/// G''(0) at each table position [1/m]: sum_f D_f'' k_f^2 with D_f'' of the parabola through the position and
/// its two neighbours (the first / last three at the ends; 0 with two positions): the curvature option's
/// correction 1/Rx' = 1/Rx + kappa (path_conditions), equal to the profile for parabolic depths.
std::vector<double> wear_gap_curvature(const dynamics::DoubleHelicalPlanetaryModel& m, DoubleHelicalMesh type,
                                       const FlankWearTable& wear);

}  // namespace tribodyn::studies

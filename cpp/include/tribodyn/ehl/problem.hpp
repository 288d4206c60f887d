#pragma once
// Input of the point-contact EHL solver (SI units) and its dimensionless scaling.
#include <vector>

#include "tribodyn/ehl/deformation.hpp"
#include "tribodyn/ehl/rheology.hpp"
#include "tribodyn/ehl/solve_progress.hpp"
#include "tribodyn/tribology/materials.hpp"

namespace tribodyn::ehl {

/// Deterministic surface profile (roughness or wear) added to the gap, fixed in the contact frame (steady):
/// gap_m[j * x_m.size() + i] at (x_m[i], y_m[j]), positive where material is missing (the gap opens).
/// Interpolated bilinearly onto every grid; zero outside its rectangle. Empty: smooth surfaces.
struct SurfaceProfile {
    std::vector<double> x_m, y_m;  ///< increasing node coordinates [m] (origin at the Hertz centre, x along the entrainment)
    std::vector<double> gap_m;     ///< y_m.size() * x_m.size() values [m]
    bool empty() const { return gap_m.empty(); }
    /// Bilinear value at (x, y) [m]; 0 outside.
    double at(double x, double y) const;
};

/// Steady elliptical contact. x is the entrainment direction; the principal radius Rx lies along a
/// direction at `entrainment_angle_rad` to it (0: entrainment along the Rx axis, the usual case).
struct PointContactInput {
    double load_N = 0.0;                 ///< normal load w
    double speed_1_m_s = 0.0;            ///< surface 1 velocity along the entrainment direction
    double speed_2_m_s = 0.0;            ///< surface 2 velocity along the entrainment direction
    double radius_x_m = 0.0;             ///< reduced principal radius Rx
    double radius_y_m = 0.0;             ///< reduced principal radius Ry
    double entrainment_angle_rad = 0.0;  ///< angle between the entrainment and the Rx principal axis
    double reduced_modulus_Pa = 0.0;     ///< E' = 2 / [(1-nu1^2)/E1 + (1-nu2^2)/E2]
    Fluid fluid{};
    SurfaceProfile profile{};      ///< combined roughness / wear of both surfaces (steady; empty = smooth)
    bool mixed = false;            ///< Greenwood-Tripp asperity load share (statistical mixed lubrication)
    tribology::Roughness roughness{};        ///< composite roughness (mixed only)
    double asperity_shear_coefficient = 0.047;  ///< epsilon in the boundary shear tau0 + epsilon p (mixed only)
    bool thermal = false;          ///< energy equation across the film + heat conduction into both solids
    bool non_newtonian = false;    ///< Ree-Eyring fluid through the generalized Reynolds equation
    int points_across_film = 7;    ///< nz for the cross-film integrals and the temperature
    tribology::Solid solid_1{}, solid_2{};  ///< thermal properties of the two solids (thermal only)
};

/// Domain, in units of the Hertz half-width along the entrainment (x) and across it.
struct GridOptions {
    int levels = 4;                    ///< number of grids; finest has coarse_intervals_x * 2^(levels-1) intervals in x
    int coarse_intervals_x = 32;       ///< intervals in x on the coarsest grid (any integer >= 4); 32 keeps heavily loaded coarse grids positive
    double inlet = 4.5;                ///< domain starts at x = -inlet (Hertz half-widths)
    double outlet = 1.5;               ///< domain ends at x = +outlet
    double side_margin = 1.5;          ///< domain half-width in y = Hertz half-width in y + side_margin (x half-widths)
    /// Minimum grid intervals across the minor semi-axis of the Hertz ellipse on the coarsest and on the finest
    /// grid (0: no check, the default). With the entrainment at an angle to a long ellipse the grids, scaled by
    /// the half-width along x, resolve the minor axis poorly (Ry/Rx = 21 at 45 deg: 0.195 of it): measured there,
    /// a coarsest grid with 1 interval across it stalls the cycles, and 8 on the finest converge to a collapsed
    /// film (0.17 of Chittenden et al.); 2 and 16 give 0.61 (not grid-converged: 0.73 on 1025 nodes; docs/ehl.md
    /// "Line relaxation"). Too coarse a grid raises InputError naming coarse_intervals_x or levels and the value needed.
    double min_coarse_intervals_minor_axis = 0.0;
    double min_fine_intervals_minor_axis = 0.0;
    /// true: instead of the InputError, coarse_intervals_x is doubled and then levels raised until the two
    /// minima above hold (the grids sized by the minor axis automatically; the double-helical tooth contacts,
    /// Ry/Rx 50 at 26 deg: 16 -> 32 coarse intervals and 4 levels for minima 1.4 and 11; docs/ehl.md).
    bool size_by_minor_axis = false;
};

/// Relaxation of the Reynolds equation (docs/ehl.md "Line relaxation").
enum class RelaxationScheme {
    Point,  ///< point by point: Gauss-Seidel / distributive Jacobi per node (Venner & Lubrecht 2000 ch. 8-9)
    XLine,  ///< x-lines along the entrainment solved together with the band of the elastic kernel (line_relaxation.hpp)
    /// The default: XLine when the Hertz half-width across the entrainment is at least 5 x the one along it
    /// (Ry/Rx >~ 12 at theta = 0), Point otherwise (resolve_relaxation). Measured (benchmarks/ehl/results_map.txt):
    /// the point scheme does not reach the truncation error at Ry/Rx = 20 and 50 (M 500-1000), the x-line
    /// scheme does in 7-9 cycles; on circular contacts at low M and L the x-line scheme stalls (M 5, L 2.5).
    Auto,
};

struct SolverOptions {
    DeformationMethod deformation = DeformationMethod::Fft;
    /// Point (default, the validated circular/elliptic results) or XLine (narrow ellipses and gear loads:
    /// the point scheme stalls at ~0.9 per cycle there; docs/ehl.md "Line relaxation").
    RelaxationScheme relaxation = RelaxationScheme::Auto;
    /// x-line relaxation: kernel offsets |di| <= this enter each line's system (the distributed changes'
    /// film response falls as 1/di^3, the undistributed ones' as 1/di; outside the band the film is
    /// recomputed after the sweep).
    int line_kernel_band = 8;
    /// x-line relaxation factors (Gauss-Seidel nodes, distributed nodes). Half the point factors: with
    /// 0.6/0.3 the line sweeps overshot in the first cycles at gear loads (Ry/Rx = 10 at 20 deg, 257^2: 18
    /// cycles with the film going negative, against 5 cycles at 0.5 per cycle with 0.3/0.15; docs/ehl.md).
    double line_omega_gauss_seidel = 0.3;
    double line_omega_jacobi = 0.15;
    bool elastic = true;           ///< false: rigid surfaces (no deformation; validation of the hydrodynamic part)
    bool multigrid = true;         ///< false: single-grid relaxation on the finest grid (benchmark baseline)
    int wedge_order = 2;           ///< 1: first-order upwind wedge term; 2: second-order upwind
    /// Wedge order of the coarse grids (0: wedge_order). 1 makes the coarse grids a defect correction of the
    /// fine second-order problem; the transient solver uses it (with a moving waviness the second-order
    /// coarse grids made the cycles diverge slowly, measured at M = 5, L = 20, lambda = 1.5 a).
    int coarse_wedge_order = 0;
    double omega_gauss_seidel = 0.6;
    double omega_jacobi = 0.3;
    double switch_ratio = 0.3;     ///< Gauss-Seidel where (Poiseuille coefficient)/(wedge coefficient) >= this
    int pre_sweeps = 2;
    int post_sweeps = 1;           ///< after the coarse-grid correction, on grids coarser than fine_grid_intervals
    /// Post sweeps of the point relaxation on the grids with at least fine_grid_intervals intervals in x. On fine
    /// grids the residual stalled in a period-2 cycle at 3-12x the truncation error with the film steady to 1e-6:
    /// the near-cavitated fringe of the outlet front by the side edges (P ~ 1e-7 p_h), which the coarse-grid
    /// correction does not reach (it is added only where P > 0). Three sweeps there settle most of it
    /// (benchmarks/ehl/README.md "Fine-grid post sweeps"). From 512 intervals: on 257 nodes they moved which
    /// map points fail without fewer failing (9 of 48 either way); x-lines keep post_sweeps (three stalled the
    /// double-helical tooth contact on 257 x 369 for 40 cycles).
    int fine_post_sweeps = 3;
    int fine_grid_intervals = 512;
    int cycle_index = 2;           ///< 1: V-cycle, 2: W-cycle
    bool top_single_visit = false; ///< true: the top grid of a cycle visits the next coarser one once (faster, less robust)
    int coarsest_sweeps = 10;
    double load_relaxation = 0.1;  ///< H00 -= c (w* - integral of P) after each sweep on the coarsest grid
    /// Gear loads (M ~ 2000): scale c by min(1, 4 Hc/delta) (Hc the central film estimate, delta the Hertz
    /// approach), because the load stiffens against H00 as the contact approaches the dry one
    /// (dW/W = 1.5 d(delta)/delta); a fixed 0.1 overshot there (film +-15 % from cycle to cycle). Off by
    /// default: see docs/ehl.md "Gear loads" for what it changes.
    bool adaptive_load_relaxation = false;
    /// > 0: each H00 change on the coarsest grid is clipped to this fraction of the central film there. The
    /// transient solver uses 0.01: with the squeeze term a step's film change is small and the load very
    /// stiff against H00 (the unclipped first update of a rigid squeeze from rest made 4x the load).
    double max_film_constant_step = 0.0;
    int max_cycles_per_level = 40;  ///< on the finest grid (easy cases stop after 2-3; M ~ 2000 needs 15-30)
    double algebraic_fraction = 0.25;  ///< stop when the estimated algebraic error of central and minimum film < fraction * their change from the coarser grid
    /// ... and below this fraction of the film itself (1 = off). At high M the coarse grids are far from the
    /// fine solution, so their large difference alone stops the cycles early (Ry/Rx = 5, M = 1000, 257^2:
    /// hc/fit 0.950 after 2 cycles, 0.991 with 1e-2). 1e-2 is the gear-load setting; it is not the default
    /// yet because HypoidEhlCheck (issue 4) passes on an early-stopped film (docs/ehl.md "Gear loads").
    double film_tolerance = 1.0;
    /// ... and the RMS residual of the finest grid at most this multiple of its estimated truncation error
    /// (ConvergenceRecord::truncation_error): the residual has fallen to the discretisation error.
    double residual_fraction = 1.0;
    int max_thermal_iterations = 40;   ///< outer iterations of temperature / rheology / pressure
    double thermal_tolerance = 1e-3;   ///< outer iterations stop when the estimated error left in the central and minimum film (change x contraction) is below this fraction of them
    /// Threads inside one solve for the thermal / non-Newtonian updates (cross-film integrals, energy equation;
    /// ~80 % of a thermal solve): rows on separate threads, the result bit-identical for any count; and FFTW's
    /// threads in the DC-FFT deformation (bit-identical from run to run at a fixed count, equal to rounding
    /// between counts). 1: serial (the default; the engine's path evaluation already runs positions on several
    /// threads).
    int threads = 1;
    /// Called after every multigrid cycle of solve_point_contact (and each block of sweeps on the coarsest grid)
    /// with the estimated fraction done (solve_progress.hpp); empty: none. Runs on the solving thread; an
    /// exception it throws ends the solve. The transient solver does not call it.
    CycleHook on_cycle;
    int max_single_grid_sweeps = 200000;
    double single_grid_tolerance = 1e-6;  ///< single grid: stop when the relative central-film change per 100 sweeps is below
};

/// Dimensionless scaling: X = x/l, P = p/p_h, H = h R/l^2; Reynolds
/// d/dX(eps dP/dX) + d/dY(eps dP/dY) - d(rho H)/dX = 0, eps = rho H^3/(eta lambda),
/// H = H00 + geometry + kappa * sum K P, load integral of P dX dY = w/(p_h l^2).
struct Scales {
    double length_m = 0;        ///< l: Hertz half-width along the entrainment
    double radius_m = 0;        ///< R: radius of curvature along the entrainment
    double hertz_pressure_Pa = 0;
    double hertz_half_width_y_m = 0;
    double hertz_minor_semi_axis_m = 0;  ///< smaller semi-axis of the Hertz ellipse (any entrainment angle)
    double hertz_approach_m = 0;
    double kappa = 0;           ///< 2 p_h R / (pi E' l)
    double lambda = 0;          ///< 12 eta0 u_m R^2 / (l^3 p_h)
    double load = 0;            ///< w / (p_h l^2)
    double gxx = 0, gyy = 0, gxy = 0;  ///< geometry H = gxx X^2 + gyy Y^2 + gxy X Y
    double mean_speed_m_s = 0;
    double film_scale_m() const { return length_m * length_m / radius_m; }
};

/// Curvatures of the undeformed gap h = (xx x^2 + yy y^2 + xy x y) / 2 in the entrainment frame [1/m], for
/// principal radii Rx, Ry whose Rx axis lies at `entrainment_angle_rad` to x.
struct GapCurvature {
    double xx = 0, yy = 0, xy = 0;
};
GapCurvature gap_curvature(double radius_x_m, double radius_y_m, double entrainment_angle_rad);

/// Validates the input (InputError naming the field) and builds the scales.
Scales make_scales(const PointContactInput& in);

/// The options with RelaxationScheme::Auto replaced by the scheme it selects for this contact.
SolverOptions resolve_relaxation(SolverOptions options, const Scales& sc);

}  // namespace tribodyn::ehl

#pragma once
// Grid hierarchy of the multigrid EHL solver: uniform, isotropic (hx = hy) grids, each the
// coarsening by two of the next, sized from the Hertz contact ellipse.
#include <cmath>
#include <memory>
#include <vector>

#include "tribodyn/ehl/deformation.hpp"
#include "tribodyn/ehl/problem.hpp"

namespace tribodyn::ehl {

/// One grid with its fields (x index fastest: k = j * nx + i). Dimensionless (see Scales).
struct Level {
    int nx = 0, ny = 0;
    double h = 0;            ///< spacing (same in x and y)
    double x0 = 0, y0 = 0;   ///< coordinates of node (0, 0)
    std::vector<double> P, H, Hgeo, eps, rho;  ///< (the deformation K * P is made in H: no field of its own)
    /// Right-hand side of the Reynolds equation (FAS on coarse grids, the old film term of a transient step); empty
    /// means zero (the finest grid during solve_fmg: one field less, issue 13). Read it with rhs().
    std::vector<double> f;
    /// eta / eta0 of the isothermal rheology at P (kept for the thermal / non-Newtonian coupling; a solve without
    /// one leaves it empty, build_levels keep_viscosity, and update_coefficients then does not store it: one field
    /// less, issue 13).
    std::vector<double> eta;
    std::vector<double> eps_factor, rho_factor;  ///< thermal / non-Newtonian corrections (empty: none)
    /// eps_factor is exp(slope (P - factor_P)) times the stored value (factor_pressure_term; empty: 1):
    /// the factor linearized in the pressure about the P it was computed at (Ree-Eyring, thermal.cpp).
    std::vector<double> eps_factor_slope, factor_P;
    std::vector<double> Pa;  ///< asperity pressure p_a / p_h (mixed lubrication; empty: none)
    double H00 = 0;          ///< film constant
    /// Transient terms (transient.hpp): the wedge term is wedge_factor * d(rho H)/dX (u_m(t) / u_ref) and the
    /// squeeze term squeeze * rho H is added to it (backward Euler: squeeze = 1/dT, the old rho H in f).
    double wedge_factor = 1.0, squeeze = 0.0;
    double load_rhs = 0;     ///< right-hand side of the load balance (FAS-corrected on coarse grids)
    std::unique_ptr<Deformation> deform;
    double K00 = 0, K10 = 0, K20 = 0, K30 = 0, K11 = 0, K21 = 0;  ///< kernel values used by the relaxation
    double Kloc[3][5] = {};  ///< K(a, b) for b = -1..1, a = -2..2 (local film update of Gauss-Seidel)

    std::size_t idx(int i, int j) const { return static_cast<std::size_t>(j) * nx + i; }
    double x(int i) const { return x0 + i * h; }
    double y(int j) const { return y0 + j * h; }
    std::size_t size() const { return static_cast<std::size_t>(nx) * ny; }
};

/// Level::f at node k (0 where f is empty).
inline double rhs(const Level& L, std::size_t k) { return L.f.empty() ? 0.0 : L.f[k]; }

/// Pressure term of the Poiseuille factor at node k: exp(slope (P - factor_P)), its argument clipped to
/// [-3, 3] (the linearization is only held within the outer iteration); 1 without a slope.
inline double factor_pressure_term(const Level& L, std::size_t k) {
    if (L.eps_factor_slope.size() != L.size()) return 1.0;
    const double a = L.eps_factor_slope[k] * (L.P[k] - L.factor_P[k]);
    return std::exp(a < -3.0 ? -3.0 : (a > 3.0 ? 3.0 : a));
}

/// Builds `grid.levels` levels (index 0 coarsest). Throws InputError if the grid is too coarse to
/// resolve the contact (fewer than 4 nodes across the Hertz half-width on the finest grid, or fewer intervals
/// across the minor semi-axis than GridOptions::min_coarse/fine_intervals_minor_axis ask) or too large.
/// `profile` (may be empty) is added to the geometry of every grid; fft_threads: FFTW threads of the DC-FFT
/// (SolverOptions::threads). Level l has coarse_intervals_x 2^l + 1 nodes in x (any coarse_intervals_x >= 4).
/// keep_viscosity false: Level::eta is left empty (solves without a thermal / non-Newtonian coupling).
std::vector<Level> build_levels(const Scales& sc, const GridOptions& grid, DeformationMethod method, int finest_only = 0,
                                const SurfaceProfile& profile = {}, int fft_threads = 1, bool keep_viscosity = true);

/// Ends of the finest grid in x and y (dimensionless) for the given options.
void domain_extent(const Scales& sc, const GridOptions& grid, double& x_min, double& x_max, double& y_half);

}  // namespace tribodyn::ehl

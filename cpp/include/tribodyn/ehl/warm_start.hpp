#pragma once
// Warm start of the steady point-contact solver (point_contact.hpp) from the converged solution of the same
// contact at nearby conditions (load, radii, speeds a few per cent apart): the coupled iterations of the
// double-helical study solve the same tooth contacts again and again with slightly changed loads.
//
// The state is kept in the solver's dimensionless (Hertz-scaled) variables, so mapping it onto the new
// conditions' grid is a copy where the grids coincide (the usual case: the grid is sized in Hertz half-widths)
// and a bilinear interpolation otherwise; the pressure P = p / p_h then carries the new load, and the film
// constant is shifted so that the central film starts at the old film scaled by the ratio of the Nijenbanning
// estimates of the two conditions. The solve then starts on the finest grid (no FMG ladder), with the old
// temperatures, correction factors, asperity pressure and the outer iteration's damping (released by one
// halving), and stops on the same tests as a cold solve (docs/ehl.md "Warm start").
#include <vector>

#include "tribodyn/ehl/grid.hpp"
#include "tribodyn/ehl/thermal.hpp"

namespace tribodyn::ehl {

/// Everything a solve needs to continue from a converged solution (finest grid only; dimensionless fields
/// as in Level, temperatures in K).
struct PointContactState {
    PointContactInput input;      ///< the conditions the state converged at (switches, load, radii, speeds)
    Scales scales{};
    int nx = 0, ny = 0;           ///< finest grid
    double x0 = 0, y0 = 0, h = 0;
    std::vector<double> P, Pa;    ///< pressure, asperity pressure (mixed; empty otherwise), in p_h
    std::vector<double> eps_factor, rho_factor, eps_factor_slope, factor_P;  ///< thermal / non-Newtonian (else empty)
    double H00 = 0;
    double central_film_m = 0;
    ThermalState thermal;         ///< temperatures (thermal only; empty otherwise)
    double outer_relaxation = 0.5;  ///< relaxation of the generalized factors the outer iteration ended with
    /// Relaxation factors of the cycles the outer iteration ended with, over the options' (its damping, 2^-n).
    double cycle_damping = 1.0;
    /// The cold solve's grid change (film change from the next coarser FMG grid, relative): the warm solve has
    /// no coarser grid, so its algebraic stop (SolverOptions::algebraic_fraction) uses this estimate.
    double grid_change_central = 0, grid_change_minimum = 0;
    bool empty() const { return P.empty(); }
};

/// True when `s` can start a solve of `in`: the same switches (thermal, non-Newtonian, mixed) and points across
/// the film (what the state's fields mean depends on them; anything else only makes it a poorer start).
bool warm_start_compatible(const PointContactState& s, const PointContactInput& in);

/// Writes the state onto the finest grid F of a new solve (scales `sc`, input `in`): P, H00 (shifted as above),
/// the factors and the asperity pressure, then H and the coefficients. `thermal` receives the temperatures on
/// F's nodes (T0 outside the old domain).
void apply_warm_start(const PointContactState& s, Level& F, const Scales& sc, const PointContactInput& in,
                      ThermalState& thermal);

}  // namespace tribodyn::ehl

#pragma once
// Full approximation scheme (FAS) multigrid for the EHL point contact: transfers, the cycle and the
// full-multigrid (FMG) driver that stops each grid at its discretisation error.
#include <string>
#include <vector>

#include "tribodyn/ehl/grid.hpp"

namespace tribodyn::ehl {

/// What the driver records: one entry per cycle (or per 100 sweeps on a single grid).
struct ConvergenceRecord {
    int level = 0;
    int cycle = 0;
    double residual = 0;       ///< RMS Reynolds residual on that grid
    double load_error = 0;     ///< (w* - integral P) / w*
    double central_film = 0;   ///< H at X = Y = 0 (dimensionless)
    double minimum_film = 0;   ///< minimum H on the grid
    double H00 = 0;
    /// Estimated RMS truncation error of that grid's discretisation, ||tau_h^H|| / (2^p - 1) with p = 2 and
    /// tau_h^H the FAS relative truncation error on the next coarser grid (Brandt 1977; nodes with P > 0).
    /// 0 on the coarsest grid. The finest grid stops only once `residual` is below it.
    double truncation_error = 0;
};

struct MultigridStats {
    std::vector<ConvergenceRecord> history;
    int fine_sweeps = 0;            ///< relaxation sweeps on the finest grid
    double work_units = 0;          ///< sweeps weighted by grid size / finest size
    int cycles_on_finest = 0;
    /// Convergence of the finest grid (what the stop test checked; carried by every result):
    double first_residual = 0;       ///< RMS residual after the first cycle on the finest grid
    double final_residual = 0;       ///< ... after the last
    double truncation_error = 0;     ///< estimated RMS truncation error there (ConvergenceRecord::truncation_error)
    double algebraic_error_central = 0;  ///< estimated algebraic error left in the central film, relative
    double algebraic_error_minimum = 0;  ///< ... in the minimum film, relative
    /// Grid-convergence estimate: |film(finest) - film(next coarser grid)| / film(finest), central and minimum.
    /// For a second-order scheme the finest grid's own discretisation error is about a third of it.
    double grid_change_central = 0;
    double grid_change_minimum = 0;
    double residual_reduction() const { return first_residual > 0 ? final_residual / first_residual : 0.0; }
};

/// Injection of P (fine to coarse).
void inject(const Level& fine, Level& coarse, const std::vector<double>& src, std::vector<double>& dst);
/// Full weighting (fine to coarse) of a residual field.
void restrict_full_weighting(const Level& fine, const Level& coarse, const std::vector<double>& r,
                             std::vector<double>& dst);
/// Bilinear interpolation of a coarse field to the fine grid (adds into dst when `add`).
void prolongate(const Level& coarse, const Level& fine, const std::vector<double>& src, std::vector<double>& dst,
                bool add);
/// Full weighting of the fine grid's Reynolds residual (reynolds.hpp residual_row) onto the coarse grid, made three
/// fine rows at a time (no residual field of the fine grid's size); the same values as restrict_full_weighting of
/// the whole residual field.
void restrict_residual(const Level& fine, const Level& coarse, int wedge_order, std::vector<double>& dst);
/// The FAS coarse-grid correction: fine.P += the bilinear interpolation of `correction` where fine.P > 0, clipped
/// at 0 (the same values as prolongate into a field, then added; no field of the fine grid's size).
void add_correction(const Level& coarse, Level& fine, const std::vector<double>& correction);

/// Dimensionless central film (at the node X = 0, Y = 0).
double central_film(const Level& L);
/// Dimensionless minimum film on the grid.
double minimum_film(const Level& L);

/// Solves on all levels by FMG with FAS W/V-cycles. levels[0] must hold an initial P and H00.
/// Throws SolverError with the residual history on divergence or non-convergence.
MultigridStats solve_fmg(std::vector<Level>& levels, const Scales& sc, const Fluid& fluid, const SolverOptions& opt);

/// Warm start (warm_start.hpp): cycles the finest level, which already holds a start P and H00, to the same stop
/// as the finest grid of solve_fmg, without the FMG ladder. Its algebraic stop compares the change per cycle with
/// the given relative grid change (the cold solve's MultigridStats::grid_change_*, carried by the start state).
MultigridStats solve_finest(std::vector<Level>& levels, const Scales& sc, const Fluid& fluid, const SolverOptions& opt,
                            double grid_change_central, double grid_change_minimum);

/// Runs `cycles` FAS cycles on the finest level (levels already solved by solve_fmg), appending to stats.
/// A divergent cycle is undone and repeated with halved relaxation factors (written back to `opt`).
void cycle_finest(std::vector<Level>& levels, const Scales& sc, const Fluid& fluid, SolverOptions& opt,
                  MultigridStats& stats, int cycles);

/// Single-grid relaxation on the finest level only (benchmark baseline).
MultigridStats solve_single_grid(Level& L, const Scales& sc, const Fluid& fluid, const SolverOptions& opt);

/// Halves the relaxation factors of both schemes (point and x-line): the damping after a divergent cycle and
/// of the outer (thermal / non-Newtonian / mixed) iteration. Halving only the point factors left an x-line
/// solve undamped (the double-helical tooth contacts, Ry/Rx 50 at 26 deg: the outer iteration diverged
/// after four "halvings" that changed nothing).
void halve_relaxation_factors(SolverOptions& options);

/// Summary of a convergence history for error messages.
std::string summarize(const std::vector<ConvergenceRecord>& history);

}  // namespace tribodyn::ehl

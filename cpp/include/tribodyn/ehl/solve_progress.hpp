#pragma once
// Progress of one steady EHL solve, reported after every multigrid cycle (SolverOptions::on_cycle), so that a
// front end can show a bar with an ETA during a long single solve.
#include <functional>

namespace tribodyn::ehl {

struct SolveProgress {
    /// Estimated share of the solve done, in [0, 0.99], non-decreasing (ProgressEstimate); the solve's return
    /// is the 1.
    double fraction = 0;
    int level = 0, levels = 0;  ///< grid of the cycle (0: coarsest) and the number of grids
    int cycle = 0;              ///< cycle on that grid (coarsest grid: block of relaxation sweeps)
    int outer_iteration = 0;    ///< thermal / non-Newtonian / mixed outer iteration (0: the isothermal pass)
    double residual = 0;        ///< RMS Reynolds residual after the cycle
    double target = 0;          ///< residual the finest grid must reach (0 on coarser grids)
};
using CycleHook = std::function<void(const SolveProgress&)>;

/// The fraction done from the cycles seen so far, in finest-grid cycle units (a cycle on grid l costs
/// 4^(l - finest), the grids' size ratio): the isothermal pass as done / (done + remaining), remaining = two
/// cycles on each coarser FMG grid still to come plus the finest grid's cycles, estimated from the residual's
/// contraction per cycle down to its target (8 before the finest grid starts: the benchmarks' 9-13 cycles);
/// the outer iterations (thermal / non-Newtonian / mixed; 3 cycles each) after a 15 % share of the
/// isothermal pass as 1 - exp(-iterations / 6) (they took 4-22 in the measured cases). An estimate for
/// a progress bar, not a convergence measure.
class ProgressEstimate {
public:
    ProgressEstimate(int max_cycles_finest, bool outer) : max_cycles_(max_cycles_finest), outer_(outer) {}
    /// p with its fraction filled in.
    SolveProgress update(SolveProgress p);

private:
    double isothermal_fraction(const SolveProgress& p);
    int max_cycles_;
    bool outer_;
    double done_ = 0, last_residual_ = 0, fraction_ = 0;
    int last_level_ = -1;
};

}  // namespace tribodyn::ehl

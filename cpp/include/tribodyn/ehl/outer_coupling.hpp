#pragma once
// The outer iteration of the point-contact solver that couples the Reynolds multigrid to what it holds
// fixed during its cycles: the thermal / non-Newtonian correction factors of the Reynolds coefficients
// (thermal.hpp) and the Greenwood-Tripp asperity pressure (mixed.hpp). One object per solve, shared by the
// steady solver (point_contact.cpp) and the transient one (transient.hpp), so the switches are those of
// the same solver.
#include <utility>
#include <vector>

#include "tribodyn/ehl/point_contact.hpp"
#include "tribodyn/ehl/thermal.hpp"

namespace tribodyn::ehl {

class OuterCoupling {
public:
    /// Validates the switches of `in` against the options (InputError naming the field).
    OuterCoupling(const PointContactInput& in, const SolverOptions& opt);

    /// Anything to iterate? (thermal, non-Newtonian or mixed)
    bool active() const { return generalized_ || mixed_; }
    bool generalized() const { return generalized_; }

    /// Refreshes, from the finest grid's current P and H, the generalized factors (with the temperature
    /// converged for them when thermal) and the asperity pressure, and injects them to the coarser grids.
    /// `total_load` is the dimensionless load the fluid and the asperities carry together; the fluid's
    /// share becomes the finest grid's load_rhs. Returns the largest change of the asperity pressure
    /// relative to its maximum (0 when not mixed). SolverError when the asperities carry the whole load.
    double update(std::vector<Level>& levels, const Scales& sc, const PointContactInput& in, double total_load);

    /// Film-relative stop of the outer iteration, with oscillation control. start() takes the films the
    /// iteration begins from; converged() is called after each update() and the cycles that follow it, with
    /// the finest grid's central and minimum film (dimensionless) and update()'s asperity change. True when
    /// the algebraic error left in both films, estimated from their change per iteration and its observed
    /// contraction rho as the FMG stop does (change * rho / (1 - rho), rho in [0.2, 0.9]), is below
    /// `tolerance` of the film and the asperity pressure changed by less than `tolerance` of its maximum.
    /// A period-2 oscillation (the central or minimum film changes sign without contracting by half)
    /// halves the relaxation factors of the cycles in `cycle_options` (down to 1/8 of those start() saw),
    /// then the relaxation of the generalized factors (down to 1/16); a period-2 cycle that persists at
    /// both floors is accepted when its two states differ by < 5 x `tolerance` and drift by < `tolerance`
    /// over two iterations (the multigrid's own limit cycle; docs/ehl.md).
    /// `warm`: the iteration continues from a warm-start state (restore()); a mixed warm start's first update
    /// then takes the asperity pressure of its film unrelaxed.
    void start(double central, double minimum, const SolverOptions& cycle_options, bool warm = false);
    /// Warm start: the temperatures and the factor relaxation of a converged state (warm_start.hpp).
    void restore(ThermalState thermal, double relaxation) {
        st_ = std::move(thermal);
        relaxation_ = relaxation;
    }
    bool converged(double central, double minimum, double pa_change, double tolerance, SolverOptions& cycle_options);
    /// Weight of the log-space relaxation of the generalized factors (update_generalized_factors).
    double relaxation() const { return relaxation_; }

    /// Adds the thermal / non-Newtonian / mixed outputs (friction, heat, temperatures, energy balance,
    /// asperity load and friction) to a result already holding the isothermal fields of the finest grid.
    /// The shear fields are first brought up to the final pressure (the factors of F are refreshed).
    void fill_result(Level& F, const Scales& sc, const PointContactInput& in, PointContactResult& res);

    const ThermalState& state() const { return st_; }

    /// Transient film (transient.hpp): the energy equation of the next updates gains the film's heat capacity
    /// rho c coefficient_per_s (T - history_K) (ThermalState::time_coefficient_per_s, T_history_K); 0: steady.
    void set_time_derivative(double coefficient_per_s, std::vector<double> history_K) {
        st_.time_coefficient_per_s = coefficient_per_s;
        st_.T_history_K = std::move(history_K);
    }

private:
    bool generalized_ = false, mixed_ = false;
    ThermalInput th_;
    ThermalState st_;
    double relaxation_ = 0.5;
    double prev_c_ = 0, prev_m_ = 0, last_dc_ = 0, last_dm_ = 0;  ///< films and signed changes of the last iteration
    double prev2_c_ = 0, prev2_m_ = 0;  ///< films two iterations back
    double omega_floor_ = 0;  ///< lowest Gauss-Seidel factor the oscillation control may set
    int iterations_ = 0;
    bool warm_ = false;  ///< started from a warm-start state (start())
};

}  // namespace tribodyn::ehl

#pragma once
// The numerical multigrid EHL point contact (point_contact.hpp) behind the engine's tribology interface
// (tribology/contact_model.hpp): each evaluation is one steady solve of the base input with the
// conditions' load, radii, angle and surface speeds u1,2 = u_m +- (u1 - u2)/2. The lubricant, solids,
// switches (thermal, non-Newtonian, mixed), roughness, grid and solver options are the base's (e.g. an
// [ehl] case file's, studies/ehl_contact.hpp).
//
// Warm start (warm_start.hpp; on by default): the model keeps the converged states of its last solves and
// starts a new evaluation from the stored state whose conditions are nearest, when they are within
// WarmStartOptions' limits (the same tooth contact in the next coupled iteration of a study: a few per cent of
// load; with wider limits the neighbouring position of a path: path continuation); else, or when the warm solve
// fails, it solves cold. A new state replaces the one it started from only when that was the same contact (equal
// radii, speeds and angle), so a path continuation keeps every position's state. The result equals a cold solve within the
// solver's tolerances, not bit for bit; with several threads the state a solve starts from can depend on their
// timing (see docs/ehl.md "Warm start").
//
// Gap profile (AxisGapProfile): an evaluation may add a gap change along the contact's Rx principal axis (a worn
// tooth profile: docs/double_helical.md "Wear in the EHL gap"); it becomes the solver's SurfaceProfile over the
// domain of that contact. The warm start ignores it (a state solved with another profile is only a start).
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include "tribodyn/ehl/point_contact.hpp"
#include "tribodyn/tribology/contact_model.hpp"

namespace tribodyn::ehl {

/// A gap change along the Rx principal axis of a contact [m], constant across it (a ridge): gap_m[i] at s_m[i]
/// (increasing), positive where material is missing (the gap opens), linear between the nodes and the end
/// values beyond. s is measured from the Hertz centre along the Rx axis, positive in the sense in which the
/// entrainment crosses it: at the solver's point (x, y) (x along the entrainment, the Rx axis at the entrainment
/// angle theta to it, gap_curvature's convention) s = x cos(theta) - y sin(theta). Empty: no change.
struct AxisGapProfile {
    std::vector<double> s_m, gap_m;
    bool empty() const { return gap_m.empty(); }
    /// InputError naming the field unless the nodes are >= 2, increasing and finite with one gap each.
    void validate() const;
    double at(double s_m) const;
};

/// When a stored state may start a new evaluation. A state qualifies when every change is within its limit;
/// the nearest qualifying state (largest change relative to its limit) is used. Defaults: the coupled
/// iterations of the double-helical study change the loads by ~0.5-5 % and keep radii and speeds (kinematic);
/// neighbouring path positions differ by more (sliding ~0.15 u_m, Rx ~3-10 % per position), so they rarely
/// start each other. Measured gains: benchmarks/ehl/results_warm_start.txt.
struct WarmStartOptions {
    bool enabled = true;
    double max_load_change = 0.15;         ///< |ln(w / w_state)|
    double max_radius_change = 0.05;       ///< |ln(R / R_state)|, Rx and Ry
    double max_speed_change = 0.05;        ///< |ln(u_m / u_m,state)|
    double max_sliding_change = 0.05;      ///< |(u1 - u2) - (u1 - u2)_state| / u_m
    double max_angle_change_rad = 0.02;    ///< |entrainment angle change| [rad]
    /// States kept (the oldest is dropped): ~12 MB each for a thermal 257 x 369 grid with 7 points across the
    /// film; the double-helical study has 2 x 9 contacts.
    std::size_t capacity = 32;
};

/// Counts of the model's solves since construction or clear_warm_start().
struct WarmStartStatistics {
    std::size_t warm = 0;       ///< evaluations started from a stored state
    std::size_t cold = 0;       ///< evaluations without a qualifying state (or with the warm start off)
    std::size_t fallbacks = 0;  ///< warm solves that failed and were repeated cold (counted in cold too)
    std::size_t stored = 0;     ///< states held now
    /// Totals over the converged warm / cold solves: cycles on the finest grid (FMG and outer iteration),
    /// outer (thermal / non-Newtonian / mixed) iterations, wall time [s].
    std::size_t warm_cycles = 0, cold_cycles = 0, warm_outer_iterations = 0, cold_outer_iterations = 0;
    double warm_seconds = 0, cold_seconds = 0;
};

class NumericalPointContact final : public tribology::ContactModel {
public:
    /// InputError naming the field if the base's fluid or grid is unusable.
    NumericalPointContact(PointContactInput base, GridOptions grid = {}, SolverOptions options = {},
                          WarmStartOptions warm_start = {});
    NumericalPointContact(const NumericalPointContact& other);
    tribology::ContactResponse evaluate(const tribology::ContactConditions& c) const override;
    /// The same with a gap change along the Rx axis (empty: evaluate(c)).
    tribology::ContactResponse evaluate(const tribology::ContactConditions& c, const AxisGapProfile& gap) const;
    /// The full solver result of one evaluation (with the warm start as evaluate()).
    PointContactResult solve(const tribology::ContactConditions& c, const AxisGapProfile& gap = {}) const;
    std::string name() const override;
    /// The solver input the conditions map to (exposed for tests and diagnostics). A non-empty gap becomes
    /// in.profile: sampled at spacing l/32 (l the Hertz half-width along the entrainment; at most 2049 nodes per
    /// axis) over the solver's domain (domain_extent) and one half-width beyond; InputError if the base input
    /// has a profile of its own.
    PointContactInput input_for(const tribology::ContactConditions& c, const AxisGapProfile& gap = {}) const;

    const WarmStartOptions& warm_start_options() const { return warm_; }
    void set_warm_start(bool enabled);
    /// New limits and capacity (InputError as the constructor's); the stored states stay (the oldest beyond the
    /// capacity are dropped at the next store).
    void set_warm_start_options(const WarmStartOptions& options);
    /// Drops the stored states and zeroes the statistics.
    void clear_warm_start();
    WarmStartStatistics warm_start_statistics() const;

private:
    struct Entry {
        tribology::ContactConditions conditions;
        std::shared_ptr<const PointContactState> state;
        std::uint64_t stored_at = 0;  ///< insertion order (the oldest is dropped first)
    };
    /// Largest change of c against e relative to its limit (> 1: e does not qualify).
    double distance(const tribology::ContactConditions& c, const tribology::ContactConditions& e) const;

    PointContactInput base_;
    GridOptions grid_;
    SolverOptions options_;
    WarmStartOptions warm_;
    mutable std::mutex mutex_;  ///< guards the entries and the statistics (evaluate runs on several threads)
    mutable std::vector<Entry> entries_;
    mutable std::uint64_t clock_ = 0;
    mutable WarmStartStatistics stats_;
};

}  // namespace tribodyn::ehl

#pragma once
// Profile deviation of a mesh's flanks as a static transmission error. e(x) [m] over the path of contact
// position x [m] (from the start of active contact) is the deviation of the pair of flanks meeting at x:
// wear depth of member 1 + wear depth of member 2 + thermal expansion, positive = material removed (the
// flanks must approach further before they touch). It is linear between the table's points and constant
// beyond its ends. The pairs (contact lines) in contact act as parallel springs k_i (delta - e_i), so the
// mesh sees the stiffness-weighted mean e_eff = sum k_i e_i / sum k_i; with a uniform stiffness per unit
// length of contact line this is the mean of e over the covered path (spur limit: the plain mean of e at
// the pairs, one base pitch apart). It assumes every pair stays loaded (a pair whose e_i exceeds the
// approach would carry no load; then e_eff is an approximation).
#include <vector>

#include "tribodyn/dynamics/contact_lines.hpp"

namespace tribodyn::dynamics {

class ProfileDeviation {
public:
    ProfileDeviation() = default;
    /// x_m strictly increasing and finite, e_m the same length; both empty: no deviation.
    /// Throws InputError naming the argument otherwise.
    ProfileDeviation(std::vector<double> x_m, std::vector<double> e_m);

    bool empty() const { return x_.empty(); }
    const std::vector<double>& positions_m() const { return x_; }
    const std::vector<double>& deviations_m() const { return e_; }
    double at(double x_m) const;
    /// Effective static error e_eff [m] of the lines in contact at cycle fraction s.
    double effective_m(const ContactLines& lines, double cycle_fraction) const;
    /// d e_eff / d s [m per cycle] (right derivative), for the static-error rate f_mesh d e_eff / d s.
    double effective_slope_m(const ContactLines& lines, double cycle_fraction) const;
    /// Both at once from the segments of the lines in contact (lines.segments at that cycle fraction).
    void effective(const ContactLines& lines, const ContactLineSegment* segments, int count, double& e_m,
                   double& slope_m_per_cycle) const;

private:
    double slope(double x_m) const;             // right derivative of e
    double integral(double a_m, double b_m) const;  // exact for the piecewise-linear e
    double antiderivative(double x_m) const;        // int_{x_0}^{x} e (e constant beyond the table's ends)
    std::vector<double> x_, e_;
    // Derived once (the right-hand side reads e at every line end): the slope of each interval and the
    // integral of e from x_0 to each table point.
    std::vector<double> slope_, cumulative_;
};

}  // namespace tribodyn::dynamics

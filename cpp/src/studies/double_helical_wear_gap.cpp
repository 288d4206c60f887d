// The worn flanks in the EHL gap (see double_helical_wear_gap.hpp).
#include "tribodyn/studies/double_helical_wear_gap.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "tribodyn/errors.hpp"

namespace tribodyn::studies {
namespace {

/// A depth table with the value, slope and curvature of the parabola through each node and its neighbours,
/// interpolated by cubic Hermite segments with those slopes, continued along the end slopes beyond the ends.
class DepthTable {
public:
    DepthTable(const std::vector<double>& x, const std::vector<double>& y) : x_(x), y_(y), slope_(x.size()), curv_(x.size()) {
        const std::size_t n = x.size();
        if (n == 2) {
            slope_[0] = slope_[1] = (y[1] - y[0]) / (x[1] - x[0]);
            return;
        }
        for (std::size_t j = 0; j < n; ++j) {
            const std::size_t k = std::clamp<std::size_t>(j, 1, n - 2);  // middle node of the parabola's three
            const double h0 = x[k] - x[k - 1], h1 = x[k + 1] - x[k];
            const double s0 = (y[k] - y[k - 1]) / h0, s1 = (y[k + 1] - y[k]) / h1;
            const double c2 = 2 * (s1 - s0) / (h0 + h1);
            curv_[j] = c2;
            slope_[j] = j == 0 ? s0 - c2 * h0 / 2 : (j == n - 1 ? s1 + c2 * h1 / 2 : (h1 * s0 + h0 * s1) / (h0 + h1));
        }
    }
    double slope(std::size_t j) const { return slope_[j]; }
    double curvature(std::size_t j) const { return curv_[j]; }
    double value(double x) const {
        if (x <= x_.front()) return y_.front() + slope_.front() * (x - x_.front());
        if (x >= x_.back()) return y_.back() + slope_.back() * (x - x_.back());
        const std::size_t j = static_cast<std::size_t>(std::upper_bound(x_.begin(), x_.end(), x) - x_.begin()) - 1;
        const double h = x_[j + 1] - x_[j], t = (x - x_[j]) / h, t2 = t * t, t3 = t2 * t;
        return (2 * t3 - 3 * t2 + 1) * y_[j] + (t3 - 2 * t2 + t) * h * slope_[j] + (3 * t2 - 2 * t3) * y_[j + 1] +
               (t3 - t2) * h * slope_[j + 1];
    }

private:
    std::vector<double> x_, y_, slope_, curv_;
};

std::array<DepthTable, 2> depth_tables(const FlankWearTable& w) {
    const std::size_t n = w.x_m.size();
    require(n >= 2 && w.depth_1_m.size() == n && w.depth_2_m.size() == n,
            "flank wear table: expected >= 2 positions and one depth of each flank per position, got " +
                std::to_string(n) + " positions, " + std::to_string(w.depth_1_m.size()) + " and " +
                std::to_string(w.depth_2_m.size()) + " depths");
    for (std::size_t i = 0; i < n; ++i) {
        require(std::isfinite(w.x_m[i]) && std::isfinite(w.depth_1_m[i]) && std::isfinite(w.depth_2_m[i]),
                "flank wear table: expected finite positions and depths [m]");
        require(i == 0 || w.x_m[i] > w.x_m[i - 1], "flank wear table: positions must increase");
    }
    return {DepthTable(w.x_m, w.depth_1_m), DepthTable(w.x_m, w.depth_2_m)};
}

}  // namespace

std::array<double, 2> path_per_flank_arc(const dynamics::DoubleHelicalPlanetaryModel& m, DoubleHelicalMesh type,
                                         double x_m) {
    const auto& g = transverse_geometry(m, type);
    const auto w = relative_speeds_rad_s(m, type);
    const auto u = g.surface_speeds_m_s(x_m, w[0], w[1]);
    const double v = std::abs(w[0]) * g.base_radius_m(1);
    require(u[0] > 0 && u[1] > 0, "wear gap: a flank does not roll at path position " + std::to_string(x_m) + " m");
    return {v / u[0], v / u[1]};
}

std::vector<ehl::AxisGapProfile> wear_gap_profiles(const dynamics::DoubleHelicalPlanetaryModel& m, DoubleHelicalMesh type,
                                                   const FlankWearTable& wear, int nodes) {
    const auto d = depth_tables(wear);
    require(nodes >= 3, "wear gap: expected >= 3 nodes");
    const double span = 2 * transverse_geometry(m, type).path_length_m(), grading = 6.0;
    std::vector<double> s(static_cast<std::size_t>(nodes));
    for (int j = 0; j < nodes; ++j)
        s[j] = span * std::sinh(grading * (2.0 * j / (nodes - 1) - 1)) / std::sinh(grading);
    // Uniform and linear depths leave a gap of rounding size only (the Hermite weights do not add up to 1 exactly)
    double round_off = 0;
    for (std::size_t i = 0; i < wear.x_m.size(); ++i)
        round_off = std::max({round_off, std::abs(wear.depth_1_m[i]), std::abs(wear.depth_2_m[i])});
    round_off *= 1e-12;
    std::vector<ehl::AxisGapProfile> out(wear.x_m.size());
    for (std::size_t i = 0; i < wear.x_m.size(); ++i) {
        const double xc = wear.x_m[i];
        const auto k = path_per_flank_arc(m, type, xc);
        const double g0 = d[0].value(xc) + d[1].value(xc);
        const double slope = -(k[0] * d[0].slope(i) + k[1] * d[1].slope(i));  // G'(0)
        ehl::AxisGapProfile p;
        p.s_m = s;
        p.gap_m.resize(s.size());
        double largest = 0;
        for (std::size_t j = 0; j < s.size(); ++j) {
            p.gap_m[j] = d[0].value(xc - k[0] * s[j]) + d[1].value(xc - k[1] * s[j]) - g0 - slope * s[j];
            largest = std::max(largest, std::abs(p.gap_m[j]));
        }
        if (largest > round_off) out[i] = std::move(p);
    }
    return out;
}

std::vector<double> wear_gap_curvature(const dynamics::DoubleHelicalPlanetaryModel& m, DoubleHelicalMesh type,
                                       const FlankWearTable& wear) {
    const auto d = depth_tables(wear);
    std::vector<double> out(wear.x_m.size());
    for (std::size_t i = 0; i < out.size(); ++i) {
        const auto k = path_per_flank_arc(m, type, wear.x_m[i]);
        out[i] = d[0].curvature(i) * k[0] * k[0] + d[1].curvature(i) * k[1] * k[1];
    }
    return out;
}

}  // namespace tribodyn::studies

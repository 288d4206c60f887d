#include "tribodyn/dynamics/profile_deviation.hpp"

#include <algorithm>
#include <cmath>

#include "tribodyn/errors.hpp"

namespace tribodyn::dynamics {

ProfileDeviation::ProfileDeviation(std::vector<double> x, std::vector<double> e) : x_(std::move(x)), e_(std::move(e)) {
    require(x_.size() == e_.size(), "profile deviation: x_m and e_m expected the same length (" +
                                        std::to_string(x_.size()) + " != " + std::to_string(e_.size()) + ")");
    for (size_t i = 0; i < x_.size(); ++i) {
        require(std::isfinite(x_[i]), "profile deviation: x_m[" + std::to_string(i) + "] expected finite");
        require(std::isfinite(e_[i]), "profile deviation: e_m[" + std::to_string(i) + "] expected finite");
        require(i == 0 || x_[i] > x_[i - 1], "profile deviation: x_m expected strictly increasing at index " + std::to_string(i));
    }
    if (x_.empty()) return;
    slope_.assign(x_.size(), 0.0);
    cumulative_.assign(x_.size(), 0.0);
    for (size_t i = 0; i + 1 < x_.size(); ++i) {
        slope_[i] = (e_[i + 1] - e_[i]) / (x_[i + 1] - x_[i]);
        cumulative_[i + 1] = cumulative_[i] + 0.5 * (e_[i] + e_[i + 1]) * (x_[i + 1] - x_[i]);
    }
}

namespace {
// Index i of the interval [x_i, x_{i+1}) holding x, clamped to [0, n - 2].
size_t interval(const std::vector<double>& x, double v) {
    const auto it = std::upper_bound(x.begin(), x.end(), v);
    const size_t i = it == x.begin() ? 0 : static_cast<size_t>(it - x.begin()) - 1;
    return std::min(i, x.size() - 2);
}
}  // namespace

double ProfileDeviation::at(double v) const {
    if (x_.empty()) return 0.0;
    if (x_.size() == 1 || v <= x_.front()) return e_.front();
    if (v >= x_.back()) return e_.back();
    const size_t i = interval(x_, v);
    return e_[i] + slope_[i] * (v - x_[i]);
}

double ProfileDeviation::slope(double v) const {
    if (x_.size() < 2 || v < x_.front() || v >= x_.back()) return 0.0;
    return slope_[interval(x_, v)];
}

double ProfileDeviation::antiderivative(double v) const {
    if (x_.size() == 1 || v <= x_.front()) return e_.front() * (v - x_.front());
    if (v >= x_.back()) return cumulative_.back() + e_.back() * (v - x_.back());
    const size_t i = interval(x_, v);
    const double d = v - x_[i];
    return cumulative_[i] + d * (e_[i] + 0.5 * slope_[i] * d);  // the trapezoid to v: exact for linear e
}

double ProfileDeviation::integral(double a, double b) const { return antiderivative(b) - antiderivative(a); }

double ProfileDeviation::effective_m(const ContactLines& lines, double s) const {
    if (x_.empty()) return 0.0;
    ContactLineSegment seg[64];
    double e = 0.0, slope = 0.0;
    effective(lines, seg, lines.segments(s, seg, 64), e, slope);
    return e;
}

double ProfileDeviation::effective_slope_m(const ContactLines& lines, double s) const {
    if (x_.size() < 2) return 0.0;
    ContactLineSegment seg[64];
    double e = 0.0, slope = 0.0;
    effective(lines, seg, lines.segments(s, seg, 64), e, slope);
    return slope;
}

void ProfileDeviation::effective(const ContactLines& lines, const ContactLineSegment* seg, int n, double& e_m,
                                 double& slope_m) const {
    e_m = slope_m = 0.0;
    if (x_.empty()) return;
    const double pb = lines.base_pitch_m();  // every line moves one base pitch per cycle
    double num = 0.0, den = 0.0, dnum = 0.0, dden = 0.0;
    for (int i = 0; i < n; ++i) {
        if (lines.spur_limit()) {
            num += at(seg[i].end_m);
            dnum += pb * slope(seg[i].end_m);
            den += 1.0;
            continue;
        }
        num += integral(seg[i].begin_m, seg[i].end_m);
        den += seg[i].end_m - seg[i].begin_m;
        if (seg[i].end_free) { dnum += pb * at(seg[i].end_m); dden += pb; }
        if (seg[i].begin_free) { dnum -= pb * at(seg[i].begin_m); dden -= pb; }
    }
    if (!(den > 0)) return;
    e_m = num / den;
    if (x_.size() >= 2) slope_m = (dnum * den - num * dden) / (den * den);
}

}  // namespace tribodyn::dynamics

#include "tribodyn/dynamics/contact_lines.hpp"

#include <algorithm>
#include <cmath>

#include "tribodyn/errors.hpp"

namespace tribodyn::dynamics {

ContactLines::ContactLines(double pb, double eps_a, double b, double beta_b)
    : pb_(pb), eps_a_(eps_a), eps_b_(0.0), b_(b), beta_b_(std::abs(beta_b)) {
    require(std::isfinite(pb) && pb > 0, "contact lines: transverse base pitch expected > 0 m");
    require(std::isfinite(eps_a) && eps_a > 0 && eps_a < 10, "contact lines: transverse contact ratio expected in (0, 10)");
    require(std::isfinite(b) && b > 0, "contact lines: face width expected > 0 m");
    require(std::isfinite(beta_b) && beta_b_ < M_PI / 2, "contact lines: base helix angle expected in (-90, 90) deg");
    eps_b_ = b * std::tan(beta_b_) / pb;
    require(eps_b_ < 50, "contact lines: overlap ratio b tan(beta_b) / p_bt expected < 50");
    cos_beta_b_ = std::cos(beta_b_);
    max_lines_ = static_cast<int>(std::ceil(eps_a_ + eps_b_)) + 1;
}

ContactLines ContactLines::spur(double pb, double eps, double b) { return ContactLines(pb, eps, b, 0.0); }

int ContactLines::max_lines() const { return max_lines_; }

int ContactLines::line_slots() const {
    // Spur: line k reaches the zone at s = 0 when k p_bt <= g; helical: its trailing end enters while
    // (k - eps_beta) p_bt < g.
    return spur_limit() ? static_cast<int>(std::floor(eps_a_)) + 1 : static_cast<int>(std::ceil(eps_a_ + eps_b_));
}

bool ContactLines::line(double s, int k, ContactLineSegment& out) const {
    return line_at_fraction(s - std::floor(s), k, out);
}

bool ContactLines::line_at_fraction(double s, int k, ContactLineSegment& out) const {
    const double g = path_length_m();
    // Line k leads at (s + k) p_bt and trails eps_beta p_bt behind.
    const double lead = (s + k) * pb_, trail = lead - eps_b_ * pb_;
    if (spur_limit()) {
        if (lead > g) return false;
        out = {lead, lead, true, true};
        return true;
    }
    if (lead <= 0.0 || trail >= g) return false;
    out = {std::max(trail, 0.0), std::min(lead, g), trail > 0.0, lead < g};
    return true;
}

int ContactLines::segments(double s, ContactLineSegment* out, int capacity) const {
    int n = 0;
    s -= std::floor(s);
    // Only k = 0 .. ceil(eps_a + eps_b) can touch the zone.
    for (int k = 0; k < max_lines_ && n < capacity; ++k)
        if (line_at_fraction(s, k, out[n])) ++n;
    return n;
}

double ContactLines::line_length_m(const ContactLineSegment& s) const {
    if (spur_limit()) return b_;
    return (s.end_m - s.begin_m) * b_ / (cos_beta_b_ * eps_b_ * pb_);
}

double ContactLines::total_length_m(double s) const {
    ContactLineSegment seg[64];
    const int n = segments(s, seg, 64);
    double L = 0.0;
    for (int i = 0; i < n; ++i) L += line_length_m(seg[i]);
    return L;
}

double ContactLines::mean_length_m() const { return b_ * eps_a_ / cos_beta_b_; }

std::vector<double> ContactLines::kinks() const {
    std::vector<double> out;
    for (double x : {0.0, eps_a_, eps_b_, eps_a_ + eps_b_}) {
        const double f = x - std::floor(x);
        bool seen = false;
        for (double y : out) seen = seen || std::abs(y - f) < 1e-12;
        if (!seen) out.push_back(f);
    }
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace tribodyn::dynamics

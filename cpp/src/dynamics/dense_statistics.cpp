#include "tribodyn/dynamics/dense_statistics.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <limits>
#include <string>

#include "tribodyn/errors.hpp"

namespace tribodyn::dynamics {

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// Gauss-Kronrod rules on [-1, 1]: Kronrod abscissae (positive half, descending to 0; the odd ones are the
// Gauss nodes) and weights, and the Gauss weights of the odd nodes. (Checked in test_dense_statistics: the
// 7/15 rule integrates x^k exactly up to k = 22, the 3/7 rule up to k = 10, their Gauss parts up to 12, 4.)
struct Rule {
    int half;  // positive nodes including 0
    const double *xk, *wk, *wg;
};
// 3/7: Kronrod's extension of the 3-point Gauss rule (Gauss nodes sqrt(3/5), 0; weights 5/9, 8/9).
constexpr double xk7[4] = {0.960491268708020283423507092629080, 0.774596669241483377035853079956480,
                           0.434243749346802558002071502844628, 0.0};
constexpr double wk7[4] = {0.104656226026467265193823857192073, 0.268488089868333440728569280666710,
                           0.401397414775962222905051818618432, 0.450916538658474142345110087045571};
constexpr double wg3[2] = {0.555555555555555555555555555555556, 0.888888888888888888888888888888889};
constexpr double xk15[8] = {0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
                            0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
                            0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
                            0.207784955007898467600689403773245, 0.0};
constexpr double wk15[8] = {0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
                            0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
                            0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
                            0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
constexpr double wg7[4] = {0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
                           0.381830050505118944950369775488975, 0.417959183673469387755102040816327};
constexpr Rule kronrod7{4, xk7, wk7, wg3}, kronrod15{8, xk15, wk15, wg7};
// Safety factor of the bound on how far a value between the step nodes can move from them (step_extremes).
constexpr double kReach = 4.0;
// Every value within `reach` of x lies inside [lo, hi] (false while the extremes are NaN).
bool inside(double lo, double hi, double x, double reach) { return lo <= x - reach && x + reach <= hi; }
}  // namespace

DenseStatistics::DenseStatistics(double integral_rtol, int max_segment_steps)
    : rtol_(integral_rtol), max_steps_(max_segment_steps) {
    require(integral_rtol > 0 && integral_rtol < 0.1, "DenseStatistics: integral_rtol expected in (0, 0.1)");
    require(max_segment_steps >= 1, "DenseStatistics: max_segment_steps expected >= 1");
}

int DenseStatistics::add_group(Function f, std::vector<Channel> channels) {
    require(static_cast<bool>(f), "DenseStatistics::add_group: empty function");
    require(!channels.empty(), "DenseStatistics::add_group: at least one channel expected");
    const int n = static_cast<int>(channels.size());
    Group g{std::move(f), std::move(channels), static_cast<int>(min_.size()), false, false};
    for (int i = 0; i < n; ++i) {
        const Channel& c = g.channels[i];
        if (c.extremes == Extremes::RateRoots)
            require(c.rate >= 0 && c.rate < n && c.rate != i,
                    "DenseStatistics::add_group: channel " + std::to_string(i) + ": rate index " +
                        std::to_string(c.rate) + " expected another channel of the group (0.." +
                        std::to_string(n - 1) + ")");
        g.extremes = g.extremes || c.extremes != Extremes::None;
        g.integral = g.integral || c.integral;
    }
    groups_.push_back(std::move(g));
    min_.resize(min_.size() + n, nan);
    max_.resize(max_.size() + n, nan);
    integral_.resize(integral_.size() + n, 0.0);
    error_.resize(error_.size() + n, 0.0);
    return groups_.back().first;
}

void DenseStatistics::set_active(int first, bool active) {
    for (auto& g : groups_)
        if (g.first == first) {
            g.active = active;
            return;
        }
    throw InputError("DenseStatistics::set_active: " + std::to_string(first) + " is not the first channel of a group");
}

void DenseStatistics::reset() {
    std::fill(min_.begin(), min_.end(), nan);
    std::fill(max_.begin(), max_.end(), nan);
    std::fill(integral_.begin(), integral_.end(), 0.0);
    std::fill(error_.begin(), error_.end(), 0.0);
    duration_ = 0.0;
    evaluations_ = 0;
    segment_.clear();
    segment_starts_ = true;
}

void DenseStatistics::observe(const DenseOutput& d) {
    if (!(d.t_end() > d.t_begin()) || groups_.empty()) return;
    if (d.starts_segment() && !segment_.empty()) {  // the previous run ended without closing it
        process_segment(segment_starts_, true);
        segment_.clear();
    }
    if (segment_.empty()) segment_starts_ = d.starts_segment();
    segment_.push_back(d.polynomial());
    duration_ += d.t_end() - d.t_begin();
    if (d.ends_segment() || static_cast<int>(segment_.size()) >= max_steps_) {
        process_segment(segment_starts_, d.ends_segment());
        segment_.clear();
        segment_starts_ = d.ends_segment();
    }
}

void DenseStatistics::evaluate(const Group& g, double t, double* out) {
    // The step holding t (steps tile the segment in order).
    auto it = std::lower_bound(segment_.begin(), segment_.end(), t,
                               [](const StepPolynomial& p, double x) { return p.t_end < x; });
    if (it == segment_.end()) --it;
    it->at(t, q_, v_);
    g.f(t, q_, v_, out);
    ++evaluations_;
}

void DenseStatistics::include(int c, double x) {
    if (!std::isfinite(x)) return;
    if (!(x >= min_[c])) min_[c] = x;  // NaN-aware: the first finite value replaces NaN
    if (!(x <= max_[c])) max_[c] = x;
}

void DenseStatistics::process_segment(bool starts, bool ends) {
    const double A = segment_.front().t_begin, B = segment_.back().t_end;
    auto shift = [](double a, double b) { return std::max(1e-6 * (b - a), 64 * DBL_EPSILON * std::max(std::abs(a), std::abs(b))); };
    for (const Group& g : groups_) {
        if (!g.active) continue;
        if (g.extremes) {
            const int m = static_cast<int>(segment_.size());
            shared_.resize(0);  // the values at the previous step's end, which is this step's start
            for (int j = 0; j < m; ++j) {
                double ta = segment_[j].t_begin, tb = segment_[j].t_end;
                const double e = shift(ta, tb);
                if (tb - ta <= 4 * e) {  // too short to shift its ends inside: the midpoint alone
                    ta = tb = 0.5 * (ta + tb);
                    shared_.resize(0);
                } else {
                    if (j == 0 && starts) ta += e;
                    if (j == m - 1 && ends) tb -= e;
                }
                step_extremes(g, ta, tb);
            }
        }
        if (g.integral) {
            std::vector<double> scale(g.channels.size(), 0.0);
            double a = A;
            for (double t = next_break_ ? next_break_(A) : B; a < B; t = next_break_ ? next_break_(t) : B) {
                const double b = std::min(t, B);
                if (b - a > 64 * DBL_EPSILON * std::abs(b)) {
                    piece_ = b - a;
                    integrate(g, a, b, scale.data(), 0);
                }
                a = b;
            }
        }
    }
}

void DenseStatistics::step_extremes(const Group& g, double ta, double tb) {
    const int n = static_cast<int>(g.channels.size());
    Eigen::Matrix<double, Eigen::Dynamic, 3> y(n, 3);
    const double nodes[3] = {ta, 0.5 * (ta + tb), tb};
    const bool reuse = shared_.size() == n && shared_t_ == ta;
    for (int j = reuse ? 1 : 0; j < 3; ++j) evaluate(g, nodes[j], y.col(j).data());
    if (reuse) y.col(0) = shared_;
    shared_ = y.col(2);
    shared_t_ = tb;
    for (int c = 0; c < n; ++c) {
        const Channel& ch = g.channels[c];
        if (ch.extremes == Extremes::None) continue;
        for (int j = 0; j < 3; ++j) include(g.first + c, y(c, j));
        if (tb == ta) continue;
        if (ch.extremes == Extremes::RateRoots) {
            for (int j = 0; j < 2; ++j) {
                const double r0 = y(ch.rate, j), r1 = y(ch.rate, j + 1);
                if (!(std::isfinite(r0) && std::isfinite(r1) && r0 * r1 < 0)) continue;
                // From the node to the rate's root the value moves by at most max |rate| (t1 - t0), and on
                // this part of a step |rate| stays near max(|r0|, |r1|): a root whose value cannot leave the
                // extremes found so far, with kReach times that margin, cannot change them (not located).
                const double reach = kReach * std::max(std::abs(r0), std::abs(r1)) * (nodes[j + 1] - nodes[j]);
                if (!inside(min_[g.first + c], max_[g.first + c], y(c, j), reach))
                    locate_rate_root(g, c, nodes[j], r0, nodes[j + 1], r1);
            }
            continue;
        }
        const double f0 = y(c, 0), f1 = y(c, 1), f2 = y(c, 2);
        const bool interior = (f1 < f0 && f1 < f2) || (f1 > f0 && f1 > f2);
        if (!interior || !std::isfinite(f0 + f1 + f2)) continue;
        // The vertex value lies near the parabola's, f1 - (f0 - f2)^2 / (8 (f0 - 2 f1 + f2)): if kReach times
        // the larger of the nodes' spread and that rise keeps it inside the extremes so far, it cannot change
        // them (not evaluated).
        const double rise = 0.125 * (f0 - f2) * (f0 - f2) / std::abs(f0 - 2 * f1 + f2);
        const double spread = std::max({f0, f1, f2}) - std::min({f0, f1, f2});
        if (inside(min_[g.first + c], max_[g.first + c], f1, kReach * std::max(spread, rise))) continue;
        // Vertex of the parabola through the three equally spaced nodes.
        const double h = 0.5 * (tb - ta);
        const double t = std::clamp(nodes[1] + 0.5 * h * (f0 - f2) / (f0 - 2 * f1 + f2), ta, tb);
        work_.resize(n);
        evaluate(g, t, work_.data());
        include(g.first + c, work_[c]);
    }
}

// Regula falsi (Illinois) for the zero of channel c's rate between t0 and t1 (rates r0, r1 of opposite
// signs); c's value at the zero joins its extremes.
void DenseStatistics::locate_rate_root(const Group& g, int c, double t0, double r0, double t1, double r1) {
    const int rate = g.channels[c].rate;
    work_.resize(static_cast<Eigen::Index>(g.channels.size()));
    const double tol = 1e-10 * (t1 - t0) + 4 * DBL_EPSILON * std::abs(t1);
    int side = 0;
    double t = 0.5 * (t0 + t1);
    for (int it = 0; it < 60 && t1 - t0 > tol; ++it) {
        t = (t0 * r1 - t1 * r0) / (r1 - r0);
        if (!(t > t0 && t < t1)) t = 0.5 * (t0 + t1);
        evaluate(g, t, work_.data());
        const double r = work_[rate];
        if (r == 0.0 || !std::isfinite(r)) break;
        if ((r > 0) == (r1 > 0)) {
            t1 = t, r1 = r;
            if (side == -1) r0 *= 0.5;
            side = -1;
        } else {
            t0 = t, r0 = r;
            if (side == 1) r1 *= 0.5;
            side = 1;
        }
    }
    evaluate(g, t, work_.data());
    include(g.first + c, work_[c]);
}

// One panel by the 3/7 (points = 7) or 7/15 rule: the Kronrod estimate, the integral of |f|, and an error
// estimate. 7/15: QUADPACK's, |K15 - G7| scaled by the integrand's variation on the panel,
// min(1, (200 |K15 - G7| / var)^1.5) var, which does not refine a smooth integrand whose Gauss and Kronrod
// values already agree to a few digits. 3/7: |K7 - G3| itself, the error of the 3-point Gauss value, an
// upper estimate of the 7-point value's (exact to degree 10 against 5): no such heuristic is needed to make
// it pessimistic.
void DenseStatistics::kronrod(const Group& g, double a, double b, int points, Eigen::VectorXd& k,
                              Eigen::VectorXd& err, Eigen::VectorXd& absf) {
    const Rule& rule = points == 7 ? kronrod7 : kronrod15;
    const int n = static_cast<int>(g.channels.size()), m = 2 * rule.half - 1;
    const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
    Eigen::MatrixXd f(n, m);
    Eigen::VectorXd gauss = Eigen::VectorXd::Zero(n), w(m);
    k.setZero(n);
    absf.setZero(n);
    for (int i = 0, j = 0; i < rule.half; ++i) {
        for (int side = 0; side < (i == rule.half - 1 ? 1 : 2); ++side, ++j) {
            evaluate(g, mid + (side ? -1 : 1) * half * rule.xk[i], f.col(j).data());
            w[j] = rule.wk[i];
            k += rule.wk[i] * f.col(j);
            absf += rule.wk[i] * f.col(j).cwiseAbs();
            if (i % 2 == 1) gauss += rule.wg[i / 2] * f.col(j);
        }
    }
    err.resize(n);
    for (int c = 0; c < n; ++c) {
        const double diff = half * std::abs(k[c] - gauss[c]);
        if (points == 7) {
            err[c] = diff;
            continue;
        }
        const double mean = 0.5 * k[c], var = half * (w.array() * (f.row(c).transpose().array() - mean).abs()).sum();
        err[c] = var > 0 ? var * std::min(1.0, std::pow(200 * diff / var, 1.5)) : diff;
    }
    k *= half;
    absf *= half;
}

// Where the panel may still be bisected, the 3/7 rule, and its halves if it misses the tolerance; on a panel
// that will not be bisected (at max_depth), the 3/7 rule and, if it misses, the 7/15 rule, which is accepted
// with its error estimate. A whole piece that cannot be bisected (max_depth 0) takes the 7/15 rule directly:
// pieces are long (in the planetary sweep 3/7 met the tolerance on 30 % of them, 66 % of the panels after
// three bisections), so 7 + 15 evaluations would mostly replace 15.
void DenseStatistics::integrate(const Group& g, double a, double b, double* scale, int depth) {
    Eigen::VectorXd k, err, absf;
    const int n = static_cast<int>(g.channels.size());
    auto converged = [&]() {
        if (depth == 0) std::copy(absf.data(), absf.data() + n, scale);
        for (int c = 0; c < n; ++c) {
            if (!g.channels[c].integral) continue;
            // Relative to the larger of this panel's and the whole piece's first estimate of |f| (its share
            // of it by length), so that a panel where f nearly vanishes is not refined for nothing.
            const double s = std::max(absf[c], scale[c] * (b - a) / piece_);
            if (!(err[c] <= rtol_ * s || !std::isfinite(k[c]))) return false;
        }
        return true;
    };
    const bool leaf = depth >= max_depth_ || !(b - a > 64 * DBL_EPSILON * std::abs(b));
    bool ok = false;
    if (!(leaf && depth == 0)) {
        kronrod(g, a, b, 7, k, err, absf);
        ok = converged();
    }
    if (!ok && leaf) {
        kronrod(g, a, b, 15, k, err, absf);
        ok = converged();
    }
    if (!ok && !leaf) {
        const double m = 0.5 * (a + b);
        integrate(g, a, m, scale, depth + 1);
        integrate(g, m, b, scale, depth + 1);
        return;
    }
    for (int c = 0; c < n; ++c) {
        if (!g.channels[c].integral) continue;
        integral_[g.first + c] += k[c];
        error_[g.first + c] += err[c];
    }
}

}  // namespace tribodyn::dynamics

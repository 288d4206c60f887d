#include "tribodyn/hypoid/mesh_data.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <optional>
#include <set>
#include <sstream>
#include <toml++/toml.h>

#include "tribodyn/errors.hpp"
#include "tribodyn/io/printable.hpp"
#include "tribodyn/io/text_file.hpp"
#include "tribodyn/io/text_limits.hpp"

namespace tribodyn::hypoid {

namespace {
/// q(s) and dq/ds together; cos(n w), sin(n w) by the angle-addition recurrence (one sin/cos pair per
/// evaluation; the rounding growth over <= 128 harmonics is ~1e-14).
void evaluate(const FourierSeries& f, double s, double& value, double& derivative) {
    value = f.mean();
    derivative = 0.0;
    const double c1 = std::cos(2 * M_PI * s), s1 = std::sin(2 * M_PI * s);
    double cn = 1.0, sn = 0.0;
    for (size_t n = 1; n < f.cos.size(); ++n) {
        const double c = cn * c1 - sn * s1;
        sn = sn * c1 + cn * s1;
        cn = c;
        value += f.cos[n] * cn + f.sin[n] * sn;
        derivative += 2 * M_PI * double(n) * (f.sin[n] * cn - f.cos[n] * sn);
    }
}
}  // namespace

double FourierSeries::value(double s) const {
    double v, d;
    evaluate(*this, s, v, d);
    return v;
}

double FourierSeries::derivative(double s) const {
    double v, d;
    evaluate(*this, s, v, d);
    return d;
}

namespace {
const char* kSeries[] = {"stiffness", "static_error", "loa_x", "loa_y", "loa_z", "pinion_arm", "gear_arm"};
const char* kPair[] = {"load_share", "radius_x", "radius_y", "entrainment_angle", "rolling_speed",
                       "sliding_speed", "pinion_friction_arm", "gear_friction_arm", "sliding_x", "sliding_y",
                       "sliding_z"};
constexpr int kPairColumns = 11;

std::string num(double x) {
    std::ostringstream s;
    s.precision(10);
    s << x;
    return s.str();
}
}  // namespace

/// Parsing with "file:line: key 'k': ..." errors; a friend of MeshData. Every problem of the file is reported
/// at once, a line each in the order of their lines (as CaseReader does for case files): a value that
/// cannot be read is recorded and the checks that need it are skipped (no cascades); one problem per key.
struct MeshDataReader {
    using Values = std::optional<std::vector<double>>;
    std::string src;
    PairInterpolation interpolation;
    toml::table root;
    mutable std::vector<std::pair<int, std::string>> problems;  ///< (line, INT_MAX when none; text)
    mutable std::set<std::string> failed;

    void report(const toml::node* n, const std::string& key, const std::string& msg) const {
        if (!failed.insert(key).second) return;  // the key's first problem stands for it
        const int line = n ? int(n->source().begin.line) : INT_MAX;
        std::ostringstream s;
        s << src;
        if (n) s << ":" << line;
        s << ": key '" << key << "': " << msg;
        problems.emplace_back(line, s.str());
    }
    /// Reports at the array element i of key.
    void report_at(const std::string& key, size_t i, const std::string& msg) const {
        const toml::node* n = node(key);
        const toml::node* e = (n && n->as_array() && i < n->as_array()->size()) ? n->as_array()->get(i) : n;
        report(e, key, "element " + std::to_string(i) + ": " + msg);
    }
    /// problem(i) is empty when element i of key is fine; the first bad element is reported (with how many
    /// more fail the same check). True when every element is fine.
    template <class Problem>
    bool each(const std::string& key, size_t n, Problem problem) const {
        size_t first = 0, bad = 0;
        std::string what;
        for (size_t i = 0; i < n; ++i) {
            std::string p = problem(i);
            if (p.empty()) continue;
            if (bad++ == 0) first = i, what = std::move(p);
        }
        if (bad > 1) what += " (and " + std::to_string(bad - 1) + " more elements)";
        if (bad) report_at(key, first, what);
        return bad == 0;
    }

    const toml::node* node(const std::string& key) const { return root.at_path(key).node(); }
    const toml::node* need(const std::string& key) const {
        const toml::node* n = node(key);
        if (!n) report(nullptr, key, "required key missing");
        return n;
    }
    std::optional<long> integer(const std::string& key, long lo, long hi) const {
        const toml::node* n = need(key);
        if (!n) return {};
        auto v = n->value<int64_t>();
        if (!n->is_integer() || !v) return report(n, key, "expected an integer"), std::nullopt;
        if (*v < lo || *v > hi)
            return report(n, key, num(double(*v)) + " outside [" + num(lo) + ", " + num(hi) + "]"), std::nullopt;
        return long(*v);
    }
    std::optional<double> number(const std::string& key, double lo, double hi) const {
        const toml::node* n = need(key);
        if (!n) return {};
        auto v = n->value<double>();
        if (!v || !(n->is_floating_point() || n->is_integer())) return report(n, key, "expected a number"), std::nullopt;
        if (!std::isfinite(*v) || *v <= lo || *v > hi)
            return report(n, key, num(*v) + " outside (" + num(lo) + ", " + num(hi) + "]"), std::nullopt;
        return *v;
    }
    Values array(const std::string& key) const {
        const toml::node* n = need(key);
        if (!n) return {};
        const toml::array* a = n->as_array();
        if (!a || a->empty()) return report(n, key, "expected a non-empty array of numbers"), std::nullopt;
        std::vector<double> out;
        for (size_t i = 0; i < a->size(); ++i) {
            const toml::node& e = *a->get(i);
            auto v = e.value<double>();
            if (!v || !(e.is_floating_point() || e.is_integer()) || !std::isfinite(*v))
                return report(&e, key, "element " + std::to_string(i) + " is not a finite number"), std::nullopt;
            out.push_back(*v);
        }
        return out;
    }

    /// A grid from 0 to `end` (within tol), strictly increasing, at least `min_size` points.
    Values abscissa(const std::string& key, size_t min_size, double end, double tol, const std::string& end_name) const {
        Values x = array(key);
        if (!x) return {};
        if (x->size() < min_size)
            return report(node(key), key, "at least " + std::to_string(min_size) + " points expected"), std::nullopt;
        if (x->front() != 0.0) return report_at(key, 0, "expected 0"), std::nullopt;
        if (std::abs(x->back() - end) > tol)
            return report_at(key, x->size() - 1, "expected " + end_name + ", got " + num(x->back())), std::nullopt;
        const auto& v = *x;
        if (!each(key, v.size(), [&](size_t i) { return i == 0 || v[i] > v[i - 1] ? "" : "values must increase strictly"; }))
            return {};
        return x;
    }
    /// An array with one value per point of the grid `grid_key` (checked whenever the grid is an array, even one
    /// with bad values: its size is still what the columns must have).
    Values column(const std::string& key, const std::string& grid_key) const {
        Values v = array(key);
        const toml::node* g = node(grid_key);
        const toml::array* grid = g ? g->as_array() : nullptr;
        if (v && grid && !grid->empty() && v->size() != grid->size())
            return report(node(key), key, "expected " + std::to_string(grid->size()) + " values (one per point of " +
                                              grid_key + "), got " + std::to_string(v->size())), std::nullopt;
        return v;
    }
    static bool all(std::initializer_list<const Values*> values) {
        for (const Values* v : values)
            if (!*v) return false;
        return true;
    }

    /// The ranges of the mesh samples (q: index in kSeries); empty when x is fine.
    static std::string sample_range(int q, double x) {
        if (q == 0 && !(x >= 1e6 && x <= 1e12))
            return "mesh stiffness " + num(x) + " N/m outside [1e6, 1e12] (1e12: the rigid-teeth limit)";
        if (q == 1 && std::abs(x) > 1e-3) return "static transmission error " + num(x) + " m outside [-1e-3, 1e-3]";
        if ((q == 5 || q == 6) && !(x > 0 && x <= 1.0)) return "moment arm " + num(x) + " m outside (0, 1]";
        return "";
    }
    /// The ranges of the pair tables (q: index in kPair); empty when x is fine.
    static std::string pair_range(int q, double x) {
        switch (q) {
            case 0: return x >= 0 && x <= 1 ? "" : num(x) + " outside [0, 1]";
            case 1: case 2: return x > 0 && x <= 10 ? "" : num(x) + " outside (0, 10] m";
            case 3: return std::abs(x) <= M_PI / 2 ? "" : num(x) + " outside [-pi/2, pi/2] rad";
            case 4: return x > 0 && x <= 1 ? "" : num(x) + " outside (0, 1] m/rad";
            case 8: case 9: case 10: return std::abs(x) <= 1 ? "" : num(x) + " outside [-1, 1]";
            default: return x >= 0 && x <= 1 ? "" : num(x) + " outside [0, 1] m";
        }
    }

    MeshData read() const {
        if (root.empty())
            throw InputError(src + ": empty: expected hypoid mesh data (keys schema, kind, pinion_teeth, ..., tables "
                                   "mesh and pair: docs/hypoid.md)");
        if (const auto schema = integer("schema", 1, 2); schema && *schema != 2)
            report(node("schema"), "schema",
                   "expected 2 (schema 1 has no pair.sliding_x/y/z: regenerate with scripts/make_hypoid_mesh_data.py)");
        if (const toml::node* kind = need("kind"); kind && kind->value<std::string>().value_or("") != "hypoid_mesh_data")
            report(kind, "kind", "expected \"hypoid_mesh_data\"");
        const auto zp = integer("pinion_teeth", 3, 100);
        const auto zg = integer("gear_teeth", zp.value_or(3), 300);
        const auto eps = number("contact_ratio", 1.0, 4.0);
        const double ratio = zp && zg ? double(*zg) / double(*zp) : 0.0;  // used only when both were read

        // Fourier series
        std::optional<FourierSeries> series[7];
        for (int q = 0; q < 7; ++q) {
            const std::string base = std::string("mesh.") + kSeries[q];
            const Values c = array(base + ".cos"), s = array(base + ".sin");
            if (!c || !s) continue;
            if (c->size() != s->size())
                report(node(base + ".sin"), base + ".sin",
                       "expected as many coefficients as cos (" + std::to_string(c->size()) + "), got " +
                           std::to_string(s->size()));
            else if (c->size() > 129)
                report(node(base + ".cos"), base + ".cos", "at most 128 harmonics expected");
            else if ((*s)[0] != 0.0)
                report_at(base + ".sin", 0, "the n = 0 sine coefficient must be 0");
            else
                series[q] = FourierSeries{*c, *s};
        }

        // Samples: periodicity, ranges, and the series reproduce them
        const Values s = abscissa("mesh.samples.s", 4, 1.0, 1e-12, "1 (the sample repeating s = 0)");
        Values samples[7];
        for (int q = 0; q < 7; ++q) {
            const std::string key = std::string("mesh.samples.") + kSeries[q];
            Values v = column(key, "mesh.samples.s");
            if (!v) continue;
            const auto& x = *v;
            double scale = 0.0;
            for (double e : x) scale = std::max(scale, std::abs(e));
            const double floor = (q == 1) ? 1e-7 : 0.0;  // static error: 0.1 um absolute floor
            const double tol_periodic = 1e-9 * std::max(scale, floor) + 1e-300;
            if (std::abs(x.back() - x.front()) > tol_periodic) {
                report_at(key, x.size() - 1, "not periodic: the s = 1 sample " + num(x.back()) +
                                                 " differs from the s = 0 sample " + num(x.front()));
                continue;
            }
            if (!each(key, x.size(), [&](size_t i) { return sample_range(q, x[i]); })) continue;
            const double tol_fit = 1e-3 * std::max(scale, floor);
            if (s && series[q] && !each(key, x.size(), [&](size_t i) {
                    const double fit = series[q]->value((*s)[i]);
                    return std::abs(fit - x[i]) <= tol_fit ? std::string()
                                                            : "the Fourier series gives " + num(fit) + " at s = " +
                                                                  num((*s)[i]) + ", the sample is " + num(x[i]) +
                                                                  " (tolerance " + num(tol_fit) + ")";
                }))
                continue;
            samples[q] = std::move(v);
        }
        if (s && all({&samples[2], &samples[3], &samples[4]})) {
            const auto &nx = *samples[2], &ny = *samples[3], &nz = *samples[4];
            each("mesh.samples.loa_x", s->size(), [&](size_t i) {
                const double norm = std::sqrt(nx[i] * nx[i] + ny[i] * ny[i] + nz[i] * nz[i]);
                return std::abs(norm - 1.0) <= 1e-3 ? "" : "line of action |n| = " + num(norm) + ", expected 1 within 1e-3";
            });
        }
        if (s && zp && zg && all({&samples[5], &samples[6]})) {
            const auto &rp = *samples[5], &rg = *samples[6];
            each("mesh.samples.gear_arm", s->size(), [&](size_t i) {
                return std::abs(rg[i] / (rp[i] * ratio) - 1.0) <= 0.01
                           ? ""
                           : "gear_arm / pinion_arm = " + num(rg[i] / rp[i]) + ", expected the tooth ratio " +
                                 num(ratio) + " within 1 % (conjugate action)";
            });
        }

        // Pair tables
        const Values u = eps ? abscissa("pair.u", 3, *eps, 1e-9, "contact_ratio = " + num(*eps)) : Values{};
        Values columns[kPairColumns];
        for (int q = 0; q < kPairColumns; ++q) {
            const std::string key = std::string("pair.") + kPair[q];
            Values v = column(key, "pair.u");
            if (v && each(key, v->size(), [&](size_t i) { return pair_range(q, (*v)[i]); })) columns[q] = std::move(v);
        }
        const auto& [share, rx, ry, angle, roll, slide, fp, fg, sx, sy, sz] = columns;
        // Friction power consistency: f v_s = f (R_fp w_p - R_fg w_g) => R_fp - R_fg / ratio = v_s / w_p.
        if (u && zp && zg && all({&fp, &fg, &slide}))
            each("pair.gear_friction_arm", u->size(), [&](size_t i) {
                const double implied = (*fp)[i] - (*fg)[i] / ratio;
                return std::abs(implied - (*slide)[i]) <= 0.01 * (*slide)[i] + 1e-6
                           ? ""
                           : "pinion_friction_arm - gear_friction_arm / ratio = " + num(implied) +
                                 " m/rad, expected sliding_speed = " + num((*slide)[i]) + " within 1 % (friction power)";
            });
        // Sliding direction: a unit vector in the tangent plane of the contact (normal to the line of action
        // of the mesh phase the pair sits at, s = frac(u)), so that friction does no work along the normal.
        if (u && all({&sx, &sy, &sz}) && series[2] && series[3] && series[4]) {
            auto t = [&](size_t i) { return Eigen::Vector3d((*sx)[i], (*sy)[i], (*sz)[i]); };
            const bool unit = each("pair.sliding_x", u->size(), [&](size_t i) {
                return std::abs(t(i).norm() - 1.0) <= 1e-3
                           ? "" : "sliding direction |t| = " + num(t(i).norm()) + ", expected 1 within 1e-3";
            });
            if (unit)
                each("pair.sliding_x", u->size(), [&](size_t i) {
                    const double x = (*u)[i];
                    const Eigen::Vector3d n(series[2]->value(x), series[3]->value(x), series[4]->value(x));
                    const double c = t(i).dot(n.normalized());
                    return std::abs(c) <= 1e-2 ? "" : "sliding direction . line of action = " + num(c) +
                                                          ", expected 0 within 1e-2 (friction acts in the tangent plane)";
                });
        }
        if (share && (share->front() > 1e-6 || share->back() > 1e-6))
            report(node("pair.load_share"), "pair.load_share",
                   "a pair must enter and leave contact unloaded (first and last values 0)");
        // The partition of unity is a property of the data: checked on the linear interpolation of the shares
        // (which is the data's own sum at every phase), whichever interpolation the runs use. The shares of
        // all pairs in contact must sum to 1 at every phase (a periodic partition of unity).
        if (u && s && share && !failed.count("pair.load_share")) {
            PairTable shares(*u, PairInterpolation::Linear);
            shares.add(*share);
            const int pairs = int(std::ceil(*eps - 1e-12));  // MeshData::max_pairs()
            for (size_t i = 0; i + 1 < s->size(); ++i) {
                double sum = 0.0;
                for (int j = 0; j < pairs; ++j) sum += shares.at(0, (*s)[i] + j);
                if (std::abs(sum - 1.0) > 1e-3) {
                    report(node("pair.load_share"), "pair.load_share",
                           "the pairs in contact share " + num(sum) + " of the load at s = " + num((*s)[i]) +
                               ", expected 1 within 1e-3");
                    break;
                }
            }
        }
        throw_problems();

        MeshData d;
        d.source_ = src;
        d.zp_ = int(*zp);
        d.zg_ = int(*zg);
        d.eps_ = *eps;
        FourierSeries* dst[] = {&d.k_, &d.e_, &d.nx_, &d.ny_, &d.nz_, &d.rp_, &d.rg_};
        for (int q = 0; q < 7; ++q) *dst[q] = std::move(*series[q]);
        d.samples_s_ = *s;
        for (int q = 0; q < 7; ++q) d.samples_.emplace_back(kSeries[q], std::move(*samples[q]));
        d.table_ = PairTable(*u, interpolation);
        for (auto& c : columns) d.table_.add(std::move(*c));  // column index = position in kPair
        return d;
    }

    /// InputError listing every problem (a line each, in line order), if any.
    void throw_problems() const {
        if (problems.empty()) return;
        auto sorted = problems;
        std::stable_sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
        std::string all;
        for (const auto& p : sorted) all += (all.empty() ? "" : "\n") + p.second;
        throw InputError(all);
    }
};

int MeshData::max_pairs() const { return int(std::ceil(eps_ - 1e-12)); }

const std::vector<double>& MeshData::samples(const std::string& name) const {
    for (const auto& [n, v] : samples_)
        if (n == name) return v;
    throw InputError("hypoid mesh data: unknown sampled quantity '" + name + "'");
}

MeshPoint MeshData::at(double s) const {
    // All seven series at once: one sin/cos pair and one harmonic recurrence (called several times per
    // right-hand side: the mesh force, the friction, the roots).
    const FourierSeries* f[7] = {&k_, &e_, &nx_, &ny_, &nz_, &rp_, &rg_};
    double v[7], de = 0.0;
    for (int q = 0; q < 7; ++q) v[q] = f[q]->mean();
    size_t harmonics = 0;
    for (const FourierSeries* x : f) harmonics = std::max(harmonics, x->cos.size());
    const double c1 = std::cos(2 * M_PI * s), s1 = std::sin(2 * M_PI * s);
    double cn = 1.0, sn = 0.0;
    for (size_t n = 1; n < harmonics; ++n) {
        const double c = cn * c1 - sn * s1;
        sn = sn * c1 + cn * s1;
        cn = c;
        for (int q = 0; q < 7; ++q)
            if (n < f[q]->cos.size()) v[q] += f[q]->cos[n] * cn + f[q]->sin[n] * sn;
        if (n < e_.cos.size()) de += 2 * M_PI * double(n) * (e_.sin[n] * cn - e_.cos[n] * sn);
    }
    MeshPoint p{};
    p.stiffness_N_m = v[0];
    p.static_error_m = v[1];
    p.static_error_rate_m = de;
    p.direction = Eigen::Vector3d(v[2], v[3], v[4]).normalized();
    p.pinion_arm_m = v[5];
    p.gear_arm_m = v[6];
    return p;
}

namespace {
// Pair state at engagement u from the table's columns (the cursor located at u), load share as tabulated.
PairState pair_at(const PairTable& table, double u) {
    PairState p;
    p.engagement = u;
    const PairTable::Cursor c = table.locate(u);  // one search for all columns
    if (!c.inside) return p;
    auto at = [&](int column) { return table.value(c, column); };
    p.load_share = at(0);
    p.radius_x_m = at(1);
    p.radius_y_m = at(2);
    p.entrainment_angle_rad = at(3);
    p.rolling_speed_per_rad_m = at(4);
    p.sliding_speed_per_rad_m = at(5);
    p.pinion_friction_arm_m = at(6);
    p.gear_friction_arm_m = at(7);
    const Eigen::Vector3d t(at(8), at(9), at(10));
    if (p.load_share > 0) p.sliding_direction = t.normalized();  // interpolated: renormalised
    return p;
}
}  // namespace

PairState MeshData::pair(double s, int j) const {
    PairState p = pair_at(table_, (s - std::floor(s)) + j);
    if (table_.kind() == PairInterpolation::MonotoneCubic && p.load_share > 0) {
        // Interpolated shares of the pairs in contact sum to 1 at the nodes only (a linear interpolation
        // keeps the sum between them, a cubic does not): divide by the sum, so the load is partitioned.
        double sum = 0.0;
        for (int k = 0; k < max_pairs(); ++k) sum += table_.at(0, p.engagement - j + k);
        p.load_share /= sum;
    }
    return p;
}

void MeshData::pairs(double s, PairState* out) const {
    const double f = s - std::floor(s);
    double sum = 0.0;
    for (int j = 0; j < max_pairs(); ++j) {
        out[j] = pair_at(table_, f + j);
        sum += out[j].load_share;  // the same sum as pair()'s: the tabulated shares at f + k
    }
    if (table_.kind() == PairInterpolation::MonotoneCubic)
        for (int j = 0; j < max_pairs(); ++j)
            if (out[j].load_share > 0) out[j].load_share /= sum;
}

MeshData MeshData::from_string(const std::string& text, const std::string& source_name,
                               PairInterpolation interpolation) {
    MeshDataReader r{source_name, interpolation, {}};
    io::check_text_limits(text, source_name);
    try {
        r.root = toml::parse(text, source_name);
    } catch (const toml::parse_error& e) {
        std::ostringstream s;
        s << source_name << ":" << e.source().begin.line << ":" << e.source().begin.column << ": "
          << io::printable(e.description());
        throw InputError(s.str());
    }
    return r.read();
}

MeshData MeshData::from_file(const std::string& path, PairInterpolation interpolation) {
    return from_string(io::read_text_file(path, "hypoid mesh data"), path, interpolation);
}

}  // namespace tribodyn::hypoid

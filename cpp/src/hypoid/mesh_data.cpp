#include "tribodyn/hypoid/mesh_data.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <toml++/toml.h>

#include "tribodyn/errors.hpp"
#include "tribodyn/io/printable.hpp"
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

/// Parsing with file:line:key errors; a friend of MeshData.
struct MeshDataReader {
    std::string src;
    PairInterpolation interpolation;
    toml::table root;

    [[noreturn]] void fail(const toml::node* n, const std::string& key, const std::string& msg) const {
        std::ostringstream s;
        s << src;
        if (n) s << ":" << n->source().begin.line;
        s << ": key '" << key << "': " << msg;
        throw InputError(s.str());
    }
    const toml::node* node(const std::string& key) const {
        return root.at_path(key).node();
    }
    const toml::node& need(const std::string& key) const {
        const toml::node* n = node(key);
        if (!n) fail(nullptr, key, "required key missing");
        return *n;
    }
    long integer(const std::string& key, long lo, long hi) const {
        const toml::node& n = need(key);
        auto v = n.value<int64_t>();
        if (!n.is_integer() || !v) fail(&n, key, "expected an integer");
        if (*v < lo || *v > hi) fail(&n, key, num(double(*v)) + " outside [" + num(lo) + ", " + num(hi) + "]");
        return long(*v);
    }
    double number(const std::string& key, double lo, double hi) const {
        const toml::node& n = need(key);
        auto v = n.value<double>();
        if (!v || !(n.is_floating_point() || n.is_integer())) fail(&n, key, "expected a number");
        if (!std::isfinite(*v) || *v <= lo || *v > hi)
            fail(&n, key, num(*v) + " outside (" + num(lo) + ", " + num(hi) + "]");
        return *v;
    }
    std::vector<double> array(const std::string& key) const {
        const toml::node& n = need(key);
        const toml::array* a = n.as_array();
        if (!a || a->empty()) fail(&n, key, "expected a non-empty array of numbers");
        std::vector<double> out;
        for (size_t i = 0; i < a->size(); ++i) {
            const toml::node& e = *a->get(i);
            auto v = e.value<double>();
            if (!v || !(e.is_floating_point() || e.is_integer()) || !std::isfinite(*v))
                fail(&e, key, "element " + std::to_string(i) + " is not a finite number");
            out.push_back(*v);
        }
        return out;
    }
    /// Fails at the array element i of key.
    [[noreturn]] void fail_at(const std::string& key, size_t i, const std::string& msg) const {
        const toml::node* n = node(key);
        const toml::node* e = (n && n->as_array() && i < n->as_array()->size()) ? n->as_array()->get(i) : n;
        fail(e, key, "element " + std::to_string(i) + ": " + msg);
    }

    /// A grid from 0 to `end` (within tol), strictly increasing, at least `min_size` points.
    std::vector<double> abscissa(const std::string& key, size_t min_size, double end, double tol,
                                 const std::string& end_name) const {
        std::vector<double> x = array(key);
        if (x.size() < min_size) fail(node(key), key, "at least " + std::to_string(min_size) + " points expected");
        if (x.front() != 0.0) fail_at(key, 0, "expected 0");
        if (std::abs(x.back() - end) > tol) fail_at(key, x.size() - 1, "expected " + end_name + ", got " + num(x.back()));
        for (size_t i = 1; i < x.size(); ++i)
            if (!(x[i] > x[i - 1])) fail_at(key, i, "values must increase strictly");
        return x;
    }
    /// An array with one value per grid point.
    std::vector<double> column(const std::string& key, size_t size) const {
        std::vector<double> v = array(key);
        if (v.size() != size)
            fail(node(key), key, "expected " + std::to_string(size) + " values (one per grid point), got " +
                                     std::to_string(v.size()));
        return v;
    }

    MeshData read() const {
        MeshData d;
        d.source_ = src;
        if (integer("schema", 1, 2) != 2)
            fail(node("schema"), "schema",
                 "expected 2 (schema 1 has no pair.sliding_x/y/z: regenerate with scripts/make_hypoid_mesh_data.py)");
        const toml::node& kind = need("kind");
        if (kind.value<std::string>().value_or("") != "hypoid_mesh_data")
            fail(&kind, "kind", "expected \"hypoid_mesh_data\"");
        d.zp_ = int(integer("pinion_teeth", 3, 100));
        d.zg_ = int(integer("gear_teeth", d.zp_, 300));
        d.eps_ = number("contact_ratio", 1.0, 4.0);
        const double ratio = d.ratio();

        // Fourier series
        FourierSeries* dst[] = {&d.k_, &d.e_, &d.nx_, &d.ny_, &d.nz_, &d.rp_, &d.rg_};
        for (int q = 0; q < 7; ++q) {
            const std::string base = std::string("mesh.") + kSeries[q];
            FourierSeries f{array(base + ".cos"), array(base + ".sin")};
            if (f.cos.size() != f.sin.size())
                fail(node(base + ".sin"), base + ".sin",
                     "expected as many coefficients as cos (" + std::to_string(f.cos.size()) + "), got " +
                         std::to_string(f.sin.size()));
            if (f.cos.size() > 129) fail(node(base + ".cos"), base + ".cos", "at most 128 harmonics expected");
            if (f.sin[0] != 0.0) fail_at(base + ".sin", 0, "the n = 0 sine coefficient must be 0");
            *dst[q] = f;
        }

        // Samples: periodicity, ranges, and the series reproduce them
        d.samples_s_ = abscissa("mesh.samples.s", 4, 1.0, 1e-12, "1 (the sample repeating s = 0)");
        const auto& s = d.samples_s_;
        for (int q = 0; q < 7; ++q) {
            const std::string key = std::string("mesh.samples.") + kSeries[q];
            std::vector<double> v = column(key, s.size());
            double scale = 0.0;
            for (double x : v) scale = std::max(scale, std::abs(x));
            const double floor = (q == 1) ? 1e-7 : 0.0;  // static error: 0.1 um absolute floor
            const double tol_periodic = 1e-9 * std::max(scale, floor) + 1e-300;
            if (std::abs(v.back() - v.front()) > tol_periodic)
                fail_at(key, v.size() - 1,
                        "not periodic: the s = 1 sample " + num(v.back()) + " differs from the s = 0 sample " +
                            num(v.front()));
            const double tol_fit = 1e-3 * std::max(scale, floor);
            for (size_t i = 0; i < v.size(); ++i) {
                const double fit = dst[q]->value(s[i]);
                if (std::abs(fit - v[i]) > tol_fit)
                    fail_at(key, i, "the Fourier series gives " + num(fit) + " at s = " + num(s[i]) +
                                        ", the sample is " + num(v[i]) + " (tolerance " + num(tol_fit) + ")");
                const double x = v[i];
                if (q == 0 && !(x >= 1e6 && x <= 1e12))
                    fail_at(key, i, "mesh stiffness " + num(x) + " N/m outside [1e6, 1e12] (1e12: the rigid-teeth limit)");
                if (q == 1 && std::abs(x) > 1e-3)
                    fail_at(key, i, "static transmission error " + num(x) + " m outside [-1e-3, 1e-3]");
                if ((q == 5 || q == 6) && !(x > 0 && x <= 1.0))
                    fail_at(key, i, "moment arm " + num(x) + " m outside (0, 1]");
            }
            d.samples_.emplace_back(kSeries[q], std::move(v));
        }
        const auto& nx = d.samples("loa_x");
        const auto& ny = d.samples("loa_y");
        const auto& nz = d.samples("loa_z");
        const auto& rp = d.samples("pinion_arm");
        const auto& rg = d.samples("gear_arm");
        for (size_t i = 0; i < s.size(); ++i) {
            const double norm = std::sqrt(nx[i] * nx[i] + ny[i] * ny[i] + nz[i] * nz[i]);
            if (std::abs(norm - 1.0) > 1e-3)
                fail_at("mesh.samples.loa_x", i, "line of action |n| = " + num(norm) + ", expected 1 within 1e-3");
            if (std::abs(rg[i] / (rp[i] * ratio) - 1.0) > 0.01)
                fail_at("mesh.samples.gear_arm", i,
                        "gear_arm / pinion_arm = " + num(rg[i] / rp[i]) + ", expected the tooth ratio " +
                            num(ratio) + " within 1 % (conjugate action)");
        }

        // Pair tables
        const std::vector<double> u = abscissa("pair.u", 3, d.eps_, 1e-9, "contact_ratio = " + num(d.eps_));
        std::vector<double> columns[kPairColumns];
        auto& [share, rx, ry, angle, roll, slide, fp, fg, sx, sy, sz] = columns;
        for (int q = 0; q < kPairColumns; ++q) {
            const std::string key = std::string("pair.") + kPair[q];
            std::vector<double> v = column(key, u.size());
            for (size_t i = 0; i < v.size(); ++i) {
                const double x = v[i];
                bool ok = true;
                std::string range;
                switch (q) {
                    case 0: ok = x >= 0 && x <= 1; range = "[0, 1]"; break;
                    case 1: case 2: ok = x > 0 && x <= 10; range = "(0, 10] m"; break;
                    case 3: ok = std::abs(x) <= M_PI / 2; range = "[-pi/2, pi/2] rad"; break;
                    case 4: ok = x > 0 && x <= 1; range = "(0, 1] m/rad"; break;
                    case 8: case 9: case 10: ok = std::abs(x) <= 1; range = "[-1, 1]"; break;
                    default: ok = x >= 0 && x <= 1; range = "[0, 1] m"; break;
                }
                if (!ok) fail_at(key, i, num(x) + " outside " + range);
            }
            columns[q] = std::move(v);
        }
        // Friction power consistency: f v_s = f (R_fp w_p - R_fg w_g) => R_fp - R_fg / ratio = v_s / w_p.
        for (size_t i = 0; i < u.size(); ++i) {
            const double implied = fp[i] - fg[i] / ratio;
            if (std::abs(implied - slide[i]) > 0.01 * slide[i] + 1e-6)
                fail_at("pair.gear_friction_arm", i,
                        "pinion_friction_arm - gear_friction_arm / ratio = " + num(implied) +
                            " m/rad, expected sliding_speed = " + num(slide[i]) + " within 1 % (friction power)");
        }
        // Sliding direction: a unit vector in the tangent plane of the contact (normal to the line of action
        // of the mesh phase the pair sits at, s = frac(u)), so that friction does no work along the normal.
        for (size_t i = 0; i < u.size(); ++i) {
            const Eigen::Vector3d t(sx[i], sy[i], sz[i]);
            if (std::abs(t.norm() - 1.0) > 1e-3)
                fail_at("pair.sliding_x", i, "sliding direction |t| = " + num(t.norm()) + ", expected 1 within 1e-3");
            const Eigen::Vector3d n(d.nx_.value(u[i]), d.ny_.value(u[i]), d.nz_.value(u[i]));
            if (std::abs(t.dot(n.normalized())) > 1e-2)
                fail_at("pair.sliding_x", i,
                        "sliding direction . line of action = " + num(t.dot(n.normalized())) +
                            ", expected 0 within 1e-2 (friction acts in the tangent plane)");
        }
        if (share.front() > 1e-6 || share.back() > 1e-6)
            fail(node("pair.load_share"), "pair.load_share",
                 "a pair must enter and leave contact unloaded (first and last values 0)");
        // The partition of unity is a property of the data: checked on the linear interpolation of the shares
        // (which is the data's own sum at every phase), whichever interpolation the runs use.
        PairTable shares(u, PairInterpolation::Linear);
        shares.add(share);
        d.table_ = PairTable(u, interpolation);
        for (auto& c : columns) d.table_.add(std::move(c));  // column index = position in kPair
        // The shares of all pairs in contact must sum to 1 at every phase (a periodic partition of unity).
        for (size_t i = 0; i + 1 < s.size(); ++i) {
            double sum = 0.0;
            for (int j = 0; j < d.max_pairs(); ++j) sum += shares.at(0, s[i] + j);
            if (std::abs(sum - 1.0) > 1e-3)
                fail(node("pair.load_share"), "pair.load_share",
                     "the pairs in contact share " + num(sum) + " of the load at s = " + num(s[i]) +
                         ", expected 1 within 1e-3");
        }
        return d;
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
    std::ifstream f(path);
    require(f.good(), "hypoid mesh data: cannot open '" + path + "'");
    std::stringstream ss;
    ss << f.rdbuf();
    return from_string(ss.str(), path, interpolation);
}

}  // namespace tribodyn::hypoid

// Hypoid mesh data: the loader reproduces the tabulated values from the Fourier series, checks
// periodicity, ranges, the conjugate moment arms and the load-share partition, and names file:line:key.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#include "tribodyn/errors.hpp"
#include "tribodyn/hypoid/mesh_data.hpp"

using tribodyn::InputError;
using tribodyn::hypoid::MeshData;

namespace {
std::string list(const std::vector<double>& v) {
    std::ostringstream s;
    s.precision(17);
    s << "[";
    for (size_t i = 0; i < v.size(); ++i) s << (i ? ", " : "") << v[i];
    s << "]";
    return s.str();
}
}  // namespace

/// A small valid data set (used by the pair tests too): constant stiffness k, static error
/// e(s) = e1 cos(2 pi s), constant line of action n, conjugate arms R_g = (Z_g/Z_p) R_p, contact ratio 2
/// with load share sin^2(pi u / 2) (two pairs always share: sin^2 + cos^2 = 1), constant sliding direction
/// normal to n (n not along y).
std::string hypoid_test_mesh_text(double k, double e1, double Rp, int zp, int zg, const double n[3]) {
    const int N = 16;
    std::vector<double> s, ks, es, nx, ny, nz, rp, rg;
    for (int i = 0; i <= N; ++i) {
        const double x = double(i) / N;
        s.push_back(x);
        ks.push_back(k);
        es.push_back(e1 * std::cos(2 * M_PI * x));
        nx.push_back(n[0]); ny.push_back(n[1]); nz.push_back(n[2]);
        rp.push_back(Rp);
        rg.push_back(Rp * zg / zp);
    }
    es.back() = es.front();  // exactly periodic
    // sliding direction: the unit vector normal to n in the plane of n and y (n x y, normalised)
    const double tn = std::sqrt(n[0] * n[0] + n[2] * n[2]);
    std::vector<double> u, share, rx, ry, ang, roll, slide, fp, fg, sx, sy, sz;
    for (int i = 0; i <= 8; ++i) {
        const double x = 2.0 * i / 8;
        u.push_back(x);
        share.push_back(i == 0 || i == 8 ? 0.0 : std::pow(std::sin(M_PI * x / 2), 2));
        rx.push_back(0.015); ry.push_back(0.3); ang.push_back(0.7);
        roll.push_back(0.02); slide.push_back(0.008); fp.push_back(0.02); fg.push_back(0.012 * zg / zp);
        sx.push_back(-n[2] / tn); sy.push_back(0.0); sz.push_back(n[0] / tn);
    }
    std::ostringstream t;
    t.precision(17);
    t << "schema = 2\nkind = \"hypoid_mesh_data\"\npinion_teeth = " << zp << "\ngear_teeth = " << zg
      << "\ncontact_ratio = 2.0\n";
    auto series = [&](const char* name, double a0, double a1) {
        t << "[mesh." << name << "]\ncos = [" << a0 << ", " << a1 << "]\nsin = [0.0, 0.0]\n";
    };
    series("stiffness", k, 0);
    series("static_error", 0, e1);
    series("loa_x", n[0], 0);
    series("loa_y", n[1], 0);
    series("loa_z", n[2], 0);
    series("pinion_arm", Rp, 0);
    series("gear_arm", Rp * zg / zp, 0);
    t << "[mesh.samples]\ns = " << list(s) << "\nstiffness = " << list(ks) << "\nstatic_error = " << list(es)
      << "\nloa_x = " << list(nx) << "\nloa_y = " << list(ny) << "\nloa_z = " << list(nz)
      << "\npinion_arm = " << list(rp) << "\ngear_arm = " << list(rg) << "\n";
    t << "[pair]\nu = " << list(u) << "\nload_share = " << list(share) << "\nradius_x = " << list(rx)
      << "\nradius_y = " << list(ry) << "\nentrainment_angle = " << list(ang) << "\nrolling_speed = " << list(roll)
      << "\nsliding_speed = " << list(slide) << "\npinion_friction_arm = " << list(fp)
      << "\ngear_friction_arm = " << list(fg) << "\nsliding_x = " << list(sx) << "\nsliding_y = " << list(sy)
      << "\nsliding_z = " << list(sz) << "\n";
    return t.str();
}

namespace {
const double kN[3] = {0.6, 0.0, 0.8};

std::string light_truck_path() {
    return std::string(TRIBODYN_SOURCE_DIR) + "/cases/data/hypoid_mesh_light_truck.toml";
}

/// Expects InputError whose message contains every fragment.
void expect_error(const std::string& text, std::vector<std::string> fragments) {
    try {
        MeshData::from_string(text, "bad.toml");
        ADD_FAILURE() << "no InputError for: " << fragments[0];
    } catch (const InputError& e) {
        for (const auto& f : fragments) EXPECT_NE(std::string(e.what()).find(f), std::string::npos) << e.what();
    }
}

std::string replace_once(std::string s, const std::string& from, const std::string& to) {
    const auto p = s.find(from);
    EXPECT_NE(p, std::string::npos) << from;
    if (p != std::string::npos) s.replace(p, from.size(), to);
    return s;
}
}  // namespace

TEST(HypoidMeshData, LightTruckSeriesReproduceTheTabulatedSamples) {
    // The shipped (representative) data set: every Fourier series reproduces its samples. Tolerance
    // 1e-3 of the quantity's largest magnitude is what the loader enforces; the generator's fit with 12
    // harmonics of the (C1-smooth) sampled data is closer: 1e-4 relative here (measured 5.4e-5).
    const MeshData d = MeshData::from_file(light_truck_path());
    EXPECT_EQ(d.pinion_teeth(), 11);
    EXPECT_EQ(d.gear_teeth(), 41);
    EXPECT_EQ(d.max_pairs(), 3);
    const auto& s = d.sample_phase();
    const auto& k = d.samples("stiffness");
    const auto& rp = d.samples("pinion_arm");
    for (size_t i = 0; i < s.size(); ++i) {
        EXPECT_NEAR(d.stiffness().value(s[i]) / k[i], 1.0, 1e-4) << "s = " << s[i];
        EXPECT_NEAR(d.pinion_arm().value(s[i]) / rp[i], 1.0, 1e-4);
        EXPECT_NEAR(d.at(s[i]).direction.norm(), 1.0, 1e-12);
    }
    // Loader-independent sanity of the series: the mean is the sample average (trapezoid on a periodic grid).
    double avg = 0;
    for (size_t i = 0; i + 1 < s.size(); ++i) avg += k[i] / double(s.size() - 1);
    EXPECT_NEAR(d.stiffness().mean() / avg, 1.0, 1e-9);  // 10 digits in the file
    // Load shares of all pairs sum to 1 between the samples too (interpolated tables), within 1e-3.
    for (int i = 0; i < 200; ++i) {
        double sum = 0;
        for (int j = 0; j < d.max_pairs(); ++j) sum += d.pair(i / 200.0 + 0.0013, j).load_share;
        EXPECT_NEAR(sum, 1.0, 2e-3);
    }
}

TEST(HypoidMeshData, MeshPointIsEverySeriesEvaluatedOnItsOwn) {
    // MeshData::at sums all seven series in one recurrence; each field equals its series' own value.
    const MeshData d = MeshData::from_file(light_truck_path());
    for (double s : {0.0, 0.137, 0.5, 0.871, 3.25}) {
        const auto p = d.at(s);
        EXPECT_NEAR(p.stiffness_N_m, d.stiffness().value(s), 1e-12 * d.stiffness().mean()) << s;
        EXPECT_NEAR(p.static_error_m, d.static_error().value(s), 1e-20) << s;
        EXPECT_NEAR(p.static_error_rate_m, d.static_error().derivative(s), 1e-19) << s;
        EXPECT_NEAR(p.pinion_arm_m, d.pinion_arm().value(s), 1e-16) << s;
        EXPECT_NEAR(p.gear_arm_m, d.gear_arm().value(s), 1e-16) << s;
    }
}

TEST(HypoidMeshData, FourierDerivativeMatchesFiniteDifference) {
    // Central difference with h = 1e-6 cycles: truncation ~ h^2 q''' ~ 1e-12 of the scale.
    const MeshData d = MeshData::from_file(light_truck_path());
    for (double s : {0.03, 0.41, 0.77}) {
        const double h = 1e-6;
        const double fd = (d.static_error().value(s + h) - d.static_error().value(s - h)) / (2 * h);
        EXPECT_NEAR(d.static_error().derivative(s), fd, 1e-6 * 1.5e-6 * 2 * M_PI);
    }
}

TEST(HypoidMeshData, SimpleSetEvaluatesExactly) {
    const MeshData d = MeshData::from_string(hypoid_test_mesh_text(3e8, 1e-6, 0.02, 11, 41, kN), "simple");
    EXPECT_DOUBLE_EQ(d.at(0.25).stiffness_N_m, 3e8);
    EXPECT_NEAR(d.at(0.5).static_error_m, -1e-6, 1e-18);
    EXPECT_NEAR(d.at(0.25).static_error_rate_m, -2 * M_PI * 1e-6, 1e-15);
    EXPECT_NEAR(d.pair(0.5, 0).load_share + d.pair(0.5, 1).load_share, 1.0, 1e-12);
    EXPECT_EQ(d.pair(0.5, 2).load_share, 0.0);  // beyond the contact ratio
}

TEST(HypoidMeshData, PeriodicityViolationIsCaughtWithLineAndKey) {
    std::string t = hypoid_test_mesh_text(3e8, 1e-6, 0.02, 11, 41, kN);
    // last stiffness sample (s = 1) differs from the first
    t = replace_once(t, "300000000]", "300000100]");
    expect_error(t, {"bad.toml:", "mesh.samples.stiffness", "not periodic", "element 16"});
}

TEST(HypoidMeshData, SeriesThatDoNotFitTheSamplesAreRejected) {
    std::string t = hypoid_test_mesh_text(3e8, 1e-6, 0.02, 11, 41, kN);
    t = replace_once(t, "[mesh.stiffness]\ncos = [300000000, 0]", "[mesh.stiffness]\ncos = [300000000, 1000000]");
    expect_error(t, {"mesh.samples.stiffness", "Fourier series gives"});
}

TEST(HypoidMeshData, RangesAndConsistencyAreChecked) {
    const std::string ok = hypoid_test_mesh_text(3e8, 1e-6, 0.02, 11, 41, kN);
    expect_error(replace_once(ok, "pinion_teeth = 11", "pinion_teeth = 2"), {"pinion_teeth", "outside [3, 100]"});
    expect_error(replace_once(ok, "contact_ratio = 2.0", "contact_ratio = 0.9"), {"contact_ratio", "outside"});
    const double nbad[3] = {0.6, 0.1, 0.8};  // |n| = 1.005
    expect_error(hypoid_test_mesh_text(3e8, 1e-6, 0.02, 11, 41, nbad), {"loa_x", "|n|"});
    // gear arm not conjugate: claim 43 teeth with arms built for 41
    expect_error(replace_once(ok, "gear_teeth = 41", "gear_teeth = 43"), {"gear_arm", "tooth ratio"});
    // load shares that do not sum to 1
    expect_error(replace_once(ok, "load_share = [0, ", "load_share = [0, 0.3, "), {"pair.load_share"});
    expect_error(replace_once(ok, "kind = \"hypoid_mesh_data\"", "kind = \"other\""), {"bad.toml:2", "kind"});
    expect_error("schema = 1\nkind = [", {"bad.toml:2"});
    expect_error(replace_once(ok, "[mesh.samples]", "[mesh.samplez]"), {"mesh.samples.s", "required key missing"});
    // friction arms inconsistent with the sliding speed (friction power f v_s)
    expect_error(replace_once(ok, "sliding_speed = [0.0080000000000000002", "sliding_speed = [0.009"),
                 {"pair.gear_friction_arm", "friction power"});
    // sliding direction: not unit, not in the tangent plane, old schema without it
    expect_error(replace_once(ok, "sliding_y = [0, ", "sliding_y = [0.1, "), {"pair.sliding_x", "|t|"});
    expect_error(replace_once(ok, "sliding_x = [-0.80000000000000004, ", "sliding_x = [0.80000000000000004, "),
                 {"pair.sliding_x", "tangent plane"});
    expect_error(replace_once(ok, "schema = 2", "schema = 1"), {"schema", "regenerate"});
}

// Every problem of a file at once, a line each in line order (as CaseReader reports a case file: issue 14);
// a value that failed is not checked again by the checks that need it (one line per problem, no cascades).
TEST(HypoidMeshData, EveryProblemOfAFileIsReportedAtOnce) {
    std::string t = hypoid_test_mesh_text(3e8, 1e-6, 0.02, 11, 41, kN);
    t = replace_once(t, "sliding_y = [0, ", "sliding_y = [0.1, ");             // pair.sliding_x: |t| != 1
    t = replace_once(t, "300000000]", "300000100]");                           // stiffness samples: not periodic
    t = replace_once(t, "kind = \"hypoid_mesh_data\"", "kind = \"other\"");  // line 2
    t = replace_once(t, "radius_x = [0.014999999999999999, ", "radius_x = [-1, ");  // out of range
    std::vector<std::string> lines;
    try {
        MeshData::from_string(t, "bad.toml");
        FAIL() << "no InputError";
    } catch (const InputError& e) {
        std::istringstream in(e.what());
        for (std::string line; std::getline(in, line);) lines.push_back(line);
    }
    ASSERT_EQ(lines.size(), 4u) << ::testing::PrintToString(lines);
    const char* keys[] = {"kind", "mesh.samples.stiffness", "pair.radius_x", "pair.sliding_x"};  // line order
    int previous = 0;
    for (size_t i = 0; i < 4; ++i) {
        EXPECT_EQ(lines[i].rfind("bad.toml:", 0), 0u) << lines[i];
        EXPECT_NE(lines[i].find(std::string("key '") + keys[i] + "'"), std::string::npos) << lines[i];
        const int line = std::stoi(lines[i].substr(9));
        EXPECT_GT(line, previous) << lines[i];
        previous = line;
    }
    // Several bad elements of one key: the first, and how many more.
    std::string many = hypoid_test_mesh_text(3e8, 1e-6, 0.02, 11, 41, kN);
    many = replace_once(many, "radius_x = [0.014999999999999999, 0.014999999999999999, ", "radius_x = [-1, -2, ");
    expect_error(many, {"key 'pair.radius_x': element 0: -1 outside (0, 10] m (and 1 more elements)"});
}

TEST(HypoidMeshData, LightTruckSlidingDirectionsLieInTheTangentPlane) {
    // The generator's sliding directions between the table points: unit after renormalising, normal to the
    // line of action within 2e-3 (exact at the table points; linear interpolation between 49 points).
    const MeshData d = MeshData::from_file(light_truck_path());
    for (double s : {0.1, 0.5, 0.9})
        for (int j = 0; j < d.max_pairs(); ++j) {
            const auto p = d.pair(s, j);
            if (p.load_share <= 0) continue;
            EXPECT_NEAR(p.sliding_direction.norm(), 1.0, 1e-12);
            EXPECT_NEAR(p.sliding_direction.dot(d.at(p.engagement).direction), 0.0, 2e-3) << s << " " << j;
        }
}

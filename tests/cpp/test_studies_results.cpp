// The shared pieces of the study front ends: the ResultSet layout (sizes checked against the dimensions),
// for_each_point (every point once, the lowest failing point's error whatever the thread count), the
// planetary sweep stacked from its point layouts, and the [ehl] contact case reader on the shipped
// ball-on-disc case.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "tribodyn/errors.hpp"
#include "tribodyn/studies/ehl_contact.hpp"
#include "tribodyn/studies/parallel_points.hpp"
#include "tribodyn/studies/planetary_results.hpp"
#include "tribodyn/studies/result_arrays.hpp"
#include "tribodyn/version.hpp"

using namespace tribodyn::studies;

TEST(ResultSet, ChecksSizesAgainstDimensions) {
    ResultSet s;
    s.dimension("point", 2);
    s.dimension("x", 3);
    EXPECT_NO_THROW(s.add("f", {"point", "x"}, std::vector<double>(6, 1.0), "Pa", "field"));
    EXPECT_THROW(s.add("g", {"point", "x"}, std::vector<double>(5, 1.0), "Pa", "short"), std::logic_error);
    EXPECT_THROW(s.add("h", {"y"}, {1.0}, "m", "undefined dim"), std::logic_error);
    EXPECT_THROW(s.dimension("x", 4), std::logic_error);
    EXPECT_EQ(s.arrays().size(), 1u);
}

TEST(ForEachPoint, RunsEveryPointOnceAndRethrowsTheLowestFailure) {
    for (unsigned threads : {1u, 2u, 4u}) {
        std::vector<std::atomic<int>> seen(50);
        size_t last_done = 0;
        try {
            for_each_point(
                50, threads,
                [&](size_t i) {
                    ++seen[i];
                    if (i == 7 || i == 31) throw tribodyn::SolverError("point " + std::to_string(i));
                },
                [&](size_t, size_t done) { last_done = std::max(last_done, done); });
            FAIL() << "no error";
        } catch (const tribodyn::SolverError& e) {
            EXPECT_STREQ(e.what(), "point 7") << threads;
        }
        for (auto& n : seen) EXPECT_EQ(n.load(), 1);
        EXPECT_EQ(last_done, 50u);
    }
}

namespace {

// A made-up operating point whose every value tells where it came from: point p, mesh k, sample j.
PlanetaryPointResult fake_point(const std::string& mode, double speed, int p) {
    PlanetaryPointResult r;
    r.mode = mode;
    r.vehicle_speed_m_s = speed;
    r.time_s = Eigen::VectorXd::LinSpaced(3, 0.0, 2.0) + Eigen::VectorXd::Constant(3, 10.0 * p);
    r.dte_m.resize(2, 3);
    for (int k = 0; k < 2; ++k)
        for (int j = 0; j < 3; ++j) r.dte_m(k, j) = 100.0 * p + 10.0 * k + j;
    r.force_N = r.film_m = r.lambda = r.power_loss_W = r.dte_m;
    r.dte_max_m = {p + 0.5, p + 0.25};
    r.separation = {p % 2 == 1, false};
    r.power_loss_total_W = 7.0 * p;
    r.viscous_clamped_samples = 2;
    r.stats.steps = 1000 + p;
    return r;
}

PlanetaryHevCase two_by_two() {
    PlanetaryHevCase c;
    c.modes = {"electric", "engine"};
    c.speeds_m_s = {5.0, 10.0};
    c.design.backlash_m = 1e-5;
    c.title = "fake";
    return c;
}

const ResultArray& array(const ResultSet& s, const std::string& name) {
    for (const auto& a : s.arrays())
        if (a.name == name) return a;
    throw std::logic_error("no array " + name);
}

}  // namespace

TEST(PlanetaryResults, SweepStacksThePointLayoutsModeMajor) {
    const PlanetaryHevCase c = two_by_two();
    std::vector<ResultSet> points;
    for (int p = 0; p < 4; ++p)
        points.push_back(planetary_hev_point_results(fake_point(c.modes[p / 2], c.speeds_m_s[p % 2], p)));
    EXPECT_EQ(points[0].size_of("sample"), 3u);
    const ResultSet s = planetary_hev_results(c, points, "test");
    const std::vector<std::pair<std::string, std::size_t>> dims = {
        {"mode", 2}, {"vehicle_speed", 2}, {"mesh", 2}, {"sample", 3}};
    EXPECT_EQ(s.dimensions(), dims);
    EXPECT_EQ(array(s, "mode").strings, c.modes);
    EXPECT_EQ(array(s, "vehicle_speed").values, c.speeds_m_s);
    EXPECT_EQ(array(s, "mesh").strings, (std::vector<std::string>{"sun_planet_1", "ring_planet_1"}));
    // dte[i_mode, i_speed, k, j] is point p = 2 i_mode + i_speed's dte(k, j)
    const ResultArray& dte = array(s, "dte");
    EXPECT_EQ(dte.dims, (std::vector<std::string>{"mode", "vehicle_speed", "mesh", "sample"}));
    EXPECT_EQ(dte.units, "m");
    for (int p = 0; p < 4; ++p)
        for (int k = 0; k < 2; ++k)
            for (int j = 0; j < 3; ++j) EXPECT_EQ(dte.values[std::size_t(6 * p + 3 * k + j)], 100.0 * p + 10.0 * k + j);
    EXPECT_EQ(array(s, "time").values[std::size_t(3 * 3 + 1)], 31.0);  // point 3, sample 1
    EXPECT_EQ(array(s, "dte_max").values, (std::vector<double>{0.5, 0.25, 1.5, 1.25, 2.5, 2.25, 3.5, 3.25}));
    EXPECT_EQ(array(s, "separation").type, ArrayType::Bool);
    EXPECT_EQ(array(s, "separation").integers, (std::vector<long long>{0, 0, 1, 0, 0, 0, 1, 0}));
    EXPECT_EQ(array(s, "power_loss_total").dims, (std::vector<std::string>{"mode", "vehicle_speed"}));
    EXPECT_EQ(array(s, "power_loss_total").values, (std::vector<double>{0.0, 7.0, 14.0, 21.0}));
    EXPECT_EQ(array(s, "integrator_steps").values, (std::vector<double>{1000, 1001, 1002, 1003}));
    EXPECT_DOUBLE_EQ(array(s, "viscous_clamped_fraction").values[0], 2.0 / 3.0);
    bool source = false;   // CF `source`: the version and the front end (docs/results.md)
    for (const auto& a : s.attributes()) source |= a.name == "source" && a.text == "tribodyn " + tribodyn::version() + " (test)";
    EXPECT_TRUE(source);
}

TEST(PlanetaryResults, PointsOfAnotherCountOrOrderAreRejected) {
    const PlanetaryHevCase c = two_by_two();
    std::vector<ResultSet> points;
    for (int p = 0; p < 4; ++p)
        points.push_back(planetary_hev_point_results(fake_point(c.modes[p / 2], c.speeds_m_s[p % 2], p)));
    std::vector<ResultSet> three(points.begin(), points.begin() + 3);
    EXPECT_THROW(planetary_hev_results(c, three, "test"), tribodyn::InputError);
    std::swap(points[1], points[2]);  // speed-major instead of mode-major
    try {
        planetary_hev_results(c, points, "test");
        FAIL() << "no error";
    } catch (const tribodyn::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("point 1 is not electric at 10"), std::string::npos) << e.what();
    }
}

TEST(EhlContactCase, BallOnDiscMapsOntoTheSolverInput) {
    const EhlContactCase c = load_ehl_contact_case(std::string(TRIBODYN_SOURCE_DIR) + "/cases/ehl_ball_on_disc.toml");
    ASSERT_EQ(c.points.size(), 1u);
    const auto in = ehl_contact_input(c, 0);
    EXPECT_DOUBLE_EQ(in.load_N, 800.0);
    EXPECT_DOUBLE_EQ(in.speed_1_m_s, 4.0);
    EXPECT_DOUBLE_EQ(in.speed_2_m_s, 4.0);
    EXPECT_NEAR(in.reduced_modulus_Pa, 200e9 / (1 - 0.09), 1e-3);  // E' = 2 / (2 (1 - nu^2) / E)
    // G = alpha E' = 5586.5 of the formulas.md worked example (alpha given to 7 digits)
    EXPECT_NEAR(in.fluid.pressure_viscosity_per_Pa * in.reduced_modulus_Pa, 5586.5, 0.01);
    EXPECT_EQ(in.fluid.viscosity_model, tribodyn::ehl::ViscosityModel::Barus);
    EXPECT_EQ(c.grid.levels, 4);
    EXPECT_FALSE(in.thermal || in.non_newtonian || in.mixed);
    EXPECT_THROW(ehl_contact_input(c, 1), tribodyn::InputError);
}

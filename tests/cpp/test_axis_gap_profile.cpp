// A gap change along the Rx axis (ehl::AxisGapProfile) mapped onto the solver's SurfaceProfile by
// NumericalPointContact::input_for (docs/double_helical.md "Wear in the EHL gap"). References: the ridge
// coordinate s = x cos(theta) - y sin(theta) is the Rx axis of ehl::gap_curvature (hand-derived from its xy
// term, 2 cs (1/Ry - 1/Rx)); bilinear interpolation reproduces a linear function exactly (1e-15 m).
#include <gtest/gtest.h>

#include <cmath>

#include "tribodyn/ehl/contact_model.hpp"
#include "tribodyn/ehl/grid.hpp"
#include "tribodyn/errors.hpp"

using namespace tribodyn;
namespace tr = tribodyn::tribology;

namespace {
ehl::NumericalPointContact model() {
    ehl::PointContactInput base;
    base.reduced_modulus_Pa = 2.2e11;
    base.fluid.viscosity_Pa_s = 0.04;
    base.fluid.pressure_viscosity_per_Pa = 2e-8;
    ehl::GridOptions g;
    g.levels = 3;
    return ehl::NumericalPointContact(base, g);
}

tr::ContactConditions conditions(double angle) {
    tr::ContactConditions c;
    c.load_N = 500;
    c.radius_x_m = 0.01;
    c.radius_y_m = 0.05;
    c.entrainment_angle_rad = angle;
    c.entrainment_speed_m_s = 2;
    return c;
}
}  // namespace

TEST(AxisGapProfile, RidgeFollowsTheRxAxisOfTheGapCurvature) {
    const double theta = 0.45;
    const auto m = model();
    const tr::ContactConditions c = conditions(theta);
    // gap(s) = s: the profile must be x cos(theta) - y sin(theta) on the whole domain
    const ehl::AxisGapProfile gap{{-1.0, 1.0}, {-1.0, 1.0}};
    const ehl::PointContactInput in = m.input_for(c, gap);
    ASSERT_FALSE(in.profile.empty());
    const ehl::Scales sc = ehl::make_scales(in);
    double x_min, x_max, y_half;
    ehl::domain_extent(sc, ehl::GridOptions{}, x_min, x_max, y_half);
    const double l = sc.length_m;
    EXPECT_LE(in.profile.x_m.front(), x_min * l);
    EXPECT_GE(in.profile.x_m.back(), x_max * l);
    EXPECT_GE(in.profile.y_m.back(), (y_half + 1) * l);
    for (double X : {x_min, -1.3, 0.0, 0.7, x_max})
        for (double Y : {-y_half, -0.4, 0.0, 1.1, y_half})
            EXPECT_NEAR(in.profile.at(X * l, Y * l), X * l * std::cos(theta) - Y * l * std::sin(theta), 1e-15);
    // the Rx axis of gap_curvature: along (cos, -sin) the curvature is 1/Rx, across it 1/Ry
    const ehl::GapCurvature k = ehl::gap_curvature(c.radius_x_m, c.radius_y_m, theta);
    const double ex = std::cos(theta), ey = -std::sin(theta);
    EXPECT_NEAR(k.xx * ex * ex + k.yy * ey * ey + k.xy * ex * ey, 1 / c.radius_x_m, 1e-9 / c.radius_x_m);
    // without a gap the input keeps no profile (today's solve)
    EXPECT_TRUE(m.input_for(c).profile.empty());
    EXPECT_TRUE(m.input_for(c, ehl::AxisGapProfile{}).profile.empty());
}

TEST(AxisGapProfile, EndValuesHoldBeyondTheNodesAndBadTablesNameTheField) {
    const ehl::AxisGapProfile gap{{0.0, 1.0, 3.0}, {2.0, 4.0, 0.0}};
    EXPECT_DOUBLE_EQ(gap.at(-5.0), 2.0);
    EXPECT_DOUBLE_EQ(gap.at(0.5), 3.0);
    EXPECT_DOUBLE_EQ(gap.at(2.0), 2.0);
    EXPECT_DOUBLE_EQ(gap.at(9.0), 0.0);
    const auto m = model();
    EXPECT_THROW(
        {
            try {
                m.input_for(conditions(0.0), ehl::AxisGapProfile{{0.0, 0.0}, {1.0, 1.0}});
            } catch (const InputError& e) {
                EXPECT_NE(std::string(e.what()).find("AxisGapProfile.s_m"), std::string::npos) << e.what();
                throw;
            }
        },
        InputError);
    EXPECT_THROW(m.input_for(conditions(0.0), ehl::AxisGapProfile{{0.0}, {1.0}}), InputError);
}

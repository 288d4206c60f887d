// The data-sheet lubricant through the case readers of the three studies: the oil temperature now sets the
// viscosity and the pressure-viscosity coefficient, and the film follows them (planetary line contact,
// [ehl] numerical point contact); a directly stated viscosity still reads unchanged; bad data name the key.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "case_text.hpp"
#include "input_error_message.hpp"
#include "tribodyn/studies/ehl_contact.hpp"
#include "tribodyn/studies/hypoid.hpp"
#include "tribodyn/studies/planetary_hev.hpp"
#include "tribodyn/tribology/line_contact.hpp"
#include "tribodyn/tribology/lubricant.hpp"

using namespace tribodyn;

namespace {
const std::string kPlanetary = "tests/data/planetary_short.toml";
const std::string kSump = "temperature = 353.15";

studies::PlanetaryHevCase planetary_at(const std::string& temperature) {
    return studies::parse_planetary_hev_case(replaced(read_source_file(kPlanetary), kSump, "temperature = " + temperature),
                                             kPlanetary);
}

// [ehl] case: the planetary case's oil (ISO VG 680, data sheet) in a moderately loaded circular contact
// (100 N, R = 19.05 mm, u_m = 2 m/s: Moes M ~ 60-120, L ~ 8-10), isothermal Newtonian, Roelands, 129 x 113.
std::string ehl_case(const std::string& temperature, const std::string& oil) {
    return "schema = 1\nstudy = \"ehl_contact\"\n[contact]\nload = 100.0\nmean_speed = 2.0\nradius_x = 19.05e-3\n"
           "radius_y = 19.05e-3\n[lubricant]\n" + oil + "temperature = " + temperature +
           "\ntemperature_viscosity = 0.03\neyring_stress = 5e6\nconductivity = 0.13\nheat_capacity = 2000.0\n"
           "pressure_shear_coefficient = 0.047\n[grid]\nlevels = 3\n";
}
const std::string kVg680 = "kinematic_viscosity_40C = 680e-6\nkinematic_viscosity_100C = 47.94287227e-6\n"
                           "roelands_pressure_index = 0.5761259329\ndensity = 870.0\ndensity_temperature = 288.15\n";
}  // namespace

TEST(LubricantCases, PlanetaryOilTemperatureSetsViscosityAndFilm) {
    const auto c80 = planetary_at("353.15"), c100 = planetary_at("373.15");
    // The shipped case's data-sheet oil keeps the paper's eta0 and alpha at its 80 C sump (to 1e-9).
    EXPECT_NEAR(c80.lubricant.viscosity_Pa_s / 0.08, 1.0, 1e-9);
    EXPECT_NEAR(c80.lubricant.pressure_viscosity_per_Pa / 2.1e-8, 1.0, 1e-9);
    EXPECT_EQ(c80.lubricant.temperature_viscosity_per_K, 0.03);  // stated, not from the curve
    EXPECT_LT(c100.lubricant.viscosity_Pa_s, 0.6 * c80.lubricant.viscosity_Pa_s);
    // Film at the tribology reference case (docs/tribology.md: F = 1 kN, L = 15 mm, R = 3.4935 mm, U = 5 m/s).
    // Eq. 19 is h ~ eta0^0.7 alpha^0.54: the exponent on eta0 with alpha's share removed is 0.7 (1e-9),
    // and the whole temperature exponent is 0.7 + 0.54 dln(alpha)/dln(eta0) (Roelands: 1/(ln eta0 + 9.67)).
    const tribology::LineContactInput in{1000.0, 0.015, 3.4935e-3, 5.0, 1.0};
    auto film = [&](const studies::PlanetaryHevCase& c) {
        return tribology::LineContactModel(c.lubricant, c.solid, c.solid, c.roughness, c.contact).evaluate(in).film_central_m;
    };
    const double ln_eta = std::log(c100.lubricant.viscosity_Pa_s / c80.lubricant.viscosity_Pa_s);
    const double ln_alpha = std::log(c100.lubricant.pressure_viscosity_per_Pa / c80.lubricant.pressure_viscosity_per_Pa);
    const double exponent = std::log(film(c100) / film(c80)) / ln_eta;
    EXPECT_NEAR(exponent - 0.54 * ln_alpha / ln_eta, 0.7, 1e-9);
    EXPECT_GT(exponent, 0.7);
    EXPECT_LT(exponent, 0.8);
}

TEST(LubricantCases, EhlFilmFollowsTheInletViscosity) {
    // The numerical film between 353.15 and 373.15 K: (a) alpha held (direct viscosities from the same curve,
    // alpha 2.1e-8): hc ~ eta0^n with n against Hamrock & Dowson's 0.67 (formulas.md), tolerance 0.05;
    // (b) the data-sheet oil (alpha falls too): n against 0.67 + 0.53 dln(alpha)/dln(eta0), tolerance 0.05.
    const auto sheet80 = studies::parse_ehl_contact_case(ehl_case("353.15", kVg680), "vg680");
    const auto sheet100 = studies::parse_ehl_contact_case(ehl_case("373.15", kVg680), "vg680");
    const double eta80 = sheet80.contact.fluid.viscosity_Pa_s, eta100 = sheet100.contact.fluid.viscosity_Pa_s;
    const double a80 = sheet80.contact.fluid.pressure_viscosity_per_Pa, a100 = sheet100.contact.fluid.pressure_viscosity_per_Pa;
    EXPECT_NEAR(eta80 / 0.08, 1.0, 1e-9);
    EXPECT_LT(a100, a80);
    // The solver's Roelands index z = alpha p0 / (ln eta0 + 9.67) is the oil's Z at every temperature.
    EXPECT_NEAR(sheet80.contact.fluid.roelands_z(), 0.5761259329, 1e-12);
    EXPECT_NEAR(sheet100.contact.fluid.roelands_z(), 0.5761259329, 1e-12);
    // S0 from the curve when the case does not state it.
    EXPECT_GT(sheet80.contact.fluid.roelands_S0, 0.5);
    EXPECT_LT(sheet80.contact.fluid.roelands_S0, 2.0);
    auto direct = [](double eta, const std::string& T) {
        std::ostringstream oil;
        oil.precision(17);
        oil << "viscosity = " << eta << "\npressure_viscosity = 2.1e-8\n";
        return studies::parse_ehl_contact_case(ehl_case(T, oil.str()), "direct");
    };
    auto hc = [](const studies::EhlContactCase& c) { return studies::run_ehl_contact_point(c, 0).central_film_m; };
    const double ln_eta = std::log(eta100 / eta80);
    const double n_alpha_held = std::log(hc(direct(eta100, "373.15")) / hc(direct(eta80, "353.15"))) / ln_eta;
    const double n_sheet = std::log(hc(sheet100) / hc(sheet80)) / ln_eta;
    const double expected_sheet = 0.67 + 0.53 * std::log(a100 / a80) / ln_eta;
    EXPECT_NEAR(n_alpha_held, 0.67, 0.05);
    EXPECT_NEAR(n_sheet, expected_sheet, 0.05);
    RecordProperty("n_alpha_held", std::to_string(n_alpha_held));
    RecordProperty("n_sheet", std::to_string(n_sheet));
    std::printf("EHL film exponents: alpha held %.4f (HD 0.67), data sheet %.4f (HD %.4f)\n", n_alpha_held,
                n_sheet, expected_sheet);
}

TEST(LubricantCases, DirectlyStatedOilsReadUnchanged) {
    // Cases that keep their viscosity (hypoid Table 3, both [ehl] cases) read exactly the stated values.
    const auto h = studies::load_hypoid_case(std::string(TRIBODYN_SOURCE_DIR) + "/cases/hypoid_complete.toml");
    EXPECT_EQ(h.lubricant.viscosity_Pa_s, 0.0171);
    EXPECT_EQ(h.lubricant.pressure_viscosity_per_Pa, 2.383e-8);
    EXPECT_EQ(h.lubricant.density_kg_m3, 870.0);
    const auto b = studies::load_ehl_contact_case(std::string(TRIBODYN_SOURCE_DIR) + "/cases/ehl_ball_on_disc.toml");
    EXPECT_EQ(b.contact.fluid.viscosity_Pa_s, 0.096);
    EXPECT_EQ(b.contact.fluid.pressure_viscosity_per_Pa, 2.5418575e-8);
    EXPECT_EQ(b.contact.fluid.roelands_S0, 1.1);
    EXPECT_EQ(b.contact.fluid.density_kg_m3, 870.0);
    const auto s = studies::load_ehl_contact_case(std::string(TRIBODYN_SOURCE_DIR) + "/cases/ehl_srr_sweep.toml");
    EXPECT_EQ(s.contact.fluid.viscosity_Pa_s, 0.04);
    EXPECT_EQ(s.contact.fluid.thermal_expansion_per_K, 6.5e-4);
    // A directly stated oil: the temperature labels it and changes nothing.
    const std::string direct = replaced(replaced(read_source_file(kPlanetary), "kinematic_viscosity_40C = 680e-6", "viscosity = 0.08"),
                                        "kinematic_viscosity_100C = 47.94287227e-6", "pressure_viscosity = 2.1e-8");
    const std::string no_z = replaced(direct, "roelands_pressure_index = 0.5761259329", "");
    const auto d80 = studies::parse_planetary_hev_case(no_z, "direct");
    const auto d100 = studies::parse_planetary_hev_case(replaced(no_z, kSump, "temperature = 373.15"), "direct");
    EXPECT_EQ(d80.lubricant.viscosity_Pa_s, 0.08);
    EXPECT_EQ(d100.lubricant.viscosity_Pa_s, 0.08);
    EXPECT_EQ(d100.lubricant.pressure_viscosity_per_Pa, 2.1e-8);
}

TEST(LubricantCases, HypoidReadsADataSheetOilAtItsTemperature) {
    // The same [lubricant] rows in the hypoid reader: the model's values at lubricant.temperature.
    std::string text = read_source_file("cases/hypoid_complete.toml");
    text = replaced(text, "viscosity = 0.0171\npressure_viscosity = 2.383e-8\n", kVg680);
    text = replaced(text, "temperature = 373.15", "temperature = 363.15");
    const auto h = studies::parse_hypoid_case(text, std::string(TRIBODYN_SOURCE_DIR) + "/cases/hypoid_complete.toml");
    tribology::OilDataSheet oil;
    oil.kinematic_viscosity_40C_m2_s = 680e-6;
    oil.kinematic_viscosity_100C_m2_s = 47.94287227e-6;
    oil.roelands_pressure_index = 0.5761259329;
    const tribology::LubricantModel m(oil);
    EXPECT_DOUBLE_EQ(h.lubricant.viscosity_Pa_s, m.dynamic_viscosity_Pa_s(363.15));
    EXPECT_DOUBLE_EQ(h.lubricant.pressure_viscosity_per_Pa, m.pressure_viscosity_per_Pa(363.15));
    EXPECT_DOUBLE_EQ(h.lubricant.density_kg_m3, m.density_kg_m3(363.15));
    EXPECT_EQ(h.lubricant.temperature_viscosity_per_K, 0.025);  // the case states beta
}

TEST(LubricantCases, BadDataSheetNamesTheKey) {
    const std::string text = read_source_file(kPlanetary);
    auto error = [&](const std::string& from, const std::string& to) {
        return input_error_message([&] { studies::parse_planetary_hev_case(replaced(text, from, to), kPlanetary); });
    };
    const std::string nu100 = "kinematic_viscosity_100C = 47.94287227e-6";
    std::string e = error(nu100, "kinematic_viscosity_100C = 700e-6");
    EXPECT_NE(e.find("lubricant.kinematic_viscosity_100C"), std::string::npos) << e;
    EXPECT_NE(e.find("is not less than lubricant.kinematic_viscosity_40C"), std::string::npos) << e;
    e = error(nu100, "kinematic_viscosity_100C = 680e-6");
    EXPECT_NE(e.find("lubricant.kinematic_viscosity_100C"), std::string::npos) << e;
    e = error("kinematic_viscosity_40C = 680e-6", "kinematic_viscosity_40C = -680e-6");
    EXPECT_NE(e.find("lubricant.kinematic_viscosity_40C"), std::string::npos) << e;
    EXPECT_NE(e.find("out of range"), std::string::npos) << e;
    e = error(nu100, "");
    EXPECT_NE(e.find("lubricant.kinematic_viscosity_100C"), std::string::npos) << e;
    EXPECT_NE(e.find("missing"), std::string::npos) << e;
    e = error("roelands_pressure_index = 0.5761259329", "");
    EXPECT_NE(e.find("lubricant.roelands_pressure_index"), std::string::npos) << e;
    e = error(nu100, nu100 + "\nviscosity = 0.08");
    EXPECT_NE(e.find("lubricant.viscosity"), std::string::npos) << e;
    EXPECT_NE(e.find("not both"), std::string::npos) << e;
    // Far above the data the curve leaves ASTM D341's range: the temperature is named.
    e = error(kSump, "temperature = 780.0");
    EXPECT_NE(e.find("lubricant.temperature"), std::string::npos) << e;
}

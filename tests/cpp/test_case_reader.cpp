// Every problem of a case file at once: the reader records each unreadable value (and goes on with a
// stand-in), skips the checks that need a value that failed (no cascades), and its last call throws one
// InputError with a line per problem, in the order of the file's lines.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "case_text.hpp"
#include "input_error_message.hpp"
#include "tribodyn/io/key_specs.hpp"
#include "tribodyn/studies/ehl_contact.hpp"
#include "tribodyn/studies/planetary_hev.hpp"

using namespace tribodyn;
namespace keys = tribodyn::io::keys;

namespace {
std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream s(text);
    for (std::string line; std::getline(s, line);) out.push_back(line);
    return out;
}

const std::vector<io::KeySpec> kSchema{
    keys::positive("a.load", "N", "load"),
    keys::choice("a.mode", "which model", "\"plain\"", {"plain", "rough"}),
    keys::number("a.low", "m", "lower end", "", 0.0, 10.0),
    keys::number("a.high", "m", "upper end", "", 0.0, 10.0),
    keys::positive("b.roughness", "m", "read with a.mode = \"rough\"", "1e-6"),
};

/// The small schema's reader: a choice that selects a key, and a check between two values.
void read_small(io::CaseReader& r) {
    r.number(kSchema[0]);
    if (r.string(kSchema[1]) == "rough") r.number(kSchema[4]);
    const double lo = r.number(kSchema[2]), hi = r.number(kSchema[3]);
    if (hi < lo) r.report("a.high", "must be >= a.low");
    r.reject_unknown_keys(kSchema);
}

std::string problems(const std::string& text) {
    return input_error_message([&] {
        io::CaseReader r = io::CaseReader::from_string(text, "f.toml");
        read_small(r);
    });
}
}  // namespace

TEST(CaseReader, ThreeIndependentMistakesAreThreeLinesInFileOrder) {
    const std::string m = problems("[a]\nload = -1.0\nlow = \"one\"\nhigh = 2.0\nlod = 3.0\n");
    const auto lines = lines_of(m);
    ASSERT_EQ(lines.size(), 3u) << m;
    EXPECT_EQ(lines[0].rfind("f.toml:2: key 'a.load': value -1 is out of range", 0), 0u) << m;
    EXPECT_EQ(lines[1].rfind("f.toml:3: key 'a.low': \"one\" is not a number", 0), 0u) << m;
    EXPECT_EQ(lines[2].rfind("f.toml:5: unknown key 'a.lod' (did you mean 'a.load'?", 0), 0u) << m;
}

TEST(CaseReader, AChecksOnAFailedValueIsSkipped) {
    // a.low failed: "a.high must be >= a.low" would compare with a stand-in, so it is not reported ...
    EXPECT_EQ(lines_of(problems("[a]\nload = 1.0\nlow = true\nhigh = 0.5\n")).size(), 1u);
    // ... while with both read it is.
    const std::string m = problems("[a]\nload = 1.0\nlow = 3.0\nhigh = 0.5\n");
    EXPECT_EQ(m, "f.toml:4: key 'a.high': must be >= a.low");
}

TEST(CaseReader, AMisspeltRequiredKeyIsOneLine) {
    const std::string m = problems("[a]\nload = 1.0\nlow = 1.0\nhight = 2.0\n");
    ASSERT_EQ(lines_of(m).size(), 1u) << m;
    EXPECT_NE(m.find("key 'a.high': missing, but line 4 has 'a.hight': did you mean 'a.high'?"), std::string::npos) << m;
}

TEST(CaseReader, AFailedChoiceHidesOnlyTheKeysItWouldHaveRead) {
    // a.mode failed, so whether b.roughness is read is unknown: not reported; a foreign key still is.
    const std::string m = problems("[a]\nload = 1.0\nmode = \"smooth\"\nlow = 1.0\nhigh = 2.0\n[b]\nroughness = 1e-6\nnoise = 1\n");
    const auto lines = lines_of(m);
    ASSERT_EQ(lines.size(), 2u) << m;
    EXPECT_NE(lines[0].find("key 'a.mode': value \"smooth\" is not allowed"), std::string::npos) << m;
    EXPECT_NE(lines[1].find("unknown key 'b.noise'"), std::string::npos) << m;
}

TEST(CaseReader, FailThrowsEveryProblemSoFar) {
    const std::string m = input_error_message([] {
        io::CaseReader r = io::CaseReader::from_string("[a]\nload = 0.0\nlow = 1.0\n", "f.toml");
        r.number(kSchema[0]);
        r.fail("a.low", "cannot go on");
    });
    EXPECT_EQ(m, "f.toml:2: key 'a.load': value 0 is out of range; expected a number in (0, inf) N (load)\n"
                 "f.toml:3: key 'a.low': cannot go on");
}

TEST(CaseReader, PlanetaryCaseReportsEveryMistakeWithoutCascades) {
    const std::string path = "tests/data/planetary_short.toml";
    std::string text = read_source_file(path);
    text = replaced(text, "sun_teeth = 30 ", "sun_teeth = 30.5 ");   // a float: ring = sun + 2 planet not checked
    text = replaced(text, "youngs_modulus = 200e9", "youngs_modulus = -200e9");
    text = replaced(text, "[surface]\n", "[surface]\nroughnes_ra = 1e-6\n");
    const std::string m = input_error_message([&] { studies::parse_planetary_hev_case(text, path); });
    const auto lines = lines_of(m);
    ASSERT_EQ(lines.size(), 3u) << m;
    EXPECT_NE(lines[0].find("key 'planetary.sun_teeth': 30.5 is not an integer"), std::string::npos) << m;
    EXPECT_NE(lines[1].find("key 'materials.youngs_modulus': value -2e+11 is out of range"), std::string::npos) << m;
    EXPECT_NE(lines[2].find("unknown key 'surface.roughnes_ra' (did you mean 'surface.roughness_ra'?"), std::string::npos) << m;
    for (const auto& line : lines) EXPECT_EQ(line.rfind(path + ":", 0), 0u) << line;
}

TEST(CaseReader, EhlCaseSkipsTheSweepChecksOfAFailedSweepVariable) {
    // sweep.variable unreadable: the sweep keys it would read or forbid are not reported as well.
    const std::string path = "cases/ehl_srr_sweep.toml";
    std::string text = read_source_file(path);
    const auto at = text.find("variable = ");
    ASSERT_NE(at, std::string::npos);
    text.replace(at, text.find('\n', at) - at, "variable = \"temperature\"");
    const std::string m = input_error_message([&] { studies::parse_ehl_contact_case(text, path); });
    ASSERT_EQ(lines_of(m).size(), 1u) << m;
    EXPECT_NE(m.find("key 'sweep.variable': value \"temperature\" is not allowed"), std::string::npos) << m;
}

TEST(CaseReader, AnUnreadableDataSheetIsOneLine) {
    // The oil curve cannot be made from a data sheet value that failed: its optional beta is still read (not
    // reported as an unknown key as well).
    const std::string path = "tests/data/planetary_short.toml";
    const std::string text = replaced(read_source_file(path), "kinematic_viscosity_40C = 680e-6", "kinematic_viscosity_40C = \"x\"");
    const std::string m = input_error_message([&] { studies::parse_planetary_hev_case(text, path); });
    ASSERT_EQ(lines_of(m).size(), 1u) << m;
    EXPECT_NE(m.find("key 'lubricant.kinematic_viscosity_40C': \"x\" is not a number"), std::string::npos) << m;
}

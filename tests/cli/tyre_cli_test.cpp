// chassis tyre CODE: the book's example, the forms people type, and malformed codes answered with exit 2 and
// a message that shows where the code stopped making sense.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "cli_runner.hpp"

namespace chassis::cli::testing {
namespace {

using ::testing::HasSubstr;

nlohmann::json TyreJson(const std::string& code, const std::string& extra = "") {
  const CliRun r = Chassis("tyre '" + code + "' --json " + extra);
  EXPECT_EQ(r.exit_code, 0) << code << ": " << r.err;
  return nlohmann::json::parse(r.out);
}

// Book Sect. 1.4.2: 215/65 R 15 95 H: wall 0.65 x 215 = 139.75 mm, D = 15 x 25.4 + 2 x 139.75 = 660.5 mm,
// load index 95 = 690 kg, H = 210 km/h. Printed to 0.05 mm; the rest are closed forms of D (1e-9).
TEST(TyreCli, BookExampleAndTheIssueKeys) {
  const auto j = TyreJson("215/65 R 15 95 H");
  EXPECT_EQ(j["width_mm"], 215.0);
  EXPECT_EQ(j["aspect_ratio_pct"], 65.0);
  EXPECT_EQ(j["construction"], "radial");
  EXPECT_EQ(j["rim_diameter_in"], 15.0);
  EXPECT_EQ(j["load_index"], 95);
  EXPECT_EQ(j["load_capacity_kg"], 690.0);
  EXPECT_EQ(j["speed_symbol"], "H");
  EXPECT_EQ(j["max_speed_kmh"], 210.0);
  EXPECT_NEAR(j["sidewall_height_mm"].get<double>(), 139.75, 0.005);
  EXPECT_NEAR(j["unladen_diameter_mm"].get<double>(), 660.5, 0.05);
  EXPECT_NEAR(j["circumference_mm"].get<double>(), 3.14159265358979 * 660.5, 1e-9);
  EXPECT_NEAR(j["revs_per_km"].get<double>(), 1e6 / (3.14159265358979 * 660.5), 1e-9);
  // Radii (tyre_radius.hpp, k = 0.2): R_l = 330.25 - 27.95 = 302.3 mm, R_e = 330.25 - 27.95 / 3 = 320.93 mm.
  EXPECT_NEAR(j["static_loaded_radius_mm"].get<double>(), 302.3, 1e-9);
  EXPECT_NEAR(j["effective_rolling_radius_mm"].get<double>(), 330.25 - 27.95 / 3.0, 1e-9);
  EXPECT_THAT(j["rolling_radius_method"].get<std::string>(), HasSubstr("Jazar"));
  // The words may be given without quotes, as separate arguments.
  const CliRun words = Chassis("tyre 215/65 R15 95H --json");
  ASSERT_EQ(words.exit_code, 0) << words.err;
  EXPECT_EQ(nlohmann::json::parse(words.out)["unladen_diameter_mm"], j["unladen_diameter_mm"]);
}

// Dual load indices are lists; ZR and "(Y)"; flotation sizes; LT and C.
TEST(TyreCli, CommercialZrAndFlotationForms) {
  const auto c = TyreJson("195/70 R15C 104/102R");
  EXPECT_EQ(c["load_index"], nlohmann::json({104, 102}));
  EXPECT_EQ(c["load_capacity_kg"], nlohmann::json({900.0, 850.0}));
  EXPECT_TRUE(c["commercial"].get<bool>());
  const auto y = TyreJson("255/35 ZR19 (96Y)");
  EXPECT_EQ(y["max_speed_kmh"], 300.0);
  EXPECT_TRUE(y["max_speed_open_ended"].get<bool>());
  EXPECT_TRUE(y["zr"].get<bool>());
  const auto f = TyreJson("31x10.50R15 109Q");
  EXPECT_TRUE(f["flotation"].get<bool>());
  EXPECT_NEAR(f["unladen_diameter_mm"].get<double>(), 31 * 25.4, 1e-9);
  const auto lt = TyreJson("lt265/75r16 123/120s");
  EXPECT_EQ(lt["prefix"], "LT");
  EXPECT_EQ(lt["designation"], "LT265/75 R16 123/120S");
  const auto size_only = TyreJson("205/55 R16");
  EXPECT_TRUE(size_only["load_index"].is_null());
  EXPECT_TRUE(size_only["max_speed_kmh"].is_null());
}

// Book Sect. 1.4.2 note (2): growth at speed "circa 6 %" scales the free radius (closed form, 1e-9 mm).
TEST(TyreCli, GrowthOptionAndExplanation) {
  const auto j = TyreJson("215/65 R15 95H", "--growth 6%");
  EXPECT_NEAR(j["effective_rolling_radius_mm"].get<double>(), 1.06 * 330.25 - 27.95 / 3.0, 1e-9);
  EXPECT_NEAR(j["growth_pct"].get<double>(), 6.0, 1e-12);
  const CliRun e = Chassis("tyre '215/65 R15 95H' --explain --growth 6%");
  ASSERT_EQ(e.exit_code, 0) << e.err;
  for (const char* s : {"Calculation", "book Sect. 1.4.2", "D = 25.4 d_rim + 2 H", "D = 660.5 mm",
                        "Free radius grown at speed"})
    EXPECT_THAT(e.out, HasSubstr(s));
  const CliRun bad = Chassis("tyre '215/65 R15 95H' --growth 20%");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.err, HasSubstr("--growth 20%"));
  EXPECT_THAT(bad.err, HasSubstr("is outside 0..0.1"));
  EXPECT_EQ(Chassis("tyre '215/65 R15 95H' --deflection 0.9").exit_code, 2);
  EXPECT_EQ(Chassis("tyre '215/65 R15 95H' --growth fast").exit_code, 2);
}

// Malformed codes: exit 2, nothing on stdout, one message on stderr that quotes the code, names the character
// and draws a caret under it (or, for empty and overlong input, says what is wrong).
class MalformedTyreCode : public ::testing::TestWithParam<const char*> {};

TEST_P(MalformedTyreCode, ExitsTwoWithACaretMessage) {
  const std::string code = GetParam();
  const CliRun r = Chassis("tyre '" + code + "'");
  EXPECT_EQ(r.exit_code, 2) << code;
  EXPECT_TRUE(r.out.empty()) << code;
  EXPECT_THAT(r.err, HasSubstr("chassis: tyre designation")) << code;
  EXPECT_THAT(r.err, HasSubstr("is not valid at")) << code;
  EXPECT_THAT(r.err, HasSubstr("^")) << code;
  const CliRun j = Chassis("tyre '" + code + "' --json");
  EXPECT_EQ(j.exit_code, 2);
  EXPECT_TRUE(j.out.empty());
}

const char* const kMalformed[] = {
    "215/65 R15 95",
    "215/65 R15 95HH",
    "215/65 R15 X95H",
    "215/65 R",
    "215/65",
    "215",
    "/65 R15 95H",
    "215/ R15 95H",
    "215/65 15 95H",
    "215/65 Q15 95H",
    "215/65 ZX15 95H",
    "215/65 R15 95Q9",
    "215/65 R15 300H",
    "215/65 R15 95I",
    "215/65 R15 95O",
    "215/65 R15 95X",
    "215/65 R15 (95H",
    "215/65 R15 95H)",
    "215/65 R15 95(H",
    "215/65 R15 95H 96H",
    "215/65 R15 95H XX",
    "215/65 R15 95H XL XL",
    "215.5/65 R15 95H",
    "215/65.5 R15 95H",
    "40/65 R15 95H",
    "1200/65 R15 95H",
    "215/5 R15 95H",
    "215/150 R15 95H",
    "215/65 R2 95H",
    "215/65 R99 95H",
    "215/65 R15 95/97H",
    "215/65 R15 104/90R",
    "225/40 ZR18 92H",
    "255/35 R19 (96Y)",
    "255/35 ZR19 (96H)",
    "Q215/65 R15 95H",
    "P215/65 R15C 95H",
    "31x10.50R55 109Q",
    "31x R15 109Q",
    "2155/65 R15 95H",
    "215/65 R15 95H EXTRA",
    "215/65 R15 95 H XL 3",
    "215/65 SR15",
    "215//65 R15 95H",
    "215/65 R15 95H,",
    "215/65 R15 9999999H",
    "215/65 R1555555555 95H",
    "21\xef\xbc\x95/65 R15 95H",
};

INSTANTIATE_TEST_SUITE_P(Codes, MalformedTyreCode, ::testing::ValuesIn(kMalformed));

TEST(TyreCli, EmptyAndOverlongCodesAreBadInput) {
  const CliRun empty = Chassis("tyre ''");
  EXPECT_EQ(empty.exit_code, 2);
  EXPECT_THAT(empty.err, HasSubstr("tyre designation is empty"));
  const CliRun none = Chassis("tyre");
  EXPECT_EQ(none.exit_code, 2);
  const CliRun longer = Chassis("tyre '" + std::string(80, '2') + "'");
  EXPECT_EQ(longer.exit_code, 2);
  EXPECT_THAT(longer.err, HasSubstr("characters long; a designation has at most 64"));
  // The caret sits under the character named: "215/65 R1S 95H" stops at the rim diameter, character 9.
  const CliRun caret = Chassis("tyre '215/65 R1S 95H'");
  EXPECT_EQ(
      caret.err,
      "chassis: tyre designation \"215/65 R1S 95H\" is not valid at character 9 ('1'): rim diameter 1 in is "
      "outside the plausible range 4..63 in\n    215/65 R1S 95H\n            ^\n");
}

}  // namespace
}  // namespace chassis::cli::testing

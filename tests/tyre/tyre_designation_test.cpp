#include "chassis/tyre/tyre_designation.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/tyre/speed_symbol.hpp"

namespace chassis::tyre {
namespace {

using ::testing::HasSubstr;

std::string ErrorOf(std::string_view code) {
  try {
    ParseTyreDesignation(code);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

// Book Sect. 1.4.2: "215/65 R 15 95 H": wall height 0.65 x 215 = 139.75 mm, D = 15 x 25.4 + 2 x 0.65 x 215 =
// 660.5 mm; load index 95 gives 690 kg; H represents 210 km/h. The book prints 660.5 and 139.75: within half
// a unit of the last printed digit (0.05 and 0.005 mm).
TEST(TyreDesignation, BookExampleUnladenDiameter) {
  const TyreDesignation t = ParseTyreDesignation("215/65 R 15 95 H");  // spelled as in the book
  EXPECT_DOUBLE_EQ(t.width_mm, 215.0);
  EXPECT_DOUBLE_EQ(t.aspect_ratio_pct, 65.0);
  EXPECT_EQ(t.construction, Construction::kRadial);
  EXPECT_EQ(t.construction_code, "R");
  EXPECT_DOUBLE_EQ(t.rim_diameter_in, 15.0);
  EXPECT_NEAR(t.sidewall_height_mm, 139.75, 0.005);
  EXPECT_NEAR(t.unladen_diameter_mm, 660.5, 0.05);
  ASSERT_EQ(t.load_indices, std::vector<int>{95});
  EXPECT_DOUBLE_EQ(t.load_capacity_kg.at(0), 690.0);
  EXPECT_EQ(t.speed_symbol, "H");
  EXPECT_DOUBLE_EQ(t.max_speed_kmh.value(), 210.0);
  EXPECT_FALSE(t.speed_open_ended);
  EXPECT_EQ(FormatTyreDesignation(t), "215/65 R15 95H");
}

// Geometry laws (book Sect. 1.4.2 and the circle): D = 25.4 d_rim + 2 W AR/100, C = pi D, revs/km = 1e6/C,
// over a grid of metric sizes; 1e-12 relative is a few roundings. Each size also survives Format -> Parse
// unchanged.
TEST(TyreDesignation, GeometryLawsAndRoundTripOverManySizes) {
  int count = 0;
  for (int width = 125; width <= 335; width += 30)
    for (int aspect = 25; aspect <= 85; aspect += 10)
      for (int rim = 12; rim <= 22; rim += 2) {
        const std::string code =
            std::to_string(width) + "/" + std::to_string(aspect) + "R" + std::to_string(rim);
        const TyreDesignation t = ParseTyreDesignation(code + " 91V");
        const double h = width * aspect / 100.0;
        EXPECT_NEAR(t.sidewall_height_mm, h, 1e-12 * h) << code;
        EXPECT_NEAR(t.unladen_diameter_mm, 25.4 * rim + 2.0 * h, 1e-12 * t.unladen_diameter_mm) << code;
        EXPECT_NEAR(t.circumference_mm, kPi * t.unladen_diameter_mm, 1e-12 * t.circumference_mm) << code;
        EXPECT_NEAR(t.revs_per_km * t.circumference_mm, 1e6, 1e-6) << code;
        const TyreDesignation again = ParseTyreDesignation(FormatTyreDesignation(t));
        EXPECT_EQ(FormatTyreDesignation(again), FormatTyreDesignation(t));
        EXPECT_DOUBLE_EQ(again.unladen_diameter_mm, t.unladen_diameter_mm);
        ++count;
      }
  EXPECT_EQ(count, 8 * 7 * 6);
}

TEST(TyreDesignation, SpacingAndCaseDoNotMatter) {
  for (const char* code : {"215/65R15 95H", "215/65 R15 95H", "  215/65 R 15 95 H  ", "215 / 65 r15 95h"}) {
    const TyreDesignation t = ParseTyreDesignation(code);
    EXPECT_EQ(FormatTyreDesignation(t), "215/65 R15 95H") << code;
    EXPECT_EQ(t.text, code);
  }
  const TyreDesignation lower = ParseTyreDesignation("205/55 r16 91 v xl");
  EXPECT_EQ(lower.speed_symbol, "V");
  EXPECT_DOUBLE_EQ(lower.max_speed_kmh.value(), 240.0);
  EXPECT_TRUE(lower.extra_load);
  EXPECT_DOUBLE_EQ(lower.load_capacity_kg.at(0), 615.0);  // load index 91 (ISO 4000-1 table)
}

TEST(TyreDesignation, PrefixesAndClasses) {
  const TyreDesignation p = ParseTyreDesignation("P215/65R15 95H");
  EXPECT_EQ(p.prefix, TyrePrefix::kPassenger);
  EXPECT_EQ(p.prefix_code, "P");
  EXPECT_NEAR(p.unladen_diameter_mm, 660.5, 0.05);

  const TyreDesignation lt = ParseTyreDesignation("LT265/75R16 123/120S");
  EXPECT_EQ(lt.prefix, TyrePrefix::kLightTruck);
  EXPECT_EQ(lt.load_indices, (std::vector<int>{123, 120}));
  EXPECT_EQ(lt.load_capacity_kg, (std::vector<double>{1550.0, 1400.0}));  // ISO 4000-1 / ETRTO table
  EXPECT_DOUBLE_EQ(lt.max_speed_kmh.value(), 180.0);                      // S
  EXPECT_EQ(FormatTyreDesignation(lt), "LT265/75 R16 123/120S");

  const TyreDesignation c = ParseTyreDesignation("195/70 R15C 104/102R");
  EXPECT_TRUE(c.commercial);
  EXPECT_EQ(c.prefix, TyrePrefix::kNone);
  EXPECT_EQ(c.load_capacity_kg, (std::vector<double>{900.0, 850.0}));
  EXPECT_DOUBLE_EQ(c.max_speed_kmh.value(), 170.0);  // R as a speed symbol
  EXPECT_EQ(FormatTyreDesignation(c), "195/70 R15C 104/102R");

  EXPECT_EQ(ParseTyreDesignation("T125/70 D16 96M").prefix, TyrePrefix::kTemporarySpare);
  EXPECT_EQ(ParseTyreDesignation("ST205/75R15 107/102L").prefix, TyrePrefix::kSpecialTrailer);
}

TEST(TyreDesignation, ZrAndBracketedServiceDescriptions) {
  const TyreDesignation zr_y = ParseTyreDesignation("225/40 ZR18 92Y");
  EXPECT_TRUE(zr_y.zr);
  EXPECT_EQ(zr_y.construction, Construction::kRadial);
  EXPECT_DOUBLE_EQ(zr_y.max_speed_kmh.value(), 300.0);
  EXPECT_FALSE(zr_y.speed_open_ended);
  EXPECT_DOUBLE_EQ(ParseTyreDesignation("225/40 ZR18 92W").max_speed_kmh.value(), 270.0);

  // ETRTO: ZR without a service description means above 240 km/h.
  const TyreDesignation zr_only = ParseTyreDesignation("225/40 ZR18");
  EXPECT_FALSE(zr_only.speed_symbol.has_value());
  EXPECT_TRUE(zr_only.load_indices.empty());
  EXPECT_DOUBLE_EQ(zr_only.max_speed_kmh.value(), 240.0);
  EXPECT_TRUE(zr_only.speed_open_ended);

  // ETRTO: "(Y)" in brackets means above 300 km/h, "(W)" above 270 km/h.
  const TyreDesignation bracket = ParseTyreDesignation("255/35 ZR19 (96Y)");
  EXPECT_TRUE(bracket.service_in_brackets);
  EXPECT_EQ(bracket.speed_symbol, "Y");
  EXPECT_DOUBLE_EQ(bracket.max_speed_kmh.value(), 300.0);
  EXPECT_TRUE(bracket.speed_open_ended);
  EXPECT_DOUBLE_EQ(bracket.load_capacity_kg.at(0), 710.0);
  EXPECT_EQ(FormatTyreDesignation(bracket), "255/35 ZR19 (96Y)");
  EXPECT_EQ(FormatTyreDesignation(ParseTyreDesignation("255/35 ZR19 96(Y)")), "255/35 ZR19 (96Y)");
  const TyreDesignation w = ParseTyreDesignation("120/70 ZR17 (58W)");
  EXPECT_DOUBLE_EQ(w.max_speed_kmh.value(), 270.0);
  EXPECT_TRUE(w.speed_open_ended);
}

TEST(TyreDesignation, SuffixesAndRunFlatMarkers) {
  const TyreDesignation xl = ParseTyreDesignation("225/40 R18 92Y XL");
  EXPECT_TRUE(xl.extra_load);
  EXPECT_EQ(xl.suffixes, std::vector<std::string>{"XL"});
  EXPECT_FALSE(xl.run_flat);
  EXPECT_TRUE(ParseTyreDesignation("215/65 R15 95H reinforced").extra_load);
  EXPECT_TRUE(ParseTyreDesignation("215/65 R15 95H RF").extra_load);
  EXPECT_TRUE(ParseTyreDesignation("215/65 R15 95H Extra Load").extra_load);

  const TyreDesignation rf = ParseTyreDesignation("205/55 RF16 91V");
  EXPECT_TRUE(rf.run_flat);
  EXPECT_EQ(rf.construction_code, "R");
  EXPECT_EQ(FormatTyreDesignation(rf), "205/55 RF16 91V");
  const TyreDesignation rft = ParseTyreDesignation("225/45 R17 91W RFT XL");
  EXPECT_TRUE(rft.run_flat);
  EXPECT_TRUE(rft.extra_load);
  EXPECT_EQ(FormatTyreDesignation(rft), "225/45 R17 91W RFT XL");
}

TEST(TyreDesignation, BiasAndDiagonalConstructions) {
  const TyreDesignation b = ParseTyreDesignation("185/80 B14 91S");
  EXPECT_EQ(b.construction, Construction::kBiasBelted);
  EXPECT_EQ(b.construction_code, "B");
  const TyreDesignation d = ParseTyreDesignation("185/80 D14 91S");
  EXPECT_EQ(d.construction, Construction::kDiagonal);
  const TyreDesignation dash = ParseTyreDesignation("130/90-16 67H");  // motorcycle cross-ply
  EXPECT_EQ(dash.construction, Construction::kDiagonal);
  EXPECT_EQ(dash.construction_code, "D");
  EXPECT_NEAR(dash.unladen_diameter_mm, 16 * 25.4 + 2 * 117.0, 1e-9);
}

// Flotation size 31x10.50R15: D = 31 in = 787.4 mm, W = 10.50 in = 266.7 mm, H = (31 - 15)/2 in = 203.2 mm,
// exact in the international inch; AR = 100 H / W = 76.19 %.
TEST(TyreDesignation, FlotationSize) {
  const TyreDesignation t = ParseTyreDesignation("31x10.50R15 109Q");
  EXPECT_TRUE(t.flotation);
  EXPECT_DOUBLE_EQ(t.overall_diameter_in.value(), 31.0);
  EXPECT_DOUBLE_EQ(t.section_width_in.value(), 10.5);
  EXPECT_NEAR(t.unladen_diameter_mm, 787.4, 1e-9);
  EXPECT_NEAR(t.width_mm, 266.7, 1e-9);
  EXPECT_NEAR(t.sidewall_height_mm, 203.2, 1e-9);
  EXPECT_NEAR(t.aspect_ratio_pct, 100.0 * 203.2 / 266.7, 1e-9);
  EXPECT_NEAR(t.unladen_diameter_mm, 15 * 25.4 + 2 * t.sidewall_height_mm, 1e-9);
  EXPECT_DOUBLE_EQ(t.load_capacity_kg.at(0), 1030.0);  // load index 109
  EXPECT_DOUBLE_EQ(t.max_speed_kmh.value(), 160.0);    // Q
  EXPECT_EQ(FormatTyreDesignation(t), "31x10.50R15 109Q");
  EXPECT_TRUE(ParseTyreDesignation("31X10.50R15LT 109Q").light_truck_suffix);
}

TEST(TyreDesignation, TruckAgriculturalAndSizeOnly) {
  const TyreDesignation truck = ParseTyreDesignation("315/80 R22.5 156/150L");
  EXPECT_DOUBLE_EQ(truck.rim_diameter_in, 22.5);
  EXPECT_EQ(truck.load_capacity_kg, (std::vector<double>{4000.0, 3350.0}));
  const TyreDesignation agri = ParseTyreDesignation("480/80R50 159A8");
  EXPECT_EQ(agri.speed_symbol, "A8");
  EXPECT_DOUBLE_EQ(agri.max_speed_kmh.value(), 40.0);
  EXPECT_DOUBLE_EQ(agri.load_capacity_kg.at(0), 4375.0);  // 159 = 9640 lb in US charts, 4372.6 kg
  const TyreDesignation size = ParseTyreDesignation("215/65 R15");
  EXPECT_TRUE(size.load_indices.empty());
  EXPECT_TRUE(size.load_capacity_kg.empty());
  EXPECT_FALSE(size.speed_symbol.has_value());
  EXPECT_FALSE(size.max_speed_kmh.has_value());
  EXPECT_EQ(FormatTyreDesignation(size), "215/65 R15");
}

// ----- malformed codes: each must be an InputError that quotes the code -----

class MalformedDesignation : public ::testing::TestWithParam<const char*> {};

TEST_P(MalformedDesignation, IsAnInputError) {
  const std::string code = GetParam();
  EXPECT_THROW(ParseTyreDesignation(code), InputError) << code;
  const std::string message = ErrorOf(code);
  EXPECT_THAT(message, HasSubstr("tyre designation")) << code;
}

INSTANTIATE_TEST_SUITE_P(
    TyreDesignation, MalformedDesignation,
    ::testing::Values(
        "", "   ", "215", "215/", "215/65", "215/65 R", "215/65 X15 95H", "215-65 R15 95H", "215/65 R15 95",
        "215/65 R15 95X", "215/65 R15 95I", "215/65 R15 95A9", "215/65 R15 300H", "215/65 R15 9.5H",
        "215/65 R15 95HX", "215/65 R15 95H 91V", "215/65 R15 95H XXL", "215/65 R15 95H XL XL", "215/65 R15 H",
        "2155/65 R15 95H", "215/5 R15 95H", "215/65 R99 95H", "215/65.5 R15 95H", "215.5/65 R15 95H",
        "225/40 ZR18 92H", "225/40 Z18 92Y", "255/35 ZR19 (96V)", "255/35 ZR19 (96Y", "255/35 ZR19 96Y)",
        "195/70 R15C 102/104R", "195/70 R15C 104/R", "P215/65R15C 95H", "X215/65R15 95H", "P 215/65R15 95H",
        "165 R13 82T", "6.00-16", "31x R15 109Q", "31x10.50R35 109Q", "205/60 VR15", "215/65 R15 95H\x01",
        "215/65 R15 95H #", "215/65 R15 XL 95H", "1234567/65 R15", "215//65 R15 95H", "215/65 R15 (95H",
        "215/65 R15 ()", "215/65 R15 95H EXTRA", "215/65 R15. 95H", "/65 R15 95H", "215/65 R15 95H XL5",
        "215/65 R1 5 95H", "215/65 R15 95H \xC3\xA9", "LT265/75R16LT 123/120S", "215/65 R15 95H (Y)",
        "R15 95H", "215/65 R15 -95H", "245/40 R18 (97Y)"));

TEST(TyreDesignation, TooLongAndEmptyCodesAreRejectedWithReason) {
  EXPECT_THAT(ErrorOf(std::string(100, '9')), HasSubstr("100 characters long"));
  EXPECT_THAT(ErrorOf("  "), HasSubstr("is empty"));
}

TEST(TyreDesignation, ErrorQuotesCodeAndPointsAtTheCharacter) {
  const std::string m = ErrorOf("215/65 X15 95H");
  EXPECT_THAT(m,
              HasSubstr("tyre designation \"215/65 X15 95H\" is not valid at character 8 ('X'): expected the "
                        "construction code"));
  EXPECT_THAT(m, ::testing::EndsWith("\n    215/65 X15 95H\n           ^"));  // caret under character 8
}

TEST(TyreDesignation, ErrorAtTheEndSaysWhatIsMissing) {
  const std::string m = ErrorOf("215/65 R15 95");
  EXPECT_THAT(m, HasSubstr("at the end (character 14)"));
  EXPECT_THAT(m, HasSubstr("expected a speed symbol"));
  EXPECT_THAT(ErrorOf("215/65 R"), HasSubstr("expected the rim diameter in inches"));
}

TEST(TyreDesignation, ErrorsExplainTheRuleThatWasBroken) {
  EXPECT_THAT(ErrorOf("225/40 ZR18 92H"),
              HasSubstr("at character 15 ('H'): ZR marks a speed capability above 240"));
  EXPECT_THAT(ErrorOf("255/35 ZR19 (96V)"), HasSubstr("used only with W or Y"));
  EXPECT_THAT(ErrorOf("245/40 R18 (97Y)"),
              HasSubstr("at character 15 ('Y'): a service description in brackets "
                        "(above 300 km/h) needs ZR in the size"));
  EXPECT_THAT(ErrorOf("215/65 R15 300H"),
              HasSubstr("load index 300 is outside the ISO 4000-1 / ETRTO table 0..279"));
  EXPECT_THAT(ErrorOf("2155/65 R15 95H"),
              HasSubstr("section width 2155 mm is outside the plausible range 50..1000"));
  EXPECT_THAT(ErrorOf("215/65 R15 95H XXL"), HasSubstr("did you mean 'XL'?"));
  EXPECT_THAT(ErrorOf("215/65 R15 H"), HasSubstr("needs a load index before it, as in 95H"));
  EXPECT_THAT(ErrorOf("195/70 R15C 102/104R"),
              HasSubstr("must be 1 to 10 lower than the single-fitment index 102"));
  EXPECT_THAT(ErrorOf("LT265/75R16 123/20S"),
              HasSubstr("at character 17 ('2'): the dual-fitment load index 20"));
  EXPECT_THAT(ErrorOf("205/60 VR15"), HasSubstr("(SR, HR, VR) is not supported"));
  EXPECT_THAT(ErrorOf("165 R13 82T"), HasSubstr("sizes without an aspect ratio"));
  const std::string control = ErrorOf("215/65 R15 95H\x01");
  EXPECT_THAT(control, HasSubstr("\"215/65 R15 95H?\" is not valid at character 15 (byte 0x01)"));
}

// ----- load index table (ISO 4000-1 / ETRTO; values as printed in the tyre makers' load index charts) -----

TEST(LoadIndex, PublishedTableValues) {
  const std::pair<int, double> table[] = {
      {0, 45},     {1, 46.2},   {19, 77.5},  {50, 190},   {53, 206},    {75, 387},    {91, 615},
      {95, 690},   {100, 800},  {115, 1215}, {120, 1400}, {133, 2060},  {135, 2180},  {142, 2650},
      {150, 3350}, {156, 4000}, {165, 5150}, {168, 5600}, {200, 14000}, {240, 45000}, {279, 136000}};
  for (const auto& [index, kg] : table) EXPECT_DOUBLE_EQ(LoadIndexToKg(index), kg) << "load index " << index;
  EXPECT_THROW(LoadIndexToKg(-1), InputError);
  EXPECT_THROW(LoadIndexToKg(280), InputError);
}

// Table structure, which catches a mistyped entry: each index adds 2..4 % load, and 80 indices are a factor
// of 10 to the three significant digits the table is printed with (worst case 121 vs 1215 kg: 0.42 %).
TEST(LoadIndex, TableFollowsItsPreferredNumberPattern) {
  for (int i = 0; i < kMaxLoadIndex; ++i) {
    const double step = LoadIndexToKg(i + 1) / LoadIndexToKg(i);
    EXPECT_GT(step, 1.02) << i;
    EXPECT_LT(step, 1.04) << i;
  }
  for (int i = 0; i + 80 <= kMaxLoadIndex; ++i)
    EXPECT_NEAR(LoadIndexToKg(i + 80) / (10.0 * LoadIndexToKg(i)), 1.0, 0.005) << i;
}

TEST(LoadIndex, MinimumIndexForALoad) {
  EXPECT_EQ(MinimumLoadIndex(600.0), 90);
  EXPECT_EQ(MinimumLoadIndex(600.1), 91);
  EXPECT_EQ(MinimumLoadIndex(1.0), 0);
  EXPECT_EQ(MinimumLoadIndex(136000.0), 279);
  EXPECT_THROW(MinimumLoadIndex(136001.0), InputError);
  EXPECT_THROW(MinimumLoadIndex(0.0), InputError);
  EXPECT_THROW(MinimumLoadIndex(std::nan("")), InputError);
}

// ----- speed symbols (UN ECE R30 / ETRTO speed-symbol table) -----

TEST(SpeedSymbol, TableValues) {
  const std::pair<const char*, double> table[] = {
      {"A1", 5},  {"A4", 20}, {"A8", 40}, {"B", 50},  {"C", 60},  {"D", 65},  {"E", 70},  {"F", 80},
      {"G", 90},  {"J", 100}, {"K", 110}, {"L", 120}, {"M", 130}, {"N", 140}, {"P", 150}, {"Q", 160},
      {"R", 170}, {"S", 180}, {"T", 190}, {"U", 200}, {"H", 210}, {"V", 240}, {"W", 270}, {"Y", 300}};
  for (const auto& [symbol, kmh] : table) {
    EXPECT_DOUBLE_EQ(LookupSpeedSymbol(symbol).speed_kmh, kmh) << symbol;
    EXPECT_FALSE(LookupSpeedSymbol(symbol).open_ended) << symbol;
  }
  EXPECT_EQ(LookupSpeedSymbol("h").symbol, "H");
  EXPECT_TRUE(LookupSpeedSymbol("(Y)").open_ended);
  EXPECT_DOUBLE_EQ(LookupSpeedSymbol("(W)").speed_kmh, 270.0);
  EXPECT_THROW(LookupSpeedSymbol("X"), InputError);
  EXPECT_THROW(LookupSpeedSymbol("A9"), InputError);
  EXPECT_THAT(
      [] {
        try {
          LookupSpeedSymbol("Z");
        } catch (const InputError& e) {
          return std::string(e.what());
        }
        return std::string();
      }(),
      HasSubstr("expected one of A1, A2"));
}

TEST(SpeedSymbol, ListIsInAscendingSpeedAndMinimumSymbolIsTheFirstThatSuffices) {
  const auto& symbols = SpeedSymbols();
  ASSERT_EQ(symbols.size(), 29u);
  for (std::size_t i = 1; i < symbols.size(); ++i)
    EXPECT_LT(LookupSpeedSymbol(symbols[i - 1]).speed_kmh, LookupSpeedSymbol(symbols[i]).speed_kmh);
  EXPECT_EQ(MinimumSpeedSymbol(5.0), "A1");
  EXPECT_EQ(MinimumSpeedSymbol(200.0), "U");
  EXPECT_EQ(MinimumSpeedSymbol(200.5), "H");
  EXPECT_EQ(MinimumSpeedSymbol(241.0), "W");
  EXPECT_EQ(MinimumSpeedSymbol(301.0), "(Y)");
  EXPECT_THROW(MinimumSpeedSymbol(0.0), InputError);
}

// ETRTO rules for the speed marking of a designation (see MarkedSpeedCategory).
TEST(SpeedSymbol, ZrAndBracketRules) {
  const SpeedCategory zr_alone = MarkedSpeedCategory("", false, true);
  EXPECT_DOUBLE_EQ(zr_alone.speed_kmh, 240.0);
  EXPECT_TRUE(zr_alone.open_ended);
  EXPECT_DOUBLE_EQ(MarkedSpeedCategory("", false, false).speed_kmh, 0.0);  // nothing marked
  EXPECT_DOUBLE_EQ(MarkedSpeedCategory("V", false, true).speed_kmh, 240.0);
  EXPECT_FALSE(MarkedSpeedCategory("V", false, true).open_ended);
  const SpeedCategory y = MarkedSpeedCategory("Y", true, true);
  EXPECT_EQ(y.symbol, "(Y)");
  EXPECT_DOUBLE_EQ(y.speed_kmh, 300.0);
  EXPECT_TRUE(y.open_ended);
  EXPECT_THROW(MarkedSpeedCategory("H", false, true), InputError);  // ZR needs V, W or Y
  EXPECT_THROW(MarkedSpeedCategory("V", true, true), InputError);   // brackets need W or Y
  EXPECT_THROW(MarkedSpeedCategory("W", true, false), InputError);  // brackets need ZR
  EXPECT_THROW(MarkedSpeedCategory("", true, true), InputError);
}

}  // namespace
}  // namespace chassis::tyre

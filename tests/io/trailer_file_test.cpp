// Trailer files (src/io/trailer_file.cpp): every key into SI, and malformed, out-of-range and hostile input
// answered by one clear message with file:line, the key, the value and what is allowed.

#include "chassis/io/trailer_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "chassis/core/error.hpp"
#include "io_test_support.hpp"

namespace chassis::io {
namespace {

using test_support::Replace;

using ::testing::HasSubstr;

// A complete, valid trailer file. Line numbers matter: the bad-input cases below expect them.
const std::string kGood = R"(name = "Test caravan"
[mass]
total = "1400 kg"
cg_behind_hitch = "3.75 m"
cg_height = "0.90 m"
[axle]
behind_hitch = "4.0 m"
[hitch]
behind_rear_axle = "1.0 m"
height = "400 mm"
nose_weight_min = "56 kg"
nose_weight_max = "100 kg"
[aero]
drag_coefficient = 0.40
frontal_area = "5.0 m^2"
centre_of_pressure_height = "1.40 m"
[tyres]
rolling_resistance = 0.011
starting_resistance = 0.015
[overrun_brake]
force_ratio = 9
[towing]
car_kerb_mass = "1.55 t"
)";

std::string Error(const std::string& text) {
  return test_support::ErrorOf([&text] { static_cast<void>(ParseTrailerFile(text, "caravan.toml")); });
}

TEST(TrailerFile, ReadsEveryKeyIntoSi) {
  const auto t = ParseTrailerFile(kGood, "caravan.toml").trailer;
  EXPECT_EQ(t.name, "Test caravan");
  EXPECT_DOUBLE_EQ(t.mass, 1400.0);
  EXPECT_DOUBLE_EQ(t.cg_behind_hitch, 3.75);
  EXPECT_DOUBLE_EQ(t.cg_height, 0.90);
  EXPECT_DOUBLE_EQ(t.axle_behind_hitch, 4.0);
  EXPECT_DOUBLE_EQ(t.hitch_behind_rear_axle, 1.0);
  EXPECT_DOUBLE_EQ(t.hitch_height, 0.40);
  EXPECT_DOUBLE_EQ(*t.nose_weight_min, 56.0);
  EXPECT_DOUBLE_EQ(*t.nose_weight_max, 100.0);
  EXPECT_DOUBLE_EQ(t.drag_coefficient, 0.40);
  EXPECT_DOUBLE_EQ(t.frontal_area, 5.0);
  EXPECT_DOUBLE_EQ(t.centre_of_pressure_height, 1.40);
  EXPECT_DOUBLE_EQ(t.rolling_resistance, 0.011);
  EXPECT_DOUBLE_EQ(t.starting_resistance, 0.015);
  ASSERT_TRUE(t.overrun_brake.has_value());
  EXPECT_DOUBLE_EQ(t.overrun_brake->force_ratio, 9.0);
  EXPECT_DOUBLE_EQ(*t.car_kerb_mass, 1550.0);
}

TEST(TrailerFile, OptionalSectionsHaveDefaults) {
  std::string text = Replace(kGood, "[overrun_brake]\nforce_ratio = 9\n", "");
  text = Replace(text, "[towing]\ncar_kerb_mass = \"1.55 t\"\n", "");
  text = Replace(
      text,
      "[aero]\ndrag_coefficient = 0.40\nfrontal_area = \"5.0 m^2\"\ncentre_of_pressure_height = \"1.40 m\"\n",
      "");
  text = Replace(text, "starting_resistance = 0.015\n", "");
  const auto t = ParseTrailerFile(text, "caravan.toml").trailer;
  EXPECT_FALSE(t.overrun_brake.has_value());
  EXPECT_FALSE(t.car_kerb_mass.has_value());
  EXPECT_DOUBLE_EQ(t.frontal_area, 0.0);
  EXPECT_DOUBLE_EQ(t.starting_resistance, 0.011);
  EXPECT_DOUBLE_EQ(t.centre_of_pressure_height, 0.90);
  // An [overrun_brake] without keys has the default ratio.
  const auto b = ParseTrailerFile(Replace(kGood, "force_ratio = 9\n", ""), "caravan.toml").trailer;
  EXPECT_DOUBLE_EQ(b.overrun_brake->force_ratio, 9.0);
}

struct BadCase {
  const char* what;
  std::string from, to;
  const char* expected;  // a part of the message that must appear
};

class BadTrailerFile : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadTrailerFile, IsAnsweredWithOneClearMessage) {
  const BadCase& c = GetParam();
  const std::string message = Error(Replace(kGood, c.from, c.to));
  EXPECT_THAT(message, HasSubstr(c.expected)) << c.what;
}

const BadCase kBadCases[] = {
    {"mass without unit", "total = \"1400 kg\"", "total = 1400",
     "caravan.toml:3: mass.total = 1400: has no unit; give a mass as a string with its unit"},
    {"mass in the wrong dimension", "total = \"1400 kg\"", "total = \"1400 m\"",
     "caravan.toml:3: mass.total"},
    {"negative mass", "total = \"1400 kg\"", "total = \"-1400 kg\"",
     "caravan.toml:3: mass.total = -1400 kg is outside the allowed range (0, 40000] kg"},
    {"absurd mass", "total = \"1400 kg\"", "total = \"400 t\"", "is outside the allowed range (0, 40000] kg"},
    {"missing mass", "total = \"1400 kg\"\n", "",
     "[mass] has no key 'total'; give it, e.g. total = \"1650 kg\""},
    {"missing [mass]", "[mass]\ntotal = \"1400 kg\"\ncg_behind_hitch = \"3.75 m\"\ncg_height = \"0.90 m\"\n",
     "", "the section [mass] is missing"},
    {"missing [axle]", "[axle]\nbehind_hitch = \"4.0 m\"\n", "", "the section [axle] is missing"},
    {"misspelt [hitch]", "[hitch]\n", "[hatch]\n", "caravan.toml: the section [hitch] is missing"},
    {"missing [tyres]", "[tyres]\nrolling_resistance = 0.011\nstarting_resistance = 0.015\n", "",
     "the section [tyres] is missing"},
    {"typo in a required key", "cg_height = \"0.90 m\"", "cg_heigth = \"0.90 m\"",
     "caravan.toml:2: [mass] has no key 'cg_height'; give it, e.g. cg_height = \"0.95 m\""},
    {"typo in an optional key", "centre_of_pressure_height", "centre_of_pressure_heigth",
     "unknown key 'aero.centre_of_pressure_heigth' (did you mean 'centre_of_pressure_height'?)"},
    {"CG behind the axle", "cg_behind_hitch = \"3.75 m\"", "cg_behind_hitch = \"5.5 m\"",
     "caravan.toml:4: mass.cg_behind_hitch = 5.5 m is more than 1 m behind the axle"},
    {"zero CG height", "cg_height = \"0.90 m\"", "cg_height = \"0 m\"",
     "mass.cg_height = 0 m is outside the allowed range (0, 5] m"},
    {"axle at the hitch", "behind_hitch = \"4.0 m\"", "behind_hitch = \"0.1 m\"",
     "axle.behind_hitch = 0.1 m is outside the allowed range (0.3, 20] m"},
    {"hitch height in metres mistaken for mm", "height = \"400 mm\"", "height = \"400 m\"",
     "caravan.toml:10: hitch.height = 400 m is outside the allowed range (0, 2] m"},
    {"hitch ahead of the rear axle", "behind_rear_axle = \"1.0 m\"", "behind_rear_axle = \"-1.0 m\"",
     "hitch.behind_rear_axle = -1 m is outside the allowed range [0, 6] m"},
    {"nose weight limits crossed", "nose_weight_min = \"56 kg\"", "nose_weight_min = \"156 kg\"",
     "hitch.nose_weight_min = 156 kg is above hitch.nose_weight_max = 100 kg"},
    {"nose weight as a force", "nose_weight_max = \"100 kg\"", "nose_weight_max = \"1000 N\"",
     "caravan.toml:12: hitch.nose_weight_max"},
    {"drag coefficient with a unit", "drag_coefficient = 0.40", "drag_coefficient = \"0.40 m\"",
     "caravan.toml:14: aero.drag_coefficient"},
    {"drag coefficient too large", "drag_coefficient = 0.40", "drag_coefficient = 4.0",
     "aero.drag_coefficient = 4 is outside the allowed range [0, 2]"},
    {"negative frontal area", "frontal_area = \"5.0 m^2\"", "frontal_area = \"-5.0 m^2\"",
     "aero.frontal_area = -5 m^2 is outside the allowed range [0, 20] m^2"},
    {"rolling resistance as a percentage too large", "rolling_resistance = 0.011",
     "rolling_resistance = \"11%\"", "tyres.rolling_resistance = 0.11 is outside the allowed range [0, 0.1]"},
    {"starting below rolling", "starting_resistance = 0.015", "starting_resistance = 0.005",
     "tyres.starting_resistance = 0.005 is below tyres.rolling_resistance = 0.011"},
    {"overrun ratio zero", "force_ratio = 9", "force_ratio = 0",
     "overrun_brake.force_ratio = 0 is outside the allowed range (0, 100]"},
    {"overrun ratio as text", "force_ratio = 9", "force_ratio = \"strong\"",
     "caravan.toml:21: overrun_brake.force_ratio = \"strong\": is a dimensionless number"},
    {"unknown overrun key", "force_ratio = 9", "ratio = 9",
     "caravan.toml:21: unknown key 'overrun_brake.ratio'; [overrun_brake] accepts force_ratio"},
    {"kerb mass negative", "car_kerb_mass = \"1.55 t\"", "car_kerb_mass = \"-1 t\"",
     "towing.car_kerb_mass = -1000 kg is outside the allowed range (0, 60000] kg"},
    {"a key of another section", "[axle]\nbehind_hitch = \"4.0 m\"\n", "axle = 4\n",
     "caravan.toml:6: unknown key 'mass.axle'"},
    {"not TOML", "[mass]", "[mass", "caravan.toml:2:"},
    {"name not a string", "name = \"Test caravan\"", "name = 12",
     "caravan.toml:1: name = 12: must be a string"},
    {"unknown top-level key", "name = \"Test caravan\"", "name = \"Test caravan\"\ncolour = \"white\"",
     "unknown key 'colour'"},
    {"NaN mass", "total = \"1400 kg\"", "total = \"nan kg\"", "caravan.toml:3: mass.total"},
};

INSTANTIATE_TEST_SUITE_P(Cases, BadTrailerFile, ::testing::ValuesIn(kBadCases));

TEST(TrailerFile, ASectionGivenAsAValueIsAnError) {
  std::string text = Replace(kGood, "[axle]\nbehind_hitch = \"4.0 m\"\n", "");
  text = Replace(text, "name = \"Test caravan\"\n", "name = \"Test caravan\"\naxle = 4\n");
  EXPECT_THAT(Error(text),
              HasSubstr("caravan.toml:2: axle = 4: must be a table: a [axle] section or an inline"));
}

TEST(TrailerFile, MissingFileNamesTheTrailerFile) {
  try {
    LoadTrailerFile("/nonexistent/caravan.toml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/caravan.toml: cannot open the trailer file"));
  }
}

TEST(TrailerFile, OverridesApplyAndAreNamedInMessages) {
  const auto t = ParseTrailerFile(kGood, "caravan.toml", {"mass.total=1500 kg"}).trailer;
  EXPECT_DOUBLE_EQ(t.mass, 1500.0);
  try {
    ParseTrailerFile(kGood, "caravan.toml", {"hitch.height=3 m"});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(),
                HasSubstr("--set hitch.height: hitch.height = 3 m is outside the allowed range (0, 2] m"));
  }
}

}  // namespace
}  // namespace chassis::io

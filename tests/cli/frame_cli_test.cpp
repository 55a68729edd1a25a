// chassis frame and chassis section end to end: the examples' torsion, bending and static cases, a cantilever
// against its closed form, the section calculator, and their bad-input answers.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

namespace chassis::cli::testing {
namespace {

const std::string kSpaceframe = std::string(CHASSIS_SOURCE_DIR) + "/examples/structures/spaceframe.toml";
const std::string kLadder = std::string(CHASSIS_SOURCE_DIR) + "/examples/structures/ladder_van.toml";

// A 1 m cantilever of a 40 x 20 mm bar (the 20 mm along z), 100 N down at the tip, Euler-Bernoulli.
const char* kCantilever = R"(name = "cantilever"
theory = "euler_bernoulli"
nodes = { unit = "m", points = [["A", 0, 0, 0], ["B", 0.5, 0, 0], ["C", 1.0, 0, 0]] }
members = { rows = [["1", "A", "B", "bar", "steel"], ["2", "B", "C", "bar", "steel"]] }

[[material]]
name = "steel"
youngs_modulus = "210 GPa"
shear_modulus = "80 GPa"
density = "7850 kg/m^3"
yield_strength = "355 MPa"

[[section]]
name = "bar"
shape = "solid_rectangle"
width = "40 mm"
height = "20 mm"

[[support]]
node = "A"
fixed = "all"

[[load_case]]
name = "tip"
forces = { unit = "N", rows = [["C", 0, 0, -100]] }

[[load_case]]
name = "torque"
forces = { unit = "N", moment_unit = "N m", rows = [["C", 0, 0, 0, 10, 0, 0]] }
)";

std::string WriteScratch(const std::string& name, const std::string& text) {
  const std::string path = Scratch(name);
  std::ofstream(path) << text;
  return path;
}

TEST(FrameCli, CantileverTipDeflectionAndRootStress) {
  // Closed forms: delta = P L^3 / (3 E I) = 100 / (3 x 210e9 x 2.6667e-8) = 5.952 mm, I = b h^3 / 12; the root
  // stress M / W = 100 N m / 2.6667e-6 m^3 = 37.5 MPa with the shear P / (5/6 A) = 0.15 MPa in von Mises:
  // sqrt(37.5^2 + 3 x 0.15^2) = 37.5009 MPa. The JSON keeps full precision: 1e-9 relative.
  const std::string file = WriteScratch("cantilever.toml", kCantilever);
  const CliRun r = Chassis("frame " + file + " --json --modes 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const auto& tip = j["load_cases"][0];
  EXPECT_EQ(tip["name"], "tip");
  const double i = 0.04 * 0.02 * 0.02 * 0.02 / 12;
  EXPECT_NEAR(tip["nodes"][2]["displacement_mm"][2].get<double>(), -1e3 * 100 / (3 * 210e9 * i), 1e-9 * 5.952);
  EXPECT_EQ(tip["nodes"][2]["id"], "C");
  EXPECT_NEAR(tip["reactions"][0]["force_N"][2].get<double>(), 100.0, 1e-9);
  EXPECT_NEAR(tip["reactions"][0]["moment_Nm"][1].get<double>(), -100.0, 1e-9);
  EXPECT_NEAR(tip["max_stress_MPa"].get<double>(), std::sqrt(37.5 * 37.5 + 3 * 0.15 * 0.15), 1e-6);
  EXPECT_NEAR(tip["utilisation"].get<double>(), tip["max_stress_MPa"].get<double>() / 355.0, 1e-9);
  EXPECT_TRUE(tip["members"][0].contains("end_a_force_N"));
  // The torque case: theta = T L / (G J), J of Roark's rectangle, shown in degrees.
  const auto& torque = j["load_cases"][1];
  EXPECT_GT(torque["nodes"][2]["rotation_deg"][0].get<double>(), 0.0);
  // Modes: the first is the weak-axis bending, f = 1.8751^2 / (2 pi) sqrt(E I / (rho A)) = 16.43 Hz (two
  // elements: within 0.5 %); the JSON has no torsional/bending stiffness without mounts (null).
  const double f1 = 1.8751 * 1.8751 / (2 * M_PI) * std::sqrt(210e9 * i / (7850 * 0.0008));
  EXPECT_NEAR(j["modes"][0]["frequency_Hz"].get<double>() / f1, 1.0, 0.005);
  EXPECT_EQ(j["modes"][0]["effective_mass_kg"].size(), 3u);
  EXPECT_TRUE(j["torsional_stiffness_Nm_per_deg"].is_null());
  EXPECT_NEAR(j["mass_kg"].get<double>(), 7850 * 0.0008, 1e-9);
  std::remove(file.c_str());
}

TEST(FrameCli, SpaceframeTorsionBendingAndEquilibrium) {
  const CliRun r = Chassis("frame " + kSpaceframe + " --json --modes 4");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["nodes_count"].get<int>(), 100);
  EXPECT_GT(j["torsional_stiffness_Nm_per_deg"].get<double>(), 1000.0);
  EXPECT_GT(j["bending_stiffness_N_per_mm"].get<double>(), 1000.0);
  // Property: in the 1 g case the vertical reactions carry the weight, m g (equilibrium; 1e-9 relative).
  double up = 0.0;
  for (const auto& r : j["load_cases"][0]["reactions"]) up += r["force_N"][2].get<double>();
  EXPECT_NEAR(up, j["mass_kg"].get<double>() * 9.80665, 1e-9 * up);
  // The 3 g bump is three times the 1 g case (linear).
  EXPECT_NEAR(j["load_cases"][1]["max_stress_MPa"].get<double>(), 3 * j["load_cases"][0]["max_stress_MPa"].get<double>(),
              1e-9 * j["load_cases"][1]["max_stress_MPa"].get<double>());
  for (std::size_t k = 1; k < j["modes"].size(); ++k)
    EXPECT_GE(j["modes"][k]["frequency_Hz"].get<double>(), j["modes"][k - 1]["frequency_Hz"].get<double>());
  // --case keeps one case; the text report names the stiffnesses.
  const auto one = nlohmann::json::parse(Chassis("frame " + kSpaceframe + " --case \"bump 3 g\" --json").out);
  EXPECT_EQ(one["load_cases"].size(), 1u);
  const CliRun text = Chassis("frame " + kLadder);
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("Torsional stiffness"), std::string::npos);
  const CliRun csv = Chassis("frame " + kSpaceframe + " --csv --curve twist");
  ASSERT_EQ(csv.exit_code, 0) << csv.err;
  EXPECT_EQ(csv.out.substr(0, csv.out.find('\n')), "x_mm,twist_deg");
}

TEST(SectionCli, RoundTubeByTheClosedForms) {
  // 25.4 x 1.6 mm: A = pi/4 (25.4^2 - 22.2^2) = 119.63 mm^2, J = 2 I; mild steel 7850 kg/m^3: 0.9391 kg/m.
  const CliRun r = Chassis("section round_tube --outer-diameter \"25.4 mm\" --wall \"1.6 mm\" --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["area_mm2"].get<double>(), M_PI / 4 * (25.4 * 25.4 - 22.2 * 22.2), 1e-9);
  EXPECT_NEAR(j["j_mm4"].get<double>(), 2 * j["iy_mm4"].get<double>(), 1e-6);
  EXPECT_NEAR(j["mass_per_metre_kg_per_m"].get<double>(), 7850 * 119.632e-6, 1e-4);
  const auto angle = nlohmann::json::parse(
      Chassis("section angle --leg-y \"50 mm\" --leg-z \"50 mm\" --thickness \"5 mm\" --json").out);
  EXPECT_NEAR(angle["principal_angle_deg"].get<double>(), 45.0, 1e-9);
}

TEST(FrameCli, BadInputExitsTwo) {
  const std::string file = WriteScratch("cantilever_bad.toml", kCantilever);
  const std::string free_file =
      WriteScratch("cantilever_free.toml", std::string(kCantilever).replace(std::string(kCantilever).find("[[support]]"),
                                                                            std::string("[[support]]\nnode = \"A\"\n"
                                                                                        "fixed = \"all\"\n")
                                                                                .size(),
                                                                            ""));
  const struct {
    std::string args, expected;
  } cases[] = {
      {"frame /nonexistent/frame.toml", "/nonexistent/frame.toml: cannot open the frame file"},
      {"frame " + file + " --case nope", "--case nope: " + file + " has no load case of that name; it has tip, torque"},
      {"frame " + file + " --modes 1000", "--modes 1000 is outside [0, 500]"},
      {"frame " + file + " --modes 40", "40 modes asked; give between 1 and 11 (the structure has 12 free"},
      {"frame " + file + " --set theory=euler", "--set theory: theory = \"euler\": is not one of timoshenko"},
      {"frame " + free_file, "the frame is a mechanism: node "},
      {"section round_tub --outer-diameter \"25 mm\" --wall \"1 mm\"", "unknown section shape 'round_tub'"},
      {"section round_tube --outer-diameter \"25 mm\"", "round_tube needs --wall"},
      {"section round_tube --outer-diameter \"25 mm\" --wall \"20 mm\"", "round_tube wall = 20 mm is outside"},
      {"section square_tube --side 25 --wall \"1 mm\"", "--side 25"},
  };
  for (const auto& c : cases) ExpectBadInput(c.args, c.expected);
  std::remove(file.c_str());
  std::remove(free_file.c_str());
}

}  // namespace
}  // namespace chassis::cli::testing

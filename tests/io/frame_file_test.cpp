#include "chassis/io/frame_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "chassis/core/constants.hpp"
#include "chassis/structures/frame_solve.hpp"
#include "io/io_test_support.hpp"

namespace chassis::io {
namespace {

using test_support::ErrorOf;
using test_support::Replace;

// A clamped tube cantilever of two members, a lumped mass, two load cases. Line numbers matter to the tests below.
// Top-level keys (nodes, members) come before the first [[table]]: TOML puts a key after it into that table.
const std::string kFrame = R"(name = "Test cantilever"
theory = "euler_bernoulli"
nodes = { unit = "mm", points = [["A", 0, 0, 0], ["B", 500, 0, 0], ["C", 1000, 0, 0]] }
members = { rows = [["M1", "A", "B", "tube", "steel"], ["M2", "B", "C", "tube", "steel", 0]] }

[[material]]
name = "steel"
youngs_modulus = "210 GPa"
poisson_ratio = 0.3
density = "7850 kg/m^3"
yield_strength = "355 MPa"

[[material]]
name = "al"
library = "al_6061_t6"

[[section]]
name = "tube"
shape = "round_tube"
outer_diameter = "40 mm"
wall = "2 mm"

[[section]]
name = "box"
shape = "thin_walled_closed"
unit = "mm"
points = [[0, 0], [50, 0], [50, 30], [0, 30]]
thickness = "2 mm"

[[member]]
id = "M3"
a = "B"
b = "C"
section = "box"
material = "al"
roll = "90 deg"

[[support]]
node = "A"
fixed = "all"

[[mass]]
name = "battery"
node = "C"
mass = "20 kg"

[[load_case]]
name = "tip"
forces = { unit = "kN", rows = [["C", 0, 0, -1]] }

[[load_case]]
name = "weight"
gravity = 1.0
distributed = { unit = "N/m", rows = [["M1", 0, 0, -100]] }
displacements = { unit = "mm", rows = [["C", "uy", 2]] }
)";

TEST(FrameFile, ReadsEveryTable) {
  const FrameFile f = ParseFrameFile(kFrame, "frame.toml");
  const auto& m = f.model;
  EXPECT_EQ(f.title, "Test cantilever");
  EXPECT_EQ(m.name, "frame.toml");
  EXPECT_EQ(m.theory, structures::BeamTheory::kEulerBernoulli);
  ASSERT_EQ(m.nodes.size(), 3u);
  EXPECT_DOUBLE_EQ(m.nodes[1].x, 0.5);
  ASSERT_EQ(m.members.size(), 3u);
  EXPECT_NEAR(m.members[2].roll, kPi / 2, 1e-15);
  EXPECT_NEAR(m.materials[0].shear_modulus, 210e9 / 2.6, 1e-3);
  EXPECT_DOUBLE_EQ(m.materials[1].youngs_modulus, 68.9e9);  // from the library row
  EXPECT_NEAR(m.sections[1].properties.j, 4.0 * std::pow(50.0 * 30.0e-6, 2) / (160e-3 / 2e-3), 1e-15);
  EXPECT_TRUE(m.supports[0].fixed[5]);
  EXPECT_DOUBLE_EQ(m.masses[0].mass, 20.0);
  ASSERT_EQ(m.load_cases.size(), 2u);
  EXPECT_DOUBLE_EQ(m.load_cases[0].nodal[0].force[2], -1000.0);
  EXPECT_NEAR(m.load_cases[1].gravity[2], -kStandardGravity, 1e-15);
  EXPECT_DOUBLE_EQ(m.load_cases[1].distributed[0].per_length[2], -100.0);
  EXPECT_DOUBLE_EQ(m.load_cases[1].prescribed[0].value, 0.002);
  // And it solves: the file's model is complete.
  EXPECT_EQ(structures::SolveFrame(m).cases.size(), 2u);
}

TEST(FrameFile, ErrorsNameTheLineTheRowAndTheRange) {
  const struct {
    std::string from, to, expected;
  } cases[] = {
      {"wall = \"2 mm\"", "wall = \"25 mm\"",
       "frame.toml:21: section[1] (tube): round_tube wall = 25 mm is outside the allowed range (0, 20] mm"},
      {"youngs_modulus = \"210 GPa\"", "youngs_modulus = \"210\"", "frame.toml:8: material[1].youngs_modulus = \"210\""},
      {"density = \"7850 kg/m^3\"", "density = \"-7850 kg/m^3\"",
       "frame.toml:10: material[1] (steel): density = -7850 kg/m^3 is outside the allowed range (0, 25000] kg/m^3"},
      {"[\"B\", 500, 0, 0]", "[\"B\", 500, 0]", "frame.toml:3: nodes.points row 2: has 3 elements; give 4"},
      {"[\"B\", 500, 0, 0]", "[\"B\", \"500\", 0, 0]", "nodes.points row 2: element 2 must be a number"},
      {"[\"C\", 1000, 0, 0]", "[\"B\", 1000, 0, 0]", "nodes.points row 3: the node B is given twice"},
      {"[\"M1\", \"A\", \"B\", \"tube\"", "[\"M1\", \"A\", \"D\", \"tube\"",
       "frame.toml:4: members.rows row 1: unknown node 'D'"},
      {"\"tube\", \"steel\", 0]", "\"tub\", \"steel\", 0]",
       "members.rows row 2: unknown section 'tub' (did you mean 'tube'?)"},
      {"fixed = \"all\"", "fixed = [\"ux\", \"uw\"]", "support[1].fixed: is not a degree of freedom"},
      {"shape = \"round_tube\"", "shape = \"round\"", "section[1].shape = \"round\": is not one of round_tube"},
      {"mass = \"20 kg\"", "mass = \"20 kN\"", "frame.toml:45: mass[1].mass = \"20 kN\""},
      {"gravity = 1.0", "gravity = 1000.0", "load_case[2].gravity = 1000: the factor of g must be within"},
      {"rows = [[\"C\", \"uy\", 2]]", "rows = [[\"C\", \"uq\", 2]]", "element 2 must be a degree of freedom"},
      {"theory = \"euler_bernoulli\"", "theory = \"euler\"", "theory = \"euler\": is not one of timoshenko"},
      {"[[mass]]", "[[masses]]", "unknown key 'the frame file.masses' (did you mean 'mass'?)"},
      {"roll = \"90 deg\"", "roll = 90", "member[1].roll = 90: has no unit"},
      {"thickness = \"2 mm\"", "thickness = \"2 m\"", "thin_walled_closed wall 1 thickness = 2000 mm is outside"},
  };
  for (const auto& c : cases) {
    const std::string message = ErrorOf([&] { ParseFrameFile(Replace(kFrame, c.from, c.to), "frame.toml"); });
    EXPECT_NE(message.find(c.expected), std::string::npos) << c.to << "\n  got: " << message;
  }
}

TEST(FrameFile, MechanismAndMissingFile) {
  // Without its support the cantilever is free: the model's error names the file and a node.
  const std::string free = Replace(kFrame, "[[support]]\nnode = \"A\"\nfixed = \"all\"\n", "");
  const std::string message = ErrorOf([&] { structures::SolveFrame(ParseFrameFile(free, "frame.toml").model); });
  EXPECT_NE(message.find("frame.toml: the frame is a mechanism: node "), std::string::npos) << message;
  const std::string missing = ErrorOf([] { LoadFrameFile("/nonexistent/frame.toml"); });
  EXPECT_NE(missing.find("/nonexistent/frame.toml: cannot open the frame file"), std::string::npos) << missing;
  EXPECT_NE(ErrorOf([] { ParseFrameFile("name = 'x'\n", "f.toml"); }).find("no [[material]]"), std::string::npos);
}

}  // namespace
}  // namespace chassis::io

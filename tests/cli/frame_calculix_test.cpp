// chassis frame --export-inp against CalculiX (Debian's calculix-ccx): the deck of a small 3D frame is run by ccx
// and its displacements and natural frequencies are compared with Chassis's. Skipped when ccx is not installed.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "cli_runner.hpp"

namespace chassis::cli::testing {
namespace {

bool HaveCcx() { return std::system("command -v ccx >/dev/null 2>&1") == 0; }

TEST(FrameCalculix, DisplacementsAndFrequenciesAgreeWithCalculix) {
  if (!HaveCcx()) GTEST_SKIP() << "ccx (CalculiX) is not installed";
  const std::string dir = Scratch("ccx");
  ASSERT_EQ(std::system(("mkdir -p " + dir).c_str()), 0);
  const CliRun r = Chassis("frame " + Data("frame_portal.toml") + " --json --modes 4 --export-inp " + dir + "/deck.inp");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(std::system(("cd " + dir + " && ccx deck >ccx.log 2>&1").c_str()), 0);
  const std::string dat = ReadFile(dir + "/deck.dat");
  ASSERT_FALSE(dat.empty());
  // The static step's node table: "node ux uy uz" in m; the frame's node k is CalculiX node k + 1.
  const auto at = dat.rfind("displacements (vx,vy,vz) for set NALL");
  ASSERT_NE(at, std::string::npos);
  std::istringstream table(dat.substr(at));
  std::string line;
  std::getline(table, line);
  std::getline(table, line);
  std::map<int, std::array<double, 3>> u;
  while (std::getline(table, line)) {
    std::istringstream words(line);
    int node = 0;
    std::array<double, 3> v{};
    if (!(words >> node >> v[0] >> v[1] >> v[2])) break;
    u[node] = v;
  }
  // CalculiX expands each B32R beam into 20-node bricks: clamped faces, joints and the coarse section mesh make
  // it 2-4 % stiffer than beam theory per member (a single clamped 40 x 20 mm bar: 4 %), up to 8 % here where two
  // clamped columns meet rigid joints; the tolerance is 10 %. A wrong axis, unit or orientation would be off by a
  // factor (the columns' 40/20 mm dimensions give 4 between their axes).
  const auto& nodes = j["load_cases"][0]["nodes"];
  int compared = 0;
  for (std::size_t k = 0; k < nodes.size(); ++k)
    for (int d = 0; d < 3; ++d) {
      const double chassis = nodes[k]["displacement_mm"][d].get<double>();
      if (std::abs(chassis) < 0.5) continue;  // the sizeable translations (the sway of about 1 to 5 mm)
      EXPECT_NEAR(1e3 * u[static_cast<int>(k) + 1][d] / chassis, 1.0, 0.10) << nodes[k]["id"] << " " << d;
      ++compared;
    }
  EXPECT_GE(compared, 6);
  // Frequencies: the *FREQUENCY step's table "mode eigenvalue omega f 0"; within 5 % (CalculiX 1.6-4.2 % higher).
  const auto eig = dat.find("E I G E N V A L U E   O U T P U T");
  ASSERT_NE(eig, std::string::npos);
  const std::regex row(R"(^\s+(\d+)\s+\S+\s+\S+\s+(\S+)\s+\S+\s*$)");
  std::istringstream modes(dat.substr(eig));
  std::vector<double> f;
  while (std::getline(modes, line) && f.size() < 4) {
    std::smatch m;
    if (std::regex_match(line, m, row)) f.push_back(std::stod(m[2]));
  }
  ASSERT_EQ(f.size(), 4u);
  for (std::size_t k = 0; k < 4; ++k)
    EXPECT_NEAR(f[k] / j["modes"][k]["frequency_Hz"].get<double>(), 1.0, 0.05) << "mode " << k + 1;
  std::system(("rm -rf " + dir).c_str());
}

}  // namespace
}  // namespace chassis::cli::testing

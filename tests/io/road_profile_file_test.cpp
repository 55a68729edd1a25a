#include "chassis/io/road_profile_file.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "chassis/core/error.hpp"
#include "chassis/ride/road_classification.hpp"
#include "chassis/ride/road_synthesis.hpp"

namespace chassis::io {
namespace {

std::string Message(const std::string& text) {
  try {
    ParseRoadProfileCsv(text, "road.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RoadProfileFile, ReadsMetresAndMillimetres) {
  const auto p = ParseRoadProfileCsv("# measured\ndistance_m,height_mm\n0,1\n0.5,2\n1.0,4\n", "road.csv");
  EXPECT_DOUBLE_EQ(p.spacing, 0.5);
  ASSERT_EQ(p.heights.size(), 3u);
  EXPECT_DOUBLE_EQ(p.heights[2], 0.004);
  const auto q = ParseRoadProfileCsv("x,z\n10,0\n10.2,0.1\n10.4,0.3\n", "road.csv", 0.1);
  EXPECT_DOUBLE_EQ(q.start, 10.0);
  EXPECT_NEAR(ride::HeightAt(q, 10.3), 0.2, 1e-12);
}

TEST(RoadProfileFile, MessagesNameTheProblem) {
  EXPECT_EQ(Message("s,z\n0,0\n1,0\n"),
            "road.csv: no distance column; name it one of distance_m, distance, x_m, x (the header has s, z)");
  EXPECT_NE(Message("x,q\n0,0\n1,0\n").find("no elevation column"), std::string::npos);
  EXPECT_EQ(Message("x,z\n0,0\n1,0\n1,0\n"), "road.csv:4: distance 1 m does not increase (previous 1 m)");
  EXPECT_NE(Message("x,z\n0,0\n").find("at least two points"), std::string::npos);
  EXPECT_NE(Message("x,z\n0,0\n1,abc\n").find("road.csv:3"), std::string::npos);
  EXPECT_THROW(ReadRoadProfileCsv("/nonexistent/road.csv"), InputError);
}

TEST(RoadProfileFile, WrittenProfileClassifiesAsItsClass) {
  // Round trip: a generated class B profile written to CSV (10 significant digits) and read back classifies as B
  // with the same G_d(n0) to 1e-6 (rounding of the written heights).
  ride::SynthesisOptions o;
  o.length = 4000.0;
  o.spacing = 0.1;
  const auto p = ride::GenerateProfile(ride::IsoRoadSpectrum(ride::RoadClass::kB), o);
  const std::string path = ::testing::TempDir() + "chassis_road_profile_test.csv";
  {
    std::ofstream out(path);
    out.precision(10);
    out << "distance_m,height_m\n";
    for (std::size_t i = 0; i < p.heights.size(); ++i) out << ride::SampleDistance(p, i) << "," << p.heights[i] << "\n";
  }
  const auto q = ReadRoadProfileCsv(path);
  std::remove(path.c_str());
  ASSERT_EQ(q.heights.size(), p.heights.size());
  const auto a = ride::ClassifyProfile(p), b = ride::ClassifyProfile(q);
  EXPECT_EQ(b.road_class, ride::RoadClass::kB);
  EXPECT_NEAR(b.gd_n0, a.gd_n0, 1e-6 * a.gd_n0);
}

}  // namespace
}  // namespace chassis::io

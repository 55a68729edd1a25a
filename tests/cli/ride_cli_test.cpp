#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

namespace chassis::cli::testing {
namespace {

const std::string kBook =
    "ride quarter-car --sprung-mass \"317.5 kg\" --unsprung-mass \"45.4 kg\" --spring \"22 kN/m\" --tyre \"192 kN/m\"";

TEST(RideCli, QuarterCarBookExample) {
  const CliRun r = Chassis(kBook + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  // Closed form of the 2x2 eigenproblem (book Eqs. 3.82-3.84) for the book's example: 1.2539 and 10.9353 Hz.
  ASSERT_EQ(j["natural_frequencies_Hz"].size(), 2u);
  EXPECT_NEAR(j["natural_frequencies_Hz"][0].get<double>(), 1.2539, 5e-5);
  EXPECT_NEAR(j["natural_frequencies_Hz"][1].get<double>(), 10.9353, 5e-5);
  ASSERT_EQ(j["mode_shapes"].size(), 2u);
  EXPECT_EQ(j["mode_shapes"][0]["mode"], "body bounce");
  EXPECT_GT(j["mode_shapes"][0]["amplitude_ratio"].get<double>(), 0.0);
  EXPECT_LT(j["mode_shapes"][1]["amplitude_ratio"].get<double>(), 0.0);
  EXPECT_TRUE(j.contains("frequency_response"));
  EXPECT_FALSE(j.contains("body_acceleration_rms_m_s2"));  // no road given
}

TEST(RideCli, QuarterCarOnARoad) {
  const CliRun r = Chassis(kBook + " --damper \"1500 N s/m\" --road C --speed \"80 km/h\" --cobble-pitch \"150 mm\" --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* k : {"body_acceleration_rms_m_s2", "weighted_acceleration_rms_m_s2", "vdv_m_s175",
                        "suspension_travel_rms_mm", "dynamic_tyre_load_rms_N", "wheel_hop_speed_kmh", "damped_modes",
                        "psd_n0_m3", "time_domain", "comfort"})
    EXPECT_TRUE(j.contains(k)) << k;
  // Spectral and time-domain r.m.s. agree within the library test's statistical tolerance (2 %; 2 km here, so 3 %).
  const double a = j["body_acceleration_rms_m_s2"], at = j["time_domain"]["body_acceleration_rms_m_s2"];
  EXPECT_NEAR(at, a, 0.03 * a);
  EXPECT_LT(j["weighted_acceleration_rms_m_s2"].get<double>(), a);
  // Wheel hop on cobbles: v = f_hop p = 10.935 Hz x 0.15 m = 1.640 m/s = 5.905 km/h.
  EXPECT_NEAR(j["wheel_hop_speed_kmh"].get<double>(), 10.9353 * 0.15 * 3.6, 1e-3);
  const auto& f = j["frequency_response"];
  ASSERT_EQ(f["frequency_Hz"].size(), f["body_displacement"].size());
  EXPECT_NEAR(f["body_displacement"][0].get<double>(), 1.0, 0.01);  // 0.1 Hz: the car follows the road
}

TEST(RideCli, CsvCurvesAndExplain) {
  const CliRun csv = Chassis(kBook + " --damper \"1500 N s/m\" --csv --curve frf");
  ASSERT_EQ(csv.exit_code, 0) << csv.err;
  EXPECT_EQ(csv.out.rfind("frequency_Hz,body_displacement,", 0), 0u) << csv.out.substr(0, 80);
  const CliRun ex = Chassis(kBook + " --damper \"1500 N s/m\" --road B --explain");
  ASSERT_EQ(ex.exit_code, 0) << ex.err;
  for (const char* s : {"Calculation", "Frequency determinant", "book Eqs. 3.82-3.84", "Weighted body acceleration",
                        "Energy balance", "ISO 8608"})
    EXPECT_NE(ex.out.find(s), std::string::npos) << s;
  const CliRun time = Chassis(kBook + " --damper \"1500 N s/m\" --road C --length \"200 m\" --csv --curve time");
  ASSERT_EQ(time.exit_code, 0) << time.err;
  EXPECT_EQ(time.out.rfind("time_s,road_mm,", 0), 0u);
}

TEST(RideCli, RoadClassSpectrum) {
  const CliRun r = Chassis("ride road --class C --speed \"80 km/h\" --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_DOUBLE_EQ(j["psd_n0_m3"].get<double>(), 256e-6);  // ISO 8608 class C geometric mean
  EXPECT_EQ(j["road_class"], "C");
  EXPECT_NEAR(j["rms_elevation_mm"].get<double>(), 15.23, 0.01);
  ASSERT_TRUE(j.contains("temporal_spectrum"));
  ASSERT_TRUE(j.contains("spatial_spectrum"));
  // G(f) = G(n) / v at f = n v.
  const double n0 = j["spatial_spectrum"]["n_cycles_per_m"][0], g0 = j["spatial_spectrum"]["psd_m3"][0];
  EXPECT_NEAR(j["temporal_spectrum"]["psd_m2_per_Hz"][0].get<double>(), g0 / (80 / 3.6), 1e-9 * g0);
  EXPECT_NEAR(j["temporal_spectrum"]["frequency_Hz"][0].get<double>(), n0 * 80 / 3.6, 1e-12);
  const CliRun k = Chassis("ride road --kappa 8.1e-7 --json");
  ASSERT_EQ(k.exit_code, 0) << k.err;
  EXPECT_DOUBLE_EQ(nlohmann::json::parse(k.out)["waviness"].get<double>(), 2.5);
}

TEST(RideCli, GeneratedAndMeasuredProfilesAreClassified) {
  const CliRun g = Chassis("ride road --class D --length \"3 km\" --json");
  ASSERT_EQ(g.exit_code, 0) << g.err;
  const auto j = nlohmann::json::parse(g.out);
  EXPECT_EQ(j["classification"]["road_class"], "D");
  const std::string path = Scratch("profile.csv");
  const CliRun csv = Chassis("ride road --class B --length \"3 km\" --seed 4 --csv --curve profile -o " + path);
  ASSERT_EQ(csv.exit_code, 0) << csv.err;
  // The profile curve is written in mm, which the reader accepts as the height_mm column.
  std::string text = ReadFile(path);
  ASSERT_EQ(text.rfind("distance_m,height_mm", 0), 0u);
  const CliRun c = Chassis("ride road --classify " + path + " --json");
  std::remove(path.c_str());
  ASSERT_EQ(c.exit_code, 0) << c.err;
  EXPECT_EQ(nlohmann::json::parse(c.out)["road_class"], "B");
}

TEST(RideCli, WeightingFactors) {
  const CliRun r = Chassis("ride weighting Wk --frequencies 0.5,1,2,4,8,16 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["weights"].size(), 6u);
  // ISO 2631-1:1997 Table 3, Wk at 0.5, 1, 2, 4, 8, 16 Hz: 0.418, 0.482, 0.531, 0.967, 1.036, 0.768 (within 0.1 %).
  const double table[] = {0.418, 0.482, 0.531, 0.967, 1.036, 0.768};
  for (std::size_t i = 0; i < 6; ++i) EXPECT_NEAR(j["weights"][i].get<double>(), table[i], 1e-3 * table[i] + 5e-4);
  const CliRun all = Chassis("ride weighting Wd --json");
  ASSERT_EQ(all.exit_code, 0) << all.err;
  EXPECT_EQ(nlohmann::json::parse(all.out)["weights"].size(), 44u);  // the one-third-octave bands 0.02-400 Hz
  const CliRun ex = Chassis("ride weighting Wf --frequencies 0.16 --explain");
  ASSERT_EQ(ex.exit_code, 0) << ex.err;
  EXPECT_NE(ex.out.find("Upward step"), std::string::npos);
}

TEST(RideCli, WeightingEvaluatesASignal) {
  // 20 s of a 1 m/s^2 amplitude sine at 8 Hz sampled at 1 kHz: a_w = W_k(8 Hz) / sqrt 2 = 0.733 m/s^2 (digital
  // filter within 0.5 %, 5 s settling left out).
  const std::string path = Scratch("signal.csv");
  {
    std::ofstream out(path);
    out << "time_s,acceleration_m_s2\n";
    for (int i = 0; i < 20000; ++i) out << i / 1000.0 << "," << std::sin(2 * 3.14159265358979 * 8.0 * i / 1000.0) << "\n";
  }
  const CliRun r = Chassis("ride weighting Wk --frequencies 8 --signal " + path + " --settle \"5 s\" --json");
  std::remove(path.c_str());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["weighted_acceleration_rms_m_s2"].get<double>(), 1.036 / std::sqrt(2.0), 0.005);
  for (const char* k : {"vdv_m_s175", "mtvv_m_s2", "crest_factor", "comfort"}) EXPECT_TRUE(j.contains(k)) << k;
}

TEST(RideCli, QuarterCarStudies) {
  const CliRun r = Chassis(kBook + " --damper \"1500 N s/m\" --road C --length \"500 m\" --skyhook \"2500 N s/m\" "
                           "--groundhook \"500 N s/m\" --semi-active skyhook:3000:300:5000 --carpet --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.contains("hooks"));
  EXPECT_LT(j["hooks"]["with_hooks"]["body_acceleration_rms_m_s2"].get<double>(),
            j["hooks"]["passive"]["body_acceleration_rms_m_s2"].get<double>());
  ASSERT_TRUE(j.contains("semi_active"));
  ASSERT_TRUE(j.contains("damping_study"));
  ASSERT_EQ(j["damping_study"]["optima"].size(), 3u);  // 0.6, 1 and 1.6 x K_s
  for (const auto& o : j["damping_study"]["optima"])
    EXPECT_LT(o["comfort_damping_N_s_m"].get<double>(), o["road_holding_damping_N_s_m"].get<double>());
  EXPECT_EQ(j["damping_study"]["points"].size(), 48u);  // 16 dampers per spring
  const CliRun csv = Chassis(kBook + " --damper \"1500 N s/m\" --road C --length \"200 m\" --carpet --csv --curve carpet");
  ASSERT_EQ(csv.exit_code, 0) << csv.err;
  EXPECT_EQ(csv.out.rfind("spring_N_m,damper_N_s_m,damping_ratio,", 0), 0u);
}

TEST(RideCli, HalfCarPitchBounceAndOlley) {
  const std::string car =
      "ride half-car --sprung-mass \"1200 kg\" --pitch-inertia \"1915 kg m^2\" --cg-to-front \"1.2 m\" "
      "--cg-to-rear \"1.4 m\" --front-spring \"22.1 kN/m\" --rear-spring \"34 kN/m\" --front-tyre \"400 kN/m\" "
      "--rear-tyre \"400 kN/m\" --front-damper \"2500 N s/m\" --rear-damper \"2500 N s/m\"";
  const CliRun r = Chassis(car + " --road C --roll-frequency \"1.1 Hz\" --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* k : {"bounce_frequency_Hz", "pitch_frequency_Hz", "dynamic_index", "modes", "olley", "damped_modes",
                        "frequency_response", "front_seat_weighted_acceleration_rms_m_s2", "heave_filter_zero_Hz"})
    EXPECT_TRUE(j.contains(k)) << k;
  ASSERT_EQ(j["olley"].size(), 4u);
  for (const auto& c : j["olley"]) EXPECT_TRUE(c["pass"].get<bool>()) << c["criterion"];
  // Heave input vanishes at f = v / (2 L) = 22.22 / 5.2 = 4.274 Hz.
  EXPECT_NEAR(j["heave_filter_zero_Hz"].get<double>(), 80 / 3.6 / 5.2, 1e-9);
  EXPECT_EQ(j["modes"][0]["mode"], "bounce");
  const CliRun bad = Chassis(car + " --speed \"0 km/h\"");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("need a speed > 0"), std::string::npos) << bad.err;
}

TEST(RideCli, QuarterCarOverRoadEvents) {
  // The library test's 10 cm, 0.5 m bump at 60 km/h throws the wheel off the road.
  const CliRun r = Chassis(kBook + " --damper \"1500 N s/m\" --speed \"60 km/h\" --event bump:20:0.5:0.1 "
                           "--event cobbles:25:10:0.01:0.15 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.contains("road_events"));
  EXPECT_GE(j["road_events"]["lift_offs"].get<int>(), 1);
  EXPECT_EQ(j["road_events"]["min_tyre_load_N"].get<double>(), 0.0);
  const CliRun bad = Chassis(kBook + " --event bumb:20:0.5:0.1");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("did you mean 'bump'"), std::string::npos) << bad.err;
  const CliRun cob = Chassis(kBook + " --event cobbles:10:20:0.02");
  EXPECT_EQ(cob.exit_code, 2);
  EXPECT_NE(cob.err.find("cobbles need their pitch"), std::string::npos) << cob.err;
}

TEST(RideCli, VehicleFileFullCar) {
  const std::string car = Data("suspension_hatchback.toml");
  const CliRun r = Chassis("ride " + car + " --road C --speed \"80 km/h\" --length \"1 km\" --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["natural_frequencies_Hz"].size(), 7u);
  for (const char* k : {"weighted_acceleration_rms_m_s2", "vdv_m_s175", "heave_acceleration_rms_m_s2",
                        "roll_acceleration_rms_rad_s2", "corners", "mode_shapes", "notes", "axles"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_TRUE(j["corners"].contains("RR"));
  // The energy balance of the run closes to the integration error.
  EXPECT_LT(std::abs(j["energy_residual_J"].get<double>()), 1e-4 * j["road_work_J"].get<double>());
  // The --set override reaches the model: a stiffer front tyre raises the front wheel-hop frequency.
  const CliRun stiff = Chassis("ride " + car + " --set suspension.front.tyre_rate=\"300 N/mm\" --json");
  ASSERT_EQ(stiff.exit_code, 0) << stiff.err;
  const auto js = nlohmann::json::parse(stiff.out), j0 = nlohmann::json::parse(Chassis("ride " + car + " --json").out);
  EXPECT_GT(js["natural_frequencies_Hz"][3].get<double>(), j0["natural_frequencies_Hz"][3].get<double>());
  const CliRun none = Chassis("ride " + Data("hatchback.toml"));
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.err.find("has no [suspension.front]"), std::string::npos) << none.err;
  const CliRun bad = Chassis("ride " + car + " --road C --coherence sideways");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("give isotropic, identical or independent"), std::string::npos) << bad.err;
}

TEST(RideCli, BadInputsAreExplained) {
  struct Case {
    std::string args, message;
  };
  const std::vector<Case> cases = {
      {"ride quarter-car --sprung-mass \"317.5 kg\" --unsprung-mass \"45.4 kg\" --spring \"-22 kN/m\" --tyre \"192 kN/m\"",
       "--spring -22 kN/m: must be > 0"},
      {kBook + " --damper \"1500 N s/m\" --road C --speed \"0 km/h\"", "needs a speed > 0"},
      {kBook + " --road C", "--road needs --damper"},
      {kBook + " --damper \"1500 N s/m\" --road Q", "unknown road class 'Q'"},
      {"ride road --class Q", "unknown road class 'Q': give an ISO 8608 class, one of A, B, C, D, E, F, G, H"},
      {"ride road --road Z", "unknown road class 'Z'"},
      {"ride road --class C --speed \"0 km/h\"", "needs a speed > 0"},
      {"ride road", "give --class A..H"},
      {"ride road --classify /nonexistent.csv", "nonexistent"},
      {"ride weighting Wz", "unknown frequency weighting 'Wz'"},
      {"ride weighting Wk --frequencies 1,,2", "an empty entry"},
      {"ride weighting Wk --frequencies -3", "a frequency must be in (0, 10000] Hz"},
      {"ride quarter-car --sprung-mass \"317.5 m\" --unsprung-mass \"45.4 kg\" --spring \"22 kN/m\" --tyre \"192 kN/m\"",
       "--sprung-mass 317.5 m"},
      {kBook + " --damper \"1500 N s/m\" --road C --length \"-1 km\"", "--length"},
      {"ride", "give a vehicle file"},
      {kBook + " --carpet", "add --road"},
      {kBook + " --damper \"1500 N s/m\" --road C --length \"200 m\" --semi-active sky:1:2:3", "skyhook or groundhook"},
      {kBook + " --damper \"1500 N s/m\" --road C --length \"200 m\" --semi-active skyhook:3000", "LAW:GAIN:CMIN:CMAX"},
  };
  for (const auto& c : cases) {
    const CliRun r = Chassis(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << c.args;
  }
}

}  // namespace
}  // namespace chassis::cli::testing

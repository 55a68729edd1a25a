// chassis sound add|background|room|field: decibel arithmetic, background correction, the diffuse field of a room
// and the sound field of a point source (book sections 5.2.6-5.2.10).

#include <CLI/CLI.hpp>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "analysis_options.hpp"
#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"
#include "chassis/nvh/decibel.hpp"
#include "chassis/nvh/room_acoustics.hpp"
#include "chassis/nvh/sound_field.hpp"
#include "command_registry.hpp"
#include "common.hpp"
#include "sound_cli.hpp"

namespace chassis::cli {
namespace {

using D = units::Dimension;

struct AddArgs {
  CommonArgs common;
  std::vector<std::string> levels;
};

void AddAdd(CLI::App& sound) {
  auto* c = sound.add_subcommand("add", "Adds levels of uncorrelated sources (10 log10 sum 10^(L/10)), their energy "
                                        "average, and the in-phase coherent sum of equal-frequency tones");
  auto a = std::make_shared<AddArgs>();
  c->add_option("levels", a->levels, "Levels, e.g. 80dB 83dB")->required();
  AddOutputOptions(c, a->common);
  c->callback([a] {
    std::vector<double> l;
    std::vector<nvh::Tone> tones;
    for (std::size_t i = 0; i < a->levels.size(); ++i) {
      l.push_back(ParseLevelOption("level " + std::to_string(i + 1), a->levels[i]));
      tones.push_back({l.back(), 0.0});
    }
    report::Report rep;
    rep.title = "Sum of " + std::to_string(l.size()) + " sound levels";
    rep.data.List("levels_dB", l, D::kDimensionless, "")
        .Number("total_dB", nvh::AddLevels(l), 5)
        .Number("energy_average_dB", nvh::AverageLevel(l), 5)
        .Number("coherent_in_phase_dB", nvh::AddCoherent(tones), 5);
    rep.AddHeadline("Total (incoherent)", {"total_dB"}, "dB")
        .AddHeadline("Energy average", {"energy_average_dB"}, "dB")
        .AddHeadline("Coherent, in phase", {"coherent_in_phase_dB"}, "dB (tones of one frequency; the upper bound)");
    rep.assumptions.push_back("incoherent: uncorrelated sources, energies add (two equal levels: +3.01 dB)");
    Emit(rep, a->common);
  });
}

struct BackgroundArgs {
  CommonArgs common;
  std::string total, background;
};

void AddBackground(CLI::App& sound) {
  auto* c = sound.add_subcommand("background", "The level of a source measured over background noise, "
                                               "10 log10(10^(Lt/10) - 10^(Lb/10)), with ISO 3744's validity");
  auto a = std::make_shared<BackgroundArgs>();
  c->add_option("total", a->total, "Level with the source running, e.g. 90dB")->required();
  c->add_option("background", a->background, "Background level alone, e.g. 85dB")->required();
  AddOutputOptions(c, a->common);
  c->callback([a] {
    const nvh::BackgroundCorrection b = nvh::SubtractBackground(ParseLevelOption("total", a->total),
                                                                ParseLevelOption("background", a->background));
    report::Report rep;
    rep.title = "Background correction";
    rep.data.Number("source_dB", b.source_level, 5)
        .Number("correction_dB", b.correction, 4)
        .Number("difference_dB", b.difference, 4)
        .Flag("valid", b.valid);
    rep.AddHeadline("Source level", {"source_dB"}, "dB")
        .AddHeadline("Correction", {"correction_dB"}, "dB subtracted from the total");
    if (!b.valid)
      rep.warnings.push_back("the total is less than 6 dB above the background: ISO 3744:2010 (8.2.3) accepts no "
                             "correction there; the source level is an upper bound");
    Emit(rep, a->common);
  });
}

struct RoomArgs {
  CommonArgs common;
  std::string volume;
  std::vector<std::string> surfaces;
  std::string temperature = "20 degC";
  std::string power_level;
  std::string q = "1";
};

report::Report RoomReport(const RoomArgs& a) {
  nvh::Room room;
  room.volume = ParseBoundedOption("--volume", a.volume, D::kVolume, Range::Positive(1e7), "m^3");
  for (const std::string& s : a.surfaces) {
    const std::size_t colon = s.find(':');
    if (colon == std::string::npos)
      throw InputError("--surface \"" + s + "\": give area:absorption, e.g. \"20 m^2:0.3\"");
    const double area = ParseBoundedOption("--surface", s.substr(0, colon), D::kArea, Range::Positive(1e6), "m^2");
    const double alpha = ParseBoundedOption("--surface", s.substr(colon + 1), D::kDimensionless,
                                            Range::Closed(0.0, 1.0), "");
    room.surfaces.push_back({area, alpha});
  }
  const double c = nvh::SpeedOfSound(ParseTemperatureOption("--temperature", a.temperature));
  const nvh::RoomAcoustics r = nvh::AnalyseRoom(room, c);
  const double q = ParseBoundedOption("--q", a.q, D::kDimensionless, Range::Closed(1.0, 100.0), "");
  report::Report rep;
  rep.title = "Diffuse field of a room of " + FormatQuantity(room.volume, D::kVolume, "m^3");
  auto& j = rep.data;
  j.Add("volume", room.volume, D::kVolume, "m^3")
      .Add("surface_area", r.surface_area, D::kArea, "m^2")
      .Add("absorption_area", r.absorption_area, D::kArea, "m^2")
      .Number("mean_absorption", r.mean_absorption)
      .Add("sabine_reverberation_time", r.sabine_time, D::kTime, "s")
      .Add("eyring_reverberation_time", r.eyring_time, D::kTime, "s")
      .Add("room_constant", r.room_constant, D::kArea, "m^2")
      .Add("critical_distance", nvh::CriticalDistance(q, r.room_constant), D::kLength, "m")
      .Add("schroeder_frequency", r.schroeder_frequency, D::kFrequency, "Hz")
      .Add("speed_of_sound", c, D::kSpeed, "m/s")
      .Number("directivity_factor", q);
  rep.AddHeadline("Reverberation time T60", {"sabine_reverberation_time", "eyring_reverberation_time"},
                  "(Sabine, Eyring)")
      .AddHeadline("Absorption area, mean absorption", {"absorption_area", "mean_absorption"})
      .AddHeadline("Room constant", {"room_constant"})
      .AddHeadline("Critical distance", {"critical_distance"}, "at Q = " + text::FormatNumber(q))
      .AddHeadline("Schroeder frequency", {"schroeder_frequency"}, "(diffuse-field averages hold above it)");
  if (!a.power_level.empty()) {
    const double lw = ParseLevelOption("--power-level", a.power_level);
    j.Number("power_level_dB", lw, 5);
    auto& rows = j.Rows("field");
    for (int i = 0; i <= 60; ++i) {
      const double d = 0.1 * std::pow(10.0, i / 30.0);  // 0.1 m .. 10 m
      rows.Row()
          .Add("distance", d, D::kLength, "m")
          .Number("level_dB", nvh::RoomPressureLevel(lw, q, d, r.room_constant), 4)
          .Number("direct_dB", lw + 10.0 * std::log10(q / (4.0 * kPi * d * d)), 4)
          .Number("reverberant_dB", lw + 10.0 * std::log10(4.0 / r.room_constant), 4);
    }
    rep.curves.push_back({"field", "Direct plus reverberant field Lp = LW + 10 log10(Q / (4 pi r^2) + 4 / R)", "field",
                          "distance", {"level_dB", "direct_dB", "reverberant_dB"}, "Lp (dB)", {}, {}});
  }
  rep.assumptions.push_back("diffuse reverberant field (Sabine 24 ln10 V / (c A); Eyring with -S ln(1 - alpha))");
  return rep;
}

void AddRoom(CLI::App& sound) {
  auto* c = sound.add_subcommand("room", "Reverberation time (Sabine, Eyring), room constant, critical distance and "
                                         "the direct plus reverberant field of a source (book section 5.2.10)");
  auto a = std::make_shared<RoomArgs>();
  c->add_option("--volume", a->volume, "Room volume, e.g. \"240 m^3\"")->required();
  c->add_option("--surface", a->surfaces, "Surface as area:absorption, e.g. \"80 m^2:0.6\" (repeat)")->required();
  c->add_option("--temperature", a->temperature, "Air temperature")->capture_default_str();
  c->add_option("--power-level", a->power_level, "Sound power level LW of a source, e.g. 90dB (adds the field)");
  c->add_option("--q", a->q, "Directivity factor Q of the source, [1, 100]")->capture_default_str();
  AddOutputOptions(c, a->common);
  c->callback([a] { Emit(RoomReport(*a), a->common); });
}

struct FieldArgs {
  CommonArgs common;
  std::string frequency = "1 kHz", distance = "1 m", temperature = "20 degC", pressure = "101.325 kPa";
  std::string level;
  std::string q = "1";
};

void AddField(CLI::App& sound) {
  auto* c = sound.add_subcommand("field", "Speed of sound, rho c, wavelength and near/far field at a distance from a "
                                          "point source; with --level its sound power (Eqs. 5.14, 5.18)");
  auto a = std::make_shared<FieldArgs>();
  c->add_option("--frequency", a->frequency, "Frequency")->capture_default_str();
  c->add_option("--distance", a->distance, "Distance from the source")->capture_default_str();
  c->add_option("--temperature", a->temperature, "Air temperature")->capture_default_str();
  c->add_option("--pressure", a->pressure, "Static air pressure")->capture_default_str();
  c->add_option("--level", a->level, "Sound pressure level measured at the distance, e.g. 80dB");
  c->add_option("--q", a->q, "Directivity factor Q: 1 free, 2 on a plane, 4 edge, 8 corner")->capture_default_str();
  AddOutputOptions(c, a->common);
  c->callback([a] {
    nvh::AirState air;
    air.temperature = ParseTemperatureOption("--temperature", a->temperature);
    air.pressure = ParseBoundedOption("--pressure", a->pressure, D::kPressure, Range::Closed(1e3, 2e5), "kPa");
    const double f = ParseBoundedOption("--frequency", a->frequency, D::kFrequency, Range::Positive(1e6), "Hz");
    const double r = ParseBoundedOption("--distance", a->distance, D::kLength, Range::Positive(1e5), "m");
    const double q = ParseBoundedOption("--q", a->q, D::kDimensionless, Range::Closed(1.0, 100.0), "");
    const double c0 = nvh::SpeedOfSound(air.temperature), rho_c = nvh::CharacteristicImpedance(air);
    const nvh::SphericalWaveField w = nvh::PointSourceField(f, r, c0);
    report::Report rep;
    rep.title = "Sound in air at " + FormatQuantity(f, D::kFrequency, "Hz") + ", " + FormatQuantity(r, D::kLength, "m") +
                " from a point source";
    auto& j = rep.data;
    j.Add("speed_of_sound", c0, D::kSpeed, "m/s")
        .Add("density", nvh::AirDensity(air), D::kDensity, "kg/m^3")
        .Add("characteristic_impedance", rho_c, D::kAcousticImpedance, "rayl")
        .Add("wavelength", nvh::Wavelength(f, c0), D::kLength, "m")
        .Number("wavenumber_rad_per_m", nvh::Wavenumber(f, c0))
        .Number("kr", w.kr)
        .Flag("far_field", w.far_field)
        .Number("velocity_excess_dB", w.velocity_excess_db)
        .Number("intensity_minus_pressure_level_dB", nvh::IntensityMinusPressureLevel(rho_c), 4)
        .Number("directivity_index_dB", nvh::DirectivityIndex(q), 4);
    rep.AddHeadline("Speed of sound, rho c", {"speed_of_sound", "characteristic_impedance"})
        .AddHeadline("Wavelength, k r", {"wavelength", "kr"}, w.far_field ? "(far field)" : "(near field: k r < 2 pi)")
        .AddHeadline("LI - Lp", {"intensity_minus_pressure_level_dB"}, "dB (Eq. 5.14)");
    if (!a->level.empty()) {
      const double lp = ParseLevelOption("--level", a->level);
      j.Number("pressure_level_dB", lp, 5)
          .Number("intensity_level_dB", lp + nvh::IntensityMinusPressureLevel(rho_c), 5)
          .Number("power_level_dB", nvh::PowerLevelFromPressureLevel(lp, r, q, rho_c), 5);
      rep.AddHeadline("Sound power level LW", {"power_level_dB"}, "dB re 1 pW (Eq. 5.18, DI = " +
                                                                      text::FormatNumber(nvh::DirectivityIndex(q), 3) +
                                                                      " dB)");
      if (!w.far_field)
        rep.warnings.push_back("k r < 2 pi: the position is in the near field; a power from it is approximate");
    }
    Emit(rep, a->common);
  });
}

void Register(CLI::App& app) {
  CLI::App* sound = app.get_subcommand("sound");  // added by sound.cpp (order 110)
  AddAdd(*sound);
  AddBackground(*sound);
  AddRoom(*sound);
  AddField(*sound);
}

const CommandRegistration kRegistration(111, Register);

}  // namespace
}  // namespace chassis::cli

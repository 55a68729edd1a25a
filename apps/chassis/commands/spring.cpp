// chassis spring coil --rate ... --wire-diameter ... --mean-diameter ...: spring design calculators (book
// section 3.4).

#include <CLI/CLI.hpp>
#include <cmath>
#include <memory>
#include <optional>
#include <string>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/suspension/coil_spring.hpp"
#include "chassis/suspension/spring_types.hpp"
#include "command_registry.hpp"
#include "common.hpp"
#include "spring_cli.hpp"

namespace chassis::cli {

void spring_cli::RethrowNamingOption(const InputError& e, std::initializer_list<OptionName> names) {
  const std::string message = e.what();
  for (const auto& n : names)
    if (message.rfind(std::string(n.parameter) + " ", 0) == 0)
      throw InputError(std::string(n.option) + " " + n.text + ": " + message);
  throw e;
}

namespace {

using units::Dimension;

struct CoilArgs {
  CommonArgs common;
  std::string rate, wire, mean, shear = "79.3 GPa", density = "7850 kg/m^3", free_length, force;
  std::string ends = "squared_ground";
};

suspension::CoilEnds Ends(const std::string& s) {
  if (s == "plain") return suspension::CoilEnds::kPlain;
  if (s == "plain_ground") return suspension::CoilEnds::kPlainGround;
  if (s == "squared") return suspension::CoilEnds::kSquared;
  return suspension::CoilEnds::kSquaredGround;
}

Report CoilReport(const suspension::CoilSpringDesignInput& in, const suspension::CoilSpringDesign& d,
                  const std::string& ends) {
  Report rep;
  rep.title = "Coil spring of " + Cell(in.rate / 1000.0) + " N/mm, wire " + Cell(in.wire_diameter * 1000.0) +
              " mm on a " + Cell(in.mean_diameter * 1000.0) + " mm mean diameter";
  AddSummary(rep, "Active coils", d.active_coils);
  AddSummary(rep, "Total coils (" + ends + ")", d.total_coils);
  AddSummary(rep, "Spring index D/d", d.spring_index);
  AddSummary(rep, "Wahl factor", d.wahl_factor);
  AddSummary(rep, "Shear stress per kN", d.stress_per_force * 1000.0 / 1e6, "MPa");
  AddSummary(rep, "Solid length", d.solid_length * 1000.0, "mm");
  AddSummary(rep, "Active mass", d.active_mass, "kg", 3);
  AddSummary(rep, "Surge frequency", d.surge_frequency, "Hz", 3);
  auto& j = rep.json;
  j["rate_N_mm"] = in.rate / 1000.0;
  j["wire_diameter_mm"] = in.wire_diameter * 1000.0;
  j["mean_diameter_mm"] = in.mean_diameter * 1000.0;
  j["shear_modulus_GPa"] = in.shear_modulus / 1e9;
  j["ends"] = ends;
  j["active_coils"] = d.active_coils;
  j["total_coils"] = d.total_coils;
  j["spring_index"] = d.spring_index;
  j["wahl_factor"] = d.wahl_factor;
  j["stress_per_force_MPa_per_kN"] = d.stress_per_force * 1000.0 / 1e6;
  j["solid_length_mm"] = d.solid_length * 1000.0;
  j["active_mass_kg"] = d.active_mass;
  j["surge_frequency_Hz"] = d.surge_frequency;
  j["free_length_mm"] = in.free_length ? nlohmann::json(*in.free_length * 1000.0) : nlohmann::json(nullptr);
  j["force_at_solid_N"] = d.force_at_solid ? nlohmann::json(*d.force_at_solid) : nlohmann::json(nullptr);
  j["stress_at_solid_MPa"] =
      d.stress_at_solid ? nlohmann::json(*d.stress_at_solid / 1e6) : nlohmann::json(nullptr);
  j["working_force_N"] = in.force ? nlohmann::json(*in.force) : nlohmann::json(nullptr);
  j["working_deflection_mm"] =
      d.working_deflection ? nlohmann::json(*d.working_deflection * 1000.0) : nlohmann::json(nullptr);
  j["working_stress_MPa"] =
      d.working_stress ? nlohmann::json(*d.working_stress / 1e6) : nlohmann::json(nullptr);
  if (d.stress_at_solid) AddSummary(rep, "Stress at solid", *d.stress_at_solid / 1e6, "MPa");
  if (d.working_stress) {
    AddSummary(rep, "Deflection at the working load", *d.working_deflection * 1000.0, "mm");
    AddSummary(rep, "Stress at the working load", *d.working_stress / 1e6, "MPa");
  }
  if (d.spring_index < 4.0 || d.spring_index > 12.0)
    rep.warnings.push_back("spring index " + Cell(d.spring_index, 3) + " is outside the usual 4..12");
  rep.explanation = d.explanation;
  return rep;
}

struct OtherArgs {
  CommonArgs common;
  std::string diameter, inner = "0 mm", length, shear = "79.3 GPa", lever;  // torsion bar
  int leaves = 1;                                                           // leaf
  std::string width, thickness, span, youngs = "207 GPa", load;  // leaf (and the rising rate's load)
  std::string frequency, travel = "80 mm";                       // rising rate
};

void AddTorsionBar(CLI::App* c) {
  auto* t = c->add_subcommand("torsion-bar",
                              "Torsion bar: k_t = G pi (d^4 - d_i^4) / (32 L), k_t / r^2 at a lever");
  auto a = std::make_shared<OtherArgs>();
  t->add_option("--diameter", a->diameter, "Bar diameter d, e.g. \"25 mm\"")->required();
  t->add_option("--length", a->length, "Active length L, e.g. \"1.2 m\"")->required();
  t->add_option("--inner-diameter", a->inner, "Bore of a tubular bar")->capture_default_str();
  t->add_option("--shear-modulus", a->shear, "Shear modulus G")->capture_default_str();
  t->add_option("--lever", a->lever, "Lever arm r for the rate at its end, e.g. \"350 mm\"");
  AddCommonOptions(t, a->common, false);
  t->callback([a] {
    const double g = ParseOption("--shear-modulus", a->shear, Dimension::kPressure);
    const double d = ParseOption("--diameter", a->diameter, Dimension::kLength);
    const double di = ParseOption("--inner-diameter", a->inner, Dimension::kLength);
    const double len = ParseOption("--length", a->length, Dimension::kLength);
    std::optional<double> lever;
    if (!a->lever.empty()) lever = ParseOption("--lever", a->lever, Dimension::kLength);
    Report rep;
    rep.title = "Torsion bar";
    const double kt = spring_cli::NamingOptions({{"torsion bar shear modulus", "--shear-modulus", a->shear},
                                                 {"torsion bar diameter", "--diameter", a->diameter},
                                                 {"torsion bar bore", "--inner-diameter", a->inner},
                                                 {"torsion bar length", "--length", a->length}},
                                                [&] { return suspension::TorsionBarStiffness(g, d, di, len); });
    AddSummary(rep, "Torsional stiffness", kt, "N m/rad");
    rep.json["torsional_stiffness_N_m_rad"] = kt;
    rep.json["rate_at_lever_N_mm"] = nullptr;
    if (lever) {
      const double k = spring_cli::NamingOptions({{"lever", "--lever", a->lever}},
                                                 [&] { return suspension::TorsionBarRateAtLever(kt, *lever); });
      AddSummary(rep, "Rate at the lever", k / 1000.0, "N/mm");
      rep.json["rate_at_lever_N_mm"] = k / 1000.0;
    }
    rep.explanation = suspension::ExplainTorsionBar(g, d, di, len, lever);
    Emit(rep, a->common);
  });
}

void AddLeaf(CLI::App* c) {
  auto* t = c->add_subcommand(
      "leaf", "Semi-elliptic leaf spring: k = 8 n E b t^3 / (3 L^3), stress 3 F L / (2 n b t^2)");
  auto a = std::make_shared<OtherArgs>();
  t->add_option("--leaves", a->leaves, "Number of leaves n")->required();
  t->add_option("--width", a->width, "Leaf width b, e.g. \"60 mm\"")->required();
  t->add_option("--thickness", a->thickness, "Leaf thickness t, e.g. \"8 mm\"")->required();
  t->add_option("--span", a->span, "Span L between the eyes, e.g. \"1.2 m\"")->required();
  t->add_option("--youngs-modulus", a->youngs, "Young's modulus E")->capture_default_str();
  t->add_option("--load", a->load, "A load at the middle, for its stress, e.g. \"4 kN\"");
  AddCommonOptions(t, a->common, false);
  t->callback([a] {
    suspension::LeafSpring s{a->leaves, ParseOption("--width", a->width, Dimension::kLength),
                             ParseOption("--thickness", a->thickness, Dimension::kLength),
                             ParseOption("--span", a->span, Dimension::kLength),
                             ParseOption("--youngs-modulus", a->youngs, Dimension::kPressure)};
    std::optional<double> load;
    if (!a->load.empty()) load = ParseOption("--load", a->load, Dimension::kForce);
    Report rep;
    rep.title = "Leaf spring";
    const double k = spring_cli::NamingOptions({{"leaves", "--leaves", std::to_string(a->leaves)},
                                                {"leaf width", "--width", a->width},
                                                {"leaf thickness", "--thickness", a->thickness},
                                                {"leaf span", "--span", a->span},
                                                {"Young's modulus", "--youngs-modulus", a->youngs}},
                                               [&] { return suspension::LeafSpringRate(s); });
    AddSummary(rep, "Rate", k / 1000.0, "N/mm");
    rep.json["rate_N_mm"] = k / 1000.0;
    rep.json["stress_MPa"] = nullptr;
    rep.json["deflection_mm"] = nullptr;
    if (load) {
      const double sigma = spring_cli::NamingOptions({{"leaf spring load", "--load", a->load}},
                                                     [&] { return suspension::LeafSpringStress(s, *load); });
      AddSummary(rep, "Bending stress", sigma / 1e6, "MPa");
      rep.json["stress_MPa"] = sigma / 1e6;
      rep.json["deflection_mm"] = *load / k * 1000.0;
    }
    rep.explanation = suspension::ExplainLeafSpring(s, load);
    Emit(rep, a->common);
  });
}

void AddRisingRate(CLI::App* c) {
  auto* t =
      c->add_subcommand("rising-rate",
                        "Spring curve for a load-independent ride frequency, F = F_0 exp((2 pi f)^2 x / g) "
                        "(book Eq. 3.22-3.28)");
  auto a = std::make_shared<OtherArgs>();
  t->add_option("--load", a->load, "Static load F_0 on the spring, e.g. \"3.5 kN\"")->required();
  t->add_option("--frequency", a->frequency, "Ride frequency f, e.g. \"1.2 Hz\"")->required();
  t->add_option("--travel", a->travel, "Travel each way for the curve")->capture_default_str();
  AddCommonOptions(t, a->common, false);
  t->callback([a] {
    const double f0 = ParseOption("--load", a->load, Dimension::kForce);
    const double f = ParseOption("--frequency", a->frequency, Dimension::kFrequency);
    const double travel = ParseOption("--travel", a->travel, Dimension::kLength);
    const auto curve = suspension::ConstantFrequencySpringCurve(f0, f, travel, travel, 33);
    Report rep;
    rep.title = "Spring for a constant ride frequency of " + Cell(f, 3) + " Hz";
    Curve cv{"spring",
             "Force and rate against compression",
             {"compression_mm", "force_N", "rate_N_mm"},
             {},
             0,
             {1},
             "N"};
    nlohmann::json points = nlohmann::json::array();
    for (const auto& p : curve) {
      cv.rows.push_back({p.compression * 1000.0, p.force, p.rate / 1000.0});
      points.push_back(
          {{"compression_mm", p.compression * 1000.0}, {"force_N", p.force}, {"rate_N_mm", p.rate / 1000.0}});
    }
    const double delta = kStandardGravity / std::pow(2.0 * kPi * f, 2);
    AddSummary(rep, "Static deflection (every load)", delta * 1000.0, "mm");
    AddSummary(rep, "Rate at the static load", curve[16].rate / 1000.0, "N/mm");
    rep.json["static_deflection_mm"] = delta * 1000.0;
    rep.json["rate_at_static_load_N_mm"] = curve[16].rate / 1000.0;
    rep.json["curve"] = points;
    rep.curves.push_back(std::move(cv));
    rep.explanation = suspension::ExplainConstantFrequencySpring(f0, f);
    Emit(rep, a->common);
  });
}

void Register(CLI::App& app) {
  auto* c = app.add_subcommand(
      "spring",
      "Spring design calculators (book sections 3.4, 3.9): `chassis spring "
      "coil|torsion-bar|leaf|rising-rate|air|from-wheel-rate`");
  c->require_subcommand(1);
  AddTorsionBar(c);
  AddLeaf(c);
  AddRisingRate(c);
  spring_cli::AddAirSpring(c);
  spring_cli::AddFromWheelRate(c);
  auto* coil =
      c->add_subcommand("coil",
                        "Coil spring: active coils for a rate, k = G d^4 / (8 n D^3), Wahl stress, solid "
                        "length, surge frequency");
  auto a = std::make_shared<CoilArgs>();
  coil->add_option("--rate", a->rate, "Spring rate, e.g. \"19.3 N/mm\"")->required();
  coil->add_option("--wire-diameter", a->wire, "Wire diameter d, e.g. \"12.7 mm\"")->required();
  coil->add_option("--mean-diameter", a->mean, "Mean coil diameter D, e.g. \"120 mm\"")->required();
  coil->add_option("--shear-modulus", a->shear, "Shear modulus G of the wire")->capture_default_str();
  coil->add_option("--density", a->density, "Density of the wire")->capture_default_str();
  coil->add_option("--free-length", a->free_length, "Free length, for the stress at solid, e.g. \"330 mm\"");
  coil->add_option("--force", a->force, "A working load for its deflection and stress, e.g. \"4 kN\"");
  coil->add_option("--ends", a->ends, "End type: plain, plain_ground, squared, squared_ground")
      ->check(CLI::IsMember({"plain", "plain_ground", "squared", "squared_ground"}))
      ->capture_default_str();
  AddCommonOptions(coil, a->common, false);
  coil->callback([a] {
    suspension::CoilSpringDesignInput in;
    in.rate = ParseOption("--rate", a->rate, Dimension::kStiffness);
    in.wire_diameter = ParseOption("--wire-diameter", a->wire, Dimension::kLength);
    in.mean_diameter = ParseOption("--mean-diameter", a->mean, Dimension::kLength);
    in.shear_modulus = ParseOption("--shear-modulus", a->shear, Dimension::kPressure);
    in.density = ParseOption("--density", a->density, Dimension::kDensity);
    if (!a->free_length.empty())
      in.free_length = ParseOption("--free-length", a->free_length, Dimension::kLength);
    if (!a->force.empty()) in.force = ParseOption("--force", a->force, Dimension::kForce);
    in.ends = Ends(a->ends);
    Emit(CoilReport(in, suspension::DesignCoilSpring(in), a->ends), a->common);
  });
}

const CommandRegistration kRegistration(45, Register);

}  // namespace
}  // namespace chassis::cli

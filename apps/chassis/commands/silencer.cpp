// chassis silencer FILE.toml: transmission and insertion loss of an intake or exhaust silencer described as a chain
// of elements (book section 5.6; the four-pole method with mean flow of nvh/silencer.hpp).

#include <CLI/CLI.hpp>
#include <memory>
#include <string>
#include <vector>

#include "analysis_options.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"
#include "chassis/io/silencer_file.hpp"
#include "chassis/nvh/silencer.hpp"
#include "command_registry.hpp"
#include "common.hpp"

namespace chassis::cli {
namespace {

using D = units::Dimension;

struct SilencerArgs {
  CommonArgs common;
  std::string file;
  std::vector<std::string> sets;
};

std::string KindName(nvh::SilencerElementKind k) {
  switch (k) {
    case nvh::SilencerElementKind::kPipe: return "pipe";
    case nvh::SilencerElementKind::kExtendedTube: return "extended tube";
    case nvh::SilencerElementKind::kHelmholtz: return "Helmholtz resonator";
    case nvh::SilencerElementKind::kQuarterWave: return "quarter-wave tube";
  }
  return "pipe";
}

report::Report SilencerReport(const io::SilencerFile& f) {
  const nvh::SilencerResult r = nvh::AnalyseSilencer(f.elements, f.options);
  report::Report rep;
  rep.title = "Silencer " + f.name + " (four-pole method with mean flow)";
  auto& j = rep.data;
  j.Text("name", f.name)
      .Add("sound_speed", f.options.sound_speed, D::kSpeed, "m/s")
      .Add("density", f.options.density, D::kDensity, "kg/m^3")
      .Add("flow_speed", f.options.inlet_flow_speed, D::kSpeed, "m/s")
      .Number("inlet_mach", r.inlet_mach)
      .Number("outlet_mach", r.outlet_mach)
      .Number("max_transmission_loss_dB", r.max_transmission_loss, 4)
      .Add("frequency_of_max", r.frequency_of_max, D::kFrequency, "Hz")
      .Add("cut_on_frequency", r.cut_on_frequency, D::kFrequency, "Hz");
  rep.AddHeadline("Largest transmission loss", {"max_transmission_loss_dB"},
                  "dB at " + FormatQuantity(r.frequency_of_max, D::kFrequency, "Hz", 4))
      .AddHeadline("Inlet Mach number", {"inlet_mach"})
      .AddHeadline("Plane waves up to", {"cut_on_frequency"}, "(first cross mode of the widest pipe)");
  auto& elements = j.Rows("elements");
  for (const nvh::SilencerElement& e : f.elements) {
    auto& row = elements.Row();
    row.Text("name", e.name).Text("type", KindName(e.kind)).Add("length", e.length, D::kLength, "mm").Add(
        "diameter", e.diameter, D::kLength, "mm");
    if (e.kind == nvh::SilencerElementKind::kExtendedTube) row.Add("chamber_diameter", e.outer_diameter, D::kLength, "mm");
    if (e.kind == nvh::SilencerElementKind::kHelmholtz) row.Add("volume", e.volume, D::kVolume, "l");
  }
  rep.tables.push_back({"Elements from the inlet (a Helmholtz resonator's length and diameter are its neck's)",
                        "elements",
                        {{"name", "element"}, {"type", "type"}, {"length", "length (mm)"}, {"diameter", "diameter (mm)"}}});
  auto& curve = j.Rows("loss");
  for (std::size_t i = 0; i < r.frequency.size(); ++i)
    curve.Row()
        .Add("frequency", r.frequency[i], D::kFrequency, "Hz")
        .Number("transmission_loss_dB", r.transmission_loss[i], 4)
        .Number("insertion_loss_dB", r.insertion_loss[i], 4);
  rep.curves.push_back({"loss", "Transmission loss (anechoic outlet) and insertion loss (against a straight pipe, "
                        "anechoic source, unflanged open end)", "loss", "frequency",
                        {"transmission_loss_dB", "insertion_loss_dB"}, "loss (dB)", {}, {}});
  if (f.options.highest > r.cut_on_frequency)
    rep.warnings.push_back("the range goes above " + FormatQuantity(r.cut_on_frequency, D::kFrequency, "Hz") +
                           ", where cross modes of the widest pipe propagate and the plane-wave model no longer holds");
  rep.assumptions.push_back("plane waves; mean flow convected in the pipes (Mach scaling with 1/area), none in the "
                            "branches; the acoustic losses of sudden area changes neglected");
  return rep;
}

void Register(CLI::App& app) {
  auto* c = app.add_subcommand("silencer", "Transmission and insertion loss of an intake or exhaust silencer, a chain "
                                           "of pipes, chambers, extended tubes and resonators (four-pole method with "
                                           "mean flow; book section 5.6)");
  auto a = std::make_shared<SilencerArgs>();
  c->add_option("file", a->file, "Silencer file (TOML; examples/nvh/silencer.toml)")->required();
  c->add_option("--set", a->sets, "Override a key of the file, e.g. --set \"flow_speed=40 m/s\"");
  AddOutputOptions(c, a->common);
  c->callback([a] {
    const io::SilencerFile f = io::LoadSilencerFile(a->file, a->sets);
    report::Report rep = SilencerReport(f);
    rep.sources.push_back(report::SourceFile("silencer", a->file));
    Emit(rep, a->common);
  });
}

const CommandRegistration kRegistration(112, Register);

}  // namespace
}  // namespace chassis::cli

#include "chassis/io/silencer_file.hpp"

#include <optional>
#include <string>

#include "chassis/core/error.hpp"
#include "io/toml_reader.hpp"

namespace chassis::io {
namespace {

using units::Dimension;

SilencerFile Read(const TomlDocument& doc) {
  SilencerFile file;
  file.source = doc.source();
  toml::table top = doc.root();
  const toml::node* elements = doc.root().get("elements");
  top.erase("elements");
  TableReader root(doc, top, "");
  file.name = root.OptionalString("name").value_or(doc.source());
  nvh::SilencerOptions& o = file.options;
  o.sound_speed = root.OptionalQuantity("sound_speed", Dimension::kSpeed).value_or(o.sound_speed);
  o.density = root.OptionalQuantity("density", Dimension::kDensity).value_or(o.density);
  o.inlet_flow_speed = root.OptionalQuantity("flow_speed", Dimension::kSpeed).value_or(0.0);
  o.lowest = root.OptionalQuantity("lowest", Dimension::kFrequency).value_or(o.lowest);
  o.highest = root.OptionalQuantity("highest", Dimension::kFrequency).value_or(o.highest);
  if (const auto points = root.OptionalInteger("points")) {
    if (*points < 2 || *points > 20000) root.Fail("points", "give 2 to 20000 frequencies");
    o.points = static_cast<int>(*points);
  }
  root.Finish();

  if (!elements || !elements->is_array_of_tables())
    throw InputError(doc.source() + ": no [[elements]] tables; give the chain from the inlet, e.g. [[elements]] "
                     "type = \"pipe\", length = \"500 mm\", diameter = \"50 mm\"");
  const toml::array& list = *elements->as_array();
  if (list.size() > 200)
    throw InputError(doc.source() + ": " + std::to_string(list.size()) + " [[elements]]; give at most 200");
  for (std::size_t i = 0; i < list.size(); ++i) {
    TableReader t(doc, *list[i].as_table(), "elements[" + std::to_string(i) + "]");
    nvh::SilencerElement e;
    const std::string type = t.Choice("type", {"pipe", "extended_tube", "helmholtz", "quarter_wave"});
    e.name = t.OptionalString("name").value_or(type + " " + std::to_string(i + 1));
    if (type == "pipe" || type == "quarter_wave") {
      e.kind = type == "pipe" ? nvh::SilencerElementKind::kPipe : nvh::SilencerElementKind::kQuarterWave;
      e.length = t.Quantity("length", Dimension::kLength, "\"300 mm\"");
      e.diameter = t.Quantity("diameter", Dimension::kLength, "\"50 mm\"");
    } else if (type == "extended_tube") {
      e.kind = nvh::SilencerElementKind::kExtendedTube;
      e.length = t.Quantity("length", Dimension::kLength, "\"100 mm\"");
      e.diameter = t.Quantity("diameter", Dimension::kLength, "\"50 mm\"");
      e.outer_diameter = t.Quantity("chamber_diameter", Dimension::kLength, "\"150 mm\"");
    } else {
      e.kind = nvh::SilencerElementKind::kHelmholtz;
      e.length = t.Quantity("neck_length", Dimension::kLength, "\"40 mm\" (with its end corrections)");
      e.diameter = t.Quantity("neck_diameter", Dimension::kLength, "\"30 mm\"");
      e.volume = t.Quantity("volume", Dimension::kVolume, "\"2 l\"");
    }
    t.Finish();
    file.elements.push_back(e);
  }
  return file;
}

}  // namespace

SilencerFile LoadSilencerFile(const std::string& path, const std::vector<std::string>& overrides) {
  return Read(TomlDocument::FromFile(path, overrides, "silencer file"));
}

SilencerFile ParseSilencerFile(std::string_view toml_text, const std::string& source_name,
                               const std::vector<std::string>& overrides) {
  return Read(TomlDocument::FromText(toml_text, source_name, overrides));
}

}  // namespace chassis::io

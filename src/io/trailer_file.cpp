#include "chassis/io/trailer_file.hpp"

#include <optional>
#include <string>

#include "chassis/core/error.hpp"
#include "io/toml_reader.hpp"

namespace chassis::io {
namespace {

using units::Dimension;

TrailerFile Read(const TomlDocument& doc) {
  TrailerFile file;
  file.source = doc.source();
  TableReader root(doc, doc.root(), "");
  auto& t = file.trailer;
  t.name = root.OptionalString("name").value_or(doc.source());

  TableReader mass = root.Table("mass");
  t.mass = mass.Quantity("total", Dimension::kMass, "\"1650 kg\"");
  t.cg_behind_hitch = mass.Quantity("cg_behind_hitch", Dimension::kLength, "\"4.8 m\"");
  t.cg_height = mass.Quantity("cg_height", Dimension::kLength, "\"0.95 m\"");
  mass.Finish();

  TableReader axle = root.Table("axle");
  t.axle_behind_hitch = axle.Quantity("behind_hitch", Dimension::kLength, "\"5.0 m\"");
  axle.Finish();

  TableReader hitch = root.Table("hitch");
  t.hitch_behind_rear_axle = hitch.Quantity("behind_rear_axle", Dimension::kLength, "\"1.1 m\"");
  t.hitch_height = hitch.Quantity("height", Dimension::kLength, "\"0.40 m\"");
  t.nose_weight_min = hitch.OptionalQuantity("nose_weight_min", Dimension::kMass);
  t.nose_weight_max = hitch.OptionalQuantity("nose_weight_max", Dimension::kMass);
  hitch.Finish();

  if (auto aero = root.OptionalTable("aero")) {
    t.drag_coefficient = aero->Number("drag_coefficient", "0.35");
    t.frontal_area = aero->Quantity("frontal_area", Dimension::kArea, "\"5.2 m^2\"");
    t.centre_of_pressure_height =
        aero->OptionalQuantity("centre_of_pressure_height", Dimension::kLength).value_or(t.cg_height);
    aero->Finish();
  } else {
    t.centre_of_pressure_height = t.cg_height;  // no drag without an [aero] section
  }

  TableReader tyres = root.Table("tyres");
  t.rolling_resistance = tyres.Number("rolling_resistance", "0.012");
  t.starting_resistance = tyres.OptionalNumber("starting_resistance").value_or(t.rolling_resistance);
  tyres.Finish();

  if (auto brake = root.OptionalTable("overrun_brake")) {
    mechanics::OverrunBrake b;
    b.force_ratio = brake->OptionalNumber("force_ratio").value_or(b.force_ratio);
    brake->Finish();
    t.overrun_brake = b;
  }
  if (auto towing = root.OptionalTable("towing")) {
    t.car_kerb_mass = towing->OptionalQuantity("car_kerb_mass", Dimension::kMass);
    towing->Finish();
  }
  root.Finish();

  const auto issues = mechanics::CheckTrailer(t);
  if (!issues.empty()) throw InputError(doc.Locate(issues.front()));
  return file;
}

}  // namespace

TrailerFile LoadTrailerFile(const std::string& path, const std::vector<std::string>& overrides) {
  return Read(TomlDocument::FromFile(path, overrides, "trailer file"));
}

TrailerFile ParseTrailerFile(std::string_view toml_text, const std::string& source_name,
                             const std::vector<std::string>& overrides) {
  return Read(TomlDocument::FromText(toml_text, source_name, overrides));
}

}  // namespace chassis::io

// The frame-file reader's helpers, and its [[material]] and [[section]] tables.

#include <cmath>
#include <string>

#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"
#include "chassis/structures/section.hpp"
#include "io/frame_file_parts.hpp"

namespace chassis::io::frame_detail {

using units::Dimension;

std::string At(const TomlDocument& doc, const toml::node& node) { return doc.Where("", &node); }

void FailAt(const TomlDocument& doc, const toml::node& node, const std::string& what, const std::string& message) {
  throw InputError(At(doc, node) + ": " + what + ": " + message);
}

void OnlyKeys(const TomlDocument& doc, const toml::table& table, const std::string& path,
              const std::vector<std::string>& allowed) {
  for (const auto& [key, node] : table) {
    const std::string k(key.str());
    bool known = false;
    for (const auto& a : allowed) known = known || a == k;
    if (!known)
      throw InputError(doc.Where(path + "." + k, &node) + ": unknown key '" + path + "." + k + "'" +
                       text::DidYouMean(k, allowed) + "; " + path + " accepts " + text::Join(allowed));
  }
}

std::vector<const toml::table*> TablesOf(const TomlDocument& doc, const toml::table& parent, const std::string& key,
                                         const std::string& path) {
  std::vector<const toml::table*> out;
  const toml::node* node = parent.get(key);
  if (!node) return out;
  const toml::array* array = node->as_array();
  if (!array) FailAt(doc, *node, path, "must be an array of tables, written [[" + path + "]]");
  for (const auto& element : *array) {
    if (!element.is_table()) FailAt(doc, element, path, "each entry must be a table, written [[" + path + "]]");
    out.push_back(element.as_table());
  }
  return out;
}

std::string Id(const TomlDocument& doc, const toml::node& node, const std::string& what) {
  if (const auto* s = node.as_string()) {
    if (s->get().empty()) FailAt(doc, node, what, "the name is empty");
    return s->get();
  }
  if (const auto* i = node.as_integer()) return std::to_string(i->get());
  FailAt(doc, node, what, "give a name as a string (\"N1\") or a whole number");
}

double UnitFactor(const TomlDocument& doc, const toml::table& table, const std::string& path, const char* key,
                  const char* fallback, Dimension dimension, std::string* unit_out) {
  std::string unit = fallback;
  if (const toml::node* node = table.get(key)) {
    if (!node->is_string()) FailAt(doc, *node, path + "." + key, "give the unit as a string, e.g. \"" + unit + "\"");
    unit = node->as_string()->get();
    try {
      if (unit_out) *unit_out = unit;
      return units::ToSiFactor(unit, dimension);
    } catch (const InputError& e) {
      FailAt(doc, *node, path + "." + key + " = \"" + unit + "\"", e.what());
    }
  }
  if (unit_out) *unit_out = unit;
  return units::ToSiFactor(unit, dimension);
}

std::vector<const toml::array*> Rows(const TomlDocument& doc, const toml::table& table, const std::string& path,
                                     const char* key, std::size_t min_size, std::size_t max_size) {
  const toml::node* node = table.get(key);
  if (!node) throw InputError(At(doc, table) + ": " + path + " has no key '" + key + "'");
  const toml::array* array = node->as_array();
  if (!array) FailAt(doc, *node, path + "." + key, "must be an array of rows, e.g. [[...], [...]]");
  std::vector<const toml::array*> out;
  std::size_t i = 0;
  for (const auto& element : *array) {
    ++i;
    const std::string what = path + "." + key + " row " + std::to_string(i);
    const toml::array* row = element.as_array();
    if (!row) FailAt(doc, element, what, "must be an array [...]");
    if (row->size() < min_size || row->size() > max_size)
      FailAt(doc, element, what,
             "has " + std::to_string(row->size()) + " elements; give " + std::to_string(min_size) +
                 (max_size > min_size ? " to " + std::to_string(max_size) : std::string()));
    out.push_back(row);
  }
  return out;
}

double RowNumber(const TomlDocument& doc, const toml::array& row, std::size_t i, const std::string& what) {
  const toml::node& n = *row.get(i);
  if (!n.is_number()) FailAt(doc, n, what, "element " + std::to_string(i + 1) + " must be a number");
  const double v = n.value<double>().value_or(0.0);
  if (!std::isfinite(v)) FailAt(doc, n, what, "element " + std::to_string(i + 1) + " is not finite");
  return v;
}

std::size_t Find(const std::map<std::string, std::size_t>& names, const std::string& name, const std::string& kind,
                 const TomlDocument& doc, const toml::node& where, const std::string& what) {
  const auto it = names.find(name);
  if (it != names.end()) return it->second;
  std::vector<std::string> known;
  for (const auto& [k, v] : names) known.push_back(k);
  FailAt(doc, where, what,
         "unknown " + kind + " '" + name + "'" + text::DidYouMean(name, known) +
             (known.size() <= 12 ? "; the " + kind + "s are " + text::Join(known) : std::string()));
}

namespace {

// The line of the key that a library message names ("... density = -1 kg/m^3 ..."), else the table's.
std::string KeyLine(const TomlDocument& doc, const toml::table& t, const std::string& message) {
  for (const auto& [key, node] : t) {
    const std::string k(key.str());
    if (message.find(" " + k + " = ") != std::string::npos || message.find(": " + k + " = ") != std::string::npos)
      return At(doc, node);
  }
  return At(doc, t);
}

void AddName(std::map<std::string, std::size_t>& names, const std::string& name, std::size_t index,
             const TomlDocument& doc, const toml::node& where, const std::string& what) {
  if (!names.emplace(name, index).second) FailAt(doc, where, what, "the name '" + name + "' is used twice");
}

}  // namespace

std::vector<structures::Material> ReadMaterials(const TomlDocument& doc, std::map<std::string, std::size_t>& names) {
  std::vector<structures::Material> out;
  const auto tables = TablesOf(doc, doc.root(), "material", "material");
  for (std::size_t i = 0; i < tables.size(); ++i) {
    const std::string path = "material[" + std::to_string(i + 1) + "]";
    const toml::table& t = *tables[i];
    OnlyKeys(doc, t, path,
             {"name", "library", "youngs_modulus", "shear_modulus", "poisson_ratio", "density", "yield_strength",
              "tensile_strength"});
    TableReader r(doc, t, path);
    structures::Material m;
    const std::string name = r.String("name", "\"steel\"");
    if (const auto library = r.OptionalString("library")) {
      try {
        m = structures::FindBodyMaterial(*library);
      } catch (const InputError& e) {
        r.Fail("library", e.what());
      }
    }
    m.name = name;
    const bool base = r.Has("library");
    auto value = [&](const char* key, Dimension d, const char* example, double fallback) {
      const auto v = r.OptionalQuantity(key, d);
      if (!v && !base) return r.Quantity(key, d, example);
      return v.value_or(fallback);
    };
    m.youngs_modulus = value("youngs_modulus", Dimension::kPressure, "\"210 GPa\"", m.youngs_modulus);
    m.density = value("density", Dimension::kDensity, "\"7850 kg/m^3\"", m.density);
    m.yield_strength = value("yield_strength", Dimension::kPressure, "\"355 MPa\"", m.yield_strength);
    m.tensile_strength = r.OptionalQuantity("tensile_strength", Dimension::kPressure).value_or(m.tensile_strength);
    const auto g = r.OptionalQuantity("shear_modulus", Dimension::kPressure);
    const auto nu = r.OptionalNumber("poisson_ratio");
    if (g && nu) r.Fail("poisson_ratio", "give either shear_modulus or poisson_ratio, not both");
    if (g) {
      m.shear_modulus = *g;
    } else if (nu) {
      try {
        m.shear_modulus = structures::ShearModulusFromPoisson(m.youngs_modulus, *nu);
      } catch (const InputError& e) {
        r.Fail("poisson_ratio", e.what());
      }
    } else if (!base) {
      r.Fail("shear_modulus", "is missing; give shear_modulus = \"81 GPa\" or poisson_ratio = 0.3");
    }
    try {
      structures::CheckMaterial(m, path + " (" + name + ")");
    } catch (const InputError& e) {
      throw InputError(KeyLine(doc, t, e.what()) + ": " + e.what());
    }
    AddName(names, name, out.size(), doc, t, path);
    out.push_back(m);
  }
  return out;
}

namespace {

// A second moment of area, "12000 mm^4" or "1.2 cm^4": the length unit of core's table to the fourth power.
double SecondMoment(TableReader& r, const TomlDocument& doc, const toml::table& t, const char* key) {
  const toml::node* node = t.get(key);
  if (!node) {
    r.Has(key);
    throw InputError(At(doc, t) + ": " + r.path() + " has no key '" + key + "'; give it, e.g. " + key +
                     " = \"12000 mm^4\"");
  }
  if (!node->is_string()) FailAt(doc, *node, r.KeyPath(key), "give a second moment with its unit, e.g. \"12000 mm^4\"");
  try {
    const units::QuantityText q = units::SplitQuantity(node->as_string()->get());
    if (q.unit.size() < 3 || q.unit.substr(q.unit.size() - 2) != "^4")
      throw InputError("a second moment of area needs a length unit to the fourth power (mm^4, cm^4, m^4)");
    const double f = units::ToSiFactor(q.unit.substr(0, q.unit.size() - 2), Dimension::kLength);
    return q.number * f * f * f * f;
  } catch (const InputError& e) {
    FailAt(doc, *node, r.KeyPath(key) + " = \"" + node->as_string()->get() + "\"", e.what());
  }
}

std::vector<structures::ThinWall> Walls(const TomlDocument& doc, const toml::table& t, const std::string& path,
                                        bool closed) {
  const double f = UnitFactor(doc, t, path, "unit", "m", Dimension::kLength);
  const auto rows = Rows(doc, t, path, "points", 2, 3);
  std::vector<structures::SectionPoint> points;
  std::vector<double> thickness;
  TableReader r(doc, t, path);
  const auto common = r.OptionalQuantity("thickness", Dimension::kLength);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string what = path + ".points row " + std::to_string(i + 1);
    points.push_back({RowNumber(doc, *rows[i], 0, what) * f, RowNumber(doc, *rows[i], 1, what) * f});
    if (rows[i]->size() == 3)
      thickness.push_back(RowNumber(doc, *rows[i], 2, what) * f);
    else if (common)
      thickness.push_back(*common);
    else
      FailAt(doc, *rows[i], what, "give the wall's thickness as a third element, or thickness = \"1.5 mm\"");
  }
  std::vector<structures::ThinWall> walls;
  const std::size_t n = closed ? points.size() : points.size() - 1;
  for (std::size_t i = 0; i < n; ++i) walls.push_back({points[i], points[(i + 1) % points.size()], thickness[i]});
  return walls;
}

structures::SectionProperties Shape(const TomlDocument& doc, const toml::table& t, const std::string& path,
                                    const std::string& shape) {
  using namespace structures;
  TableReader r(doc, t, path);
  auto len = [&](const char* key, const char* example) { return r.Quantity(key, Dimension::kLength, example); };
  if (shape == "round_tube") return RoundTube(len("outer_diameter", "\"25.4 mm\""), len("wall", "\"1.6 mm\""));
  if (shape == "solid_round") return SolidRound(len("diameter", "\"20 mm\""));
  if (shape == "rectangular_tube")
    return RectangularTube(len("width", "\"50 mm\""), len("height", "\"30 mm\""), len("wall", "\"2 mm\""));
  if (shape == "square_tube") return SquareTube(len("side", "\"25 mm\""), len("wall", "\"1.5 mm\""));
  if (shape == "solid_rectangle") return SolidRectangle(len("width", "\"40 mm\""), len("height", "\"10 mm\""));
  if (shape == "i_beam" || shape == "channel") {
    const double h = len("height", "\"200 mm\""), b = len("flange_width", "\"100 mm\"");
    const double tw = len("web", "\"5.6 mm\""), tf = len("flange", "\"8.5 mm\"");
    return shape == "i_beam" ? IBeam(h, b, tw, tf) : Channel(h, b, tw, tf);
  }
  if (shape == "angle")
    return Angle(len("leg_y", "\"50 mm\""), len("leg_z", "\"50 mm\""), len("thickness", "\"5 mm\""));
  if (shape == "thin_walled_closed") return ThinWalledClosed(Walls(doc, t, path, true));
  if (shape == "thin_walled_open") return ThinWalledOpen(Walls(doc, t, path, false));
  const double area = r.Quantity("area", Dimension::kArea, "\"450 mm^2\"");
  return GeneralSection(area, SecondMoment(r, doc, t, "iy"), SecondMoment(r, doc, t, "iz"),
                        SecondMoment(r, doc, t, "j"),
                        r.OptionalQuantity("shear_area_y", Dimension::kArea).value_or(area),
                        r.OptionalQuantity("shear_area_z", Dimension::kArea).value_or(area),
                        len("depth", "\"60 mm\""), len("width", "\"40 mm\""));
}

}  // namespace

std::vector<structures::FrameSection> ReadSections(const TomlDocument& doc,
                                                   std::map<std::string, std::size_t>& names) {
  static const std::vector<std::string> shapes = {
      "round_tube", "rectangular_tube", "square_tube", "solid_rectangle",   "solid_round", "channel",
      "angle",      "i_beam",           "thin_walled_closed", "thin_walled_open", "general"};
  std::vector<structures::FrameSection> out;
  const auto tables = TablesOf(doc, doc.root(), "section", "section");
  for (std::size_t i = 0; i < tables.size(); ++i) {
    const std::string path = "section[" + std::to_string(i + 1) + "]";
    const toml::table& t = *tables[i];
    TableReader r(doc, t, path);
    const std::string name = r.String("name", "\"tube\"");
    const std::string shape = r.Choice("shape", shapes);
    OnlyKeys(doc, t, path,
             {"name", "shape", "outer_diameter", "wall", "diameter", "width", "height", "side", "flange_width", "web",
              "flange", "leg_y", "leg_z", "thickness", "unit", "points", "area", "iy", "iz", "j", "shear_area_y",
              "shear_area_z", "depth"});
    structures::FrameSection s;
    s.name = name;
    try {
      s.properties = Shape(doc, t, path, shape);
    } catch (const InputError& e) {
      const std::string message = e.what();
      // The shape functions' messages name the dimension; the file's line goes in front unless it is there.
      if (message.rfind(doc.source(), 0) == 0) throw;
      throw InputError(KeyLine(doc, t, message) + ": " + path + " (" + name + "): " + message);
    }
    AddName(names, name, out.size(), doc, t, path);
    out.push_back(s);
  }
  return out;
}

}  // namespace chassis::io::frame_detail

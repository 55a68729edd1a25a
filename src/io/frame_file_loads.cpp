// The frame file's [[load_case]] tables: gravity, nodal forces and moments, distributed member loads and
// prescribed displacements, each a table of rows with one unit.

#include <array>
#include <cmath>
#include <string>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "io/frame_file_parts.hpp"

namespace chassis::io::frame_detail {

using units::Dimension;

namespace {

const toml::table* SubTable(const TomlDocument& doc, const toml::table& t, const std::string& path, const char* key) {
  const toml::node* node = t.get(key);
  if (!node) return nullptr;
  if (!node->is_table()) FailAt(doc, *node, path + "." + key, "must be a table { unit = ..., rows = [...] }");
  return node->as_table();
}

void Forces(const TomlDocument& doc, const toml::table& t, const std::string& path,
            const std::map<std::string, std::size_t>& nodes, structures::FrameLoadCase& c) {
  const toml::table* f = SubTable(doc, t, path, "forces");
  if (!f) return;
  const std::string p = path + ".forces";
  OnlyKeys(doc, *f, p, {"unit", "moment_unit", "rows"});
  const double force = UnitFactor(doc, *f, p, "unit", "N", Dimension::kForce);
  const double moment = UnitFactor(doc, *f, p, "moment_unit", "N m", Dimension::kTorque);
  const auto rows = Rows(doc, *f, p, "rows", 4, 7);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string what = p + ".rows row " + std::to_string(i + 1);
    const toml::array& row = *rows[i];
    structures::NodalLoad l;
    l.node = Find(nodes, Id(doc, *row.get(0), what), "node", doc, *row.get(0), what);
    for (std::size_t k = 1; k < row.size(); ++k) {
      const double v = RowNumber(doc, row, k, what) * (k < 4 ? force : moment);
      if (std::abs(v) > 1e12) FailAt(doc, row, what, "a load beyond 1e12 N (or N m); is the unit right?");
      (k < 4 ? l.force[k - 1] : l.moment[k - 4]) = v;
    }
    c.nodal.push_back(l);
  }
}

void Distributed(const TomlDocument& doc, const toml::table& t, const std::string& path,
                 const std::map<std::string, std::size_t>& members, structures::FrameLoadCase& c) {
  const toml::table* d = SubTable(doc, t, path, "distributed");
  if (!d) return;
  const std::string p = path + ".distributed";
  OnlyKeys(doc, *d, p, {"unit", "rows"});
  // Force per length has the dimension of a stiffness (N/m) in core's table.
  const double f = UnitFactor(doc, *d, p, "unit", "N/m", Dimension::kStiffness);
  const auto rows = Rows(doc, *d, p, "rows", 4, 4);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string what = p + ".rows row " + std::to_string(i + 1);
    const toml::array& row = *rows[i];
    structures::MemberLoad l;
    l.member = Find(members, Id(doc, *row.get(0), what), "member", doc, *row.get(0), what);
    for (std::size_t k = 0; k < 3; ++k) l.per_length[k] = RowNumber(doc, row, k + 1, what) * f;
    c.distributed.push_back(l);
  }
}

void Displacements(const TomlDocument& doc, const toml::table& t, const std::string& path,
                   const std::map<std::string, std::size_t>& nodes, structures::FrameLoadCase& c) {
  const toml::table* d = SubTable(doc, t, path, "displacements");
  if (!d) return;
  const std::string p = path + ".displacements";
  OnlyKeys(doc, *d, p, {"unit", "rotation_unit", "rows"});
  const double length = UnitFactor(doc, *d, p, "unit", "m", Dimension::kLength);
  const double angle = UnitFactor(doc, *d, p, "rotation_unit", "rad", Dimension::kAngle);
  const auto rows = Rows(doc, *d, p, "rows", 3, 3);
  static const std::vector<std::string> dofs = {"ux", "uy", "uz", "rx", "ry", "rz"};
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string what = p + ".rows row " + std::to_string(i + 1);
    const toml::array& row = *rows[i];
    structures::PrescribedDisplacement x;
    x.node = Find(nodes, Id(doc, *row.get(0), what), "node", doc, *row.get(0), what);
    const toml::node& dof = *row.get(1);
    x.dof = -1;
    for (int k = 0; k < 6; ++k)
      if (dof.is_string() && dof.as_string()->get() == dofs[k]) x.dof = k;
    if (x.dof < 0) FailAt(doc, dof, what, "element 2 must be a degree of freedom: ux, uy, uz, rx, ry or rz");
    x.value = RowNumber(doc, row, 2, what) * (x.dof < 3 ? length : angle);
    const double limit = x.dof < 3 ? 10.0 : 1.0;
    if (std::abs(x.value) > limit)
      FailAt(doc, row, what, std::string("the displacement is beyond ") + (x.dof < 3 ? "10 m" : "1 rad") +
                                 "; is the unit right?");
    c.prescribed.push_back(x);
  }
}

}  // namespace

std::vector<structures::FrameLoadCase> ReadLoadCases(const TomlDocument& doc,
                                                     const std::map<std::string, std::size_t>& nodes,
                                                     const std::map<std::string, std::size_t>& members) {
  std::vector<structures::FrameLoadCase> out;
  const auto tables = TablesOf(doc, doc.root(), "load_case", "load_case");
  for (std::size_t i = 0; i < tables.size(); ++i) {
    const std::string path = "load_case[" + std::to_string(i + 1) + "]";
    const toml::table& t = *tables[i];
    OnlyKeys(doc, t, path, {"name", "gravity", "forces", "distributed", "displacements"});
    TableReader r(doc, t, path);
    structures::FrameLoadCase c;
    c.name = r.String("name", "\"static\"");
    for (const auto& other : out)
      if (other.name == c.name) r.Fail("name", "the load case '" + c.name + "' is given twice");
    // gravity = 1.0: the weight of every member and mass, downward (-z); 3.0 for a 3 g bump. Or the field in g
    // along x, y, z: [1.0, 0.0, -1.0] is the weight with the forward inertia of a 1 g stop.
    const toml::node* gravity = t.get("gravity");
    std::array<double, 3> field = {0.0, 0.0, 0.0};
    if (gravity && !gravity->is_array()) field[2] = -r.OptionalNumber("gravity").value_or(0.0);
    if (gravity && gravity->is_array()) {
      const auto v = r.OptionalNumberArray("gravity");
      if (v->size() != 3) r.Fail("gravity", "give three factors of g along x, y, z, e.g. [1.0, 0.0, -1.0]");
      field = {(*v)[0], (*v)[1], (*v)[2]};
    }
    for (double f : field)
      if (!(std::abs(f) <= 100.0)) r.Fail("gravity", "the factor of g must be within [-100, 100]");
    c.gravity = {field[0] * kStandardGravity, field[1] * kStandardGravity, field[2] * kStandardGravity};
    Forces(doc, t, path, nodes, c);
    Distributed(doc, t, path, members, c);
    Displacements(doc, t, path, nodes, c);
    out.push_back(c);
  }
  return out;
}

}  // namespace chassis::io::frame_detail

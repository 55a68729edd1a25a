#include "chassis/io/frame_file.hpp"

#include <cmath>
#include <map>
#include <optional>
#include <string>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"
#include "io/frame_file_parts.hpp"

namespace chassis::io {
namespace {

using namespace frame_detail;
using units::Dimension;
using Names = std::map<std::string, std::size_t>;

void ReadNodes(const TomlDocument& doc, structures::FrameModel& m, Names& names) {
  const toml::node* node = doc.root().get("nodes");
  if (!node || !node->is_table())
    throw InputError(doc.source() + ": the table 'nodes' is missing; give nodes = { unit = \"mm\", points = "
                                    "[[\"N1\", 0, 0, 0], ...] }");
  const toml::table& t = *node->as_table();
  OnlyKeys(doc, t, "nodes", {"unit", "points"});
  const double f = UnitFactor(doc, t, "nodes", "unit", "m", Dimension::kLength);
  const auto rows = Rows(doc, t, "nodes", "points", 4, 4);
  if (rows.size() > structures::kMaxFrameNodes)
    throw InputError(At(doc, t) + ": nodes: " + std::to_string(rows.size()) + " nodes; at most " +
                     std::to_string(structures::kMaxFrameNodes));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string what = "nodes.points row " + std::to_string(i + 1);
    const std::string id = Id(doc, *rows[i]->get(0), what);
    structures::FrameNode n{id, RowNumber(doc, *rows[i], 1, what) * f, RowNumber(doc, *rows[i], 2, what) * f,
                            RowNumber(doc, *rows[i], 3, what) * f};
    for (double v : {n.x, n.y, n.z})
      if (std::abs(v) > 1e4) FailAt(doc, *rows[i], what, "a coordinate lies beyond 10 km; is the unit right?");
    if (!names.emplace(id, m.nodes.size()).second) FailAt(doc, *rows[i], what, "the node " + id + " is given twice");
    m.nodes.push_back(n);
  }
}

void AddMember(const TomlDocument& doc, const toml::node& where, const std::string& what, structures::FrameModel& m,
               Names& names, const std::string& id, std::size_t a, std::size_t b, std::size_t section,
               std::size_t material, double roll) {
  if (a == b) FailAt(doc, where, what, "both ends are node " + m.nodes[a].id + "; a member joins two nodes");
  if (!names.emplace(id, m.members.size()).second) FailAt(doc, where, what, "the member " + id + " is given twice");
  m.members.push_back({id, a, b, section, material, roll});
}

void ReadMembers(const TomlDocument& doc, structures::FrameModel& m, const Names& nodes, const Names& sections,
                 const Names& materials, Names& names) {
  if (const toml::node* node = doc.root().get("members")) {
    if (!node->is_table()) FailAt(doc, *node, "members", "must be a table { rows = [[...], ...] }");
    const toml::table& t = *node->as_table();
    OnlyKeys(doc, t, "members", {"rows"});
    const auto rows = Rows(doc, t, "members", "rows", 5, 6);
    if (rows.size() > structures::kMaxFrameMembers)
      throw InputError(At(doc, t) + ": members: too many rows (at most " +
                       std::to_string(structures::kMaxFrameMembers) + ")");
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const std::string what = "members.rows row " + std::to_string(i + 1);
      const toml::array& row = *rows[i];
      const std::string id = Id(doc, *row.get(0), what);
      auto name = [&](std::size_t k) { return Id(doc, *row.get(k), what); };
      const std::size_t a = Find(nodes, name(1), "node", doc, *row.get(1), what);
      const std::size_t b = Find(nodes, name(2), "node", doc, *row.get(2), what);
      const std::size_t s = Find(sections, name(3), "section", doc, *row.get(3), what);
      const std::size_t mat = Find(materials, name(4), "material", doc, *row.get(4), what);
      const double roll_deg = row.size() == 6 ? RowNumber(doc, row, 5, what + " (roll in deg)") : 0.0;
      if (std::abs(roll_deg) > 360.0) FailAt(doc, row, what, "the roll angle must be within +/-360 deg");
      AddMember(doc, row, what, m, names, id, a, b, s, mat, roll_deg * kPi / 180.0);
    }
  }
  const auto tables = TablesOf(doc, doc.root(), "member", "member");
  for (std::size_t i = 0; i < tables.size(); ++i) {
    const std::string path = "member[" + std::to_string(i + 1) + "]";
    const toml::table& t = *tables[i];
    OnlyKeys(doc, t, path, {"id", "a", "b", "section", "material", "roll"});
    TableReader r(doc, t, path);
    const std::string id = r.String("id", "\"M1\"");
    const std::size_t a = Find(nodes, r.String("a", "\"N1\""), "node", doc, *t.get("a"), path + ".a");
    const std::size_t b = Find(nodes, r.String("b", "\"N2\""), "node", doc, *t.get("b"), path + ".b");
    const std::size_t s = Find(sections, r.String("section", "\"tube\""), "section", doc, *t.get("section"), path);
    const std::size_t mat =
        Find(materials, r.String("material", "\"steel\""), "material", doc, *t.get("material"), path);
    const double roll = r.OptionalQuantity("roll", Dimension::kAngle).value_or(0.0);
    AddMember(doc, t, path, m, names, id, a, b, s, mat, roll);
  }
  if (m.members.empty())
    throw InputError(doc.source() + ": the frame has no members; give members = { rows = [[\"M1\", \"N1\", \"N2\", "
                                    "\"tube\", \"steel\"], ...] } or [[member]] entries");
}

int DofIndex(const TomlDocument& doc, const toml::node& node, const std::string& what) {
  static const std::vector<std::string> dofs = {"ux", "uy", "uz", "rx", "ry", "rz"};
  if (node.is_string())
    for (int d = 0; d < 6; ++d)
      if (node.as_string()->get() == dofs[d]) return d;
  FailAt(doc, node, what, "is not a degree of freedom; give one of " + text::Join(dofs));
}

void ReadSupports(const TomlDocument& doc, structures::FrameModel& m, const Names& nodes) {
  const auto tables = TablesOf(doc, doc.root(), "support", "support");
  for (std::size_t i = 0; i < tables.size(); ++i) {
    const std::string path = "support[" + std::to_string(i + 1) + "]";
    const toml::table& t = *tables[i];
    OnlyKeys(doc, t, path, {"node", "fixed", "spring"});
    TableReader r(doc, t, path);
    structures::FrameSupport s;
    s.node = Find(nodes, r.String("node", "\"N1\""), "node", doc, *t.get("node"), path + ".node");
    if (const toml::node* fixed = t.get("fixed")) {
      if (const auto* word = fixed->as_string()) {
        if (word->get() == "all")
          s.fixed.fill(true);
        else if (word->get() == "translations")
          s.fixed = {true, true, true, false, false, false};
        else
          FailAt(doc, *fixed, path + ".fixed", "give \"all\", \"translations\" or a list such as [\"ux\", \"uz\"]");
      } else if (const auto* list = fixed->as_array()) {
        for (const auto& d : *list) s.fixed[DofIndex(doc, d, path + ".fixed")] = true;
      } else {
        FailAt(doc, *fixed, path + ".fixed", "give \"all\", \"translations\" or a list such as [\"ux\", \"uz\"]");
      }
    }
    if (auto spring = r.OptionalTable("spring")) {
      OnlyKeys(doc, *t.get("spring")->as_table(), path + ".spring", {"ux", "uy", "uz", "rx", "ry", "rz"});
      for (int d = 0; d < 6; ++d) {
        const auto k = spring->OptionalQuantity(structures::DofName(d),
                                                d < 3 ? Dimension::kStiffness : Dimension::kAngularStiffness);
        if (!k) continue;
        if (!(*k >= 0.0) || *k > 1e15)
          spring->Fail(structures::DofName(d), "a spring rate must be within [0, 1e15] (N/m or N m/rad)");
        s.spring[d] = *k;
      }
    }
    m.supports.push_back(s);
  }
}

void ReadMasses(const TomlDocument& doc, structures::FrameModel& m, const Names& nodes) {
  const auto tables = TablesOf(doc, doc.root(), "mass", "mass");
  for (std::size_t i = 0; i < tables.size(); ++i) {
    const std::string path = "mass[" + std::to_string(i + 1) + "]";
    const toml::table& t = *tables[i];
    OnlyKeys(doc, t, path, {"name", "node", "mass", "inertia"});
    TableReader r(doc, t, path);
    structures::LumpedMass k;
    k.name = r.OptionalString("name").value_or(path);
    k.node = Find(nodes, r.String("node", "\"N1\""), "node", doc, *t.get("node"), path + ".node");
    k.mass = r.Quantity("mass", Dimension::kMass, "\"150 kg\"");
    if (!(k.mass >= 0.0) || k.mass > 1e6) r.Fail("mass", "must be within [0, 1000000] kg");
    if (const auto inertia = r.OptionalQuantityArray("inertia", Dimension::kMomentOfInertia, 3))
      for (int d = 0; d < 3; ++d) {
        if (!((*inertia)[d] >= 0.0)) r.Fail("inertia", "the inertias must be >= 0 kg m^2");
        k.inertia[d] = (*inertia)[d];
      }
    m.masses.push_back(k);
  }
}

void ReadMounts(const TomlDocument& doc, structures::FrameModel& m, const Names& nodes) {
  const toml::node* node = doc.root().get("mounts");
  if (!node) return;
  if (!node->is_table()) FailAt(doc, *node, "mounts", "must be a table [mounts]");
  const toml::table& t = *node->as_table();
  OnlyKeys(doc, t, "mounts", {"front_left", "front_right", "rear_left", "rear_right", "bending_load_nodes"});
  TableReader r(doc, t, "mounts");
  structures::SuspensionMounts q;
  auto mount = [&](const char* key) {
    return Find(nodes, r.String(key, "\"N1\""), "node", doc, *t.get(key), std::string("mounts.") + key);
  };
  q.front_left = mount("front_left");
  q.front_right = mount("front_right");
  q.rear_left = mount("rear_left");
  q.rear_right = mount("rear_right");
  if (const toml::node* list = t.get("bending_load_nodes")) {
    if (!list->is_array()) FailAt(doc, *list, "mounts.bending_load_nodes", "give a list of node names");
    for (const auto& n : *list->as_array())
      q.bending_load_nodes.push_back(
          Find(nodes, Id(doc, n, "mounts.bending_load_nodes"), "node", doc, n, "mounts.bending_load_nodes"));
  }
  m.mounts = q;
}

FrameFile Read(const TomlDocument& doc) {
  FrameFile file;
  file.source = doc.source();
  structures::FrameModel& m = file.model;
  OnlyKeys(doc, doc.root(), "the frame file",
           {"name", "theory", "material", "section", "nodes", "members", "member", "support", "mass", "load_case",
            "mounts"});
  TableReader root(doc, doc.root(), "");
  file.title = root.OptionalString("name").value_or(doc.source());
  m.name = doc.source();  // the model's messages (a mechanism) name the file
  const auto theory = root.OptionalChoice("theory", {"timoshenko", "euler_bernoulli"}).value_or("timoshenko");
  m.theory = theory == "timoshenko" ? structures::BeamTheory::kTimoshenko : structures::BeamTheory::kEulerBernoulli;
  Names materials, sections, nodes, members;
  m.materials = ReadMaterials(doc, materials);
  if (m.materials.empty()) throw InputError(doc.source() + ": the frame has no [[material]]");
  m.sections = ReadSections(doc, sections);
  if (m.sections.empty()) throw InputError(doc.source() + ": the frame has no [[section]]");
  ReadNodes(doc, m, nodes);
  ReadMembers(doc, m, nodes, sections, materials, members);
  ReadSupports(doc, m, nodes);
  ReadMasses(doc, m, nodes);
  ReadMounts(doc, m, nodes);
  m.load_cases = ReadLoadCases(doc, nodes, members);
  // The model's own check: what remains (zero-length members, coinciding mounts) named by the file.
  try {
    structures::CheckFrameModel(m);
  } catch (const InputError& e) {
    throw InputError(e.what());
  }
  return file;
}

}  // namespace

FrameFile LoadFrameFile(const std::string& path, const std::vector<std::string>& overrides) {
  return Read(TomlDocument::FromFile(path, overrides, "frame file"));
}

FrameFile ParseFrameFile(std::string_view toml_text, const std::string& source_name,
                         const std::vector<std::string>& overrides) {
  return Read(TomlDocument::FromText(toml_text, source_name, overrides));
}

}  // namespace chassis::io

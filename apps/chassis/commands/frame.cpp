// chassis frame FILE.toml [--case NAME] [--modes N] [--lumped] [--export-inp FILE]: static load cases, the book's
// torsion and bending stiffness of a body on its suspension mounts, and the natural modes of a 3D beam frame (book
// section 4.3), read from a frame file.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <memory>
#include <numeric>
#include <string>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"
#include "chassis/io/frame_file.hpp"
#include "chassis/structures/frame_body_stiffness.hpp"
#include "chassis/structures/frame_inp.hpp"
#include "chassis/structures/frame_modes.hpp"
#include "chassis/structures/frame_solve.hpp"
#include "command_registry.hpp"
#include "common.hpp"
#include "write_output.hpp"

namespace chassis::cli {
namespace {

using D = units::Dimension;
namespace st = structures;

struct Args {
  CommonArgs common;
  std::string file;
  std::string case_name;
  int modes = 0;
  bool lumped = false;
  std::string export_inp;
};

std::vector<double> Vec(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

void AddCase(report::Array& cases, const st::FrameModel& m, const st::LoadCaseResult& c) {
  auto& row = cases.Row();
  row.Text("name", c.name)
      .Add("max_displacement", c.max_displacement, D::kLength, "mm")
      .Text("max_displacement_node", m.nodes[c.max_displacement_node].id)
      .Add("max_stress", c.max_stress, D::kPressure, "MPa")
      .Number("utilisation", c.max_utilisation)
      .Text("critical_member", m.members[c.critical_member].id);
  auto& nodes = row.Rows("nodes");
  for (std::size_t i = 0; i < m.nodes.size(); ++i)
    nodes.Row()
        .Text("id", m.nodes[i].id)
        .List("displacement", Vec(c.nodes[i].displacement), D::kLength, "mm")
        .List("rotation", Vec(c.nodes[i].rotation), D::kAngle, "deg");
  auto& reactions = row.Rows("reactions");
  for (const auto& r : c.reactions)
    reactions.Row()
        .Text("id", m.nodes[r.node].id)
        .List("force", Vec(r.force), D::kForce, "N")
        .List("moment", Vec(r.moment), D::kTorque, "N m");
  auto& members = row.Rows("members");
  for (std::size_t e = 0; e < m.members.size(); ++e) {
    const auto& r = c.members[e];
    members.Row()
        .Text("id", m.members[e].id)
        .List("end_a_force", {r.end_a[0], r.end_a[1], r.end_a[2]}, D::kForce, "N")
        .List("end_a_moment", {r.end_a[3], r.end_a[4], r.end_a[5]}, D::kTorque, "N m")
        .List("end_b_force", {r.end_b[0], r.end_b[1], r.end_b[2]}, D::kForce, "N")
        .List("end_b_moment", {r.end_b[3], r.end_b[4], r.end_b[5]}, D::kTorque, "N m")
        .Add("axial_force", r.axial_force, D::kForce, "N")
        .Add("max_stress", r.max_stress, D::kPressure, "MPa")
        .Number("max_stress_at", r.max_stress_at)
        .Number("utilisation", r.utilisation);
  }
}

report::Report BuildReport(const Args& a, const io::FrameFile& f) {
  const st::FrameModel& m = f.model;
  st::FrameModel solved = m;
  if (!a.case_name.empty()) {
    std::vector<std::string> names;
    solved.load_cases.clear();
    for (const auto& c : m.load_cases) {
      names.push_back(c.name);
      if (c.name == a.case_name) solved.load_cases.push_back(c);
    }
    if (solved.load_cases.empty())
      throw InputError("--case " + a.case_name + ": " + f.source + " has no load case of that name; it has " +
                       (names.empty() ? std::string("none") : text::Join(names)));
  }
  if (a.modes < 0 || a.modes > 500) throw InputError("--modes " + std::to_string(a.modes) + " is outside [0, 500]");

  report::Report rep;
  rep.title = "Frame " + f.title + " (" + std::to_string(m.nodes.size()) + " nodes, " +
              std::to_string(m.members.size()) + " members)";
  auto& j = rep.data;
  const st::FrameMass mass = st::MassProperties(m);
  j.Text("name", f.title)
      .Integer("nodes_count", static_cast<std::int64_t>(m.nodes.size()))
      .Integer("members_count", static_cast<std::int64_t>(m.members.size()))
      .Text("theory", m.theory == st::BeamTheory::kTimoshenko ? "timoshenko" : "euler_bernoulli")
      .Add("mass", mass.total, D::kMass, "kg")
      .Add("members_mass", mass.members, D::kMass, "kg")
      .Add("lumped_mass", mass.lumped, D::kMass, "kg")
      .List("cg", Vec(mass.cg), D::kLength, "mm");
  rep.AddHeadline("Mass", {"mass"}, "(members and lumped masses)").AddHeadline("Centre of gravity", {"cg"});

  // The book's torsion and bending cases when the mounts are named.
  std::optional<st::BodyStiffness> body;
  if (m.mounts) body = st::BodyStiffnessCases(m);
  j.Add("torsional_stiffness", body ? std::optional<double>(body->torsional_stiffness) : std::nullopt,
        D::kAngularStiffness, "N m/deg", 5);
  j.Add("bending_stiffness", body ? std::optional<double>(body->bending_stiffness) : std::nullopt, D::kStiffness,
        "N/mm", 5);
  if (body) {
    const double per_deg = units::ToSiFactor("N m/deg", D::kAngularStiffness);
    j.Number("torsional_stiffness_per_mass_Nm_per_deg_per_kg", body->torsional_stiffness_per_mass / per_deg);
    auto& twist = j.Rows("twist_along_body");
    for (const auto& s : body->twist_along_body)
      twist.Row().Add("x", s.x, D::kLength, "mm").Add("twist", s.twist, D::kAngle, "deg", 5);
    rep.AddHeadline("Torsional stiffness", {"torsional_stiffness"}, "(front mounts twisted, rear held; §4.3.1)")
        .AddHeadline("Bending stiffness", {"bending_stiffness"}, "(load between the axles, body on its mounts)");
    rep.curves.push_back({"twist", "Twist of the body along its length in the torsion case", "twist_along_body", "x",
                          {"twist"}, "twist (deg)", {}, {}});
    Explanation& e = rep.explanation;
    e.Section("Torsional stiffness (book section 4.3.1)");
    e.Add({"Torsional stiffness", "book §4.3.1", "K_T = T / theta",
           {{"T", body->torque, "N m"}, {"theta", body->twist * 180.0 / kPi, "deg"}},
           {"K_T", body->torsional_stiffness / per_deg, "N m/deg"},
           "front mounts moved +/-1 mm, rear left held in x, y, z and rear right in x, z"});
    e.Add({"Bending stiffness", "book §4.3.1", "K_B = F / delta",
           {{"F", body->bending_load, "N"}, {"delta", body->bending_deflection * 1e3, "mm"}},
           {"K_B", body->bending_stiffness / 1e3, "N/mm"}, "mean deflection of the load nodes"});
  }

  if (!solved.load_cases.empty()) {
    const st::FrameResult r = st::SolveFrame(solved);
    auto& cases = j.Rows("load_cases");
    for (const auto& c : r.cases) AddCase(cases, m, c);
    rep.tables.push_back({"Load cases",
                          "load_cases",
                          {{"name", "case"},
                           {"max_displacement", ""},
                           {"max_displacement_node", "at node"},
                           {"max_stress", ""},
                           {"utilisation", ""},
                           {"critical_member", "member"}}});
    // The most utilised members of the first case, for people (the data holds every member of every case).
    const auto& first = r.cases.front();
    std::vector<std::size_t> order(m.members.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
      return first.members[x].utilisation > first.members[y].utilisation;
    });
    auto& top = j.Rows("most_utilised_members");
    for (std::size_t k = 0; k < std::min<std::size_t>(10, order.size()); ++k)
      top.Row()
          .Text("id", m.members[order[k]].id)
          .Add("axial_force", first.members[order[k]].axial_force, D::kForce, "N")
          .Add("max_stress", first.members[order[k]].max_stress, D::kPressure, "MPa")
          .Number("utilisation", first.members[order[k]].utilisation);
    rep.tables.push_back({"Most utilised members in " + first.name, "most_utilised_members",
                          {{"id", "member"}, {"axial_force", ""}, {"max_stress", ""}, {"utilisation", ""}}});
    j.Integer("free_dofs", static_cast<std::int64_t>(r.free_dofs));
    if (std::any_of(r.cases.begin(), r.cases.end(), [](const auto& c) { return c.max_utilisation > 1.0; }))
      rep.warnings.push_back("a member exceeds its yield strength (utilisation > 1): the linear analysis no longer "
                             "holds there");
  }
  if (a.modes > 0) {
    st::ModeOptions o;
    o.count = a.modes;
    o.lumped = a.lumped;
    const st::FrameModes modes = st::ComputeModes(m, o);
    auto& rows = j.Rows("modes");
    for (std::size_t k = 0; k < modes.modes.size(); ++k)
      rows.Row()
          .Integer("mode", static_cast<std::int64_t>(k + 1))
          .Add("frequency", modes.modes[k].frequency, D::kFrequency, "Hz", 5)
          .List("effective_mass", Vec(modes.modes[k].effective_mass), D::kMass, "kg");
    j.List("moving_mass", Vec(modes.moving_mass), D::kMass, "kg");
    rep.tables.push_back({"Natural modes", "modes", {{"mode", ""}, {"frequency", ""}, {"effective_mass", ""}}});
    rep.curves.push_back({"modes", "Natural frequency of each mode", "modes", "mode", {"frequency"},
                          "frequency (Hz)", {"mode", "frequency"}, {}});
    rep.assumptions.push_back(std::string(a.lumped ? "HRZ-lumped" : "consistent") +
                              " member masses plus the [[mass]] items; modes of the supported structure");
  }
  rep.assumptions.push_back("linear elastic 3D beams (" +
                            std::string(m.theory == st::BeamTheory::kTimoshenko ? "Timoshenko" : "Euler-Bernoulli") +
                            "), rigid joints at the nodes; stresses at the extreme fibres, von Mises combination");
  return rep;
}

void Register(CLI::App& app) {
  auto* c = app.add_subcommand("frame",
                               "Static load cases, torsional and bending stiffness, and natural modes of a 3D beam "
                               "frame (book section 4.3)");
  auto a = std::make_shared<Args>();
  c->add_option("frame", a->file, "Frame file (TOML): materials, sections, nodes, members, supports, loads")
      ->required();
  c->add_option("--case", a->case_name, "Solve only this load case");
  c->add_option("--modes", a->modes, "Compute the lowest N natural modes, [0, 500]")->capture_default_str();
  c->add_flag("--lumped", a->lumped, "Lumped (HRZ) member masses for the modes instead of consistent");
  c->add_option("--export-inp", a->export_inp, "Write the frame as a CalculiX input deck (B31 beams) to FILE");
  AddCommonOptions(c, a->common, false);
  c->callback([a] {
    const io::FrameFile f = io::LoadFrameFile(a->file, a->common.sets);
    report::Report rep = BuildReport(*a, f);
    rep.sources.push_back(report::SourceFile("frame", a->file));
    if (!a->export_inp.empty()) {
      st::InpOptions o;
      o.modes = a->modes > 0 ? a->modes : 10;
      WriteOutput(st::CalculixDeck(f.model, o), a->export_inp);
    }
    Emit(rep, a->common);
  });
}

const CommandRegistration kRegistration(95, Register);

}  // namespace
}  // namespace chassis::cli

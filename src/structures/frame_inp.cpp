#include "chassis/structures/frame_inp.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"
#include "structures/frame_element.hpp"

namespace chassis::structures {
namespace {

// A number of the deck with 10 significant digits (printf's %.10g), through core's one number formatter.
std::string Num(double v) { return text::FormatNumber(v, 10); }

// The section line(s) of *BEAM SECTION and its type: a in the 1-direction (member y), b in the 2-direction (z).
std::string SectionCard(const SectionProperties& s, std::string& type, std::string& note) {
  if (s.shape == "round_tube" || s.shape == "solid_round") {
    const double r = s.fibres.front().y;  // the outer radius: the fibre at (r, 0)
    if (s.shape == "solid_round") {
      type = "CIRC";
      return Num(r) + ", " + Num(r);
    }
    type = "PIPE";  // A = pi (R^2 - r_i^2) gives the wall
    return Num(r) + ", " + Num(r - std::sqrt(std::max(r * r - s.area / kPi, 0.0)));
  }
  double b = 0.0, h = 0.0;
  for (const auto& p : s.fibres) {
    b = std::max(b, 2 * std::abs(p.y));
    h = std::max(h, 2 * std::abs(p.z));
  }
  if (s.shape == "solid_rectangle") {
    type = "RECT";
    return Num(b) + ", " + Num(h);
  }
  if (s.shape == "rectangular_tube" || s.shape == "square_tube") {
    type = "BOX";  // A = b h - (b - 2t)(h - 2t) = 2t (b + h) - 4t^2 gives the wall
    const double wall = ((b + h) - std::sqrt((b + h) * (b + h) - 4.0 * s.area)) / 4.0;
    return Num(b) + ", " + Num(h) + ", " + Num(wall) + ", " + Num(wall) + ", " + Num(wall) + ", " + Num(wall);
  }
  // The rectangle of equal principal second moments: b h^3 = 12 I_1, h b^3 = 12 I_2.
  type = "RECT";
  const double eb = std::pow(std::pow(12.0 * s.i2, 3) / (12.0 * s.i1), 0.125);
  const double eh = std::pow(std::pow(12.0 * s.i1, 3) / (12.0 * s.i2), 0.125);
  note = "** section of shape " + s.shape + " written as the RECT of equal I_1 and I_2 (its area and J differ)\n";
  return Num(eb) + ", " + Num(eh);
}

}  // namespace

std::string CalculixDeck(const FrameModel& model, const InpOptions& options) {
  CheckFrameModel(model);
  if (options.modes < 0 || options.modes > 500)
    throw InputError("CalculiX deck: " + std::to_string(options.modes) + " modes; give 0 to 500");
  if (options.subdivisions < 1 || options.subdivisions > 64)
    throw InputError("CalculiX deck: " + std::to_string(options.subdivisions) + " elements per member; give 1 to 64");
  const int k = options.subdivisions;
  std::ostringstream out;
  out << "** CalculiX deck of the frame " << model.name << ", written by Chassis\n*HEADING\n" << model.name << "\n";

  // Nodes: the frame's, then 2k - 1 inner nodes per member (the B32R mid-nodes and the subdivision nodes).
  out << "*NODE, NSET=NALL\n";
  for (std::size_t i = 0; i < model.nodes.size(); ++i)
    out << i + 1 << ", " << Num(model.nodes[i].x) << ", " << Num(model.nodes[i].y) << ", " << Num(model.nodes[i].z)
        << "\n";
  std::size_t next = model.nodes.size() + 1;
  std::vector<std::vector<std::size_t>> chain(model.members.size());
  for (std::size_t e = 0; e < model.members.size(); ++e) {
    const FrameNode& a = model.nodes[model.members[e].node_a];
    const FrameNode& b = model.nodes[model.members[e].node_b];
    chain[e].push_back(model.members[e].node_a + 1);
    for (int j = 1; j < 2 * k; ++j) {
      const double t = static_cast<double>(j) / (2 * k);
      out << next << ", " << Num(a.x + t * (b.x - a.x)) << ", " << Num(a.y + t * (b.y - a.y)) << ", "
          << Num(a.z + t * (b.z - a.z)) << "\n";
      chain[e].push_back(next++);
    }
    chain[e].push_back(model.members[e].node_b + 1);
  }
  // Elements, one set per member (each has its own section orientation).
  std::size_t element = 1;
  for (std::size_t e = 0; e < model.members.size(); ++e) {
    out << "*ELEMENT, TYPE=B32R, ELSET=M" << e + 1 << "\n";
    for (int j = 0; j < k; ++j)
      out << element++ << ", " << chain[e][2 * j] << ", " << chain[e][2 * j + 1] << ", " << chain[e][2 * j + 2]
          << "\n";
  }
  out << "*ELSET, ELSET=BEAMS\n";
  for (std::size_t e = 0; e < model.members.size(); ++e) out << "M" << e + 1 << (e % 8 == 7 ? "\n" : ", ");
  out << "\n";
  for (std::size_t i = 0; i < model.materials.size(); ++i) {
    const Material& m = model.materials[i];
    const double nu = std::clamp(m.youngs_modulus / (2.0 * m.shear_modulus) - 1.0, 0.0, 0.49);
    out << "*MATERIAL, NAME=MAT" << i + 1 << "\n*ELASTIC\n"
        << Num(m.youngs_modulus) << ", " << Num(nu) << "\n*DENSITY\n"
        << Num(m.density) << "\n";
  }
  for (std::size_t e = 0; e < model.members.size(); ++e) {
    const FrameMember& m = model.members[e];
    std::string type, note;
    const std::string card = SectionCard(model.sections[m.section].properties, type, note);
    // The 1-axis: the member's y before the section's principal angle (CalculiX turns no principal axes).
    const detail::ElementData d = detail::MakeElement(model, m);
    const double alpha = model.sections[m.section].properties.principal_angle;
    const Eigen::Vector3d y1 = std::cos(alpha) * d.rotation.row(1).transpose() -
                               std::sin(alpha) * d.rotation.row(2).transpose();
    out << note << "*BEAM SECTION, ELSET=M" << e + 1 << ", MATERIAL=MAT" << m.material + 1 << ", SECTION=" << type
        << "\n"
        << card << "\n"
        << Num(y1.x()) << ", " << Num(y1.y()) << ", " << Num(y1.z()) << "\n";
  }
  // Springs to ground and lumped masses.
  std::size_t springs = 0;
  for (const auto& s : model.supports)
    for (int dof = 0; dof < 6; ++dof) {
      if (s.fixed[dof] || !(s.spring[dof] > 0.0)) continue;
      if (dof >= 3) {
        out << "** rotational spring " << DofName(dof) << " at node " << s.node + 1 << " left out\n";
        continue;
      }
      ++springs;
      out << "*ELEMENT, TYPE=SPRING1, ELSET=SPRING" << springs << "\n" << element++ << ", " << s.node + 1 << "\n"
          << "*SPRING, ELSET=SPRING" << springs << "\n" << dof + 1 << "\n" << Num(s.spring[dof]) << "\n";
    }
  // A lumped mass sits on a node of its own, tied to the frame node by *EQUATION (CalculiX refuses a MASS element
  // on a node of the expanded beams in a *FREQUENCY step).
  for (std::size_t i = 0; i < model.masses.size(); ++i) {
    const LumpedMass& m = model.masses[i];
    if (!(m.mass > 0.0)) continue;
    const FrameNode& n = model.nodes[m.node];
    out << "*NODE, NSET=NALL\n" << next << ", " << Num(n.x) << ", " << Num(n.y) << ", " << Num(n.z) << "\n"
        << "*ELEMENT, TYPE=MASS, ELSET=MASS" << i + 1 << "\n" << element++ << ", " << next << "\n*MASS, ELSET=MASS"
        << i + 1 << "\n" << Num(m.mass) << "\n*EQUATION\n";
    for (int dof = 1; dof <= 3; ++dof) out << "2\n" << next << ", " << dof << ", 1.0, " << m.node + 1 << ", " << dof << ", -1.0\n";
    ++next;
  }
  out << "*BOUNDARY\n";
  for (const auto& s : model.supports)
    for (int dof = 0; dof < 6; ++dof)
      if (s.fixed[dof]) out << s.node + 1 << ", " << dof + 1 << ", " << dof + 1 << ", 0\n";
  // Prescribed displacements: CalculiX cannot renew *BOUNDARY (OP=NEW) once the beams are expanded, so they stay
  // for the steps after theirs; the cases that prescribe some are written last.
  auto boundaries = [&](const FrameLoadCase& c) {
    if (c.prescribed.empty()) return;
    out << "*BOUNDARY\n";
    for (const auto& p : c.prescribed)
      out << p.node + 1 << ", " << p.dof + 1 << ", " << p.dof + 1 << ", " << Num(p.value) << "\n";
  };
  std::vector<const FrameLoadCase*> cases;
  for (const auto& c : model.load_cases)
    if (c.prescribed.empty()) cases.push_back(&c);
  for (const auto& c : model.load_cases)
    if (!c.prescribed.empty()) cases.push_back(&c);
  // The frequency step first, on the supports of the model definition alone (CalculiX cannot take a *BOUNDARY,
  // OP=NEW in a *FREQUENCY step after the expanded beams' constraints are built).
  if (options.modes > 0) {
    out << "** natural modes\n*STEP\n*FREQUENCY\n" << options.modes << "\n";
    out << "*NODE FILE\nU\n*END STEP\n";
  }
  for (const FrameLoadCase* case_ : cases) {
    const FrameLoadCase& c = *case_;
    out << "** load case " << c.name << "\n*STEP\n*STATIC\n";
    boundaries(c);
    out << "*CLOAD, OP=NEW\n";
    for (const auto& l : c.nodal)
      for (int dof = 0; dof < 6; ++dof) {
        const double v = dof < 3 ? l.force[dof] : l.moment[dof - 3];
        if (v != 0.0) out << l.node + 1 << ", " << dof + 1 << ", " << Num(v) << "\n";
      }
    // A uniform load w on a member: w L / (2k) at each end of each of its k elements (lumped).
    for (const auto& l : c.distributed) {
      const double share = MemberLength(model, model.members[l.member]) / (2.0 * k);
      for (int j = 0; j <= k; ++j) {
        const double factor = (j == 0 || j == k) ? share : 2 * share;
        for (int dof = 0; dof < 3; ++dof)
          if (l.per_length[dof] != 0.0)
            out << chain[l.member][2 * j] << ", " << dof + 1 << ", " << Num(factor * l.per_length[dof]) << "\n";
      }
    }
    const double g = std::sqrt(c.gravity[0] * c.gravity[0] + c.gravity[1] * c.gravity[1] +
                               c.gravity[2] * c.gravity[2]);
    if (g > 0.0) {
      for (const auto& m : model.masses)
        for (int dof = 0; dof < 3; ++dof)
          if (c.gravity[dof] != 0.0) out << m.node + 1 << ", " << dof + 1 << ", " << Num(m.mass * c.gravity[dof]) << "\n";
      out << "*DLOAD, OP=NEW\nBEAMS, GRAV, " << Num(g) << ", " << Num(c.gravity[0] / g) << ", "
          << Num(c.gravity[1] / g) << ", " << Num(c.gravity[2] / g) << "\n";
    } else {
      out << "*DLOAD, OP=NEW\n";
    }
    out << "*NODE PRINT, NSET=NALL\nU\n*NODE FILE\nU\n*END STEP\n";
  }
  return out.str();
}

}  // namespace chassis::structures

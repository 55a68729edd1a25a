#include "chassis/structures/frame_model.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"

namespace chassis::structures {
namespace {

constexpr double kMaxCoordinate = 1e4;  // m

bool Finite3(const std::array<double, 3>& v, double limit) {
  for (double x : v)
    if (!std::isfinite(x) || std::abs(x) > limit) return false;
  return true;
}

void CheckNode(const FrameModel& m, std::size_t node, const std::string& where) {
  if (node >= m.nodes.size())
    throw InputError(where + ": node index " + std::to_string(node) + " is not one of the " +
                     std::to_string(m.nodes.size()) + " nodes");
}

std::string NodeName(const FrameModel& m, std::size_t i) { return "node " + m.nodes[i].id; }

}  // namespace

const char* DofName(int dof) {
  static const char* const names[] = {"ux", "uy", "uz", "rx", "ry", "rz"};
  return dof >= 0 && dof < 6 ? names[dof] : "?";
}

double MemberLength(const FrameModel& model, const FrameMember& member) {
  const FrameNode& a = model.nodes[member.node_a];
  const FrameNode& b = model.nodes[member.node_b];
  return std::sqrt((b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y) + (b.z - a.z) * (b.z - a.z));
}

void CheckFrameModel(const FrameModel& m) {
  if (m.nodes.empty()) throw InputError(m.name + ": the frame has no nodes");
  if (m.members.empty()) throw InputError(m.name + ": the frame has no members");
  if (m.nodes.size() > kMaxFrameNodes)
    throw InputError(m.name + ": " + std::to_string(m.nodes.size()) + " nodes; at most " +
                     std::to_string(kMaxFrameNodes) + " are allowed");
  if (m.members.size() > kMaxFrameMembers)
    throw InputError(m.name + ": " + std::to_string(m.members.size()) + " members; at most " +
                     std::to_string(kMaxFrameMembers) + " are allowed");
  for (const auto& n : m.nodes)
    if (!Finite3({n.x, n.y, n.z}, kMaxCoordinate))
      throw InputError(m.name + ": node " + n.id + " has a coordinate that is not finite or beyond 10 km");
  for (const auto& mat : m.materials) CheckMaterial(mat, m.name + ": material " + mat.name);
  for (const auto& s : m.sections) {
    const auto& p = s.properties;
    for (double v : {p.area, p.iy, p.iz, p.i2, p.j, p.shear_area_y, p.shear_area_z})
      if (!std::isfinite(v) || !(v > 0.0))
        throw InputError(m.name + ": section " + s.name + " has a non-positive area, second moment or torsion "
                                                          "constant (all must be > 0)");
  }
  double size = 0.0;
  for (const auto& n : m.nodes) size = std::max({size, std::abs(n.x), std::abs(n.y), std::abs(n.z)});
  for (const auto& e : m.members) {
    const std::string where = m.name + ": member " + e.id;
    CheckNode(m, e.node_a, where);
    CheckNode(m, e.node_b, where);
    if (e.section >= m.sections.size()) throw InputError(where + ": its section index is out of range");
    if (e.material >= m.materials.size()) throw InputError(where + ": its material index is out of range");
    if (!std::isfinite(e.roll) || std::abs(e.roll) > 100.0)
      throw InputError(where + ": its roll angle is not finite (or beyond 100 rad)");
    const double l = MemberLength(m, e);
    if (e.node_a == e.node_b || !(l > 1e-9 * std::max(size, 1.0)))
      throw InputError(where + " has zero length: its nodes " + m.nodes[e.node_a].id + " and " +
                       m.nodes[e.node_b].id + " coincide");
  }
  for (const auto& s : m.supports) {
    CheckNode(m, s.node, m.name + ": a support");
    for (int d = 0; d < 6; ++d)
      if (!std::isfinite(s.spring[d]) || s.spring[d] < 0.0 || s.spring[d] > 1e15)
        throw InputError(m.name + ": the support at " + NodeName(m, s.node) + " has a " + DofName(d) +
                         " spring rate that is negative, not finite or above 1e15 (N/m or N m/rad)");
  }
  for (const auto& k : m.masses) {
    CheckNode(m, k.node, m.name + ": mass " + k.name);
    if (!std::isfinite(k.mass) || k.mass < 0.0 || k.mass > 1e6 || !Finite3(k.inertia, 1e9) ||
        k.inertia[0] < 0.0 || k.inertia[1] < 0.0 || k.inertia[2] < 0.0)
      throw InputError(m.name + ": mass " + k.name + " at " + NodeName(m, k.node) +
                       ": the mass must be within [0, 1000000] kg and the inertias within [0, 1e9] kg m^2");
  }
  for (const auto& c : m.load_cases) {
    const std::string where = m.name + ": load case " + c.name;
    if (!Finite3(c.gravity, 1e4)) throw InputError(where + ": the gravity field is not finite (or beyond 1000 g)");
    for (const auto& l : c.nodal) {
      CheckNode(m, l.node, where);
      if (!Finite3(l.force, 1e12) || !Finite3(l.moment, 1e12))
        throw InputError(where + ": a load at " + NodeName(m, l.node) + " is not finite (or beyond 1e12 N, N m)");
    }
    for (const auto& l : c.distributed) {
      if (l.member >= m.members.size()) throw InputError(where + ": a member load names no member");
      if (!Finite3(l.per_length, 1e12))
        throw InputError(where + ": the load on member " + m.members[l.member].id + " is not finite");
    }
    for (const auto& p : c.prescribed) {
      CheckNode(m, p.node, where);
      const double limit = p.dof < 3 ? 10.0 : 1.0;
      if (p.dof < 0 || p.dof > 5 || !std::isfinite(p.value) || std::abs(p.value) > limit)
        throw InputError(where + ": the prescribed " + DofName(p.dof) + " at " + NodeName(m, p.node) + " = " +
                         text::FormatNumber(p.value) + (p.dof < 3 ? " m" : " rad") + " is outside +/-" +
                         (p.dof < 3 ? "10 m" : "1 rad"));
    }
  }
  if (m.mounts) {
    const auto& q = *m.mounts;
    for (std::size_t n : {q.front_left, q.front_right, q.rear_left, q.rear_right})
      CheckNode(m, n, m.name + ": a suspension mount");
    for (std::size_t n : q.bending_load_nodes) CheckNode(m, n, m.name + ": a bending load node");
  }
}

FrameMass MassProperties(const FrameModel& m) {
  CheckFrameModel(m);
  FrameMass out;
  std::array<double, 3> moment{};
  for (const auto& e : m.members) {
    const double mass = m.materials[e.material].density * m.sections[e.section].properties.area * MemberLength(m, e);
    const FrameNode& a = m.nodes[e.node_a];
    const FrameNode& b = m.nodes[e.node_b];
    out.members += mass;
    moment[0] += mass * (a.x + b.x) / 2;
    moment[1] += mass * (a.y + b.y) / 2;
    moment[2] += mass * (a.z + b.z) / 2;
  }
  for (const auto& k : m.masses) {
    const FrameNode& n = m.nodes[k.node];
    out.lumped += k.mass;
    moment[0] += k.mass * n.x;
    moment[1] += k.mass * n.y;
    moment[2] += k.mass * n.z;
  }
  out.total = out.members + out.lumped;
  if (!(out.total > 0.0)) throw InputError(m.name + ": the structure has no mass");
  for (int i = 0; i < 3; ++i) out.cg[i] = moment[i] / out.total;
  return out;
}

}  // namespace chassis::structures

#include "chassis/structures/frame_solve.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <string>

#include "chassis/core/error.hpp"
#include "structures/frame_assembly.hpp"
#include "structures/frame_stress.hpp"

namespace chassis::structures {
namespace {

using detail::Assembly;
using detail::ElementData;
using detail::Matrix12;
using detail::Vector12;

// One factorisation per set of constrained DoFs (the supports' plus a load case's prescribed ones).
struct Factorised {
  detail::DofNumbering numbering;
  detail::StiffnessFactor factor;
};

// The load vector of a case (global, 6 n) and each member's uniform load in member axes.
struct CaseLoads {
  Eigen::VectorXd force;
  std::vector<Eigen::Vector3d> member_q;
};

CaseLoads Loads(const FrameModel& model, const Assembly& a, const FrameLoadCase& c) {
  CaseLoads out;
  out.force = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(model.nodes.size()) * kDofsPerNode);
  for (const auto& l : c.nodal)
    for (int i = 0; i < 3; ++i) {
      out.force(l.node * kDofsPerNode + i) += l.force[i];
      out.force(l.node * kDofsPerNode + 3 + i) += l.moment[i];
    }
  const Eigen::Vector3d gravity(c.gravity[0], c.gravity[1], c.gravity[2]);
  std::vector<Eigen::Vector3d> q_global(model.members.size(), Eigen::Vector3d::Zero());
  for (const auto& l : c.distributed) q_global[l.member] += Eigen::Vector3d(l.per_length[0], l.per_length[1],
                                                                            l.per_length[2]);
  out.member_q.resize(model.members.size());
  for (std::size_t e = 0; e < model.members.size(); ++e) {
    const ElementData& d = a.elements[e];
    const Eigen::Vector3d q = q_global[e] + d.rho * d.area * gravity;
    out.member_q[e] = d.rotation * q;
    if (q.squaredNorm() == 0.0) continue;
    const Vector12 f = detail::Transformation(d).transpose() * detail::UniformLoadForces(d, out.member_q[e]);
    const FrameMember& m = model.members[e];
    out.force.segment<6>(m.node_a * kDofsPerNode) += f.head<6>();
    out.force.segment<6>(m.node_b * kDofsPerNode) += f.tail<6>();
  }
  for (const auto& k : model.masses)
    for (int i = 0; i < 3; ++i) out.force(k.node * kDofsPerNode + i) += k.mass * gravity(i);
  return out;
}

std::vector<char> Constrained(const Assembly& a, const FrameLoadCase& c, std::vector<int>& extra) {
  std::vector<char> constrained = a.fixed;
  for (const auto& p : c.prescribed) {
    const std::size_t g = p.node * kDofsPerNode + p.dof;
    if (!constrained[g]) extra.push_back(static_cast<int>(g));
    constrained[g] = 1;
  }
  std::sort(extra.begin(), extra.end());
  extra.erase(std::unique(extra.begin(), extra.end()), extra.end());
  return constrained;
}

LoadCaseResult SolveCase(const FrameModel& model, const Assembly& a, const FrameLoadCase& c,
                         std::map<std::vector<int>, std::unique_ptr<Factorised>>& factors) {
  std::vector<int> extra;
  const std::vector<char> constrained = Constrained(a, c, extra);
  auto& slot = factors[extra];
  if (!slot) {
    detail::CheckConnected(model, constrained, a.spring);
    slot = std::make_unique<Factorised>();
    slot->numbering = detail::NumberDofs(constrained);
    if (slot->numbering.global.empty())
      throw InputError(model.name + ": every degree of freedom is fixed; there is nothing to solve");
    slot->factor.Factor(detail::Reduce(a.stiffness, slot->numbering, a.spring), slot->numbering, model);
  }
  const auto& numbering = slot->numbering;
  const CaseLoads loads = Loads(model, a, c);

  // K_ff u_f = F_f - K_fc u_c: the prescribed values enter through one product with the full stiffness.
  const Eigen::Index n = loads.force.size();
  Eigen::VectorXd u = Eigen::VectorXd::Zero(n);
  for (const auto& p : c.prescribed) u(p.node * kDofsPerNode + p.dof) = p.value;
  const auto k_full = a.stiffness.selfadjointView<Eigen::Lower>();
  Eigen::VectorXd rhs_full = loads.force;
  if (!c.prescribed.empty()) rhs_full -= k_full * u;
  Eigen::VectorXd rhs(static_cast<Eigen::Index>(numbering.global.size()));
  for (std::size_t r = 0; r < numbering.global.size(); ++r) rhs(r) = rhs_full(numbering.global[r]);
  const Eigen::VectorXd uf = slot->factor.Solve(rhs);
  for (std::size_t r = 0; r < numbering.global.size(); ++r) u(numbering.global[r]) = uf(r);
  if (!u.allFinite()) throw InputError(model.name + ": load case " + c.name + ": the solution is not finite");

  LoadCaseResult out;
  out.name = c.name;
  out.nodes.resize(model.nodes.size());
  for (std::size_t i = 0; i < model.nodes.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      out.nodes[i].displacement[k] = u(i * kDofsPerNode + k);
      out.nodes[i].rotation[k] = u(i * kDofsPerNode + 3 + k);
    }
    const double magnitude = u.segment<3>(i * kDofsPerNode).norm();
    if (magnitude > out.max_displacement) {
      out.max_displacement = magnitude;
      out.max_displacement_node = i;
    }
  }
  // Reactions R = K u - F (a spring's is -k u: the same, as K u + k u = F there).
  const Eigen::VectorXd residual = k_full * u - loads.force;
  std::vector<char> reacting(model.nodes.size(), 0);
  for (const auto& s : model.supports) reacting[s.node] = 1;
  for (const auto& p : c.prescribed) reacting[p.node] = 1;
  for (std::size_t i = 0; i < model.nodes.size(); ++i) {
    if (!reacting[i]) continue;
    Reaction r;
    r.node = i;
    for (int k = 0; k < 3; ++k) {
      r.force[k] = residual(i * kDofsPerNode + k);
      r.moment[k] = residual(i * kDofsPerNode + 3 + k);
    }
    out.reactions.push_back(r);
  }
  // Member end forces and stresses.
  out.members.resize(model.members.size());
  for (std::size_t e = 0; e < model.members.size(); ++e) {
    const FrameMember& m = model.members[e];
    const ElementData& d = a.elements[e];
    Vector12 ue;
    ue.head<6>() = u.segment<6>(m.node_a * kDofsPerNode);
    ue.tail<6>() = u.segment<6>(m.node_b * kDofsPerNode);
    const Vector12 f = detail::LocalStiffness(d, a.euler_bernoulli) * (detail::Transformation(d) * ue) -
                       detail::UniformLoadForces(d, loads.member_q[e]);
    MemberResult& r = out.members[e];
    for (int k = 0; k < 6; ++k) {
      r.end_a[k] = f(k);
      r.end_b[k] = f(6 + k);
    }
    r.axial_force = f(6);
    const detail::MemberStress s = detail::WorstStress(d, model.sections[m.section].properties, f.head<6>(),
                                                       loads.member_q[e]);
    r.max_stress = s.von_mises;
    r.max_stress_at = s.position;
    r.utilisation = s.von_mises / model.materials[m.material].yield_strength;
    if (r.utilisation > out.max_utilisation || e == 0) {
      out.max_utilisation = r.utilisation;
      out.critical_member = e;
    }
    out.max_stress = std::max(out.max_stress, r.max_stress);
  }
  return out;
}

}  // namespace

FrameResult SolveFrame(const FrameModel& model, const FrameOptions& options) {
  CheckFrameModel(model);
  if (model.load_cases.empty()) throw InputError(model.name + ": the frame has no load case to solve");
  FrameResult result;
  result.mass = MassProperties(model);
  const bool eb = options.euler_bernoulli || model.theory == BeamTheory::kEulerBernoulli;
  const Assembly a = detail::Assemble(model, eb);
  std::map<std::vector<int>, std::unique_ptr<Factorised>> factors;
  for (const auto& c : model.load_cases) result.cases.push_back(SolveCase(model, a, c, factors));
  result.factorisations = factors.size();
  result.free_dofs = factors.begin()->second->numbering.global.size();
  return result;
}

}  // namespace chassis::structures

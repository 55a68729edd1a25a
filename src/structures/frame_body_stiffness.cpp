#include "chassis/structures/frame_body_stiffness.hpp"

#include <cmath>
#include <limits>
#include <map>
#include <string>

#include "chassis/core/error.hpp"

namespace chassis::structures {
namespace {

constexpr double kTwistDisplacement = 1e-3;  // m at each front mount: linear, so any small value serves
constexpr double kBendingLoad = 1000.0;      // N in total

FrameSupport Fixed(std::size_t node, std::initializer_list<Dof> dofs) {
  FrameSupport s;
  s.node = node;
  for (Dof d : dofs) s.fixed[static_cast<int>(d)] = true;
  return s;
}

// On each side, the node nearest the point midway between the axles at the mounts' mean height.
std::vector<std::size_t> DefaultLoadNodes(const FrameModel& m, const SuspensionMounts& q) {
  const auto& n = m.nodes;
  const double x = (n[q.front_left].x + n[q.front_right].x + n[q.rear_left].x + n[q.rear_right].x) / 4;
  const double z = (n[q.front_left].z + n[q.front_right].z + n[q.rear_left].z + n[q.rear_right].z) / 4;
  std::vector<std::size_t> out;
  for (double y : {(n[q.front_left].y + n[q.rear_left].y) / 2, (n[q.front_right].y + n[q.rear_right].y) / 2}) {
    std::size_t best = 0;
    double best_d = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < n.size(); ++i) {
      const double d = std::hypot(n[i].x - x, n[i].y - y, n[i].z - z);
      if (d < best_d) {
        best_d = d;
        best = i;
      }
    }
    if (out.empty() || out.front() != best) out.push_back(best);
  }
  return out;
}

}  // namespace

BodyStiffness BodyStiffnessCases(const FrameModel& model, const FrameOptions& options) {
  if (!model.mounts)
    throw InputError(model.name + ": the torsion and bending cases need the suspension mounts ([mounts] front_left, "
                                  "front_right, rear_left, rear_right)");
  CheckFrameModel(model);
  const SuspensionMounts& q = *model.mounts;
  const std::size_t fl = q.front_left, fr = q.front_right, rl = q.rear_left, rr = q.rear_right;
  if (fl == fr || fl == rl || fl == rr || fr == rl || fr == rr || rl == rr)
    throw InputError(model.name + ": the four suspension mounts must be four different nodes");
  const auto& n = model.nodes;
  if (std::abs(n[fl].y - n[fr].y) < 1e-3 || std::abs(n[rl].y - n[rr].y) < 1e-3)
    throw InputError(model.name + ": the left and right suspension mounts must be apart in y (the track)");

  FrameModel body = model;
  body.load_cases.clear();
  // Torsion: rear held, front twisted by +/- d.
  body.supports = {Fixed(rl, {Dof::kUx, Dof::kUy, Dof::kUz}), Fixed(rr, {Dof::kUx, Dof::kUz})};
  FrameLoadCase torsion;
  torsion.name = "torsion";
  torsion.prescribed = {{fl, 2, kTwistDisplacement}, {fr, 2, -kTwistDisplacement}};
  body.load_cases.push_back(torsion);
  FrameResult t = SolveFrame(body, options);

  BodyStiffness out;
  out.torsion = t.cases[0];
  const double yc = (n[fl].y + n[fr].y) / 2;
  for (const auto& r : out.torsion.reactions)
    if (r.node == fl || r.node == fr) out.torque += (n[r.node].y - yc) * r.force[2];
  out.twist = 2 * kTwistDisplacement / (n[fl].y - n[fr].y);
  out.torsional_stiffness = out.torque / out.twist;
  std::map<long long, std::pair<double, int>> stations;
  for (std::size_t i = 0; i < n.size(); ++i) {
    auto& s = stations[std::llround(n[i].x * 1000.0)];
    s.first += out.torsion.nodes[i].rotation[0];
    s.second += 1;
  }
  for (const auto& [x_mm, s] : stations) out.twist_along_body.push_back({x_mm / 1000.0, s.first / s.second});

  // Bending: on the four mounts, the load shared by the load nodes.
  body.supports = {Fixed(rl, {Dof::kUx, Dof::kUy, Dof::kUz}), Fixed(rr, {Dof::kUx, Dof::kUz}), Fixed(fl, {Dof::kUz}),
                   Fixed(fr, {Dof::kUz})};
  out.bending_load_nodes = q.bending_load_nodes.empty() ? DefaultLoadNodes(model, q) : q.bending_load_nodes;
  FrameLoadCase bending;
  bending.name = "bending";
  const double share = kBendingLoad / static_cast<double>(out.bending_load_nodes.size());
  for (std::size_t node : out.bending_load_nodes) bending.nodal.push_back({node, {0, 0, -share}, {}});
  body.load_cases = {bending};
  FrameResult b = SolveFrame(body, options);
  out.bending = b.cases[0];
  out.bending_load = kBendingLoad;
  for (std::size_t node : out.bending_load_nodes) out.bending_deflection -= out.bending.nodes[node].displacement[2];
  out.bending_deflection /= static_cast<double>(out.bending_load_nodes.size());
  if (!(out.bending_deflection > 0.0))
    throw InputError(model.name + ": the bending load nodes do not move down under a downward load; is a load node "
                                  "on a support? (choose [mounts] bending_load_nodes between the axles)");
  out.bending_stiffness = kBendingLoad / out.bending_deflection;
  out.mass = t.mass.total;
  out.torsional_stiffness_per_mass = out.torsional_stiffness / out.mass;
  return out;
}

}  // namespace chassis::structures

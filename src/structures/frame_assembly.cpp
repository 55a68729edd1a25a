#include "structures/frame_assembly.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "chassis/core/error.hpp"

namespace chassis::structures::detail {
namespace {

using Triplets = std::vector<Eigen::Triplet<double, int>>;

// The lower triangle of a 12 x 12 element matrix in global axes into the triplets of the global DoFs.
void Scatter(const Matrix12& ke, const FrameMember& member, Triplets& out) {
  int dof[12];
  for (int i = 0; i < 6; ++i) {
    dof[i] = static_cast<int>(member.node_a) * kDofsPerNode + i;
    dof[6 + i] = static_cast<int>(member.node_b) * kDofsPerNode + i;
  }
  for (int c = 0; c < 12; ++c)
    for (int r = 0; r < 12; ++r) {
      const int gr = dof[r], gc = dof[c];
      if (gr >= gc && ke(r, c) != 0.0) out.emplace_back(gr, gc, ke(r, c));
    }
}

SparseMatrix FromTriplets(int n, const Triplets& t) {
  SparseMatrix m(n, n);
  m.setFromTriplets(t.begin(), t.end());
  m.makeCompressed();
  return m;
}

const char* Direction(int dof) {
  static const char* const words[] = {"translation along x", "translation along y", "translation along z",
                                      "rotation about x",    "rotation about y",    "rotation about z"};
  return words[dof];
}

}  // namespace

Assembly Assemble(const FrameModel& model, bool euler_bernoulli) {
  Assembly a;
  a.euler_bernoulli = euler_bernoulli;
  const int n = static_cast<int>(model.nodes.size()) * kDofsPerNode;
  a.spring.assign(n, 0.0);
  a.fixed.assign(n, 0);
  for (const auto& s : model.supports)
    for (int d = 0; d < 6; ++d) {
      const int g = static_cast<int>(s.node) * kDofsPerNode + d;
      if (s.fixed[d]) a.fixed[g] = 1;
      a.spring[g] += s.spring[d];
    }
  a.elements.reserve(model.members.size());
  Triplets t;
  t.reserve(model.members.size() * 78);
  for (const auto& member : model.members) {
    a.elements.push_back(MakeElement(model, member));
    const ElementData& d = a.elements.back();
    const Matrix12 tr = Transformation(d);
    const Matrix12 ke = tr.transpose() * LocalStiffness(d, euler_bernoulli) * tr;
    Scatter(ke, member, t);
  }
  a.stiffness = FromTriplets(n, t);
  return a;
}

SparseMatrix AssembleMass(const FrameModel& model, const Assembly& assembly, bool lumped) {
  const int n = static_cast<int>(model.nodes.size()) * kDofsPerNode;
  Triplets t;
  t.reserve(model.members.size() * (lumped ? 24 : 78) + model.masses.size() * 6);
  for (std::size_t e = 0; e < model.members.size(); ++e) {
    const ElementData& d = assembly.elements[e];
    const Matrix12 tr = Transformation(d);
    const Matrix12 me = tr.transpose() * LocalMass(d, lumped) * tr;
    Scatter(me, model.members[e], t);
  }
  for (const auto& m : model.masses) {
    const int base = static_cast<int>(m.node) * kDofsPerNode;
    for (int i = 0; i < 3; ++i) {
      if (m.mass > 0.0) t.emplace_back(base + i, base + i, m.mass);
      if (m.inertia[i] > 0.0) t.emplace_back(base + 3 + i, base + 3 + i, m.inertia[i]);
    }
  }
  return FromTriplets(n, t);
}

DofNumbering NumberDofs(const std::vector<char>& constrained) {
  DofNumbering d;
  d.eq.assign(constrained.size(), -1);
  for (std::size_t g = 0; g < constrained.size(); ++g)
    if (!constrained[g]) {
      d.eq[g] = static_cast<int>(d.global.size());
      d.global.push_back(static_cast<int>(g));
    }
  return d;
}

SparseMatrix Reduce(const SparseMatrix& full, const DofNumbering& numbering, const std::vector<double>& spring) {
  const int n = static_cast<int>(numbering.global.size());
  Triplets t;
  t.reserve(full.nonZeros());
  for (int c = 0; c < full.outerSize(); ++c) {
    const int ec = numbering.eq[c];
    if (ec < 0) continue;
    for (SparseMatrix::InnerIterator it(full, c); it; ++it) {
      const int er = numbering.eq[it.row()];
      if (er >= 0) t.emplace_back(er, ec, it.value());
    }
  }
  for (int r = 0; r < n; ++r) {
    const double k = spring[numbering.global[r]];
    if (k > 0.0) t.emplace_back(r, r, k);
  }
  return FromTriplets(n, t);
}

void ThrowMechanism(const FrameModel& model, int g) {
  const std::size_t node = static_cast<std::size_t>(g / kDofsPerNode);
  const int dof = g % kDofsPerNode;
  const std::string id = model.nodes[node].id;
  throw InputError(model.name + ": the frame is a mechanism: node " + id + " can move in " + DofName(dof) + " (" +
                   Direction(dof) + ") without resistance, so its stiffness is singular; support the structure "
                   "against every rigid-body motion (e.g. [[support]] node = \"" + id + "\", fixed = [\"" +
                   DofName(dof) + "\"]) and connect every member at both ends");
}

void CheckConnected(const FrameModel& model, const std::vector<char>& constrained,
                    const std::vector<double>& spring) {
  std::vector<char> on_member(model.nodes.size(), 0);
  for (const auto& m : model.members) on_member[m.node_a] = on_member[m.node_b] = 1;
  for (std::size_t i = 0; i < model.nodes.size(); ++i) {
    if (on_member[i]) continue;
    for (int d = 0; d < 6; ++d) {
      const std::size_t g = i * kDofsPerNode + d;
      if (!constrained[g] && !(spring[g] > 0.0))
        throw InputError(model.name + ": the frame is a mechanism: node " + model.nodes[i].id +
                         " is on no member and free in " + DofName(d) + " (" + Direction(d) +
                         "); connect it with a member, or remove it");
    }
  }
}

namespace {

// Reverse Cuthill-McKee order of the nodes (George and Liu, Computer Solution of Large Sparse Positive Definite
// Systems, 1981, section 4.3): breadth-first from a pseudo-peripheral node, neighbours by increasing degree, then
// reversed; every connected part in turn.
std::vector<int> ReverseCuthillMcKee(const FrameModel& model) {
  const int n = static_cast<int>(model.nodes.size());
  std::vector<std::vector<int>> adjacent(n);
  for (const auto& m : model.members) {
    adjacent[m.node_a].push_back(static_cast<int>(m.node_b));
    adjacent[m.node_b].push_back(static_cast<int>(m.node_a));
  }
  for (auto& a : adjacent) {
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
  }
  for (auto& a : adjacent)
    std::sort(a.begin(), a.end(), [&](int x, int y) { return adjacent[x].size() < adjacent[y].size(); });
  std::vector<int> order, level(n, -1);
  order.reserve(n);
  std::vector<char> placed(n, 0);
  auto farthest = [&](int start) {  // the last node a breadth-first search from `start` reaches
    std::vector<int> queue = {start};
    std::fill(level.begin(), level.end(), -1);
    level[start] = 0;
    for (std::size_t q = 0; q < queue.size(); ++q)
      for (int v : adjacent[queue[q]])
        if (level[v] < 0) {
          level[v] = level[queue[q]] + 1;
          queue.push_back(v);
        }
    return queue.back();
  };
  for (int seed = 0; seed < n; ++seed) {
    if (placed[seed]) continue;
    const int start = farthest(farthest(seed));
    const std::size_t first = order.size();
    order.push_back(start);
    placed[start] = 1;
    for (std::size_t q = first; q < order.size(); ++q)
      for (int v : adjacent[order[q]])
        if (!placed[v]) {
          placed[v] = 1;
          order.push_back(v);
        }
  }
  std::reverse(order.begin(), order.end());
  return order;
}

// The mechanism check of a factorisation: `pivots` in the factor's rows, `row_of` the factor row of each DoF of
// `k` (the matrix factorised, in its own numbering), `dof_of` the reduced DoF of each of those indices.
void CheckPivots(const SparseMatrix& k, const Eigen::VectorXd& pivots, const std::vector<int>& row_of,
                 const std::vector<int>& dof_of, bool failed, const DofNumbering& numbering, const FrameModel& model) {
  const int n = static_cast<int>(k.rows());
  std::vector<int> index_of_row(n);
  for (int i = 0; i < n; ++i) index_of_row[row_of[i]] = i;
  if (failed) {
    // Eigen stops at the first exactly zero pivot; the rows after it were never computed.
    int row = 0;
    while (row + 1 < n && pivots(row) != 0.0) ++row;
    ThrowMechanism(model, numbering.global[dof_of[index_of_row[row]]]);
  }
  // A pivot that vanishes against the DoF's own stiffness is a mechanism left by rounding (or a negative one).
  const Eigen::VectorXd diagonal = k.diagonal();
  int worst = -1;
  double worst_ratio = 1e-12;
  for (int row = 0; row < n; ++row) {
    const int i = index_of_row[row];
    const double ratio = diagonal(i) > 0.0 ? pivots(row) / diagonal(i) : -1.0;
    if (!(ratio >= worst_ratio)) {
      worst = i;
      worst_ratio = std::isfinite(ratio) ? ratio : -1.0;
    }
  }
  if (worst >= 0) ThrowMechanism(model, numbering.global[dof_of[worst]]);
}

}  // namespace

void StiffnessFactor::Factor(const SparseMatrix& k, const DofNumbering& numbering, const FrameModel& model) {
  const int n = static_cast<int>(k.rows());
  // The band ordering: the reduced DoFs node by node in reverse Cuthill-McKee order.
  position_.resize(n);
  {
    int next = 0;
    for (int node : ReverseCuthillMcKee(model))
      for (int d = 0; d < kDofsPerNode; ++d) {
        const int e = numbering.eq[static_cast<std::size_t>(node) * kDofsPerNode + d];
        if (e >= 0) position_.indices()(e) = next++;
      }
  }
  // kp(position(r), position(c)) = k(r, c), kept in the lower triangle.
  Triplets t;
  t.reserve(static_cast<std::size_t>(k.nonZeros()));
  const auto& pos = position_.indices();
  for (int c = 0; c < k.outerSize(); ++c)
    for (SparseMatrix::InnerIterator it(k, c); it; ++it) {
      const int pr = pos(static_cast<int>(it.row())), pc = pos(c);
      t.emplace_back(std::max(pr, pc), std::min(pr, pc), it.value());
    }
  const SparseMatrix kp = FromTriplets(n, t);
  rcm_.analyzePattern(kp);
  amd_.analyzePattern(k);
  band_ = rcm_.PredictedWork() <= amd_.PredictedWork();
  std::vector<int> row_of(n), dof_of(n);
  if (band_) {
    rcm_.factorize(kp);
    for (int i = 0; i < n; ++i) {
      row_of[i] = i;                         // natural ordering: the factor's rows are kp's
      dof_of[position_.indices()(i)] = i;    // kp's index of reduced DoF i is position(i)
    }
    CheckPivots(kp, rcm_.vectorD(), row_of, dof_of, rcm_.info() != Eigen::Success, numbering, model);
  } else {
    amd_.factorize(k);
    const auto& p = amd_.permutationP().indices();
    for (int i = 0; i < n; ++i) {
      row_of[i] = p.size() == n ? p(i) : i;  // P K P^T = L D L^T: DoF i is row P(i)
      dof_of[i] = i;
    }
    CheckPivots(k, amd_.vectorD(), row_of, dof_of, amd_.info() != Eigen::Success, numbering, model);
  }
}

Eigen::VectorXd StiffnessFactor::Solve(const Eigen::VectorXd& rhs) const {
  if (!band_) return amd_.solve(rhs);
  const auto& pos = position_.indices();
  Eigen::VectorXd permuted(rhs.size());
  for (Eigen::Index i = 0; i < rhs.size(); ++i) permuted(pos(i)) = rhs(i);
  const Eigen::VectorXd y = rcm_.solve(permuted);
  Eigen::VectorXd x(rhs.size());
  for (Eigen::Index i = 0; i < rhs.size(); ++i) x(i) = y(pos(i));
  return x;
}

}  // namespace chassis::structures::detail

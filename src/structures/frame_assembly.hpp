#pragma once
// Private to the structures domain: the sparse global matrices of a frame, the numbering of its free DoFs, and
// the factorisation of the reduced stiffness that names a mechanism instead of dividing by zero.

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <vector>

#include "chassis/structures/frame_model.hpp"
#include "structures/frame_element.hpp"

namespace chassis::structures::detail {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

/// The elements of every member and the global stiffness (lower triangle, no springs, all 6 n DoFs).
struct Assembly {
  std::vector<ElementData> elements;
  SparseMatrix stiffness;          ///< lower triangle of K
  std::vector<double> spring;      ///< spring rate per global DoF
  std::vector<char> fixed;         ///< supports' fixed DoFs
  bool euler_bernoulli = false;
};

Assembly Assemble(const FrameModel& model, bool euler_bernoulli);

/// The global mass matrix (lower triangle): consistent or HRZ-lumped members plus the lumped masses.
SparseMatrix AssembleMass(const FrameModel& model, const Assembly& assembly, bool lumped);

/// Numbering of the free DoFs: eq[g] is the row of global DoF g in the reduced system, or -1 when constrained.
struct DofNumbering {
  std::vector<int> eq;
  std::vector<int> global;  ///< the global DoF of each reduced row
};
DofNumbering NumberDofs(const std::vector<char>& constrained);

/// The reduced lower triangle K_ff (+ springs) of a full lower triangle.
SparseMatrix Reduce(const SparseMatrix& full, const DofNumbering& numbering, const std::vector<double>& spring);

/// A simplicial LDL^T that reports the work its symbolic analysis predicts (sum of the squared column counts of L).
template <class Ordering>
class CountedLdlt : public Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower, Ordering> {
 public:
  double PredictedWork() const {
    double work = 0.0;
    for (Eigen::Index i = 0; i < this->m_nonZerosPerCol.size(); ++i)
      work += static_cast<double>(this->m_nonZerosPerCol[i]) * static_cast<double>(this->m_nonZerosPerCol[i]);
    return work;
  }
};

/// Factorises the reduced stiffness in the better of two orderings, by the work the symbolic analyses predict:
/// approximate minimum degree (AMD) of the DoFs, or reverse Cuthill-McKee of the nodes (a band, which suits long
/// frames such as a vehicle body: 4 to 5 times less work on a spaceframe tube). A pivot that vanishes against its
/// diagonal (< 1e-12 of it) is a mechanism.
/// @throws chassis::InputError naming the node and DoF of that pivot
class StiffnessFactor {
 public:
  void Factor(const SparseMatrix& k_reduced, const DofNumbering& numbering, const FrameModel& model);
  Eigen::VectorXd Solve(const Eigen::VectorXd& rhs) const;
  bool band() const { return band_; }

 private:
  CountedLdlt<Eigen::AMDOrdering<int>> amd_;
  CountedLdlt<Eigen::NaturalOrdering<int>> rcm_;
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> position_;  ///< reduced DoF -> row of the band
  bool band_ = false;
};

/// Throws the mechanism error of global DoF g (a node on no member and without support said as such).
[[noreturn]] void ThrowMechanism(const FrameModel& model, int g);

/// Nodes that are on no member: their DoFs are free and nothing restrains them unless supported on all six.
void CheckConnected(const FrameModel& model, const std::vector<char>& constrained, const std::vector<double>& spring);

}  // namespace chassis::structures::detail

#include "chassis/structures/frame_modes.hpp"

#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymGEigsShiftSolver.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "structures/frame_assembly.hpp"

namespace chassis::structures {
namespace {

// y = K^-1 x for Spectra's shift-invert mode about sigma = 0, through the factor of the static solution (which has
// already refused a mechanism, so K is positive definite).
class StiffnessInverse {
 public:
  using Scalar = double;
  StiffnessInverse(const detail::StiffnessFactor& factor, Eigen::Index n) : factor_(factor), n_(n) {}
  Eigen::Index rows() const { return n_; }
  Eigen::Index cols() const { return n_; }
  void set_shift(double sigma) {
    if (sigma != 0.0) throw std::logic_error("StiffnessInverse: only the shift 0 is factorised");
  }
  void perform_op(const double* x_in, double* y_out) const {
    Eigen::Map<const Eigen::VectorXd> x(x_in, n_);
    Eigen::Map<Eigen::VectorXd> y(y_out, n_);
    y = factor_.Solve(x);
  }

 private:
  const detail::StiffnessFactor& factor_;
  Eigen::Index n_;
};

}  // namespace

FrameModes ComputeModes(const FrameModel& model, const ModeOptions& options) {
  CheckFrameModel(model);
  const bool eb = options.euler_bernoulli || model.theory == BeamTheory::kEulerBernoulli;
  const detail::Assembly a = detail::Assemble(model, eb);
  detail::CheckConnected(model, a.fixed, a.spring);
  const detail::DofNumbering numbering = detail::NumberDofs(a.fixed);
  const Eigen::Index n = static_cast<Eigen::Index>(numbering.global.size());
  const int max_count = static_cast<int>(std::min<Eigen::Index>(500, n - 1));
  if (options.count < 1 || options.count > max_count)
    throw InputError(model.name + ": " + std::to_string(options.count) + " modes asked; give between 1 and " +
                     std::to_string(std::max(max_count, 1)) + " (the structure has " + std::to_string(n) +
                     " free degrees of freedom)");
  detail::StiffnessFactor factor;
  factor.Factor(detail::Reduce(a.stiffness, numbering, a.spring), numbering, model);
  const detail::SparseMatrix m_full = detail::AssembleMass(model, a, options.lumped);
  const detail::SparseMatrix m = detail::Reduce(m_full, numbering, std::vector<double>(a.spring.size(), 0.0));

  StiffnessInverse op(factor, n);
  using MassOp = Spectra::SparseSymMatProd<double, Eigen::Lower>;
  MassOp mass_op(m);
  const Eigen::Index nev = options.count;
  const Eigen::Index ncv = std::min<Eigen::Index>(n, std::max<Eigen::Index>(2 * nev + 1, 20));
  Spectra::SymGEigsShiftSolver<StiffnessInverse, MassOp, Spectra::GEigsMode::ShiftInvert> eigs(op, mass_op, nev,
                                                                                              ncv, 0.0);
  eigs.init();
  eigs.compute(Spectra::SortRule::LargestMagn, 1000, 1e-10);
  if (eigs.info() != Spectra::CompInfo::Successful)
    throw SolverError(model.name + ": the Lanczos eigensolver did not converge to " + std::to_string(nev) +
                      " modes in 1000 restarts; ask for fewer modes");
  const Eigen::VectorXd lambda = eigs.eigenvalues();
  Eigen::MatrixXd phi = eigs.eigenvectors();

  // Rigid translations of the free DoFs and the mass that moves with them.
  Eigen::MatrixXd r = Eigen::MatrixXd::Zero(n, 3);
  for (Eigen::Index i = 0; i < n; ++i) {
    const int dof = numbering.global[i] % kDofsPerNode;
    if (dof < 3) r(i, dof) = 1.0;
  }
  const Eigen::MatrixXd mr = m.selfadjointView<Eigen::Lower>() * r;
  FrameModes out;
  for (int d = 0; d < 3; ++d) out.moving_mass[d] = r.col(d).dot(mr.col(d));

  std::vector<Eigen::Index> order(static_cast<std::size_t>(lambda.size()));
  for (Eigen::Index k = 0; k < lambda.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](Eigen::Index x, Eigen::Index y) { return lambda(x) < lambda(y); });
  for (Eigen::Index k : order) {
    Eigen::VectorXd v = phi.col(k);
    const double norm = std::sqrt(v.dot(m.selfadjointView<Eigen::Lower>() * v));
    if (!(norm > 0.0) || !(lambda(k) > 0.0) || !v.allFinite())
      throw SolverError(model.name + ": the eigensolver returned a mode that is not finite or not positive");
    v /= norm;
    FrameMode mode;
    mode.frequency = std::sqrt(lambda(k)) / (2.0 * kPi);
    for (int d = 0; d < 3; ++d) {
      mode.participation[d] = v.dot(mr.col(d));
      mode.effective_mass[d] = mode.participation[d] * mode.participation[d];
    }
    Eigen::VectorXd full = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(model.nodes.size()) * kDofsPerNode);
    for (Eigen::Index i = 0; i < n; ++i) full(numbering.global[i]) = v(i);
    double largest = 0.0;
    for (std::size_t node = 0; node < model.nodes.size(); ++node)
      largest = std::max(largest, full.segment<3>(node * kDofsPerNode).norm());
    if (!(largest > 0.0)) largest = full.cwiseAbs().maxCoeff();  // a purely rotational mode
    mode.shape.resize(model.nodes.size());
    for (std::size_t node = 0; node < model.nodes.size(); ++node)
      for (int d = 0; d < 3; ++d) {
        mode.shape[node].displacement[d] = full(node * kDofsPerNode + d) / largest;
        mode.shape[node].rotation[d] = full(node * kDofsPerNode + 3 + d) / largest;
      }
    out.modes.push_back(std::move(mode));
  }
  return out;
}

}  // namespace chassis::structures

#include "chassis/ride/full_car.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/parameter_check.hpp"

namespace chassis::ride {
namespace {

void CheckAxle(ParameterChecker& c, const std::string& axle, const FullCarAxle& x) {
  using units::Dimension;
  c.InRange(axle + ".wheel_rate", x.wheel_rate, Range::Positive(1e7), Dimension::kStiffness, "N/m");
  c.InRange(axle + ".tyre_rate", x.tyre_rate, Range::Positive(1e8), Dimension::kStiffness, "N/m");
  c.InRange(axle + ".tyre_damping", x.tyre_damping, Range::NonNegative(1e5), Dimension::kDamping, "N s/m");
  c.InRange(axle + ".unsprung_mass", x.unsprung_mass, Range::Positive(1000.0), Dimension::kMass, "kg");
  c.InRange(axle + ".bar_roll_stiffness", x.bar_roll_stiffness, Range::NonNegative(1e7),
            Dimension::kAngularStiffness, "N m/rad");
  for (double v : {x.damper.bump, x.damper.rebound, x.damper.bump_high, x.damper.rebound_high})
    c.InRange(axle + ".damper", v, Range::NonNegative(1e6), Dimension::kDamping, "N s/m");
}

}  // namespace

void CheckFullCar(const FullCarParameters& p) {
  using units::Dimension;
  ParameterChecker c;
  c.InRange("sprung_mass", p.sprung_mass, Range::Positive(50000.0), Dimension::kMass, "kg");
  c.InRange("pitch_inertia", p.pitch_inertia, Range::Positive(1e7), Dimension::kMomentOfInertia, "kg m^2");
  c.InRange("roll_inertia", p.roll_inertia, Range::Positive(1e7), Dimension::kMomentOfInertia, "kg m^2");
  c.InRange("cg_to_front", p.cg_to_front, Range::Positive(20.0), Dimension::kLength, "m");
  c.InRange("cg_to_rear", p.cg_to_rear, Range::Positive(20.0), Dimension::kLength, "m");
  c.InRange("track_front", p.track_front, Range{0.3, 3.5, false, true}, Dimension::kLength, "m");
  c.InRange("track_rear", p.track_rear, Range{0.3, 3.5, false, true}, Dimension::kLength, "m");
  CheckAxle(c, "front", p.front);
  CheckAxle(c, "rear", p.rear);
  c.ThrowIfAny();
}

std::array<std::array<double, 2>, 4> CornerPositions(const FullCarParameters& p) {
  const double a = p.cg_to_front, b = p.cg_to_rear, tf = 0.5 * p.track_front, tr = 0.5 * p.track_rear;
  return {{{a, tf}, {a, -tf}, {-b, tr}, {-b, -tr}}};
}

std::vector<FullCarMode> FullCarModes(const FullCarParameters& p) {
  CheckFullCar(p);
  using Mat = Eigen::Matrix<double, 7, 7>;
  using Vec = Eigen::Matrix<double, 7, 1>;
  const auto pos = CornerPositions(p);
  Vec mass;
  mass << p.sprung_mass, p.pitch_inertia, p.roll_inertia, p.front.unsprung_mass, p.front.unsprung_mass,
      p.rear.unsprung_mass, p.rear.unsprung_mass;
  Mat K = Mat::Zero();
  std::array<Vec, 4> d;  // d_i = e_wheel - [1, x_i, y_i] on the body
  for (int i = 0; i < 4; ++i) {
    d[i].setZero();
    d[i](0) = -1.0;
    d[i](1) = -pos[static_cast<std::size_t>(i)][0];
    d[i](2) = -pos[static_cast<std::size_t>(i)][1];
    d[i](3 + i) = 1.0;
    const FullCarAxle& axle = i < 2 ? p.front : p.rear;
    K += axle.wheel_rate * d[i] * d[i].transpose();
    K(3 + i, 3 + i) += axle.tyre_rate;
  }
  // Anti-roll bars: (K_bar / t^2) (d_L - d_R)^2 / 2 of potential energy per axle.
  const Vec bf = d[0] - d[1], br = d[2] - d[3];
  K += p.front.bar_roll_stiffness / (p.track_front * p.track_front) * bf * bf.transpose();
  K += p.rear.bar_roll_stiffness / (p.track_rear * p.track_rear) * br * br.transpose();
  const Vec inv_sqrt = mass.cwiseSqrt().cwiseInverse();
  const Mat S = inv_sqrt.asDiagonal() * K * inv_sqrt.asDiagonal();
  Eigen::SelfAdjointEigenSolver<Mat> solver(S);
  if (solver.info() != Eigen::Success) throw SolverError("full car: the eigenvalue solver did not converge");
  std::vector<FullCarMode> modes;
  const char* names[7] = {"heave", "pitch", "roll", "front wheel hop", "front wheel hop", "rear wheel hop",
                          "rear wheel hop"};
  for (int k = 0; k < 7; ++k) {
    FullCarMode m;
    m.frequency = std::sqrt(std::max(0.0, solver.eigenvalues()(k))) / (2 * kPi);
    const Vec u = solver.eigenvectors().col(k);  // mass-normalised coordinates
    const Vec q = inv_sqrt.asDiagonal() * u;     // physical shape
    int best = 0;
    for (int j = 1; j < 7; ++j)
      if (u(j) * u(j) > u(best) * u(best)) best = j;  // the largest kinetic share
    m.dominant = names[best];
    const double big = q.cwiseAbs().maxCoeff();
    for (int j = 0; j < 7; ++j) m.shape[static_cast<std::size_t>(j)] = big > 0.0 ? q(j) / big : 0.0;
    modes.push_back(m);
  }
  return modes;
}

}  // namespace chassis::ride

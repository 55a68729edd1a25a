#include "structures/frame_stress.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace chassis::structures::detail {

MemberStress WorstStress(const ElementData& d, const SectionProperties& section,
                         const Eigen::Matrix<double, 6, 1>& f, const Eigen::Vector3d& q) {
  const double l = d.length;
  std::vector<double> stations = {0.0, 0.25 * l, 0.5 * l, 0.75 * l, l};
  if (q.z() != 0.0 && -f(2) / q.z() > 0.0 && -f(2) / q.z() < l) stations.push_back(-f(2) / q.z());
  if (q.y() != 0.0 && -f(1) / q.y() > 0.0 && -f(1) / q.y() < l) stations.push_back(-f(1) / q.y());
  MemberStress worst;
  for (double x : stations) {
    const double n = -f(0) - q.x() * x;
    const double vy = -f(1) - q.y() * x;
    const double vz = -f(2) - q.z() * x;
    const double t = -f(3);
    const double my = -f(4) - x * f(2) - q.z() * x * x / 2;
    const double mz = -f(5) + x * f(1) + q.y() * x * x / 2;
    double sigma = 0.0;
    if (section.round) {
      sigma = std::abs(n) / d.area + std::hypot(my, mz) / section.wy;
    } else {
      // The section's fibres in the member's principal axes: u = y cos a + z sin a, v = -y sin a + z cos a.
      for (const auto& p : section.fibres) {
        const double u = p.y * d.cos_alpha + p.z * d.sin_alpha;
        const double v = -p.y * d.sin_alpha + p.z * d.cos_alpha;
        sigma = std::max(sigma, std::abs(n / d.area + my * v / d.iy - mz * u / d.iz));
      }
    }
    const double tau = std::abs(t) / section.wt + std::hypot(vy / d.asy, vz / d.asz);
    const double vm = std::sqrt(sigma * sigma + 3.0 * tau * tau);
    if (vm > worst.von_mises) {
      worst.von_mises = vm;
      worst.position = x / l;
    }
  }
  return worst;
}

}  // namespace chassis::structures::detail

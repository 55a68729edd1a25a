#include "structures/frame_element.hpp"

#include <cmath>

#include "chassis/core/constants.hpp"

namespace chassis::structures::detail {

ElementData MakeElement(const FrameModel& model, const FrameMember& member) {
  ElementData d;
  const FrameNode& a = model.nodes[member.node_a];
  const FrameNode& b = model.nodes[member.node_b];
  const Eigen::Vector3d axis(b.x - a.x, b.y - a.y, b.z - a.z);
  d.length = axis.norm();
  const Eigen::Vector3d ex = axis / d.length;
  // y0 horizontal (Z x ex), or global Y for a member within 0.1 deg of the vertical.
  Eigen::Vector3d y0 = Eigen::Vector3d::UnitZ().cross(ex);
  if (y0.norm() < std::sin(0.1 * kPi / 180.0))
    y0 = Eigen::Vector3d::UnitY();
  else
    y0.normalize();
  const Eigen::Vector3d z0 = ex.cross(y0);
  const SectionProperties& s = model.sections[member.section].properties;
  const double angle = member.roll + s.principal_angle;
  const Eigen::Vector3d ey = std::cos(angle) * y0 + std::sin(angle) * z0;
  const Eigen::Vector3d ez = ex.cross(ey);
  d.rotation.row(0) = ex;
  d.rotation.row(1) = ey;
  d.rotation.row(2) = ez;
  d.cos_alpha = std::cos(s.principal_angle);
  d.sin_alpha = std::sin(s.principal_angle);

  const Material& m = model.materials[member.material];
  d.e = m.youngs_modulus;
  d.g = m.shear_modulus;
  d.rho = m.density;
  d.area = s.area;
  d.iy = s.i1;  // the principal axis 1 is the member's y
  d.iz = s.i2;
  d.j = s.j;
  // Shear areas stay those of the section axes: exact for the symmetric sections (principal angle 0), an
  // approximation for angles and unsymmetric thin-walled sections, where shear deformation is small anyway.
  d.asy = s.shear_area_y;
  d.asz = s.shear_area_z;
  return d;
}

Matrix12 LocalStiffness(const ElementData& d, bool euler_bernoulli) {
  Matrix12 k = Matrix12::Zero();
  const double l = d.length, l2 = l * l, l3 = l2 * l;
  const double ea = d.e * d.area / l, gj = d.g * d.j / l;
  k(0, 0) = k(6, 6) = ea;
  k(0, 6) = k(6, 0) = -ea;
  k(3, 3) = k(9, 9) = gj;
  k(3, 9) = k(9, 3) = -gj;
  // Bending in the x-y plane (v, theta_z) about z: I_z and the shear area along y.
  const double py = euler_bernoulli ? 0.0 : 12.0 * d.e * d.iz / (d.g * d.asy * l2);
  {
    const double c = d.e * d.iz / (1.0 + py);
    const double a = 12.0 * c / l3, b = 6.0 * c / l2, p = (4.0 + py) * c / l, q = (2.0 - py) * c / l;
    const int v1 = 1, t1 = 5, v2 = 7, t2 = 11;
    k(v1, v1) = k(v2, v2) = a;
    k(v1, v2) = k(v2, v1) = -a;
    k(v1, t1) = k(t1, v1) = k(v1, t2) = k(t2, v1) = b;
    k(v2, t1) = k(t1, v2) = k(v2, t2) = k(t2, v2) = -b;
    k(t1, t1) = k(t2, t2) = p;
    k(t1, t2) = k(t2, t1) = q;
  }
  // Bending in the x-z plane (w, theta_y) about y: theta_y = -dw/dx flips the coupling terms.
  const double pz = euler_bernoulli ? 0.0 : 12.0 * d.e * d.iy / (d.g * d.asz * l2);
  {
    const double c = d.e * d.iy / (1.0 + pz);
    const double a = 12.0 * c / l3, b = 6.0 * c / l2, p = (4.0 + pz) * c / l, q = (2.0 - pz) * c / l;
    const int w1 = 2, t1 = 4, w2 = 8, t2 = 10;
    k(w1, w1) = k(w2, w2) = a;
    k(w1, w2) = k(w2, w1) = -a;
    k(w1, t1) = k(t1, w1) = k(w1, t2) = k(t2, w1) = -b;
    k(w2, t1) = k(t1, w2) = k(w2, t2) = k(t2, w2) = b;
    k(t1, t1) = k(t2, t2) = p;
    k(t1, t2) = k(t2, t1) = q;
  }
  return k;
}

Matrix12 LocalMass(const ElementData& d, bool lumped) {
  Matrix12 m = Matrix12::Zero();
  const double l = d.length, mass = d.rho * d.area * l;
  const double ip = d.rho * (d.iy + d.iz) * l;  // rho I_p L, the torsional inertia of the member
  if (lumped) {
    for (int i : {0, 1, 2, 6, 7, 8}) m(i, i) = mass / 2;
    for (int i : {4, 5, 10, 11}) m(i, i) = mass * l * l / 78.0;
    m(3, 3) = m(9, 9) = ip / 2;
    return m;
  }
  m(0, 0) = m(6, 6) = mass / 3;
  m(0, 6) = m(6, 0) = mass / 6;
  m(3, 3) = m(9, 9) = ip / 3;
  m(3, 9) = m(9, 3) = ip / 6;
  const double c = mass / 420.0;
  // v, theta_z: [156, 22L, 54, -13L; 22L, 4L^2, 13L, -3L^2; 54, 13L, 156, -22L; -13L, -3L^2, -22L, 4L^2]
  const double by[4][4] = {{156, 22 * l, 54, -13 * l},
                           {22 * l, 4 * l * l, 13 * l, -3 * l * l},
                           {54, 13 * l, 156, -22 * l},
                           {-13 * l, -3 * l * l, -22 * l, 4 * l * l}};
  const int iy[4] = {1, 5, 7, 11};
  const int iz[4] = {2, 4, 8, 10};
  const double sign[4] = {1, -1, 1, -1};  // theta_y = -dw/dx
  for (int r = 0; r < 4; ++r)
    for (int s = 0; s < 4; ++s) {
      m(iy[r], iy[s]) = c * by[r][s];
      m(iz[r], iz[s]) = c * by[r][s] * sign[r] * sign[s];
    }
  return m;
}

Matrix12 Transformation(const ElementData& d) {
  Matrix12 t = Matrix12::Zero();
  for (int b = 0; b < 4; ++b) t.block<3, 3>(3 * b, 3 * b) = d.rotation;
  return t;
}

Vector12 UniformLoadForces(const ElementData& d, const Eigen::Vector3d& q) {
  Vector12 f = Vector12::Zero();
  const double l = d.length, l2 = l * l;
  f(0) = f(6) = q.x() * l / 2;
  f(1) = f(7) = q.y() * l / 2;
  f(2) = f(8) = q.z() * l / 2;
  f(5) = q.y() * l2 / 12;  // about z: +qL^2/12 at a, -qL^2/12 at b
  f(11) = -q.y() * l2 / 12;
  f(4) = -q.z() * l2 / 12;  // about y: theta_y = -dw/dx
  f(10) = q.z() * l2 / 12;
  return f;
}

}  // namespace chassis::structures::detail

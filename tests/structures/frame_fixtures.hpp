#pragma once
// Small frames for the tests: a straight beam of n elements along x, a portal, and the materials they use.

#include <string>

#include "chassis/structures/frame_model.hpp"

namespace chassis::structures::testing {

/// Steel with round numbers: E = 210 GPa, G = 80 GPa, rho = 7850 kg/m^3, sigma_y = 355 MPa.
inline Material TestSteel() {
  Material m;
  m.name = "steel";
  m.youngs_modulus = 210e9;
  m.shear_modulus = 80e9;
  m.density = 7850.0;
  m.yield_strength = 355e6;
  return m;
}

/// A straight beam from (0,0,0) to (length,0,0) in `elements` members, nodes "N0".."Nn", one section.
inline FrameModel StraightBeam(double length, int elements, const SectionProperties& section,
                               BeamTheory theory = BeamTheory::kEulerBernoulli) {
  FrameModel m;
  m.name = "beam";
  m.theory = theory;
  m.materials.push_back(TestSteel());
  m.sections.push_back({"s", section});
  for (int i = 0; i <= elements; ++i) m.nodes.push_back({"N" + std::to_string(i), length * i / elements, 0.0, 0.0});
  for (int i = 0; i < elements; ++i) {
    FrameMember e;
    e.id = "M" + std::to_string(i + 1);
    e.node_a = static_cast<std::size_t>(i);
    e.node_b = static_cast<std::size_t>(i + 1);
    m.members.push_back(e);
  }
  return m;
}

inline FrameSupport Clamp(std::size_t node) {
  FrameSupport s;
  s.node = node;
  s.fixed.fill(true);
  return s;
}

}  // namespace chassis::structures::testing

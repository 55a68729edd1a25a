#pragma once
/// @file
/// A frame as a CalculiX input deck (CalculiX CrunchiX 2.x, the Abaqus-style .inp format), for a cross-check in
/// the structures engineer's own FE program. Each member becomes `subdivisions` B32R beam elements (quadratic,
/// which CalculiX expands into 20-node bricks; PIPE and BOX sections need B32R); sections as PIPE (round tube),
/// CIRC (solid round), RECT (solid rectangle) and BOX (rectangular and square tubes), the section's 1-axis along
/// the member's y axis (frame_model.hpp). A section of another shape is written as the RECT of equal I_y and I_z
/// (a comment in the deck says so: its area and torsion constant differ). Materials as isotropic *ELASTIC with
/// nu = E / (2 G) - 1 and *DENSITY; supports as *BOUNDARY (springs on translations as SPRING1 elements; rotational
/// springs are left out, with a comment); lumped masses as MASS elements on nodes of their own tied to the frame's
/// by *EQUATION (their inertias are left out). The *FREQUENCY step comes first; then every load case is a *STATIC
/// step (nodal loads as *CLOAD, uniform member loads lumped at the element nodes, gravity as
/// *DLOAD GRAV on the beams and equal *CLOAD forces on the masses, prescribed displacements as *BOUNDARY; CalculiX
/// keeps those for the later steps, so such cases are written last). Node k of the frame is CalculiX node k + 1; the elements' other nodes follow.

#include <string>

#include "chassis/structures/frame_model.hpp"

namespace chassis::structures {

struct InpOptions {
  int modes = 10;         ///< eigenvalues of the *FREQUENCY step, [1, 500]; 0 leaves the step out
  int subdivisions = 4;   ///< B32R elements per member, [1, 64]
};

/// The deck's text.
/// @throws chassis::InputError when the model fails CheckFrameModel or an option is outside its range
std::string CalculixDeck(const FrameModel& model, const InpOptions& options = {});

}  // namespace chassis::structures

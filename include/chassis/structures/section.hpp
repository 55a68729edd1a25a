#pragma once
/// @file
/// Cross-section properties of the members of a frame (book section 4.3): area, second moments and product of
/// inertia about the centroid, principal axes, the torsion constant, shear areas, section moduli.
///
/// Section axes: y across, z up in the plane of the section, origin at the centroid; the member's axis x is out of
/// the plane. I_y = integral z^2 dA (bending about y, the z deflection), I_z = integral y^2 dA, I_yz = integral y z dA.
/// Principal axes: tan 2 alpha = -2 I_yz / (I_y - I_z); axis 1 at alpha from y has I_1 = I_y cos^2 a + I_z sin^2 a
/// - I_yz sin 2a (Roark's Formulas for Stress and Strain, 7th ed., Table A.1).
///
/// Torsion constant J: exact for solid and hollow circles (J = pi (D^4 - d^4) / 32); Roark Table 10.7 case 4 for a
/// solid rectangle; Bredt-Batho for closed thin-walled sections, J = 4 A_m^2 / (sum of l_i / t_i) over the wall's
/// mid-line (A_m the area it encloses); Saint-Venant for open thin-walled sections, J = sum of l_i t_i^3 / 3.
///
/// Shear areas A_s = k A carry the Timoshenko shear deformation of a member: solid rectangle k = 5/6, solid circle
/// k = 9/10, thin round tube k = 1/2 (Cowper 1966, J. Appl. Mech. 33, 335-340, at nu = 0.3 within 3 %); thin-walled
/// box, channel and I sections: the walls parallel to the shear (the webs for shear along z, the flanges along y).

#include <string>
#include <vector>

namespace chassis::structures {

/// A point of the section, m, in section axes (y across, z up) about the centroid.
struct SectionPoint {
  double y = 0.0;
  double z = 0.0;
};

/// The properties of a cross-section, SI (m, m^2, m^4), about its centroid in section axes.
struct SectionProperties {
  std::string shape;            ///< "round_tube", "i_beam", ... (as the frame file names it)
  double area = 0.0;            ///< A in m^2, > 0
  double iy = 0.0;              ///< I_y = integral z^2 dA in m^4, > 0
  double iz = 0.0;              ///< I_z = integral y^2 dA in m^4, > 0
  double iyz = 0.0;             ///< I_yz = integral y z dA in m^4
  double i1 = 0.0;              ///< major principal second moment in m^4 (>= i2)
  double i2 = 0.0;              ///< minor principal second moment in m^4
  double principal_angle = 0.0; ///< alpha in rad from the y axis to the axis of i1 (about x), in (-pi/2, pi/2]
  double j = 0.0;               ///< torsion constant J in m^4, > 0 (T = G J dtheta/dx)
  double shear_area_y = 0.0;    ///< A_sy in m^2 (shear force along y), > 0
  double shear_area_z = 0.0;    ///< A_sz in m^2 (shear force along z), > 0
  double wy = 0.0;              ///< elastic section modulus I_y / |z|max in m^3
  double wz = 0.0;              ///< elastic section modulus I_z / |y|max in m^3
  double wt = 0.0;              ///< torsion modulus T / tau_max in m^3
  bool round = false;           ///< circular: bending stress from the resultant moment, sqrt(My^2 + Mz^2) / W
  std::vector<SectionPoint> fibres;  ///< extreme fibres (corners, flange tips) about the centroid, m
};

/// A wall segment of a thin-walled section: its mid-line from one point to the next, and its thickness.
struct ThinWall {
  SectionPoint from;  ///< m, any origin (the centroid is found)
  SectionPoint to;    ///< m
  double thickness = 0.0;  ///< t in m, in (0, a quarter of the total length of the walls]
};

/// Circular tube, outer diameter D, wall t: A = pi (D^2 - d^2) / 4, I = pi (D^4 - d^4) / 64, J = 2 I, d = D - 2t.
/// Shear area k A with Cowper's k at nu = 0.3, 6 (1 + nu)(1 + m^2)^2 / ((7 + 6 nu)(1 + m^2)^2 + (20 + 12 nu) m^2),
/// m = d / D (1/2 for a thin tube, 0.886 for a solid bar).
/// @param outer_diameter  D in m, (0, 10]
/// @param wall            t in m, (0, D/2]; t = D/2 is a solid bar
/// @throws chassis::InputError when a dimension is outside its range
SectionProperties RoundTube(double outer_diameter, double wall);

/// Solid circle of diameter D (RoundTube with t = D/2; shear area 9/10 A).
SectionProperties SolidRound(double diameter);

/// Rectangular hollow section, width b (along y), height h (along z), uniform wall t, square corners:
/// A, I from the outer less the inner rectangle; J by Bredt-Batho on the mid-line, 4 ((b-t)(h-t))^2 t /
/// (2 (b - t) + 2 (h - t)); shear areas 2 (h - 2t) t along z, 2 (b - 2t) t along y (the walls parallel to the
/// shear); torsion modulus 2 A_m t (tau = T / (2 A_m t)).
/// @throws chassis::InputError unless 0 < b, h <= 10 m and 0 < t < min(b, h) / 2
SectionProperties RectangularTube(double width, double height, double wall);

/// Square hollow section of side b: RectangularTube(b, b, t).
SectionProperties SquareTube(double side, double wall);

/// Solid rectangle b x h: A = b h, I_y = b h^3 / 12, I_z = h b^3 / 12; J = a c^3 (1/3 - 0.21 (c/a)(1 - c^4 /
/// (12 a^4))) with a >= c the longer and shorter sides (Roark Table 10.7 case 4, within 4 %); tau_max =
/// 3 T / (8 a' c'^2) (1 + 0.6095 r + 0.8865 r^2 - 1.8023 r^3 + 0.9100 r^4) with half sides a', c', r = c'/a'.
/// @throws chassis::InputError unless 0 < b, h <= 10 m
SectionProperties SolidRectangle(double width, double height);

/// I-beam (symmetric), overall height h, flange width b, web thickness t_w, flange thickness t_f: area and I from
/// the rectangles; J = (2 b t_f^3 + (h - 2 t_f) t_w^3) / 3 (Saint-Venant, open); A_sz = h t_w, A_sy = 5/3 b t_f.
/// @throws chassis::InputError unless 0 < t_w < b, 0 < 2 t_f < h, h, b <= 10 m
SectionProperties IBeam(double height, double flange_width, double web, double flange);

/// Channel (C), overall height h along z, flange width b along y (the web at y = 0 outside, flanges toward +y), web
/// t_w, flanges t_f: as IBeam but mono-symmetric (the centroid is off the web).
/// @throws chassis::InputError as IBeam
SectionProperties Channel(double height, double flange_width, double web, double flange);

/// Equal or unequal angle (L), leg b along y and leg h along z from the heel, thickness t: principal axes at an
/// angle (45 deg for an equal angle), J = (b + h - t) t^3 / 3; shear areas of each leg, l t.
/// @throws chassis::InputError unless 0 < t < min(b, h), b, h <= 10 m
SectionProperties Angle(double leg_y, double leg_z, double thickness);

/// A closed thin-walled section: the walls form one closed cell (the last wall ends where the first begins),
/// thin-line properties (each wall a thin strip of its length and thickness) and Bredt-Batho torsion
/// J = 4 A_m^2 / sum(l_i / t_i), torsion modulus 2 A_m t_min; shear areas sum(t l cos^2) of the walls' projections.
/// @throws chassis::InputError for fewer than 3 walls, a gap between walls, a zero enclosed area or a wall whose
///         thickness is not within (0, a quarter of the walls' total length]
SectionProperties ThinWalledClosed(const std::vector<ThinWall>& walls);

/// An open thin-walled section (any set of walls): thin-line properties and Saint-Venant torsion
/// J = sum(l t^3 / 3), torsion modulus J / t_max.
/// @throws chassis::InputError for no walls, a wall of zero length or a thickness outside (0, total length / 4]
SectionProperties ThinWalledOpen(const std::vector<ThinWall>& walls);

/// A section given by its properties (general): area, I_y, I_z, J, shear areas; extreme fibres at +/- half the
/// given depth and width (section moduli I / (depth / 2)).
/// @throws chassis::InputError when a value is not positive and finite (I_y, I_z <= A^2 * 10 is not checked)
SectionProperties GeneralSection(double area, double iy, double iz, double j, double shear_area_y,
                                 double shear_area_z, double depth_z, double width_y);

/// Mass per metre of a member, rho A in kg/m.
/// @throws chassis::InputError when the density is outside (0, 25000] kg/m^3
double MassPerMetre(const SectionProperties& section, double density);

}  // namespace chassis::structures

#include "chassis/suspension/front_view_2d.hpp"

#include <cmath>

#include "chassis/core/display.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"

namespace chassis::suspension {
namespace {

struct P {
  double y, z;
};
P Of(Point2 p) { return {p.a, p.z}; }
Point2 To(P p) { return {p.y, p.z}; }
P operator-(P a, P b) { return {a.y - b.y, a.z - b.z}; }
P operator+(P a, P b) { return {a.y + b.y, a.z + b.z}; }
P operator*(double s, P a) { return {s * a.y, s * a.z}; }
double Crs(P a, P b) { return a.y * b.z - a.z * b.y; }
double Len(P a) { return std::hypot(a.y, a.z); }
P Turn(P v, double t) {
  return {std::cos(t) * v.y - std::sin(t) * v.z, std::sin(t) * v.y + std::cos(t) * v.z};
}

}  // namespace

FrontViewCentres FrontViewRollCentre(const FrontViewLinkage& f) {
  const P li = Of(f.lower_inner), lo = Of(f.lower_outer), ui = Of(f.upper_inner), uo = Of(f.upper_outer);
  const P c = Of(f.contact_patch);
  const P dl = lo - li, du = uo - ui;
  if (Len(dl) < 1e-9 || Len(du) < 1e-9)
    throw InputError("front view: a wishbone has zero length in front view");
  FrontViewCentres out;
  const double den = Crs(dl, du);
  P direction;  // of the line from the contact patch towards the instant centre
  if (std::abs(den) < 1e-12 * Len(dl) * Len(du)) {
    direction = dl;  // parallel arms: the centre is at infinity along them
  } else {
    // li + t dl = ui + u du  ->  t = cross(ui - li, du) / cross(dl, du).
    const double t = Crs(ui - li, du) / den;
    const P ic = li + t * dl;
    out.instant_centre = To(ic);
    direction = ic - c;
  }
  if (std::abs(direction.y) < 1e-15) throw InputError("front view: the roll-centre line is vertical");
  out.roll_centre_height = direction.z * (0.0 - c.y) / direction.y;
  return out;
}

FrontViewLinkage MoveFrontView(const FrontViewLinkage& d, double angle) {
  const P li = Of(d.lower_inner), lo = Of(d.lower_outer), ui = Of(d.upper_inner), uo = Of(d.upper_outer);
  const P lo2 = li + Turn(lo - li, angle);
  const double ru = Len(uo - ui), rc = Len(uo - lo);
  // Circles about ui (radius ru) and lo2 (radius rc).
  const P between = lo2 - ui;
  const double dist = Len(between);
  const double along = (dist * dist + ru * ru - rc * rc) / (2.0 * dist);
  const double h2 = ru * ru - along * along;
  if (h2 < 0.0)
    throw SolverError("front view: the upright cannot close at a lower-arm rotation of " +
                      ShownText(angle, units::Dimension::kAngle, "deg") + "");
  const P ex = (1.0 / dist) * between, ey{-ex.z, ex.y};
  const P a = ui + along * ex + std::sqrt(h2) * ey, b = ui + along * ex - std::sqrt(h2) * ey;
  const P uo2 = Len(a - uo) < Len(b - uo) ? a : b;
  // The coupler's rotation carries the contact patch.
  const double turn =
      std::atan2(Crs(uo - lo, uo2 - lo2), (uo - lo).y * (uo2 - lo2).y + (uo - lo).z * (uo2 - lo2).z);
  FrontViewLinkage out = d;
  out.lower_outer = To(lo2);
  out.upper_outer = To(uo2);
  out.contact_patch = To(lo2 + Turn(Of(d.contact_patch) - lo, turn));
  return out;
}

double CouplerRotation(const FrontViewLinkage& from, const FrontViewLinkage& to) {
  const P a = Of(from.upper_outer) - Of(from.lower_outer), b = Of(to.upper_outer) - Of(to.lower_outer);
  return std::atan2(Crs(a, b), a.y * b.y + a.z * b.z);
}

}  // namespace chassis::suspension

#include "chassis/ride/vehicle_ride.hpp"

#include <cmath>

#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"
#include "chassis/suspension/suspension_analysis.hpp"

namespace chassis::ride {
namespace {

// The suspension damper referred to the wheel: wheel force MR F_d(MR v_w), so linear rates scale by MR^2 and the
// knee velocity by 1 / MR. Digressive and tabulated dampers become linear at their low-speed coefficient.
DamperCharacteristic AtTheWheel(const suspension::Damper& d, double mr, const std::string& key,
                                std::vector<std::string>& notes) {
  const double m2 = mr * mr;
  DamperCharacteristic c;
  switch (d.type) {
    case suspension::DamperType::kLinear:
      c = DamperCharacteristic{d.bump_coefficient * m2, d.rebound_coefficient * m2, 0.0, 0.0, 0.0, 0.0};
      break;
    case suspension::DamperType::kBilinear:
      c = DamperCharacteristic{d.bump_coefficient * m2, d.rebound_coefficient * m2, d.knee_velocity / mr,
                               d.knee_velocity / mr, d.bump_high * m2, d.rebound_high * m2};
      break;
    default: {
      const double low = suspension::LowSpeedCoefficient(d) * m2;
      c = LinearDamper(low);
      notes.push_back(key + ": the " + std::string(d.type == suspension::DamperType::kTable ? "tabulated" : "digressive") +
                      " damper is taken as linear at its low-speed rate, " + text::FormatNumber(low, 4) +
                      " N s/m at the wheel");
    }
  }
  return c;
}

FullCarAxle Axle(const suspension::AxleSuspension& s, const suspension::AxleRates& r, const std::string& name,
                 std::vector<std::string>& notes) {
  FullCarAxle a;
  const std::string key = "suspension." + name;
  if (!s.tyre_rate)
    throw InputError(key + ".tyre_rate is needed for the ride analysis (the tyre's vertical stiffness, e.g. "
                     "\"220 N/mm\"); add it to the vehicle file");
  a.tyre_rate = *s.tyre_rate;
  a.unsprung_mass = s.unsprung_mass;
  a.wheel_rate = r.wheel_rate;
  a.bar_roll_stiffness = r.bar_roll_stiffness;
  if (s.damper) {
    const double mr = r.damper_motion_ratio.value_or(1.0);
    a.damper = AtTheWheel(*s.damper, mr, key + ".damper", notes);
  } else {
    throw InputError(key + ".damper is needed for the ride analysis (an undamped car has an infinite response at "
                     "its natural frequencies); add a damper to the vehicle file");
  }
  if (s.bump_stop_gap && s.bump_stop_rate) {
    a.stops.bump_clearance = *s.bump_stop_gap;
    a.stops.bump_stiffness = *s.bump_stop_rate;
  }
  return a;
}

}  // namespace

VehicleRide FullCarFromVehicle(const mechanics::Vehicle& v, const suspension::SuspensionParameters& s,
                               const VehicleRideOptions& o) {
  VehicleRide r;
  const suspension::SuspensionResult analysis = suspension::AnalyseSuspension(v, s);
  r.car.front = Axle(s.front, analysis.front.rates, "front", r.notes);
  r.car.rear = Axle(s.rear, analysis.rear.rates, "rear", r.notes);
  const double L = v.dimensions.wheelbase, m = v.mass.total;
  const double muf = s.front.unsprung_mass, mur = s.rear.unsprung_mass;
  const double ms = m - 2.0 * (muf + mur);
  if (!(ms > 0.0))
    throw InputError("the four unsprung masses (" + text::FormatNumber(2.0 * (muf + mur)) +
                     " kg) leave no sprung mass of the vehicle's " + text::FormatNumber(m) + " kg");
  // Moments about the front axle: m a = M_s a_s + 2 m_ur L (the front wheels sit on the axle).
  const double a_s = (m * v.mass.cg_to_front_axle - 2.0 * mur * L) / ms;
  if (!(a_s > 0.0 && a_s < L))
    throw InputError("the sprung mass's centre of gravity falls outside the wheelbase (" + text::FormatNumber(a_s) +
                     " m behind the front axle): check mass.cg_to_front_axle and the unsprung masses");
  r.car.sprung_mass = ms;
  r.car.cg_to_front = a_s;
  r.car.cg_to_rear = L - a_s;
  r.car.track_front = v.dimensions.track_front;
  r.car.track_rear = v.dimensions.track_rear;
  if (o.pitch_inertia) {
    r.car.pitch_inertia = *o.pitch_inertia;
  } else {
    r.car.pitch_inertia = ms * a_s * (L - a_s);
    r.notes.push_back("pitch inertia estimated as M_s a b = " + text::FormatNumber(r.car.pitch_inertia, 4) +
                      " kg m^2 (dynamic index 1); give --pitch-inertia for the real value");
  }
  if (o.roll_inertia) {
    r.car.roll_inertia = *o.roll_inertia;
  } else {
    const double k = 0.42 * 0.5 * (v.dimensions.track_front + v.dimensions.track_rear);
    r.car.roll_inertia = ms * k * k;
    r.notes.push_back("roll inertia estimated as M_s (0.42 t)^2 = " + text::FormatNumber(r.car.roll_inertia, 4) +
                      " kg m^2; give --roll-inertia for the real value");
  }
  CheckFullCar(r.car);
  return r;
}

}  // namespace chassis::ride

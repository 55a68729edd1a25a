#include "chassis/steering/rack_and_pinion.hpp"

#include <cmath>
#include <string>

#include "chassis/core/constants.hpp"
#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"

namespace chassis::steering {
namespace {
void CheckPcd(double pcd) {
  if (!(pcd > 0.0) || !std::isfinite(pcd)) throw InputError("the pinion pitch circle diameter must be > 0");
}
}  // namespace

double PinionPitchDiameter(int teeth, double module) {
  if (teeth < 5 || teeth > 40)
    throw InputError("a pinion of " + std::to_string(teeth) + " teeth is outside [5, 40]");
  if (!(module > 0.0) || !(module <= 0.01))
    throw InputError("a pinion module of " + text::FormatNumber(module * 1000.0) +
                     " mm is outside (0, 10] mm");
  return teeth * module;
}

double RackGain(double pcd) {
  CheckPcd(pcd);
  return kPi * pcd;
}

double PinionRevolutions(double travel, double pcd) {
  CheckPcd(pcd);
  if (!(travel >= 0.0)) throw InputError("a rack travel must be >= 0");
  return travel / (kPi * pcd);
}

double PinionTorqueForRackForce(double rack_force, double pcd, double efficiency) {
  CheckPcd(pcd);
  if (!(efficiency > 0.0 && efficiency <= 1.0)) throw InputError("an efficiency must lie in (0, 1]");
  return rack_force * pcd / 2.0 / efficiency;
}

}  // namespace chassis::steering

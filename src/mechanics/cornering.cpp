#include "chassis/mechanics/cornering.hpp"

#include <cmath>

#include "chassis/core/constants.hpp"
#include "chassis/core/display.hpp"
#include "chassis/core/parameter_check.hpp"

namespace chassis::mechanics {
namespace {

using units::Dimension;

void Check(double mu, double bank, std::optional<double> radius, const LateralLoadTransferModel& model) {
  ParameterChecker c;
  c.InRange("friction", mu, Range::Positive(2.0), Dimension::kDimensionless, "");
  c.InRange("bank", bank, Range::Open(-kPi / 4.0, kPi / 4.0), Dimension::kAngle, "deg");
  if (radius) c.InRange("radius", *radius, Range::Positive(1e5), Dimension::kLength, "m");
  c.InRange("lateral transfer front share", model.front_share, Range::Closed(0.0, 1.0),
            Dimension::kDimensionless, "");
  c.InRange("lateral transfer moment factor", model.moment_factor, Range::Closed(1.0, 3.0),
            Dimension::kDimensionless, "");
  c.ThrowIfAny();
}

// a_y / g at which an axle's inner wheel lifts on the level: its half load m g (static share) / 2 equals the
// moment share F_y h s_i k_M over its track, F_y = m a_y (moment_share here is s_i k_M).
std::optional<double> InnerLift(double static_share, double track, double h, double moment_share,
                                double bank) {
  if (moment_share <= 0.0) return std::nullopt;  // this axle reacts none of the moment: its wheels never lift
  return BankedLimit(static_share * track / (2.0 * h * moment_share), bank);
}

}  // namespace

LateralLoadTransferModel RigidBodyLateralTransfer(const Vehicle& v) {
  return {CgToRearAxle(v) / v.dimensions.wheelbase, "rigid body: each axle by its static load, b / L"};
}

double CentripetalAcceleration(double speed, double radius) { return speed * speed / radius; }

double SteadyCorneringSpeed(double lateral_acceleration, double radius) {
  return std::sqrt(std::abs(lateral_acceleration) * radius);
}

std::optional<double> BankedLimit(double level_limit, double bank) {
  const double t = std::tan(bank);
  const double denominator = 1.0 - level_limit * t;
  if (denominator <= 0.0) return std::nullopt;
  return (level_limit + t) / denominator;
}

CorneringLimits SteadyCorneringLimits(const Vehicle& v, double mu, double bank, std::optional<double> radius,
                                      const std::optional<LateralLoadTransferModel>& model_in,
                                      Explanation* explain) {
  const LateralLoadTransferModel model = model_in ? *model_in : RigidBodyLateralTransfer(v);
  Check(mu, bank, radius, model);
  const double L = v.dimensions.wheelbase, a = v.mass.cg_to_front_axle, b = CgToRearAxle(v);
  const double h = v.mass.cg_height, t_f = v.dimensions.track_front, t_r = v.dimensions.track_rear;
  CorneringLimits r;
  r.effective_track = (b * t_f + a * t_r) / L;
  r.level_rollover_threshold = r.effective_track / (2.0 * h);
  r.rollover_threshold = BankedLimit(r.level_rollover_threshold, bank);
  r.sliding_limit = BankedLimit(mu, bank);
  r.front_inner_lift = InnerLift(b / L, t_f, h, model.front_share * model.moment_factor, bank);
  r.rear_inner_lift = InnerLift(a / L, t_r, h, (1.0 - model.front_share) * model.moment_factor, bank);
  const double inf = 1e300;
  r.first_limit =
      r.sliding_limit.value_or(inf) <= r.rollover_threshold.value_or(inf) ? "sliding" : "rollover";
  r.radius = radius;
  if (radius) {
    const double g = kStandardGravity;
    if (r.sliding_limit) r.sliding_speed = std::sqrt(*radius * g * *r.sliding_limit);
    if (r.rollover_threshold) r.rollover_speed = std::sqrt(*radius * g * *r.rollover_threshold);
  }

  if (explain) {
    explain->Add({"Load-weighted track",
                  "",
                  "t = (b t_f + a t_r) / L",
                  {{"b", b, "m"}, {"t_f", t_f, "m"}, {"a", a, "m"}, {"t_r", t_r, "m"}, {"L", L, "m"}},
                  {"t", r.effective_track, "m"},
                  ""});
    explain->Add({"Rollover threshold, level road",
                  "book section 1.6.1",
                  "m a_y h = m g t / 2  =>  a_y / g = t / (2 h)",
                  {{"t", r.effective_track, "m"}, {"h", h, "m"}},
                  {"a_y/g", r.level_rollover_threshold, ""},
                  "the inner wheels lift (rigid body)"});
    explain->Add({"Sliding limit, level road",
                  "book section 1.6.1 with Eq. 1.10",
                  "m a_y = mu m g  =>  a_y / g = mu",
                  {{"mu", mu, ""}},
                  {"a_y/g", mu, ""},
                  ""});
    if (bank != 0.0) {
      explain->Add(
          {"Rollover threshold on the bank",
           "book section 1.6.1, banked road",
           "a_y / g = (t/2h + tan(beta)) / (1 - (t/2h) tan(beta))",
           {{"t/2h", r.level_rollover_threshold, ""}, Shown("beta", bank, units::Dimension::kAngle, "deg")},
           {"a_y/g", r.rollover_threshold.value_or(0.0), ""},
           r.rollover_threshold ? "" : "no finite lateral acceleration tips the car on this bank"});
      explain->Add({"Sliding limit on the bank",
                    "book section 1.6.1, banked road",
                    "a_y / g = (mu + tan(beta)) / (1 - mu tan(beta))",
                    {{"mu", mu, ""}, Shown("beta", bank, units::Dimension::kAngle, "deg")},
                    {"a_y/g", r.sliding_limit.value_or(0.0), ""},
                    r.sliding_limit ? "" : "no finite lateral acceleration slides the car on this bank"});
    }
    if (radius && r.sliding_speed)
      explain->Add({"Speed at the sliding limit on the radius",
                    "book section 1.6.1",
                    "v = sqrt(R g a_y/g)",
                    {{"R", *radius, "m"}, {"a_y/g", *r.sliding_limit, ""}},
                    Shown("v", *r.sliding_speed, units::Dimension::kSpeed, "km/h"),
                    ""});
    if (radius && r.rollover_speed)
      explain->Add({"Speed at the rollover threshold on the radius",
                    "book section 1.6.1",
                    "v = sqrt(R g a_y/g)",
                    {{"R", *radius, "m"}, {"a_y/g", *r.rollover_threshold, ""}},
                    Shown("v", *r.rollover_speed, units::Dimension::kSpeed, "km/h"),
                    ""});
  }
  return r;
}

}  // namespace chassis::mechanics

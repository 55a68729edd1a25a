#include "chassis/suspension/cornering_transfer.hpp"

#include <algorithm>
#include <cmath>

#include "chassis/core/error.hpp"
#include "chassis/core/text.hpp"

namespace chassis::suspension {

mechanics::LateralLoadTransferModel CorneringTransferModel(const mechanics::Vehicle& v,
                                                           const LateralLoadTransfer& lt) {
  if (!(lt.lateral_acceleration > 0.0))
    throw InputError("the suspension's lateral load transfer must be evaluated at a lateral acceleration above 0 "
                     "to give the cornering analysis its front share");
  const double moment_f = lt.front.total * v.dimensions.track_front;
  const double moment_r = lt.rear.total * v.dimensions.track_rear;
  const double rigid = v.mass.total * lt.lateral_acceleration * v.mass.cg_height;
  mechanics::LateralLoadTransferModel m;
  m.front_share = std::clamp(moment_f / (moment_f + moment_r), 0.0, 1.0);
  // Exactly 1 without the roll CG shift; max() only absorbs rounding below 1.
  m.moment_factor = std::max(1.0, (moment_f + moment_r) / rigid);
  m.source = "suspension (book Sect. 3.8): elastic, geometric and unsprung parts; roll stiffness front share " +
             text::FormatNumber(lt.front.roll_stiffness_share, 3) + ", moment factor " +
             text::FormatNumber(m.moment_factor, 4);
  return m;
}

}  // namespace chassis::suspension

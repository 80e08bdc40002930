#include "model/rail_position.h"

#include <algorithm>
#include <cmath>

namespace railsim::model {

RailPosition rail_position(const TrackIrregularity& irregularity, double s, double v0,
                           double rail_spacing, double r0) {
  const IrregularityPoint p = irregularity.at(s);
  RailPosition r;
  r.roll = std::asin(std::clamp(p.value.cross_level / rail_spacing, -1.0, 1.0));
  const double cos_roll = std::cos(r.roll);
  r.roll_rate = v0 * p.slope.cross_level / (rail_spacing * cos_roll);  // dφ/ds = c′/(2a cos φ)
  r.sway_rate = r0 * cos_roll * r.roll_rate;
  r.y = p.value.alignment + r0 * std::sin(r.roll);
  r.y_rate = v0 * p.slope.alignment + r.sway_rate;
  r.z = p.value.level;
  r.z_rate = v0 * p.slope.level;
  r.gauge = p.value.gauge;
  r.gauge_rate = v0 * p.slope.gauge;
  return r;
}

}  // namespace railsim::model

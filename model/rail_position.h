// The rails under a wheelset on an irregular track (model/track_irregularity.h): where the
// irregularity puts the rail pair in the design track's frame at the wheelset (y right, z down,
// roll about x, + right side down), as the wheelset's held coordinates and its contact need it.
//
//   φ   = asin(cross_level / 2a)        roll of the rail pair: cross_level is the height of the
//                                       left rail over the right, so φ > 0 (right rail low) for
//                                       cross_level > 0; 2a the track's rail spacing of the
//                                       cant angle (11), so that a constant cross level c turns
//                                       the rails as the cant U = c does
//   y_c = alignment + r0 sin φ          lateral position of a wheelset centred on the rails: the
//                                       pair turns about the track centre line at rail level,
//                                       and the wheelset centre is r0 above it
//   z_c = level                         vertical position (+ down)
//
//   g   = gauge                         widening of the gauge [m]: each rail moves by g/2 away
//                                       from the track centre line, so y_c (the mean of the
//                                       rails) stays where the alignment puts it, and the contact
//                                       is read at g (contact/gauge_geometry_tables.h)
//
// and their rates v0·d/ds along the track.
#pragma once

#include "model/track_irregularity.h"

namespace railsim::model {

struct RailPosition {
  double y = 0.0, y_rate = 0.0;        ///< y_c [m] and its rate [m/s]
  double z = 0.0, z_rate = 0.0;        ///< z_c = level [m], + down, and its rate [m/s]
  double roll = 0.0, roll_rate = 0.0;  ///< φ [rad], φ̇ [rad/s]
  double sway_rate = 0.0;  ///< r0 cos φ · φ̇, the part of ẏ_c the roll gives [m/s]
  double gauge = 0.0, gauge_rate = 0.0;  ///< g [m], + wider, and its rate [m/s]
};

/// The rails at distance s [m] for a vehicle at speed v0 [m/s]; rail_spacing 2a [m], r0 the
/// wheelset centre's height over the rails [m].
RailPosition rail_position(const TrackIrregularity& irregularity, double s, double v0,
                           double rail_spacing, double r0);

}  // namespace railsim::model

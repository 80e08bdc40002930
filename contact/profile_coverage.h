// Whether a wheel and a rail profile span the contact range of a wheelset on its track: a
// profile cut short (a truncated file) would otherwise give a contact at its end, or none, and
// a complete-looking run with wrong forces.
//
// The ranges needed follow from the track geometry (contact_geometry.h), each in its file's
// lateral axis (the rail turned to its inclination on the track):
// - rail: the head from its gauge corner to its field side, i.e. from the depth of the wheel's
//   flange (the flange tip's height above the taping line) below the rail top on the gauge
//   side, where the flange bears, to gauge_depth below the top on the field side (the gauge
//   point's depth, mirrored);
// - wheel: from beyond the flange tip (the highest point between the taping line and the
//   flange back, with profile on both sides of it) to the outer tread, the wheel point above
//   the rail's field-side point with the wheelset centred. With the taping line at wheel
//   lateral 0, the wheel's taping line at w = flange_back/2 + taping_line_offset from the
//   wheelset centre and the rail's gauge point g at gauge/2 from the track centre:
//     u_outer = w − (gauge/2 − g) − v_field.
// Both profiles also need the taping line and the gauge point. The rule does not depend on the
// table's width: the tread contact of a shifted wheelset stays well inside it (for the bundled
// S1002 / UIC60 pair the wheel contacts of a ±20 mm table lie in [−29, 52] mm, the outer tread
// point at −39 mm; tests/contact_geometry/profile_coverage_test.cpp).
#pragma once

#include "contact/contact_geometry.h"
#include "contact/profile.h"

namespace railsim::contact {

/// A lateral range in a profile file's axis [m].
struct LateralRange {
  double from = 0.0, to = 0.0;
};

struct ProfileCoverage {
  LateralRange wheel_needed, rail_needed;
};

/// The ranges needed (see above). Throws std::invalid_argument naming the file when a profile
/// lacks the taping line, the flange tip, the gauge point or the flange depth.
ProfileCoverage needed_profile_ranges(const Profile& wheel, const Profile& rail,
                                      const WheelsetTrackGeometry& geometry);

/// Throws std::invalid_argument naming the file, the range it covers and the range needed
/// when either profile does not span the contact range.
void check_profile_coverage(const Profile& wheel, const Profile& rail,
                            const WheelsetTrackGeometry& geometry);

/// Whether the flanges fit between the rails, for a gauge that need not be the nominal one: each
/// wheel's flange face at gauge_depth above its taping line (where it meets the rail's gauge
/// point, gauge_depth below the rail top) must lie within gauge/2 of the wheelset centre when
/// it is centred. Throws std::invalid_argument naming the wheel file and the clearance
/// gauge/2 − (flange_back/2 + taping_line_offset − u_face) [m] otherwise, or when the flange
/// does not rise gauge_depth above the taping line.
void check_flanges_fit(const Profile& wheel, const WheelsetTrackGeometry& geometry);

}  // namespace railsim::contact

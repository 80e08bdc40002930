// The contact geometry regularised across contact-point jumps (`contact.jump_smoothing`).
//
// A rigid wheel on a rigid rail touches at one point. Where the gap between the profiles has two
// minima of equal depth (two-point contact), that point jumps across the profile as the
// wheelset's shift y passes: on S1002/UIC60 at 1:40 it moves 5–11 mm on the wheel within one
// 0.1 mm step of y, near |y| ≈ 0.3 mm on the tread and at the flange root. Every geometry
// function (rolling radius, contact angle, curvatures, hence the spin creepage and the patch)
// then changes within that step. An elastic contact does not jump: while the gap at the second
// point is below the normal approach both points carry load, over a range of shifts of the order
// of the approach divided by the jump in contact slope.
//
// The regularisation here stands for that: within reach of each jump the geometry functions are
// replaced by their Gaussian average over y (standard deviation `width`, truncated at 3 width),
// blended into the rigid table by a quintic smoothstep from 1 to 4 width away from the jump. More
// than 4 width + dy away from every jump the table is unchanged, and so is a table without
// jumps (a cone). It changes the model, not only its numerics: it is off by default
// (benchmarks/README.md, "Contact-point jumps", measures what it changes and what it saves).
#pragma once

#include "contact/contact_geometry.h"

namespace railsim::contact {

/// Largest width accepted [m]: beyond it the average would reach across the flange contact.
inline constexpr double kMaxJumpSmoothing = 0.002;

/// `table` regularised across its jumps (see above) with the Gaussian's standard deviation
/// `width` [m]; width 0 returns the table as it is. Throws std::invalid_argument for a width
/// outside [0, kMaxJumpSmoothing] or not finite.
ContactGeometryTable regularise_jumps(const ContactGeometryTable& table, double width);

}  // namespace railsim::contact

// Profile coverage of the wheelset's contacts (see profile_coverage.h).
#include "contact/profile_coverage.h"

#include <cmath>
#include <cstddef>
#include <sstream>
#include <stdexcept>
#include <string>

#include "contact/contact_search.h"

namespace railsim::contact {
namespace {

std::string mm(double metres) {
  std::ostringstream out;
  out.precision(4);
  out << metres * 1e3;
  return out.str();
}

std::string range_text(double from, double to) { return "[" + mm(from) + ", " + mm(to) + "] mm"; }

// Index of the highest point of the rail (smallest depth: the rail's vertical points down).
std::size_t top_index(const std::vector<double>& z) {
  std::size_t top = 0;
  for (std::size_t i = 1; i < z.size(); ++i) {
    if (z[i] < z[top]) top = i;
  }
  return top;
}

// Lateral position, walking from point `start` in direction `step` (±1), where the depth first
// reaches `depth` (linear between points); false when the profile ends before.
bool lateral_at_depth(const Profile& p, std::size_t start, int step, double depth, double& out) {
  const auto& y = p.lateral_points();
  const auto& z = p.vertical_points();
  for (std::size_t i = start; step > 0 ? i + 1 < y.size() : i > 0;) {
    const std::size_t next = step > 0 ? i + 1 : i - 1;
    if (z[next] >= depth) {
      out = y[i] + (y[next] - y[i]) * (depth - z[i]) / (z[next] - z[i]);
      return true;
    }
    i = next;
  }
  return false;
}

[[noreturn]] void refuse(const Profile& p, const std::string& what, const std::string& needed) {
  throw std::invalid_argument(p.origin() + ": the " + what + " profile covers lateral " +
                              range_text(p.lateral_min(), p.lateral_max()) + "; " + needed);
}

// Highest point of the flange (the wheel's vertical is the radius increase): between the taping
// line (0) and the flange back, with profile beyond it.
double flange_tip(const Profile& wheel, const WheelsetTrackGeometry& g) {
  const auto& u = wheel.lateral_points();
  const auto& z = wheel.vertical_points();
  std::size_t tip = u.size();
  for (std::size_t i = 0; i < u.size(); ++i) {
    if (u[i] < 0.0 || u[i] > g.taping_line_offset) continue;
    if (tip == u.size() || z[i] > z[tip]) tip = i;
  }
  if (tip == u.size() || tip + 1 >= u.size()) {
    refuse(wheel, "wheel",
           "it must extend beyond the flange tip (the highest point between the taping line at "
           "0 and the flange back at " +
               mm(g.taping_line_offset) + " mm)");
  }
  return u[tip];
}

}  // namespace

ProfileCoverage needed_profile_ranges(const Profile& wheel, const Profile& rail_file,
                                      const WheelsetTrackGeometry& g) {
  if (!(wheel.lateral_min() <= 0.0 && wheel.lateral_max() >= 0.0)) {
    refuse(wheel, "wheel", "it must contain the taping line (lateral 0)");
  }
  const double tip = flange_tip(wheel, g);
  const double flange_height = wheel.height(tip) - wheel.height(0.0);
  const double turn = std::atan(g.rail_inclination) - std::atan(g.rail_profile_inclination);
  const Profile rail = turn != 0.0 ? incline_rail(rail_file, turn) : rail_file;
  const std::size_t top = top_index(rail.vertical_points());
  const double top_depth = rail.vertical_points()[top];
  double gauge_point = 0.0, field_point = 0.0, flange_point = 0.0;
  if (!lateral_at_depth(rail, top, -1, top_depth + g.gauge_depth, gauge_point)) {
    refuse(rail, "rail",
           "it must reach " + mm(g.gauge_depth) +
               " mm below its top on the gauge side (the gauge point)");
  }
  if (!lateral_at_depth(rail, top, -1, top_depth + flange_height, flange_point)) {
    refuse(rail, "rail",
           "it must reach the flange height of " + wheel.origin() + " (" + mm(flange_height) +
               " mm) below its top on the gauge side, where the flange bears");
  }
  if (!lateral_at_depth(rail, top, +1, top_depth + g.gauge_depth, field_point)) {
    refuse(rail, "rail",
           "needed from " + mm(flange_point) + " mm (the flange height " + mm(flange_height) +
               " mm below its top, gauge side) to " + mm(g.gauge_depth) +
               " mm below its top on the field side, which it does not reach");
  }
  const double wheel_offset = 0.5 * g.flange_back + g.taping_line_offset;
  const double rail_offset = 0.5 * g.gauge - gauge_point;
  ProfileCoverage c;
  c.rail_needed = {flange_point, field_point};
  c.wheel_needed = {wheel_offset - rail_offset - field_point, tip};
  return c;
}

void check_profile_coverage(const Profile& wheel, const Profile& rail,
                            const WheelsetTrackGeometry& g) {
  const ProfileCoverage c = needed_profile_ranges(wheel, rail, g);
  if (wheel.lateral_min() > c.wheel_needed.from) {
    refuse(wheel, "wheel",
           "needed " + range_text(c.wheel_needed.from, c.wheel_needed.to) +
               ": from the outer tread (the point above the rail's field side, " +
               mm(g.gauge_depth) +
               " mm below its top, with the wheelset centred) to the flange tip");
  }
}

void check_flanges_fit(const Profile& wheel, const WheelsetTrackGeometry& g) {
  const double tip = flange_tip(wheel, g);
  const double base = wheel.height(0.0);
  const auto risen = [&](double u) { return wheel.height(u) - base >= g.gauge_depth; };
  if (!risen(tip)) {
    refuse(wheel, "wheel",
           "its flange must rise " + mm(g.gauge_depth) + " mm above the taping line");
  }
  // The first point from the taping line toward the flange tip that has risen gauge_depth.
  double a = 0.0, b = tip;
  for (double u = 0.0; u < tip; u += 1e-4) {
    if (risen(u)) {
      b = u;
      break;
    }
    a = u;
  }
  for (int i = 0; i < 60; ++i) {
    const double m = 0.5 * (a + b);
    (risen(m) ? b : a) = m;
  }
  const double clearance = 0.5 * g.gauge - (0.5 * g.flange_back + g.taping_line_offset - b);
  if (!(clearance > 0.0)) {
    throw std::invalid_argument(
        wheel.origin() + ": the flanges do not fit between the rails at gauge " + mm(g.gauge) +
        " mm: the flange face " + mm(g.gauge_depth) + " mm above the taping line is " +
        mm(-clearance) + " mm beyond the rail's gauge point");
  }
}

}  // namespace railsim::contact

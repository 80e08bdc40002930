// Two-point contact search of a rigid wheelset with two identical wheels on two rails, at a
// given lateral shift y and yaw angle ψ: the contact point on each wheel as the point of least
// vertical gap to the rail, with the roll and vertical position that make both least gaps
// vanish together.
//
// Frames (AUDIT.md §0): track x forward, y right, z down. Wheelset roll φ positive right side
// down (about +x), yaw ψ positive nose right (about +z); orientation Rz(ψ)·Rx(φ).
// Wheel file: lateral u from the taping line, positive toward the flange (u = −S of S1002;
// flange back at u = taping_line_offset), vertical = radius increase (rolling radius
// r = nominal_radius + z(u)); the right wheel is the file, the left its mirror image.
// Rail file: lateral v positive toward the field side, vertical down (the MBench convention);
// the right rail is the file, the left its mirror image; gauge is measured gauge_depth below
// the rail's highest point, on the gauge side.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

#include "contact/contact_geometry.h"
#include "contact/profile.h"

namespace railsim::contact {

/// A profile sampled on a uniform grid with heights and slopes, evaluated by cubic Hermite
/// interpolation (O(1), no allocation).
class HermiteGrid {
 public:
  HermiteGrid() = default;
  HermiteGrid(const Profile& profile, double step);
  bool inside(double x) const { return x >= x0_ && x <= x_end_; }
  double value(double x) const {
    const double p = (x - x0_) * inverse_h_;
    const auto i = std::min(static_cast<std::size_t>(p), last_);
    const double t = p - static_cast<double>(i);
    const double t2 = t * t, t3 = t2 * t;
    return (2 * t3 - 3 * t2 + 1) * f_[i] + (t3 - 2 * t2 + t) * h_ * df_[i] +
           (-2 * t3 + 3 * t2) * f_[i + 1] + (t3 - t2) * h_ * df_[i + 1];
  }
  double slope(double x) const;
  double x_min() const { return x0_; }
  double x_max() const { return x_end_; }

 private:
  double x0_ = 0.0, x_end_ = 0.0, h_ = 1.0, inverse_h_ = 1.0;
  std::size_t last_ = 0;  // index of the last interval
  std::vector<double> f_, df_;
};

class WheelsetContactSearch {
 public:
  WheelsetContactSearch(const Profile& wheel, const Profile& rail,
                        const WheelsetTrackGeometry& geometry);

  /// Scan samples of the lowest local minima of one wheel's gap (count 0: none known).
  struct Minima {
    long sample[2] = {0, 0};
    int count = 0;
  };
  /// What one solve hands to the next at a nearby shift: each wheel's gap minima.
  struct Warm {
    Minima left, right;
  };

  /// The contact at shift y [m] and yaw ψ [rad]; roll_guess [rad] seeds the roll iteration.
  /// lift is measured from the centred wheelset (y = 0, ψ = 0). Throws std::runtime_error when
  /// a wheel finds no rail under it.
  ///
  /// Each wheel's least gap is found by a scan along the wheel at a fixed step for the two
  /// lowest local minima, refined by golden section. Inside the roll iteration only a window
  /// of samples around the known minima (from `warm`, the previous solve at a nearby shift, or
  /// else a scan of the whole wheel) is rescanned; at the final roll the whole wheel is scanned
  /// and, where it finds another minimum lowest, the iteration runs again from there. The
  /// result is that of solve_exhaustive() to round-off (tested). `warm` (optional) is updated.
  GeometryPoint solve(double y, double yaw = 0.0, double roll_guess = 0.0,
                      Warm* warm = nullptr) const;
  /// The same, scanning the whole wheel at every roll (the slow reference of the tests).
  GeometryPoint solve_exhaustive(double y, double yaw = 0.0, double roll_guess = 0.0) const;

  /// Lateral position of the rail file's origin from the track centre line [m].
  double rail_offset() const { return rail_offset_; }
  /// Height of the centred wheelset's centre (y = 0, ψ = 0) over a datum fixed to the rails'
  /// height [m, up]; GeometryPoint::lift is measured from it. A wider gauge lowers it.
  double centred_height() const { return -centred_z_; }
  const Profile& rail() const { return rail_; }

 private:
  struct Least {
    double gap, u, theta;
  };
  /// Wheel side, shift and the trigonometry of roll and yaw, computed once per least gap.
  struct Pose {
    double sign, y, cr, sr, cy, sy;
    bool yawed;
  };
  static Pose pose(double sign, double y, double roll, double yaw);
  double roll_root(double y, double yaw, double roll_guess, double half_width, Least& left,
                   Least& right, Warm& minima, bool track) const;
  GeometryPoint point(double y, double yaw, double roll, const Least& left,
                      const Least& right) const;
  Least least_gap(const Pose& p, Minima& minima, bool track) const;
  bool scan(const Pose& p, long first, long last, Least best[2], long best_sample[2]) const;
  Least refine(const Pose& p, const Least& candidate) const;
  double gap_slope(const Pose& p, double u) const;
  double gap_at(const Pose& p, long sample, double& theta) const;
  double unyawed_gap_at(const Pose& p, long sample) const;
  double gap_at(const Pose& p, double u, double r, double& theta) const;
  double vertical_position(double y, double roll, double yaw, Least& left, Least& right,
                           Warm& minima, bool track) const;
  WheelContact contact(double sign, double y, double roll, double yaw, const Least& l) const;

  Profile wheel_, rail_;
  WheelsetTrackGeometry geometry_;
  HermiteGrid wheel_grid_, rail_grid_;
  double wheel_offset_ = 0.0;            // taping line from the wheelset centre [m]
  double rail_offset_ = 0.0;             // rail file origin from the track centre [m]
  double scan_step_ = 0.0;               // scan step along the wheel [m]
  long scan_last_ = 0;                   // index of the last scan sample
  std::vector<double> scan_u_, scan_r_;  // scan samples: wheel lateral u, rolling radius r [m]
  double centred_z_ = 0.0;               // wheelset centre height at y = 0, ψ = 0 [m, down]
};

/// The rail profile turned by `angle` [rad], head top toward the track centre (gauge side,
/// lateral < 0, moves down), as needed for a rail inclination.
Profile incline_rail(const Profile& rail, double angle);

}  // namespace railsim::contact

// Track alignment (paper §6.3). Each segment is a ramp of curvature and cant between its start
// and end values, with the shape function h(ξ), ξ = (s − s_start)/L ∈ [0, 1]:
//
//   straight, arc:  h = 0 (constant values, start = end)
//   clothoid:       h = ξ                       (C continuous, C′ jumps at the ends)
//   Bloss:          h = 3ξ² − 2ξ³               (C and C′ continuous, C″ jumps at the ends)
//
//   C(s) = C₀ + ΔC·h(ξ),  C′ = ΔC·h′(ξ)/L,  C″ = ΔC·h″(ξ)/L², and the same for the cant U.
//
// The cant is interpolated with its sign (that of the arc it belongs to), so that a transition
// between a right and a left arc ramps the cant through zero; U = |signed cant| and the cant
// angle carries that sign: sin α_R = U_signed/(2a) (AUDIT (11)).
#include "model/track.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace railsim::model {
namespace {

struct Shape {
  double h = 0.0, dh = 0.0, d2h = 0.0;  ///< h(ξ), dh/dξ, d²h/dξ²
};

Shape shape_at(const TrackSegment& segment, double xi) {
  if (segment.type != SegmentType::kTransition) return {};
  if (segment.shape == TransitionShape::kClothoid) return {xi, 1.0, 0.0};
  return {xi * xi * (3.0 - 2.0 * xi), 6.0 * xi * (1.0 - xi), 6.0 - 12.0 * xi};  // Bloss
}

double sign_of(double x) { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }

[[noreturn]] void refuse(std::size_t index, const std::string& what) {
  std::ostringstream msg;
  msg << "track segment " << index << ": " << what;
  throw std::invalid_argument(msg.str());
}

}  // namespace

Track::Track(std::vector<TrackSegment> segments, double rail_spacing_2a)
    : segments_(std::move(segments)), rail_spacing_(rail_spacing_2a) {
  if (!(std::isfinite(rail_spacing_) && rail_spacing_ > 0.0)) {
    throw std::invalid_argument("track: rail spacing 2a must be a finite number > 0 [m]");
  }
  const std::size_t n = segments_.size();
  starts_.resize(n);
  start_curvature_.assign(n, 0.0);
  start_cant_.assign(n, 0.0);
  end_curvature_.assign(n, 0.0);
  end_cant_.assign(n, 0.0);
  double s = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const TrackSegment& seg = segments_[i];
    if (!(std::isfinite(seg.length) && seg.length > 0.0)) refuse(i, "length must be > 0 [m]");
    if (seg.type == SegmentType::kArc) {
      if (!(std::isfinite(seg.curvature) && seg.curvature != 0.0)) {
        refuse(i, "an arc needs a finite curvature != 0 [1/m]");
      }
      if (!(std::isfinite(seg.cant) && seg.cant >= 0.0 && seg.cant < rail_spacing_)) {
        refuse(i, "cant must be in [0, 2a) [m]");
      }
      start_curvature_[i] = end_curvature_[i] = seg.curvature;
      start_cant_[i] = end_cant_[i] = sign_of(seg.curvature) * seg.cant;
    }
    if (seg.type == SegmentType::kTransition && i + 1 < n &&
        segments_[i + 1].type == SegmentType::kTransition) {
      refuse(i, "a transition must be followed by a straight or an arc, not a transition");
    }
    starts_[i] = s;
    s += seg.length;
  }
  length_ = s;
  // Transitions join their neighbours' values.
  for (std::size_t i = 0; i < n; ++i) {
    if (segments_[i].type != SegmentType::kTransition) continue;
    start_curvature_[i] = i > 0 ? end_curvature_[i - 1] : 0.0;
    start_cant_[i] = i > 0 ? end_cant_[i - 1] : 0.0;
    end_curvature_[i] = i + 1 < n ? start_curvature_[i + 1] : 0.0;
    end_cant_[i] = i + 1 < n ? start_cant_[i + 1] : 0.0;
  }
}

TrackPoint Track::at(double s) const {
  TrackPoint p;
  if (segments_.empty() || !(s >= 0.0)) return p;  // before the start: straight
  std::size_t i = 0;
  double xi = 0.0;
  bool past_end = false;
  if (s >= length_) {
    i = segments_.size() - 1;
    xi = 1.0;
    past_end = true;
  } else {
    // Last segment starting at or before s: O(log n), no allocation.
    i = static_cast<std::size_t>(std::upper_bound(starts_.begin(), starts_.end(), s) -
                                 starts_.begin()) -
        1;
    xi = std::clamp((s - starts_[i]) / segments_[i].length, 0.0, 1.0);
  }
  const TrackSegment& seg = segments_[i];
  const double L = seg.length;
  const double dC = end_curvature_[i] - start_curvature_[i];
  const double dU = end_cant_[i] - start_cant_[i];
  const Shape h = past_end ? Shape{1.0, 0.0, 0.0} : shape_at(seg, xi);
  p.curvature = start_curvature_[i] + dC * h.h;
  p.dcurvature = dC * h.dh / L;
  p.d2curvature = dC * h.d2h / (L * L);
  const double U_signed = start_cant_[i] + dU * h.h;
  // Sign of the cant; at a zero of U (a ramp's end, a reverse curve's middle) that of the side
  // the ramp is on, so that U′, U″ are the one-sided derivatives inside the ramp.
  const double sign = U_signed != 0.0       ? sign_of(U_signed)
                      : end_cant_[i] != 0.0 ? sign_of(end_cant_[i])
                                            : sign_of(start_cant_[i]);
  p.cant = std::abs(U_signed);
  p.dcant = sign * dU * h.dh / L;
  p.d2cant = sign * dU * h.d2h / (L * L);
  p.cant_angle =
      std::asin(std::clamp(U_signed / rail_spacing_, -1.0, 1.0));  // (11): sin α_R = U/(2a)
  p.cant_angle_slope = dU * h.dh / L / (rail_spacing_ * std::cos(p.cant_angle));
  return p;
}

}  // namespace railsim::model

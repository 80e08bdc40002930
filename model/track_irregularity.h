// The track's irregularities (EN 13848): the deviations of the two rails from the design track,
// as four components against the distance s along the design centre line, in the
// track-following frame of the bodies' coordinates (y to the right, z down). With y_i, z_i the
// lateral and vertical deviation of rail i (l, r) from its design position:
//
//   alignment   = (y_l + y_r)/2   lateral position of the track centre [m], + to the right
//   level       = (z_l + z_r)/2   vertical position of the track centre [m], + down (a dip)
//   cross_level = z_r − z_l       height of the left rail over the right one [m]
//   gauge       = y_r − y_l       widening of the gauge [m], + wider
//
// Held as samples on a uniform grid in s, interpolated by a natural cubic spline (C2), so that
// the rails' velocities v0·d(·)/ds and their rates are continuous: a kink in the rails' velocity
// at every sample would cost an adaptive integrator a small step there (the bundled irregular
// 3 km case takes a third fewer steps than with a C1 interpolation). Beyond the sampled range
// the end values are held.
#pragma once

#include <array>
#include <utility>
#include <vector>

namespace railsim::model {

/// The four components at one s [m].
struct IrregularitySample {
  double alignment = 0.0, level = 0.0, cross_level = 0.0, gauge = 0.0;
};

/// The components by index, in the order of IrregularitySample.
enum class IrregularityComponent { kAlignment = 0, kLevel = 1, kCrossLevel = 2, kGauge = 3 };
inline constexpr int kIrregularityComponents = 4;
inline constexpr std::array<const char*, kIrregularityComponents> kIrregularityComponentNames = {
    "alignment", "level", "cross_level", "gauge"};

/// Component c of a sample (c: an IrregularityComponent or its index).
inline double& component(IrregularitySample& p, int c) {
  return c == 0 ? p.alignment : c == 1 ? p.level : c == 2 ? p.cross_level : p.gauge;
}
inline double component(const IrregularitySample& p, int c) {
  return c == 0 ? p.alignment : c == 1 ? p.level : c == 2 ? p.cross_level : p.gauge;
}
inline double& component(IrregularitySample& p, IrregularityComponent c) {
  return component(p, static_cast<int>(c));
}
inline double component(const IrregularitySample& p, IrregularityComponent c) {
  return component(p, static_cast<int>(c));
}

/// The components at s [m] and their slopes d/ds [-].
struct IrregularityPoint {
  IrregularitySample value;
  IrregularitySample slope;
};

class TrackIrregularity {
 public:
  /// A perfect track: every component zero.
  TrackIrregularity() = default;
  /// Samples at s_i = start + i·step [m]; at least two, step > 0, every value finite. Throws
  /// std::invalid_argument otherwise.
  TrackIrregularity(double start, double step, std::vector<IrregularitySample> samples);

  bool empty() const { return samples_.empty(); }
  IrregularityPoint at(double s) const;
  /// The least and the largest value of component c over the whole track (the interpolated
  /// one: the spline's extrema between samples, the end values beyond them) [m]; 0, 0 on a
  /// perfect track.
  std::pair<double, double> extent(IrregularityComponent c) const;

  double start() const { return start_; }  ///< [m]
  double step() const { return step_; }    ///< [m]
  double end() const;                      ///< s of the last sample [m]
  const std::vector<IrregularitySample>& samples() const { return samples_; }

 private:
  double start_ = 0.0, step_ = 1.0;
  std::vector<IrregularitySample> samples_;
  std::vector<IrregularitySample> second_;  ///< d²/ds² at the samples (natural spline) [1/m]
};

}  // namespace railsim::model

// The irregularity's interpolation (model/track_irregularity.h), a natural cubic spline, against
// exact functions: away from the ends a sine's error falls at fourth order in the step and its
// slope's at third; the interpolant's second derivative is continuous across the samples; a
// straight line is reproduced exactly everywhere (its second derivative is zero, as the natural
// end conditions ask); bad samples are refused; extent() gives the extremes of the interpolant
// itself, between the samples too (against a dense evaluation: a step to zero overshoots).
#include "model/track_irregularity.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>

namespace railsim::model {
namespace {

double wave(double s) { return 1e-3 * std::sin(2.0 * std::numbers::pi * s / 5.0); }
double wave_slope(double s) {
  return 1e-3 * 2.0 * std::numbers::pi / 5.0 * std::cos(2.0 * std::numbers::pi * s / 5.0);
}

TrackIrregularity sampled_wave(double step) {
  const int n = static_cast<int>(std::lround(40.0 / step)) + 1;
  std::vector<IrregularitySample> samples(n);
  for (int i = 0; i < n; ++i) {
    const double s = step * i;
    samples[i] = {wave(s), 2.0 * wave(s), -wave(s), 0.5 * wave(s)};
  }
  return TrackIrregularity(0.0, step, samples);
}

TEST(TrackIrregularity, SineErrorFallsAtFourthOrderAndItsSlopeAtThird) {
  const auto errors = [](double step) {
    const TrackIrregularity irr = sampled_wave(step);
    double value = 0.0, slope = 0.0;
    for (double s = 10.0; s < 30.0; s += 0.0137) {  // away from the natural ends
      const IrregularityPoint p = irr.at(s);
      value = std::max(value, std::abs(p.value.level - 2.0 * wave(s)));
      slope = std::max(slope, std::abs(p.slope.alignment - wave_slope(s)));
    }
    return std::pair{value, slope};
  };
  const auto [v1, d1] = errors(0.2);
  const auto [v2, d2] = errors(0.1);
  EXPECT_NEAR(std::log2(v1 / v2), 4.0, 0.3);
  EXPECT_NEAR(std::log2(d1 / d2), 3.0, 0.3);
  EXPECT_LT(v2, 1e-3 * 1e-4);  // 1e-4 of the amplitude at 50 samples per wavelength
}

TEST(TrackIrregularity, SecondDerivativeIsContinuousAcrossASample) {
  const TrackIrregularity irr = sampled_wave(0.25);
  const double knot = 12.0, e = 1e-4;  // a sample (48 · 0.25 m)
  const auto curvature = [&](double s) {
    return (irr.at(s + e).slope.cross_level - irr.at(s - e).slope.cross_level) / (2.0 * e);
  };
  const double left = curvature(knot - 2.0 * e), right = curvature(knot + 2.0 * e);
  const double scale = 1e-3 * std::pow(2.0 * std::numbers::pi / 5.0, 2);
  EXPECT_NEAR(left, right, 1e-3 * scale);
}

TEST(TrackIrregularity, ReproducesAStraightLineEverywhere) {
  std::vector<IrregularitySample> samples(6);
  for (int i = 0; i < 6; ++i) samples[i].gauge = 1e-3 * (0.5 + 0.2 * i);  // step 2 m: 0.1e-3 /m
  const TrackIrregularity irr(-4.0, 2.0, samples);
  for (double s = -4.0; s < 6.0; s += 0.37) {
    EXPECT_NEAR(irr.at(s).value.gauge, 1e-3 * (0.5 + 0.1 * (s + 4.0)), 1e-17) << s;
    EXPECT_NEAR(irr.at(s).slope.gauge, 1e-4, 1e-16) << s;
  }
}

TEST(TrackIrregularity, ExtentIsTheInterpolantsBetweenTheSamples) {
  // A step from 0 to 5 mm: the natural spline rings past both levels between the samples.
  std::vector<IrregularitySample> samples(12);
  for (int i = 6; i < 12; ++i) samples[i].gauge = 0.005;
  const TrackIrregularity irr(10.0, 1.0, samples);
  double lo = 0.0, hi = 0.0;
  for (double s = 9.0; s <= 23.0; s += 1e-4) {
    lo = std::min(lo, irr.at(s).value.gauge);
    hi = std::max(hi, irr.at(s).value.gauge);
  }
  ASSERT_LT(lo, -1e-4);  // the overshoot the samples alone miss
  ASSERT_GT(hi, 0.0051);
  const auto [e_lo, e_hi] = irr.extent(IrregularityComponent::kGauge);
  EXPECT_NEAR(e_lo, lo, 1e-10);  // the dense evaluation misses the exact extreme by ~1e-12
  EXPECT_NEAR(e_hi, hi, 1e-10);
  EXPECT_LE(e_lo, lo);
  EXPECT_GE(e_hi, hi);
  const auto [a_lo, a_hi] = irr.extent(IrregularityComponent::kAlignment);
  EXPECT_EQ(a_lo, 0.0);
  EXPECT_EQ(a_hi, 0.0);
  EXPECT_EQ(TrackIrregularity().extent(IrregularityComponent::kGauge), std::make_pair(0.0, 0.0));
}

TEST(TrackIrregularity, HoldsTheEndValuesOutside) {
  const TrackIrregularity irr = sampled_wave(0.5);
  EXPECT_DOUBLE_EQ(irr.at(-3.0).value.alignment, wave(0.0));
  EXPECT_DOUBLE_EQ(irr.at(100.0).value.alignment, irr.samples().back().alignment);
  EXPECT_DOUBLE_EQ(irr.at(100.0).slope.alignment, 0.0);
  EXPECT_DOUBLE_EQ(irr.end(), 40.0);
  const TrackIrregularity none;
  EXPECT_TRUE(none.empty());
  EXPECT_DOUBLE_EQ(none.at(5.0).value.level, 0.0);
}

TEST(TrackIrregularity, RefusesBadSamples) {
  std::vector<IrregularitySample> three(3);
  EXPECT_THROW(TrackIrregularity(0.0, 0.0, three), std::invalid_argument);
  EXPECT_THROW(TrackIrregularity(0.0, 1.0, std::vector<IrregularitySample>(1)),
               std::invalid_argument);
  three[1].gauge = std::nan("");
  EXPECT_THROW(TrackIrregularity(0.0, 1.0, three), std::invalid_argument);
}

}  // namespace
}  // namespace railsim::model

// Natural cubic spline on a uniform grid of step h: the second derivatives M_i at the samples
// solve M_i−1 + 4 M_i + M_i+1 = 6 (p_i+1 − 2 p_i + p_i−1)/h² with M = 0 at both ends; on
// [s_i, s_i+1], with B = (s − s_i)/h and A = 1 − B,
//
//   p(s)  = A p_i + B p_i+1 + ((A³ − A) M_i + (B³ − B) M_i+1) h²/6,
//   p′(s) = (p_i+1 − p_i)/h − (3A² − 1) h M_i/6 + (3B² − 1) h M_i+1/6.
#include "model/track_irregularity.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace railsim::model {
namespace {

bool finite(const IrregularitySample& p) {
  return std::isfinite(p.alignment) && std::isfinite(p.level) && std::isfinite(p.cross_level) &&
         std::isfinite(p.gauge);
}

}  // namespace

TrackIrregularity::TrackIrregularity(double start, double step,
                                     std::vector<IrregularitySample> samples)
    : start_(start), step_(step), samples_(std::move(samples)) {
  if (!std::isfinite(start_)) throw std::invalid_argument("irregularity: start must be finite [m]");
  if (!(std::isfinite(step_) && step_ > 0.0)) {
    throw std::invalid_argument("irregularity: sample step must be a finite number > 0 [m]");
  }
  if (samples_.size() < 2) throw std::invalid_argument("irregularity: needs at least two samples");
  for (const IrregularitySample& p : samples_) {
    if (!finite(p)) throw std::invalid_argument("irregularity: a sample is not finite");
  }
  const int n = static_cast<int>(samples_.size());
  second_.assign(n, IrregularitySample{});
  std::vector<double> c(n, 0.0), d(n, 0.0);
  for (int k = 0; k < kIrregularityComponents; ++k) {
    // The tridiagonal system above, by forward elimination and back substitution.
    c[0] = 0.0;
    d[0] = 0.0;
    for (int i = 1; i < n - 1; ++i) {
      const double r = 6.0 *
                       (component(samples_[i + 1], k) - 2.0 * component(samples_[i], k) +
                        component(samples_[i - 1], k)) /
                       (step_ * step_);
      const double m = 4.0 - c[i - 1];
      c[i] = 1.0 / m;
      d[i] = (r - d[i - 1]) / m;
    }
    for (int i = n - 2; i >= 1; --i) {
      component(second_[i], k) = d[i] - c[i] * component(second_[i + 1], k);
    }
  }
}

double TrackIrregularity::end() const {
  return start_ + step_ * static_cast<double>(samples_.size() - 1);
}

std::pair<double, double> TrackIrregularity::extent(IrregularityComponent c) const {
  if (samples_.empty()) return {0.0, 0.0};
  double lo = component(samples_.front(), c), hi = lo;
  const auto take = [&](double s) {
    const double p = component(at(s).value, c);
    lo = std::min(lo, p);
    hi = std::max(hi, p);
  };
  const double h = step_;
  for (std::size_t i = 0; i + 1 < samples_.size(); ++i) {
    const double s_i = start_ + h * static_cast<double>(i);
    take(s_i + h);
    // p′ = 0 on the interval: with the formula above, a B² + b B + d = 0 for B in (0, 1).
    const double p1 = component(samples_[i], c), p2 = component(samples_[i + 1], c);
    const double m1 = component(second_[i], c), m2 = component(second_[i + 1], c);
    const double a = 0.5 * h * (m2 - m1), b = h * m1, d = (p2 - p1) / h - h * (2.0 * m1 + m2) / 6.0;
    const auto root = [&](double B) {
      if (B > 0.0 && B < 1.0) take(s_i + B * h);
    };
    if (a == 0.0) {
      if (b != 0.0) root(-d / b);
      continue;
    }
    const double discriminant = b * b - 4.0 * a * d;
    if (discriminant < 0.0) continue;
    root((-b + std::sqrt(discriminant)) / (2.0 * a));
    root((-b - std::sqrt(discriminant)) / (2.0 * a));
  }
  return {lo, hi};
}

IrregularityPoint TrackIrregularity::at(double s) const {
  IrregularityPoint out;
  if (samples_.empty()) return out;
  const int n = static_cast<int>(samples_.size());
  if (!(s >= start_)) {
    out.value = samples_.front();
    return out;
  }
  if (s >= end()) {
    out.value = samples_.back();
    return out;
  }
  const double x = (s - start_) / step_;
  const int i = std::min(static_cast<int>(x), n - 2);
  const double B = x - i, A = 1.0 - B, h = step_;
  for (int c = 0; c < kIrregularityComponents; ++c) {
    const double p1 = component(samples_[i], c), p2 = component(samples_[i + 1], c);
    const double m1 = component(second_[i], c), m2 = component(second_[i + 1], c);
    component(out.value, c) =
        A * p1 + B * p2 + ((A * A * A - A) * m1 + (B * B * B - B) * m2) * h * h / 6.0;
    component(out.slope, c) =
        (p2 - p1) / h - (3.0 * A * A - 1.0) / 6.0 * h * m1 + (3.0 * B * B - 1.0) / 6.0 * h * m2;
  }
  return out;
}

}  // namespace railsim::model

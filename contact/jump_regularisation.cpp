#include "contact/jump_regularisation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace railsim::contact {
namespace {

constexpr std::size_t kFields = ContactGeometryTable::kFields;
constexpr double kTruncation = 3.0;                   // Gaussian cut at ±3 width
constexpr double kBlendStart = 1.0, kBlendEnd = 4.0;  // in widths from the jump

// Quintic smoothstep: 1 at d ≤ start, 0 at d ≥ end, C2 in between.
double blend_weight(double distance, double start, double end) {
  if (distance <= start) return 1.0;
  if (distance >= end) return 0.0;
  const double u = 1.0 - (distance - start) / (end - start);
  return u * u * u * (u * (6.0 * u - 15.0) + 10.0);
}

// For every node, the weight of the averaged values: the largest over the jumps.
std::vector<double> blend_weights(const ContactGeometryTable& table, double width) {
  const std::vector<GeometryPoint>& points = table.points();
  std::vector<double> weight(points.size(), 0.0);
  for (std::size_t j = 0; j + 1 < points.size(); ++j) {
    if (!table.jump_interval(j)) continue;
    const double centre = 0.5 * (points[j].y + points[j + 1].y);
    for (std::size_t i = 0; i < points.size(); ++i) {
      const double d = std::abs(points[i].y - centre);
      weight[i] = std::max(weight[i], blend_weight(d, kBlendStart * width, kBlendEnd * width));
    }
  }
  return weight;
}

}  // namespace

ContactGeometryTable regularise_jumps(const ContactGeometryTable& table, double width) {
  if (!(width >= 0.0 && width <= kMaxJumpSmoothing)) {
    throw std::invalid_argument("contact geometry: jump smoothing width " + std::to_string(width) +
                                " m outside [0, " + std::to_string(kMaxJumpSmoothing) + "] m");
  }
  if (width == 0.0) return table;
  const std::vector<GeometryPoint>& raw = table.points();
  const std::size_t n = raw.size();
  const double dy = table.step();
  std::vector<double> values(n * kFields);
  for (std::size_t i = 0; i < n; ++i) ContactGeometryTable::pack(raw[i], &values[i * kFields]);

  const std::vector<double> weight = blend_weights(table, width);
  const auto reach = static_cast<std::size_t>(std::ceil(kTruncation * width / dy));
  std::vector<GeometryPoint> points = raw;
  std::vector<double> mean(kFields);
  for (std::size_t i = 0; i < n; ++i) {
    if (weight[i] == 0.0) continue;
    std::fill(mean.begin(), mean.end(), 0.0);
    double total = 0.0;
    for (std::size_t k = i > reach ? i - reach : 0; k < std::min(n, i + reach + 1); ++k) {
      const double u = (raw[k].y - raw[i].y) / width;
      const double g = std::exp(-0.5 * u * u);
      total += g;
      for (std::size_t f = 0; f < kFields; ++f) mean[f] += g * values[k * kFields + f];
    }
    double blended[kFields];
    for (std::size_t f = 0; f < kFields; ++f) {
      blended[f] = weight[i] * mean[f] / total + (1.0 - weight[i]) * values[i * kFields + f];
    }
    ContactGeometryTable::unpack(blended, points[i]);
  }
  return ContactGeometryTable::from_points(std::move(points), table.centred_height());
}

}  // namespace railsim::contact

#include "contact/gauge_geometry_tables.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace railsim::contact {

GaugeGeometryTables GaugeGeometryTables::build(double g_min, double g_max, double spacing,
                                               const TableAtGauge& table_at) {
  if (!(spacing > 0.0)) throw std::invalid_argument("gauge tables: spacing must be > 0");
  if (!(g_min <= g_max)) throw std::invalid_argument("gauge tables: needs g_min <= g_max");
  // Outward to the grid, checked on the nodes themselves (g/spacing may round onto a node).
  auto first = static_cast<long>(std::floor(g_min / spacing));
  auto last = static_cast<long>(std::ceil(g_max / spacing));
  while (static_cast<double>(first) * spacing > g_min) --first;
  while (static_cast<double>(last) * spacing < g_max) ++last;
  last = std::max(last, first + 1);
  std::vector<std::shared_ptr<const ContactGeometryTable>> tables;
  for (long k = first; k <= last; ++k) tables.push_back(table_at(static_cast<double>(k) * spacing));
  const double centred_height = table_at(0.0)->centred_height();
  return GaugeGeometryTables(first, spacing, std::move(tables), centred_height);
}

GaugeGeometryTables::GaugeGeometryTables(
    long first, double spacing, std::vector<std::shared_ptr<const ContactGeometryTable>> tables,
    double centred_height)
    : spacing_(spacing), tables_(std::move(tables)) {
  if (!(spacing_ > 0.0)) throw std::invalid_argument("gauge tables: spacing must be > 0");
  if (tables_.size() < 2) throw std::invalid_argument("gauge tables: needs at least two tables");
  for (const auto& t : tables_) {
    if (!t) throw std::invalid_argument("gauge tables: a table is missing");
    lift_offset_.push_back(t->centred_height() - centred_height);
    deviation_.push_back(static_cast<double>(first++) * spacing_);
  }
}

std::pair<std::size_t, double> GaugeGeometryTables::bracket(double g) const {
  // By arithmetic, then onto the nodes themselves (the quotient may round across one).
  const double p = std::max((g - deviation_.front()) / spacing_, 0.0);
  std::size_t i = std::min(static_cast<std::size_t>(p), tables_.size() - 2);
  if (i > 0 && g < deviation_[i]) --i;
  if (i + 2 < tables_.size() && g > deviation_[i + 1]) ++i;
  return {i, (g - deviation_[i]) / (deviation_[i + 1] - deviation_[i])};
}

std::pair<double, double> GaugeGeometryTables::y_range(double g) const {
  const std::size_t i = bracket(g).first;
  const auto& a = tables_[i]->points();
  const auto& b = tables_[i + 1]->points();
  return {std::max(a.front().y, b.front().y), std::min(a.back().y, b.back().y)};
}

bool GaugeGeometryTables::contains(double y, double g) const {
  // A realisation's values between its samples may round past its extremes by an ulp or so:
  // deviations within kRoundOff of a step beyond the end nodes are held (extrapolated that far).
  constexpr double kRoundOff = 1e-6;
  const double slack = kRoundOff * spacing_;
  if (!(g >= min_deviation() - slack && g <= max_deviation() + slack)) return false;
  const std::size_t i = bracket(g).first;
  return tables_[i]->contains(y) && tables_[i + 1]->contains(y);
}

GeometryPoint GaugeGeometryTables::at(double y, double g) const {
  return interpolate(y, g, nullptr);
}

GeometryPoint GaugeGeometryTables::at(double y, double g, GeometryPoint& gauge_slope) const {
  return interpolate(y, g, &gauge_slope);
}

GeometryPoint GaugeGeometryTables::interpolate(double y, double g, GeometryPoint* slope) const {
  if (!contains(y, g)) {
    throw std::out_of_range("contact geometry: lateral shift " + std::to_string(y) +
                            " m at gauge deviation " + std::to_string(g * 1e3) +
                            " mm outside the tables");
  }
  const auto [i, w] = bracket(g);
  GeometryPoint a = tables_[i]->at(y), b = tables_[i + 1]->at(y);
  a.lift += lift_offset_[i];
  b.lift += lift_offset_[i + 1];
  if (slope != nullptr) {
    *slope = weighted_sum(a, -1.0 / spacing_, b, 1.0 / spacing_);
    slope->y = 0.0;
  }
  GeometryPoint p = weighted_sum(a, 1.0 - w, b, w);
  p.y = y;
  return p;
}

}  // namespace railsim::contact

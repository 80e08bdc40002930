// Contact geometry at a varying gauge: contact geometry tables (contact_geometry.h) of one
// wheelset on its rails at the gauges nominal + g_k, g_k = k·h on a uniform grid of gauge
// deviations g (+ wider, each rail moved by g/2 away from the track centre line), and the
// geometry at (y, g) interpolated linearly in g between the two neighbouring tables, each read
// at the same shift y relative to the track centre line (the mean of the rails: a widening is
// symmetric about it). Each table's lift is measured from its own centred wheelset; here every
// lift is measured from the centred wheelset at the nominal gauge (g = 0), so that a wider gauge
// lowers the wheelset (ContactGeometryTable::centred_height()). What the geometry is made of
// (profiles, where they stand) is the caller's: it gives the table at a deviation. Nothing here
// knows of time or of the track.
//
// Linear in g: second-order accurate, error ≈ h²/8 · ∂²/∂g², except where a contact point
// jumps (two-point contact): the jump sits at a shift that moves with g, and between two tables
// it appears as two partial jumps at the neighbours' shifts, so that over the band of y between
// them the error is of the jump's size (a band narrowing with h).
#pragma once

#include <functional>
#include <memory>
#include <utility>
#include <vector>

#include "contact/contact_geometry.h"

namespace railsim::contact {

/// Grid step of the gauge deviations [m]. 0.5 mm: on new S1002/UIC60 1:40 linear interpolation
/// then stays within 1 µm of the rolling radius difference of a table built at that gauge on the
/// tread between the contact jumps (0.8 µm at 2–4 mm; 2.8 µm at 1 mm, 9.3 µm at 2 mm:
/// tests/contact_geometry/gauge_geometry_tables_test.cpp), and narrows the band of y over which
/// a jump is smeared to about 0.2 mm, while a ±5 mm realisation needs 21 tables (about 90 ms
/// each for the paper wagon's tables out to the flange tip).
inline constexpr double kGaugeTableSpacing = 0.0005;

class GaugeGeometryTables {
 public:
  /// The table at gauge deviation g [m] (the nominal gauge + g).
  using TableAtGauge = std::function<std::shared_ptr<const ContactGeometryTable>(double g)>;

  /// Tables at g_k = k·spacing for every k from the node at or below `g_min` to the one at or
  /// above `g_max` [m] (at least two), lifts from the centred wheelset of table_at(0). Throws
  /// std::invalid_argument for spacing ≤ 0 or g_min > g_max; what `table_at` throws passes
  /// through.
  static GaugeGeometryTables build(double g_min, double g_max, double spacing,
                                   const TableAtGauge& table_at);

  /// tables[k] at the deviation (first + k)·spacing [m]; at least two tables. Lifts from the
  /// centred wheelset at height `centred_height` (the nominal gauge's table's centred_height())
  /// [m].
  GaugeGeometryTables(long first, double spacing,
                      std::vector<std::shared_ptr<const ContactGeometryTable>> tables,
                      double centred_height);

  /// Whether (y, g) lies within the deviations (to a millionth of a step) and y within both
  /// neighbouring tables.
  bool contains(double y, double g) const;
  /// The shifts [m] both tables around deviation g hold (g within the deviations).
  std::pair<double, double> y_range(double g) const;
  /// The geometry at shift y [m] and deviation g [m]; throws std::out_of_range outside
  /// (contains()). No allocation.
  GeometryPoint at(double y, double g) const;
  /// The same, also returning d/dg of every quantity in `gauge_slope` [per m] (the chord of the
  /// two tables).
  GeometryPoint at(double y, double g, GeometryPoint& gauge_slope) const;

  double min_deviation() const { return deviation_.front(); }  ///< [m]
  double max_deviation() const { return deviation_.back(); }   ///< [m]
  double spacing() const { return spacing_; }                  ///< [m]
  double step() const { return tables_.front()->step(); }      ///< the tables' step in y [m]
  const std::vector<std::shared_ptr<const ContactGeometryTable>>& tables() const { return tables_; }

 private:
  /// Index of the lower neighbouring table and the weight of the upper one at deviation g.
  std::pair<std::size_t, double> bracket(double g) const;
  GeometryPoint interpolate(double y, double g, GeometryPoint* gauge_slope) const;

  double spacing_ = 0.0;
  std::vector<double> deviation_;  ///< of each table [m]
  std::vector<std::shared_ptr<const ContactGeometryTable>> tables_;
  std::vector<double> lift_offset_;  ///< per table: its centred height over the nominal one [m]
};

}  // namespace railsim::contact

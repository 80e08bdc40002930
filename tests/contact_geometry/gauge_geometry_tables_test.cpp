// Contact geometry at a varying gauge (contact/gauge_geometry_tables.h), new S1002 on UIC60 1:40.
// Oracles: ContactGeometryTable::build at the nominal gauge + g.
// - At a grid node the tables reproduce the table built there (every quantity to round-off).
// - Between two nodes every quantity lies between the neighbours' values, and the error against
//   the table built at that gauge drops about ×4 per halving of the spacing (linear
//   interpolation), on the tread (|y| ≤ 3 mm, away from the contact jumps).
// - The equivalent conicity (EN 15302, 3 mm) from the tables at a node equals the built table's,
//   and between nodes is within the interpolation error of it; and wider gauge lowers it (new
//   S1002/UIC60 1:40: the contact moves toward the flatter field side of the tread).
// - Outside the deviations or the tables' shifts: contains() is false and at() throws.
#include "contact/gauge_geometry_tables.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <vector>

#include "contact/conicity.h"
#include "contact/profile.h"
#include "support/geometry_test_support.h"

namespace railsim::contact {
namespace {

using railsim::test::source_path;

constexpr double kYMax = 0.008;  // [m]: the tables' half range, enough for the tread

// Tables built at the nominal gauge + g, kept by g (each is built once per test program).
std::shared_ptr<const ContactGeometryTable> table_at(double g) {
  static const Profile wheel = Profile::read(source_path("cases/profiles/S1002.txt"));
  static const Profile rail = Profile::read(source_path("cases/profiles/UIC60_inclined_1in40.txt"));
  static std::map<double, std::shared_ptr<const ContactGeometryTable>> built;
  auto& table = built[g];
  if (!table) {
    WheelsetTrackGeometry geometry;
    geometry.gauge += g;
    table = std::make_shared<const ContactGeometryTable>(
        ContactGeometryTable::build(wheel, rail, geometry, kYMax, 0.0001));
  }
  return table;
}

// The table built at g read at y, its lift from the centred wheelset at the nominal gauge.
GeometryPoint built_at(double g, double y) {
  GeometryPoint p = table_at(g)->at(y);
  p.lift += table_at(g)->centred_height() - table_at(0.0)->centred_height();
  return p;
}

GaugeGeometryTables tables(double g_min, double g_max, double spacing) {
  return GaugeGeometryTables::build(g_min, g_max, spacing, table_at);
}

// The interpolated quantities of a point, for comparisons field by field.
std::vector<double> fields(const GeometryPoint& p) {
  std::vector<double> f = {p.roll, p.lift};
  for (const WheelContact* w : {&p.left, &p.right}) {
    f.insert(f.end(),
             {w->rolling_radius, w->contact_angle, w->wheel_lateral, w->rail_lateral,
              w->wheel_transverse_curvature, w->rail_transverse_curvature, w->contact_angle_track,
              w->wheel_profile_lateral, w->rail_profile_lateral, w->longitudinal});
  }
  return f;
}

// Largest |ΔR| difference [m] of the tables at g against the table built at g, for
// y_from ≤ |y| ≤ y_to [m].
double delta_r_error(const GaugeGeometryTables& t, double g, double y_from, double y_to) {
  double error = 0.0;
  for (int i = -80; i <= 80; ++i) {
    const double y = i * 1e-4;
    if (std::abs(y) < y_from - 1e-12 || std::abs(y) > y_to + 1e-12) continue;
    error = std::max(error, std::abs(t.at(y, g).delta_r() - table_at(g)->at(y).delta_r()));
  }
  return error;
}

// EN 15302 conicity at 3 mm of the tables at deviation g, sampled on the tables' y grid.
double conicity(const GaugeGeometryTables& t, double g) {
  std::vector<double> y, dr;
  for (int i = -80; i <= 80; ++i) {
    y.push_back(i * 1e-4);
    dr.push_back(-t.at(y.back(), g).delta_r());
  }
  return equivalent_conicity_en15302(y, dr, 0.003);
}

TEST(GaugeGeometryTables, CoversTheDeviationsOutwardOnTheGrid) {
  const GaugeGeometryTables t = tables(-0.0012, 0.0021, 0.0005);
  EXPECT_DOUBLE_EQ(t.min_deviation(), -0.0015);
  EXPECT_DOUBLE_EQ(t.max_deviation(), 0.0025);
  EXPECT_EQ(t.tables().size(), 9u);
  EXPECT_EQ(t.tables()[3], table_at(0.0));  // the nominal table, shared
  // A single deviation on a node: two tables.
  EXPECT_EQ(tables(0.005, 0.005, 0.0005).tables().size(), 2u);
}

TEST(GaugeGeometryTables, ANodeReproducesTheTableBuiltThere) {
  const GaugeGeometryTables t = tables(-0.001, 0.002, 0.0005);
  for (double g : {-0.001, 0.0, 0.0015, 0.002}) {
    for (double y : {-0.0061, -0.0025, 0.0, 0.00137, 0.0052}) {
      const std::vector<double> a = fields(t.at(y, g)), b = fields(built_at(g, y));
      for (std::size_t j = 0; j < a.size(); ++j) {
        EXPECT_NEAR(a[j], b[j], 1e-12 * std::max(1.0, std::abs(b[j]))) << g << ' ' << y << ' ' << j;
      }
    }
  }
}

TEST(GaugeGeometryTables, AWiderGaugeLowersTheCentredWheelset) {
  const GaugeGeometryTables t = tables(-0.002, 0.002, 0.0005);
  EXPECT_NEAR(t.at(0.0, 0.0).lift, 0.0, 1e-15);
  EXPECT_LT(t.at(0.0, 0.002).lift, -1e-6);
  EXPECT_GT(t.at(0.0, -0.002).lift, 1e-6);
  std::printf("centred lift at gauge ∓2 mm: %.4f / %.4f mm\n", t.at(0.0, -0.002).lift * 1e3,
              t.at(0.0, 0.002).lift * 1e3);
}

TEST(GaugeGeometryTables, BetweenNodesLiesBetweenTheNeighbours) {
  const GaugeGeometryTables t = tables(0.0, 0.001, 0.0005);
  for (double y : {-0.0043, -0.001, 0.0, 0.0022, 0.0067}) {
    const std::vector<double> lo = fields(built_at(0.0005, y)), hi = fields(built_at(0.001, y));
    const std::vector<double> mid = fields(t.at(y, 0.0007));
    for (std::size_t j = 0; j < mid.size(); ++j) {
      const double tol = 1e-12 * std::max(1.0, std::abs(mid[j]));
      EXPECT_GE(mid[j], std::min(lo[j], hi[j]) - tol) << y << ' ' << j;
      EXPECT_LE(mid[j], std::max(lo[j], hi[j]) + tol) << y << ' ' << j;
    }
    // Weight 0.4 of the upper table.
    EXPECT_NEAR(mid[2], 0.6 * lo[2] + 0.4 * hi[2], 1e-12) << y;
  }
}

TEST(GaugeGeometryTables, ConvergesSecondOrderInTheSpacing) {
  // Midway between two nodes for spacings h = 2, 1, 0.5 mm, on the tread beyond the contact
  // jump near the centre (|y| ≥ 2 mm; the jump's shift moves with the gauge).
  double previous = 0.0;
  for (double h : {0.002, 0.001, 0.0005}) {
    const double error = delta_r_error(tables(0.0, h, h), 0.5 * h, 0.002, 0.004);
    std::printf("spacing %.1f mm: largest ΔR error %.3g µm\n", h * 1e3, error * 1e6);
    if (previous > 0.0) {
      EXPECT_GT(previous / error, 3.0) << h;
      EXPECT_LT(previous / error, 5.0) << h;
    }
    previous = error;
  }
  // The grid's spacing: ΔR within the comment's 1 µm on the tread between the jumps; across the
  // jump near the centre the error is the jump (0.23 mm of ΔR) over a band of about h/2 in y.
  const GaugeGeometryTables grid = tables(0.0, kGaugeTableSpacing, kGaugeTableSpacing);
  EXPECT_LT(delta_r_error(grid, 0.5 * kGaugeTableSpacing, 0.002, 0.004), 1e-6);
  EXPECT_GT(delta_r_error(grid, 0.5 * kGaugeTableSpacing, 0.0, 0.0006), 1e-4);
}

TEST(GaugeGeometryTables, GaugeSlopeIsTheChordOfTheNeighbours) {
  const GaugeGeometryTables t = tables(0.0, 0.001, 0.0005);
  GeometryPoint slope;
  const GeometryPoint p = t.at(0.0021, 0.0003, slope);
  EXPECT_NEAR(slope.lift, (built_at(0.0005, 0.0021).lift - built_at(0.0, 0.0021).lift) / 0.0005,
              1e-12);
  EXPECT_DOUBLE_EQ(p.y, 0.0021);
}

TEST(GaugeGeometryTables, EquivalentConicityMatchesTheTableBuiltAtThatGauge) {
  const GaugeGeometryTables t = tables(-0.005, 0.005, kGaugeTableSpacing);
  for (double g : {-0.005, 0.0, 0.003, 0.005}) {  // nodes
    EXPECT_NEAR(conicity(t, g), equivalent_conicity_en15302(*table_at(g), 0.003), 1e-9) << g;
  }
  for (double g : {-0.0032, 0.0013}) {  // between nodes
    EXPECT_NEAR(conicity(t, g), equivalent_conicity_en15302(*table_at(g), 0.003), 0.01) << g;
  }
  const double narrow = conicity(t, -0.005), nominal = conicity(t, 0.0), wide = conicity(t, 0.005);
  std::printf("equivalent conicity at 3 mm: gauge 1430 mm %.3f, 1435 mm %.3f, 1440 mm %.3f\n",
              narrow, nominal, wide);
  EXPECT_GT(narrow, nominal);
  EXPECT_GT(nominal, wide);
}

TEST(GaugeGeometryTables, OutsideIsRefused) {
  const GaugeGeometryTables t = tables(0.0, 0.001, 0.0005);
  EXPECT_TRUE(t.contains(0.0, 0.001));
  EXPECT_FALSE(t.contains(0.0, 0.0011));
  EXPECT_FALSE(t.contains(0.0, -1e-6));
  EXPECT_FALSE(t.contains(kYMax + 1e-4, 0.0005));
  EXPECT_THROW(t.at(0.0, 0.002), std::out_of_range);
  EXPECT_THROW(t.at(-0.01, 0.0005), std::out_of_range);
}

}  // namespace
}  // namespace railsim::contact

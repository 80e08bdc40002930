// The contact geometry regularised across contact-point jumps (contact/jump_regularisation.h).
//
// Oracles: (1) the Gaussian average of a step H at y* is H Φ((y − y*)/σ), Φ the standard normal
// distribution function, and of a straight line the line itself; so on a table whose contact
// angle is a line plus a step, the regularised value within σ of the jump is the line plus
// H Φ, and farther than 4σ + dy from it the raw value, exactly; (2) the largest slope of H Φ is
// H/(σ √(2π)), against H/dy of the rigid table; (3) on S1002/UIC60 the result has no jump left
// and keeps the pair's mirror symmetry (left wheel at y = right wheel at −y).
// How it can fail: a kernel not normalised (the line would shift), the blend weight the wrong
// way round, the window off by a node, an asymmetric window, the field packing mixed up.
#include "contact/jump_regularisation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "solver/case_file.h"
#include "solver/vehicle_case.h"
#include "support/geometry_test_support.h"
#include "support/test_paths.h"

namespace railsim::contact {
namespace {

constexpr double kDy = 1e-5, kJumpAt = 0.5e-5;  // grid step, and the jump between nodes 0 and 1
constexpr double kStep = 0.01, kAngle0 = 0.02, kAngleSlope = 0.5;  // [rad], [rad], [rad/m]

// A synthetic table on [−3 mm, 3 mm]: the left contact angle a line plus a step at kJumpAt,
// where the left contact point jumps by 8 mm on the wheel (the jump the table detects).
ContactGeometryTable stepped_table() {
  std::vector<GeometryPoint> points;
  for (int i = -300; i <= 300; ++i) {
    GeometryPoint p;
    p.y = i * kDy;
    const bool beyond = p.y > kJumpAt;
    p.left.wheel_profile_lateral = p.y + (beyond ? 0.008 : 0.0);
    p.right.wheel_profile_lateral = -p.y;
    p.left.contact_angle = kAngle0 + kAngleSlope * p.y + (beyond ? kStep : 0.0);
    p.left.rolling_radius = p.right.rolling_radius = 0.46;
    points.push_back(p);
  }
  return ContactGeometryTable::from_points(std::move(points));
}

double normal_cdf(double u) { return 0.5 * std::erfc(-u / std::numbers::sqrt2); }

TEST(JumpRegularisation, StepBecomesTheNormalDistributionFunction) {
  const ContactGeometryTable raw = stepped_table();
  ASSERT_TRUE(raw.jump_interval(300));  // nodes 300, 301: y = 0, dy
  const double sigma = 2e-4;
  const ContactGeometryTable smooth = regularise_jumps(raw, sigma);
  double largest_error = 0.0;
  for (const GeometryPoint& p : smooth.points()) {
    const double d = std::abs(p.y - kJumpAt);
    const double line = kAngle0 + kAngleSlope * p.y;
    if (d <= sigma) {
      const double expected = line + kStep * normal_cdf((p.y - kJumpAt) / sigma);
      largest_error = std::max(largest_error, std::abs(p.left.contact_angle - expected));
    } else if (d > 4.0 * sigma + kDy) {
      const double rigid = line + (p.y > kJumpAt ? kStep : 0.0);
      EXPECT_EQ(p.left.contact_angle, rigid) << "y = " << p.y;
    }
  }
  // Sampling the Gaussian at σ/20 and cutting it at 3σ: well under 1 % of the step.
  EXPECT_LT(largest_error, 2e-3 * kStep);
  for (std::size_t i = 0; i + 1 < smooth.points().size(); ++i) {
    EXPECT_FALSE(smooth.jump_interval(i)) << i;
  }
}

TEST(JumpRegularisation, LargestSlopeIsStepOverSigmaRootTwoPi) {
  const double sigma = 3e-4;
  const ContactGeometryTable smooth = regularise_jumps(stepped_table(), sigma);
  double steepest = 0.0;
  const auto& p = smooth.points();
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    const double slope = (p[i + 1].left.contact_angle - p[i].left.contact_angle) / kDy;
    steepest = std::max(steepest, slope - kAngleSlope);
  }
  const double expected = kStep / (sigma * std::sqrt(2.0 * std::numbers::pi));
  EXPECT_NEAR(steepest / expected, 1.0, 0.01);
}

TEST(JumpRegularisation, ZeroWidthKeepsTheTableAndBadWidthsAreRefused) {
  const ContactGeometryTable raw = stepped_table();
  const ContactGeometryTable same = regularise_jumps(raw, 0.0);
  ASSERT_EQ(same.points().size(), raw.points().size());
  for (std::size_t i = 0; i < raw.points().size(); ++i) {
    EXPECT_EQ(same.points()[i].left.contact_angle, raw.points()[i].left.contact_angle);
  }
  for (double bad : {-1e-4, kMaxJumpSmoothing * 1.01, std::nan("")}) {
    EXPECT_THROW(regularise_jumps(raw, bad), std::invalid_argument) << bad;
  }
}

TEST(JumpRegularisation, S1002OnUic60HasNoJumpLeftAndStaysMirrorSymmetric) {
  const ContactGeometryTable& raw = test::s1002_table();
  std::size_t jumps = 0;
  for (std::size_t i = 0; i + 1 < raw.points().size(); ++i) jumps += raw.jump_interval(i);
  ASSERT_GE(jumps, 2U);  // the bundled pair jumps on the tread and at the flange root
  const ContactGeometryTable smooth = regularise_jumps(raw, 3e-4);
  ASSERT_GT(raw.centred_height(), 0.0);
  EXPECT_EQ(smooth.centred_height(), raw.centred_height());  // the lift's datum is kept
  const auto& p = smooth.points();
  const std::size_t n = p.size();
  for (std::size_t i = 0; i + 1 < n; ++i) EXPECT_FALSE(smooth.jump_interval(i)) << p[i].y;
  for (std::size_t i = 0; i < n; ++i) {
    const GeometryPoint& a = p[i];
    const GeometryPoint& b = p[n - 1 - i];
    ASSERT_NEAR(a.y, -b.y, 1e-12);
    EXPECT_NEAR(a.left.rolling_radius, b.right.rolling_radius, 1e-9) << a.y;
    EXPECT_NEAR(a.left.contact_angle, b.right.contact_angle, 1e-7) << a.y;
  }
}

// The case key contact.jump_smoothing gives every wheelset the regularised table of its profiles.
TEST(JumpRegularisation, CaseKeyRegularisesTheWheelsetsTables) {
  railsim::solver::CaseOverrides o;
  o.sets = {"contact.jump_smoothing=3e-4", "contact.table_y_max=0.012"};
  const railsim::solver::CaseFile c =
      railsim::solver::load_case(std::string(RAILSIM_SOURCE_DIR) + "/cases/track_3km.json", o);
  const auto description =
      railsim::solver::parse_vehicle(c.section("vehicle"), c.section("contact"));
  const ContactGeometryTable expected = regularise_jumps(test::s1002_table(), 3e-4);
  for (const auto& ws : description.wheelsets) {
    const auto& p = ws.contact.table->points();
    ASSERT_EQ(p.size(), expected.points().size()) << ws.name;
    for (std::size_t i = 0; i < p.size(); ++i) {
      ASSERT_EQ(p[i].left.contact_angle, expected.points()[i].left.contact_angle) << p[i].y;
      ASSERT_EQ(p[i].right.rolling_radius, expected.points()[i].right.rolling_radius) << p[i].y;
    }
  }
}

}  // namespace
}  // namespace railsim::contact

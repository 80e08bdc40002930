// The absolute tolerances the SUNDIALS adapters hand to the solvers: atol for X (and internal
// states), atol_velocity_factor · atol for Ẋ.
//
// Oracle: the solvers' documented error weights, W_i = 1 / (rtol |y_i| + atol_i) (CVODE,
// ARKODE and IDA user guides, "error weight vector"), read back with …GetErrWeights after a
// run and compared with the formula at the state where the last step began.
// How it can fail: the velocity block given the displacement tolerance (or the other way
// round), the factor ignored or applied twice, the blocks of y = (X, Ẋ) offset.
#include <gtest/gtest.h>

#include <memory>

#include "solver/methods.h"
#include "solver/sundials_integrator.h"
#include "support/duffing.h"
#include "support/sundials_names.h"

namespace railsim {
namespace {

using system::Vector;

class SundialsTolerances : public ::testing::TestWithParam<std::string> {};

TEST_P(SundialsTolerances, VelocityToleranceIsFactorTimesAtol) {
  constexpr double rtol = 1e-5, atol = 1e-9, factor = 250.0;
  auto made = solver::make_integrator(
      GetParam(), {{"rtol", rtol}, {"atol", atol}, {"atol_velocity_factor", factor}}, 0.0);
  auto* integrator = dynamic_cast<solver::SundialsIntegrator*>(made.get());
  ASSERT_NE(integrator, nullptr);
  test::Duffing duffing(1.0, 0.1, 40.0, 5.0, 0.0);
  const Vector X0 = Vector::Constant(1, 0.02), V0 = Vector::Constant(1, -0.3);
  integrator->start(duffing, 0.0, X0, V0);
  // The state at the start of each step: the initial one, then each accepted one.
  Vector X_start = X0, V_start = V0, X_last = X0, V_last = V0;
  integrator->advance_to(0.05, [&](double, const Vector& X, const Vector& V, const Vector&) {
    X_start = X_last;
    V_start = V_last;
    X_last = X;
    V_last = V;
    return true;
  });
  ASSERT_GT(integrator->statistics().steps, 1);
  const Eigen::VectorXd w = integrator->error_weights();
  ASSERT_EQ(w.size(), 2);
  EXPECT_NEAR(w[0] * (rtol * std::abs(X_start[0]) + atol), 1.0, 1e-12);
  EXPECT_NEAR(w[1] * (rtol * std::abs(V_start[0]) + factor * atol), 1.0, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Adapters, SundialsTolerances,
                         ::testing::ValuesIn(test::sundials_adapter_names()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string name = info.param;
                           for (auto& c : name) c = c == '-' ? '_' : c;
                           return name;
                         });

}  // namespace
}  // namespace railsim

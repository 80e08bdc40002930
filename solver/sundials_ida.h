// `ida`: IDA's variable-order, variable-step BDF (orders 1–5) on the residual form
//
//     F(t, y, ẏ) = [Ẋ − V; M V̇ + B V + K X − f(t, X, V, z); ż − g(t, X, V, z)] = 0,
//     y = [X; V; z]
//
// the equations of motion (12) as an implicit system, with the internal states z of a system
// that has some (second_order_system.h): no M⁻¹ is formed. Newton iteration with
// KLU on ∂F/∂y + c_j ∂F/∂ẏ = [[c_j I, −I], [K − ∂f/∂X, B − ∂f/∂Ẋ + c_j M]]
// (sundials_jacobian.h). Reference: Hindmarsh et al., ACM TOMS 31 (2005); the IDA guide, §2.
//
// Order: variable, 1–max_order. Stability: BDF 1–2 A-stable, 3–5 A(α)-stable.
// Parameters: rtol ∈ (0, 1), atol > 0, max_step ≥ 0 [s] (0 = unlimited), max_order ∈ [1, 5].
// The initial ẏ₀ = [Ẋ₀; Ẍ₀; ż₀] is consistent by construction (Ẍ₀ from the base's start(), ż₀
// from one more evaluation), so no IDACalcIC is needed. Ẍ after a step is the second half of IDA's
// ẏ.
#pragma once

#include <ida/ida.h>

#include <optional>

#include "solver/sundials_integrator.h"
#include "solver/sundials_jacobian.h"

namespace railsim::solver {

class IdaIntegrator final : public SundialsIntegrator {
 public:
  explicit IdaIntegrator(SundialsOptions options);
  long solver_steps() const override;
  Eigen::VectorXd error_weights() override;

 private:
  void do_start() override;
  integrators::StepResult do_step(double h) override;
  void copy_statistics();
  void release();

  static int residual(double t, N_Vector y, N_Vector ydot, N_Vector r, void* self);
  static int jacobian(double t, double c_j, N_Vector y, N_Vector ydot, N_Vector r, SUNMatrix J,
                      void* self, N_Vector, N_Vector, N_Vector);

  Vector force_;  ///< f(t, X, V) [N, N·m]
  // In order of creation; release() frees them in reverse.
  VectorHandle y_, ydot_;
  SolverMemory<IDAFree> memory_;
  MatrixHandle A_;
  LinearSolverHandle klu_;
};

}  // namespace railsim::solver

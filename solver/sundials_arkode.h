// `arkode-erk` and `arkode-dirk`: ARKODE's additive Runge–Kutta stepper ARKStep, used either
// fully explicit or fully implicit, on the first-order form y = [X; Ẋ] (paper (20)–(22)),
// with a system's internal states appended: y = [X; Ẋ; z] (second_order_system.h).
// Reference: Reynolds et al., ARKODE guide (SUNDIALS 6.4), §2.2; the default tables of
// ARKStep's order 4: explicit Zonneveld 5-3-4, implicit SDIRK 5-3-4 (Kværnø/Hairer–Wanner).
//
// - explicit (arkode-erk): an embedded ERK pair; order 4 (error estimate of order 3);
//   conditionally stable, so on stiff systems the step is set by stability, not accuracy.
// - implicit (arkode-dirk): an embedded SDIRK pair, order 4, L-stable; Newton with KLU on
//   ∂g/∂y = [[0, I], [M⁻¹(∂f/∂X − K), M⁻¹(∂f/∂Ẋ − B)]] (sundials_jacobian.h).
// Parameters: rtol ∈ (0, 1), atol > 0, max_step ≥ 0 [s] (0 = unlimited).
// Ẍ after a step comes from ARKStepGetDky(t, k = 1), the derivative of ARKODE's Hermite
// interpolant.
#pragma once

#include <arkode/arkode_arkstep.h>

#include <optional>

#include "solver/sundials_integrator.h"
#include "solver/sundials_jacobian.h"

namespace railsim::solver {

class ArkodeIntegrator final : public SundialsIntegrator {
 public:
  enum class Kind { kExplicit, kImplicit };
  ArkodeIntegrator(Kind kind, SundialsOptions options);
  long solver_steps() const override;
  Eigen::VectorXd error_weights() override;

 private:
  void do_start() override;
  integrators::StepResult do_step(double h) override;
  void copy_statistics();
  void release();

  Kind kind_;
  // In order of creation; release() frees them in reverse.
  VectorHandle y_, dky_;
  SolverMemory<ARKStepFree> memory_;
  MatrixHandle A_;
  LinearSolverHandle klu_;
};

}  // namespace railsim::solver

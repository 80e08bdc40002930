#include "solver/sundials_arkode.h"

#include <sunlinsol/sunlinsol_klu.h>

namespace railsim::solver {

ArkodeIntegrator::ArkodeIntegrator(Kind kind, SundialsOptions options)
    : SundialsIntegrator(kind == Kind::kExplicit ? "arkode-erk" : "arkode-dirk", options),
      kind_(kind) {}

void ArkodeIntegrator::release() {
  klu_.reset();
  A_.reset();
  jacobian_.reset();
  memory_.reset();
  dky_.reset();
  y_.reset();
}

void ArkodeIntegrator::do_start() {
  release();
  const int N = first_order_size();  // y = (X, Ẋ, z)
  y_ = make_vector(N, context());
  dky_ = make_vector(N, context());
  view(y_.get()) << X(), V(), Z();

  const bool implicit = kind_ == Kind::kImplicit;
  memory_ = SolverMemory<ARKStepFree>(check_created(
      ARKStepCreate(implicit ? nullptr : first_order_rhs_callback,
                    implicit ? first_order_rhs_callback : nullptr, t0(), y_.get(), context()),
      "ARKStepCreate"));
  void* ark = memory_.get();
  const auto name = ARKStepGetReturnFlagName;
  check(ARKStepSetErrHandlerFn(ark, error_handler, static_cast<SundialsIntegrator*>(this)),
        "ARKStepSetErrHandlerFn", name);
  check(ARKStepSVtolerances(ark, options().rtol, absolute_tolerances().get()),
        "ARKStepSVtolerances", name);
  check(ARKStepSetUserData(ark, this), "ARKStepSetUserData", name);
  check(ARKStepSetMaxStep(ark, options().max_step), "ARKStepSetMaxStep", name);
  if (!implicit) return;

  jacobian_.emplace(BlockJacobian::first_order(system()));
  A_.reset(check_created(SUNSparseMatrix(N, N, jacobian_->nonzeros(), CSC_MAT, context()),
                         "SUNSparseMatrix"));
  klu_.reset(check_created(SUNLinSol_KLU(y_.get(), A_.get(), context()), "SUNLinSol_KLU"));
  const auto ls_name = ARKStepGetLinReturnFlagName;
  check(ARKStepSetLinearSolver(ark, klu_.get(), A_.get()), "ARKStepSetLinearSolver", ls_name);
  check(ARKStepSetJacFn(ark, first_order_jacobian_callback), "ARKStepSetJacFn", ls_name);
  if (!system().force_depends_on_state()) {
    // ẏ = J y + g(t) with constant J: one Newton iteration per stage solves it exactly, and
    // ARKStep then refactors whenever γ changes instead of reusing a stale I − γJ.
    check(ARKStepSetLinear(ark, 0), "ARKStepSetLinear", name);
  }
}

integrators::StepResult ArkodeIntegrator::do_step(double h) {
  void* ark = memory_.get();
  const auto name = ARKStepGetReturnFlagName;
  const double t_stop = time() + h;
  int flag = ARKStepSetStopTime(ark, t_stop);
  if (flag < 0) return failure("ARKStepSetStopTime", flag, name);
  if (const auto below = max_step_below_floor()) return *below;
  flag = ARKStepSetMinStep(ark, step_floor(time()));
  if (flag < 0) return failure("ARKStepSetMinStep", flag, name);
  double t_reached = time();
  flag = ARKStepEvolve(ark, t_stop, y_.get(), &t_reached, ARK_ONE_STEP);
  copy_statistics();
  if (flag < 0) return failure("ARKStepEvolve", flag, name);
  flag = ARKStepGetDky(ark, t_reached, 1, dky_.get());
  if (flag < 0) return failure("ARKStepGetDky", flag, name);
  return accept_state(t_reached, y_.get(), dky_.get());
}

void ArkodeIntegrator::copy_statistics() {
  void* ark = memory_.get();
  long steps = 0, attempts = 0;
  ARKStepGetNumSteps(ark, &steps);
  ARKStepGetNumStepAttempts(ark, &attempts);
  long setups = 0, iterations = 0, convergence_failures = 0, jacobians = 0;
  if (kind_ == Kind::kImplicit) {
    ARKStepGetNumLinSolvSetups(ark, &setups);
    ARKStepGetNumNonlinSolvIters(ark, &iterations);
    ARKStepGetNumNonlinSolvConvFails(ark, &convergence_failures);
    ARKStepGetNumJacEvals(ark, &jacobians);
  }
  // Rejected: error-test and solver failures, each retried.
  set_solver_counters(attempts - steps, setups, iterations, convergence_failures, jacobians);
}

long ArkodeIntegrator::solver_steps() const {
  long steps = 0;
  if (memory_.get() != nullptr) ARKStepGetNumSteps(memory_.get(), &steps);
  return steps;
}

Eigen::VectorXd ArkodeIntegrator::error_weights() {
  return read_error_weights(memory_.get(), ARKStepGetErrWeights, "ARKStepGetErrWeights",
                            ARKStepGetReturnFlagName);
}

}  // namespace railsim::solver

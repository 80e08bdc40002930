#include "solver/sundials_ida.h"

#include <sunlinsol/sunlinsol_klu.h>

namespace railsim::solver {

IdaIntegrator::IdaIntegrator(SundialsOptions options) : SundialsIntegrator("ida", options) {}

void IdaIntegrator::release() {
  klu_.reset();
  A_.reset();
  jacobian_.reset();
  memory_.reset();
  ydot_.reset();
  y_.reset();
}

void IdaIntegrator::do_start() {
  release();
  const int n = size(), m = state_count(), N = first_order_size();
  force_.setZero(n);
  y_ = make_vector(N, context());
  ydot_ = make_vector(N, context());
  view(y_.get()) << X(), V(), Z();
  view(ydot_.get()) << V(), A(), Vector::Zero(m);  // consistent: F(t₀, y₀, ẏ₀) = 0
  if (m > 0) {
    auto z_dot = view(ydot_.get()).tail(m);
    evaluate_force_and_rates(t0(), X(), V(), Z(), force_, z_dot);  // ż₀
  }

  memory_ = SolverMemory<IDAFree>(check_created(IDACreate(context()), "IDACreate"));
  void* ida = memory_.get();
  const auto name = IDAGetReturnFlagName;
  check(IDASetErrHandlerFn(ida, error_handler, static_cast<SundialsIntegrator*>(this)),
        "IDASetErrHandlerFn", name);
  check(IDAInit(ida, residual, t0(), y_.get(), ydot_.get()), "IDAInit", name);
  check(IDASVtolerances(ida, options().rtol, absolute_tolerances().get()), "IDASVtolerances", name);
  check(IDASetUserData(ida, this), "IDASetUserData", name);
  check(IDASetMaxOrd(ida, options().max_order), "IDASetMaxOrd", name);
  check(IDASetMaxStep(ida, options().max_step), "IDASetMaxStep", name);

  jacobian_.emplace(BlockJacobian::residual(system()));
  A_.reset(check_created(SUNSparseMatrix(N, N, jacobian_->nonzeros(), CSC_MAT, context()),
                         "SUNSparseMatrix"));
  klu_.reset(check_created(SUNLinSol_KLU(y_.get(), A_.get(), context()), "SUNLinSol_KLU"));
  const auto ls_name = IDAGetLinReturnFlagName;
  check(IDASetLinearSolver(ida, klu_.get(), A_.get()), "IDASetLinearSolver", ls_name);
  check(IDASetJacFn(ida, jacobian), "IDASetJacFn", ls_name);
}

integrators::StepResult IdaIntegrator::do_step(double h) {
  void* ida = memory_.get();
  const auto name = IDAGetReturnFlagName;
  const double t_stop = time() + h;
  int flag = IDASetStopTime(ida, t_stop);
  if (flag < 0) return failure("IDASetStopTime", flag, name);
  if (const auto below = max_step_below_floor()) return *below;
  flag = IDASetMinStep(ida, step_floor(time()));
  if (flag < 0) return failure("IDASetMinStep", flag, name);
  double t_reached = time();
  flag = IDASolve(ida, t_stop, &t_reached, y_.get(), ydot_.get(), IDA_ONE_STEP);
  copy_statistics();
  if (flag < 0) return failure("IDASolve", flag, name);
  return accept_state(t_reached, y_.get(), ydot_.get());
}

void IdaIntegrator::copy_statistics() {
  void* ida = memory_.get();
  long error_test_failures = 0, setups = 0, iterations = 0, convergence_failures = 0, jacobians = 0;
  IDAGetNumErrTestFails(ida, &error_test_failures);
  IDAGetNumLinSolvSetups(ida, &setups);
  IDAGetNumNonlinSolvIters(ida, &iterations);
  IDAGetNumNonlinSolvConvFails(ida, &convergence_failures);
  IDAGetNumJacEvals(ida, &jacobians);
  set_solver_counters(error_test_failures + convergence_failures, setups, iterations,
                      convergence_failures, jacobians);
}

long IdaIntegrator::solver_steps() const {
  long steps = 0;
  if (memory_.get() != nullptr) IDAGetNumSteps(memory_.get(), &steps);
  return steps;
}

int IdaIntegrator::residual(double t, N_Vector y, N_Vector ydot, N_Vector r, void* self) {
  auto& adapter = *static_cast<IdaIntegrator*>(self);
  return adapter.recoverable([&] {
    const int n = adapter.size(), m = adapter.state_count();
    const auto state = view(y);
    const auto rate = view(ydot);
    const auto X = state.head(n), V = state.segment(n, n);
    auto F = view(r);
    auto& system = adapter.system();
    if (m == 0) {
      adapter.evaluate_force(t, X, V, adapter.force_);
    } else {
      auto g = F.tail(m);
      adapter.evaluate_force_and_rates(t, X, V, state.tail(m), adapter.force_, g);
      g = rate.tail(m) - g;  // ż − g
    }
    auto F_v = F.segment(n, n);
    F.head(n) = rate.head(n) - V;                        // Ẋ − V
    F_v.noalias() = system.mass() * rate.segment(n, n);  // M V̇ + B V + K X − f   (12)
    F_v.noalias() += system.damping() * V;
    F_v.noalias() += system.stiffness() * X;
    F_v -= adapter.force_;
    return F.allFinite() ? 0 : adapter.non_finite_force(t);  // IDA retries a smaller step
  });
}

int IdaIntegrator::jacobian(double t, double c_j, N_Vector y, N_Vector, N_Vector, SUNMatrix J,
                            void* self, N_Vector, N_Vector, N_Vector) {
  auto& adapter = *static_cast<IdaIntegrator*>(self);
  return adapter.recoverable([&] {
    adapter.jacobian_at(t, y, c_j, J);
    return 0;
  });
}

Eigen::VectorXd IdaIntegrator::error_weights() {
  return read_error_weights(memory_.get(), IDAGetErrWeights, "IDAGetErrWeights",
                            IDAGetReturnFlagName);
}

}  // namespace railsim::solver

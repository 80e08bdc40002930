// What the SUNDIALS adapters (sundials_cvode.h, sundials_arkode.h, sundials_ida.h) share: the
// options, the context, and the error reporting.
//
// Each adapter is an integrators::Integrator constructed with Δt = 0 (adaptive). do_start()
// builds the SUNDIALS objects in the order of the SUNDIALS examples; do_step(h) takes one
// internal step (…_ONE_STEP) with the stop time t + h and returns the time it reached.
//
// Statistics: after each step the adapter sets (not adds) the solver's own counters into the
// base statistics — rejected step attempts, linear setups (= KLU numeric factorisations),
// nonlinear iterations (= linear solves: KLU is direct, one solve per iteration), nonlinear
// convergence failures, Jacobian evaluations. Two counters are the base's own and are not
// overwritten: `steps` (each ONE_STEP call takes exactly one internal step, so the base's
// count of accepted do_step calls equals the solver's step count; solver_steps() reads the
// latter so tests can check), and `force_evaluations` (the callbacks go through the base's
// counted first_order_rhs / evaluate_force, so it counts every call of f, including the one
// for Ẍ₀ at start).
//
// Failures are reported in the user's terms (failure()): a callback that could not evaluate
// the force reports the system's own message ("the force could not be evaluated: ws1: lateral
// shift …"), an error-test or Newton failure says that the step could not be reduced far
// enough; the SUNDIALS call, flag name and SUNDIALS' last message (error_handler() catches them
// instead of stderr) follow in brackets for the expert.
//
// Progress: before each step the solver's smallest step is set to the base's step floor
// Integrator::step_floor(t), so that a solver that would go below it fails instead of
// crawling; the base checks the floor and progress on every accepted step. The solvers' own
// step budget (…SetMaxNumSteps) counts steps per call and does not apply to ONE_STEP calls.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <sundials/sundials_context.hpp>

#include "integrators/integrator.h"
#include "solver/sundials_handles.h"
#include "solver/sundials_jacobian.h"

namespace railsim::solver {

class SundialsIntegrator : public integrators::Integrator {
 public:
  const SundialsOptions& options() const { return options_; }
  /// The solver's own count of steps taken since start().
  virtual long solver_steps() const = 0;
  /// The solver's error weights W_i = 1/(rtol |y_i| + atol_i) of y = (X, Ẋ, z), set from the
  /// state at the start of its last step (…GetErrWeights); the local error test is
  /// ‖W · error‖_rms ≤ 1. For diagnosis: which component limits the step.
  virtual Eigen::VectorXd error_weights() = 0;

 protected:
  SundialsIntegrator(std::string name, SundialsOptions options);
  bool integrates_internal_states() const override { return true; }

  SUNContext context() { return context_; }

  /// A failure when max_step is below the step floor at the current time (the solver would
  /// refuse the pair of limits with a flag), worded as the base's floor check; nullopt if not.
  std::optional<integrators::StepResult> max_step_below_floor() const;

  /// StepResult::fail("<the cause in the user's terms> [CVode: CV_ERR_FAILURE; <SUNDIALS'
  /// message>]").
  integrators::StepResult failure(const char* call, int flag, FlagNameFunction name_of) const;

  /// Accepts the step the solver took to t_reached: X, Ẋ and z from the first-order state
  /// y = (X, Ẋ, z), Ẍ from the second part of its derivative ydot = (Ẋ, Ẍ, ż).
  integrators::StepResult accept_state(double t_reached, N_Vector y, N_Vector ydot);

  /// 2n + m: the length of y = (X, Ẋ, z).
  int first_order_size() const { return 2 * size() + state_count(); }
  /// The absolute tolerances of y = (X, Ẋ, z): atol for X and z, atol_velocity_factor · atol
  /// for Ẋ (SundialsOptions). The solvers copy it (…SVtolerances).
  VectorHandle absolute_tolerances();
  /// error_weights() of a solver: `get` is CVodeGetErrWeights, ARKStepGetErrWeights or
  /// IDAGetErrWeights, `memory` its memory (null: before start, all zero).
  using GetWeightsFunction = int (*)(void*, N_Vector);
  Eigen::VectorXd read_error_weights(void* memory, GetWeightsFunction get, const char* call,
                                     FlagNameFunction name_of);
  /// Fills jacobian_ at y = (X, Ẋ, z) (c_j: IDA's coefficient) and copies it into J.
  void jacobian_at(double t, N_Vector y, double c_j, SUNMatrix J);

  /// Matches CVErrHandlerFn, ARKErrHandlerFn and IDAErrHandlerFn; data is the adapter.
  static void error_handler(int error_code, const char* module, const char* function, char* msg,
                            void* data);

  /// Sets the solver's own counters into the statistics (see above): rejected attempts, linear
  /// setups, nonlinear iterations (= linear solves), convergence failures, Jacobians.
  void set_solver_counters(long rejected, long setups, long iterations, long convergence_failures,
                           long jacobians);

  /// ẏ = g(t, y) of the first-order form, for CVODE and ARKStep (CVRhsFn, ARKRhsFn); `self` is
  /// the adapter. A non-finite ẏ returns 1 (recoverable: the solver retries a smaller step).
  static int first_order_rhs_callback(double t, N_Vector y, N_Vector ydot, void* self);
  /// ∂g/∂y into J from jacobian_, for CVODE and ARKStep (CVLsJacFn, ARKLsJacFn).
  static int first_order_jacobian_callback(double t, N_Vector y, N_Vector fy, SUNMatrix J,
                                           void* self, N_Vector, N_Vector, N_Vector);

  /// Runs a callback's body. A std::exception from the system (a trial state it cannot
  /// evaluate, such as a wheel beyond the contact table) becomes SUNDIALS' "recoverable" 1, so
  /// the solver retries with a smaller step; the message is kept as the last system message
  /// and goes into the failure report if the solver gives up.
  template <class Body>
  int recoverable(Body&& body) {
    try {
      return body();
    } catch (const std::exception& e) {
      note_system_error(e.what());
      return 1;
    }
  }
  /// Notes a non-finite force at t as the last system message; returns 1 (recoverable).
  int non_finite_force(double t);

  /// The sparse Jacobian of the adapter's form, pattern fixed in do_start().
  std::optional<BlockJacobian> jacobian_;

 private:
  SundialsOptions options_;
  sundials::Context context_;   ///< declared first: outlives every other SUNDIALS object
  std::string solver_message_;  ///< SUNDIALS' last error or warning message
};

}  // namespace railsim::solver

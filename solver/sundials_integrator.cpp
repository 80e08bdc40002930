#include "solver/sundials_integrator.h"

#include <cmath>
#include <stdexcept>

namespace railsim::solver {

SundialsIntegrator::SundialsIntegrator(std::string name, SundialsOptions options)
    : Integrator(std::move(name), 0.0), options_(options) {
  const auto& o = options_;
  if (!(o.rtol > 0.0 && o.rtol < 1.0)) {
    throw std::invalid_argument("--param rtol: must be in (0, 1), got " + std::to_string(o.rtol));
  }
  if (!(o.atol > 0.0) || !std::isfinite(o.atol)) {
    throw std::invalid_argument("--param atol: must be > 0, got " + std::to_string(o.atol));
  }
  if (!(o.max_step >= 0.0) || !std::isfinite(o.max_step)) {
    throw std::invalid_argument("--param max_step: must be >= 0 [s] (0 = unlimited), got " +
                                std::to_string(o.max_step));
  }
  if (o.max_order < 1 || o.max_order > 5) {
    throw std::invalid_argument("--param max_order: must be in [1, 5], got " +
                                std::to_string(o.max_order));
  }
}

integrators::StepResult SundialsIntegrator::failure(const char* call, int flag,
                                                    FlagNameFunction name_of) const {
  std::string why = std::string(call) + ": " + flag_name(flag, name_of);
  if (!last_error_.empty()) why += " (" + last_error_ + ")";
  return integrators::StepResult::fail(why);
}

integrators::StepResult SundialsIntegrator::accept_state(double t_reached, N_Vector y,
                                                         N_Vector ydot) {
  const int n = size();
  X_next() = view(y).head(n);
  V_next() = view(y).tail(n);
  A_next() = view(ydot).tail(n);
  return integrators::StepResult::accept(t_reached);
}

void SundialsIntegrator::error_handler(int, const char*, const char* function, char* msg,
                                       void* data) {
  auto* self = static_cast<SundialsIntegrator*>(data);
  self->last_error_ = std::string(function) + ": " + msg;
}

void SundialsIntegrator::set_solver_counters(long rejected, long setups, long iterations,
                                             long convergence_failures, long jacobians) {
  auto& s = statistics_mutable();
  s.rejected_steps = rejected;
  s.factorizations = setups;
  s.linear_solves = iterations;
  s.newton_iterations = iterations;
  s.newton_failures = convergence_failures;
  s.jacobian_evaluations = jacobians;
}

int SundialsIntegrator::first_order_rhs_callback(double t, N_Vector y, N_Vector ydot, void* self) {
  auto& adapter = *static_cast<SundialsIntegrator*>(self);
  return adapter.recoverable([&] {
    auto ydot_view = view(ydot);
    adapter.first_order_rhs(t, view(y), ydot_view);
    return ydot_view.allFinite() ? 0 : 1;
  });
}

int SundialsIntegrator::first_order_jacobian_callback(double t, N_Vector y, N_Vector, SUNMatrix J,
                                                      void* self, N_Vector, N_Vector, N_Vector) {
  auto& adapter = *static_cast<SundialsIntegrator*>(self);
  return adapter.recoverable([&] {
    const int n = adapter.size();
    const auto state = view(y);
    adapter.evaluate_jacobians(t, state.head(n), state.tail(n));
    adapter.jacobian_->fill(adapter.dfdX(), adapter.dfdV());
    adapter.jacobian_->copy_to(J);
    return 0;
  });
}

}  // namespace railsim::solver

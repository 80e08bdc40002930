#include "solver/sundials_integrator.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace railsim::solver {

namespace {

bool contains(const std::string& text, const char* part) {
  return text.find(part) != std::string::npos;
}

/// The right-hand side (CVODE, ARKStep) or residual (IDA) callback failed.
bool is_force_failure(const std::string& flag) {
  return contains(flag, "RHSFUNC") || contains(flag, "RES_");
}

/// What a SUNDIALS failure flag means for the run, by its name (CV_…, ARK_…, IDA_…).
std::string cause_of(const std::string& flag) {
  if (is_force_failure(flag)) return "the force could not be evaluated";
  if (contains(flag, "ERR_FAIL")) {
    return "the error test failed repeatedly, down to the smallest step allowed";
  }
  if (contains(flag, "CONV_FAIL") || contains(flag, "NLS_FAIL") || contains(flag, "LINESEARCH")) {
    return "Newton's iteration did not converge, down to the smallest step allowed";
  }
  if (contains(flag, "LSETUP") || contains(flag, "LSOLVE")) {
    return "the linear solve failed (a singular Jacobian matrix)";
  }
  if (contains(flag, "TOO_MUCH_ACC")) return "rtol and atol are too small for double precision";
  if (contains(flag, "TOO_MUCH_WORK")) return "the solver took its largest number of steps";
  return "the solver failed";
}

}  // namespace

SundialsIntegrator::SundialsIntegrator(std::string name, SundialsOptions options)
    : Integrator(std::move(name), 0.0), options_(options) {}

VectorHandle SundialsIntegrator::absolute_tolerances() {
  auto tolerances = make_vector(first_order_size(), context());
  auto a = view(tolerances.get());
  a.setConstant(options_.atol);
  a.segment(size(), size()).setConstant(options_.atol_velocity_factor * options_.atol);
  return tolerances;
}

Eigen::VectorXd SundialsIntegrator::read_error_weights(void* memory, GetWeightsFunction get,
                                                       const char* call, FlagNameFunction name_of) {
  auto weights = make_vector(first_order_size(), context());
  if (memory != nullptr) check(get(memory, weights.get()), call, name_of);
  return view(weights.get());
}

std::optional<integrators::StepResult> SundialsIntegrator::max_step_below_floor() const {
  const double floor = step_floor(time());
  if (options_.max_step == 0.0 || options_.max_step >= floor) return std::nullopt;
  std::ostringstream why;
  why.precision(3);
  why << "the step size is held at max_step = " << options_.max_step << " s, below the floor "
      << floor << " s (1e-12 max(1 s, |t|))";
  return integrators::StepResult::fail(why.str());
}

integrators::StepResult SundialsIntegrator::failure(const char* call, int flag,
                                                    FlagNameFunction name_of) const {
  const std::string name = flag_name(flag, name_of);
  std::string why = cause_of(name);
  if (is_force_failure(name)) {
    why += system_message().empty() ? " (no message)" : ": " + system_message();
  }
  why += " [" + std::string(call) + ": " + name;
  if (!solver_message_.empty()) why += "; " + solver_message_;
  return integrators::StepResult::fail(why + "]");
}

int SundialsIntegrator::non_finite_force(double t) {
  note_system_error("the force is not finite at t = " + std::to_string(t) + " s");
  return 1;
}

integrators::StepResult SundialsIntegrator::accept_state(double t_reached, N_Vector y,
                                                         N_Vector ydot) {
  const int n = size();
  X_next() = view(y).head(n);
  V_next() = view(y).segment(n, n);
  A_next() = view(ydot).segment(n, n);
  if (state_count() > 0) Z_next() = view(y).tail(state_count());
  return integrators::StepResult::accept(t_reached);
}

void SundialsIntegrator::jacobian_at(double t, N_Vector y, double c_j, SUNMatrix J) {
  const int n = size();
  const auto state = view(y);
  if (state_count() == 0) {
    evaluate_jacobians(t, state.head(n), state.tail(n));
    jacobian_->fill(dfdX(), dfdV(), c_j);
  } else {
    evaluate_jacobians(t, state.head(n), state.segment(n, n), state.tail(state_count()));
    jacobian_->fill(dfdX(), dfdV(), &state_jacobians(), c_j);
  }
  jacobian_->copy_to(J);
}

void SundialsIntegrator::error_handler(int, const char*, const char* function, char* msg,
                                       void* data) {
  auto* self = static_cast<SundialsIntegrator*>(data);
  self->solver_message_ = std::string(function) + ": " + msg;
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
    return ydot_view.allFinite() ? 0 : adapter.non_finite_force(t);
  });
}

int SundialsIntegrator::first_order_jacobian_callback(double t, N_Vector y, N_Vector, SUNMatrix J,
                                                      void* self, N_Vector, N_Vector, N_Vector) {
  auto& adapter = *static_cast<SundialsIntegrator*>(self);
  return adapter.recoverable([&] {
    adapter.jacobian_at(t, y, 0.0, J);
    return 0;
  });
}

}  // namespace railsim::solver

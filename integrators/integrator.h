// The one interface every time integrator implements, hand-written or SUNDIALS.
//
// Layout (after Drake's IntegratorBase): the public functions are non-virtual and live here,
// with the stepping loop, the statistics, divergence detection and failure handling. A method
// overrides do_start() (start-up: histories, constant matrices) and do_step(h), which takes one
// step from the current state (t, X, Ẋ, Ẍ) and writes the new state into X_next(), V_next(),
// A_next(). A failed step changes nothing: the base adopts the new state only when do_step
// reports it accepted, then calls on_accept() so that multistep methods can shift histories.
//
// Fixed-step methods are constructed with their step Δt; the loop owns time, t_n = t₀ + n·Δt
// (never t += Δt). Adaptive methods are constructed with Δt = 0; do_step(h) may take any step
// up to h (the distance to the requested end time) and reports the time it reached.
//
// Counting happens in one place: methods call evaluate_force(), evaluate_jacobians(),
// factorize() and solve(), and those count. Adapters to external solvers add the external
// counters through statistics_mutable().
//
// Every run ends. advance_to() stops with kFailed and a reason in the user's terms when
//   - a step fails, or the system throws inside a step (a trial state it cannot evaluate): the
//     exception becomes a failed step, its message is kept as the last system message;
//   - an adaptive method's accepted step is shorter than the step floor
//     h_min(t) = kStepFloor · max(1 s, |t|) (a step that did not end at the requested end time);
//   - an adaptive method advanced t by less than kProgressFraction · max(1 s, |t|) over the
//     last kProgressWindow accepted steps (no progress);
//   - the wall time spent in advance_to() exceeds the limit set by set_wall_time_limit();
// and with kDiverged when the state leaves its bounds (divergence_scale() of the system):
// with σ the system's scales and D = diag(σ) over the checked coordinates (σ_i > 0),
//     ‖D⁻¹ (X, Ẋ)‖∞ > kDivergenceFactor · max(‖D⁻¹ (X₀, Ẋ₀)‖∞, 1),
// or any coordinate is not finite. A fixed-step method's step count is bounded by the
// caller (solver/methods.h: kMaxSteps).
//
// Internal states z (system/second_order_system.h): only a method that integrates the
// first-order form y = [X; Ẋ; z] says so (integrates_internal_states(): the SUNDIALS adapters);
// start() refuses a system with states for every other method (check_can_integrate()). The
// base keeps the accepted z beside X, Ẋ, Ẍ and hands it to the system after every accepted
// step (hold_states()); z is not part of the divergence check.
#pragma once

#include <Eigen/KLUSupport>
#include <Eigen/SparseCholesky>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "integrators/system_types.h"

namespace railsim::integrators {

/// What a run of an integrator cost. Every method fills the same fields.
struct Statistics {
  long steps = 0;                 ///< accepted steps
  long rejected_steps = 0;        ///< failed or rejected step attempts
  long force_evaluations = 0;     ///< calls of f(t, X, Ẋ)
  long jacobian_evaluations = 0;  ///< calls of ∂f/∂X, ∂f/∂Ẋ (or of a solver's Jacobian)
  long factorizations = 0;        ///< numeric LU factorisations
  long linear_solves = 0;         ///< solves with a factorisation
  long newton_iterations = 0;
  long newton_failures = 0;  ///< Newton iterations that did not converge
  double wall_time_s = 0.0;  ///< wall time spent in advance_to [s]
};

/// Called after every accepted step with the new state. Return false to stop the run.
using Observer = std::function<bool(double t, const Vector& X, const Vector& V, const Vector& A)>;

/// How advance_to() ended.
enum class Outcome {
  kReached,   ///< the end time was reached
  kStopped,   ///< the observer asked to stop
  kDiverged,  ///< the state became non-finite or left its bounds (see above)
  kFailed,    ///< a step failed, the step fell below its floor, no progress, or the wall limit
};

struct AdvanceResult {
  Outcome outcome = Outcome::kReached;
  double t = 0.0;       ///< time of the last accepted state [s]
  long step = 0;        ///< number of accepted steps since start()
  std::string message;  ///< what happened, for people ("newmark: step 813 from t = 0.406 s …")
  std::string cause;    ///< why the run ended early, without method, step and time
  std::string system_message;  ///< the last message of the system (an exception in a step)
  bool ok() const { return outcome == Outcome::kReached || outcome == Outcome::kStopped; }
};

/// What a single step attempt did.
struct StepResult {
  bool accepted = false;
  double t_new = 0.0;  ///< time reached (adaptive methods); ignored for fixed-step methods
  std::string reason;  ///< why it failed, when it did
  static StepResult accept(double t_new = 0.0) { return {true, t_new, {}}; }
  static StepResult fail(std::string why) { return {false, 0.0, std::move(why)}; }
};

class Integrator {
 public:
  virtual ~Integrator() = default;
  Integrator(const Integrator&) = delete;
  Integrator& operator=(const Integrator&) = delete;

  /// Starts from (X₀, Ẋ₀) at t₀; Ẍ₀ is computed from the equations of motion. The system must
  /// outlive the integrator's use of it. Throws std::invalid_argument on sizes that disagree.
  void start(SecondOrderSystem& system, double t0, const Vector& X0, const Vector& V0);

  /// Throws std::invalid_argument when `system` has internal states and this method does not
  /// integrate them: "method 'newmark' cannot integrate the internal states of element
  /// 'yaw_damper' (series spring–damper); use cvode, arkode-erk, arkode-dirk or ida".
  void check_can_integrate(const SecondOrderSystem& system) const;

  /// Steps until t_end (fixed-step methods: the last t₀ + nΔt ≤ t_end), calling `observer`
  /// after every accepted step.
  AdvanceResult advance_to(double t_end, const Observer& observer = {});

  const std::string& name() const { return name_; }
  const Statistics& statistics() const { return stats_; }
  double time() const { return t_; }
  const Vector& X() const { return X_; }
  const Vector& V() const { return V_; }
  const Vector& A() const { return A_; }
  const Vector& Z() const { return Z_; }  ///< the accepted internal states (none: empty)
  bool is_fixed_step() const { return dt_ > 0.0; }
  double step_size() const { return dt_; }  ///< Δt [s]; 0 for adaptive methods

  /// Divergence: a checked coordinate beyond this many times its scale (see above).
  static constexpr double kDivergenceFactor = 1e6;
  /// Adaptive methods: the step floor relative to max(1 s, |t|).
  static constexpr double kStepFloor = 1e-12;
  /// Adaptive methods: the least advance of t over kProgressWindow accepted steps, relative
  /// to max(1 s, |t|) (a mean step of 1e-10 · max(1 s, |t|)).
  static constexpr double kProgressFraction = 1e-6;
  static constexpr long kProgressWindow = 10000;
  /// h_min(t) = kStepFloor · max(1 s, |t|) [s].
  static double step_floor(double t);

  /// Stops advance_to() with kFailed once it has spent `seconds` of wall time; 0: no limit.
  void set_wall_time_limit(double seconds);

 protected:
  /// dt > 0: a fixed-step method with step dt [s]; dt == 0: adaptive.
  Integrator(std::string name, double dt);

  virtual void do_start() {}
  virtual StepResult do_step(double h) = 0;
  virtual void on_accept() {}
  /// True for methods that integrate y = [X; Ẋ; z] (see above).
  virtual bool integrates_internal_states() const { return false; }

  SecondOrderSystem& system() { return *system_; }
  int size() const { return n_; }
  int state_count() const { return m_; }  ///< m, the system's internal states
  double t0() const { return t0_; }
  long step_count() const { return stats_.steps; }
  Vector& X_next() { return X_next_; }
  Vector& V_next() { return V_next_; }
  Vector& A_next() { return A_next_; }
  Vector& Z_next() { return Z_next_; }
  Statistics& statistics_mutable() { return stats_; }
  /// Keeps the message of an error the system raised (for the failure report).
  void note_system_error(std::string message) { system_message_ = std::move(message); }
  const std::string& system_message() const { return system_message_; }

  // Counted access to the system and to linear algebra.
  void evaluate_force(double t, ConstVectorRef X, ConstVectorRef V, VectorRef f);
  /// Fills dfdX() and dfdV() at (t, X, Ẋ).
  void evaluate_jacobians(double t, ConstVectorRef X, ConstVectorRef V);
  /// Fills dfdX(), dfdV() and state_jacobians() at (t, X, Ẋ, z) (a system with states).
  void evaluate_jacobians(double t, ConstVectorRef X, ConstVectorRef V, ConstVectorRef z);
  const SparseMatrix& dfdX() const { return dfdX_; }
  const SparseMatrix& dfdV() const { return dfdV_; }
  const system::StateJacobians& state_jacobians() const { return state_jacobians_; }
  /// Number of factorisations a method may keep at once (Bathe's two sub-steps).
  static constexpr int kFactorizationSlots = 2;
  /// LU factorisation (KLU) of a matrix into `slot` (0 … kFactorizationSlots − 1); the
  /// symbolic analysis is redone only when the pattern changes. Returns false when the matrix
  /// is singular.
  bool factorize(const SparseMatrix& A, int slot = 0);
  /// x = A⁻¹ b with the last factorisation in `slot`.
  void solve(ConstVectorRef b, VectorRef x, int slot = 0);

  /// Ẍ = M⁻¹ (f(t, X, Ẋ) − B Ẋ − K X): one force evaluation, one mass solve.
  void acceleration(double t, ConstVectorRef X, ConstVectorRef V, VectorRef A);
  /// Ẍ as acceleration() and ż at the internal states z (a system without states: z, ż empty).
  void acceleration_and_rates(double t, ConstVectorRef X, ConstVectorRef V, ConstVectorRef z,
                              VectorRef A, VectorRef z_dot);
  /// The first-order form y = [X; Ẋ; z], ẏ = [Ẋ; Ẍ; ż] (paper (20)–(22); z only for a system
  /// with internal states).
  void first_order_rhs(double t, ConstVectorRef y, VectorRef ydot);
  /// f and ż at (t, X, Ẋ, z), counted as one force evaluation.
  void evaluate_force_and_rates(double t, ConstVectorRef X, ConstVectorRef V, ConstVectorRef z,
                                VectorRef f, VectorRef z_dot);

 private:
  /// Ẍ from the force f already in rhs_work_ (overwritten).
  void acceleration_from_force(ConstVectorRef X, ConstVectorRef V, VectorRef A);

  std::string name_;
  double dt_;
  SecondOrderSystem* system_ = nullptr;
  int n_ = 0;
  int m_ = 0;
  double t0_ = 0.0;
  double t_ = 0.0;
  Vector X_, V_, A_, X_next_, V_next_, A_next_;
  Vector Z_, Z_next_, Z_rate_work_;
  system::StateJacobians state_jacobians_;
  Vector rhs_work_;
  SparseMatrix dfdX_, dfdV_;
  system::MassSolver mass_solver_;
  struct Factorization {
    Eigen::KLU<SparseMatrix> lu;
    int rows = -1;
    long nonzeros = -1;
  };
  Factorization lu_[kFactorizationSlots];
  /// One step attempt; an exception from the system becomes a failed step.
  StepResult attempt_step(double h);
  /// The reason the accepted step to t_new ends the run (step floor, no progress); empty if none.
  std::string stall_reason(double t_new, bool reached_end);
  /// ‖D⁻¹ (X, Ẋ)‖∞ over the checked coordinates; NaN when any coordinate is not finite.
  double scaled_norm(const Vector& X, const Vector& V) const;
  AdvanceResult end_early(Outcome outcome, std::string cause) const;

  Vector X_scale_inverse_, V_scale_inverse_;  ///< 1/σ, 0 for unchecked coordinates
  double divergence_reference_ = 0.0;
  double wall_time_limit_s_ = 0.0;
  std::vector<double> progress_times_;  ///< t of the last kProgressWindow accepted steps (ring)
  std::string system_message_;
  Statistics stats_;
};

}  // namespace railsim::integrators

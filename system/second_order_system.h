// The system every integrator sees: the equations of motion (12) of the paper,
//
//     M Ẍ + B Ẋ + K X = f(t, X, Ẋ, z),    ż = g(t, X, Ẋ, z),
//
// with M, B, K constant sparse matrices, f a (possibly nonlinear) force and z optional
// first-order internal states (a series spring–damper's dashpot deflection, a Dahl friction
// element's bristle deflection). Implementations:
// the linear oscillator (analysis/), the mass chain (benchmarks/), the test systems
// (tests/support/) and the rail vehicle (model/). Integrators and the model depend on this
// abstraction only, not on each other.
//
// Conventions
// - Matrices are column-major (compressed sparse column), the layout SUNDIALS' KLU takes.
// - ∂f/∂X and ∂f/∂Ẋ share one structural pattern, fixed for the life of the system, so that
//   Jacobian storage and symbolic factorisations are set up once.
// - force() and force_jacobians() are not const: a system may keep a mutable workspace
//   (a vehicle's contact states). They must not allocate after the first call.
//
// Internal states (none unless a system overrides state_count())
// - m = state_count() states z, starting at initial_states() (0 by default).
// - force_and_rates() gives f and ż = g together at (t, X, Ẋ, z); force(t, X, Ẋ, f) of a system
//   with states evaluates f at the held states (hold_states(); the initial values until then).
//   The integrators hold the accepted states after every accepted step, so an observer that
//   reads the system (a vehicle's channels) sees f at the accepted state.
// - The Jacobians ∂f/∂z (n × m), ∂ż/∂X, ∂ż/∂Ẋ (m × n) and ∂ż/∂z (m × m) have structural
//   patterns fixed for the life of the system (state_jacobian_pattern()); their values come
//   with ∂f/∂X, ∂f/∂Ẋ from force_jacobians_with_states(). A stateless system never sees these.
// - Only integrators of the first-order form y = [X; Ẋ; z] (the SUNDIALS adapters) integrate
//   states; the others refuse such a system (integrators/integrator.h).
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <string>

namespace railsim::system {

using Vector = Eigen::VectorXd;
using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;
using ConstVectorRef = Eigen::Ref<const Eigen::VectorXd>;
using VectorRef = Eigen::Ref<Eigen::VectorXd>;

/// The factorisation of M for Ẍ. M is block diagonal in the bodies' coordinates, so the natural
/// order has no fill beyond the blocks; and without a fill-reducing permutation solve() applies
/// none in place, which would allocate a mask on every call.
using MassSolver = Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower, Eigen::NaturalOrdering<int>>;

/// Ẍ = M⁻¹ (f − B Ẋ − K X)   (12), from the force f in `rhs` (overwritten); `mass` a
/// factorisation of M. Allocates nothing.
inline void acceleration_from_force(const SparseMatrix& B, const SparseMatrix& K,
                                    const MassSolver& mass, ConstVectorRef X, ConstVectorRef V,
                                    Vector& rhs, VectorRef A) {
  rhs.noalias() -= B * V;
  rhs.noalias() -= K * X;
  A = mass.solve(rhs);
}

/// The Jacobians of a system's internal states (see above); each a copy of the pattern on input.
struct StateJacobians {
  SparseMatrix df_dz;     ///< ∂f/∂z (n × m)
  SparseMatrix dzdot_dX;  ///< ∂ż/∂X (m × n)
  SparseMatrix dzdot_dV;  ///< ∂ż/∂Ẋ (m × n)
  SparseMatrix dzdot_dz;  ///< ∂ż/∂z (m × m)
};

class SecondOrderSystem {
 public:
  virtual ~SecondOrderSystem() = default;

  /// Number of degrees of freedom n (length of X).
  virtual int size() const = 0;

  virtual const SparseMatrix& mass() const = 0;       ///< M [kg, kg·m²]
  virtual const SparseMatrix& damping() const = 0;    ///< B [N·s/m, …]
  virtual const SparseMatrix& stiffness() const = 0;  ///< K [N/m, …]

  /// False when f depends on t only; implicit methods then need no Newton iteration.
  virtual bool force_depends_on_state() const = 0;

  /// f(t, X, Ẋ) into `f` (length n).
  virtual void force(double t, ConstVectorRef X, ConstVectorRef V, VectorRef f) = 0;

  /// Structural pattern of ∂f/∂X and ∂f/∂Ẋ (n × n, compressed). May be empty.
  virtual const SparseMatrix& force_jacobian_pattern() const = 0;

  /// Values of ∂f/∂X and ∂f/∂Ẋ at (t, X, Ẋ). `dfdX` and `dfdV` arrive as copies of
  /// force_jacobian_pattern(); only their values are written.
  virtual void force_jacobians(double t, ConstVectorRef X, ConstVectorRef V, SparseMatrix& dfdX,
                               SparseMatrix& dfdV) = 0;

  /// Typical magnitudes of X and Ẋ for the divergence check (integrator.h), one entry per
  /// degree of freedom in the units of X and Ẋ; 0 marks a coordinate that grows without bound
  /// by nature (a spin angle) and is not checked. Default: 1e-3 for every coordinate.
  virtual void divergence_scale(VectorRef X_scale, VectorRef V_scale) const {
    X_scale.setConstant(1e-3);
    V_scale.setConstant(1e-3);
  }

  // Internal states (see the header comment). The defaults describe a system without any.

  /// Number m of internal states z.
  virtual int state_count() const { return 0; }
  /// z at the start (length m).
  virtual void initial_states(VectorRef z0) const { z0.setZero(); }
  /// Who owns state j, for messages: "element 'yaw_damper' (series spring–damper)".
  virtual std::string state_owner(int j) const { return "internal state " + std::to_string(j); }
  /// The states force(t, X, Ẋ, f) uses from now on (length m).
  virtual void hold_states(ConstVectorRef /*z*/) {}
  /// f(t, X, Ẋ, z) into `f` (length n) and ż = g(t, X, Ẋ, z) into `z_dot` (length m).
  virtual void force_and_rates(double t, ConstVectorRef X, ConstVectorRef V, ConstVectorRef /*z*/,
                               VectorRef f, VectorRef /*z_dot*/) {
    force(t, X, V, f);
  }
  /// Patterns of the state Jacobians; called only when state_count() > 0.
  virtual const StateJacobians& state_jacobian_pattern() const {
    static const StateJacobians none;
    return none;
  }
  /// Values of ∂f/∂X, ∂f/∂Ẋ (as force_jacobians()) and of the state Jacobians at (t, X, Ẋ, z);
  /// `states` arrives as a copy of state_jacobian_pattern().
  virtual void force_jacobians_with_states(double t, ConstVectorRef X, ConstVectorRef V,
                                           ConstVectorRef /*z*/, SparseMatrix& dfdX,
                                           SparseMatrix& dfdV, StateJacobians& /*states*/) {
    force_jacobians(t, X, V, dfdX, dfdV);
  }
};

}  // namespace railsim::system

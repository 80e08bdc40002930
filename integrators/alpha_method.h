// The Newmark family with α-weights: one stepper for Newmark, HHT, the paper's printed HHT and
// generalized-α, which differ only in the numbers they supply (presets in newmark.h, hht.h,
// generalized_alpha.h).
//
// Equilibrium (Chung & Hulbert 1993, eq. 5; the paper's (35)–(38) with α_m = 0):
//     (1 − α_m) M Ẍ_{n+1} + α_m M Ẍ_n + (1 − α_f)(B Ẋ_{n+1} + K X_{n+1} − f_{n+1})
//                                     + α_f (B Ẋ_n + K X_n − f_n) = 0
// with the Newmark updates (paper (32)–(33), Bathe Table 9.3):
//     X_{n+1} = X_n + Δt Ẋ_n + Δt² [(½ − β) Ẍ_n + β Ẍ_{n+1}]
//     Ẋ_{n+1} = Ẋ_n + Δt [(1 − γ) Ẍ_n + γ Ẍ_{n+1}]
// β and γ are the usual Newmark letters (DESIGN.md §2: the paper's (27) and Table 5 swap them).
//
// paper_velocity = true replaces the velocity update by the paper's printed (40) with its
// α_f-weighted a₁, a₄, a₅, which returns (1 − α_f) Ẋ_{n+1} + α_f Ẋ_n (AUDIT §5): an inconsistent
// scheme that converges to the system with mass M/(1 − α_f). Only `hht-paper` sets it.
//
// f_{n+1} is taken at t_{n+1}; f_n at (t_n, X_n, Ẋ_n) costs one force evaluation per step when
// α_f ≠ 0.
#pragma once

#include "integrators/implicit_solve.h"

namespace railsim::integrators {

struct AlphaParameters {
  double alpha_m = 0.0;         ///< weight of Ẍ_n in the inertia term (Chung–Hulbert α_m)
  double alpha_f = 0.0;         ///< weight of step n in the B, K, f terms (α_f; HHT α = −α_f)
  double beta = 0.25;           ///< Newmark β (usual letter)
  double gamma = 0.5;           ///< Newmark γ (usual letter)
  bool paper_velocity = false;  ///< the paper's printed (40) velocity update
};

class AlphaMethod final : public ImplicitIntegrator {
 public:
  AlphaMethod(std::string name, double dt, AlphaParameters parameters, ImplicitOptions options);
  const AlphaParameters& parameters() const { return p_; }

 private:
  void do_start() override;
  StepResult do_step(double h) override;
  void on_accept() override;

  AlphaParameters p_;
  Vector f_n_, work_;
  Vector A_previous_, A_old_;  ///< Ẍ_{n−1}; Ẍ_n kept during a step (for the initial guess)
};

}  // namespace railsim::integrators

// Normal forces (6)–(7) as corrected in AUDIT §1: the roll equilibrium of the wheelset moves
// load between the wheels,
//
//   ΔN = [I2·Ω·ψ̇_tot + (r_l T_l,y + r_r T_r,y)] / (2a),   ψ̇_tot = v0C + γ̇0 + γ̇,
//   Q'_l = Q_l + ΔN,   Q'_r = Q_r − ΔN,                                  (6)–(7)
//
// keeping the load difference of (8)–(9) (the paper's ½(Q_l + Q_r) drops it). T_i,y are the
// lateral creep forces on the wheels (minus the paper's f_ti,2 on the rail). Q'_i are vertical
// loads; the contact-normal force follows from the vertical balance of wheel i, with θ_i the
// contact angle to the track plane and σ = −1 left, +1 right:
//
//   N_i cos θ_i + σ T_i,y sin θ_i = Q'_i   →   N_i = (Q'_i − σ T_i,y sin θ_i) / cos θ_i
//
// (on the tread N ≈ Q'; in flange contact N ≫ Q').
#pragma once

namespace railsim::model {

struct NormalForceInput {
  double Q_l = 0.0, Q_r = 0.0;    ///< wheel loads (8)–(9) [N]
  double I2 = 0.0;                ///< wheelset spin inertia [kg·m²]
  double Omega = 0.0;             ///< Ω = v0/r0 [rad/s]
  double yaw_rate_total = 0.0;    ///< ψ̇_tot [rad/s]
  double r_l = 0.0, r_r = 0.0;    ///< rolling radii [m]
  double Ty_l = 0.0, Ty_r = 0.0;  ///< lateral creep forces on the wheels [N]
  double a = 0.75;                ///< half the contact spacing [m]
  /// cos θ_i, sin θ_i of the contact angles to the track plane.
  double cos_theta_l = 1.0, sin_theta_l = 0.0, cos_theta_r = 1.0, sin_theta_r = 0.0;
};

struct NormalForces {
  double Qv_l = 0.0, Qv_r = 0.0;  ///< vertical loads Q'_i after the roll balance [N]
  double N_l = 0.0, N_r = 0.0;    ///< contact-normal forces [N]
};

NormalForces normal_forces(const NormalForceInput& in);

}  // namespace railsim::model

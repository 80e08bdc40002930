#include "model/normal_forces.h"

namespace railsim::model {

NormalForces normal_forces(const NormalForceInput& in) {
  const double dN = (in.I2 * in.Omega * in.yaw_rate_total + in.r_l * in.Ty_l + in.r_r * in.Ty_r) /
                    (2.0 * in.a);  // (6)–(7), AUDIT
  NormalForces out;
  out.Qv_l = in.Q_l + dN;  // (6)
  out.Qv_r = in.Q_r - dN;  // (7)
  out.N_l = (out.Qv_l + in.Ty_l * in.sin_theta_l) / in.cos_theta_l;
  out.N_r = (out.Qv_r - in.Ty_r * in.sin_theta_r) / in.cos_theta_r;
  return out;
}

}  // namespace railsim::model

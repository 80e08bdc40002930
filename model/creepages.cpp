#include "model/creepages.h"

#include <cmath>

namespace railsim::model {

double track_plane_contact_angle(const contact::GeometryPoint& g, int side) {
  return side == 0 ? g.left.contact_angle + g.roll : g.right.contact_angle - g.roll;
}

ContactAngle contact_angle(const contact::GeometryPoint& g, int side) {
  ContactAngle out;
  out.theta = track_plane_contact_angle(g, side);
  out.cos_theta = std::cos(out.theta);
  out.sin_theta = std::sin(out.theta);
  out.sin_delta = std::sin(side == 0 ? g.left.contact_angle : g.right.contact_angle);
  return out;
}

std::array<contact::Creepages, 2> creepages(const WheelsetMotion& m,
                                            const contact::GeometryPoint& g,
                                            const ConstrainedRates& rates, double r0,
                                            const std::array<ContactAngle, 2>& angles) {
  std::array<contact::Creepages, 2> out;
  const double yaw_total = m.gamma0 + m.yaw;                                  // γ0 + γ
  const double yaw_rate_total = m.v0 * m.curvature + m.gamma0_rate + m.vyaw;  // ψ̇_tot
  const double rolling_rate = m.v0 / r0 - m.vspin;                            // Ω − β̇, (1)
  for (int side = 0; side < 2; ++side) {
    const contact::WheelContact& w = side == 0 ? g.left : g.right;
    const double sigma = side == 0 ? -1.0 : 1.0;  // lateral side: left −, right +
    const double upper = -sigma;                  // the paper's ± (upper sign: left)
    const double r = w.rolling_radius;
    const double l = w.wheel_lateral;
    const double c = angles[side].cos_theta, s = angles[side].sin_theta;
    // Slip velocity of the wheel's contact point (0, σl, r) relative to the rail.
    const double vx = m.vx + m.v0 * (1.0 - r / r0 + upper * l * m.curvature) + r * m.vspin +
                      upper * l * (m.gamma0_rate + m.vyaw);           // (2) s1
    const double vy = m.vy - m.v0 * yaw_total - rates.roll_rate * r;  // (2) s2
    const double vz = rates.z_rate + sigma * rates.roll_rate * l;
    out[side].xi = vx / m.v0;
    out[side].eta = (vy * c - sigma * vz * s) / m.v0;  // along t_i = (0, cos θ, −σ sin θ)
    // The rolling rate acts about the (rolled) axle, so its share of the spin goes with the
    // axle-relative angle δ_i; the yaw rate with the track-plane angle θ_i.
    out[side].phi =
        (yaw_rate_total * c + upper * rolling_rate * angles[side].sin_delta) / m.v0;  // (2) s3
  }
  return out;
}

}  // namespace railsim::model

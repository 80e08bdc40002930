// Coordinates of the FASTSIM table (see fastsim_table_axes.h).
#include "contact/fastsim_table_axes.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace railsim::contact {
namespace {

double spin_weight(double a_over_b) { return std::cbrt(a_over_b); }

constexpr double kHalfPi = 0.5 * std::numbers::pi;

}  // namespace

FoldedCreep fold_creep(const NormalisedCreep& u) {
  FoldedCreep f{u, 1.0, 1.0};
  if (u.uy < 0.0) {  // (ux, −uy, −us) → (Fx, −Fy, −Mz)
    f.creep.uy = -u.uy;
    f.creep.us = -u.us;
    f.sign_y = -1.0;
  }
  if (u.ux < 0.0) {  // (−ux, uy, us) → (−Fx, Fy, Mz)
    f.creep.ux = -u.ux;
    f.sign_x = -1.0;
  }
  return f;
}

GridPoint grid_point(const FastsimTableAxes& axes, const NormalisedCreep& u) {
  const double rho = std::hypot(u.ux, u.uy);
  const double w = spin_weight(u.a_over_b) * u.us;
  const double r = std::hypot(rho, w);
  GridPoint g;
  g.s = r / (1.0 + r);
  const double psi = rho > 0.0 ? std::atan2(u.uy, u.ux) : 0.0;
  const double eps = r > 0.0 ? std::atan2(w, rho) : 0.0;
  const double log_min = std::log(axes.ratio_min), log_max = std::log(axes.ratio_max);
  g.ratio = (std::log(u.a_over_b) - log_min) / (log_max - log_min) * (axes.ratio_nodes - 1);
  g.magnitude = g.s * (axes.magnitude_nodes - 1);
  g.direction = std::clamp(psi / kHalfPi, 0.0, 1.0) * (axes.direction_nodes - 1);
  g.spin = std::clamp(eps / std::numbers::pi + 0.5, 0.0, 1.0) * (axes.spin_nodes - 1);
  return g;
}

double node_magnitude(const FastsimTableAxes& axes, int magnitude) {
  return static_cast<double>(magnitude) / (axes.magnitude_nodes - 1);
}

NormalisedCreep node_input(const FastsimTableAxes& axes, int ratio, int magnitude, int direction,
                           int spin, double s_end) {
  const double log_min = std::log(axes.ratio_min), log_max = std::log(axes.ratio_max);
  NormalisedCreep u;
  u.a_over_b = std::exp(log_min + (log_max - log_min) * ratio / (axes.ratio_nodes - 1));
  const double s = std::clamp(node_magnitude(axes, magnitude), s_end, 1.0 - s_end);
  const double r = s / (1.0 - s);
  const double psi = kHalfPi * direction / (axes.direction_nodes - 1);
  const double eps = std::numbers::pi * (static_cast<double>(spin) / (axes.spin_nodes - 1) - 0.5);
  const double rho = r * std::cos(eps);
  u.ux = rho * std::cos(psi);
  u.uy = rho * std::sin(psi);
  u.us = r * std::sin(eps) / spin_weight(u.a_over_b);
  return u;
}

}  // namespace railsim::contact

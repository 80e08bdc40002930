// FASTSIM's dimensionless inputs and outputs (see fastsim_normalised.h).
#include "contact/fastsim_normalised.h"

#include <cmath>
#include <numbers>

#include "contact/fastsim.h"

namespace railsim::contact {
namespace {

// μ p0 = μ 2N/(πab): the peak of the traction bound [Pa].
double peak_bound(const ContactPatch& p) {
  return p.mu * 2.0 * p.normal_force / (std::numbers::pi * p.a * p.b);
}

}  // namespace

double moment_length(double a, double b) { return std::cbrt(a * b * b); }

NormalisedCreep normalise_creep(const ContactPatch& p, const Creepages& s,
                                const KalkerCoefficients& c) {
  const double G = p.reduction * p.shear_modulus;
  const double mu_p0 = peak_bound(p);
  // rx = ξ/L1 with L1 = 8a/(3 C11 G), so ux = rx a/(μp0) = 3 C11 G ξ/(8 μp0); likewise uy.
  // rs = φ/L3 with L3 = π a √(a/b)/(4 C23 G), so us = rs ab/(μp0) = 4 C23 G b φ/(π√(a/b) μp0).
  NormalisedCreep u;
  u.a_over_b = p.a / p.b;
  u.ux = 3.0 * c.C11 * G * s.xi / (8.0 * mu_p0);
  u.uy = 3.0 * c.C22 * G * s.eta / (8.0 * mu_p0);
  u.us = 4.0 * c.C23 * G * p.b * s.phi / (std::numbers::pi * std::sqrt(u.a_over_b) * mu_p0);
  return u;
}

CreepForces denormalise_forces(const ContactPatch& p, const NormalisedForces& f) {
  const double mu_n = p.mu * p.normal_force;
  CreepForces out;
  out.Fx = f.fx * mu_n;
  out.Fy = f.fy * mu_n;
  out.Mz = f.mz * mu_n * moment_length(p.a, p.b);
  return out;
}

NormalisedForces fastsim_normalised(const Fastsim& fastsim, const NormalisedCreep& u) {
  ContactPatch p;  // any patch with this a/b; the result does not depend on the rest
  p.a = 0.01 * std::sqrt(u.a_over_b);
  p.b = 0.01 / std::sqrt(u.a_over_b);
  p.normal_force = 1e5;
  p.shear_modulus = 8e10;
  p.poisson = 0.28;
  p.mu = 0.5;
  const KalkerCoefficients c = kalker_creep_coefficients(u.a_over_b, p.poisson);
  const NormalisedCreep unit = normalise_creep(p, {1.0, 1.0, 1.0}, c);  // u per unit creepage
  const CreepForces f = fastsim.compute(p, {u.ux / unit.ux, u.uy / unit.uy, u.us / unit.us});
  const double mu_n = p.mu * p.normal_force;
  return {f.Fx / mu_n, f.Fy / mu_n, f.Mz / (mu_n * moment_length(p.a, p.b))};
}

}  // namespace railsim::contact

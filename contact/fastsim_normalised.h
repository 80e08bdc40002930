// FASTSIM in dimensionless form: the reduction that lets one table serve every patch.
//
// FASTSIM (contact/fastsim.h) marches the traction along x with the rates
//   rx = ξ/L1,  ry = η/L2,  rs = φ/L3   (dpx/dx = rx − rs y,  dpy/dx = ry + rs x)
// against the bound μ p_n(x, y), p_n = p0 (1 − x²/a² − y²/b²), p0 = 2N/(πab). With X = x/a,
// Y = y/b and tractions over μ p0 the march becomes
//   dPx/dX = ux − us Y,   dPy/dX = uy + us (a/b) X,   |P| ≤ 1 − X² − Y²,
//   ux = rx a/(μ p0),  uy = ry a/(μ p0),  us = rs a b/(μ p0),
// on the unit disc, so that Fx/(μN), Fy/(μN) and Mz/(μN ℓ) with ℓ = a^{1/3} b^{2/3} depend only
// on (a/b, ux, uy, us): not on N, μ, G, ν or the reduction separately (those enter only
// through the u's). The length ℓ keeps the a/b dependence mild: at small creepage FASTSIM
// gives Mz = μN (a uy/2 − 16 b us/(15π)) and Fy = −μN (uy + (a/b) us/2) (the closed forms of
// contact/fastsim.h in these variables), so with the table's spin weight (a/b)^{1/3}
// (fastsim_table_axes.h) every linear coefficient varies as (a/b)^{±2/3} at most.
// FASTSIM's symmetries in these variables (the strips are symmetric in Y):
//   (ux, uy, us) → (−ux, uy, us)   gives (Fx, Fy, Mz) → (−Fx, Fy, Mz)   (mirror y → −y)
//   (ux, uy, us) → (−ux, −uy, −us) gives (Fx, Fy, Mz) → (−Fx, −Fy, −Mz)
#pragma once

#include "contact/creep_force.h"

namespace railsim::contact {

class Fastsim;

/// The dimensionless inputs of FASTSIM (see above).
struct NormalisedCreep {
  double a_over_b = 1.0;
  double ux = 0.0, uy = 0.0, us = 0.0;
};

/// The dimensionless outputs: Fx/(μN), Fy/(μN), Mz/(μN ℓ), ℓ = a^{1/3} b^{2/3}.
struct NormalisedForces {
  double fx = 0.0, fy = 0.0, mz = 0.0;
};

/// u's of a patch with N > 0, a, b > 0, μ > 0; `kalker` are the unreduced Kalker coefficients
/// at the patch's a/b and ν (kalker_creep_coefficients), as FASTSIM uses them.
NormalisedCreep normalise_creep(const ContactPatch& patch, const Creepages& creepages,
                                const KalkerCoefficients& kalker);

/// The forces on the wheel from the dimensionless ones, for the same patch.
CreepForces denormalise_forces(const ContactPatch& patch, const NormalisedForces& forces);

/// Direct FASTSIM at dimensionless inputs: `fastsim` evaluated on a reference patch with the
/// given a/b and creepages chosen to give these u's.
/// ℓ = a^{1/3} b^{2/3}, the moment's length scale.
double moment_length(double a, double b);

NormalisedForces fastsim_normalised(const Fastsim& fastsim, const NormalisedCreep& input);

}  // namespace railsim::contact

// Hertz normal contact of two bodies with principal curvatures in the rolling (x) and lateral
// (y) directions: semi-axes a (along x) and b, approach and peak pressure.
//
// Model: two elastic half-spaces of the same material (E, ν), surface gap z = A x² + B y² with
// A = curvature_x / 2, B = curvature_y / 2 (paper §3, "the Hertz method"). Writing
// E* = E / (2 (1 − ν²)), the exact solution is, with e² = 1 − (short/long)² and the complete
// elliptic integrals K(e), E(e) of modulus e:
//   B_large / A_small = [E(e)/(1 − e²) − K(e)] / [K(e) − E(e)]          (solved for e)
//   long³ = 3 N (K − E) / (2π e² E* A_small),  short = long √(1 − e²)
//   approach = 3 N K / (2π long E*),           p0 = 3 N / (2π a b).
// The long axis lies along the direction of the smaller curvature sum; `a` is always the
// semi-axis along x (rolling direction), whatever its size.
//
// Equivalently (Timoshenko–Goodier): long = m c, short = n c, approach = r d with
// c = [3 N / (4 E* (A + B))]^{1/3}, d = [(3 N / (4 E*))² (A + B)]^{1/3}; m, n, r depend only on
// the ratio B_large / A_small. hertz_ellipse() reads m, n, r from a table in ln(ratio) built once
// (thread-safe, about 2 ms: 513 nodes, each solved from its neighbour in a few elliptic-integral
// evaluations) and interpolated by cubic Hermite, relative error below 1e-8 for ratios up to 1e6
// (tested), and falls back to the exact solve beyond; hertz_ellipse_exact() always solves.
#pragma once

namespace railsim::contact {

struct HertzInput {
  /// Sum of both bodies' principal curvatures in the rolling direction [1/m] (for a wheel on
  /// a straight rail: 1/r of the wheel in its rolling plane). Convex is positive.
  double curvature_x = 0.0;
  /// Sum of both bodies' curvatures in the lateral direction [1/m]: wheel transverse
  /// (negative where the profile is concave) plus rail transverse. Convex is positive.
  double curvature_y = 0.0;
  double normal_force = 0.0;       ///< N [N]
  double youngs_modulus = 2.1e11;  ///< E of both bodies [Pa]
  double poisson = 0.28;           ///< ν of both bodies [-]
};

struct HertzEllipse {
  double a = 0.0;         ///< semi-axis along the rolling direction [m]
  double b = 0.0;         ///< lateral semi-axis [m]
  double approach = 0.0;  ///< mutual approach of distant points [m]
  double p0 = 0.0;        ///< peak pressure [Pa]
};

/// Hertz's dimensionless coefficients for a curvature ratio B_large / A_small ≥ 1.
struct HertzCoefficients {
  double m = 1.0;  ///< long semi-axis / c
  double n = 1.0;  ///< short semi-axis / c
  double r = 1.0;  ///< approach / d
};

/// Exact m, n, r (elliptic-integral solve). Throws std::invalid_argument for a ratio < 1 or
/// > 1e12.
HertzCoefficients hertz_coefficients_exact(double curvature_ratio);
/// Tabulated m, n, r (exact beyond the table). Throws std::invalid_argument for ratio < 1.
HertzCoefficients hertz_coefficients(double curvature_ratio);

/// Fast path (tabulated coefficients). Throws std::invalid_argument for a non-positive
/// curvature sum, a negative load, E ≤ 0 or ν outside [0, 0.5). N = 0 gives a point contact.
HertzEllipse hertz_ellipse(const HertzInput& input);
/// The same with the exact solve.
HertzEllipse hertz_ellipse_exact(const HertzInput& input);

}  // namespace railsim::contact

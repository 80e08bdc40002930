// Slopes at the nodes of a function sampled on a uniform grid, from finite differences of the
// samples of one smooth stretch only (so that a jump next to the stretch does not leak into
// them), for cubic Hermite interpolation between the nodes.
#pragma once

#include <cstddef>

namespace railsim::contact {

/// d f/dx at the n nodes f[0], f[stride], …, f[(n − 1)·stride] sampled at step h, written to
/// df[0], df[stride], …: fourth-order central differences, fourth-order one-sided ones at the
/// two nodes next to each end (n ≥ 5); second order for n = 3, 4; the chord for n = 2; zero for
/// a single node.
void node_slopes(const double* f, std::size_t stride, std::size_t n, double h, double* df);

}  // namespace railsim::contact

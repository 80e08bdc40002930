#include "contact/node_slopes.h"

namespace railsim::contact {

void node_slopes(const double* f, std::size_t stride, std::size_t n, double h, double* df) {
  const auto F = [&](std::size_t i) { return f[i * stride]; };
  const auto D = [&](std::size_t i) -> double& { return df[i * stride]; };
  if (n == 0) return;
  if (n == 1) {
    D(0) = 0.0;
    return;
  }
  if (n == 2) {
    D(0) = D(1) = (F(1) - F(0)) / h;
    return;
  }
  const std::size_t m = n - 1;
  if (n < 5) {  // second order
    D(0) = (-3.0 * F(0) + 4.0 * F(1) - F(2)) / (2.0 * h);
    D(m) = (3.0 * F(m) - 4.0 * F(m - 1) + F(m - 2)) / (2.0 * h);
    for (std::size_t i = 1; i < m; ++i) D(i) = (F(i + 1) - F(i - 1)) / (2.0 * h);
    return;
  }
  const double w = 1.0 / (12.0 * h);
  // One-sided fourth-order differences at both ends and their neighbours.
  D(0) = w * (-25.0 * F(0) + 48.0 * F(1) - 36.0 * F(2) + 16.0 * F(3) - 3.0 * F(4));
  D(1) = w * (-3.0 * F(0) - 10.0 * F(1) + 18.0 * F(2) - 6.0 * F(3) + F(4));
  D(m) = w * (25.0 * F(m) - 48.0 * F(m - 1) + 36.0 * F(m - 2) - 16.0 * F(m - 3) + 3.0 * F(m - 4));
  D(m - 1) = w * (3.0 * F(m) + 10.0 * F(m - 1) - 18.0 * F(m - 2) + 6.0 * F(m - 3) - F(m - 4));
  // Central: f' ≈ (f₋₂ − 8 f₋₁ + 8 f₁ − f₂) / (12 h).
  for (std::size_t i = 2; i + 2 <= m; ++i) {
    D(i) = w * (F(i - 2) - 8.0 * F(i - 1) + 8.0 * F(i + 1) - F(i + 2));
  }
}

}  // namespace railsim::contact

// FASTSIM from a table (see fastsim_table.h).
#include "contact/fastsim_table.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "contact/data_path.h"
#include "contact/linear_creep.h"

namespace railsim::contact {

std::string fastsim_table_path() {
  const char* env = std::getenv("RAILSIM_FASTSIM_TABLE");
  return env != nullptr && *env != '\0' ? env : data_path("fastsim_table.bin");
}

const FastsimTableData& shared_fastsim_table() {
  static const FastsimTableData table = load_fastsim_table(fastsim_table_path());
  return table;
}

FastsimTable::FastsimTable(int cells_x, int strips_y) : direct_(cells_x, strips_y) {
  const FastsimTableData& t = shared_fastsim_table();
  if (t.cells_x == cells_x && t.strips_y == strips_y) table_ = &t;
}

bool FastsimTable::tabulated(const ContactPatch& p) const {
  if (table_ == nullptr || p.normal_force <= 0.0 || p.a <= 0.0 || p.b <= 0.0 || p.mu <= 0.0) {
    return false;
  }
  const double ratio = p.a / p.b;
  return ratio >= table_->axes.ratio_min && ratio <= table_->axes.ratio_max;
}

namespace {

// The nodes lower−1 … lower+2 of one axis and their weights at fraction t of cell `lower`.
struct AxisWeights {
  int index[4];
  double weight[4];
};

// Linear: only nodes lower and lower+1 weigh.
AxisWeights linear_weights(double t, int lower) {
  return {{lower, lower, lower + 1, lower + 1}, {0.0, 1.0 - t, t, 0.0}};
}

// Catmull–Rom (cubic Hermite with central-difference slopes; C1 across nodes). At an end of
// the axis the missing node is the linear extrapolation of the two beside it, so the weights
// move onto those two and a straight line is still reproduced.
AxisWeights catmull_rom_weights(double t, int lower, int nodes) {
  const double t2 = t * t, t3 = t2 * t;
  AxisWeights a{{lower - 1, lower, lower + 1, lower + 2},
                {0.5 * (-t3 + 2.0 * t2 - t), 0.5 * (3.0 * t3 - 5.0 * t2 + 2.0),
                 0.5 * (-3.0 * t3 + 4.0 * t2 + t), 0.5 * (t3 - t2)}};
  if (a.index[0] < 0) {  // v(−1) = 2 v(0) − v(1)
    a.weight[1] += 2.0 * a.weight[0];
    a.weight[2] -= a.weight[0];
    a.weight[0] = 0.0;
    a.index[0] = lower;
  }
  if (a.index[3] > nodes - 1) {  // v(n) = 2 v(n−1) − v(n−2)
    a.weight[2] += 2.0 * a.weight[3];
    a.weight[1] -= a.weight[3];
    a.weight[3] = 0.0;
    a.index[3] = lower + 1;
  }
  return a;
}

}  // namespace

NormalisedForces interpolate_fastsim_table(const FastsimTableData& table,
                                           const NormalisedCreep& input) {
  const FastsimTableAxes& axes = table.axes;
  const FoldedCreep folded = fold_creep(input);
  const GridPoint g = grid_point(axes, folded.creep);
  // Lower node and fraction along each axis (the upper end belongs to the last cell).
  const double coordinate[4] = {g.ratio, g.magnitude, g.direction, g.spin};
  const int nodes[4] = {axes.ratio_nodes, axes.magnitude_nodes, axes.direction_nodes,
                        axes.spin_nodes};
  constexpr int kMagnitude = 1;  // the axis along which the force bends into saturation
  AxisWeights axis[4];
  for (int d = 0; d < 4; ++d) {
    const double c = std::clamp(coordinate[d], 0.0, nodes[d] - 1.0);
    const int lower = std::min(static_cast<int>(c), nodes[d] - 2);
    axis[d] = d == kMagnitude ? catmull_rom_weights(c - lower, lower, nodes[d])
                              : linear_weights(c - lower, lower);
  }
  const float* data = table.data();
  double sum[3] = {0.0, 0.0, 0.0};
  for (int i = 0; i < 4; ++i) {
    if (axis[0].weight[i] == 0.0) continue;
    for (int j = 0; j < 4; ++j) {
      if (axis[1].weight[j] == 0.0) continue;
      const double w_ij = axis[0].weight[i] * axis[1].weight[j];
      for (int k = 0; k < 4; ++k) {
        if (axis[2].weight[k] == 0.0) continue;
        const double w_ijk = w_ij * axis[2].weight[k];
        const float* v =
            data + table.offset(axis[0].index[i], axis[1].index[j], axis[2].index[k], 0);
        for (int l = 1; l < 3; ++l) {  // along spin: linear, nodes index[1] and index[2]
          const double w = w_ijk * axis[3].weight[l];
          const float* node = v + 3 * static_cast<std::size_t>(axis[3].index[l]);
          for (int c = 0; c < 3; ++c) sum[c] += w * node[c];
        }
      }
    }
  }
  NormalisedForces f{folded.sign_x * g.s * sum[0], folded.sign_y * g.s * sum[1],
                     folded.sign_y * g.s * sum[2]};
  // Interpolating F/s and multiplying by s can overshoot the Coulomb bound by a few 1e-4
  // where F is flat at μN; FASTSIM never exceeds it, so neither does the table.
  const double magnitude2 = f.fx * f.fx + f.fy * f.fy;
  if (magnitude2 > 1.0) {
    const double scale = 1.0 / std::sqrt(magnitude2);
    f.fx *= scale;
    f.fy *= scale;
  }
  return f;
}

NormalisedForces FastsimTable::lookup(const NormalisedCreep& input) const {
  return interpolate_fastsim_table(*table_, input);
}

CreepForces FastsimTable::compute(const ContactPatch& patch, const Creepages& creepages) const {
  check_contact_patch(patch);
  const bool finite =
      std::isfinite(creepages.xi) && std::isfinite(creepages.eta) && std::isfinite(creepages.phi);
  if (!finite || !tabulated(patch)) return direct_.compute(patch, creepages);
  const KalkerCoefficients kalker = kalker_creep_coefficients(patch.a / patch.b, patch.poisson);
  const NormalisedCreep u = normalise_creep(patch, creepages, kalker);
  constexpr double kHuge = 1e150;  // beyond this u² would overflow in the coordinates
  if (!(std::abs(u.ux) + std::abs(u.uy) + std::abs(u.us) < kHuge)) {
    return direct_.compute(patch, creepages);
  }
  CreepForces out = denormalise_forces(patch, lookup(u));
  out.kalker = kalker;
  return out;
}

}  // namespace railsim::contact

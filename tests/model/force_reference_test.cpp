// Oracles: two routes to one quantity, and a counting guard.
// - The force VehicleSystem::force() returns (precomputed primary couplings, t- and y-caches)
//   must equal a straightforward evaluation written out here from the definitions of
//   model/suspension.h: for every element the full force −Gᵀ(k∘G q + b∘G q̇) with the wheelsets'
//   z and roll filled in from the contact table, minus what the 34-DOF K and B hold
//   (−K_ext q₀ − B_ext q̇₀, q₀ without the held coordinates), plus the contact forces the system
//   reports; and F_zp = preload + k_z (G q)_z + b_z (G q̇)_z. Straight track (no track input,
//   no curve loads), the wheelsets displaced so that z and roll are not zero. Fails if a
//   coupling vector, a held coordinate or a sign is wrong, or an element is dropped.
// - Caches: force() at the same t for two states, or at the same y with different rates,
//   must give bit for bit what a fresh system gives for the second call alone. Fails if
//   anything state-dependent is kept across calls.
// - No heap allocation in force(), force_jacobians() or channels(): global operator new and
//   malloc (which Eigen's dynamic matrices use) are counted while they run (after one warm-up
//   call each), on a perfect track and on one whose gauge varies (tables at several gauges);
//   the counter is first checked to see an Eigen temporary and a std::string.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

#include "model/vehicle_system.h"
#include "support/paper_vehicle.h"

namespace {
std::atomic<long> g_allocations{0};
std::atomic<bool> g_counting{false};
}  // namespace

// The replacements pair malloc with free; GCC cannot see that they replace the library's pair.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

void* operator new(std::size_t size) {
  if (g_counting) ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

#if defined(__SANITIZE_ADDRESS__)
// Under AddressSanitizer malloc and free are the sanitizer's own and must stay paired: the
// allocations are counted through its allocation hook (declared in
// <sanitizer/allocator_interface.h>, which GCC does not install; the function is libasan's).
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*malloc_hook)(const volatile void*,
                                                                             std::size_t),
                                                         void (*free_hook)(const volatile void*));
namespace {
void count_allocation(const volatile void*, std::size_t) {
  if (g_counting) ++g_allocations;
}
void ignore_free(const volatile void*) {}
// Both hooks must be given (the sanitizer installs neither otherwise and returns 0).
const int g_hook_installed =
    __sanitizer_install_malloc_and_free_hooks(count_allocation, ignore_free);
}  // namespace
#else
// glibc: malloc counted, served by the library's own allocator (free stays the library's).
extern "C" void* __libc_malloc(std::size_t size) noexcept;
extern "C" void* malloc(std::size_t size) noexcept {
  if (g_counting) ++g_allocations;
  return __libc_malloc(size);
}
#endif

namespace railsim::model {
namespace {

void displaced_state(const VehicleModel& model, Eigen::VectorXd& X, Eigen::VectorXd& V) {
  const int n = model.dof_count();
  X = Eigen::VectorXd::Zero(n);
  V = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < n; ++i) {  // every DOF moved a little, differently
    X(i) = 1e-4 * std::sin(1.0 + 0.7 * i);
    V(i) = 1e-3 * std::cos(0.3 + 1.1 * i);
  }
  for (int k = 1; k <= model.wheelset_count(); ++k) {
    X(model.dof_index("ws" + std::to_string(k) + ".y")) = 0.0011 * k - 0.0023;
    V(model.dof_index("ws" + std::to_string(k) + ".y")) = 0.01 * k;
  }
}

TEST(ForceReference, EqualsElementByElementEvaluation) {
  const VehicleModel model(testing::parse_paper_vehicle(testing::paper_vehicle_json()),
                           testing::straight_track(), 20.0);
  VehicleSystem system(model, 100.0);
  Eigen::VectorXd X, V, f(model.dof_count());
  displaced_state(model, X, V);
  system.force(0.5, X, V, f);
  const int bodies = static_cast<int>(model.bodies().size());
  const int wheelsets = model.wheelset_count();

  // Extended coordinates q, q̇ (42): the DOF, and the wheelsets' held z, roll.
  const int n = bodies * kCoordinatesPerBody;
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(n), qd0 = q0;
  for (int i = 0; i < bodies; ++i) {
    for (int c = 0; c < kCoordinatesPerBody; ++c) {
      const int d = model.bodies()[i].dof[c];
      if (d >= 0) q0(i * 6 + c) = X(d), qd0(i * 6 + c) = V(d);
    }
  }
  Eigen::VectorXd q = q0, qd = qd0;
  for (int k = 0; k < wheelsets; ++k) {
    const auto& table = *model.contact(k).table;
    const double dy = table.step();
    const double y = X(model.bodies()[k].dof[kY]), vy = V(model.bodies()[k].dof[kY]);
    const auto g = table.at(y), lo = table.at(y - dy), hi = table.at(y + dy);
    q(k * 6 + kZ) = -(g.lift - model.centred_geometry(k).lift);
    q(k * 6 + kRoll) = g.roll - model.centred_geometry(k).roll;
    qd(k * 6 + kZ) = -(hi.lift - lo.lift) / (2 * dy) * vy;
    qd(k * 6 + kRoll) = (hi.roll - lo.roll) / (2 * dy) * vy;
    ASSERT_NE(q(k * 6 + kRoll), 0.0);
  }
  Eigen::VectorXd fe = model.stiffness_extended() * q0 + model.damping_extended() * qd0;
  std::vector<std::array<double, 2>> Fzp(wheelsets);
  for (const SuspensionElement& e : model.elements()) {
    Eigen::Matrix<double, 12, 1> qe, qde;
    qe << q.segment<6>(e.body_a * 6), q.segment<6>(e.body_b * 6);
    qde << qd.segment<6>(e.body_a * 6), qd.segment<6>(e.body_b * 6);
    // The paper's elements are translational, in vehicle axes: G_t alone.
    ASSERT_TRUE(e.k_r.isZero(0.0) && e.b_r.isZero(0.0) && e.R.isIdentity(0.0)) << e.name;
    const Eigen::Vector3d d = e.G_t * qe, v = e.G_t * qde;
    const Eigen::Matrix<double, 12, 1> gen =
        -e.G_t.transpose() * (e.k_t.cwiseProduct(d) + e.b_t.cwiseProduct(v));
    fe.segment<6>(e.body_a * 6) += gen.head<6>();
    fe.segment<6>(e.body_b * 6) += gen.tail<6>();
    if (e.body_a < wheelsets) {
      Fzp[e.body_a][e.point.y() < 0 ? 0 : 1] =
          e.preload_t.z() + e.k_t.z() * d.z() + e.b_t.z() * v.z();
    }
  }
  for (int k = 0; k < wheelsets; ++k) {
    const WheelsetState& st = system.wheelset_state(k);
    ASSERT_EQ(st.loads.count, 2) << k;
    EXPECT_EQ(st.loads.arm[0], -1.0);  // a_p: half Table 4's 2 m
    EXPECT_EQ(st.loads.arm[1], 1.0);
    fe(k * 6 + kX) += st.generalized[0];
    fe(k * 6 + kY) += st.generalized[1];
    fe(k * 6 + kPitch) += st.generalized[2];
    fe(k * 6 + kYaw) += st.generalized[3];
    EXPECT_NEAR(st.loads.F[0], Fzp[k][0], 1e-9 * std::abs(Fzp[k][0])) << k;
    EXPECT_NEAR(st.loads.F[1], Fzp[k][1], 1e-9 * std::abs(Fzp[k][1])) << k;
  }
  const double scale = fe.cwiseAbs().maxCoeff();
  for (int i = 0; i < bodies; ++i) {
    for (int c = 0; c < kCoordinatesPerBody; ++c) {
      const int d = model.bodies()[i].dof[c];
      if (d < 0) continue;
      // Straight track: −(B, K held parts) is the only other term of M Ẍ = −B Ẋ − K X + f.
      EXPECT_NEAR(f(d), fe(i * 6 + c), 1e-12 * scale) << model.dof_names()[d];
    }
  }
}

TEST(ForceReference, CachesKeepNoStateDependence) {
  const VehicleModel model(testing::parse_paper_vehicle(testing::paper_vehicle_json()),
                           testing::straight_track(), 20.0);
  const int n = model.dof_count();
  Eigen::VectorXd X, V, X2, V2, f1(n), f2(n), f3(n);
  displaced_state(model, X, V);
  X2 = 1.3 * X;
  V2 = V;
  V2(model.dof_index("ws2.y")) = -0.02;  // same y as the next call's, other rate
  VehicleSystem warm(model, 100.0), fresh(model, 100.0);
  warm.force(0.25, X, V, f1);
  warm.force(0.25, X2, V2, f2);  // same t, other state
  fresh.force(0.25, X2, V2, f3);
  for (int i = 0; i < n; ++i) EXPECT_EQ(f2(i), f3(i)) << model.dof_names()[i];
  warm.force(0.25, X2, V, f2);  // same y, other rates
  fresh.force(0.25, X2, V, f3);
  for (int i = 0; i < n; ++i) EXPECT_EQ(f2(i), f3(i)) << model.dof_names()[i];
}

// force(), force_jacobians() and channels() after a warm-up allocate nothing.
void expect_no_allocation(const VehicleModel& model, const char* label) {
  VehicleSystem system(model, 100.0);
  Eigen::VectorXd X, V, f(model.dof_count());
  displaced_state(model, X, V);
  system::SparseMatrix dX = system.force_jacobian_pattern(), dV = dX;
  std::vector<double> out(system.channel_names().size());
  system.force(0.1, X, V, f);  // warm-up: one-time tables
  system.force_jacobians(0.1, X, V, dX, dV);
  system.channels(0.1, X, V, out);
  const Eigen::VectorXd X2 = 1.01 * X;
  g_allocations = 0;
  g_counting = true;
  system.force(0.2, X, V, f);
  system.force(0.2, X2, V, f);
  system.force_jacobians(0.3, X, V, dX, dV);
  system.channels(0.4, X, V, out);
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0) << label;
}

TEST(ForceReference, NoHeapAllocationPerEvaluation) {
#if defined(__SANITIZE_ADDRESS__)
  ASSERT_NE(g_hook_installed, 0) << "AddressSanitizer's allocation hook was not installed";
#endif
  {  // the counter sees both routes
    g_allocations = 0;
    g_counting = true;
    const Eigen::VectorXd v = Eigen::VectorXd::Constant(100, 1.0);
    const std::string s(100, 'x');
    g_counting = false;
    ASSERT_GE(g_allocations.load(), 2) << v.sum() << s;
  }
  for (const char* creep : {"linear", "fastsim"}) {
    nlohmann::json j = testing::paper_vehicle_json();
    j["contact"]["creep_model"] = creep;
    const VehicleModel model(testing::parse_paper_vehicle(j), testing::straight_track(), 20.0);
    expect_no_allocation(model, creep);
  }
  // A track whose gauge varies (tables at several gauges, contact/gauge_geometry_tables.h).
  std::vector<IrregularitySample> samples(400);
  for (std::size_t i = 0; i < samples.size(); ++i) samples[i].gauge = 0.002 * std::sin(0.3 * i);
  Track track = testing::straight_track();
  track.set_irregularity(TrackIrregularity(0.0, 0.5, samples));
  const auto [lo, hi] = track.irregularity().extent(IrregularityComponent::kGauge);
  const nlohmann::json j = testing::paper_vehicle_json();
  const nlohmann::json track_json = {{"irregularities", nlohmann::json::object()}};
  const solver::JsonSection blamed{track_json, "track.json", "/track"};
  const std::string file = testing::paper_vehicle_path();
  const VehicleModel model(
      solver::parse_vehicle({j.at("vehicle"), file, "/vehicle"},
                            {j.at("contact"), file, "/contact"}, true, {lo, hi, &blamed}),
      std::move(track), 20.0);
  expect_no_allocation(model, "varying gauge");
}

}  // namespace
}  // namespace railsim::model

// The buckled string's geometry and its reading: the lateral angle's convention (from
// the low side, clockwise looking downhole, unwrapped), the reference where the hole is
// vertical, the buckling state and intervals from the angle, the imperfection, and the
// lock-up decision from the WOB transfer.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "buckled_shape.h"
#include "imperfection.h"
#include "lockup_analysis.h"
#include "multibody_test_support.h"

namespace tdsim::multibody {
namespace {

using testing::Plugins;
constexpr double kPi = std::numbers::pi;

// Horizontal hole heading north (tangent +north, the low side +tvd).
const char* kHorizontal = R"(
name: horizontal north
well:
  survey:
    stations: [[0, 90, 0], [60, 90, 0]]
  hole:
    - {name: open hole, to_md: 60, diameter: 0.2159, friction: 0.0}
fluid: {density: 1100}
string:
  - {name: drill pipe, length: fill, od: 0.127, id: 0.1086, linear_mass: 31.2, joint_length: 9.4}
operations:
  - {name: push, type: slide_drilling, wob: 10000, rop: "10 m/h"}
)";

// Vertical to 30 m, then building towards east.
const char* kJ = R"(
name: j well
well:
  survey:
    stations: [[0, 0, 0], [30, 0, 0], [60, 30, 90]]
  hole:
    - {name: open hole, to_md: 60, diameter: 0.2159, friction: 0.0}
fluid: {density: 1100}
string:
  - {name: drill pipe, length: fill, od: 0.127, id: 0.1086, linear_mass: 31.2, joint_length: 9.4}
operations:
  - {name: push, type: slide_drilling, wob: 10000, rop: "10 m/h"}
)";

// Moves every frame origin (and node 2 with the next one) to offset r at angle phi(md)
// from the reference direction `low`, about the tangent (the hole is straight).
void place_on_circle(const MultibodyModel& m, double r, const std::function<double(double)>& phi, const V3<double>& low,
                     const V3<double>& right, AlignedVector& x) {
  std::vector<V3<double>> shift(m.beam_count() + 1);
  for (int i = 0; i <= m.beam_count(); ++i) {
    const double a = phi(m.node_md[i]);
    shift[i] = add(scale(r * std::cos(a), low), scale(r * std::sin(a), right));
  }
  for (int i = 0; i < m.beam_count(); ++i) {
    double* q = x.data() + m.offsets[i];
    for (int k = 0; k < 3; ++k) q[k] += shift[i][k];
    const V3<double> du = mul_t(m.beams[i].orientation(q), sub(shift[i + 1], shift[i]));
    for (int k = 0; k < 3; ++k) q[6 + k] += du[k];
  }
}

std::vector<NodeGeometry> geometry_at(const testing::TestModel& t, const AlignedVector& x, double tension) {
  SystemAssembly sys(t.model, 1);
  const AlignedVector zero(sys.size(), 0.0);
  sys.evaluate(x.data(), zero.data(), zero.data(), false, 0.0, 0.0, 1.0);
  return node_geometry(sys, x, std::vector<double>(t.model.beam_count() + 1, tension));
}

TEST(MultibodyBuckledShape, LateralAngleIsFromTheLowSideClockwiseLookingDownholeAndUnwrapped) {
  Plugins plugins;
  ModelOptions mo;
  mo.beams_per_joint = 4;
  auto t = testing::make_model(kHorizontal, mo, plugins);
  // Looking downhole (north) the low side (down) is at six o'clock; clockwise from there is
  // nine o'clock: west (-east). So a node moved west is at +90 degrees.
  const V3<double> low{0.0, 0.0, 1.0}, clockwise{0.0, -1.0, 0.0};
  AlignedVector x = t->model.initial_state;
  place_on_circle(
      t->model, 0.03, [](double) { return 0.5 * kPi; }, low, clockwise, x);
  for (const NodeGeometry& g : geometry_at(*t, x, -1e4)) {
    if (g.md == 0.0) continue;  // the held top stays on the axis
    EXPECT_NEAR(g.angle, 0.5 * kPi, 1e-6) << g.md;
    EXPECT_NEAR(g.offset, 0.03, 1e-6) << g.md;
  }
  // Three full turns clockwise along the string: the angle is unwrapped to 3 x 360.
  x = t->model.initial_state;
  place_on_circle(
      t->model, 0.03, [](double s) { return 6.0 * kPi * s / 60.0; }, low, clockwise, x);
  const std::vector<NodeGeometry> g = geometry_at(*t, x, -1e4);
  EXPECT_NEAR(g.back().angle - g[1].angle, 6.0 * kPi * (g.back().md - g[1].md) / 60.0, 1e-6);
}

TEST(MultibodyBuckledShape, VerticalNodesTakeTheLowSideOfTheNearestInclinedNode) {
  const std::vector<double> md{0.0, 10.0, 20.0, 30.0, 40.0};
  const double inc = 0.3;  // rad, towards east
  const std::vector<V3<double>> tangent{
      {0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, std::sin(inc), std::cos(inc)}, {0, std::sin(inc), std::cos(inc)}};
  const std::vector<V3<double>> low = low_sides(md, tangent);
  // Inclined towards east: the low side is the floor of the hole, down and west (normal
  // to the tangent, the direction of most depth).
  const V3<double> floor{0.0, -std::cos(inc), std::sin(inc)};
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(low[3][k], floor[k], 1e-12);
  // The vertical nodes: that direction made normal to the vertical: west.
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(low[i][0], 0.0, 1e-12);
    EXPECT_NEAR(low[i][1], -1.0, 1e-12);
    EXPECT_NEAR(low[i][2], 0.0, 1e-12);
  }
  // No inclined node at all: north.
  const std::vector<V3<double>> all_vertical = low_sides({0.0, 10.0}, {{0, 0, 1}, {0, 0, 1}});
  EXPECT_NEAR(all_vertical[0][0], 1.0, 1e-12);
}

TEST(MultibodyBuckledShape, VerticalSectionAngleIsMeasuredFromTheBuildDirection) {
  Plugins plugins;
  ModelOptions mo;
  mo.beams_per_joint = 2;
  auto t = testing::make_model(kJ, mo, plugins);
  // In the vertical part the reference is the build's low side, west (the hole kicks off
  // towards east). Looking down (+tvd), clockwise from west is north: a node moved north
  // is at +90 degrees.
  AlignedVector x = t->model.initial_state;
  place_on_circle(
      t->model, 0.03, [](double) { return 0.0; }, V3<double>{1, 0, 0}, V3<double>{0, 1, 0}, x);
  int checked = 0;
  for (const NodeGeometry& g : geometry_at(*t, x, -1e4))
    if (g.md > 1.0 && g.md < 29.0) {
      EXPECT_NEAR(g.angle, 0.5 * kPi, 1e-3) << g.md;
      ++checked;
    }
  EXPECT_GT(checked, 3);
}

std::vector<NodeGeometry> synthetic(int n, double spacing, const std::function<double(double)>& angle,
                                    double compression, double EI) {
  std::vector<NodeGeometry> nodes(n);
  for (int i = 0; i < n; ++i) {
    nodes[i].md = i * spacing;
    nodes[i].angle = angle(nodes[i].md);
    nodes[i].offset = 0.04;
    nodes[i].compression = compression;
    nodes[i].EI = EI;
  }
  return nodes;
}

TEST(MultibodyBuckledShape, StateFromTheAngle) {
  const double EI = 1.23e6, F = 3e5, s = 1.0;
  // Straight on the low side (a little noise): none.
  auto straight = synthetic(
      100, s, [](double md) { return 1e-4 * std::sin(md); }, F, EI);
  EXPECT_TRUE(classify_buckling(straight).empty());
  for (const NodeGeometry& g : straight) EXPECT_EQ(g.state, BucklingState::None);
  // A slow drift of the low side (a turning hole, 30 degrees over 100 m): none.
  auto drift = synthetic(
      100, s, [](double md) { return 0.5236 * md / 100.0; }, F, EI);
  EXPECT_TRUE(classify_buckling(drift).empty());
  // Swinging +-40 degrees with a 20 m wave: sinusoidal, wavelength 20 m, no turns.
  auto wave = synthetic(
      101, s, [](double md) { return 0.7 * std::sin(2.0 * kPi * md / 20.0); }, F, EI);
  const auto sin_iv = classify_buckling(wave);
  ASSERT_EQ(sin_iv.size(), 1u);
  EXPECT_EQ(sin_iv[0].state, BucklingState::Sinusoidal);
  EXPECT_NEAR(sin_iv[0].pitch, 20.0, 3.0);
  EXPECT_EQ(sin_iv[0].turns, 0.0);
  // Winding with a 15 m pitch: helical, pitch 15 m, 100 / 15 turns.
  auto helix = synthetic(
      101, s, [](double md) { return 2.0 * kPi * md / 15.0; }, F, EI);
  const auto hel_iv = classify_buckling(helix);
  ASSERT_EQ(hel_iv.size(), 1u);
  EXPECT_EQ(hel_iv[0].state, BucklingState::Helical);
  EXPECT_NEAR(hel_iv[0].pitch, 15.0, 1e-9);
  EXPECT_NEAR(hel_iv[0].turns, 100.0 / 15.0, 1e-9);
  // The same winding in tension: not buckling.
  auto pulled = synthetic(
      101, s, [](double md) { return 2.0 * kPi * md / 15.0; }, -F, EI);
  EXPECT_TRUE(classify_buckling(pulled).empty());
}

TEST(MultibodyBuckledShape, ImperfectionIsReproducibleAndOfItsAmplitude) {
  Plugins plugins;
  ModelOptions mo;
  mo.beams_per_joint = 4;
  auto t = testing::make_model(kHorizontal, mo, plugins);
  // From the axis (the plain start), the wall is 4.4 cm away: no node is brought back.
  const double amplitude = 0.01;
  AlignedVector a = t->model.initial_state, b = a, c = a;
  apply_imperfection(t->model, amplitude, 7, a);
  apply_imperfection(t->model, amplitude, 7, b);
  apply_imperfection(t->model, amplitude, 8, c);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  double largest = 0.0;
  for (const NodeGeometry& g : geometry_at(*t, a, -1e4)) largest = std::max(largest, g.offset);
  EXPECT_NEAR(largest, amplitude, 1e-9);
  AlignedVector none = t->model.initial_state;
  apply_imperfection(t->model, 0.0, 7, none);
  EXPECT_EQ(none, t->model.initial_state);
}

TEST(MultibodyBuckledShape, LockupFromTheWobTransfer) {
  const AlignedVector md{0, 10, 20, 30, 40};
  // Transfers from the top: a string that still pushes.
  LockupAnalysis free = lockup_from_transfer({3.0, 2.0, 1.5, 1.1, 1.0}, md);
  EXPECT_TRUE(free.computed);
  EXPECT_FALSE(free.locked);
  EXPECT_DOUBLE_EQ(free.top_transfer, 3.0);
  // Growing past 100 at md 10 going up from the bit: locked there.
  LockupAnalysis locked = lockup_from_transfer({900.0, 150.0, 20.0, 2.0, 1.0}, md);
  EXPECT_TRUE(locked.locked);
  EXPECT_DOUBLE_EQ(locked.md, 10.0);
  // Past the fold (the top's transfer turned negative): locked where it turned.
  LockupAnalysis fold = lockup_from_transfer({-50.0, -3.0, 5.0, 2.0, 1.0}, md);
  EXPECT_TRUE(fold.locked);
  EXPECT_DOUBLE_EQ(fold.md, 10.0);
  EXPECT_NE(fold.message.find("fold"), std::string::npos) << fold.message;
  EXPECT_NE(fold.message.find("fall by 50 N per N"), std::string::npos) << fold.message;
  // A node's own dip below zero (a curve's friction shifting with the load) while the top
  // still pushes: not locked.
  EXPECT_FALSE(lockup_from_transfer({1.5, 1.2, 1.1, -0.02, 1.0}, md).locked);
  // Non-finite numbers are a numerical failure, never a lock-up.
  LockupAnalysis broken = lockup_from_transfer({std::nan(""), 2.0, 1.0, 1.0, 1.0}, md);
  EXPECT_FALSE(broken.computed);
  EXPECT_FALSE(broken.locked);
  LockupAnalysis infinite = lockup_from_transfer({HUGE_VAL, 2.0, 1.0, 1.0, 1.0}, md);
  EXPECT_FALSE(infinite.locked);
}

}  // namespace
}  // namespace tdsim::multibody

// The three-step start (step 1: the static chain's state in multibody coordinates) is in
// axial and torsional balance: every connection carries the chain's force and torque, so
// no beam's modes are pulled by the whole tension or torque of the string.
#include <gtest/gtest.h>
#include "aligned_vector.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "eigen_sparse_solver.h"
#include "multibody_test_support.h"
#include "static_newton.h"
#include "static_start.h"

namespace tdsim::multibody {
namespace {

using testing::Plugins;

// Hanging in tension through a build and a turn, and turning (friction torque).
const char* kCase = R"(
name: static-start
well:
  survey:
    stations: [[0, 0, 0], [150, 0, 0], [400, 40, 30], [600, 60, 50]]
  hole:
    - {name: open hole, to_md: 600, diameter: 0.2159, friction: 0.3}
fluid: {density: 1200}
string:
  - {name: collars, length: 60, od: 0.1651, id: 0.0714, joint_length: 9.1}
  - {name: pipe, length: fill, od: 0.127, id: 0.1086, linear_mass: 31.2, tool_joint_od: 0.1651, joint_length: 9.1}
operations:
  - {name: rotating off bottom, type: rotate_off_bottom, rpm: 60}
)";

TEST(MultibodyStaticStart, ConnectionsCarryTheChainsForceAndTorque) {
  Plugins plugins;
  ModelOptions opt;
  opt.beams_per_joint = 1;
  auto t = testing::make_model(kCase, opt, plugins);
  const MultibodyModel& m = t->model;
  AlignedVector x = m.initial_state;
  const std::string note = start_from_static_chain(t->kase, t->kase.operations[0], t->source, m, 1, plugins.friction(),
                                                   &plugins.contact(), x);
  ASSERT_EQ(note, "");
  SystemAssembly sys(m, 1);
  const AlignedVector zero(m.size(), 0.0);
  sys.evaluate(x.data(), zero.data(), zero.data(), false, 0.0, 0.0, 1.0);
  double tension = 0.0, torque = 0.0, axial = 0.0, torsion = 0.0;
  for (int b = 0; b + 1 < m.beam_count(); ++b) {
    tension = std::max(tension, std::abs(sys.connection_loads()[b].force[2]));
    torque = std::max(torque, std::abs(sys.connection_loads()[b].moment[2]));
    const int o = m.offsets[b];
    axial = std::max(axial, std::abs(sys.forces()[o + 8]));       // node 2, along the beam
    torsion = std::max(torsion, std::abs(sys.forces()[o + 11]));  // node 2, about the beam
  }
  ASSERT_GT(tension, 1e5);  // N: the string hangs in tension
  ASSERT_GT(torque, 1e3);   // N*m: and turns against friction
  // Out of balance by about one beam's weight and friction, not by the string's tension
  // and torque (as when the connections started unloaded: 100 % of both). Measured 0.7 %
  // of the tension and 3.7 % of the torque.
  EXPECT_LT(axial, 0.02 * tension);
  EXPECT_LT(torsion, 0.1 * torque);
}

// A soft (composite, 20 GPa) string pulled out through a sharp turn at the end of a long
// hold: it stretches by metres above the turn, so that its nodes sit there metres below
// their unstretched md, where the static chain solves.
const char* kStretchCase = R"(
name: stretched start
well:
  survey:
    stations: [[0, 0, 0], [300, 0, 0], [600, 60, 0], [1200, 60, 0], [1260, 60, 40], [1500, 60, 40]]
  hole:
    - {name: open hole, to_md: 1500, diameter: 0.2159, friction: 0.3}
fluid: {density: 1100}
string:
  - {name: collars, length: 60, od: 0.1651, id: 0.0714, joint_length: 9.1}
  - {name: composite pipe, length: fill, od: 0.127, id: 0.1086, linear_mass: 31.2, E: 20e9, joint_length: 9.1}
operations:
  - {name: trip out, type: trip_out, speed: "0.3 m/s"}
)";

// Node i's offset from the hole axis (frame origins), normal to it.
V3<double> lateral_offset(const MultibodyModel& m, const AlignedVector& x, int i) {
  const int o = m.offsets[i];
  const Vec3 p{x[o], x[o + 1], x[o + 2]};
  const WellPoint wp = m.env.well->at(m.env.well->nearest_md(p, m.node_md[i]));
  V3<double> d{};
  for (int k = 0; k < 3; ++k) d[k] = x[o + k] - wp.position[k];
  const double along = d[0] * wp.tangent[0] + d[1] * wp.tangent[1] + d[2] * wp.tangent[2];
  for (int k = 0; k < 3; ++k) d[k] -= along * wp.tangent[k];
  return d;
}

// The case's model (2 beams per joint), its three-step start and the static equilibrium
// that static-newton finds from it.
struct StartAndRest {
  std::unique_ptr<testing::TestModel> t;
  AlignedVector start, rest;
};
StartAndRest start_and_rest(const char* yaml, const Plugins& plugins) {
  StartAndRest r;
  ModelOptions opt;
  opt.beams_per_joint = 2;
  r.t = testing::make_model(yaml, opt, plugins);
  const MultibodyModel& m = r.t->model;
  r.start = m.initial_state;
  EXPECT_EQ(start_from_static_chain(r.t->kase, r.t->kase.operations[0], r.t->source, m, 2, plugins.friction(),
                                    &plugins.contact(), r.start),
            "");
  r.rest = r.start;
  SystemAssembly sys(m, 1);
  auto solver = make_eigen_sparse_solver();
  const StaticNewtonReport rep = solve_static(sys, *solver, r.rest, StaticNewtonOptions{});
  EXPECT_TRUE(rep.converged) << rep.message;
  return r;
}

// Where the string crosses from the low side to the inside of the turn, the start puts
// every node on the side of the hole where the equilibrium has it: the chain's contact is
// taken at the node's stretched md. (Taken at its nominal md, the crossing came a beam
// late and a node started 50-60 degrees round the wall from its place at rest.)
TEST(MultibodyStaticStart, NodesStartOnTheSideOfTheHoleTheyRestOn) {
  Plugins plugins;
  const StartAndRest r = start_and_rest(kStretchCase, plugins);
  const MultibodyModel& m = r.t->model;
  const AlignedVector &x = r.start, &rest = r.rest;
  double stretch_at_turn = 0.0, worst = 0.0, worst_md = 0.0;
  for (int i = 1; i < m.beam_count(); ++i) {
    if (m.node_md[i] < 1150.0 || m.node_md[i] > 1320.0) continue;
    const int o = m.offsets[i];
    const Vec3 p{rest[o], rest[o + 1], rest[o + 2]};
    stretch_at_turn = std::max(stretch_at_turn, m.env.well->nearest_md(p, m.node_md[i]) - m.node_md[i]);
    const V3<double> a = lateral_offset(m, x, i), b = lateral_offset(m, rest, i);
    const double c = std::clamp(dot(a, b) / (norm3(a) * norm3(b)), -1.0, 1.0);
    const double angle = std::acos(c) * 180.0 / M_PI;
    if (angle > worst) {
      worst = angle;
      worst_md = m.node_md[i];
    }
  }
  ASSERT_GT(stretch_at_turn, 2.0);  // m: the test needs a string stretched by more than a few beams' gap
  EXPECT_LT(worst, 30.0) << "degrees, at md " << worst_md << " m; stretch " << stretch_at_turn << " m";
}

// Pulled out of a long hold through the end of a build: above the station at md 1260 the
// tension presses the string on the inside of the curve, below it its weight on the low
// side.
const char* kBuildEndCase = R"(
name: end of a build
well:
  survey:
    stations: [[0, 0, 0], [300, 0, 0], [1260, 80, 0], [3300, 80, 0]]
  hole:
    - {name: open hole, to_md: 3300, diameter: 0.2159, friction: 0.3}
fluid: {density: 1100}
string:
  - {name: collars, length: 60, od: 0.1651, id: 0.0714, joint_length: 9.1}
  - {name: drill pipe, length: fill, od: 0.1016, id: 0.0883, linear_mass: 17.9, tool_joint_od: 0.1334, joint_length: 9.41}
operations:
  - {name: trip out, type: trip_out, speed: "0.3 m/s"}
)";

// The string crosses the hole there on a free span; the start's nodes sit on the cable
// that crosses it, each within a quarter of the gap of where it comes to rest (measured
// 7.6 mm of the 82.5 mm; the chain's walls alone: 26 mm at the jump).
TEST(MultibodyStaticStart, TheStringCrossesTheHoleWhereABuildEnds) {
  Plugins plugins;
  const StartAndRest r = start_and_rest(kBuildEndCase, plugins);
  const MultibodyModel& m = r.t->model;
  double worst = 0.0, worst_md = 0.0, free_span = 0.0;
  const double gap = 0.2159 - 0.1334;  // m: wall to wall at the tool joints
  for (int i = 1; i < m.beam_count(); ++i) {
    if (m.node_md[i] < 1200.0 || m.node_md[i] > 1340.0) continue;
    const V3<double> a = lateral_offset(m, r.start, i), b = lateral_offset(m, r.rest, i);
    if (norm3(b) < 0.5 * (0.5 * gap)) free_span += m.beams[i].length();
    const double e = norm3(sub(a, b));
    if (e > worst) {
      worst = e;
      worst_md = m.node_md[i];
    }
  }
  ASSERT_GT(free_span, 5.0);  // m: at rest the string crosses the hole (the test needs it)
  EXPECT_LT(worst, 0.25 * gap) << "m, at md " << worst_md << " m; free span " << free_span << " m";
}

// erd-20km pulled out (tests/bench's length family): at the end of the build (md 1263) the
// tension (1.2 MN) presses the string on the inside of the curve with 1.6 kN/m, eleven
// times its weight below, so the cable across the hole leaves that wall 3.3 m above the
// jump and meets the low side 36 m below it; at md 2800 another lifts three nodes. The
// start takes both cables, and their nodes' friction out of the tension above them
// (3.7 kN): its hook load is then the equilibrium's within 0.1 % (measured 0.06 %; with the
// jump kept at md 1263 and the friction left in, 0.28 % high, and Newton opened the span
// one node per iteration).
TEST(MultibodyStaticStart, ItsHookLoadHasNoFrictionWhereItCrossesTheHole) {
  Plugins plugins;
  std::ifstream in(std::string(TDSIM_TEST_DATA) + "/../bench/cases/erd-20km.yaml");
  std::stringstream yaml;
  yaml << in.rdbuf();
  const int op = 2;  // trip out
  auto t = testing::make_model(yaml.str(), ModelOptions{}, plugins, op);
  const MultibodyModel& m = t->model;
  ASSERT_EQ(t->kase.operations[op].name, "trip out");
  AlignedVector x = m.initial_state;
  ASSERT_EQ(start_from_static_chain(t->kase, t->kase.operations[op], t->source, m, 1, plugins.friction(),
                                    &plugins.contact(), x),
            "");
  SystemAssembly sys(m, 1);
  const AlignedVector zero(m.size(), 0.0);
  sys.evaluate(x.data(), zero.data(), zero.data(), false, 0.0, 0.0, 1.0);
  const double start_hook = std::abs(sys.top_reaction()[2]);
  auto solver = make_eigen_sparse_solver();
  const StaticNewtonReport rep = solve_static(sys, *solver, x, StaticNewtonOptions{});
  ASSERT_TRUE(rep.converged) << rep.message;
  sys.evaluate(x.data(), zero.data(), zero.data(), false, 0.0, 0.0, 1.0);
  const double rest_hook = std::abs(sys.top_reaction()[2]);
  EXPECT_NEAR(start_hook, rest_hook, 1e-3 * rest_hook);
}

}  // namespace
}  // namespace tdsim::multibody

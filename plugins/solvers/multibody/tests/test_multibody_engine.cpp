// The engine end to end on small cases (run_operation, as the plugin runs it): closed
// forms on a vertical string, independence of the linear solver and of the thread count,
// the algorithms and the two ways of friction agreeing, clear errors for impossible choices.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "multibody_test_support.h"
#include "tdsim/errors.h"

namespace tdsim::multibody {
namespace {

using testing::Plugins;

const char* kVertical = R"(
name: short vertical
well:
  survey:
    stations: [[0, 0, 0], [400, 0, 0]]
  hole:
    - {name: casing, to_md: 400, diameter: 0.2205, friction: 0.25}
fluid: {density: 1200}
string:
  - {name: drill pipe, length: fill, od: 0.127, id: 0.1086}
operations:
  - {name: drilling, type: rotary_drilling, wob: 0, tob: "2 kN*m", rop: "10 m/h", rpm: 60, bit_depth: 300}
)";

using testing::kShortCurvedCase;

RunOptions quick(Algorithm algorithm) {
  RunOptions o;
  o.algorithm = algorithm;
  o.model.beams_per_joint = 0.5;
  o.integrator.kinetic_energy_tol = 1e-4;
  o.integrator.residual_tol = 0.1;
  o.integrator.max_time = 60.0;
  return o;
}

TEST(MultibodyEngine, VerticalStringMatchesClosedForms) {
  Plugins plugins;
  const Case c = testing::case_from_yaml(kVertical);
  const Operation& op = c.operations[0];
  RunOptions o = quick(Algorithm::Dynamic);
  o.model.beams_per_joint = 1;
  o.linear_solver =
      plugins.registry().find(TDSIM_KIND_LINEAR_SOLVER, "klu") ? "klu" : "eigen-lu";  // no klu without SuiteSparse
  const EngineResult r = run_operation(c, op, plugins.context(1), o);
  ASSERT_TRUE(r.converged) << r.message;
  const LaidComponent pipe = lay_string(c, 300).components[0];
  const double L = 300.0, w = pipe.buoyed_weight;
  EXPECT_NEAR(r.hook_load, w * L, 0.002 * w * L);
  EXPECT_NEAR(r.surface_torque, 2000.0, 0.002 * 2000.0);
  const ProfilePoint& bit = r.profile.points.back();
  ASSERT_EQ(r.profile.extra_columns[2], "twist_rad");
  const double twist = 2000.0 * L / pipe.GJ(), stretch = w * L * L / (2 * pipe.EA());
  EXPECT_NEAR(bit.extra[2], twist, 0.01 * twist);
  EXPECT_NEAR(bit.extra[3], stretch, 0.01 * stretch);
  // Tension falls linearly with depth; torque is TOB all the way (no wall contact).
  for (const ProfilePoint& p : r.profile.points) {
    EXPECT_NEAR(p.tension, w * (L - p.md), 0.003 * w * L) << p.md;
    EXPECT_NEAR(p.torque, 2000.0, 5.0) << p.md;
    EXPECT_NEAR(p.side_force, 0.0, 1e-9);
  }
  ASSERT_EQ(r.series.size(), 1u);
  EXPECT_EQ(r.series[0].name, "kinetic-energy");
  EXPECT_EQ(r.series[0].columns.size(), 3u);
  EXPECT_GT(r.series[0].rows.size(), 10u);
}

double max_rel_difference(const EngineResult& a, const EngineResult& b) {
  double d = std::abs(a.hook_load - b.hook_load) / std::abs(a.hook_load);
  d = std::max(d, std::abs(a.surface_torque - b.surface_torque) / std::abs(a.surface_torque));
  for (std::size_t i = 0; i < a.profile.points.size(); ++i) {
    d = std::max(d, std::abs(a.profile.points[i].tension - b.profile.points[i].tension) / std::abs(a.hook_load));
    d = std::max(
        d, std::abs(a.profile.points[i].side_force - b.profile.points[i].side_force) / std::max(1.0, a.max_side_force));
  }
  return d;
}

TEST(MultibodyEngine, ResultsDoNotDependOnTheLinearSolver) {
  Plugins plugins;
  const Case c = testing::case_from_yaml(kShortCurvedCase);
  std::vector<std::string> solvers;
  for (const char* s : {"klu", "banded", "eigen-lu", "umfpack"})
    if (plugins.registry().find(TDSIM_KIND_LINEAR_SOLVER, s)) solvers.push_back(s);
  solvers.push_back("block-tridiagonal");  // the engine's own
  ASSERT_GE(solvers.size(), 2u) << "need at least two linear solvers";
  RunOptions o = quick(Algorithm::Dynamic);
  o.linear_solver = solvers[0];
  const EngineResult ref = run_operation(c, c.operations[0], plugins.context(1), o);
  ASSERT_TRUE(ref.converged) << ref.message;
  EXPECT_GT(ref.max_side_force, 100.0);  // the string lies on the wall: contacts are in play
  for (std::size_t k = 1; k < solvers.size(); ++k) {
    o.linear_solver = solvers[k];
    const EngineResult r = run_operation(c, c.operations[0], plugins.context(1), o);
    ASSERT_TRUE(r.converged) << solvers[k] << ": " << r.message;
    // Rounding differs from solver to solver, so the path to rest does too; the ends agree
    // to the rest test's tolerance (1 N of out-of-balance on forces of 1e5 N).
    EXPECT_LT(max_rel_difference(ref, r), 2e-5) << solvers[k];
  }
}

TEST(MultibodyEngine, ResultsDoNotDependOnTheThreadCount) {
  Plugins plugins;
  const Case c = testing::case_from_yaml(kShortCurvedCase);
  RunOptions o = quick(Algorithm::Dynamic);
  const EngineResult one = run_operation(c, c.operations[0], plugins.context(1), o);
  const EngineResult two = run_operation(c, c.operations[0], plugins.context(2), o);
  ASSERT_TRUE(one.converged) << one.message;
  EXPECT_LE(max_rel_difference(one, two), 1e-12);
  EXPECT_EQ(one.series[0].rows.size(), two.series[0].rows.size());
}

// The same run with the heap shifted between runs: identical results. Eigen peels the
// elements of a heap vector before its first 32-byte boundary and computes them another
// way than the rest, so a product written straight into the heap's residual, or a dot
// product of a Map, rounded by where the heap had put the state: the runs above (1 and 2
// threads) then differed by 1.2e-6 or not, by what had run before them in the process.
TEST(MultibodyEngine, ResultsDoNotDependOnWhereTheHeapPutsTheState) {
  Plugins plugins;
  const Case c = testing::case_from_yaml(kShortCurvedCase);
  const RunOptions o = quick(Algorithm::Dynamic);
  const EngineResult ref = run_operation(c, c.operations[0], plugins.context(1), o);
  ASSERT_TRUE(ref.converged) << ref.message;
  std::vector<std::vector<double>> shifts;
  for (int k = 1; k <= 4; ++k) {
    shifts.emplace_back(3 * k + 1, 1.0);  // odd numbers of doubles: the next blocks move by 8 bytes
    shifts.emplace_back(1000 + 5 * k, 1.0);
    const EngineResult r = run_operation(c, c.operations[0], plugins.context(1), o);
    EXPECT_EQ(max_rel_difference(ref, r), 0.0) << k;
    EXPECT_EQ(r.series[0].rows.size(), ref.series[0].rows.size()) << k;
  }
}

TEST(MultibodyEngine, ImpossibleChoicesAreClearInputErrors) {
  Plugins plugins;
  const Case c = testing::case_from_yaml(kVertical);
  RunOptions o = quick(Algorithm::StaticNewton);
  o.model.friction_velocity = FrictionVelocity::Motion;  // a static solve has no motion
  try {
    run_operation(c, c.operations[0], plugins.context(1), o);
    FAIL() << "static-newton ran with friction from the motion";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("friction_velocity"), std::string::npos) << e.what();
  }
}

// The paper's two ways of friction on a curved well: from the operation's speed and rpm
// (second way) and from the beams' own motion, the string driven at the top (first way),
// which ends at steady motion. They agree once the artificial dampers act on the rates
// relative to the turning string (a bend fixed in space turns backwards in the spinning
// frames: without that the connection dampers alone added 5 % of torque on this case).
// Measured: hook load and torque within 0.1 %.
TEST(MultibodyEngine, FirstAndSecondWayOfFrictionAgree) {
  Plugins plugins;
  Case c = testing::case_from_yaml(kShortCurvedCase);
  Operation trip;
  trip.name = "trip out";
  trip.type = OperationType::TripOut;
  trip.speed = 0.3;
  trip.bit_depth = c.well.last_md();
  c.operations.push_back(trip);
  for (std::size_t k = 0; k < c.operations.size(); ++k) {
    SCOPED_TRACE(c.operations[k].name);
    RunOptions second = quick(Algorithm::ThreeStep), first = quick(Algorithm::ThreeStep);
    first.model.friction_velocity = FrictionVelocity::Motion;
    const EngineResult a = run_operation(c, c.operations[k], plugins.context(1), second);
    const EngineResult b = run_operation(c, c.operations[k], plugins.context(1), first);
    ASSERT_TRUE(a.converged) << a.message;
    ASSERT_TRUE(b.converged) << b.message;
    EXPECT_NE(b.message.find("first way"), std::string::npos) << b.message;
    EXPECT_NEAR(b.hook_load, a.hook_load, 5e-3 * a.hook_load);
    EXPECT_NEAR(b.surface_torque, a.surface_torque, 5e-3 * std::abs(a.surface_torque) + 5.0);
  }
}

TEST(MultibodyEngine, AllThreeAlgorithmsReachTheSameEquilibrium) {
  Plugins plugins;
  const Case c = testing::case_from_yaml(kShortCurvedCase);
  const EngineResult dyn = run_operation(c, c.operations[0], plugins.context(1), quick(Algorithm::Dynamic));
  // Three-step by the paper's integration to rest: its default, Newton's solve on the way
  // to the equilibrium, would make the comparison with static-newton no comparison.
  RunOptions integrated = quick(Algorithm::ThreeStep);
  integrated.equilibrium = Equilibrium::Integration;
  const EngineResult three = run_operation(c, c.operations[0], plugins.context(1), integrated);
  const EngineResult direct = run_operation(c, c.operations[0], plugins.context(1), quick(Algorithm::StaticNewton));
  ASSERT_TRUE(dyn.converged) << dyn.message;
  ASSERT_TRUE(three.converged) << three.message;
  ASSERT_TRUE(direct.converged) << direct.message;
  EXPECT_NEAR(three.hook_load, dyn.hook_load, 1e-3 * dyn.hook_load);
  EXPECT_NEAR(three.surface_torque, dyn.surface_torque, 1e-3 * dyn.surface_torque);
  // The issue's tolerance for static-newton against three-step is 0.5 %; the same
  // equilibrium to the residual tolerances is much closer.
  EXPECT_NEAR(direct.hook_load, three.hook_load, 1e-3 * three.hook_load);
  EXPECT_NEAR(direct.surface_torque, three.surface_torque, 1e-3 * three.surface_torque);
  // The direct solve reports its iterations as its history.
  ASSERT_FALSE(direct.series.empty());
  EXPECT_GT(direct.series[0].rows.size(), 1u);
}

}  // namespace
}  // namespace tdsim::multibody

// Longer validations of the multibody engine's post-buckling (ctest label "long", about
// 35 s on 1 thread): the public check horizontal-buckling slid with 100 kN, where the
// vertical section above the build buckles into a helix. Three-step (Park's integration
// on from the perturbed string) and static-newton (the descent solve) must reach the same
// hook load within the 0.5 % (measured: 536.80 and 536.94 kN, 0.03 %).
#include <gtest/gtest.h>

#include <cmath>

#include "multibody_test_support.h"

namespace tdsim::multibody {
namespace {

TEST(MultibodyBucklingLong, StaticNewtonAgreesWithThreeStepOnHorizontalBuckling) {
  testing::Plugins plugins;
  const Case c = load_case(std::string(TDSIM_TEST_DATA) + "/checks/horizontal-buckling.yaml");
  const Operation& slide = c.operations.at(0);
  ASSERT_EQ(slide.type, OperationType::SlideDrilling);
  RunOptions three, direct;
  three.equilibrium = Equilibrium::Integration;  // the paper's way to rest, not Newton's
  direct.algorithm = Algorithm::StaticNewton;
  const EngineResult a = run_operation(c, slide, plugins.context(1), three);
  const EngineResult b = run_operation(c, slide, plugins.context(1), direct);
  for (const EngineResult* r : {&a, &b}) {
    ASSERT_TRUE(r->converged) << r->message;
    EXPECT_FALSE(r->lockup);
    EXPECT_GE(r->stability.perturbations, 1) << r->message;  // the straight string was unstable
    EXPECT_GT(r->stability.lowest_eigenvalue, 0.0);
    ASSERT_FALSE(r->buckled_intervals.empty());
    EXPECT_EQ(r->buckled_intervals.front().state, BucklingState::Helical);
  }
  EXPECT_NEAR(b.hook_load, a.hook_load, 0.005 * a.hook_load);
  EXPECT_NEAR(b.surface_torque, a.surface_torque, 0.005 * std::abs(a.surface_torque) + 5.0);
}

}  // namespace
}  // namespace tdsim::multibody

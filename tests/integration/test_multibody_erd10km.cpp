// The multibody engine on the shipped paper-sized case (erd-10km: 2189 beams, the size of
// the paper's Table 2), through the program, with the direct static solve:
//   tdsim run --threads 2 --set models.multibody.algorithm=static-newton
// Every operation must converge and meet the soft string, the independent comparator, as
// the issue asks of its Figure 9 (3 %). The bounds here are tighter (hook load 1 %, torque
// 2 %): measured 0.03-0.4 % and 0.7-0.8 % (README, "Multibody on erd-10km"). The three-step
// integration of the same case takes minutes per operation: it runs in tests/bench.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "../support/program_runner.h"
#include "../support/result_files.h"

namespace {

using tdsim::testing::read_json;
using tdsim::testing::run_tdsim;
using tdsim::testing::scratch_dir;

TEST(MultibodyErd10km, StaticNewtonMeetsTheSoftStringOnEveryOperation) {
  const auto dir = scratch_dir("multibody-erd10km-static-newton");
  const auto r = run_tdsim(
      "run --quiet --threads 2 --out " + (dir / "out").string() + " --set models.multibody.algorithm=static-newton",
      dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto summary = read_json(dir / "out" / "summary.json");
  std::map<std::string, std::map<std::string, nlohmann::json>> by_operation;
  for (const auto& res : summary.at("results"))
    by_operation[res.at("operation").get<std::string>()][res.at("engine").get<std::string>()] = res;
  ASSERT_EQ(by_operation.size(), 3u);  // rotary drilling, rotating off bottom, trip out
  for (const auto& [operation, engines] : by_operation) {
    SCOPED_TRACE(operation);
    ASSERT_TRUE(engines.count("softstring") && engines.count("multibody"));
    const nlohmann::json& soft = engines.at("softstring");
    const nlohmann::json& multi = engines.at("multibody");
    EXPECT_TRUE(multi.at("converged").get<bool>()) << multi.value("message", "");
    const double hook = soft.at("hook_load_N"), torque = soft.at("surface_torque_Nm");
    EXPECT_NEAR(multi.at("hook_load_N").get<double>(), hook, 0.01 * std::abs(hook));
    // Trip out has no torque: 100 N*m absolute covers the rounding of a zero.
    EXPECT_NEAR(multi.at("surface_torque_Nm").get<double>(), torque, 0.02 * std::abs(torque) + 100.0);
  }
}

}  // namespace

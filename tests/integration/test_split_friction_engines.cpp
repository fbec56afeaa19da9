// An anisotropic friction law (split: other factors along and around the hole) means the
// same in every engine, because every engine gives the sliding velocity in the contact's
// own frame (friction_model.h). On s-well with the tangential factor halved, the static
// chain and the multibody engine agree with the soft string within their own
// discretisation (the public checks' tolerances: 0.5 % / 1 % and 2 % / 3 %), and the
// halving really acted (the torque is about half of the isotropic one).
#include <gtest/gtest.h>

#include <cmath>

#include "../support/program_runner.h"
#include "../support/result_files.h"

namespace {

using tdsim::testing::read_json;
using tdsim::testing::run_tdsim;

const std::string kSWell = std::string(TDSIM_TEST_DATA) + "/checks/s-well.yaml";

// Hook load and surface torque per operation name, of one engine.
std::map<std::string, std::pair<double, double>> run(const std::string& engine, double tangential_factor,
                                                     const std::string& tag) {
  const auto dir = tdsim::testing::scratch_dir("split-" + engine + "-" + tag);
  const auto r = run_tdsim({"run", kSWell, "--engine", engine, "--operation", "trip out", "--operation",
                            "rotating off bottom", "--set", "models.friction.plugin=split", "--set",
                            "models.friction.tangential_factor=" + std::to_string(tangential_factor), "--set",
                            "models.multibody.algorithm=static-newton", "--set", "models.multibody.beams_per_joint=1",
                            "--quiet", "--out", (dir / "out").string()},
                           dir);
  EXPECT_EQ(r.status, 0) << r.err;
  std::map<std::string, std::pair<double, double>> out;
  const auto summary = read_json(dir / "out" / "summary.json");
  for (const auto& res : summary["results"])
    out[res["operation"].get<std::string>()] = {res["hook_load_N"].get<double>(),
                                                res["surface_torque_Nm"].get<double>()};
  return out;
}

TEST(SplitFrictionEngines, FactorsMeanTheSameInEveryEngine) {
  const auto soft = run("softstring", 0.5, "half");
  const auto iso = run("softstring", 1.0, "iso");
  ASSERT_TRUE(soft.count("rotating off bottom") && iso.count("rotating off bottom"));
  // The tangential factor acted: half the torque of the isotropic law.
  EXPECT_NEAR(soft.at("rotating off bottom").second / iso.at("rotating off bottom").second, 0.5, 0.01);
  const struct {
    const char* engine;
    double hook, torque;
  } engines[] = {{"static-chain", 0.005, 0.01}, {"multibody", 0.02, 0.03}};
  for (const auto& e : engines) {
    SCOPED_TRACE(e.engine);
    const auto other = run(e.engine, 0.5, "half");
    for (const auto& [op, ref] : soft) {
      SCOPED_TRACE(op);
      ASSERT_TRUE(other.count(op));
      EXPECT_NEAR(other.at(op).first / ref.first, 1.0, e.hook);
      if (std::abs(ref.second) > 1.0) {
        EXPECT_NEAR(other.at(op).second / ref.second, 1.0, e.torque);
      }
    }
  }
}

}  // namespace

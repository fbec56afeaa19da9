// The public checks through the real program with the multibody engine:
//   tdsim run CASE --engine multibody --out DIR --quiet --threads 1
//         --set models.multibody.beams_per_joint=1 --set models.multibody.algorithm=...
// DIR/summary.json against tests/data/checks/expected.json with the multibody tolerances
// of tests/data/checks/README.md (hook load 2 %, torque 3 %; vertical 0.5 % and twist and
// stretch at the bit within 1 % of the closed forms, from DIR/<operation>.multibody.csv).
// On horizontal-buckling the beams buckle for real: the difference from the soft-string
// values is reported (test property and stdout), not bounded.
//
// One beam per joint (9.1 m beams) keeps the run short; the torque converges with the
// beam length (README of the engine: about 4 % low with 18 m beams in a build, within
// 0.5 % with 9 m).
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "../support/result_files.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using tdsim::testing::read_csv;
using tdsim::testing::read_json;
using tdsim::testing::slug;
using tdsim::testing::Table;

const fs::path kChecks = fs::path(TDSIM_TEST_DATA) / "checks";

std::string algorithm() {
#ifdef TDSIM_MULTIBODY_ALGORITHM
  return TDSIM_MULTIBODY_ALGORITHM;
#else
  return "three-step";
#endif
}

fs::path run_case(const std::string& name, const std::string& tag = "summary",
                  const std::string& chosen_algorithm = algorithm(), const std::string& more = "") {
  const fs::path out = fs::path(TDSIM_TEST_BINARY_DIR) / "public-checks-multibody" / (name + "-" + tag);
  fs::remove_all(out);
  const std::string command = std::string("\"") + TDSIM_PROGRAM + "\" run \"" + (kChecks / (name + ".yaml")).string() +
                              "\" --engine multibody --out \"" + out.string() +
                              "\" --quiet --threads 1 --set models.multibody.beams_per_joint=1"
                              " --set models.multibody.algorithm=" +
                              chosen_algorithm + more;
  const int status = std::system(command.c_str());
  EXPECT_EQ(status, 0) << command;
  return out;
}

class PublicChecksMultibody : public ::testing::TestWithParam<std::string> {};

TEST_P(PublicChecksMultibody, SummaryMatchesExpected) {
  const std::string name = GetParam();
  const bool vertical = name == "vertical", buckling = name == "horizontal-buckling";
  const double hook_tol = vertical ? 0.005 : 0.02, torque_tol = vertical ? 0.005 : 0.03;
  const json expected = read_json(kChecks / "expected.json").at(name);
  const fs::path out = run_case(name);
  const json summary = read_json(out / "summary.json");
  std::size_t seen = 0;
  for (const auto& r : summary.at("results")) {
    const std::string op = r.at("operation");
    SCOPED_TRACE(name + ": " + op);
    ASSERT_EQ(r.at("engine"), "multibody");
    ASSERT_TRUE(expected.contains(op));
    ++seen;
    EXPECT_TRUE(r.at("converged").get<bool>()) << r.value("message", "");
    const double hook = expected.at(op).at("hook_load_N"), torque = expected.at(op).at("surface_torque_Nm");
    const double got_hook = r.at("hook_load_N"), got_torque = r.at("surface_torque_Nm");
    const double d_hook = (got_hook - hook) / hook;
    std::cout << name << " / " << op << ": hook load " << got_hook << " N (" << 100 * d_hook << " % from " << hook
              << "), torque " << got_torque << " N*m (expected " << torque << ")\n";
    if (buckling) {
      // Real buckling: reported, not bounded.
      RecordProperty(slug(op) + "_hook_load_difference_percent", std::to_string(100 * d_hook));
      EXPECT_TRUE(std::isfinite(got_hook));
      continue;
    }
    EXPECT_NEAR(got_hook, hook, hook_tol * std::abs(hook));
    // A zero torque (no rotation) gets a small absolute allowance for the bending-twist
    // coupling of a curved string.
    EXPECT_NEAR(got_torque, torque, torque == 0.0 ? 50.0 : torque_tol * std::abs(torque));
    const Table t = read_csv(out / (slug(op) + ".multibody.csv"));
    ASSERT_FALSE(t.rows.empty());
    for (const char* c : {"contact_force_N", "lateral_offset_m", "twist_rad", "stretch_m", "bending_moment_Nm"})
      (void)t.column(c);
    EXPECT_NEAR(std::stod(t.rows.front().at(t.column("tension_N"))), got_hook, 1e-6 * std::abs(hook) + 1.0);
    // The kinetic-energy history is written beside the profile.
    EXPECT_TRUE(fs::exists(out / (slug(op) + ".multibody.kinetic-energy.csv")));
  }
  std::size_t operations = 0;
  for (const auto& [key, value] : expected.items())
    if (value.is_object() && value.contains("hook_load_N") && key != "closed_form") ++operations;
  EXPECT_EQ(seen, operations);
}

// The direct static solve of the same model against the three-step integration (the
// issue's tolerance: 0.5 % on hook load and surface torque), on all four operations of
// s-well. Measured: within 0.01 %, in 0.4-1.7 s per operation against 5-6 s.
TEST(PublicChecksMultibodyStaticNewton, AgreesWithThreeStepOnSWell) {
  // Three-step by the paper's integration to rest (its default, Newton's solve on the
  // way, would make this no comparison).
  const json three =
      read_json(run_case("s-well", "three-step", "three-step", " --set models.multibody.equilibrium=integration") /
                "summary.json");
  const json direct = read_json(run_case("s-well", "static-newton", "static-newton") / "summary.json");
  ASSERT_EQ(three.at("results").size(), direct.at("results").size());
  for (std::size_t i = 0; i < three.at("results").size(); ++i) {
    const json& a = three.at("results")[i];
    const json& b = direct.at("results")[i];
    SCOPED_TRACE(a.at("operation").get<std::string>());
    ASSERT_EQ(a.at("operation"), b.at("operation"));
    EXPECT_TRUE(b.at("converged").get<bool>()) << b.value("message", "");
    const double hook = a.at("hook_load_N"), torque = a.at("surface_torque_Nm");
    EXPECT_NEAR(b.at("hook_load_N").get<double>(), hook, 0.005 * std::abs(hook));
    EXPECT_NEAR(b.at("surface_torque_Nm").get<double>(), torque, 0.005 * std::abs(torque) + 1.0);
  }
}

INSTANTIATE_TEST_SUITE_P(Checks, PublicChecksMultibody,
                         ::testing::Values("vertical", "case-w", "s-well", "horizontal-buckling"));

TEST(PublicChecksMultibodyVertical, TwistAndStretchAtTheBit) {
  const json closed = read_json(kChecks / "expected.json").at("vertical").at("closed_form");
  const fs::path out = run_case("vertical", "closed-form");
  const Table t = read_csv(out / "rotary-drilling.multibody.csv");
  ASSERT_FALSE(t.rows.empty());
  const double twist = std::stod(t.rows.back().at(t.column("twist_rad")));
  const double stretch = std::stod(t.rows.back().at(t.column("stretch_m")));
  const double twist_expected = closed.at("twist_at_bit_rad"), stretch_expected = closed.at("stretch_at_bit_m");
  EXPECT_NEAR(twist, twist_expected, 0.01 * twist_expected);
  EXPECT_NEAR(stretch, stretch_expected, 0.01 * stretch_expected);
}

}  // namespace

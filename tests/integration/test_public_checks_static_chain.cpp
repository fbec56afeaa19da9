// The public checks through the real program: every case of tests/data/checks run as
//   tdsim run CASE --engine static-chain --out DIR --quiet
// and its DIR/summary.json held to tests/data/checks/expected.json (static-chain: 0.5 %
// on hook load, 1 % on surface torque, lock-up flags equal, checks/README.md); the
// vertical closed forms of twist and stretch at the bit read from the profile CSV (1 %).
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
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

constexpr double kHookTolerance = 5e-3;
constexpr double kTorqueTolerance = 1e-2;
constexpr double kClosedFormTolerance = 1e-2;

const fs::path kChecks = fs::path(TDSIM_TEST_DATA) / "checks";

// CASE-FORMAT.md: lower-case name, every non-alphanumeric character replaced by '-'.

// Header and rows of a CSV.

// tag: the test's own folder (ctest runs the tests of one case in parallel, and one
// test's remove_all would take the other's output from under it).
fs::path run_case(const std::string& name, const std::string& tag) {
  const fs::path out = fs::path(TDSIM_TEST_BINARY_DIR) / "public-checks-static-chain" / (name + "-" + tag);
  fs::remove_all(out);
  const std::string command = std::string("\"") + TDSIM_PROGRAM + "\" run \"" + (kChecks / (name + ".yaml")).string() +
                              "\" --engine static-chain --out \"" + out.string() + "\" --quiet";
  const int status = std::system(command.c_str());
  EXPECT_EQ(status, 0) << command;
  return out;
}

class PublicChecksStaticChain : public ::testing::TestWithParam<std::string> {};

TEST_P(PublicChecksStaticChain, SummaryMatchesExpected) {
  const std::string name = GetParam();
  const json expected = read_json(kChecks / "expected.json").at(name);
  const fs::path out = run_case(name, "summary");
  const json summary = read_json(out / "summary.json");
  std::size_t seen = 0;
  for (const auto& r : summary.at("results")) {
    const std::string op = r.at("operation");
    SCOPED_TRACE(name + ": " + op);
    ASSERT_EQ(r.at("engine"), "static-chain");
    ASSERT_TRUE(expected.contains(op));
    ++seen;
    EXPECT_TRUE(r.at("converged").get<bool>());
    EXPECT_EQ(r.at("lockup").get<bool>(), expected.at(op).at("lockup").get<bool>());
    const double hook = expected.at(op).at("hook_load_N");
    const double torque = expected.at(op).at("surface_torque_Nm");
    EXPECT_NEAR(r.at("hook_load_N").get<double>(), hook, kHookTolerance * std::abs(hook));
    EXPECT_NEAR(r.at("surface_torque_Nm").get<double>(), torque,
                torque == 0.0 ? 1e-6 : kTorqueTolerance * std::abs(torque));
    // The profile CSV carries the engine's extra columns and starts with the hook load.
    const Table t = read_csv(out / (slug(op) + ".static-chain.csv"));
    ASSERT_FALSE(t.rows.empty());
    (void)t.column("contact_force_N");
    (void)t.column("bending_moment_Nm");
    EXPECT_NEAR(std::stod(t.rows.front().at(t.column("tension_N"))), r.at("hook_load_N").get<double>(),
                1e-6 * std::abs(hook) + 1.0);
  }
  std::size_t operations = 0;
  for (const auto& [key, value] : expected.items())
    if (value.is_object() && value.contains("hook_load_N") && key != "closed_form") ++operations;
  EXPECT_EQ(seen, operations);
}

INSTANTIATE_TEST_SUITE_P(Checks, PublicChecksStaticChain,
                         ::testing::Values("case-w", "s-well", "horizontal-buckling", "vertical"));

// vertical: twist TOB L / (GJ) and stretch w L^2 / (2 EA) at the bit, from the profile.
TEST(PublicChecksStaticChainVertical, TwistAndStretchAtTheBit) {
  const json closed = read_json(kChecks / "expected.json").at("vertical").at("closed_form");
  const fs::path out = run_case("vertical", "closed-form");
  const Table t = read_csv(out / (slug("rotary drilling") + ".static-chain.csv"));
  ASSERT_FALSE(t.rows.empty());
  const double twist = std::stod(t.rows.back().at(t.column("twist_rad")));
  const double stretch = std::stod(t.rows.back().at(t.column("stretch_m")));
  const double twist_expected = closed.at("twist_at_bit_rad");
  const double stretch_expected = closed.at("stretch_at_bit_m");
  EXPECT_NEAR(twist, twist_expected, kClosedFormTolerance * twist_expected);
  EXPECT_NEAR(stretch, stretch_expected, kClosedFormTolerance * stretch_expected);
}

}  // namespace

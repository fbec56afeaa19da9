// The public checks through the real program: every case of tests/data/checks run as
//   tdsim run CASE --engine softstring --out DIR --quiet
// and its DIR/summary.json held to tests/data/checks/expected.json (softstring: 0.05 % on
// hook load and surface torque, lock-up flags equal, checks/README.md); the vertical
// closed forms of twist and stretch at the bit read from the profile CSV (0.5 %).
#include <gtest/gtest.h>

#include <algorithm>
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
using tdsim::testing::read_json;
using tdsim::testing::slug;
using tdsim::testing::split_csv_line;

constexpr double kTolerance = 5e-4;            // softstring, hook load and surface torque
constexpr double kClosedFormTolerance = 5e-3;  // twist and stretch at the bit

const fs::path kChecks = fs::path(TDSIM_TEST_DATA) / "checks";

// The value of one column in the last row of a CSV with a header line.
double last_row_value(const fs::path& csv, const std::string& column) {
  std::ifstream in(csv);
  if (!in) throw std::runtime_error("cannot read " + csv.string());
  std::string header, line, last;
  std::getline(in, header);
  while (std::getline(in, line))
    if (!line.empty() && line != "\r") last = line;
  const auto names = split_csv_line(header);
  const auto values = split_csv_line(last);
  for (std::size_t i = 0; i < names.size() && i < values.size(); ++i)
    if (names[i] == column) return std::stod(values[i]);
  throw std::runtime_error(csv.string() + ": no column " + column);
}

// Runs the program on one check case; returns the output folder.
// tag: the test's own folder (ctest runs the tests of one case in parallel, and one
// test's remove_all would take the other's output from under it).
fs::path run_case(const std::string& name, const std::string& tag) {
  const fs::path out = fs::path(TDSIM_TEST_BINARY_DIR) / "public-checks-softstring" / (name + "-" + tag);
  fs::remove_all(out);
  const std::string command = std::string("\"") + TDSIM_PROGRAM + "\" run \"" + (kChecks / (name + ".yaml")).string() +
                              "\" --engine softstring --out \"" + out.string() + "\" --quiet";
  const int status = std::system(command.c_str());
  EXPECT_EQ(status, 0) << command;
  return out;
}

std::vector<std::string> check_cases() {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(kChecks))
    if (entry.path().extension() == ".yaml") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

class PublicChecksSoftstring : public ::testing::TestWithParam<std::string> {};

TEST_P(PublicChecksSoftstring, SummaryMatchesExpected) {
  const std::string name = GetParam();
  const json expected = read_json(kChecks / "expected.json");
  ASSERT_TRUE(expected.contains(name)) << name << " has no expected values";
  const fs::path out = run_case(name, "summary");
  const json summary = read_json(out / "summary.json");

  int compared = 0;
  for (const auto& [operation, want] : expected.at(name).items()) {
    // Operations have a lock-up flag; closed_form and notes do not.
    if (!want.is_object() || !want.contains("lockup")) continue;
    SCOPED_TRACE(name + ": " + operation);
    const json* got = nullptr;
    for (const auto& r : summary.at("results"))
      if (r.at("operation") == operation && r.at("engine") == "softstring") got = &r;
    ASSERT_NE(got, nullptr) << "no softstring result for " << operation;
    ASSERT_EQ(got->at("lockup").get<bool>(), want.at("lockup").get<bool>());
    EXPECT_TRUE(got->at("converged").get<bool>());
    const double hook = want.at("hook_load_N").get<double>();
    const double torque = want.at("surface_torque_Nm").get<double>();
    EXPECT_NEAR(got->at("hook_load_N").get<double>(), hook, kTolerance * std::abs(hook));
    EXPECT_NEAR(got->at("surface_torque_Nm").get<double>(), torque,
                torque == 0.0 ? 1e-6 : kTolerance * std::abs(torque));
    ++compared;
  }
  EXPECT_GT(compared, 0);
}

INSTANTIATE_TEST_SUITE_P(Checks, PublicChecksSoftstring, ::testing::ValuesIn(check_cases()), [](const auto& info) {
  std::string n = info.param;
  for (char& ch : n)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return n;
});

// checks/vertical.yaml: twist TOB L / (GJ) under rotary drilling (TOB 8 kN*m, no friction
// in a vertical soft string) and stretch w L^2 / (2 EA) at the bit (no WOB either way).
TEST(PublicChecksSoftstringVertical, TwistAndStretchAtTheBit) {
  const json closed = read_json(kChecks / "expected.json").at("vertical").at("closed_form");
  const fs::path out = run_case("vertical", "closed-form");
  const double twist = closed.at("twist_at_bit_rad").get<double>();
  const double stretch = closed.at("stretch_at_bit_m").get<double>();

  const fs::path drilling = out / (slug("rotary drilling") + ".softstring.csv");
  EXPECT_NEAR(last_row_value(drilling, "twist_rad"), twist, kClosedFormTolerance * twist);
  EXPECT_NEAR(last_row_value(drilling, "stretch_m"), stretch, kClosedFormTolerance * stretch);
  EXPECT_NEAR(last_row_value(drilling, "md_m"), 3000.0, 1e-6);

  const fs::path trip = out / (slug("trip out") + ".softstring.csv");
  EXPECT_EQ(trip.filename().string(), "trip-out.softstring.csv");
  EXPECT_NEAR(last_row_value(trip, "stretch_m"), stretch, kClosedFormTolerance * stretch);
  EXPECT_NEAR(last_row_value(trip, "twist_rad"), 0.0, 1e-12);
}

}  // namespace

// Plugins that describe themselves wrongly are not loaded (one warning line naming the
// file and the fault); plugins that misbehave while an engine runs (a NaN force, an
// exception of any type) make that result a numerical failure: exit 3, converged false,
// a message naming the plugin, the operation and the depth, never a lock-up, never a
// crash. Every engine that calls plugins is run through the program.
#include <gtest/gtest.h>

#include <string>

#include "../support/program_runner.h"
#include "../support/result_files.h"
#include "tdsim/host/registry.h"

namespace {

using tdsim::testing::read_json;
using tdsim::testing::run_tdsim;

const std::filesystem::path kFolder = TDSIM_FAULTY_PLUGINS;

// A build and hold to 1200 m (inclined below 300 m, so every engine has wall contact
// below the 500 m where the faulty plugins fail).
constexpr const char* kCase = R"(name: faulty-plugin-well
well:
  survey:
    stations:
      - [0, 0, 0]
      - [300, 0, 0]
      - [800, 40, 0]
      - [1200, 40, 0]
  hole:
    - {name: open hole, to_md: 1200, diameter: 0.2159, friction: 0.3}
string:
  - {name: drill pipe, length: fill, od: 0.127, id: 0.1086, linear_mass: 31.2, tool_joint_od: 0.1651}
operations:
  - {name: trip out, type: trip_out, speed: "0.3 m/s"}
models:
  multibody: {beams_per_joint: 1, algorithm: static-newton}
)";

std::filesystem::path write_case(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  const auto file = dir / "case.yaml";
  std::ofstream(file) << kCase;
  return file;
}

std::string problem_about(const tdsim::PluginRegistry& r, const std::string& file_part) {
  for (const auto& p : r.problems())
    if (p.find(file_part) != std::string::npos) return p;
  return {};
}

TEST(FaultyPluginSchemas, AreNotLoadedAndSayWhy) {
  tdsim::PluginRegistry registry;
  registry.scan({kFolder});
  const struct {
    const char* file;
    const char* name;
    const char* says;
  } cases[] = {
      {"default_out_of_range", "test-default-out-of-range", "outside its range"},
      {"nan_range", "test-nan-range", "not a finite interval"},
      {"newline_in_name", "test-newline\nname", "name"},
      {"duplicate_parameter", "test-duplicate-parameter", "declared twice"},
      {"choice_default_missing", "test-choice-default-missing", "not one of its choices"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.file);
    const std::string p = problem_about(registry, c.file);
    ASSERT_FALSE(p.empty());
    EXPECT_NE(p.find(c.says), std::string::npos) << p;
    EXPECT_EQ(p.find('\n'), std::string::npos) << p;
    EXPECT_EQ(registry.find(c.name), nullptr);
  }
  // The misbehaving ones describe themselves correctly and load.
  for (const char* name : {"test-nan-friction", "test-throwing-friction", "test-throwing-engine", "test-nan-contact"})
    EXPECT_NE(registry.find(name), nullptr) << name;
}

struct Fault {
  const char* engine;
  std::vector<std::string> sets;
  const char* plugin;  // the name the message must give
};

class FaultyPluginRuns : public ::testing::TestWithParam<Fault> {};

TEST_P(FaultyPluginRuns, AreNumericalFailuresNamingPluginOperationAndDepth) {
  const Fault& f = GetParam();
  const auto dir = tdsim::testing::scratch_dir(std::string("faulty-") + f.engine + "-" + f.plugin);
  std::vector<std::string> args = {"run",    write_case(dir).string(), "--engine",
                                   f.engine, "--plugin-path",          kFolder.string(),
                                   "--out",  (dir / "out").string(),   "--quiet"};
  for (const auto& s : f.sets) {
    args.push_back("--set");
    args.push_back(s);
  }
  const auto r = run_tdsim(args, dir);
  EXPECT_EQ(r.status, 3) << r.out << r.err;
  EXPECT_NE(r.err.find(f.plugin), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("trip out"), std::string::npos) << r.err;
  const auto summary = read_json(dir / "out" / "summary.json");
  ASSERT_EQ(summary["results"].size(), 1u);
  const auto& res = summary["results"][0];
  EXPECT_FALSE(res["converged"].get<bool>());
  EXPECT_FALSE(res["lockup"].get<bool>());  // a fault is never a lock-up
  EXPECT_TRUE(res["hook_load_N"].is_null());
  const std::string message = res["message"];
  EXPECT_NE(message.find(f.plugin), std::string::npos) << message;
  if (std::string(f.plugin) != "test-throwing-engine") {
    EXPECT_NE(message.find(" md "), std::string::npos) << message;
    // ... and the hole section there: a place the engine really evaluated, not an empty one.
    EXPECT_NE(message.find(" m in "), std::string::npos) << message;
  }
  // No profile of a failed run is presented as a result.
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / (std::string("trip-out.") + f.engine + ".csv")));
}

INSTANTIATE_TEST_SUITE_P(
    Engines, FaultyPluginRuns,
    ::testing::Values(Fault{"softstring", {"models.friction.plugin=test-nan-friction"}, "test-nan-friction"},
                      Fault{"static-chain", {"models.friction.plugin=test-nan-friction"}, "test-nan-friction"},
                      Fault{"multibody", {"models.friction.plugin=test-nan-friction"}, "test-nan-friction"},
                      Fault{"softstring", {"models.friction.plugin=test-throwing-friction"}, "test-throwing-friction"},
                      Fault{
                          "static-chain", {"models.friction.plugin=test-throwing-friction"}, "test-throwing-friction"},
                      Fault{"multibody", {"models.friction.plugin=test-throwing-friction"}, "test-throwing-friction"},
                      Fault{"multibody", {"models.contact.plugin=test-nan-contact"}, "test-nan-contact"},
                      Fault{"test-throwing-engine", {}, "test-throwing-engine"}),
    [](const ::testing::TestParamInfo<Fault>& info) {
      std::string n = std::string(info.param.engine) + "_" + info.param.plugin;
      for (char& ch : n)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return n;
    });

}  // namespace

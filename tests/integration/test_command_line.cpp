// The command line of docs/CASE-FORMAT.md through the real program: options that repeat
// take one value per use (a case after --plugin-path DIR stays the case), a plugin folder
// that does not exist, --operation, --threads bounds, models.engines checked even when
// --engine overrides it; and summary.json saying which code, case text and plugins made
// each result (provenance).
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "../support/program_runner.h"
#include "../support/result_files.h"

namespace {

using tdsim::testing::read_json;
using tdsim::testing::run_tdsim;
using tdsim::testing::scratch_dir;

const std::string kCaseW = std::string(TDSIM_TEST_DATA) + "/checks/case-w.yaml";

// One line on stderr that names what is wrong, and no results.
void expect_bad_input(const tdsim::testing::ProgramRun& r, const std::string& says,
                      const std::filesystem::path& out = {}) {
  EXPECT_EQ(r.status, 2) << r.out << r.err;
  EXPECT_NE(r.err.find(says), std::string::npos) << r.err;
  EXPECT_LE(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  if (!out.empty()) {
    EXPECT_FALSE(std::filesystem::exists(out / "summary.json"));
  }
}

std::string sha256sum(const std::string& file) {
  FILE* pipe = popen(("sha256sum '" + file + "'").c_str(), "r");
  char buf[128] = {0};
  const bool read = pipe && std::fgets(buf, sizeof buf, pipe);
  if (pipe) pclose(pipe);
  return read ? std::string(buf).substr(0, 64) : std::string();
}

TEST(CommandLine, ACaseAfterARepeatableOptionIsTheCase) {
  const auto dir = scratch_dir("cli-case-after-plugin-path");
  std::filesystem::create_directories(dir / "plugins");
  const auto r = run_tdsim({"run", "--plugin-path", (dir / "plugins").string(), kCaseW, "--engine", "softstring",
                            "--quiet", "--out", (dir / "out").string()},
                           dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(read_json(dir / "out" / "summary.json")["case"], "case-w");  // not the default case
}

TEST(CommandLine, APluginFolderThatDoesNotExistIsBadInput) {
  const auto dir = scratch_dir("cli-missing-plugin-folder");
  expect_bad_input(
      run_tdsim({"run", kCaseW, "--plugin-path", (dir / "nowhere").string(), "--out", (dir / "out").string()}, dir),
      "nowhere", dir / "out");
  expect_bad_input(run_tdsim({"plugins", "--plugin-path", (dir / "nowhere").string()}, dir), "nowhere");
}

TEST(CommandLine, OperationSelectsOperationsByName) {
  const auto dir = scratch_dir("cli-operation");
  const auto r = run_tdsim({"run", kCaseW, "--engine", "softstring", "--operation", "trip in", "--operation",
                            "Trip Out", "--quiet", "--out", (dir / "out").string()},
                           dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto results = read_json(dir / "out" / "summary.json")["results"];
  ASSERT_EQ(results.size(), 2u);
  EXPECT_EQ(results[0]["operation"], "trip out");  // in the case's order
  EXPECT_EQ(results[1]["operation"], "trip in");
  expect_bad_input(run_tdsim({"run", kCaseW, "--operation", "tripping", "--out", (dir / "bad").string()}, dir),
                   "tripping", dir / "bad");
}

TEST(CommandLine, ThreadsAreBounded) {
  const auto dir = scratch_dir("cli-threads");
  expect_bad_input(run_tdsim({"run", kCaseW, "--threads", "100000", "--out", (dir / "out").string()}, dir), "--threads",
                   dir / "out");
  expect_bad_input(run_tdsim({"run", kCaseW, "--threads", "-1", "--out", (dir / "out").string()}, dir), "--threads",
                   dir / "out");
}

TEST(CommandLine, ModelsEnginesIsCheckedWhenEngineOverridesIt) {
  const auto dir = scratch_dir("cli-models-engines");
  std::ifstream in(kCaseW);
  std::stringstream text;
  text << in.rdbuf();
  const std::string yaml = text.str() + "  engines: [softstring, soft-string]\n";  // under case-w's models:
  const int line = static_cast<int>(std::count(yaml.begin(), yaml.end(), '\n'));
  std::ofstream(dir / "case.yaml") << yaml;
  const auto r =
      run_tdsim({"run", (dir / "case.yaml").string(), "--engine", "softstring", "--out", (dir / "out").string()}, dir);
  expect_bad_input(r, "models.engines[1]", dir / "out");
  const std::string at_line = ':' + std::to_string(line) + ':';  // the line of the entry
  EXPECT_NE(r.err.find(at_line), std::string::npos) << r.err;
}

TEST(Provenance, SummarySaysWhichCodeCaseAndPluginsMadeEachResult) {
  const auto dir = scratch_dir("provenance");
  const auto r = run_tdsim({"run", kCaseW, "--engine", "softstring", "--engine", "static-chain", "--set",
                            "models.friction.v_star_factor=0.02", "--quiet", "--out", (dir / "out").string()},
                           dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = read_json(dir / "out" / "summary.json");
  EXPECT_FALSE(j["tdsim_version"].get<std::string>().empty());
  EXPECT_EQ(j["case_sha256"], sha256sum(kCaseW));
  ASSERT_EQ(j["overrides"].size(), 1u);
  EXPECT_EQ(j["overrides"][0], "models.friction.v_star_factor=0.02");
  for (const auto& res : j["results"]) {
    const auto& p = res["provenance"];
    EXPECT_EQ(p["engine"]["name"], res["engine"]);
    EXPECT_FALSE(p["engine"]["version"].get<std::string>().empty());
    EXPECT_TRUE(std::filesystem::exists(p["engine"]["file"].get<std::string>())) << p["engine"]["file"];
    EXPECT_EQ(p["friction"]["name"], "coulomb-regularized");
    EXPECT_DOUBLE_EQ(p["friction"]["parameters"]["v_star_factor"].get<double>(), 0.02);  // resolved, SI
    EXPECT_EQ(p["contact"]["name"], "circle-cylinder");
    EXPECT_DOUBLE_EQ(p["contact"]["parameters"]["stiffness"].get<double>(), 1e8);  // a default, filled in
    if (res["engine"] == "softstring") {
      EXPECT_DOUBLE_EQ(p["engine"]["parameters"]["cell_length"].get<double>(), 1.0);
    } else {
      EXPECT_FALSE(p["engine"]["parameters"]["bending_moments"].get<bool>());
    }
  }
}

TEST(Provenance, PluginsListsNameAndVersionApart) {
  const auto dir = scratch_dir("plugins-columns");
  const auto r = run_tdsim(std::vector<std::string>{"plugins"}, dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("version"), std::string::npos) << r.out;
  // A row: kind, name, version, file as separate columns.
  std::istringstream rows(r.out);
  std::string row;
  bool found = false;
  while (std::getline(rows, row)) {
    std::istringstream words(row);
    std::string kind, name, version, file;
    words >> kind >> name >> version >> file;
    if (name == "coulomb-regularized") {
      found = true;
      EXPECT_EQ(kind, "friction");
      EXPECT_EQ(version, "1.0.0");
      EXPECT_NE(file.find("libtdsim-coulomb-regularized.so"), std::string::npos) << row;
    }
  }
  EXPECT_TRUE(found) << r.out;
}

}  // namespace

// Tests of the `hexaglide` command-line program: runs the built binary (HEXAGLIDE_CLI_PATH) and
// checks its exit status, stdout and stderr.
#include <gtest/gtest.h>

#include "cli_runner.hpp"
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "hexaglide/kinematics/geometry.hpp"
#include "hexaglide/io/geometry_json.hpp"

using namespace hexaglide;
using nlohmann::json;

namespace {

using test::CliRun;
using test::describe;
using test::run_cli;
using test::temp_path;
using test::write_file;

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// A geometry file: the preset with one change applied to its JSON.
template <class Edit>
std::string geometry_file(Edit edit) {
  json g = io::geometry_to_json(paper_prototype());
  edit(g);
  const std::string path = temp_path("geometry.json");
  write_file(path, g.dump(2));
  return path;
}

}  // namespace

TEST(Cli, BinaryExists) {
  std::ifstream in(HEXAGLIDE_CLI_PATH);
  EXPECT_TRUE(in.good()) << HEXAGLIDE_CLI_PATH << " is missing: build the hexaglide target first";
}

// --- help ---------------------------------------------------------------------------------------

TEST(Cli, HelpListsTheCommands) {
  const CliRun r = run_cli("--help");
  EXPECT_EQ(r.exit_code, 0) << describe(r);
  for (const char* command : {"study", "ik", "fk"}) {
    EXPECT_TRUE(std::regex_search(r.out, std::regex(std::string("\\n\\s+") + command + "\\s"))) << command << "\n"
                                                                                               << describe(r);
  }
}

TEST(Cli, NoArgumentsPrintsUsageToStderrAndExits2) {
  const CliRun r = run_cli("");
  EXPECT_EQ(r.exit_code, 2) << describe(r);
  EXPECT_TRUE(contains(r.err, "usage")) << describe(r);
}

TEST(Cli, VersionPrintsAVersionNumber) {
  const CliRun r = run_cli("--version");
  EXPECT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_TRUE(std::regex_search(r.out, std::regex("^[0-9]+\\.[0-9]+\\.[0-9]+"))) << describe(r);
}

TEST(Cli, StudyHelp) {
  const CliRun r = run_cli("study --help");
  EXPECT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_TRUE(contains(r.out, "usage: hexaglide study")) << describe(r);
  EXPECT_TRUE(contains(r.out, "--samples")) << describe(r);
}

TEST(Cli, IkHelp) {
  const CliRun r = run_cli("ik --help");
  EXPECT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_TRUE(contains(r.out, "usage: hexaglide ik")) << describe(r);
  EXPECT_TRUE(contains(r.out, "--position")) << describe(r);
}

TEST(Cli, FkHelp) {
  const CliRun r = run_cli("fk --help");
  EXPECT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_TRUE(contains(r.out, "usage: hexaglide fk")) << describe(r);
  EXPECT_TRUE(contains(r.out, "--q")) << describe(r);
}

// --- ik -------------------------------------------------------------------------------------------

TEST(Cli, IkAtHomeGivesSixJointTravelsNearZero) {
  const CliRun r = run_cli("ik --position 0,0,278.256");
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.out, m, std::regex("q_mm:([^\\n]*)"))) << describe(r);
  std::istringstream values(m[1].str());
  std::vector<double> q;
  for (double v; values >> v;) q.push_back(v);
  ASSERT_EQ(q.size(), 6u) << describe(r);
  for (double v : q) EXPECT_LT(std::abs(v), 1e-3) << describe(r);
}

TEST(Cli, IkJsonAtHome) {
  const CliRun r = run_cli("ik --position 0,0,278.256 --json");
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const json out = json::parse(r.out);
  EXPECT_EQ(out.at("reachable"), true);
  ASSERT_EQ(out.at("q_mm").size(), 6u);
  for (const json& v : out.at("q_mm")) EXPECT_LT(std::abs(v.get<double>()), 1e-3);
}

TEST(Cli, IkOfAnUnreachablePoseExits3NamingTheLeg) {
  const CliRun r = run_cli("ik --position 0,0,500");
  EXPECT_EQ(r.exit_code, 3) << describe(r);
  EXPECT_TRUE(std::regex_search(r.out + r.err, std::regex("leg [0-5]"))) << describe(r);
}

TEST(Cli, IkJsonOfAnUnreachablePoseNamesTheLeg) {
  const CliRun r = run_cli("ik --position 0,0,500 --json");
  EXPECT_EQ(r.exit_code, 3) << describe(r);
  const json out = json::parse(r.out);
  EXPECT_EQ(out.at("reachable"), false);
  EXPECT_GE(out.at("failure").at("leg").get<int>(), 0);
  EXPECT_LT(out.at("failure").at("leg").get<int>(), 6);
}

// --- fk -------------------------------------------------------------------------------------------

TEST(Cli, FkAtZeroJointsConvergesToHome) {
  const CliRun r = run_cli("fk --q 0,0,0,0,0,0 --json");
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const json out = json::parse(r.out);
  EXPECT_EQ(out.at("status"), "converged");
  EXPECT_NEAR(out.at("pose").at("position_mm")[2].get<double>(), 278.256, 1e-3);
  EXPECT_NEAR(out.at("pose").at("position_mm")[0].get<double>(), 0.0, 1e-3);
}

// --- study ------------------------------------------------------------------------------------------

TEST(Cli, StudyJsonOfBarLengthSource) {
  const CliRun r = run_cli("study --source bar_length --samples 10 --json");
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  json out;
  ASSERT_NO_THROW(out = json::parse(r.out)) << describe(r);
  ASSERT_TRUE(out.contains("bar_length")) << describe(r);
  EXPECT_EQ(out.size(), 1u);  // only the source asked for
  const json& study = out.at("bar_length");
  EXPECT_EQ(study.at("samples_per_pose"), 10);
  EXPECT_EQ(study.at("poses").size(), 169u);
  const double mean = study.at("statistics").at("dx_mm").at("mean").get<double>();
  EXPECT_GE(mean, 1.0);
  EXPECT_LE(mean, 2.5);
}

// --- bad usage ----------------------------------------------------------------------------------------

TEST(Cli, StudyZeroSamplesIsAUsageError) {
  const CliRun r = run_cli("study --samples 0");
  EXPECT_EQ(r.exit_code, 2) << describe(r);
  EXPECT_TRUE(contains(r.err, "--samples")) << describe(r);
  EXPECT_TRUE(r.out.empty()) << describe(r);
}

// The CLI holds no ranges of its own: --samples and --threads report the core's rule
// (validate_samples_per_pose, validate_threads) with the option's name, before narrowing to int.
TEST(Cli, SamplesAndThreadsReportTheCoreRule) {
  const struct {
    const char* args;
    const char* option;
    const char* reason;
  } cases[] = {
      {"study --samples 1000001", "--samples", "samples per pose must be between 1 and 1000000"},
      {"study --samples 4294967297", "--samples", "samples per pose must be between 1 and 1000000"},
      {"study --threads 1025", "--threads", "threads must be 0 (all cores) to 1024"},
      {"study --threads 4294967296", "--threads", "threads must be 0 (all cores) to 1024"},
      {"study --threads -1", "--threads", "threads must be 0 (all cores) to 1024"},
      {"map --kind conditioning --threads 2000", "--threads", "threads must be 0 (all cores) to 1024"},
  };
  for (const auto& c : cases) {
    const CliRun r = run_cli(c.args);
    EXPECT_EQ(r.exit_code, 2) << describe(r);
    EXPECT_TRUE(contains(r.err, std::string("'") + c.option + "'")) << describe(r);
    EXPECT_TRUE(contains(r.err, c.reason)) << describe(r);
    EXPECT_TRUE(r.out.empty()) << describe(r);
  }
  const CliRun bad = run_cli("study --threads two");
  EXPECT_EQ(bad.exit_code, 2) << describe(bad);
  EXPECT_TRUE(contains(bad.err, "--threads two: expected an integer")) << describe(bad);
}

TEST(Cli, StudyUnknownSourceIsAUsageError) {
  const CliRun r = run_cli("study --source nope");
  EXPECT_EQ(r.exit_code, 2) << describe(r);
  EXPECT_TRUE(contains(r.err, "--source")) << describe(r);
  EXPECT_TRUE(contains(r.err, "nope")) << describe(r);
}

TEST(Cli, IkPositionWithTwoNumbersIsAUsageError) {
  const CliRun r = run_cli("ik --position 1,2");
  EXPECT_EQ(r.exit_code, 2) << describe(r);
  EXPECT_TRUE(contains(r.err, "--position")) << describe(r);
}

TEST(Cli, IkWithoutPositionIsAUsageError) {
  const CliRun r = run_cli("ik");
  EXPECT_EQ(r.exit_code, 2) << describe(r);
  EXPECT_TRUE(contains(r.err, "--position")) << describe(r);
}

TEST(Cli, FkWithFiveJointsIsAUsageError) {
  const CliRun r = run_cli("fk --q 0,0,0,0,0");
  EXPECT_EQ(r.exit_code, 2) << describe(r);
  EXPECT_TRUE(contains(r.err, "--q")) << describe(r);
}

TEST(Cli, UnknownOptionIsAUsageError) {
  const CliRun r = run_cli("fk --q 0,0,0,0,0,0 --bogus");
  EXPECT_EQ(r.exit_code, 2) << describe(r);
  EXPECT_TRUE(contains(r.err, "--bogus")) << describe(r);
}

TEST(Cli, UnknownCommandIsAUsageError) {
  const CliRun r = run_cli("frobnicate");
  EXPECT_EQ(r.exit_code, 2) << describe(r);
  EXPECT_TRUE(contains(r.err, "frobnicate")) << describe(r);
}

// --- geometry files -------------------------------------------------------------------------------------

TEST(Cli, GeometryFileWithNegativeBarLengthNamesTheField) {
  const std::string path = geometry_file([](json& g) { g["legs"][0]["bar_length_mm"] = -5; });
  const CliRun r = run_cli("ik --geometry '" + path + "' --position 0,0,278.256");
  std::remove(path.c_str());
  EXPECT_EQ(r.exit_code, 2) << describe(r);
  EXPECT_TRUE(contains(r.err, "/legs/0/bar_length_mm")) << describe(r);
  EXPECT_TRUE(contains(r.err, "-5")) << describe(r);
}

TEST(Cli, StudyWithBadGeometryFileNamesTheField) {
  const std::string path = geometry_file([](json& g) { g["legs"][0]["bar_length_mm"] = -5; });
  const CliRun r = run_cli("study --geometry '" + path + "' --samples 1");
  std::remove(path.c_str());
  EXPECT_EQ(r.exit_code, 2) << describe(r);
  EXPECT_TRUE(contains(r.err, "/legs/0/bar_length_mm")) << describe(r);
}

TEST(Cli, GeometryFileWithOverflowingNumberNamesTheField) {
  json g = io::geometry_to_json(paper_prototype());
  g["legs"][0]["bar_length_mm"] = 123456.0;
  std::string text = g.dump();
  text.replace(text.find("123456.0"), 8, "1e400");
  const std::string path = temp_path("geometry.json");
  write_file(path, text);
  const CliRun r = run_cli("fk --geometry '" + path + "' --q 0,0,0,0,0,0");
  std::remove(path.c_str());
  EXPECT_EQ(r.exit_code, 2) << describe(r);  // bad input, not an internal error
  EXPECT_TRUE(contains(r.err, "/legs/0/bar_length_mm")) << describe(r);
}

TEST(Cli, GeometryFileThatIsNotJson) {
  const std::string path = temp_path("geometry.json");
  write_file(path, "{\"legs\": [");
  const CliRun r = run_cli("ik --geometry '" + path + "' --position 0,0,278.256");
  std::remove(path.c_str());
  EXPECT_EQ(r.exit_code, 2) << describe(r);
  EXPECT_TRUE(contains(r.err, "JSON")) << describe(r);
}

TEST(Cli, MissingGeometryFile) {
  const CliRun r = run_cli("ik --geometry /nonexistent/hexaglide.json --position 0,0,278.256");
  EXPECT_EQ(r.exit_code, 2) << describe(r);
  EXPECT_TRUE(contains(r.err, "/nonexistent/hexaglide.json")) << describe(r);
}

TEST(Cli, ValidGeometryFileIsUsed) {
  // The same prototype with every bar 1 mm longer: home now needs the joints 1 mm lower.
  const std::string path = geometry_file([](json& g) {
    for (auto& leg : g["legs"]) leg["bar_length_mm"] = 237.5;
  });
  const CliRun r = run_cli("ik --geometry '" + path + "' --position 0,0,278.256 --json");
  std::remove(path.c_str());
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  const json out = json::parse(r.out);
  for (const json& v : out.at("q_mm")) EXPECT_NEAR(v.get<double>(), -1.0, 0.1);
}

TEST(Cli, StudyRequestWithBadSamplesNamesTheField) {
  const json request = {{"preset", "paper-prototype"},
                        {"tolerances", {{"bar_length_mm", 0.2}}},
                        {"workspace", {{"poses", {{{"position_mm", {0, 0, 278.256}}}}}}},
                        {"samples_per_pose", 0}};
  const std::string path = temp_path("request.json");
  write_file(path, request.dump());
  const CliRun r = run_cli("study --request '" + path + "' --json");
  std::remove(path.c_str());
  EXPECT_EQ(r.exit_code, 2) << describe(r);
  EXPECT_TRUE(contains(r.err, "/samples_per_pose")) << describe(r);
}

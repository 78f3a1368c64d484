// The footing binary end to end: every example, and each kind of bad input.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace {

namespace fs = std::filesystem;

struct Outcome {
  int code = -1;
  std::string out, err;
};

Outcome run(const std::string& args) {
  const fs::path err_file = fs::temp_directory_path() / ("footing_cli_err_" + std::to_string(::getpid()));
  const std::string cmd = std::string(FOOTING_BINARY_DIR) + "/footing " + args + " 2>" + err_file.string();
  Outcome r;
  FILE* p = ::popen(cmd.c_str(), "r");
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = ::pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream e(err_file);
  r.err.assign(std::istreambuf_iterator<char>(e), {});
  fs::remove(err_file);
  return r;
}

std::string example(const std::string& name) { return std::string(FOOTING_SOURCE_DIR) + "/examples/" + name; }

fs::path temp_file(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / name;
  std::ofstream(p) << text;
  return p;
}

TEST(Cli, EveryExampleGivesAPose) {
  int count = 0;
  for (const auto& entry : fs::directory_iterator(std::string(FOOTING_SOURCE_DIR) + "/examples")) {
    if (entry.path().extension() != ".yaml") continue;
    ++count;
    const Outcome r = run("pose " + entry.path().string() + " --format json");
    SCOPED_TRACE(entry.path().string() + "\n" + r.err);
    ASSERT_EQ(r.code, 0);
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["status"], "ok");
    EXPECT_EQ(j["contacts"].size(), 2u);
  }
  EXPECT_GE(count, 11);
}

TEST(Cli, SeedCasesOfTheZigzagExamples) {
  for (const std::string c : {"same_face", "valley", "ridge", "face_gap", "gap_gap"}) {
    const Outcome r = run("pose " + example("zigzag_" + c + ".yaml") + " --format json");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(nlohmann::json::parse(r.out)["seed_case"], c);
  }
}

TEST(Cli, CylinderCase2IsALegSide) {
  const Outcome r = run("pose " + example("cylinders_case2.yaml") + " --format json");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["contacts"][1]["feature"], "B_leg");
}

TEST(Cli, DefaultScenarioPrintsATable) {
  const Outcome r = run("pose");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("pitch"), std::string::npos);
  EXPECT_NE(r.out.find("B_tip"), std::string::npos);
}

TEST(Cli, NoPoseIsAnAnswer) {
  const Outcome r = run("pose --set terrain.type=polyline --q 5 --format json");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["status"], "no_pose");
}

TEST(Cli, HelpAndVersion) {
  EXPECT_EQ(run("--help").code, 0);
  EXPECT_EQ(run("pose --help").code, 0);
  EXPECT_EQ(run("scenario-keys --help").code, 0);
  const Outcome v = run("--version");
  EXPECT_EQ(v.code, 0);
  EXPECT_FALSE(v.out.empty());
}

struct BadCase {
  std::string args, must_mention;
};

TEST(Cli, BadInputExitsTwoAndNamesTheProblem) {
  const fs::path unknown = temp_file("footing_unknown.yaml", "robot:\n  spine_lenght: 0.3\n");
  const fs::path wrong_type = temp_file("footing_type.yaml", "robot:\n  mass: heavy\n");
  const fs::path out_of_range = temp_file("footing_range.yaml", "\nrobot:\n  mass: -1\n");
  const fs::path malformed = temp_file("footing_malformed.yaml", "robot: [1, 2\n");
  const fs::path bad_csv_yaml = temp_file("footing_csv.yaml", "terrain:\n  type: polyline\n  file: footing_bad.csv\n");
  temp_file("footing_bad.csv", "x,y\n0,0\n1,zero\n");
  const BadCase cases[] = {
      {"pose " + unknown.string(), "spine_length"},                 // nearest key suggested
      {"pose " + wrong_type.string(), "robot.mass"},
      {"pose " + out_of_range.string(), ":3: robot.mass"},          // file, line and key
      {"pose " + malformed.string(), "footing_malformed.yaml"},
      {"pose " + bad_csv_yaml.string(), "footing_bad.csv:3"},
      {"pose /nonexistent/scenario.yaml", "cannot be read"},
      {"pose --set robot.leg_lengths=[0.1]", "robot.leg_lengths"},
      {"pose --set robot.leg_lengths=[0.1,5]", "limits"},
      {"pose --set terrain.type=moon", "unknown terrain type"},
      {"pose --set terrain.radius=0.1", "does not apply"},
      {"pose --set robot.friction.kinetic=0.9", "kinetic"},
      {"pose --set gravity=.nan", "gravity"},
      {"pose --q abc", "q"},
      {"pose --format xml", "format"},
      {"frobnicate", "subcommand"},
  };
  for (const BadCase& c : cases) {
    const Outcome r = run(c.args);
    SCOPED_TRACE(c.args);
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_NE(r.err.find(c.must_mention), std::string::npos) << r.err;
  }
}

}  // namespace

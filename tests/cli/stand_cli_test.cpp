// footing stand end to end: its three formats agree, and bad input is refused with one line and
// no output file.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "support/process.hpp"

namespace {

namespace fs = std::filesystem;

footing::test::Outcome footing_run(const std::string& args) {
  return footing::test::run_shell(std::string(FOOTING_BINARY_DIR) + "/footing " + args);
}

const std::string kSinusoid = std::string(FOOTING_SOURCE_DIR) + "/examples/sinusoid.yaml";
const std::string kLowFriction =
    " --set robot.friction.static=0.2 --set robot.friction.kinetic=0.1";

TEST(CliStand, JsonHasTheDocumentedShape) {
  const auto r = footing_run("stand " + kSinusoid + " --q 0:0.4:201 --format json" + kLowFriction);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  EXPECT_EQ(doc["mu"], 0.2);
  EXPECT_EQ(doc["q"]["from"], 0.0);
  EXPECT_EQ(doc["q"]["to"], 0.4);
  const auto& intervals = doc["intervals"];
  ASSERT_EQ(intervals.size(), 5u);
  EXPECT_EQ(intervals.front()["from"], 0.0);
  EXPECT_EQ(intervals.back()["to"], 0.4);
  for (std::size_t k = 0; k < intervals.size(); ++k) {
    const auto& i = intervals[k];
    for (const char* key :
         {"from", "to", "holds", "reason", "no_pose_reason", "features", "body_contact",
          "mu_star_min", "mu_star_max", "margin_min", "margin_unbounded"})
      EXPECT_TRUE(i.contains(key)) << key;
    EXPECT_EQ(i["holds"], k % 2 == 0);
    EXPECT_EQ(i["reason"], k % 2 == 0 ? nlohmann::json(nullptr) : "mu_star_above_mu");
    EXPECT_EQ(i["features"], nlohmann::json::array({"A_tip", "B_tip"}));
    EXPECT_EQ(i["body_contact"], false);
    if (k > 0) {
      EXPECT_EQ(i["from"], intervals[k - 1]["to"]);
    }
    // μ* reaches μ at each end between holding and not.
    EXPECT_NEAR(i[k % 2 == 0 ? "mu_star_max" : "mu_star_min"].get<double>(), 0.2, 1e-8);
  }
}

// The report names its scenario as it was given, its absolute path (null for the built-in
// default) and every --set in the order given, a key given twice included (the last one wins, as
// the μ shows); none is an empty list. Those three lead the document.
TEST(CliStand, JsonRecordsItsScenarioAndEveryOverrideInOrder) {
  const auto r = footing_run("stand " + kSinusoid + " --q 0:0.4:21 --format json" + kLowFriction +
                             " --set robot.friction.static=0.3");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto doc = nlohmann::ordered_json::parse(r.out);
  EXPECT_EQ(doc["scenario"], kSinusoid);
  EXPECT_EQ(doc["scenario_path"], kSinusoid);
  EXPECT_EQ(doc["set"],
            nlohmann::json::array({"robot.friction.static=0.2", "robot.friction.kinetic=0.1",
                                   "robot.friction.static=0.3"}));
  EXPECT_EQ(doc["mu"], 0.3);
  std::vector<std::string> first;
  for (auto it = doc.begin(); first.size() < 3 && it != doc.end(); ++it) first.push_back(it.key());
  EXPECT_EQ(first, (std::vector<std::string>{"scenario", "scenario_path", "set"}));
  const auto plain = nlohmann::json::parse(footing_run("stand --q 0:0.4:21 --format json").out);
  EXPECT_EQ(plain["scenario"], "built-in default");
  ASSERT_TRUE(plain.contains("scenario_path"));
  EXPECT_TRUE(plain["scenario_path"].is_null());
  EXPECT_EQ(plain["set"], nlohmann::json::array());
  // A relative name is recorded as given, and its path from the folder stand ran in.
  const fs::path examples = fs::path(kSinusoid).parent_path();
  const auto relative = footing::test::run_shell(
      "cd '" + examples.string() + "/..' && " + std::string(FOOTING_BINARY_DIR) +
      "/footing stand examples/../examples/sinusoid.yaml --q 0:0.4:5 --format json");
  ASSERT_EQ(relative.code, 0) << relative.err;
  const auto rel = nlohmann::json::parse(relative.out);
  EXPECT_EQ(rel["scenario"], "examples/../examples/sinusoid.yaml");
  const fs::path recorded = rel["scenario_path"].get<std::string>();
  EXPECT_TRUE(recorded.is_absolute()) << recorded;
  EXPECT_TRUE(fs::equivalent(recorded, kSinusoid)) << recorded;
}

TEST(CliStand, CsvAndTextHoldTheJsonsIntervals) {
  const fs::path csv = fs::temp_directory_path() / "footing_stand_test.csv";
  fs::remove(csv);
  const std::string q = " --q 0:0.4:201" + kLowFriction;
  ASSERT_EQ(footing_run("stand " + kSinusoid + q + " --out " + csv.string()).code, 0);
  const auto doc =
      nlohmann::json::parse(footing_run("stand " + kSinusoid + q + " --format json").out);
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line,
            "from,to,holds,reason,no_pose_reason,contact_A_feature,contact_B_feature,body_contact,"
            "mu_star_min,mu_star_max,margin_min");
  std::size_t rows = 0;
  for (; std::getline(in, line); ++rows) {
    ASSERT_LT(rows, doc["intervals"].size());
    const auto& i = doc["intervals"][rows];
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    ASSERT_EQ(cells.size(), 11u) << line;
    EXPECT_EQ(std::stod(cells[0]), i["from"].get<double>());  // the same doubles, exactly
    EXPECT_EQ(std::stod(cells[1]), i["to"].get<double>());
    EXPECT_EQ(cells[2], i["holds"].get<bool>() ? "true" : "false");
    EXPECT_EQ(std::stod(cells[8]), i["mu_star_min"].get<double>());
  }
  EXPECT_EQ(rows, doc["intervals"].size());
  const auto text = footing_run("stand " + kSinusoid + q);
  EXPECT_EQ(text.code, 0);
  EXPECT_NE(text.out.find("5 interval(s)"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("mu_star_above_mu"), std::string::npos);
}

TEST(CliStand, BadInputExitsTwoWithOneLineAndNoFile) {
  const fs::path out = fs::temp_directory_path() / "footing_stand_never.json";
  fs::remove(out);
  const std::pair<std::string, std::string> cases[] = {
      {"--q 0.3:0.1", "FROM < TO"},
      {"--q 0.1:0.1:5", "FROM < TO"},
      {"--q 0:1:1", "COUNT"},
      {"--q 0:1:20000000", "COUNT"},
      {"--q 0:x", "FROM and TO"},
      {"--q 0", "FROM:TO"},
      {"--q 0:1 --format xml", "format"},
      {"--q 0:1 --set robot.mass=-1", "robot.mass"},
      {"", "--q"},
  };
  for (const auto& [args, mention] : cases) {
    SCOPED_TRACE(args);
    const auto r = footing_run("stand " + args + " --out " + out.string());
    EXPECT_EQ(r.code, 2);
    EXPECT_TRUE(r.out.empty());
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.err.rfind("footing: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(mention), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
  }
  const auto help = footing_run("stand --help");
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.out.find("FROM:TO[:COUNT]"), std::string::npos);
}

}  // namespace

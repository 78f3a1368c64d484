// `footing plan` end to end: its JSON carries the pose document `footing pose` writes for the
// chosen legs, its CSV and .npy hold the same schedule, the robust design's worst value bounds the
// per-q optima, and bad options are refused with one line and no file.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "support/process.hpp"

namespace {

namespace fs = std::filesystem;
using footing::test::run_shell;
using nlohmann::json;

std::string footing() { return std::string(FOOTING_BINARY_DIR) + "/footing"; }
std::string example(const std::string& name) {
  return std::string(FOOTING_SOURCE_DIR) + "/examples/" + name;
}
std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}
std::string shortest(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

TEST(CliPlan, JsonCarriesThePoseDocumentOfTheChosenLegs) {
  const auto r = run_shell(footing() + " plan " + example("zigzag_valley.yaml") +
                           " --q 0.2:0.3:3 --format json --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  const json doc = json::parse(r.out);
  EXPECT_EQ(doc["objective"], "mu_star");
  ASSERT_EQ(doc["plan"].size(), 3u);
  for (const json& c : doc["plan"]) {
    const double l1 = c["leg_lengths"][0], l2 = c["leg_lengths"][1];
    const auto pose = run_shell(footing() + " pose " + example("zigzag_valley.yaml") + " --q " +
                                shortest(c["q"].get<double>()) + " --set robot.leg_lengths=[" +
                                shortest(l1) + "," + shortest(l2) + "] --format json");
    ASSERT_EQ(pose.code, 0) << pose.err;
    EXPECT_EQ(c["pose"], json::parse(pose.out));
    EXPECT_EQ(c["value"], c["pose"]["statics"]["mu_star"]);
    EXPECT_TRUE(c.contains("plateau") && c.contains("jump"));
  }
  // The valley's middle: both legs free reach μ* = 0 (docs/model.md §7).
  EXPECT_LE(doc["plan"][1]["value"].get<double>(), 1e-9);
  ASSERT_EQ(doc["traversable"].size(), 1u);
  EXPECT_EQ(doc["traversable"][0]["holds"], true);
  EXPECT_TRUE(doc["robust"].is_null());
}

TEST(CliPlan, CsvAndNpyHoldTheSameSchedule) {
  const fs::path dir = fs::temp_directory_path() / ("footing_plan_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string args =
      " plan " + example("sinusoid.yaml") + " --q 0:0.4:5 --fix-leg 0 --robust --quiet --format ";
  ASSERT_EQ(run_shell(footing() + args + "csv --out " + (dir / "p.csv").string()).code, 0);
  ASSERT_EQ(run_shell(footing() + args + "npy --out " + (dir / "p.npy").string()).code, 0);
  std::istringstream csv(read(dir / "p.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "q,L1,L2,value,plateau,jump,holds,robust_value");
  std::vector<std::vector<double>> rows;
  while (std::getline(csv, line)) {
    std::vector<double> row;
    std::istringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  ASSERT_EQ(rows.size(), 5u);
  for (const auto& row : rows) EXPECT_EQ(row[1], 0.10);  // leg 1 kept as the scenario has it

  // .npy format 1.0: magic, version, header length, then records of 4 doubles, 3 booleans and a
  // double.
  const std::string npy = read(dir / "p.npy");
  ASSERT_GT(npy.size(), 10u);
  EXPECT_EQ(npy.substr(0, 6), "\x93NUMPY");
  const std::size_t header =
      10 + static_cast<unsigned char>(npy[8]) + 256 * static_cast<unsigned char>(npy[9]);
  const std::string dict = npy.substr(10, header - 10);
  EXPECT_NE(dict.find("('plateau', '|b1')"), std::string::npos) << dict;
  EXPECT_NE(dict.find("'shape': (5,)"), std::string::npos) << dict;
  constexpr std::size_t kRecord = 4 * 8 + 3 + 8;
  ASSERT_EQ(npy.size(), header + 5 * kRecord);
  for (std::size_t i = 0; i < 5; ++i) {
    const char* rec = npy.data() + header + i * kRecord;
    double v[4], robust;
    std::memcpy(v, rec, sizeof v);
    std::memcpy(&robust, rec + 35, sizeof robust);
    for (int k = 0; k < 4; ++k) EXPECT_EQ(v[k], rows[i][static_cast<std::size_t>(k)]);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(rec[32 + k], rows[i][static_cast<std::size_t>(4 + k)]);
    EXPECT_EQ(robust, rows[i][7]);
    // The robust design is one pair for every q: no better than each q's own best.
    EXPECT_GE(robust, v[3] - 1e-8);
  }
  fs::remove_all(dir);
}

TEST(CliPlan, TheRobustWorstIsAttainedAtItsQAndBoundsEveryOptimum) {
  const auto r = run_shell(footing() + " plan " + example("sinusoid.yaml") +
                           " --q 0:0.4:9 --robust --objective margin --format json --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  const json doc = json::parse(r.out);
  const json& robust = doc["robust"];
  const double worst = robust["worst_value"];
  for (const json& c : doc["plan"]) EXPECT_LE(worst, c["value"].get<double>() + 1e-8);
  const auto pose = run_shell(footing() + " pose " + example("sinusoid.yaml") + " --q " +
                              shortest(robust["worst_q"].get<double>()) +
                              " --set robot.leg_lengths=[" + shortest(robust["leg_lengths"][0]) +
                              "," + shortest(robust["leg_lengths"][1]) + "] --format json");
  ASSERT_EQ(pose.code, 0);
  EXPECT_EQ(json::parse(pose.out)["statics"]["margin"].get<double>(), worst);
}

TEST(CliPlan, TextSaysWhereThePlateauIsAndHowTheTieIsBroken) {
  const auto r = run_shell(footing() + " plan " + example("slope_equal_legs.yaml") + " --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("plateau L1 ["), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("farthest from the plateau's edge"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("0.36397023426620"), std::string::npos) << r.out;  // tan 20°
}

TEST(CliPlan, BadOptionsAreOneLineExitTwoAndNoFile) {
  const fs::path out =
      fs::temp_directory_path() / ("footing_plan_bad_" + std::to_string(::getpid()) + ".csv");
  for (const std::string opts :
       {"--fix-leg 0 --fixed-sum", "--fix-leg 2", "--objective speed", "--q 1:0:0", "--q a:b",
        "--threads -1", "--format xml", "--set robot.leg_lengths=[2,0.1]"}) {
    const auto r = run_shell(footing() + " plan " + example("sinusoid.yaml") + " " + opts +
                             " --format csv --out " + out.string());
    EXPECT_EQ(r.code, 2) << opts << ": " << r.err;
    EXPECT_EQ(r.err.rfind("footing: ", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(out)) << opts;
  }
  const auto npy = run_shell(footing() + " plan " + example("sinusoid.yaml") + " --format npy");
  EXPECT_EQ(npy.code, 2) << npy.err;
  EXPECT_NE(npy.err.find("--out"), std::string::npos) << npy.err;
  EXPECT_EQ(run_shell(footing() + " plan --help").code, 0);
}

}  // namespace

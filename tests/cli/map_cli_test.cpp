// footing map end to end against sweep: each value of the varied key gives the rows a sweep gives
// with --set KEY=VALUE on the same scenario, and a value --set refuses is refused with its rule.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "support/process.hpp"

namespace {

namespace fs = std::filesystem;

footing::test::Outcome footing_run(const std::string& args) {
  return footing::test::run_shell(std::string(FOOTING_BINARY_DIR) + "/footing " + args);
}

std::string example(const std::string& name) {
  return std::string(FOOTING_SOURCE_DIR) + "/examples/" + name;
}

std::vector<std::string> lines_of(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// The map's columns after the key's, and the sweep's of the same cells (with friction the same
// on both feet the map's μ* is foot A's).
const char* kMapColumns =
    "q,status,mu_star,feasible,margin,vertical_mu_required,contact_B_feature,body_contact";
const char* kSweepColumns =
    "q,status,mu_star_A,feasible,margin,vertical_mu_required,contact_B_feature,body_contact";

// sinusoid.yaml gives no friction: μ_k = min(0.5, μ_s) for each value, as --set gives it, so the
// values below 0.5 are taken too.
TEST(CliMap, EachStaticFrictionValueIsTheSweepWithThatValueSet) {
  const fs::path dir = fs::temp_directory_path();
  const fs::path map_csv = dir / "footing_map_friction.csv",
                 sweep_csv = dir / "footing_map_set.csv";
  const std::string q = " --q 0:0.4:9 --quiet ";
  const auto r = footing_run("map " + example("sinusoid.yaml") + q +
                             "--vary robot.friction.static=0.1:0.9:5 --out " + map_csv.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const std::vector<std::string> map = lines_of(map_csv);
  ASSERT_EQ(map.size(), 1u + 5 * 9);
  ASSERT_EQ(map[0], std::string("robot.friction.static,") + kMapColumns);
  // The map's rows by value, without the value's cell.
  std::map<std::string, std::vector<std::string>> rows;
  std::vector<std::string> values;
  for (std::size_t i = 1; i < map.size(); ++i) {
    const auto comma = map[i].find(',');
    const std::string value = map[i].substr(0, comma);
    if (rows.find(value) == rows.end()) values.push_back(value);
    rows[value].push_back(map[i].substr(comma + 1));
  }
  ASSERT_EQ(values.size(), 5u);
  for (const std::string& v : values) {
    SCOPED_TRACE(v);
    const auto s =
        footing_run("sweep " + example("sinusoid.yaml") + q + "--set robot.friction.static=" + v +
                    " --columns " + kSweepColumns + " --out " + sweep_csv.string());
    ASSERT_EQ(s.code, 0) << s.err;
    std::vector<std::string> sweep = lines_of(sweep_csv);
    ASSERT_EQ(sweep.size(), 10u);
    EXPECT_EQ(sweep[0], kSweepColumns);
    sweep.erase(sweep.begin());
    EXPECT_EQ(rows[v], sweep);
  }
  fs::remove(map_csv), fs::remove(sweep_csv);
}

// slope_equal_legs.yaml gives μ_k = 0.5: it is kept, and a map through μ_s = 0.3 is refused on the
// kinetic key with the rule --set robot.friction.static=0.3 gives, writing nothing.
TEST(CliMap, AKineticFrictionTheScenarioGivesIsKept) {
  const fs::path out = fs::temp_directory_path() / "footing_map_kinetic.csv";
  fs::remove(out);
  const std::string file = example("slope_equal_legs.yaml");
  const auto set = footing_run("pose " + file + " --set robot.friction.static=0.3");
  ASSERT_EQ(set.code, 2);
  const std::string rule =
      "robot.friction.kinetic: robot.friction.kinetic[0] = 0.5: must be <= the static "
      "coefficient 0.3\n";
  ASSERT_NE(set.err.find(rule), std::string::npos) << set.err;
  const auto r = footing_run("map " + file + " --q -0.1:0.1:3 --quiet " +
                             "--vary robot.friction.static=0.3:0.9:4 --out " + out.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "footing: --vary robot.friction.static=0.3: " + rule);
  EXPECT_FALSE(fs::exists(out));
  // From μ_k up every value is taken.
  const auto ok = footing_run("map " + file + " --q -0.1:0.1:3 --quiet " +
                              "--vary robot.friction.static=0.5:0.9:3 --out " + out.string());
  ASSERT_EQ(ok.code, 0) << ok.err;
  EXPECT_EQ(lines_of(out).size(), 1u + 3 * 3);
  fs::remove(out);
}

}  // namespace

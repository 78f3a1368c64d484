// The library's map and set_field: the grid is each value's model analysed at each q, and
// set_field checks a key and a value with --set's own words.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "footing/scenario.hpp"
#include "footing/sweep.hpp"

namespace {

using namespace footing;

struct Points final : MapSink {
  std::vector<MapPoint> points;
  void write(const MapBlock& b, const std::string&) override {
    EXPECT_EQ(b.first, static_cast<long>(points.size()));
    points.insert(points.end(), b.points.begin(), b.points.end());
  }
};

bool same(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

TEST(Map, EachPointIsThatValuesModelAtThatQ) {
  const Scenario sc =
      load_scenario(std::filesystem::path(FOOTING_SOURCE_DIR) / "examples/slope_equal_legs.yaml");
  MapSpec m{.q = {-0.1, 0.1, 7},
            .key = "robot.leg_lengths[1]",
            .values = {0.08, 0.16, 4},
            .analysis = analysis_for_map(),
            .source = ""};
  for (int threads : {1, 2}) {
    RunOptions opt;
    opt.threads = threads;
    opt.block = 3;
    Points got;
    map(sc.model, m, opt, got);
    ASSERT_EQ(got.points.size(), 28u);
    Workspace ws;
    for (long r = 0; r < 4; ++r) {
      ModelSpec spec = sc.model;
      spec.robot.leg_lengths[1] = m.values.at(r);  // the key set by hand
      const Model model = compile(spec);
      for (long k = 0; k < 7; ++k) {
        const MapPoint want =
            map_point(m.values.at(r), analyze(model, ws, m.q.at(k), analysis_for_map()));
        const MapPoint& p = got.points[static_cast<std::size_t>(r * 7 + k)];
        EXPECT_EQ(p.value, want.value);
        EXPECT_EQ(p.q, want.q);
        EXPECT_EQ(p.status, want.status);
        EXPECT_TRUE(same(p.mu_star, want.mu_star)) << r << " " << k;
        EXPECT_TRUE(same(p.margin, want.margin)) << r << " " << k;
        EXPECT_EQ(p.feasible, want.feasible);
      }
    }
  }
}

TEST(Map, AGridAboveTheLimitIsRefused) {
  MapSpec m;
  m.q = {0, 1, 1'000'000};
  m.values = {0, 1, 1'000'001};
  EXPECT_THROW(map_points(m), std::invalid_argument);
  m.values.count = 1'000'000;
  EXPECT_EQ(map_points(m), kMaxRows);
}

// The message --set gives for KEY=VALUE on a scenario, or "" when it takes the value.
std::string set_message(const std::vector<std::string>& base, const std::string& key,
                        double value) {
  std::vector<std::string> sets = base;
  sets.push_back(fmt::format("{}={}", key, value));
  try {
    (void)load_scenario_text("", "built-in default", {}, sets);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string field_message(const std::vector<std::string>& base, const std::string& key,
                          double value, ModelSpec* out = nullptr) {
  ModelSpec spec = load_scenario_text("", "built-in default", {}, base).model;
  try {
    set_field(spec, key, value);
  } catch (const InputError& e) {
    return e.what();
  }
  if (out) *out = spec;
  return "";
}

TEST(SetField, TheSameMessagesAsSet) {
  struct Case {
    std::vector<std::string> base;
    std::string key;
    double value;
  };
  const std::vector<std::string> slope, sinusoid = {"terrain.type=sinusoid"},
                                        fourier = {"terrain.type=zigzag_fourier"},
                                        polyline = {"terrain.type=polyline"};
  const Case bad[] = {
      {slope, "robot.mas", 1},                 // unknown: the nearest key suggested
      {slope, "robot.leg_lengths[2]", 0.1},    // no such foot
      {slope, "robot.mass[0]", 1},             // not a pair
      {slope, "terrain.radius", 0.1},          // not this terrain type's
      {slope, "robot.mass", -1},               // compile()'s rule
      {slope, "robot.mass", 0},                //
      {slope, "robot.leg_lengths[1]", 5},      // one foot's value beyond its limits
      {slope, "robot.leg_lengths", 5},         // both feet's
      {slope, "robot.friction.kinetic", 0.9},  // μ_k above μ_s
      {slope, "terrain.type", 1},              // a terrain type is a word
      {slope, "terrain.angle_deg", 95},        //
      {slope, "gravity", std::nan("")},        //
      {sinusoid, "terrain.amplitude", -1},     //
      {sinusoid, "terrain.period", 0},         //
      {fourier, "terrain.harmonics", 2.5},     // a whole number
      {polyline, "terrain.points", 1},         // a list, not a number
  };
  for (const Case& c : bad) {
    const std::string want = set_message(c.base, c.key, c.value);
    SCOPED_TRACE(want);
    EXPECT_FALSE(want.empty()) << c.key;
    EXPECT_EQ(field_message(c.base, c.key, c.value), want) << c.key;
  }
}

TEST(SetField, SetsTheKeyAsSetDoes) {
  for (const auto& [key, value] :
       {std::pair{"robot.leg_lengths[1]", 0.15}, std::pair{"robot.leg_lengths", 0.12},
        std::pair{"gravity", 3.7}, std::pair{"terrain.angle_deg", 12.5}}) {
    ModelSpec got;
    ASSERT_EQ(field_message({}, key, value, &got), "") << key;
    const ModelSpec want =
        load_scenario_text("", "built-in default", {}, {fmt::format("{}={}", key, value)}).model;
    EXPECT_EQ(got.robot.leg_lengths, want.robot.leg_lengths) << key;
    EXPECT_EQ(got.gravity, want.gravity) << key;
    EXPECT_EQ(std::get<SlopeSpec>(got.terrain).angle, std::get<SlopeSpec>(want.terrain).angle);
  }
}

TEST(SetField, NamesTheSourceGivenAndLeavesTheSpecAsItWasOnError) {
  ModelSpec spec = load_scenario_text("", "built-in default", {}, {}).model;
  const double mass = spec.robot.mass;
  try {
    set_field(spec, "robot.mass", -2, "--vary robot.mass=-2");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("--vary robot.mass=-2: robot.mass:", 0), 0u) << e.what();
  }
  EXPECT_EQ(spec.robot.mass, mass);
  EXPECT_THROW(set_field(spec, "dynamics.rtol", 1e-6), InputError);
}

// A map that varies μ_s of a scenario that gives no μ_k defaults μ_k per value as --set does:
// each value's model is the one --set robot.friction.static=VALUE loads, its points that model's.
TEST(Map, VaryingStaticFrictionDefaultsTheKineticOneAsSetDoes) {
  const std::filesystem::path file =
      std::filesystem::path(FOOTING_SOURCE_DIR) / "examples/sinusoid.yaml";
  const Scenario sc = load_scenario(file);
  MapSpec m{.q = {0.0, 0.3, 5},
            .key = "robot.friction.static",
            .values = {0.1, 0.9, 5},  // 0.1, 0.3 below the default μ_k = 0.5, 0.7, 0.9 above
            .analysis = analysis_for_map(),
            .source = "--vary"};
  Points got;
  map(sc.model, m, RunOptions{}, got);
  ASSERT_EQ(got.points.size(), 25u);
  Workspace ws;
  for (long r = 0; r < m.values.count; ++r) {
    const double v = m.values.at(r);
    const Model want = compile(load_scenario(file, {fmt::format("{}={}", m.key, v)}).model);
    ModelSpec spec = sc.model;
    set_field(spec, m.key, v);
    const Model model = compile(spec);
    for (const Foot f : {kFootA, kFootB}) {
      EXPECT_EQ(model.robot.mu_static(f), v);
      EXPECT_EQ(model.robot.mu_kinetic(f), std::min(0.5, v)) << v;
      EXPECT_EQ(model.robot.mu_kinetic(f), want.robot.mu_kinetic(f)) << v;
    }
    for (long k = 0; k < m.q.count; ++k) {
      const MapPoint p = map_point(v, analyze(want, ws, m.q.at(k), analysis_for_map()));
      const MapPoint& g = got.points[static_cast<std::size_t>(r * m.q.count + k)];
      EXPECT_EQ(g.status, p.status);
      EXPECT_TRUE(same(g.mu_star, p.mu_star)) << v << " " << k;
      EXPECT_TRUE(same(g.margin, p.margin)) << v << " " << k;
      EXPECT_EQ(g.feasible, p.feasible);
    }
  }
}

// A μ_k the scenario gives stays as given, and a μ_s below it is refused on the kinetic key with
// --set's own rule.
TEST(Map, VaryingStaticFrictionKeepsAKineticOneTheScenarioGives) {
  const std::filesystem::path file =
      std::filesystem::path(FOOTING_SOURCE_DIR) / "examples/slope_equal_legs.yaml";  // μ_k 0.5
  const Scenario sc = load_scenario(file);
  ModelSpec spec = sc.model;
  set_field(spec, "robot.friction.static", 0.9);
  EXPECT_EQ(compile(spec).robot.mu_kinetic(kFootA), 0.5);
  EXPECT_EQ(compile(spec).robot.mu_kinetic(kFootB), 0.5);
  MapSpec m{.q = {-0.1, 0.1, 3},
            .key = "robot.friction.static",
            .values = {0.3, 0.9, 2},
            .analysis = analysis_for_map(),
            .source = "--vary"};
  std::string set_rule, set_key;
  try {
    (void)load_scenario(file, {"robot.friction.static=0.3"});
    ADD_FAILURE() << "--set robot.friction.static=0.3 taken";
  } catch (const InputError& e) {
    set_key = e.key(), set_rule = e.rule();
  }
  EXPECT_EQ(set_key, "robot.friction.kinetic");
  EXPECT_EQ(set_rule, "robot.friction.kinetic[0] = 0.5: must be <= the static coefficient 0.3");
  Points got;
  try {
    map(sc.model, m, RunOptions{}, got);
    ADD_FAILURE() << "a map with μ_s = 0.3 < μ_k = 0.5 ran";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "--vary robot.friction.static=0.3");
    EXPECT_EQ(e.key(), set_key);
    EXPECT_EQ(e.rule(), set_rule);
  }
  EXPECT_TRUE(got.points.empty());
}

}  // namespace

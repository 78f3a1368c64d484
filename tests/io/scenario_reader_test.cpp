// Scenario YAML from untrusted hands: every document is either read or refused as bad input
// (InputError naming the source, the line, the key and the rule), within the limits of
// docs/cli.md; never a crash, an unbounded expansion or an internal error.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "footing/scenario.hpp"
#include "support/hostile_input.hpp"

namespace {

using namespace footing;
namespace fs = std::filesystem;

// The InputError loading `yaml` (with `sets`) throws.
InputError refused(const std::string& yaml, const std::vector<std::string>& sets = {}) {
  return test::refused_by([&] { (void)load_scenario_text(yaml, "s.yaml", {}, sets); });
}

bool mentions(const InputError& e, const std::string& part) {
  return std::string(e.what()).find(part) != std::string::npos;
}

TEST(ScenarioYaml, AnAliasInsideItselfIsRefused) {
  for (const char* yaml : {"a: &x {b: *x}\n", "robot: &r\n  mass: 1\n  again: *r\n",
                           "terrain: &t [1, *t]\n", "q: &s [[*s]]\n"}) {
    SCOPED_TRACE(yaml);
    const InputError e = refused(yaml);
    EXPECT_EQ(e.source(), "s.yaml");
    EXPECT_EQ(e.key(), "yaml");
    EXPECT_TRUE(mentions(e, "an alias refers to a map or list that contains it")) << e.what();
  }
}

TEST(ScenarioYaml, AliasesThatExpandPastTheLimitAreRefusedUnexpanded) {
  const std::string yaml = test::billion_laughs();
  ASSERT_LT(yaml.size(), 1000u);
  const InputError e = refused(yaml);
  EXPECT_TRUE(mentions(e, "more than 1000000 nodes with its aliases expanded")) << e.what();
  // Under the limit, aliases are read like the text they stand for.
  const Scenario sc = load_scenario_text("robot: {mass: &m 3, inertia: *m}\n", "s.yaml", {}, {});
  EXPECT_EQ(sc.model.robot.mass, 3);
  EXPECT_EQ(sc.model.robot.inertia, 3);
}

TEST(ScenarioYaml, NestingDeeperThanTheLimitIsRefused) {
  for (const int depth : {65, 3000}) {
    SCOPED_TRACE(depth);
    const auto n = static_cast<std::size_t>(depth);
    const InputError e = refused(fmt::format("q: {}{}", std::string(n, '['), std::string(n, ']')));
    EXPECT_TRUE(mentions(e, "maps and lists nest deeper than 64 levels")) << e.what();
  }
  // Sixty-four levels (the root map and 63 lists) are read: the value is then merely wrong.
  const InputError e = refused(fmt::format("q: {}{}", std::string(63, '['), std::string(63, ']')));
  EXPECT_EQ(e.key(), "q");
  EXPECT_TRUE(mentions(e, "must be a number")) << e.what();
}

TEST(ScenarioYaml, ADocumentLargerThanTheLimitIsRefused) {
  const std::string big = fmt::format("# {}\n", std::string(1 << 20, 'x'));
  EXPECT_TRUE(mentions(refused(big), "the document is larger than 1048576 bytes")) << big.size();
  // The same limit bounds a --set value.
  EXPECT_TRUE(mentions(refused("", {"q=" + big}), "larger than 1048576 bytes"));
}

TEST(ScenarioYaml, AKeyTwiceInOneMapIsRefusedAtItsSecondLine) {
  const InputError e = refused("robot:\n  mass: 1\n  mass: 2\n");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.key(), "mass");
  EXPECT_TRUE(mentions(e, "the key appears twice in one map (first on line 2)")) << e.what();
  EXPECT_EQ(refused("terrain: {type: slope}\nterrain: {type: zigzag}\n").line(), 2);
  EXPECT_TRUE(mentions(refused("", {"robot.leg_lengths={a: 1, a: 2}"}), "appears twice"));
  // One key in two spellings.
  const InputError dotted = refused("robot.mass: 1\nrobot:\n  mass: 2\n");
  EXPECT_EQ(dotted.line(), 3);
  EXPECT_EQ(dotted.key(), "robot.mass");
  EXPECT_TRUE(mentions(dotted, "is given twice (first on line 1)")) << dotted.what();
}

TEST(ScenarioYaml, AKeyThatIsNotAWordIsBadInput) {
  for (const char* yaml : {"[1, 2]: 3\n", "robot:\n  {a: 1}: 3\n", "? \n: 3\n"}) {
    SCOPED_TRACE(yaml);
    EXPECT_TRUE(mentions(refused(yaml), "a map's key must be a word")) << refused(yaml).what();
  }
}

TEST(ScenarioYaml, MessagesQuoteLongInputShortAndOnOneLine) {
  const std::string word(200'000, 'w');
  const std::vector<InputError> errors = {refused(fmt::format("robot:\n  mass: {}\n", word)),
                                          refused(fmt::format("{}: 1\n", word)),
                                          refused(fmt::format("terrain:\n  type: {}\n", word)),
                                          refused("", {fmt::format("robot.mass={}", word)}),
                                          refused("", {fmt::format("{}=1", word)}),
                                          refused("\"a\\nb\\u0001\": 1\n")};
  for (const InputError& e : errors) {
    const std::string what = e.what();
    EXPECT_LT(what.size(), 600u) << what.substr(0, 300);
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    EXPECT_EQ(what.find('\x01'), std::string::npos) << what;
  }
  EXPECT_TRUE(mentions(errors[0], fmt::format("'{}…'", std::string(80, 'w')))) << errors[0].what();
}

fs::path temp_path(const std::string& name) {
  return fs::temp_directory_path() / fmt::format("footing_reader_{}_{}", ::getpid(), name);
}

// The InputError loading the scenario file `path` throws.
InputError refused_file(const fs::path& path) {
  return test::refused_by([&] { (void)load_scenario(path); });
}

TEST(ScenarioFile, OnlyARegularFileWithinTheLimitIsRead) {
  const fs::path folder = temp_path("folder"), fifo = temp_path("fifo"), big = temp_path("big");
  fs::create_directories(folder);
  fs::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::ofstream(big) << "# " << std::string(1 << 20, 'x') << "\n";
  EXPECT_TRUE(mentions(refused_file(folder), "cannot be read: is a folder, not a file"));
  // A FIFO with no writer: refused at once, neither waited on nor read.
  EXPECT_TRUE(mentions(refused_file(fifo), "is not a regular file"));
  EXPECT_TRUE(mentions(refused_file("/dev/zero"), "is not a regular file"));
  EXPECT_TRUE(mentions(refused_file(big), "is larger than 1048576 bytes"));
  EXPECT_TRUE(mentions(refused_file(temp_path("absent")), "No such file or directory"));
  EXPECT_EQ(refused_file(folder).source(), folder.string());
  fs::remove_all(folder);
  fs::remove(fifo);
  fs::remove(big);
}

}  // namespace

namespace {

using namespace footing;

// A foot not given μ_k has the default 0.5, or its μ_s where that is smaller; given, μ_k is kept
// (and must not exceed μ_s).
TEST(ScenarioKeys, KineticFrictionFollowsAStaticOneGivenAlone) {
  const auto kinetic = [](const std::vector<std::string>& sets) {
    const Robot r = compile(load_scenario_text("", "s.yaml", {}, sets).model.robot);
    return std::array<double, 2>{r.mu_kinetic(kFootA), r.mu_kinetic(kFootB)};
  };
  EXPECT_EQ(kinetic({"robot.friction.static=0.4"}), (std::array<double, 2>{0.4, 0.4}));
  EXPECT_EQ(kinetic({"robot.friction.static=0.8"}), (std::array<double, 2>{0.5, 0.5}));
  EXPECT_EQ(kinetic({"robot.friction.static=[0.3, 0.9]"}), (std::array<double, 2>{0.3, 0.5}));
  EXPECT_EQ(kinetic({"robot.friction.static[1]=0.2"}), (std::array<double, 2>{0.5, 0.2}));
  EXPECT_EQ(kinetic({"robot.friction.static=0.4", "robot.friction.kinetic=0.1"}),
            (std::array<double, 2>{0.1, 0.1}));
  // One foot's μ_k given: the other foot's follows its own μ_s.
  EXPECT_EQ(kinetic({"robot.friction.static=[0.6, 0.3]", "robot.friction.kinetic[0]=0.2"}),
            (std::array<double, 2>{0.2, 0.3}));
  EXPECT_EQ(kinetic({"robot.friction.kinetic[1]=0.05", "robot.friction.static[0]=0.2"}),
            (std::array<double, 2>{0.2, 0.05}));
  EXPECT_TRUE(mentions(refused("", {"robot.friction.static=0.4", "robot.friction.kinetic=0.45"}),
                       "must be <= the static coefficient"));
}

TEST(ScenarioKeys, AVectorKeyRefusesOneNumberAndAPairKeyAnIndexBeyondOne) {
  EXPECT_TRUE(mentions(refused("robot: {com_offset: 0.1}\n"), "a vector [along, normal]"));
  EXPECT_NO_THROW(
      (void)load_scenario_text("robot: {com_offset: [0.01, 0.02]}\n", "s.yaml", {}, {}));
  const InputError e = refused("", {"robot.leg_lengths[2]=0.1"});
  EXPECT_EQ(e.key(), "robot.leg_lengths[2]");
  EXPECT_TRUE(mentions(e, "the index must be 0 (foot A) or 1 (foot B)"));
}

TEST(ScenarioKeys, AnAngleOutOfRangeIsReportedInTheUnitsItWasGivenIn) {
  EXPECT_TRUE(mentions(refused("", {"terrain.angle_deg=95"}), "terrain.angle_deg = 95°: must be"));
  const InputError rad = refused("", {"terrain.angle=25"});
  EXPECT_TRUE(mentions(rad, "terrain.angle = 25: must be"));
  EXPECT_TRUE(mentions(rad, "25 rad is 1432.39°; terrain.angle_deg takes degrees"));
}

}  // namespace

namespace footing {
namespace {

// Every field of a loaded scenario's model spec and settings, as text, to compare two loads.
std::string described(const Scenario& sc) {
  std::string s = fmt::format(
      "{} q={} t_end={} v0={} type={} mass={} legs={},{} mu={},{}", sc.source, sc.q, sc.t_end,
      sc.v0, sc.model.terrain.index(), sc.model.robot.mass, sc.model.robot.leg_lengths[0],
      sc.model.robot.leg_lengths[1], sc.model.robot.mu_static[0], sc.model.robot.mu_static[1]);
  if (const auto* p = std::get_if<PolylineSpec>(&sc.model.terrain))
    for (const Vec2& v : p->points) s += fmt::format(" ({},{})", v.x(), v.y());
  return s;
}

TEST(ScenarioSource, ALoadsOverridesLeaveTheSourceAsItWas) {
  const std::string yaml =
      "q: 0.1\nrobot: {mass: 2, leg_lengths: [0.1, 0.12]}\n"
      "terrain: {type: polyline, points: [[-1, 0], [0.2, 0], [0.2, 0.05], [1, 0.05]]}\n";
  const ScenarioSource source(yaml, "s.yaml", {});
  const std::string fresh = described(load_scenario_text(yaml, "s.yaml", {}));
  ASSERT_EQ(described(source.load()), fresh);
  // Overrides of keys the text gives, good and refused, each applied to that load alone.
  const std::vector<std::vector<std::string>> overrides = {
      {"robot.mass=5"},
      {"q=0.3", "robot.leg_lengths=[0.2, 0.2]"},
      {"terrain.points=[[-2, 0], [2, 0.1]]"},
      {"terrain.type=moon"},
      {"robot.mass=-1"},
      {"robot.leg_lengths[1]=0.15"},
  };
  for (const auto& sets : overrides) {
    SCOPED_TRACE(sets.front());
    std::string loaded, expected;
    try {
      loaded = described(source.load(sets));
    } catch (const InputError& e) {
      loaded = e.what();
    }
    try {
      expected = described(load_scenario_text(yaml, "s.yaml", {}, sets));
    } catch (const InputError& e) {
      expected = e.what();
    }
    EXPECT_EQ(loaded, expected);
    EXPECT_EQ(described(source.load()), fresh);
  }
}

}  // namespace
}  // namespace footing

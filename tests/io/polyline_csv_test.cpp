// A polyline's CSV file (terrain.file): what people write is read, and anything else is refused
// at its own line, never dropped or changed.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "footing/scenario.hpp"
#include "support/hostile_input.hpp"

namespace {

using namespace footing;
namespace fs = std::filesystem;

fs::path folder() {
  const fs::path d = fs::temp_directory_path() / fmt::format("footing_csv_{}", ::getpid());
  fs::create_directories(d);
  return d;
}

// The scenario of a polyline read from a file `name` in folder().
std::string scenario(const std::string& name) {
  return "terrain:\n  type: polyline\n  file: " + name + "\n";
}

std::vector<Vec2> points_of(const std::string& csv) {
  std::ofstream(folder() / "t.csv", std::ios::binary) << csv;
  const Scenario sc = load_scenario_text(scenario("t.csv"), "s.yaml", folder());
  return std::get<PolylineSpec>(sc.model.terrain).points;
}

// The InputError reading `csv` throws.
InputError refused(const std::string& csv) {
  std::ofstream(folder() / "t.csv", std::ios::binary) << csv;
  return test::refused_by([&] { (void)load_scenario_text(scenario("t.csv"), "s.yaml", folder()); });
}

const std::vector<Vec2> kStep = {{0, 0}, {1, 0.5}, {2.5, -1}};

TEST(PolylineCsv, ReadsWhatPeopleWrite) {
  const std::vector<std::string> files = {
      "0,0\n1,0.5\n2.5,-1\n",
      "x,y\n0,0\n1,0.5\n2.5,-1\n",
      "# a step\n# measured\nx (m), y (m)\n0, 0\n# the top\n1, 0.5\n2.5, -1\n",
      "x;y\r\n0;0\r\n1;0.5\r\n2.5;-1\r\n",
      "x\ty\n0\t0\n1\t0.5\n2.5\t-1",
      "  0   0  \n\n   \n\t\n1 0.5\n+2.5 -1e0\n",
      "\xEF\xBB\xBFx,y\n0,0\n1,0.5\n2.5,-1\n",
  };
  for (const std::string& csv : files) {
    SCOPED_TRACE(csv);
    EXPECT_EQ(points_of(csv), kStep);
  }
}

TEST(PolylineCsv, AByteOrderMarkBeforeAPointKeepsThePoint) {
  EXPECT_EQ(points_of("\xEF\xBB\xBF"
                      "0,0\n1,0.5\n2.5,-1\n"),
            kStep);
}

TEST(PolylineCsv, WhatIsNotTwoNumbersIsRefusedAtItsLine) {
  struct Case {
    std::string csv;
    int line;
    std::string rule;
  };
  const std::vector<Case> cases = {
      {"nan,nan\n0,0\n1,1\n", 1, "must be a finite number"},
      {"0,0,0\n1,1\n2,2\n", 1, "3 cells"},
      {"0x1,2\n1,1\n2,2\n", 1, "'0x1' is not a number"},
      {"0,0\n-1,,0\n", 2, "an empty cell"},
      {"0,0\n1,\n", 2, "an empty cell"},
      {"x,y\n0,0\nx,y\n1,1\n", 3, "is not a number"},
      {"# c\nx,y,z\n0,0\n1,1\n", 2, "a header names two columns (x, y), not 3"},
      {"x,1\n0,0\n1,1\n", 1, "'x' is not a number"},
      {"0,0\n1,1e999\n", 2, "out of the range of a double"},
      {"0 0\n1 1 # top\n", 2, "4 cells"},
      {"0,0\n1,1\n0.5,2\n", 3, "x must not decrease"},
      {"0,0\n1,1\n\n1,1\n", 4, "repeats the previous point"},
      {"0,0\n\xEF\xBB\xBF"
       "1,1\n",
       2, "is not a number"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.csv);
    const InputError e = refused(c.csv);
    EXPECT_EQ(e.source(), (folder() / "t.csv").string());
    EXPECT_EQ(e.line(), c.line) << e.what();
    EXPECT_EQ(e.key(), "terrain.file");
    EXPECT_NE(e.rule().find(c.rule), std::string::npos) << e.what();
  }
}

TEST(PolylineCsv, MorePointsThanTheLimitAreRefused) {
  std::string csv;
  csv.reserve(50'000'000);
  for (int i = 0; i <= 10'000'000; ++i) csv += "0 0\n";
  const InputError e = refused(csv);
  EXPECT_EQ(e.line(), 10'000'001);
  EXPECT_NE(e.rule().find("more than 10000000 points"), std::string::npos) << e.what();
}

TEST(PolylineCsv, OnlyARegularFileWithinTheLimitIsRead) {
  const fs::path d = folder(), fifo = d / "fifo.csv", big = d / "big.csv", sub = d / "sub";
  fs::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  fs::create_directories(sub);
  // A sparse file past the limit: refused by its size, before any of it is read.
  { std::ofstream(big) << "0,0\n"; }
  fs::resize_file(big, (std::size_t{256} << 20) + 1);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"/dev/zero", "is not a regular file"},
      {fifo.string(), "is not a regular file"},
      {sub.string(), "is a folder, not a file"},
      {big.string(), "is larger than 268435456 bytes"},
  };
  for (const auto& [file, rule] : cases) {
    SCOPED_TRACE(file);
    try {
      (void)load_scenario_text(scenario(file), "s.yaml", d);
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.source(), "s.yaml");
      EXPECT_EQ(e.line(), 3);
      EXPECT_EQ(e.key(), "terrain.file");
      EXPECT_NE(e.rule().find(rule), std::string::npos) << e.what();
    }
  }
  fs::remove(fifo);
  fs::remove(big);
}

}  // namespace

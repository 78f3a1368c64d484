// The footing binary on hostile input: every reproducer is bad input (exit 2, one line on stderr
// naming the file and the rule), within bounded time and memory, leaving no output file behind.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "support/hostile_input.hpp"
#include "support/process.hpp"

namespace {

namespace fs = std::filesystem;

fs::path work() {
  const fs::path d = fs::temp_directory_path() / fmt::format("footing_hostile_{}", ::getpid());
  fs::create_directories(d);
  return d;
}

fs::path write(const std::string& name, const std::string& text) {
  const fs::path p = work() / name;
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

struct Outcome {
  int code = -1;
  std::string out, err;
};

// The command line run on `args` with a time limit and, where no sanitizer reserves its shadow
// memory, a 2 GB address-space limit: a hang or an unbounded read fails the test, not the machine.
Outcome run(const std::string& args) {
  const fs::path err = work() / "stderr";
#if defined(__SANITIZE_ADDRESS__)
  const std::string limit;
#else
  const std::string limit = "ulimit -v 2097152; ";
#endif
  Outcome r;
  r.out = footing::test::capture(
      limit + "timeout 60 " + FOOTING_BINARY_DIR + "/footing " + args + " 2>" + err.string(),
      &r.code);
  std::ifstream e(err);
  r.err.assign(std::istreambuf_iterator<char>(e), {});
  return r;
}

std::string scenario_of_csv(const std::string& file) {
  return "terrain:\n  type: polyline\n  file: " + file + "\n";
}

struct Case {
  std::string args;
  std::vector<std::string> mentions;  // where and which rule the message names
};

TEST(Hostile, EveryReproducerIsOneLineOfBadInput) {
  const fs::path fifo = work() / "fifo", folder = work() / "folder";
  fs::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  fs::create_directories(folder);
  const std::string long_word(100'000, 'w');
  const auto csv = [](const std::string& name, const std::string& text) {
    write(name + ".csv", text);
    return write(name + ".yaml", scenario_of_csv(name + ".csv")).string();
  };
  const std::vector<Case> cases = {
      {"pose " + write("alias.yaml", "a: &x {b: *x}\n").string(),
       {"alias.yaml:1: yaml:", "an alias refers to a map or list that contains it"}},
      {"pose " + write("laughs.yaml", footing::test::billion_laughs()).string(),
       {"laughs.yaml", "more than 1000000 nodes"}},
      {"pose " + write("deep.yaml",
                       fmt::format("q: {}{}", std::string(5000, '['), std::string(5000, ']')))
                     .string(),
       {"deep.yaml", "nest deeper than 64 levels"}},
      {"pose " + write("big.yaml", fmt::format("# {}\n", std::string(2 << 20, 'x'))).string(),
       {"big.yaml", "larger than 1048576 bytes"}},
      {"pose " + write("twice.yaml", "robot:\n  mass: 1\n  mass: 2\n").string(),
       {"twice.yaml:3: mass:", "appears twice"}},
      {"pose " + write("listkey.yaml", "[1, 2]: 3\n").string(),
       {"listkey.yaml:1:", "a map's key must be a word"}},
      {"pose " + write("long.yaml", fmt::format("robot:\n  mass: {0}{0}\n", long_word)).string(),
       {"long.yaml:2: robot.mass:", "must be a number, not 'www", "…'"}},
      {"pose --set robot.mass=" + long_word, {"--set robot.mass=www", "…"}},
      {"sweep --q " + long_word + " --out " + (work() / "q.csv").string(), {"--q www", "…"}},
      {"pose /dev/zero", {"/dev/zero: file:", "is not a regular file"}},
      {"pose " + fifo.string(), {"fifo: file:", "is not a regular file"}},
      {"pose " + folder.string(), {"folder: file:", "is a folder, not a file"}},
      {"pose " + write("zero.yaml", scenario_of_csv("/dev/zero")).string(),
       {"zero.yaml:3: terrain.file:", "is not a regular file"}},
      {"pose " + write("fifocsv.yaml", scenario_of_csv(fifo.string())).string(),
       {"fifocsv.yaml:3:", "is not a regular file"}},
      {"pose " + write("foldercsv.yaml", scenario_of_csv(folder.string())).string(),
       {"foldercsv.yaml:3:", "is a folder"}},
      {"pose " + csv("nan", "nan,nan\n0,0\n1,1\n"), {"nan.csv:1: terrain.file:", "finite"}},
      {"pose " + csv("three", "0,0,0\n1,1\n2,0\n"), {"three.csv:1:", "3 cells"}},
      {"pose " + csv("hex", "0x10,1\n1,1\n2,0\n"), {"hex.csv:1:", "'0x10' is not a number"}},
      {"pose " + csv("empty", "0,0\n-1,,0\n2,0\n"), {"empty.csv:2:", "an empty cell"}},
      {"pose " + csv("down", "x,y\n0,0\n1,1\n# back\n0.5,0\n"),
       {"down.csv:5: terrain.file:", "x must not decrease"}},
      {"sweep " + csv("sweepdown", "0,0\n1,1\n0.5,0\n") + " --q 0:0.1:3 --out " +
           (work() / "down.csv.out.csv").string(),
       {"sweepdown.csv:3:"}},
      {"sweep " + write("sweepalias.yaml", "a: &x [*x]\n").string() + " --q 0:0.1:3 --out " +
           (work() / "alias.out.csv").string(),
       {"sweepalias.yaml:1:", "alias"}},
      // Plausible-looking values whose work would grow without bound, and absurd ones.
      {"pose --set terrain.type=zigzag --set terrain.half_base=1e-9 --set terrain.gap=0",
       {"terrain.half_base = 1e-09", "at most 10000 (the terrain detail limit"}},
      {"sweep --set terrain.type=sinusoid --set terrain.period=1e-7 --q 0:1:3 --out " +
           (work() / "period.out.csv").string(),
       {"terrain.period = 1e-07", "the terrain detail limit"}},
      {"pose --set terrain.type=zigzag_fourier --set terrain.harmonics=10000",
       {"terrain.harmonics = 10000", "highest harmonic", "the terrain detail limit"}},
      // A terrain the default robot stands on: the huge robot is at fault, and named.
      {"draw --set terrain.type=zigzag --set robot.spine_length=1e6 --out " +
           (work() / "spine.out.svg").string(),
       {"--set robot.spine_length=1e6: robot.spine_length: robot.spine_length = 1000000: "
        "the robot's reach from foot A (2 × 1e+06 m, set by robot.spine_length, robot.leg_lengths",
        "periods of the terrain (terrain.half_base: its period 2·half_base + gap = 0.25 m)",
        "the terrain detail limit"}},
      {"pose " + std::string(FOOTING_SOURCE_DIR) +
           "/examples/sinusoid.yaml --set robot.spine_length=1e6",
       {"--set robot.spine_length=1e6: robot.spine_length: robot.spine_length = 1000000: "
        "the robot's reach from foot A (2 × 1e+06 m",
        "spans 5e+06 periods of the terrain (terrain.period: its period = 0.4 m)"}},
      {"draw --set robot.com_offset=[1000,0] --out " + (work() / "com.out.svg").string(),
       {"robot.com_offset[0] = 1000", "within 10 times the robot's size"}},
      {"draw --set gravity=1e-320 --out " + (work() / "gravity.out.svg").string(),
       {"gravity = 1e-320", "must be in [1e-06, 1000000]"}},
      {"map --q 0:0.1:3 --vary robot.mass=1:2:100000000 --out " +
           (work() / "vary.out.csv").string(),
       {"--vary", "at most 10000 (the map values limit"}},
      // Values of the wrong shape, and messages in the user's own terms.
      {"pose --set robot.com_offset=0.1", {"robot.com_offset:", "a vector [along, normal]"}},
      {"pose --set robot.leg_lengths[2]=0.1", {"robot.leg_lengths[2]:", "index must be 0"}},
      {"pose --set terrain.angle_deg=95", {"terrain.angle_deg = 95°", "(-90°, 90°)"}},
      {"pose --set terrain.angle=25", {"terrain.angle = 25", "in radians", "angle_deg"}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.args.substr(0, 200));
    const Outcome r = run(c.args);
    EXPECT_EQ(r.code, 2) << r.err.substr(0, 500);
    EXPECT_TRUE(r.out.empty()) << r.out.substr(0, 500);
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err.substr(0, 500);
    EXPECT_LT(r.err.size(), 600u) << r.err.substr(0, 500);
    for (const std::string& m : c.mentions)
      EXPECT_NE(r.err.find(m), std::string::npos) << m << " in " << r.err.substr(0, 500);
  }
  // The sweeps refused above wrote nothing, not even their temporary files.
  for (const fs::directory_entry& e : fs::directory_iterator(work()))
    EXPECT_EQ(e.path().string().find(".out.csv"), std::string::npos) << e.path();
  EXPECT_FALSE(fs::exists(work() / "q.csv"));
  fs::remove_all(work());
}

// A polyline of a million points is real, and is read.
TEST(Hostile, AMillionPointPolylineIsRead) {
  std::string text = "x,y\n";
  for (int i = 0; i < 1'000'000; ++i) text += fmt::format("{},{}\n", i * 1e-5 - 5, i % 2 * 1e-3);
  write("million.csv", text);
  const Outcome r = run("pose " + write("million.yaml", scenario_of_csv("million.csv")).string());
  EXPECT_EQ(r.code, 0) << r.err;
  fs::remove_all(work());
}

}  // namespace

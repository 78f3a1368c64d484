// The footing binary's outputs: files written whole or not at all (also when two runs write one
// file, or a signal stops a run), failed writes reported, and one-line errors for bad options and
// for requests beyond the limits of docs/cli.md.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "support/process.hpp"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using footing::test::Outcome;
using footing::test::run_shell;

const std::string kFooting = std::string(FOOTING_BINARY_DIR) + "/footing";

// footing ARGS, stopped after 60 s (exit 124) should it run on.
Outcome run(const std::string& args) { return run_shell("timeout 60 " + kFooting + " " + args); }

std::string example(const std::string& name) {
  return std::string(FOOTING_SOURCE_DIR) + "/examples/" + name;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// An empty folder of this test's own.
fs::path fresh_folder(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("footing_output_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// footing ARGS started in the background, stdout and stderr discarded, with the stop signals at
// their default action whatever this process inherited.
pid_t spawn(const std::vector<std::string>& args) {
  std::vector<std::string> all = {kFooting};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&files, 2, "/dev/null", O_WRONLY, 0);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t stop, none;
  sigemptyset(&stop);
  sigemptyset(&none);
  for (int s : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&stop, s);
  posix_spawnattr_setsigdefault(&attr, &stop);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);
  pid_t pid = -1;
  const int failed = posix_spawn(&pid, kFooting.c_str(), &files, &attr, argv.data(), environ);
  posix_spawnattr_destroy(&attr);
  posix_spawn_file_actions_destroy(&files);
  return failed ? -1 : pid;
}

// The wait status of `pid`, killing it should it still run after 60 s.
int wait_for(pid_t pid) {
  int status = 0;
  for (int k = 0; k < 6000; ++k) {
    if (::waitpid(pid, &status, WNOHANG) == pid) return status;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ::kill(pid, SIGKILL);
  ::waitpid(pid, &status, 0);
  return status;
}

// Two runs writing one file at the same time: each renames a whole output of its own over it.
TEST(Output, TwoRunsWritingOneFileBothWriteItWhole) {
  const fs::path dir = fresh_folder("concurrent");
  const fs::path shared = dir / "sweep.csv", alone = dir / "alone.csv";
  const std::vector<std::string> sweep = {"sweep",     example("zigzag_ridge.yaml"),
                                          "--q",       "-0.1:0.3:200001",
                                          "--columns", "q,pitch,mu_star_A",
                                          "--threads", "1",
                                          "--quiet",   "--out"};
  // The file gets the permissions a new file gets (0666 less the umask), not mkstemp's 0600.
  const mode_t before = ::umask(027);
  auto args = sweep;
  args.push_back(shared.string());
  const pid_t first = spawn(args), second = spawn(args);
  args.back() = alone.string();
  const pid_t reference = spawn(args);
  ::umask(before);
  ASSERT_GT(first, 0);
  ASSERT_GT(second, 0);
  ASSERT_GT(reference, 0);
  for (pid_t pid : {first, second, reference}) {
    const int status = wait_for(pid);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
  }
  const std::string expected = slurp(alone);
  EXPECT_EQ(std::count(expected.begin(), expected.end(), '\n'), 200002);
  EXPECT_TRUE(slurp(shared) == expected) << "the shared file is not one run's whole output";
  EXPECT_EQ(entries(dir), (std::vector<std::string>{"alone.csv", "sweep.csv"}));
  EXPECT_EQ(fs::status(shared).permissions(),
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  fs::remove_all(dir);
}

// SIGINT, SIGTERM or SIGHUP in the middle of a long sweep: no file is left behind, and the run
// still dies of the signal.
TEST(Output, AStopSignalLeavesNoFile) {
  for (const std::string ext : {".csv", ".npy", ".json"})
    for (int signal : {SIGINT, SIGTERM, SIGHUP}) {
      SCOPED_TRACE(ext + " signal " + std::to_string(signal));
      const fs::path dir = fresh_folder("signal");
      const pid_t pid = spawn({"sweep", "--q", "0:1:100000000", "--threads", "1", "--quiet",
                               "--out", (dir / ("sweep" + ext)).string()});
      ASSERT_GT(pid, 0);
      // Until the temporary file holds rows.
      bool writing = false;
      for (int k = 0; k < 2000 && !writing; ++k) {
        for (const auto& e : fs::directory_iterator(dir)) writing |= fs::file_size(e.path()) > 0;
        if (!writing) std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
      EXPECT_TRUE(writing);
      ::kill(pid, signal);
      const int status = wait_for(pid);
      EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == signal) << status;
      EXPECT_EQ(entries(dir), std::vector<std::string>{});
      fs::remove_all(dir);
    }
}

TEST(Output, AFailedWriteToStandardOutputIsReported) {
  for (const std::string args : {"pose --format json", "scenario-keys", "--help"}) {
    SCOPED_TRACE(args);
    const Outcome r = run_shell(kFooting + " " + args + " > /dev/full");
    EXPECT_EQ(r.code, 1);
    EXPECT_EQ(r.err, "footing: cannot write to standard output: No space left on device\n");
  }
}

// A file that cannot grow (the file size limit of `ulimit -f`, its signal ignored) fails the run:
// the message names the file and the system's reason, and nothing is left behind. The sweep fails
// in a write, the small simulation when its file is flushed. stderr goes to the pipe with stdout
// (the limit would refuse a file the message too).
TEST(Output, AFailedWriteToAFileNamesItAndTheReason) {
  const fs::path dir = fresh_folder("full");
  const fs::path csv = dir / "sweep.csv", sim = dir / "sim.csv";
  for (const auto& [blocks, args, file] :
       {std::tuple{8, "sweep --q 0:1:1000 --quiet --out " + csv.string(), csv},
        std::tuple{0, "simulate --t-end 0.01 --out " + sim.string(), sim}}) {
    SCOPED_TRACE(args);
    const Outcome r = run_shell("trap '' XFSZ; ulimit -f " + std::to_string(blocks) + "; exec " +
                                kFooting + " " + args + " 2>&1");
    EXPECT_EQ(r.code, 1);
    EXPECT_EQ(r.out, "footing: cannot write " + file.string() + ": File too large\n");
    EXPECT_EQ(entries(dir), std::vector<std::string>{});
  }
  fs::remove_all(dir);
}

TEST(Output, AnOutputThatIsADirectoryIsBadInput) {
  const fs::path dir = fresh_folder("directory");
  for (const std::string name : {"x.csv", "x.json", "x.svg"}) fs::create_directory(dir / name);
  for (const auto& [args, out] :
       {std::pair{std::string("sweep --q 0:1:5 --out "), dir / "x.csv"},
        std::pair{std::string("simulate --t-end 0.1 --out "), dir / "x.json"},
        std::pair{std::string("draw --out "), dir / "x.svg"}}) {
    SCOPED_TRACE(args);
    const Outcome r = run(args + out.string());
    EXPECT_EQ(r.code, 2);
    EXPECT_EQ(r.err, "footing: --out " + out.string() + ": is a directory\n");
    EXPECT_TRUE(fs::is_directory(out));
  }
  EXPECT_EQ(entries(dir), (std::vector<std::string>{"x.csv", "x.json", "x.svg"}));
  fs::remove_all(dir);
}

struct BadOption {
  std::string args, message;  ///< message: stderr without "footing: " and the newline, or ""
};

// Every error is one line starting "footing:"; bounds are written as they are read; a number
// option refuses what is not a finite number, as the scenario keys do.
TEST(Output, BadOptionsGiveOneLineErrors) {
  const fs::path dir = fresh_folder("options");
  const std::string csv = (dir / "sweep.csv").string(), svg = (dir / "fbd.svg").string();
  const BadOption cases[] = {
      {"sweep --q 0:1:5 --threads -1 --out " + csv, "--threads -1: must be a number >= 0"},
      {"simulate --t-end 0", "--t-end 0: must be a number > 0"},
      {"simulate --t-end -2", "--t-end -2: must be a number > 0"},
      {"simulate --t-end 1 --samples-every 0", "--samples-every 0: must be a number > 0"},
      {"pose --q nan", "--q nan: must be a finite number"},
      {"pose --q inf", "--q inf: must be a finite number"},
      {"pose --q 1e400", "--q 1e400: must be a finite number"},
      {"pose --q abc", "--q abc: must be a number"},
      {"draw --q -inf --out " + svg, "--q -inf: must be a finite number"},
      {"simulate --t-end nan", "--t-end nan: must be a finite number"},
      {"simulate --t-end inf", "--t-end inf: must be a finite number"},
      {"simulate --t-end 1 --q0 nan", "--q0 nan: must be a finite number"},
      {"simulate --t-end 1 --v0 -inf", "--v0 -inf: must be a finite number"},
      {"simulate --t-end 1 --samples-every nan", "--samples-every nan: must be a finite number"},
      {"sweep --q 0:1 --out " + csv, ""},
      {"pose --format xml", ""},
      {"pose --bogus", ""},
      {"simulate", ""},
      {"frobnicate", ""},
      {"", ""},
  };
  for (const BadOption& c : cases) {
    SCOPED_TRACE(c.args);
    const Outcome r = run(c.args);
    EXPECT_EQ(r.code, 2);
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_EQ(r.err.rfind("footing: ", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.err.back(), '\n');
    EXPECT_LT(r.err.size(), 200u) << r.err;
    if (!c.message.empty()) {
      EXPECT_EQ(r.err, "footing: " + c.message + "\n");
    }
  }
  EXPECT_EQ(entries(dir), std::vector<std::string>{});
  fs::remove_all(dir);
}

// Requests beyond the limits of docs/cli.md are refused before any work, with exit 2 and a
// message naming the limit: nothing is written and nothing runs on.
TEST(Output, RequestsBeyondTheLimitsAreRefusedAtOnce) {
  const fs::path dir = fresh_folder("limits");
  const fs::path json = dir / "sim.json", report = dir / "report";
  const fs::path long_case = dir / "long.yaml";
  // The slope example slides on without end: its simulations run as long as they are asked to.
  const std::string slope = example("dynamics_slope.yaml");
  std::string text = slurp(slope);
  const std::size_t at = text.find("t_end: 1.0}");
  ASSERT_NE(at, std::string::npos);
  std::ofstream(long_case) << text.replace(at, 10, "t_end: 1.0e5");
  const BadOption cases[] = {
      // 3·10⁷ sample intervals (3 GB of samples).
      {"simulate " + slope + " --t-end 30 --samples-every 1e-6 --out " + json.string(),
       "sample limit"},
      {"simulate " + slope + " --t-end 100 --samples-every 1e-5 --format json", "sample limit"},
      // 10⁷ steps of the default 0.01 s, 10⁹ of 1e-9 s.
      {"simulate " + slope + " --t-end 1e5 --samples-every 1e3 --out " + json.string(),
       "simulation length limit"},
      {"simulate " + slope + " --t-end 1 --set dynamics.max_step=1e-9", "simulation length limit"},
      {"report " + long_case.string() + " --quiet --out " + report.string(),
       long_case.string() + ": dynamics.t_end: longer than"},
      // Beyond what any simulation may ask (DynamicsOptions' own check, as the scenario reads it).
      {"report --set dynamics.t_end=1e9 --quiet --out " + report.string(),
       "dynamics.t_end: must be <= 1e+07 s"},
  };
  for (const BadOption& c : cases) {
    SCOPED_TRACE(c.args);
    const Outcome r = run(c.args);
    EXPECT_EQ(r.code, 2);
    EXPECT_TRUE(r.out.empty()) << r.out.substr(0, 200);
    EXPECT_EQ(r.err.rfind("footing: ", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
  }
  EXPECT_EQ(entries(dir), std::vector<std::string>{"long.yaml"});
  fs::remove_all(dir);
}

// At the limits themselves a simulation runs: only what lies beyond them is refused. The built-in
// default robot sticks at once, so these runs cost their samples only.
TEST(Output, RequestsAtTheLimitsRun) {
  for (const std::string args :
       {"simulate --t-end 1e4 --samples-every 1e-2", "simulate --t-end 1e4 --samples-every 1e3"}) {
    SCOPED_TRACE(args);
    const Outcome r = run(args);
    EXPECT_EQ(r.code, 0) << r.err;
  }
  EXPECT_EQ(run("simulate --t-end 1.0001e4 --samples-every 1e3").code, 2);
  EXPECT_EQ(run("simulate --t-end 1e4 --samples-every 0.99e-2").code, 2);
}

}  // namespace

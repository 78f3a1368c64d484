// `footing sweep` and `footing map` at the edges: the last shard of a huge sweep, a count beyond
// the limit, a range whose width overflows, threads that cannot be started, --vary's messages.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/process.hpp"

namespace {

namespace fs = std::filesystem;

struct Outcome {
  int code = -1;
  std::string err;
};

// Runs footing with `args` after the shell commands `before` (e.g. a ulimit); stderr is returned.
Outcome footing(const std::string& args, const std::string& before = "") {
  Outcome r;
  r.err = footing::test::capture("sh -c '" + before + " exec " + std::string(FOOTING_BINARY_DIR) +
                                     "/footing " + args + "' 2>&1 >/dev/null",
                                 &r.code);
  return r;
}

std::vector<std::string> lines(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

fs::path temp(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / name;
  fs::remove(p);
  return p;
}

TEST(SweepLimits, TheLastShardOfTenBillionPosesIsItsLastTenRows) {
  const fs::path out = temp("footing_last_shard.csv");
  const Outcome r = footing(
      "sweep --q 0:1:10000000000 --shard 1000000000/1000000000 --columns q "
      "--quiet --out " +
      out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  const std::vector<std::string> rows = lines(out);
  ASSERT_EQ(rows.size(), 10u);  // no header: not the first shard
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const double q = std::stod(rows[k]);
    // Row 9999999990 + k of 10¹⁰ evenly spaced q on [0, 1].
    EXPECT_NEAR(q, (9999999990.0 + static_cast<double>(k)) / 9999999999.0, 1e-15) << rows[k];
  }
  EXPECT_EQ(rows.back(), "1");
}

TEST(SweepLimits, ACountAboveTheLimitIsBadInput) {
  const fs::path out = temp("footing_too_many.csv");
  for (const char* q : {"0:1:9223372036854775807", "0:1:1000000000001"}) {
    const Outcome r = footing(std::string("sweep --q ") + q + " --quiet --out " + out.string());
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("COUNT must be at most 1000000000000"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
  }
  const Outcome grid =
      footing("map --q 0:1:1000000 --vary robot.mass=1:2:2000000 --quiet --out " + out.string());
  EXPECT_EQ(grid.code, 2) << grid.err;
  EXPECT_NE(grid.err.find("--vary"), std::string::npos) << grid.err;
}

TEST(SweepLimits, ARangeWiderThanADoubleHoldsHasFiniteQ) {
  const fs::path out = temp("footing_wide.csv");
  const Outcome r = footing("sweep --q=-1e308:1e308:3 --columns q --quiet --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(lines(out), (std::vector<std::string>{"q", "-1e+308", "0", "1e+308"}));
}

// With little address space, the thousandth thread cannot be started: a clear error, the
// started threads joined (no abort), and no file left behind.
TEST(SweepLimits, AThreadThatCannotStartIsAClearErrorAndLeavesNoFile) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer reserves its shadow memory beyond any small ulimit -v";
#endif
  const fs::path out = temp("footing_threads.csv");
  const Outcome r =
      footing("sweep --q 0:0.4:300000 --columns q --threads 1000 --quiet --out " + out.string(),
              "ulimit -v 1500000;");
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("cannot start thread"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(out.string() + ".partial"));
}

TEST(SweepLimits, VaryErrorsNameVary) {
  const fs::path out = temp("footing_vary.csv");
  for (const char* vary : {"robot.mass=-1:1:3", "robot.mas=1:2:3", "terrain.radius=0.1:0.2:2"}) {
    const Outcome r =
        footing(std::string("map --q 0:0.1:3 --vary ") + vary + " --quiet --out " + out.string());
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_EQ(r.err.rfind("footing: --vary ", 0), 0u) << r.err;
    EXPECT_EQ(r.err.find("--set"), std::string::npos) << r.err;
  }
}

}  // namespace

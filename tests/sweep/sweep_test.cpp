// The ordered parallel runner, ranges and shards: order and content for any thread count, memory
// bounded whatever the number of items, failures carried to the caller.
#include "footing/sweep.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <limits>
#include <stdexcept>
#include <string>

namespace {

using namespace footing;

struct Nothing : ItemContext {};

std::unique_ptr<ItemContext> nothing() { return std::make_unique<Nothing>(); }

// Item i's text: its index and a line end.
void index_line(long i, ItemContext&, std::string& out) { out += std::to_string(i) + '\n'; }

std::string expected_lines(long begin, long end) {
  std::string s;
  for (long i = begin; i < end; ++i) s += std::to_string(i) + '\n';
  return s;
}

TEST(Runner, WritesEveryItemInOrderForAnyThreadCountAndBlock) {
  for (int threads : {1, 2, 3, 8})
    for (long block : {1L, 7L, 256L}) {
      RunOptions opt;
      opt.threads = threads;
      opt.block = block;
      std::string got;
      run_ordered(5, 2005, opt, nothing, index_line, [&](const std::string& t) { got += t; });
      EXPECT_EQ(got, expected_lines(5, 2005)) << threads << " threads, block " << block;
    }
}

// No thread computes an item more than (2·threads + threads) blocks ahead of what was written:
// what is held in memory does not grow with the number of items.
TEST(Runner, ComputesAtMostAFixedNumberOfBlocksAheadOfTheWriter) {
  for (int threads : {1, 2, 4}) {
    RunOptions opt;
    opt.threads = threads;
    opt.block = 16;
    std::atomic<long> written{0}, worst_lead{0};
    const long items = 200000;
    run_ordered(
        0, items, opt, nothing,
        [&](long i, ItemContext&, std::string& out) {
          const long lead = i - written.load();
          long w = worst_lead.load();
          while (lead > w && !worst_lead.compare_exchange_weak(w, lead)) {
          }
          out += 'x';
        },
        [&](const std::string& t) { written += static_cast<long>(t.size()); });
    EXPECT_EQ(written.load(), items);
    EXPECT_LT(worst_lead.load(), 3L * threads * opt.block + opt.block) << threads << " threads";
  }
}

TEST(Runner, AFailingItemStopsTheRunAndReachesTheCaller) {
  RunOptions opt;
  opt.threads = 2;
  opt.block = 4;
  long calls = 0;
  const auto failing = [](long i, ItemContext&, std::string& out) {
    if (i == 333) throw std::runtime_error("item 333");
    out += '.';
  };
  EXPECT_THROW(run_ordered(0, 100000, opt, nothing, failing, [&](const std::string&) { ++calls; }),
               std::runtime_error);
  EXPECT_LT(calls, 100000 / 4);
}

TEST(Runner, ProgressReachesTheTotal) {
  for (int threads : {1, 2}) {
    RunOptions opt;
    opt.threads = threads;
    opt.block = 10;
    long last = -1, total_seen = 0;
    opt.progress = [&](long done, long total) {
      EXPECT_GE(done, last);
      last = done;
      total_seen = total;
    };
    run_ordered(0, 95, opt, nothing, index_line, [](const std::string&) {});
    EXPECT_EQ(last, 95);
    EXPECT_EQ(total_seen, 95);
  }
}

TEST(Range, BothEndsIncludedAndBadTextRejected) {
  const Range r = parse_range("-0.2:0.2:5");
  EXPECT_EQ(r.count, 5);
  EXPECT_EQ(r.at(0), -0.2);
  EXPECT_EQ(r.at(4), 0.2);
  EXPECT_DOUBLE_EQ(r.at(2), 0.0);
  EXPECT_EQ(parse_range("3:4:1").at(0), 3.0);
  for (const char* bad : {"0:1", "a:1:3", "0:1:0", "0:1:2.5", "0:inf:3", "0:1:3:4"})
    EXPECT_THROW(parse_range(bad), std::invalid_argument) << bad;
}

// The N shards tile [0, total) in order, sizes differing by at most one.
TEST(Shard, PartsTileTheRange) {
  for (long total : {0L, 1L, 7L, 1000L, 1000003L})
    for (long n : {1L, 2L, 3L, 8L, 13L}) {
      long next = 0, smallest = total, largest = 0;
      for (long k = 1; k <= n; ++k) {
        const Shard s{k, n};
        EXPECT_EQ(s.begin(total), next);
        next = s.end(total);
        smallest = std::min(smallest, s.end(total) - s.begin(total));
        largest = std::max(largest, s.end(total) - s.begin(total));
      }
      EXPECT_EQ(next, total);
      EXPECT_LE(largest - smallest, 1);
    }
  // The largest counts the options allow: total · K passes 2^63, the parts still tile the range.
  // Each part's size is total / N or one more (total = N · (total / N) + total % N).
  constexpr long kMax = std::numeric_limits<long>::max();
  for (long n : {2L, 3L, 7L, kMax / 2, kMax}) {
    long next = 0;
    for (long k : {1L, 2L}) {
      const Shard s{k, n};
      EXPECT_EQ(s.begin(kMax), next) << n;
      next = s.end(kMax);
      EXPECT_GE(next - s.begin(kMax), kMax / n) << n;
      EXPECT_LE(next - s.begin(kMax), kMax / n + 1) << n;
    }
    EXPECT_EQ(Shard({n, n}).end(kMax), kMax) << n;
  }
  EXPECT_EQ(parse_shard("3/8").index, 3);
  for (const char* bad : {"0/3", "4/3", "3", "a/b", "1/0"})
    EXPECT_THROW(parse_shard(bad), std::invalid_argument) << bad;
}

}  // namespace

// The typed sweep: its rows are the analyses one by one, the same bits for any thread count and
// block size, shards that concatenate to the whole, a cancel that stops early; ranges and shards
// that stay exact at the ends of what a long and a double hold.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "footing/scenario.hpp"
#include "footing/sweep.hpp"

namespace {

using namespace footing;

// Every block's first index, numbers and codes, as handed over.
struct Collect final : SweepSink {
  std::vector<long> firsts;
  std::vector<double> numbers;
  std::vector<std::int8_t> codes;
  std::vector<Analysis> analyses;
  long rows = 0;
  bool started = false, finished = false;
  void start(const RunExtent&) override { started = true; }
  void write(const SweepBlock& b, const std::string&) override {
    EXPECT_EQ(b.first, firsts.empty() ? b.first : rows + firsts.front()) << "out of order";
    firsts.push_back(b.first);
    numbers.insert(numbers.end(), b.numbers.begin(), b.numbers.end());
    codes.insert(codes.end(), b.codes.begin(), b.codes.end());
    analyses.insert(analyses.end(), b.analyses.begin(), b.analyses.end());
    rows += b.rows;
  }
  void finish(const RunExtent&) override { finished = true; }
  // The numbers' bits: NaN compares unequal, its bits do not.
  std::vector<std::uint64_t> bits() const {
    std::vector<std::uint64_t> out(numbers.size());
    std::memcpy(out.data(), numbers.data(), numbers.size() * sizeof(double));
    return out;
  }
};

Model sinusoid() {
  return compile(
      load_scenario(std::filesystem::path(FOOTING_SOURCE_DIR) / "examples/sinusoid.yaml").model);
}

int column(const std::string& name) {
  for (int k = 0; k < sweep_column_count(); ++k)
    if (sweep_column(k).name == name) return k;
  ADD_FAILURE() << name;
  return -1;
}

double nan_if_none(const std::optional<double>& v) {
  return v ? *v : std::numeric_limits<double>::quiet_NaN();
}

void expect_same_number(double got, double want, const std::string& what) {
  if (std::isnan(want))
    EXPECT_TRUE(std::isnan(got)) << what << " " << got;
  else
    EXPECT_EQ(got, want) << what;
}

// Each row's cells are read from the analysis at that q, computed here one by one.
TEST(TypedSweep, RowsAreTheAnalysesOneByOne) {
  const Model model = sinusoid();
  const Range range{0.0, 0.4, 97};
  SweepSpec spec;
  spec.q = range;
  const SweepLayout layout = sweep_layout(spec.columns);
  Collect got;
  RunOptions opt;
  opt.threads = 2;
  opt.block = 10;
  const RunResult r = sweep(model, spec, opt, got);
  EXPECT_EQ(r.rows, 97);
  EXPECT_FALSE(r.cancelled);
  ASSERT_EQ(got.rows, 97);
  EXPECT_TRUE(got.started && got.finished);
  const auto slot = [&](const char* name) {
    return layout.slot[static_cast<std::size_t>(column(name))];
  };
  Workspace ws;
  int with_statics = 0;
  for (long i = 0; i < 97; ++i) {
    const Analysis a = analyze(model, ws, range.at(i));
    const auto num = [&](const char* name) {
      return got.numbers[static_cast<std::size_t>(i * layout.numbers + slot(name))];
    };
    const auto code = [&](const char* name) {
      return got.codes[static_cast<std::size_t>(i * layout.codes + slot(name))];
    };
    const std::string at = "row " + std::to_string(i);
    EXPECT_EQ(num("q"), range.at(i)) << at;
    EXPECT_EQ(code("status"), static_cast<int>(a.pose.status)) << at;
    EXPECT_EQ(sweep_word(column("status"), code("status")), to_string(a.pose.status));
    if (a.pose.status != PoseStatus::ok) {
      EXPECT_TRUE(std::isnan(num("pitch"))) << at;
      EXPECT_EQ(code("body_contact"), -1) << at;
      continue;
    }
    EXPECT_EQ(num("pitch"), a.pose.pitch) << at;
    EXPECT_EQ(num("com_x"), a.pose.com_W.x()) << at;
    EXPECT_EQ(num("contact_B_y"), a.pose.contacts[1].point_W.y()) << at;
    EXPECT_EQ(code("contact_B_feature"), static_cast<int>(a.pose.contacts[1].feature)) << at;
    EXPECT_EQ(code("seed_case"), static_cast<int>(a.pose.seed_case)) << at;
    EXPECT_EQ(code("body_contact"), a.pose.body_contact ? 1 : 0) << at;
    const Statics& s = *a.statics;
    ++with_statics;
    EXPECT_EQ(code("feasible"), s.feasible ? 1 : 0) << at;
    expect_same_number(num("margin"), nan_if_none(s.margin), at + " margin");
    expect_same_number(num("lambda_lo"), nan_if_none(s.lambda_lo), at + " lambda_lo");
    expect_same_number(num("mu_star_A"), s.mu_star ? (*s.mu_star)[0] : std::nan(""), at);
    expect_same_number(num("dV"), nan_if_none(a.dV), at + " dV");
    expect_same_number(num("tilt_up"), nan_if_none(s.critical_tilt_up), at + " tilt_up");
  }
  EXPECT_GT(with_statics, 50);
}

TEST(TypedSweep, TheSameBitsForAnyThreadCountAndBlockSize) {
  const Model model = sinusoid();
  SweepSpec spec;
  spec.q = Range{-0.05, 0.45, 211};
  Collect first;
  RunOptions one;
  one.threads = 1;
  sweep(model, spec, one, first);
  ASSERT_EQ(first.rows, 211);
  for (int threads : {1, 2, 7})
    for (long block : {1L, 3L, 64L, 1000L}) {
      RunOptions opt;
      opt.threads = threads;
      opt.block = block;
      Collect got;
      sweep(model, spec, opt, got);
      EXPECT_EQ(got.bits(), first.bits()) << threads << " threads, block " << block;
      EXPECT_EQ(got.codes, first.codes) << threads << " threads, block " << block;
    }
}

TEST(TypedSweep, ShardsConcatenateToTheWhole) {
  const Model model = sinusoid();
  SweepSpec spec;
  spec.q = Range{0.0, 0.4, 101};
  spec.columns = parse_sweep_columns("q,status,mu_star_A,margin");
  Collect whole;
  sweep(model, spec, {}, whole);
  for (long n : {2L, 3L, 7L}) {
    std::vector<double> numbers;
    std::vector<std::int8_t> codes;
    long next = 0;
    for (long k = 1; k <= n; ++k) {
      RunOptions opt;
      opt.shard = {k, n};
      opt.block = 4;
      Collect part;
      sweep(model, spec, opt, part);
      if (!part.firsts.empty()) {
        EXPECT_EQ(part.firsts.front(), next);
      }
      next += part.rows;
      numbers.insert(numbers.end(), part.numbers.begin(), part.numbers.end());
      codes.insert(codes.end(), part.codes.begin(), part.codes.end());
    }
    EXPECT_EQ(next, 101);
    Collect joined;
    joined.numbers = numbers;
    EXPECT_EQ(joined.bits(), whole.bits()) << n << " shards";
    EXPECT_EQ(codes, whole.codes) << n << " shards";
  }
}

TEST(TypedSweep, AnExplicitListOfQIsTheRangesRows) {
  const Model model = sinusoid();
  const Range range{0.0, 0.3, 13};
  std::vector<double> list;
  for (long i = 0; i < range.count; ++i) list.push_back(range.at(i));
  SweepSpec by_range, by_list;
  by_range.q = range;
  by_list.q = list;
  by_list.keep_analyses = true;
  Collect a, b;
  sweep(model, by_range, {}, a);
  sweep(model, by_list, {}, b);
  EXPECT_EQ(a.bits(), b.bits());
  ASSERT_EQ(b.analyses.size(), 13u);
  EXPECT_EQ(b.analyses[5].pose.q, range.at(5));
}

TEST(TypedSweep, CancelStopsBetweenBlocks) {
  const Model model = sinusoid();
  SweepSpec spec;
  spec.q = Range{0.0, 0.4, 100000};
  spec.columns = parse_sweep_columns("q");
  for (int threads : {1, 2}) {
    RunOptions opt;
    opt.threads = threads;
    opt.block = 8;
    int asked = 0;
    opt.cancel = [&] { return ++asked > 3; };
    Collect got;
    const RunResult r = sweep(model, spec, opt, got);
    EXPECT_TRUE(r.cancelled) << threads;
    EXPECT_EQ(r.rows, 3 * 8) << threads;
    EXPECT_EQ(got.rows, r.rows) << threads;
    EXPECT_FALSE(got.finished) << threads;
  }
}

// total·index overflows a long for a 10¹⁰-row sweep in 10⁹ shards: the last shard is the last
// ten rows, and every shard edge of a sweep of LONG_MAX rows is in order.
TEST(Shard, ExactWhereTotalTimesIndexOverflows) {
  const Shard last{1'000'000'000, 1'000'000'000};
  EXPECT_EQ(last.begin(10'000'000'000), 9'999'999'990);
  EXPECT_EQ(last.end(10'000'000'000), 10'000'000'000);
  const long total = std::numeric_limits<long>::max();
  long previous = 0;
  for (long k = 1; k <= 5; ++k) {
    const Shard s{k, 5};
    EXPECT_EQ(s.begin(total), previous);
    EXPECT_GE(s.end(total), s.begin(total));
    previous = s.end(total);
  }
  EXPECT_EQ(previous, total);
}

TEST(Range, FiniteWhereToMinusFromOverflows) {
  const Range r = parse_range("-1e308:1e308:3");
  EXPECT_EQ(r.at(0), -1e308);
  EXPECT_EQ(r.at(1), 0.0);
  EXPECT_EQ(r.at(2), 1e308);
  const Range wide{-1.7e308, 1.7e308, 1001};
  for (long i = 0; i < wide.count; ++i) {
    EXPECT_TRUE(std::isfinite(wide.at(i))) << i;
    if (i > 0) {
      EXPECT_GT(wide.at(i), wide.at(i - 1)) << i;
    }
  }
  // An ordinary range: from + (to − from)·i/(count − 1), bit for bit.
  const Range plain{-0.2, 0.35, 77};
  for (long i = 0; i < plain.count; ++i)
    EXPECT_EQ(plain.at(i), -0.2 + (0.35 - -0.2) * static_cast<double>(i) / 76.0) << i;
}

TEST(Range, ACountAboveTheLimitIsRefused) {
  EXPECT_EQ(parse_range("0:1:1000000000000").count, kMaxRows);
  for (const char* bad : {"0:1:1000000000001", "0:1:9223372036854775807"}) {
    try {
      parse_range(bad);
      ADD_FAILURE() << bad;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("at most 1000000000000"), std::string::npos) << e.what();
    }
  }
}

}  // namespace

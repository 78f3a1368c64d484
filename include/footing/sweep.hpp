// Sweeps and maps: many independent analyses, computed on all cores, handed over in order.
// One shared immutable model, one workspace per thread; the output is the same for any thread
// count and block size.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "footing/analysis.hpp"
#include "footing/output.hpp"

namespace footing {

/// The most rows one sweep or map may have: 10¹². A row is a few bytes at the least (`q` alone
/// as CSV) and hundreds with every column, so 10¹² rows are terabytes or more, beyond a disk; a
/// larger count is a typo. Every index and shard edge below it is exact.
inline constexpr long kMaxRows = 1'000'000'000'000;

/// COUNT values from FROM to TO inclusive (COUNT = 1: FROM alone), evenly spaced.
struct Range {
  double from = 0, to = 0;
  long count = 1;
  /// The i-th value, 0 ≤ i < count: from + (to − from)·i/(count − 1), and finite between the
  /// ends even where to − from itself overflows (−1e308:1e308).
  double at(long i) const;
};
/// Parses "FROM:TO:COUNT" (FROM, TO finite; 1 ≤ COUNT ≤ kMaxRows); throws std::invalid_argument
/// with the rule broken.
Range parse_range(const std::string& text);

/// The K-th (1-based) of N contiguous parts of [0, total): part sizes differ by at most one.
/// Exact for every total and N a long holds.
struct Shard {
  long index = 1, count = 1;
  long begin(long total) const;
  long end(long total) const;
  bool first() const { return index == 1; }
  bool last() const { return index == count; }
};
/// Parses "K/N" with 1 ≤ K ≤ N; throws std::invalid_argument.
Shard parse_shard(const std::string& text);

/// The q of a sweep: an evenly spaced Range, or an explicit list.
class QValues {
 public:
  QValues(const Range& range) : range_(range) {}  // NOLINT: a range is a set of q
  QValues(std::vector<double> list) : list_(std::move(list)), is_list_(true) {}  // NOLINT
  long size() const { return is_list_ ? static_cast<long>(list_.size()) : range_.count; }
  double at(long i) const { return is_list_ ? list_[static_cast<std::size_t>(i)] : range_.at(i); }

 private:
  Range range_;
  std::vector<double> list_;
  bool is_list_ = false;
};

/// How to run: threads (0: every core), rows per block handed to a thread, which shard of the
/// rows to compute, a progress callback (rows done, rows in this shard) and a cancel callback
/// (true: stop), both called on the calling thread between blocks.
struct RunOptions {
  int threads = 0;
  long block = 256;
  Shard shard;
  std::function<void(long, long)> progress;
  std::function<bool()> cancel;
};

/// What a run did: rows handed to the sink, and whether it stopped because cancel said so.
struct RunResult {
  long rows = 0;
  bool cancelled = false;
};

/// The rows a run covers: all of them, and this shard's [begin, end).
struct RunExtent {
  long total = 0, begin = 0, end = 0;
  Shard shard;
};

/// Where a run's blocks go. encode() runs on the computing threads, in any order, so that turning
/// numbers into bytes uses every core; write() receives each block and its bytes strictly in
/// index order on the calling thread. start() comes before the first block, finish() after the
/// last (not after a cancel or a failure).
template <class Block>
class BlockSink {
 public:
  virtual ~BlockSink() = default;
  virtual void start(const RunExtent&) {}
  virtual void encode(const Block&, std::string&) const {}
  virtual void write(const Block& block, const std::string& bytes) = 0;
  virtual void finish(const RunExtent&) {}
};

/// A sweep's columns as the blocks hold them: each chosen column (in order) is a number, stored
/// in `numbers`, or a word or flag, stored as a small code in `codes` (sweep_column, sweep_word).
struct SweepLayout {
  std::vector<int> columns;  ///< column indices, in output order
  std::vector<int> slot;     ///< per chosen column: its place in a row of numbers or of codes
  int numbers = 0, codes = 0;
};
SweepLayout sweep_layout(const SweepColumns& columns);

/// Rows [first, first + rows) of a sweep. `numbers` is row-major, rows × layout.numbers doubles
/// (NaN: no value; +inf: a margin with no bound); `codes` is row-major, rows × layout.codes
/// (−1: no value; a word's code, named by sweep_word; a flag's 0 or 1). `analyses` holds each
/// row's whole Analysis when the sweep keeps them, else is empty.
struct SweepBlock {
  long first = 0, rows = 0;
  const SweepLayout* layout = nullptr;
  std::vector<double> numbers;
  std::vector<std::int8_t> codes;
  std::vector<Analysis> analyses;
  double number(long row, int slot) const {
    return numbers[static_cast<std::size_t>(row * layout->numbers + slot)];
  }
  int code(long row, int slot) const {
    return codes[static_cast<std::size_t>(row * layout->codes + slot)];
  }
};
using SweepSink = BlockSink<SweepBlock>;

/// What a sweep computes: the q, the columns of the blocks (empty: all), whether the blocks also
/// carry whole analyses, and what each analysis computes (default: what the columns read, as
/// analysis_for_columns, or everything when analyses are kept).
struct SweepSpec {
  QValues q = Range{};
  SweepColumns columns;
  bool keep_analyses = false;
  std::optional<AnalysisOptions> analysis;
};

/// Analyses `model` at every q of the options' shard and hands `sink` the rows in index order.
/// Throws what the sink throws, and std::system_error when a thread cannot be started (after
/// joining the threads that were).
RunResult sweep(const Model& model, const SweepSpec& spec, const RunOptions& options,
                SweepSink& sink);

/// Sets one scenario key of `spec` to a number, as `--set KEY=VALUE` does for the same key and
/// value: the same keys (robot.leg_lengths[1] sets one foot's value, a pair's key both), the same
/// checks and the same InputError messages, with `source` naming where the value came from
/// (empty: "--set KEY=VALUE"). The changed spec is validated as compile() does.
void set_field(ModelSpec& spec, const std::string& key, double value,
               const std::string& source = {});

/// Rows [first, first + rows) of a map, in row order (row i: the value i / q.count, q i % q.count).
struct MapBlock {
  long first = 0, rows = 0;
  std::vector<MapPoint> points;
};
using MapSink = BlockSink<MapBlock>;

/// A map: the spec's key `key` at each of `values`, crossed with each q.
struct MapSpec {
  Range q;
  std::string key;
  Range values;
  AnalysisOptions analysis = analysis_for_map();  ///< what each grid point computes
  /// Names where the values come from in set_field's messages: "SOURCE KEY=VALUE" (empty: --set).
  std::string source;
};

/// The map's points, values.count × q.count; throws std::invalid_argument when that is more
/// than kMaxRows.
long map_points(const MapSpec& map);

/// Compiles one model per value (each value set with set_field, so a bad one throws its
/// InputError before any row is computed) and hands `sink` the grid's points in order.
RunResult map(const ModelSpec& spec, const MapSpec& map, const RunOptions& options, MapSink& sink);

/// One value of a map's key summed up over its q: how many q, how many have a pose, the worst
/// (largest) and the mean μ* over the q that have one (NaN where none has), and how many hold
/// at the configured μ.
struct MapSummaryRow {
  double value = 0;
  long points = 0, posed = 0, with_mu_star = 0, holding = 0;
  double worst_mu_star = std::numeric_limits<double>::quiet_NaN(), mean_mu_star = worst_mu_star;
  /// The fraction of the value's q at which the robot holds (a q without a pose does not).
  double holding_fraction() const {
    return points > 0 ? static_cast<double>(holding) / static_cast<double>(points) : 0;
  }
};

/// A map sink that sums the points up per value of the key as they pass, and hands every call on
/// to `next` (none: it only sums up). Row i of the grid belongs to value i / q_count.
class MapSummary final : public MapSink {
 public:
  MapSummary(long q_count, MapSink* next) : q_count_(q_count), next_(next) {}
  void start(const RunExtent& extent) override;
  void encode(const MapBlock& block, std::string& bytes) const override;
  void write(const MapBlock& block, const std::string& bytes) override;
  void finish(const RunExtent& extent) override;
  /// The values met so far, in order; a value's row is whole once the run has finished.
  std::vector<MapSummaryRow> rows() const;

 private:
  long q_count_;
  MapSink* next_;
  std::vector<MapSummaryRow> rows_;
  std::vector<double> mu_star_sum_;
};

/// The summary as CSV: KEY, points, posed, worst_mu_star, mean_mu_star, holding_fraction (numbers
/// in their shortest exact form, an empty cell where there is no μ*).
std::string map_summary_csv(const std::string& key, const std::vector<MapSummaryRow>& rows);

/// Per-thread state of run_ordered: whatever the computation keeps between items.
struct ItemContext {
  virtual ~ItemContext() = default;
};

/// Computes items [begin, end) on several threads and writes their text strictly in index order.
/// `make_context` builds one context per thread; `compute(i, ctx, out)` appends item i's text to
/// `out`; `write(text)` receives the blocks in order. Memory is bounded by threads × block.
/// The options' shard does not apply.
RunResult run_ordered(long begin, long end, const RunOptions& options,
                      const std::function<std::unique_ptr<ItemContext>()>& make_context,
                      const std::function<void(long, ItemContext&, std::string&)>& compute,
                      const std::function<void(const std::string&)>& write);

}  // namespace footing

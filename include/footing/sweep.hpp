// Sweeps and maps: many independent analyses, computed on all cores, written in order.
// One shared immutable model, one workspace per thread; output identical for any thread count.
#pragma once

#include <functional>
#include <iosfwd>
#include <memory>
#include <string>

namespace footing {

/// COUNT values from FROM to TO inclusive (COUNT = 1: FROM alone).
struct Range {
  double from = 0, to = 0;
  long count = 1;
  double at(long i) const {
    return count == 1
               ? from
               : from + (to - from) * static_cast<double>(i) / static_cast<double>(count - 1);
  }
};
/// Parses "FROM:TO:COUNT"; throws std::invalid_argument with the rule broken.
Range parse_range(const std::string& text);

/// The K-th (1-based) of N contiguous parts of [0, total): part sizes differ by at most one.
struct Shard {
  long index = 1, count = 1;
  long begin(long total) const { return part(total, index - 1); }
  long end(long total) const { return part(total, index); }
  /// total · k / count, exact for any total and k up to count (their product may pass 2^63).
  long part(long total, long k) const {
    __extension__ typedef __int128 Wide;
    return static_cast<long>(static_cast<Wide>(total) * k / count);
  }
};
/// Parses "K/N" with 1 ≤ K ≤ N; throws std::invalid_argument.
Shard parse_shard(const std::string& text);

/// How to run: threads (0: every core), items per block handed to a thread, progress callback
/// (items done, items in all), called from the writing thread.
struct RunOptions {
  int threads = 0;
  long block = 256;
  std::function<void(long, long)> progress;
};

/// Per-thread state of a run: whatever the computation keeps between items.
struct ItemContext {
  virtual ~ItemContext() = default;
};

/// Computes items [begin, end) on several threads and writes their text strictly in index order.
/// `make_context` builds one context per thread; `compute(i, ctx, out)` appends item i's text to
/// `out`; `write(text)` receives the blocks in order. Memory is bounded by threads × block.
void run_ordered(long begin, long end, const RunOptions& options,
                 const std::function<std::unique_ptr<ItemContext>()>& make_context,
                 const std::function<void(long, ItemContext&, std::string&)>& compute,
                 const std::function<void(const std::string&)>& write);

}  // namespace footing

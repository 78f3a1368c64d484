// The ordered parallel runner: threads take blocks of items in turn and fill a slot each; the
// calling thread hands the finished slots on strictly in block order, so what it hands on does
// not depend on the thread count.
#pragma once

#include <algorithm>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "footing/sweep.hpp"

namespace footing::detail {

/// Runs items [begin, end) in blocks of options.block. `make_state()` builds one state per
/// thread; `compute(state, i0, i1, slot)` fills `slot` with items [i0, i1) on any thread;
/// `emit(slot)` runs on the calling thread, block after block in order. Slots are reused, so a
/// slot's buffers keep their capacity. Cancel and progress are called between blocks.
template <class Slot, class MakeState, class Compute, class Emit>
RunResult run_in_order(long begin, long end, const RunOptions& opt, MakeState make_state,
                       Compute compute, Emit emit) {
  const long total = std::max(0L, end - begin);
  const long block = std::max(1L, opt.block);
  const long blocks = total / block + (total % block != 0);
  const auto items = [&](long b) {
    const long i0 = begin + b * block;
    return std::pair{i0, i0 + std::min(block, end - i0)};
  };
  const auto cancelled = [&] { return opt.cancel && opt.cancel(); };
  RunResult result;
  long threads = opt.threads > 0
                     ? opt.threads
                     : static_cast<long>(std::max(1u, std::thread::hardware_concurrency()));
  threads = std::min(threads, std::max(1L, blocks));

  if (threads == 1) {
    // Single thread: compute and emit in turn, no synchronisation needed.
    auto state = make_state();
    Slot slot;
    for (long b = 0; b < blocks; ++b) {
      if (cancelled()) return {result.rows, true};
      const auto [i0, i1] = items(b);
      compute(state, i0, i1, slot);
      emit(slot);
      result.rows = i1 - begin;
      if (opt.progress) opt.progress(result.rows, total);
    }
    return result;
  }

  // Blocks finished but not yet emitted, by block number; a thread may run ahead of the emitter
  // by at most `window` blocks, which bounds memory.
  const long window = 2 * threads;
  std::mutex mu;
  std::condition_variable cv;
  std::vector<Slot> done(static_cast<std::size_t>(window));
  std::vector<char> ready(static_cast<std::size_t>(window), 0);
  long next_block = 0, emitted = 0;
  bool stop = false;  // a failure or a cancel: no more blocks are taken
  std::exception_ptr failure;
  const auto fail = [&](std::exception_ptr e) {
    std::lock_guard lock(mu);
    if (!failure) failure = e;
    stop = true;
  };

  const auto worker = [&] {
    try {
      auto state = make_state();
      Slot slot;
      while (true) {
        long b;
        {
          std::unique_lock lock(mu);
          cv.wait(lock,
                  [&] { return stop || next_block >= blocks || next_block < emitted + window; });
          if (stop || next_block >= blocks) return;
          b = next_block++;
        }
        const auto [i0, i1] = items(b);
        compute(state, i0, i1, slot);
        {
          std::lock_guard lock(mu);
          std::swap(done[static_cast<std::size_t>(b % window)], slot);
          ready[static_cast<std::size_t>(b % window)] = 1;
        }
        cv.notify_all();
      }
    } catch (...) {
      fail(std::current_exception());
      cv.notify_all();
    }
  };

  // Every thread computes; this one only emits (it sleeps while waiting). A thread that cannot
  // be started stops the run: the others are joined before the error is thrown.
  std::vector<std::thread> pool;
  const auto join = [&] {
    cv.notify_all();
    for (auto& th : pool) th.join();
  };
  try {
    pool.reserve(static_cast<std::size_t>(threads));
    for (long t = 0; t < threads; ++t) pool.emplace_back(worker);
  } catch (const std::system_error& e) {
    fail(nullptr);
    join();
    throw std::system_error(e.code(), "cannot start thread " + std::to_string(pool.size() + 1) +
                                          " of " + std::to_string(threads));
  } catch (...) {
    fail(nullptr);
    join();
    throw;
  }
  Slot out;
  try {
    while (emitted < blocks) {
      if (cancelled()) {
        result.cancelled = true;
        fail(nullptr);
        break;
      }
      {
        std::unique_lock lock(mu);
        const auto at = static_cast<std::size_t>(emitted % window);
        cv.wait(lock, [&] { return failure || ready[at]; });
        if (failure) break;
        std::swap(out, done[at]);
        ready[at] = 0;
        ++emitted;
      }
      cv.notify_all();
      emit(out);
      result.rows = items(emitted - 1).second - begin;
      if (opt.progress) opt.progress(result.rows, total);
    }
  } catch (...) {
    fail(std::current_exception());
  }
  join();
  if (failure) std::rethrow_exception(failure);
  return result;
}

/// A run of `total` rows in blocks handed to `sink`: the options' shard of them, with a
/// Workspace per thread; `fill(ws, i0, i1, block)` sets the block to rows [i0, i1).
template <class Block, class Fill>
RunResult run_blocks(long total, const RunOptions& options, BlockSink<Block>& sink, Fill fill) {
  const RunExtent extent{total, options.shard.begin(total), options.shard.end(total),
                         options.shard};
  struct Slot {
    Block block;
    std::string bytes;
  };
  sink.start(extent);
  const RunResult result = run_in_order<Slot>(
      extent.begin, extent.end, options, [] { return std::make_unique<Workspace>(); },
      [&](std::unique_ptr<Workspace>& ws, long i0, long i1, Slot& slot) {
        slot.block.first = i0;
        slot.block.rows = i1 - i0;
        fill(*ws, i0, i1, slot.block);
        slot.bytes.clear();
        sink.encode(slot.block, slot.bytes);
      },
      [&](const Slot& slot) { sink.write(slot.block, slot.bytes); });
  if (!result.cancelled) sink.finish(extent);
  return result;
}

}  // namespace footing::detail

// The ordered parallel runner: threads take blocks of items in turn; the calling thread writes
// finished blocks in index order, so the output does not depend on the thread count.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include "footing/sweep.hpp"

namespace footing {
namespace {

bool parse_number(std::string_view s, double& v) {
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}
bool parse_number(std::string_view s, long& v) {
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

}  // namespace

Range parse_range(const std::string& text) {
  const auto a = text.find(':'), b = text.find(':', a == std::string::npos ? a : a + 1);
  if (a == std::string::npos || b == std::string::npos)
    throw std::invalid_argument("must be FROM:TO:COUNT, e.g. -0.2:0.2:401");
  Range r;
  if (!parse_number(std::string_view(text).substr(0, a), r.from) ||
      !parse_number(std::string_view(text).substr(a + 1, b - a - 1), r.to))
    throw std::invalid_argument("FROM and TO must be numbers (FROM:TO:COUNT)");
  if (!parse_number(std::string_view(text).substr(b + 1), r.count))
    throw std::invalid_argument("COUNT must be a whole number (FROM:TO:COUNT)");
  if (!std::isfinite(r.from) || !std::isfinite(r.to))
    throw std::invalid_argument("FROM and TO must be finite");
  if (r.count <= 0) throw std::invalid_argument("COUNT must be at least 1");
  return r;
}

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  Shard s;
  if (slash == std::string::npos ||
      !parse_number(std::string_view(text).substr(0, slash), s.index) ||
      !parse_number(std::string_view(text).substr(slash + 1), s.count))
    throw std::invalid_argument("must be K/N, e.g. 3/8");
  if (s.count < 1 || s.index < 1 || s.index > s.count)
    throw std::invalid_argument("needs 1 <= K <= N");
  return s;
}

void run_ordered(long begin, long end, const RunOptions& opt,
                 const std::function<std::unique_ptr<ItemContext>()>& make_context,
                 const std::function<void(long, ItemContext&, std::string&)>& compute,
                 const std::function<void(const std::string&)>& write) {
  const long total = std::max(0L, end - begin);
  const long block = std::max(1L, opt.block);
  const long blocks = (total + block - 1) / block;
  int threads = opt.threads > 0
                    ? opt.threads
                    : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  threads = static_cast<int>(std::min<long>(threads, std::max(1L, blocks)));

  // Blocks finished but not yet written, by block number; a thread may run ahead of the writer
  // by at most `window` blocks, which bounds memory.
  const long window = 2L * threads;
  std::mutex mu;
  std::condition_variable cv;
  std::vector<std::string> done(static_cast<std::size_t>(window));
  std::vector<char> ready(static_cast<std::size_t>(window), 0);
  long next_block = 0, written = 0;
  std::exception_ptr failure;

  const auto worker = [&] {
    try {
      auto ctx = make_context();
      std::string text;
      while (true) {
        long b;
        {
          std::unique_lock lock(mu);
          cv.wait(lock,
                  [&] { return failure || next_block >= blocks || next_block < written + window; });
          if (failure || next_block >= blocks) return;
          b = next_block++;
        }
        text.clear();
        const long i0 = begin + b * block, i1 = std::min(end, i0 + block);
        for (long i = i0; i < i1; ++i) compute(i, *ctx, text);
        {
          std::lock_guard lock(mu);
          done[static_cast<std::size_t>(b % window)].swap(text);
          ready[static_cast<std::size_t>(b % window)] = 1;
        }
        cv.notify_all();
      }
    } catch (...) {
      std::lock_guard lock(mu);
      if (!failure) failure = std::current_exception();
      cv.notify_all();
    }
  };

  if (threads == 1) {
    // Single thread: compute and write in turn, no synchronisation needed.
    auto ctx = make_context();
    std::string text;
    for (long b = 0; b < blocks; ++b) {
      text.clear();
      const long i0 = begin + b * block, i1 = std::min(end, i0 + block);
      for (long i = i0; i < i1; ++i) compute(i, *ctx, text);
      write(text);
      if (opt.progress) opt.progress(i1 - begin, total);
    }
    return;
  }
  // Every thread computes; this one only writes (it sleeps while waiting).
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
  std::string out;
  try {
    while (written < blocks) {
      {
        std::unique_lock lock(mu);
        const auto slot = static_cast<std::size_t>(written % window);
        cv.wait(lock, [&] { return failure || ready[slot]; });
        if (failure) break;
        out.swap(done[slot]);
        ready[slot] = 0;
        ++written;
      }
      cv.notify_all();
      write(out);
      if (opt.progress) opt.progress(std::min(total, written * block), total);
    }
  } catch (...) {
    std::lock_guard lock(mu);
    if (!failure) failure = std::current_exception();
  }
  cv.notify_all();
  for (auto& th : pool) th.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace footing

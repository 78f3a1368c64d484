// Ranges, shards, and the typed sweep: every q's analysis as a row of numbers and codes, handed on
// in index order whatever the thread count.
#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <stdexcept>

#include "footing/sweep.hpp"
#include "sweep/ordered.hpp"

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

// total·k/n rounded down, exact for 0 ≤ k ≤ n and every total a long holds (the product needs
// up to 126 bits).
long part_edge(long total, long k, long n) {
  __extension__ using Wide = __int128;
  return static_cast<long>(static_cast<Wide>(total) * k / n);
}

}  // namespace

double Range::at(long i) const {
  if (count == 1) return from;
  const auto t = static_cast<double>(i), n = static_cast<double>(count - 1);
  const double step = (to - from) * t;
  if (std::isfinite(step)) return from + step / n;
  // to − from, or its product with i, overflows: step from the ends' halves instead, which
  // stays finite between two finite ends.
  const double half = (to * 0.5 - from * 0.5) * (t / n);
  return from + half + half;
}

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
  if (r.count > kMaxRows)
    throw std::invalid_argument(
        fmt::format("COUNT must be at most {} (10^12 rows: more than a disk holds)", kMaxRows));
  return r;
}

long Shard::begin(long total) const { return part_edge(total, index - 1, count); }
long Shard::end(long total) const { return part_edge(total, index, count); }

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

RunResult sweep(const Model& model, const SweepSpec& spec, const RunOptions& options,
                SweepSink& sink) {
  const long total = spec.q.size();
  if (total > kMaxRows)
    throw std::invalid_argument(fmt::format("a sweep has at most {} rows", kMaxRows));
  const SweepLayout layout = sweep_layout(spec.columns);
  const AnalysisOptions needs = spec.analysis        ? *spec.analysis
                                : spec.keep_analyses ? AnalysisOptions{}
                                                     : analysis_for_columns(spec.columns);
  return detail::run_blocks(total, options, sink, [&](Workspace& ws, long i0, long, SweepBlock& b) {
    b.layout = &layout;
    b.numbers.resize(static_cast<std::size_t>(b.rows * layout.numbers));
    b.codes.resize(static_cast<std::size_t>(b.rows * layout.codes));
    b.analyses.clear();
    for (long r = 0; r < b.rows; ++r) {
      Analysis a = analyze(model, ws, spec.q.at(i0 + r), needs);
      fill_sweep_row(a, layout, b.numbers.data() + r * layout.numbers,
                     b.codes.data() + r * layout.codes);
      if (spec.keep_analyses) b.analyses.push_back(std::move(a));
    }
  });
}

RunResult run_ordered(long begin, long end, const RunOptions& options,
                      const std::function<std::unique_ptr<ItemContext>()>& make_context,
                      const std::function<void(long, ItemContext&, std::string&)>& compute,
                      const std::function<void(const std::string&)>& write) {
  return detail::run_in_order<std::string>(
      begin, end, options, make_context,
      [&](std::unique_ptr<ItemContext>& ctx, long i0, long i1, std::string& text) {
        text.clear();
        for (long i = i0; i < i1; ++i) compute(i, *ctx, text);
      },
      write);
}

}  // namespace footing

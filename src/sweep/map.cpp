// The map: one scenario key at several values crossed with a range of q, each value's model
// compiled once from the changed spec.
#include <fmt/format.h>

#include <stdexcept>

#include "footing/sweep.hpp"
#include "sweep/ordered.hpp"

namespace footing {

long map_points(const MapSpec& m) {
  if (m.q.count < 1 || m.values.count < 1)
    throw std::invalid_argument("a map needs at least one q and one value");
  if (m.values.count > kMaxRows / m.q.count)
    throw std::invalid_argument(
        fmt::format("{} values × {} q make more than {} points (10^12: more than a disk holds)",
                    m.values.count, m.q.count, kMaxRows));
  return m.values.count * m.q.count;
}

RunResult map(const ModelSpec& spec, const MapSpec& m, const RunOptions& options, MapSink& sink) {
  const long total = map_points(m);
  // One compiled model per value; every value is checked before any point is computed.
  std::vector<Model> models;
  for (long r = 0; r < m.values.count; ++r) {
    ModelSpec s = spec;
    const double v = m.values.at(r);
    set_field(s, m.key, v, m.source.empty() ? "" : fmt::format("{} {}={}", m.source, m.key, v));
    models.push_back(compile(s));
  }
  return detail::run_blocks(
      total, options, sink, [&](Workspace& ws, long i0, long i1, MapBlock& b) {
        b.points.clear();
        for (long i = i0; i < i1; ++i) {
          const long r = i / m.q.count, k = i % m.q.count;
          b.points.push_back(map_point(m.values.at(r), analyze(models[static_cast<std::size_t>(r)],
                                                               ws, m.q.at(k), m.analysis)));
        }
      });
}

}  // namespace footing

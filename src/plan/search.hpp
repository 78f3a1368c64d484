// The planner's global search over one or two free parameters in a box: a coarse grid, then a
// local refinement (golden section in one dimension, Nelder–Mead in two) from each of the grid's
// best local minima. The objective is piecewise smooth, its pieces changing where the contacts
// change, with no Lipschitz bound to prune cells by: the grid finds the pieces, the refinement the
// optimum within one. Costs are compared only (less, ties), so a lexicographic cost serves too.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace footing::plan_detail {

using Point = std::array<double, 2>;  ///< the free parameters; [1] unused in one dimension

/// The free parameters' box.
struct Box {
  int dims = 2;
  Point lo{}, hi{};
  Point clamp(Point p) const {
    for (int k = 0; k < dims; ++k) p[k] = std::clamp(p[k], lo[k], hi[k]);
    return p;
  }
};

inline double distance(const Point& a, const Point& b, int dims) {
  return dims == 1 ? std::abs(a[0] - b[0]) : std::hypot(a[0] - b[0], a[1] - b[1]);
}

/// The grid: n points along each free direction, both ends included; index i = i0 + n·i1.
struct Grid {
  Box box;
  int n = 17;
  long size() const { return box.dims == 1 ? n : static_cast<long>(n) * n; }
  double step(int k) const { return (box.hi[k] - box.lo[k]) / (n - 1); }
  double coordinate(int k, int i) const {
    return i == n - 1 ? box.hi[k] : box.lo[k] + (box.hi[k] - box.lo[k]) * i / (n - 1);
  }
  Point at(long i) const {
    Point p{coordinate(0, static_cast<int>(i % n)), box.lo[1]};
    if (box.dims == 2) p[1] = coordinate(1, static_cast<int>(i / n));
    return p;
  }
  /// The largest step, the scale of "one cell".
  double cell() const { return box.dims == 1 ? step(0) : std::max(step(0), step(1)); }
};

/// Indices of the grid's local minima (no neighbour better, and not every neighbour tying: the
/// inside of a plateau has nothing to refine), best first, at most `count`.
template <class Cost, class Less, class Tie>
std::vector<long> grid_minima(const Grid& g, const std::vector<Cost>& cost, int count, Less less,
                              Tie ties_with) {
  std::vector<long> minima;
  for (long i = 0; i < g.size(); ++i) {
    const int i0 = static_cast<int>(i % g.n), i1 = static_cast<int>(i / g.n);
    bool minimum = true, flat = true;
    for (int d1 = g.box.dims == 2 ? -1 : 0; d1 <= (g.box.dims == 2 ? 1 : 0) && minimum; ++d1)
      for (int d0 = -1; d0 <= 1 && minimum; ++d0) {
        const int j0 = i0 + d0, j1 = i1 + d1;
        if ((d0 == 0 && d1 == 0) || j0 < 0 || j0 >= g.n || j1 < 0 || j1 >= g.n) continue;
        const Cost& neighbour = cost[static_cast<std::size_t>(j0 + static_cast<long>(g.n) * j1)];
        if (less(neighbour, cost[static_cast<std::size_t>(i)])) minimum = false;
        if (!ties_with(neighbour, cost[static_cast<std::size_t>(i)])) flat = false;
      }
    if (minimum && !flat) minima.push_back(i);
  }
  std::stable_sort(minima.begin(), minima.end(), [&](long a, long b) {
    return less(cost[static_cast<std::size_t>(a)], cost[static_cast<std::size_t>(b)]);
  });
  if (static_cast<int>(minima.size()) > count) minima.resize(static_cast<std::size_t>(count));
  return minima;
}

template <class Cost>
struct Found {
  Point at{};
  Cost cost{};
};

/// Golden-section search on [a, b] (one dimension), starting from the better of the grid point
/// `start` and the interval's golden points, until the bracket is under `tol`.
template <class Cost, class Eval, class Less>
Found<Cost> golden(double a, double b, const Found<Cost>& start, double tol, Eval eval, Less less) {
  constexpr double kInvPhi = 0.6180339887498949;
  Found<Cost> best = start;
  const auto at = [&](double x) {
    Found<Cost> f{{x, start.at[1]}, eval(Point{x, start.at[1]})};
    if (less(f.cost, best.cost)) best = f;
    return f.cost;
  };
  double c = b - kInvPhi * (b - a), d = a + kInvPhi * (b - a);
  Cost fc = at(c), fd = at(d);
  while (b - a > tol) {
    if (less(fc, fd)) {
      b = d, d = c, fd = fc;
      c = b - kInvPhi * (b - a), fc = at(c);
    } else {
      a = c, c = d, fc = fd;
      d = a + kInvPhi * (b - a), fd = at(d);
    }
  }
  return best;
}

/// Nelder–Mead in the box (trial points clamped into it) from `start` with a first simplex of
/// size `h`, until every vertex is within `tol` of the best or all three costs tie (flat to the
/// plateau's tolerance: nothing better to find there); restarted from the result with a
/// fresh simplex while a restart still improves it (a collapsed simplex is the method's known
/// failure).
template <class Cost, class Eval, class Less, class Tie>
Found<Cost> nelder_mead(const Box& box, const Found<Cost>& start, double h, double tol, Eval eval,
                        Less less, Tie ties_with) {
  constexpr int kMaxEvaluations = 600, kRestarts = 3;
  Found<Cost> best = start;
  int evaluations = 0;
  const auto f = [&](const Point& p) {
    ++evaluations;
    return Found<Cost>{p, eval(p)};
  };
  for (int restart = 0; restart <= kRestarts; ++restart) {
    std::array<Found<Cost>, 3> s;
    s[0] = best;
    for (int k = 0; k < 2; ++k) {
      Point p = best.at;
      p[k] = p[k] + h <= box.hi[k] ? p[k] + h : p[k] - h;
      s[k + 1] = f(box.clamp(p));
    }
    const auto sort = [&] {
      std::stable_sort(s.begin(), s.end(),
                       [&](const auto& x, const auto& y) { return less(x.cost, y.cost); });
    };
    sort();
    while (evaluations < kMaxEvaluations &&
           std::max(distance(s[0].at, s[1].at, 2), distance(s[0].at, s[2].at, 2)) > tol &&
           !ties_with(s[2].cost, s[0].cost)) {
      const Point c{(s[0].at[0] + s[1].at[0]) / 2, (s[0].at[1] + s[1].at[1]) / 2};
      const auto toward = [&](double t) {
        return box.clamp({c[0] + t * (s[2].at[0] - c[0]), c[1] + t * (s[2].at[1] - c[1])});
      };
      const Found<Cost> r = f(toward(-1.0));
      if (less(r.cost, s[0].cost)) {
        const Found<Cost> e = f(toward(-2.0));
        s[2] = less(e.cost, r.cost) ? e : r;
      } else if (less(r.cost, s[1].cost)) {
        s[2] = r;
      } else {
        const Found<Cost> k = less(r.cost, s[2].cost) ? f(toward(-0.5)) : f(toward(0.5));
        if (less(k.cost, s[2].cost) || (!less(s[2].cost, k.cost) && less(k.cost, s[1].cost))) {
          s[2] = k;
        } else {
          for (int v = 1; v < 3; ++v)
            s[v] = f({(s[0].at[0] + s[v].at[0]) / 2, (s[0].at[1] + s[v].at[1]) / 2});
        }
      }
      sort();
    }
    const bool improved = less(s[0].cost, best.cost);
    if (improved || restart == 0) best = less(s[0].cost, best.cost) ? s[0] : best;
    if (!improved && restart > 0) break;
    h = std::max(tol * 10, h / 4);
    if (evaluations >= kMaxEvaluations) break;
  }
  return best;
}

/// The local refinement from `start`: golden section over the grid cells either side of it in
/// one dimension, Nelder–Mead from a simplex of half a cell in two.
template <class Cost, class Eval, class Less, class Tie>
Found<Cost> refine(const Grid& g, const Found<Cost>& start, double tol, Eval eval, Less less,
                   Tie ties_with) {
  if (g.box.dims == 1) {
    const double h = g.step(0);
    return golden(std::max(g.box.lo[0], start.at[0] - h), std::min(g.box.hi[0], start.at[0] + h),
                  start, tol, eval, less);
  }
  return nelder_mead(g.box, start, g.cell() / 2, tol, eval, less, ties_with);
}

/// The search's answer: the best point, and the grid points that tie with it.
template <class Cost>
struct SearchResult {
  Found<Cost> best;
  std::vector<long> ties;  ///< grid indices whose cost ties the best (a plateau when ≥ 2)
  Point choice{};          ///< the best, or on a plateau the tie-break's grid point
};

/// The tie-break on a plateau: the tying grid point farthest from any grid point that does not
/// tie, then the nearest to `own` (the model's own parameters), then the first.
template <class Cost, class Ties>
Point tie_break(const Grid& g, const std::vector<Cost>& cost, const std::vector<long>& ties,
                const Point& own, Ties tie) {
  std::vector<long> others;
  for (long i = 0; i < g.size(); ++i)
    if (!tie(cost[static_cast<std::size_t>(i)])) others.push_back(i);
  long chosen = ties.front();
  double best_depth = -1, best_near = std::numeric_limits<double>::infinity();
  for (const long i : ties) {
    double depth = std::numeric_limits<double>::infinity();
    for (const long j : others) depth = std::min(depth, distance(g.at(i), g.at(j), g.box.dims));
    const double near = distance(g.at(i), own, g.box.dims);
    if (depth > best_depth || (depth == best_depth && near < best_near))
      chosen = i, best_depth = depth, best_near = near;
  }
  return g.at(chosen);
}

/// The whole search, from the grid's costs (already evaluated): refinement of the `refine` best
/// local minima, then the ties with the best.
template <class Cost, class Eval, class Less, class Tie>
SearchResult<Cost> search(const Grid& g, const std::vector<Cost>& cost, int refine_count,
                          double tol, const Point& own, Eval eval, Less less, Tie ties_with) {
  SearchResult<Cost> r;
  long first = 0;
  for (long i = 1; i < g.size(); ++i)
    if (less(cost[static_cast<std::size_t>(i)], cost[static_cast<std::size_t>(first)])) first = i;
  r.best = {g.at(first), cost[static_cast<std::size_t>(first)]};
  for (const long i : grid_minima(g, cost, refine_count, less, ties_with)) {
    const Found<Cost> f = refine(g, Found<Cost>{g.at(i), cost[static_cast<std::size_t>(i)]}, tol,
                                 eval, less, ties_with);
    if (less(f.cost, r.best.cost)) r.best = f;
  }
  for (long i = 0; i < g.size(); ++i)
    if (ties_with(cost[static_cast<std::size_t>(i)], r.best.cost)) r.ties.push_back(i);
  r.choice = r.best.at;
  if (r.ties.size() >= 2)
    r.choice =
        tie_break(g, cost, r.ties, own, [&](const Cost& c) { return ties_with(c, r.best.cost); });
  return r;
}

}  // namespace footing::plan_detail

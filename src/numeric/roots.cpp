#include "numeric/roots.hpp"

#include <algorithm>
#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <cstdint>

namespace footing::numeric {
namespace {

// Root of g in [lo, hi] where g(lo), g(hi) have opposite signs (or one is zero).
template <class G>
double bracketed_root(G g, double lo, double hi, double glo, double ghi) {
  if (glo == 0.0) return lo;
  if (ghi == 0.0) return hi;
  std::uintmax_t iters = 200;
  const auto tol = [](double x, double y) {
    return std::abs(x - y) <= 4e-16 * std::max(1.0, std::abs(x));
  };
  const auto r = boost::math::tools::toms748_solve(g, lo, hi, glo, ghi, tol, iters);
  const double a = r.first, b = r.second;
  return std::abs(g(a)) <= std::abs(g(b)) ? a : b;
}

using detail::opposite;

// Where f″ is given and changes sign over [x0, x1], the extremum of f′ inside: there f′ is
// monotone on either side.
bool split_at_slope_extremum(const Function& f, double x0, double x1, const ValueSlope& s0,
                             const ValueSlope& s1, double& xm, ValueSlope& sm) {
  if (!opposite(s0.d2f, s1.d2f)) return false;
  xm = bracketed_root([&](double x) { return f(x).d2f; }, x0, x1, s0.d2f, s1.d2f);
  sm = f(xm);
  return xm > x0 && xm < x1;
}

// Searches one cell [x0, x1] over which f′ is monotone for roots of f. An extremum within
// 1e-14 of the ends' values, or within `floor` (the rounding level of f, where the ends are
// themselves near zero), touches zero: a tangency.
void monotone_slope_cell_roots(const Function& f, double x0, double x1, ValueSlope s0,
                               ValueSlope s1, std::vector<double>& out, double floor) {
  const auto fval = [&](double x) { return f(x).f; };
  if (opposite(s0.df, s1.df)) {
    const double xe = bracketed_root([&](double x) { return f(x).df; }, x0, x1, s0.df, s1.df);
    const double fe = f(xe).f;
    // A tangency: the extremum touches zero to rounding.
    const double scale = std::max({std::abs(s0.f), std::abs(s1.f), 1e-300});
    if (std::abs(fe) <= std::max(1e-14 * scale, floor) && !opposite(s0.f, fe) &&
        !opposite(fe, s1.f)) {
      out.push_back(xe);
      return;
    }
    if (opposite(s0.f, fe) || s0.f == 0.0) out.push_back(bracketed_root(fval, x0, xe, s0.f, fe));
    if (opposite(fe, s1.f) || fe == 0.0) out.push_back(bracketed_root(fval, xe, x1, fe, s1.f));
    return;
  }
  if (opposite(s0.f, s1.f) || s0.f == 0.0) out.push_back(bracketed_root(fval, x0, x1, s0.f, s1.f));
}

// Searches one cell [x0, x1] for roots of f, split first where f′ has an extremum inside.
void cell_roots(const Function& f, double x0, double x1, ValueSlope s0, ValueSlope s1,
                std::vector<double>& out, double floor = 0.0) {
  double xm;
  ValueSlope sm{0, 0};
  if (split_at_slope_extremum(f, x0, x1, s0, s1, xm, sm)) {
    monotone_slope_cell_roots(f, x0, xm, s0, sm, out, floor);
    monotone_slope_cell_roots(f, xm, x1, sm, s1, out, floor);
    return;
  }
  monotone_slope_cell_roots(f, x0, x1, s0, s1, out, floor);
}

}  // namespace

void detail::undecided_cell_roots(const Function& f, double a, double b, const ValueSlope& fa,
                                  const ValueSlope& fb, std::vector<double>& out, double floor) {
  cell_roots(f, a, b, fa, fb, out, floor);
}

void detail::sort_unique(std::vector<double>& out, std::size_t first) {
  const auto begin = out.begin() + static_cast<std::ptrdiff_t>(first);
  std::sort(begin, out.end());
  out.erase(std::unique(begin, out.end()), out.end());
}

void find_roots(const Function& f, double a, double b, double step, std::vector<double>& out) {
  if (!(b > a)) return;
  const auto n = static_cast<std::int64_t>(std::ceil((b - a) / step));
  const std::int64_t cells = std::max<std::int64_t>(n, 1);
  const double h = (b - a) / static_cast<double>(cells);
  ValueSlope s0 = f(a);
  double x0 = a;
  for (std::int64_t i = 1; i <= cells; ++i) {
    const double x1 = i == cells ? b : a + h * static_cast<double>(i);
    const ValueSlope s1 = f(x1);
    cell_roots(f, x0, x1, s0, s1, out);
    x0 = x1;
    s0 = s1;
  }
  if (s0.f == 0.0) out.push_back(b);
  // Cells share ends: drop repeats.
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

double find_minimum(const Function& f, double a, double b, double step) {
  if (!(b > a)) return a;
  const auto n = static_cast<std::int64_t>(std::ceil((b - a) / step));
  const std::int64_t cells = std::max<std::int64_t>(n, 1);
  const double h = (b - a) / static_cast<double>(cells);
  double best_x = a;
  ValueSlope s0 = f(a);
  double best_f = s0.f;
  double x0 = a;
  for (std::int64_t i = 1; i <= cells; ++i) {
    const double x1 = i == cells ? b : a + h * static_cast<double>(i);
    const ValueSlope s1 = f(x1);
    if (s1.f < best_f) best_f = s1.f, best_x = x1;
    const auto refine = [&](double lo, double hi, const ValueSlope& slo, const ValueSlope& shi) {
      if (!(slo.df < 0 && shi.df > 0)) return;
      const double xe = bracketed_root([&](double x) { return f(x).df; }, lo, hi, slo.df, shi.df);
      const double fe = f(xe).f;
      if (fe < best_f) best_f = fe, best_x = xe;
    };
    double xm;
    ValueSlope sm{0, 0};
    if (split_at_slope_extremum(f, x0, x1, s0, s1, xm, sm)) {
      if (sm.f < best_f) best_f = sm.f, best_x = xm;
      refine(x0, xm, s0, sm);
      refine(xm, x1, sm, s1);
    } else {
      refine(x0, x1, s0, s1);
    }
    x0 = x1;
    s0 = s1;
  }
  return best_x;
}

}  // namespace footing::numeric

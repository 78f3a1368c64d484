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
  const auto tol = [](double x, double y) { return std::abs(x - y) <= 4e-16 * std::max(1.0, std::abs(x)); };
  const auto r = boost::math::tools::toms748_solve(g, lo, hi, glo, ghi, tol, iters);
  const double a = r.first, b = r.second;
  return std::abs(g(a)) <= std::abs(g(b)) ? a : b;
}

bool opposite(double u, double v) { return (u < 0 && v > 0) || (u > 0 && v < 0); }

// Where f″ is given and changes sign over [x0, x1], the extremum of f′ inside: there f′ is
// monotone on either side.
bool split_at_slope_extremum(const Function& f, double x0, double x1, const ValueSlope& s0,
                             const ValueSlope& s1, double& xm, ValueSlope& sm) {
  if (!opposite(s0.d2f, s1.d2f)) return false;
  xm = bracketed_root([&](double x) { return f(x).d2f; }, x0, x1, s0.d2f, s1.d2f);
  sm = f(xm);
  return xm > x0 && xm < x1;
}

// Searches one cell [x0, x1] over which f′ is monotone for roots of f.
void monotone_slope_cell_roots(const Function& f, double x0, double x1, ValueSlope s0,
                               ValueSlope s1, std::vector<double>& out) {
  const auto fval = [&](double x) { return f(x).f; };
  if (opposite(s0.df, s1.df)) {
    const double xe =
        bracketed_root([&](double x) { return f(x).df; }, x0, x1, s0.df, s1.df);
    const double fe = f(xe).f;
    // A tangency: the extremum touches zero to rounding.
    const double scale = std::max({std::abs(s0.f), std::abs(s1.f), 1e-300});
    if (std::abs(fe) <= 1e-14 * scale && !opposite(s0.f, fe) && !opposite(fe, s1.f)) {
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
                std::vector<double>& out) {
  double xm;
  ValueSlope sm{0, 0};
  if (split_at_slope_extremum(f, x0, x1, s0, s1, xm, sm)) {
    monotone_slope_cell_roots(f, x0, xm, s0, sm, out);
    monotone_slope_cell_roots(f, xm, x1, sm, s1, out);
    return;
  }
  monotone_slope_cell_roots(f, x0, x1, s0, s1, out);
}

// Relative slack on the certified bounds, so that rounding in f never drops a cell holding a root.
constexpr double kBoundSlack = 1e-9;

// Root of f in [a, b], where f(a), f(b) have opposite signs and f′ keeps its sign: Newton's
// method from x (f there is fx), kept inside the shrinking bracket by bisection.
double newton_in_bracket(const Function& f, double a, double b, double fa, double x, ValueSlope fx) {
  const bool negative_at_a = fa < 0;
  for (int i = 0; i < 200; ++i) {
    if (fx.f == 0.0) return x;
    if ((fx.f < 0) == negative_at_a) a = x;
    else b = x;
    double next = x - fx.f / fx.df;
    if (!(next > a && next < b)) next = 0.5 * (a + b);
    if (std::abs(next - x) <= 4e-16 * std::max(1.0, std::abs(x)) || !(b > a)) return next;
    x = next;
    fx = f(x);
  }
  return x;
}

struct Isolator {
  const Function& f;
  double m2, min_width, guard_slope;
  std::vector<double>& out;

  void cell(double a, const ValueSlope& fa, double b, const ValueSlope& fb) const {
    const double w = 0.5 * (b - a), c = a + w;
    const ValueSlope fc = f(c);
    if (fc.guard > guard_slope * w * (1 + kBoundSlack)) return;  // no wanted root here
    const double slope = std::abs(fc.df);
    if (std::abs(fc.f) > (slope * w + 0.5 * m2 * w * w) * (1 + kBoundSlack)) return;
    if (slope > m2 * w * (1 + kBoundSlack)) {
      // f′ keeps its sign: at most one root, bracketed by the ends (a root at b belongs to the
      // next cell, or to the caller at the last end).
      if (fa.f == 0.0) out.push_back(a);
      else if (opposite(fa.f, fb.f)) out.push_back(newton_in_bracket(f, a, b, fa.f, c, fc));
      return;
    }
    if (b - a <= min_width) {
      cell_roots(f, a, b, fa, fb, out);
      return;
    }
    this->cell(a, fa, c, fc);
    this->cell(c, fc, b, fb);
  }
};

struct Dipper {
  const Function& f;
  double m2, threshold, min_width;

  bool cell(double a, const ValueSlope& fa, double b, const ValueSlope& fb) const {
    const double w = 0.5 * (b - a), c = a + w;
    const ValueSlope fc = f(c);
    if (fc.f < threshold) return true;
    const double slope = std::abs(fc.df);
    if (fc.f - (slope * w + 0.5 * m2 * w * w) * (1 + kBoundSlack) >= threshold) return false;
    // f′ keeps its sign: the least value is at an end, and the ends were tested.
    if (slope > m2 * w * (1 + kBoundSlack)) return false;
    if (b - a <= min_width) return false;
    return this->cell(a, fa, c, fc) || this->cell(c, fc, b, fb);
  }
};

}  // namespace

void isolate_roots(const Function& f, double a, double b, double m2, double min_width,
                   std::vector<double>& out, double guard_slope) {
  if (!(b > a)) return;
  const std::size_t first = out.size();
  const ValueSlope fa = f(a), fb = f(b);
  Isolator{f, m2, min_width, guard_slope, out}.cell(a, fa, b, fb);
  if (fb.f == 0.0) out.push_back(b);
  const auto begin = out.begin() + static_cast<std::ptrdiff_t>(first);
  std::sort(begin, out.end());
  out.erase(std::unique(begin, out.end()), out.end());
}

bool dips_below(const Function& f, double a, double b, double m2, double threshold,
                double min_width) {
  if (!(b >= a)) return false;
  const ValueSlope fa = f(a), fb = f(b);
  if (fa.f < threshold || fb.f < threshold) return true;
  if (b == a) return false;
  return Dipper{f, m2, threshold, min_width}.cell(a, fa, b, fb);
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

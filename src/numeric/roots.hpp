// Bracketed root finding for analytic functions of one variable (terrain-built functions).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <type_traits>
#include <vector>

namespace footing::numeric {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The real roots of a·x² + b·x + c (a ≠ 0), in the form that keeps their precision: how many
/// there are (1 for a double root), written to `out`.
inline int quadratic_roots(double a, double b, double c, std::array<double, 2>& out) {
  const double disc = b * b - 4 * a * c;
  if (disc < 0) return 0;
  const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
  out = {q / a, q != 0 ? c / q : q / a};
  return disc == 0 ? 1 : 2;
}

/// f and its exact derivative at x; optionally its second derivative. Where given, a cell in
/// which f″ changes sign is split at the extremum of f′, so f′ may change sign twice in one
/// sampling step (a segment nearly tangent to the terrain near an inflection) without a root or
/// minimum being missed; isolate_roots and dips_below also use it for Taylor's local bound, and
/// roots are refined by Halley's steps instead of Newton's.
struct ValueSlope {
  double f, df;
  double d2f = kNaN;
  /// For isolate_roots: where given, the roots wanted are only those where every guard is ≤ 0; a
  /// cell on which one is certainly positive (by its bounds in the Certificate) is not searched.
  std::array<double, 2> guard{kNaN, kNaN};
  /// Each guard's slope at x, where given: with a bound on the guard's second derivative it
  /// bounds the guard on a cell more tightly than the Lipschitz bound alone.
  std::array<double, 2> dguard{kNaN, kNaN};
};

/// What certifies a search over [a, b]: bounds that hold over the whole of it. Where f reports
/// d2f, a bound m3 on |f‴| bounds f on a cell of half-width w about its centre c by Taylor's
/// theorem, |f(x) − f(c) − f′(c)(x − c)| ≤ |f″(c)|·w²/2 + m3·w³/6, far tighter than m2·w²/2 on
/// small cells where f″ is small; the tighter of the two is used.
struct Certificate {
  double m2;                                            ///< |f″| ≤ m2
  double m3 = std::numeric_limits<double>::infinity();  ///< |f‴| ≤ m3
  std::array<double, 2> guard_slope{0.0, 0.0};          ///< |guard[i]′| ≤ guard_slope[i]
  std::array<double, 2> guard_m2{
      std::numeric_limits<double>::infinity(),
      std::numeric_limits<double>::infinity()};  ///< |guard[i]″| ≤ guard_m2[i]
};

/// A non-owning reference to a callable x ↦ ValueSlope (no allocation, unlike std::function):
/// valid while the callable it was made from lives, which is the call it is passed to.
class Function {
 public:
  template <class F>
  requires(!std::is_same_v<std::remove_cvref_t<F>, Function>)
      Function(const F& f)  // NOLINT: implicit, so that lambdas pass straight in
      : object_(&f),
        call_([](const void* o, double x) { return (*static_cast<const F*>(o))(x); }) {}
  ValueSlope operator()(double x) const { return call_(object_, x); }

 private:
  const void* object_;
  ValueSlope (*call_)(const void*, double);
};

/// Every root of f in [a, b], appended to `out` in increasing order. f is sampled every `step`;
/// within a cell where f′ keeps its sign f has at most one root (bracketed by a sign change),
/// where f′ changes sign the extremum is located and both sides are searched, so double roots
/// (tangencies) are found too. Roots are refined to full double precision (TOMS 748).
void find_roots(const Function& f, double a, double b, double step, std::vector<double>& out);

namespace detail {

// Relative slack on the certified bounds, so that rounding in f never drops a cell holding a root.
inline constexpr double kBoundSlack = 1e-9;

inline bool opposite(double u, double v) { return (u < 0 && v > 0) || (u > 0 && v < 0); }

// Bounds over a cell of half-width w about c, from the global bounds and, where f″(c) is
// known, from Taylor's theorem with |f‴| ≤ m3: the tighter of the two, widened against rounding.
struct CellBounds {
  double value;  ///< |f(x) − f(c) − f′(c)(x − c)| ≤ value
  double slope;  ///< |f′(x) − f′(c)| ≤ slope
  CellBounds(const Certificate& cert, const ValueSlope& fc, double w) {
    value = 0.5 * cert.m2 * w * w;
    slope = cert.m2 * w;
    if (fc.d2f == fc.d2f) {  // given (not NaN)
      const double d2 = std::abs(fc.d2f);
      value = std::min(value, (0.5 * d2 + cert.m3 * w / 6) * w * w);
      slope = std::min(slope, (d2 + 0.5 * cert.m3 * w) * w);
    }
    value *= 1 + kBoundSlack;
    slope *= 1 + kBoundSlack;
  }
};

// Whether a guard is certainly positive over the cell of half-width w about c.
inline bool guard_positive(const Certificate& cert, const ValueSlope& fc, double w) {
  for (int i = 0; i < 2; ++i) {
    double reach = cert.guard_slope[i] * w;
    if (fc.dguard[i] == fc.dguard[i])
      reach = std::min(reach, (std::abs(fc.dguard[i]) + 0.5 * cert.guard_m2[i] * w) * w);
    if (fc.guard[i] > reach * (1 + kBoundSlack)) return true;
  }
  return false;
}

// Whether f certainly has no root within w of x: its value fx there outweighs what its slope and
// the bounds allow it to change.
inline bool clear_of_roots(const Certificate& cert, const ValueSlope& fx, double w) {
  return std::abs(fx.f) > std::abs(fx.df) * w * (1 + kBoundSlack) + CellBounds(cert, fx, w).value;
}

// Whether f stays at or above `threshold` within w of x.
inline bool stays_above(const Certificate& cert, const ValueSlope& fx, double w, double threshold) {
  return fx.f - std::abs(fx.df) * w * (1 + kBoundSlack) - CellBounds(cert, fx, w).value >=
         threshold;
}

// Root of f in [a, b], where f(a), f(b) have opposite signs and f′ keeps its sign: Newton's
// method from x (f there is fx), Halley's where f″ is given (one step fewer or two from a cell's
// centre), kept inside the shrinking bracket by bisection. Halley's step leaves an error of about
// K·e³ from an error e, which the step measures, with K = |f‴/(6f′) − (f″/(2f′))²| ≤
// m3/(6|f′|) + (f″/(2f′))² (|f‴| ≤ m3): once that is a tenth of double precision at x, the
// step's result is the root, and f is not evaluated there again to find its next step negligible.
template <class F>
double newton_in_bracket(const F& f, double a, double b, double fa, double x, ValueSlope fx,
                         double m3) {
  const bool negative_at_a = fa < 0;
  for (int i = 0; i < 200; ++i) {
    if (fx.f == 0.0) return x;
    if ((fx.f < 0) == negative_at_a)
      a = x;
    else
      b = x;
    const bool halley = fx.d2f == fx.d2f;
    const double step =
        halley ? fx.f * fx.df / (fx.df * fx.df - 0.5 * fx.f * fx.d2f) : fx.f / fx.df;
    double next = x - step;
    const double scale = std::max(1.0, std::abs(x));
    if (!(next > a && next < b)) {
      next = 0.5 * (a + b);
    } else if (halley && std::abs(step) <= 1e-4 * scale) {
      const double half_curvature = 0.5 * fx.d2f / fx.df;
      const double e = std::abs(step),
                   k = m3 / (6 * std::abs(fx.df)) + half_curvature * half_curvature;
      if (k * e * e * e <= 1e-17 * scale) return next;
    }
    if (std::abs(next - x) <= 4e-16 * scale || !(b > a)) return next;
    x = next;
    fx = f(x);
  }
  return x;
}

// A cell too narrow to split that bounds could not decide (a double root, a tangency): searched
// where f′ and f″ change sign. Rare, so it takes f type-erased.
void undecided_cell_roots(const Function& f, double a, double b, const ValueSlope& fa,
                          const ValueSlope& fb, std::vector<double>& out, double floor);

// Appends the roots in increasing order and drops repeats from `first` on.
void sort_unique(std::vector<double>& out, std::size_t first);

// The search of isolate_roots, over the cell [a, b] (f known at both ends). f is the caller's own
// callable, so that its evaluation inlines into the search.
template <class F>
struct Isolator {
  const F& f;
  const Certificate& cert;
  double min_width;
  double floor;  // f's rounding level: 1e-14 of its values at the ends of the whole search
  std::vector<double>& out;
  double keep_lo, keep_hi;  // the roots wanted lie in [keep_lo, keep_hi]

  void cell(double a, const ValueSlope& fa, double b, const ValueSlope& fb) const {
    if (b < keep_lo || a > keep_hi) return;
    const double w = 0.5 * (b - a), c = a + w;
    // Each end decides the half of the cell nearer it as the centre would decide the whole: where
    // both halves hold no wanted root, f is not evaluated at the centre (most cells a split
    // leaves are decided so).
    if ((clear_of_roots(cert, fa, w) || guard_positive(cert, fa, w)) &&
        (clear_of_roots(cert, fb, w) || guard_positive(cert, fb, w)))
      return;
    const ValueSlope fc = f(c);
    if (guard_positive(cert, fc, w)) return;  // no wanted root here
    const CellBounds cb(cert, fc, w);
    const double slope = std::abs(fc.df);
    if (std::abs(fc.f) > slope * w * (1 + kBoundSlack) + cb.value) return;
    if (slope > cb.slope) {
      // f′ keeps its sign: at most one root, bracketed by the ends (a root at b belongs to the
      // next cell, or to the caller at the last end).
      if (fa.f == 0.0)
        out.push_back(a);
      else if (opposite(fa.f, fb.f))
        out.push_back(newton_in_bracket(f, a, b, fa.f, c, fc, cert.m3));
      return;
    }
    if (b - a <= min_width) {
      undecided_cell_roots(Function(f), a, b, fa, fb, out, floor);
      return;
    }
    this->cell(a, fa, c, fc);
    this->cell(c, fc, b, fb);
  }
};

}  // namespace detail

/// Where a search's roots are wanted: cells of the search wholly outside are dropped.
struct Within {
  double lo = -std::numeric_limits<double>::infinity(),
         hi = std::numeric_limits<double>::infinity();
};

/// Every root of f in [a, b], certified by `cert` over [a, b]. A cell is dropped when |f| at its
/// centre exceeds what its slope and the bounds allow, searched for one bracketed root when f′
/// cannot vanish in it, and split otherwise. A cell narrower than `min_width` that still cannot
/// be decided (a double root: a tangency) gets the sampled search of find_roots. Appended to
/// `out` in increasing order, without repeats. Where f reports a guard, roots where the guard is
/// positive may be left out; roots outside `within` may be too. The cells are those of the
/// whole of [a, b] whatever `within` is, so a root wanted is refined from the same bracket, to
/// the same bits. f is any callable x ↦ ValueSlope.
template <class F>
void isolate_roots(const F& f, double a, double b, const Certificate& cert, double min_width,
                   std::vector<double>& out, Within within = {}) {
  if (!(b > a) || within.hi < a || within.lo > b) return;
  const std::size_t first = out.size();
  const ValueSlope fa = f(a), fb = f(b);
  const double floor = 1e-14 * std::max(std::abs(fa.f), std::abs(fb.f));
  detail::Isolator<F>{f, cert, min_width, floor, out, within.lo, within.hi}.cell(a, fa, b, fb);
  if (fb.f == 0.0) out.push_back(b);
  detail::sort_unique(out, first);
}

namespace detail {

template <class F>
struct Dipper {
  const F& f;
  const Certificate& cert;
  double threshold, min_width;

  bool cell(double a, const ValueSlope& fa, double b, const ValueSlope& fb) const {
    const double w = 0.5 * (b - a), c = a + w;
    // As in Isolator: the ends, each over its half, may decide the cell without its centre.
    if (stays_above(cert, fa, w, threshold) && stays_above(cert, fb, w, threshold)) return false;
    const ValueSlope fc = f(c);
    if (fc.f < threshold) return true;
    const CellBounds cb(cert, fc, w);
    const double slope = std::abs(fc.df);
    if (fc.f - slope * w * (1 + kBoundSlack) - cb.value >= threshold) return false;
    // f′ keeps its sign: the least value is at an end, and the ends were tested.
    if (slope > cb.slope) return false;
    if (b - a <= min_width) return false;
    return this->cell(a, fa, c, fc) || this->cell(c, fc, b, fb);
  }
};

}  // namespace detail

/// Whether f < threshold somewhere in [a, b], certified by `cert` over [a, b] (f at a and b
/// included). A cell narrower than `min_width` that still straddles the threshold counts as not
/// below it: there f stays within (|f′| + m2·w)·w of the threshold. f is any callable
/// x ↦ ValueSlope, inlined into the search.
template <class F>
bool dips_below(const F& f, double a, double b, const Certificate& cert, double threshold,
                double min_width) {
  if (!(b >= a)) return false;
  const ValueSlope fa = f(a), fb = f(b);
  if (fa.f < threshold || fb.f < threshold) return true;
  if (b == a) return false;
  return detail::Dipper<F>{f, cert, threshold, min_width}.cell(a, fa, b, fb);
}

namespace detail {

// Whether |f| > margin within w of x, or a guard is certainly positive there.
inline bool clear_by(const Certificate& cert, const ValueSlope& fx, double w, double margin) {
  return std::abs(fx.f) - std::abs(fx.df) * w * (1 + kBoundSlack) - CellBounds(cert, fx, w).value >
             margin * (1 + kBoundSlack) ||
         guard_positive(cert, fx, w);
}

template <class F>
struct Clearer {
  const F& f;
  const Certificate& cert;
  double margin, min_width;

  bool cell(double a, const ValueSlope& fa, double b, const ValueSlope& fb) const {
    const double w = 0.5 * (b - a), c = a + w;
    if (clear_by(cert, fa, w, margin) && clear_by(cert, fb, w, margin)) return true;
    const ValueSlope fc = f(c);
    if (clear_by(cert, fc, w, margin)) return true;
    // Within the margin at a point no guard excludes, or too narrow to decide: give up.
    if ((std::abs(fc.f) <= margin && !(fc.guard[0] > 0) && !(fc.guard[1] > 0)) ||
        b - a <= min_width)
      return false;
    return this->cell(a, fa, c, fc) && this->cell(c, fc, b, fb);
  }
};

}  // namespace detail

/// Whether |f| > margin at every x in [a, b] where no guard is certainly positive, certified by
/// `cert` over [a, b]: then every function within margin of f there has no root but where a
/// guard is positive. False where that cannot be shown down to cells of `min_width`, and at once
/// where |f| ≤ margin at a point no guard excludes (it gives up early where f comes near zero).
template <class F>
bool clear_of(const F& f, double a, double b, const Certificate& cert, double margin,
              double min_width) {
  if (a > b) return true;       // nothing to show
  if (!(a <= b)) return false;  // NaN: nothing shown
  const ValueSlope fa = f(a), fb = f(b);
  return detail::Clearer<F>{f, cert, margin, min_width}.cell(a, fa, b, fb);
}

/// Location of the minimum of f on [a, b], f sampled every `step` then refined where f′
/// changes sign. Returns the x of the least value.
double find_minimum(const Function& f, double a, double b, double step);

}  // namespace footing::numeric

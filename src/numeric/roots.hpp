// Bracketed root finding for analytic functions of one variable (terrain-built functions).
#pragma once

#include <array>
#include <cmath>
#include <type_traits>
#include <limits>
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
  double m2;                                               ///< |f″| ≤ m2
  double m3 = std::numeric_limits<double>::infinity();     ///< |f‴| ≤ m3
  std::array<double, 2> guard_slope{0.0, 0.0};  ///< |guard[i]′| ≤ guard_slope[i]
  std::array<double, 2> guard_m2{std::numeric_limits<double>::infinity(),
                                 std::numeric_limits<double>::infinity()};  ///< |guard[i]″| ≤ guard_m2[i]
};

/// A non-owning reference to a callable x ↦ ValueSlope (no allocation, unlike std::function):
/// valid while the callable it was made from lives, which is the call it is passed to.
class Function {
 public:
  template <class F>
    requires(!std::is_same_v<std::remove_cvref_t<F>, Function>)
  Function(const F& f)  // NOLINT: implicit, so that lambdas pass straight in
      : object_(&f), call_([](const void* o, double x) { return (*static_cast<const F*>(o))(x); }) {}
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

/// Every root of f in [a, b], certified by `cert` over [a, b]. A cell is dropped when |f| at its
/// centre exceeds what its slope and the bounds allow, searched for one bracketed root when f′
/// cannot vanish in it, and split otherwise. A cell narrower than `min_width` that still cannot
/// be decided (a double root: a tangency) gets the sampled search of find_roots. Appended to
/// `out` in increasing order, without repeats. Where f reports a guard, roots where the guard is
/// positive may be left out.
void isolate_roots(const Function& f, double a, double b, const Certificate& cert,
                   double min_width, std::vector<double>& out);

/// Whether f < threshold somewhere in [a, b], certified by `cert` over [a, b] (f at a and b
/// included). A cell narrower than `min_width` that still straddles the threshold counts as not
/// below it: there f stays within (|f′| + m2·w)·w of the threshold.
bool dips_below(const Function& f, double a, double b, const Certificate& cert, double threshold,
                double min_width);

/// Location of the minimum of f on [a, b], f sampled every `step` then refined where f′
/// changes sign. Returns the x of the least value.
double find_minimum(const Function& f, double a, double b, double step);

}  // namespace footing::numeric

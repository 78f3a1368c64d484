// Bracketed root finding for analytic functions of one variable (terrain-built functions).
#pragma once

#include <functional>
#include <limits>
#include <vector>

namespace footing::numeric {

/// f and its exact derivative at x; optionally its second derivative. Where given, a cell in
/// which f″ changes sign is split at the extremum of f′, so f′ may change sign twice in one
/// sampling step (a segment nearly tangent to the terrain near an inflection) without a root or
/// minimum being missed.
struct ValueSlope {
  double f, df;
  double d2f = std::numeric_limits<double>::quiet_NaN();
};
using Function = std::function<ValueSlope(double)>;

/// Every root of f in [a, b], appended to `out` in increasing order. f is sampled every `step`;
/// within a cell where f′ keeps its sign f has at most one root (bracketed by a sign change),
/// where f′ changes sign the extremum is located and both sides are searched, so double roots
/// (tangencies) are found too. Roots are refined to full double precision (TOMS 748).
void find_roots(const Function& f, double a, double b, double step, std::vector<double>& out);

/// Location of the minimum of f on [a, b], f sampled every `step` then refined where f′
/// changes sign. Returns the x of the least value.
double find_minimum(const Function& f, double a, double b, double step);

}  // namespace footing::numeric

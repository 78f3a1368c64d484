// Derivatives of the rest pose along q by central differences, Richardson-extrapolated, each with
// its own error bound: the independent method against which the exact derivatives are tested.
#pragma once

#include <cmath>
#include <functional>

#include "footing/pose.hpp"

namespace footing::test {

// A rest pose's coordinates are found to rounding, about this much relative to 1 m or 1 rad; a
// central difference with step h divides that by h (first derivative) or h² (second).
inline constexpr double kPoseRounding = 1e-13;
inline constexpr double kStep1 = 1e-4;  ///< m, for first derivatives
inline constexpr double kStep2 = 5e-4;  ///< m, for second derivatives

/// A derivative by central differences, extrapolated (Richardson) from steps h and 2h to cancel
/// the h² term, with its error bound: the extrapolation from 2h and 4h differs from it by about
/// fifteen times its own error (the h⁴ terms), bounded here by that whole difference, plus
/// rounding.
struct Difference {
  double value = 0, bound = 0;
};

inline Difference richardson(const std::function<double(double)>& d, double h, double rounding) {
  const double d1 = d(h), d2 = d(2 * h), d4 = d(4 * h);
  const double r1 = (4 * d1 - d2) / 3, r2 = (4 * d2 - d4) / 3;
  return {r1, std::abs(r1 - r2) + 2 * rounding};
}

/// f′(q), from steps kStep1, 2·kStep1 and 4·kStep1 either side of q.
inline Difference first(const std::function<double(double)>& f, double q) {
  return richardson([&](double h) { return (f(q + h) - f(q - h)) / (2 * h); }, kStep1,
                    kPoseRounding / kStep1);
}

/// f″(q), from steps kStep2, 2·kStep2 and 4·kStep2 either side of q.
inline Difference second(const std::function<double(double)>& f, double q) {
  const double f0 = f(q);
  return richardson([&](double h) { return (f(q + h) - 2 * f0 + f(q - h)) / (h * h); }, kStep2,
                    4 * kPoseRounding / (kStep2 * kStep2));
}

/// Whether the pose keeps its contacts (the same features, pieces, no vertex) over [q − 4h, q + 4h]
/// for both steps: where it does not, it is not differentiable across.
inline bool same_contacts(const Model& m, Workspace& ws, double q) {
  const Pose p = rest_pose(m, ws, q);
  if (p.status != PoseStatus::ok) return false;
  for (double h : {kStep1, 2 * kStep1, 4 * kStep1, kStep2, 2 * kStep2, 4 * kStep2})
    for (double s : {-h, h}) {
      const Pose n = rest_pose(m, ws, q + s);
      if (n.status != PoseStatus::ok) return false;
      for (int i = 0; i < 2; ++i)
        if (n.contacts[i].feature != p.contacts[i].feature ||
            n.contacts[i].piece != p.contacts[i].piece || n.contacts[i].on_vertex ||
            p.contacts[i].on_vertex)
          return false;
    }
  return true;
}

}  // namespace footing::test

// A contact force's normal and tangential parts, as the text table and the sweep's columns write
// them.
#pragma once

#include <utility>

#include "footing/pose.hpp"

namespace footing {

/// Normal and tangential components of a contact force (on the mean normal at a vertex).
inline std::pair<double, double> components(const Contact& c, const Vec2& f) {
  const Vec2 t(c.normal_W.y(), -c.normal_W.x());
  return {f.dot(c.normal_W), f.dot(t)};
}

}  // namespace footing

// The robot as the rest pose turns it about foot A's tip (the pivot): its points and segments in
// the body relative to the pivot, placed in the world at a pitch, and the feature a point of a
// segment belongs to.
#pragma once

#include <array>

#include "footing/pose.hpp"
#include "footing/robot.hpp"

namespace footing::detail {

inline constexpr double kEndTol = 1e-12;  // a segment parameter this close to 0 or 1 is its end

// Body-frame points relative to tip A (the pivot).
struct Relative {
  Vec2 H1, H2, B, G;
};

inline Relative relative_points(const Robot& r) {
  const auto& f = r.from_tip_A();
  return {f.hip_A, f.hip_B, f.tip_B, f.com};
}

// The three robot segments in pivot-relative body coordinates.
inline std::array<Segment, 3> relative_segments(const Relative& p) {
  return {Segment{Vec2::Zero(), p.H1}, Segment{p.H1, p.H2}, Segment{p.H2, p.B}};
}

// The robot's points in the world with the pivot at p_A and pitch β.
inline void place(const Relative& rel, const Vec2& p_A, double pitch, Pose& pose,
                  const Rotation& rot) {
  pose.pitch = pitch;
  pose.feet_W = {p_A, p_A + rot(rel.B)};
  pose.hips_W = {p_A + rot(rel.H1), p_A + rot(rel.H2)};
  pose.com_W = p_A + rot(rel.G);
}
inline void place(const Relative& rel, const Vec2& p_A, double pitch, Pose& pose) {
  place(rel, p_A, pitch, pose, Rotation(pitch));
}

// The robot's segments in the world with the pivot at p_A and the body turned by `rot`.
inline std::array<Segment, 3> placed_segments(const Relative& rel, const Vec2& p_A,
                                              const Rotation& rot) {
  const Vec2 h1 = p_A + rot(rel.H1), h2 = p_A + rot(rel.H2);
  return {Segment{p_A, h1}, Segment{h1, h2}, Segment{h2, p_A + rot(rel.B)}};
}

// Feature of a point at parameter s along relative segment k (0: leg A, 1: spine, 2: leg B).
inline Feature feature_on_segment(int k, double s) {
  if (k == 0) return s >= 1 - kEndTol ? Feature::spine : Feature::A_leg;
  if (k == 1) return Feature::spine;
  if (s >= 1 - kEndTol) return Feature::B_tip;
  return s <= kEndTol ? Feature::spine : Feature::B_leg;
}

}  // namespace footing::detail

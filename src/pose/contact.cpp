// The contacts: foot A placed on the terrain at q, and the second contact classified from the
// events at the rest pitch (its feature, its point and normals, the seed's zig-zag case).
#include <bit>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "numeric/text.hpp"
#include "pose/solver.hpp"
#include "terrain/piece_geometry.hpp"

namespace footing::detail {
namespace {

constexpr double kOnVertexTol = 1e-10;  // a contact point this close to a vertex is on it, m

// The rank of a feature among those touching at one pitch: the contact is the first's.
int priority(Feature f) {
  switch (f) {
    case Feature::B_tip:
      return 0;
    case Feature::B_leg:
      return 1;
    case Feature::A_leg:
      return 2;
    case Feature::spine:
      return 3;
    case Feature::A_tip:
      return 4;
  }
  return 5;
}

Vec2 tangent_of_normal(const Vec2& n) { return {n.y(), -n.x()}; }

// angle_of(d), from the memo where d has the bits it last held (signed zeros included).
double memo_angle_of(detail::AngleMemo& memo, const Vec2& d) {
  const auto same = [](double a, double b) {
    return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
  };
  if (!same(memo.direction.x(), d.x()) || !same(memo.direction.y(), d.y())) memo = {d, angle_of(d)};
  return memo.angle;
}

}  // namespace

bool Solver::place_foot_a(double q, Pose& pose) {
  Contact& c = pose.contacts[0];
  c.feature = Feature::A_tip;
  // On a vertex (the highest, where a vertical face has two at one x).
  vertex_A_ = -1;
  piece_A_ = -1;
  smooth_A_ = false;
  for (int i = 0; i < static_cast<int>(ws_.vertices.size()); ++i) {
    const Vertex& v = ws_.vertices[i];
    if (std::abs(v.point.x() - q) <= kVertexSnap &&
        (vertex_A_ < 0 || v.point.y() > ws_.vertices[vertex_A_].point.y()))
      vertex_A_ = i;
  }
  if (vertex_A_ >= 0) {
    const Vertex& v = ws_.vertices[vertex_A_];
    p_A_ = v.point;
    c.point_W = v.point;
    c.normal_count = 2;
    c.normals_W = {perp(v.t_in), perp(v.t_out)};
    c.normal_W = (c.normals_W[0] + c.normals_W[1]).normalized();
    const double a_in = angle_of(v.t_in);
    theta_A_ = a_in + wrap_near(angle_of(v.t_out) - a_in, 0.0) / 2;
    to_window_ = Rotation(theta_A_);
    c.tangent_angle = theta_A_;
    c.on_vertex = true;
    c.piece = v.piece_in;
    return true;
  }
  for (const Piece& pc : ws_.pieces) {
    if (piece::vertical(pc) || q < piece::x_lo(pc) || q > piece::x_hi(pc)) continue;
    jet_A_ = piece::jet_at(t_, pc, q);
    smooth_A_ = pc.kind == PieceKind::smooth;
    if (smooth_A_) ws_.contact_jets[0] = {&t_, q, pc.index, jet_A_};
    p_A_ = {q, jet_A_.h};
    // On an analytic piece the tangent from the jet's slope: the bits tangent_at gives, without
    // evaluating the terrain again.
    const Vec2 tg =
        smooth_A_ ? Vec2(Vec2(1.0, jet_A_.dh).normalized()) : piece::tangent_at(t_, pc, p_A_);
    c.point_W = p_A_;
    c.normal_count = 1;
    c.normal_W = perp(tg);
    c.normals_W = {c.normal_W, c.normal_W};
    // Along an analytic piece a sweep's tangents differ from pose to pose: no memo.
    theta_A_ = smooth_A_ ? angle_of(tg) : memo_angle_of(ws_.tangent_angles[0], tg);
    to_window_ = Rotation::between(Vec2::UnitX(), tg);
    c.tangent_angle = theta_A_;
    c.on_vertex = false;
    c.piece = pc.index;
    piece_A_ = pc.index;
    return true;
  }
  return false;
}

Contact Solver::terrain_contact(Feature f, const Vec2& point, int piece_i) {
  Contact c;
  c.feature = f;
  c.point_W = point;
  for (const Vertex& v : ws_.vertices) {
    if ((v.point - point).norm() > kOnVertexTol) continue;
    c.point_W = v.point;
    c.normal_count = 2;
    c.normals_W = {perp(v.t_in), perp(v.t_out)};
    c.normal_W = (c.normals_W[0] + c.normals_W[1]).normalized();
    c.on_vertex = true;
    c.piece = v.piece_in;
    c.tangent_angle = memo_angle_of(ws_.tangent_angles[1], tangent_of_normal(c.normal_W));
    return c;
  }
  const Piece& pc = ws_.pieces[piece_i];
  // On an analytic piece the whole jet, kept for the pose's derivatives; the tangent from its
  // slope is the one tangent_at gives, to the bit.
  Vec2 tg;
  if (pc.kind == PieceKind::smooth) {
    const Jet j = piece::jet_at(t_, pc, point.x());
    ws_.contact_jets[1] = {&t_, point.x(), pc.index, j};
    tg = Vec2(1.0, j.dh).normalized();
  } else {
    tg = piece::tangent_at(t_, pc, point);
  }
  c.normal_W = perp(tg);
  c.normals_W = {c.normal_W, c.normal_W};
  c.normal_count = 1;
  c.piece = pc.index;
  // On the straight piece foot A stands on, the tangent is foot A's: its angle is known.
  const bool on_A_line = pc.kind == PieceKind::line && vertex_A_ < 0 && pc.index == piece_A_;
  c.tangent_angle = on_A_line                      ? theta_A_
                    : pc.kind == PieceKind::smooth ? angle_of(tg)
                                                   : memo_angle_of(ws_.tangent_angles[1], tg);
  return c;
}

void Solver::classify(Pose& pose, double pitch) {
  const detail::PitchEvent* best = nullptr;
  for (const auto& ev : ws_.events) {
    if (std::abs(ev.pitch - pitch) > kMergeTol) continue;
    if (ev.feature == Feature::A_leg || ev.feature == Feature::spine) pose.body_contact = true;
    if (!best || priority(ev.feature) < priority(best->feature)) best = &ev;
  }
  // The rest pitch is always an event's: anything else is a defect of the search, not an outcome.
  if (!best)
    throw std::logic_error(
        numeric::text("rest pose at q = ", pose.q, ": no event at the rest pitch ", pitch));
  // Only leg A, tangent at its own tip to a curved face, holds the nose: a side contact of leg A.
  const Feature best_feature = best->feature == Feature::A_tip ? Feature::A_leg : best->feature;
  if (best_feature == Feature::A_leg) pose.body_contact = true;
  Contact& c = pose.contacts[1];
  if (best->feature == Feature::B_tip) {
    const int piece_i = best->piece >= 0 ? best->piece : 0;
    c = terrain_contact(Feature::B_tip, pose.feet_W[1], piece_i);
  } else if (best->vertex >= 0) {
    // A robot side resting on a convex vertex: the segment's normal, away from the solid.
    const Vertex& v = ws_.vertices[best->vertex];
    const auto segs = placed_segments(rel_, p_A_, Rotation(pitch));
    const int k = best_feature == Feature::A_leg ? 0 : best_feature == Feature::B_leg ? 2 : 1;
    Vec2 n = perp((segs[k].b - segs[k].a).normalized());
    if (n.dot(perp(v.t_in) + perp(v.t_out)) < 0) n = -n;
    c.feature = best_feature;
    c.point_W = v.point;
    c.normal_W = n;
    c.normals_W = {n, n};
    c.normal_count = 1;
    c.on_vertex = true;
    c.piece = v.piece_in;
    c.tangent_angle = angle_of(tangent_of_normal(n));
  } else {
    c = terrain_contact(best->feature, best->point_W, best->piece);
  }
  // The seed's zig-zag cases: both tips on faces.
  if (t_.kind() == TerrainKind::zigzag && c.feature == Feature::B_tip && !c.on_vertex &&
      !pose.contacts[0].on_vertex) {
    const ZigzagFace fa = zigzag_face(pose.contacts[0].piece), fb = zigzag_face(c.piece);
    const bool ga = fa == ZigzagFace::gap, gb = fb == ZigzagFace::gap;
    if (ga && gb)
      pose.seed_case = SeedCase::gap_gap;
    else if (ga || gb)
      pose.seed_case = SeedCase::face_gap;
    else if (fa == ZigzagFace::falling && fb == ZigzagFace::rising &&
             pose.contacts[0].piece != c.piece)
      pose.seed_case = SeedCase::valley;
    else if (fa == ZigzagFace::rising && fb == ZigzagFace::falling)
      pose.seed_case = SeedCase::ridge;
    else
      pose.seed_case = SeedCase::same_face;
  }
}

}  // namespace footing::detail

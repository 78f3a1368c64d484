// The terrain queries of docs/model.md §2, written once over pieces for every terrain kind.
#include <algorithm>
#include <cmath>
#include <limits>

#include "footing/terrain.hpp"
#include "terrain/piece_geometry.hpp"

namespace footing {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Window half-width around a point query: wide enough that the pieces at x are whole.
constexpr double kPointWindow = 1.0;

bool inside_domain(const Terrain& t, double x) { return x >= t.x_min() && x <= t.x_max(); }

std::vector<Piece> pieces_near(const Terrain& t, double x_lo, double x_hi) {
  std::vector<Piece> ps;
  t.pieces(x_lo, x_hi, ps);
  return ps;
}

// The non-vertical piece at x on the given side (a vertex belongs to both sides' pieces).
const Piece* piece_at(const std::vector<Piece>& ps, double x, Side side) {
  const Piece* best = nullptr;
  for (const Piece& pc : ps) {
    if (piece::vertical(pc) || x < piece::x_lo(pc) || x > piece::x_hi(pc)) continue;
    const bool inner = side == Side::right ? x < piece::x_hi(pc) : x > piece::x_lo(pc);
    if (inner) return &pc;
    if (!best) best = &pc;
  }
  return best;
}

}  // namespace

std::optional<double> height(const Terrain& t, double x) {
  if (!inside_domain(t, x)) return std::nullopt;
  const auto ps = pieces_near(t, x - kPointWindow, x + kPointWindow);
  double h = -kInf;
  for (const Piece& pc : ps) {
    if (x < piece::x_lo(pc) || x > piece::x_hi(pc)) continue;
    h = std::max(h,
                 piece::vertical(pc) ? std::max(pc.p0.y(), pc.p1.y()) : piece::jet_at(t, pc, x).h);
  }
  if (h == -kInf) return std::nullopt;
  return h;
}

std::optional<Jet> surface(const Terrain& t, double x, Side side) {
  if (!inside_domain(t, x)) return std::nullopt;
  const auto ps = pieces_near(t, x - kPointWindow, x + kPointWindow);
  const Piece* pc = piece_at(ps, x, side);
  if (!pc) return std::nullopt;
  return piece::jet_at(t, *pc, x);
}

std::optional<Vec2> tangent(const Terrain& t, double x, Side side) {
  const auto j = surface(t, x, side);
  if (!j) return std::nullopt;
  if (!std::isfinite(j->dh)) return Vec2(0.0, j->dh > 0 ? 1.0 : -1.0);
  return Vec2(1.0, j->dh).normalized();
}

std::optional<Vec2> normal(const Terrain& t, double x, Side side) {
  const auto tg = tangent(t, x, side);
  if (!tg) return std::nullopt;
  return perp(*tg);
}

std::optional<double> curvature(const Terrain& t, double x, Side side) {
  const auto j = surface(t, x, side);
  if (!j) return std::nullopt;
  return j->d2h / std::pow(1.0 + j->dh * j->dh, 1.5);
}

std::vector<Vertex> vertices(const Terrain& t, double x_lo, double x_hi) {
  const auto ps = pieces_near(t, x_lo - kPointWindow, x_hi + kPointWindow);
  std::vector<Vertex> all, in;
  piece::vertices_between(t, ps, all);
  for (const Vertex& v : all)
    if (v.point.x() >= x_lo && v.point.x() <= x_hi) in.push_back(v);
  return in;
}

double clearance(const Terrain& t, const Vec2& p) {
  // The boundary is no farther than the vertical drop to the surface (or, off the ends, than
  // the nearer end point), so only pieces within that reach are examined.
  double reach;
  bool inside = false;
  if (const auto h = height(t, p.x())) {
    reach = std::abs(p.y() - *h);
    inside = p.y() < *h;
  } else {
    const double xe = p.x() < t.x_min() ? t.x_min() : t.x_max();
    reach = (Vec2(xe, *height(t, xe)) - p).norm();
  }
  const auto ps = pieces_near(t, p.x() - reach, p.x() + reach);
  double d = kInf;
  for (const Piece& pc : ps)
    if (piece::x_hi(pc) >= p.x() - reach && piece::x_lo(pc) <= p.x() + reach)
      d = std::min(d, piece::distance(t, pc, p));
  if (d == kInf) d = reach;
  return inside ? -d : d;
}

double clearance(const Terrain& t, const Segment& s) {
  const double lo = std::min(s.a.x(), s.b.x()), hi = std::max(s.a.x(), s.b.x());
  const auto ps = pieces_near(t, lo - kPointWindow, hi + kPointWindow);
  const double gap = piece::vertical_gap(t, ps, s);
  if (gap < 0) return gap;
  double d = kInf;
  for (const Piece& pc : ps) d = std::min(d, piece::distance(t, pc, s));
  return d;
}

std::vector<Vec2> outline(const Terrain& t, double x_lo, double x_hi, double max_step) {
  const double lo = std::max(x_lo, t.x_min()), hi = std::min(x_hi, t.x_max());
  std::vector<Vec2> pts;
  if (!(hi > lo)) return pts;
  const auto ps = pieces_near(t, lo, hi);
  for (const Piece& pc : ps) {
    if (piece::vertical(pc)) {
      if (pc.p0.x() >= lo && pc.p0.x() <= hi) {
        pts.push_back(pc.p0);
        pts.push_back(pc.p1);
      }
      continue;
    }
    const double a = std::max(lo, piece::x_lo(pc)), b = std::min(hi, piece::x_hi(pc));
    if (a > b) continue;
    const int n = pc.kind == PieceKind::line
                      ? 1
                      : std::max(2, static_cast<int>(std::ceil((b - a) / max_step)));
    for (int i = 0; i <= n; ++i) {
      const double x = a + (b - a) * i / n;
      pts.emplace_back(x, piece::jet_at(t, pc, x).h);
    }
  }
  return pts;
}

}  // namespace footing

// A robot segment's line tangent to an analytic graph piece at an inner point of both: the
// tangent line at X(x) = (x, h(x)) passes at the segment's offset c_s from the pivot,
//   χ(x) = (h − y_A) − h′·(x − x_A) − σ·c_s·√(1 + h′²) = 0
// for a side σ. The touch point is at the distance from the pivot of some point of the segment,
// and in the terrain's height band, which bounds |x − x_A| ≤ X. With D = √(1 + h′²),
//   χ′ = −h″·(x − x_A) − σ·c_s·h′h″/D,
//   χ″ = −h‴·(x − x_A) − h″ − σ·c_s·(h″²/D³ + h′h‴/D),
// so |χ″| ≤ d3·X + d2 + |c_s|(d2² + d3) and |χ‴| ≤ d4·X + 2·d3 + |c_s|(4·d2·d3 + 3·d2³ + d4)
// (|h′| ≤ D, D ≥ 1) certify the search. Only pitches in (range_lo_, range_hi_] are wanted: the
// pitch is atan h′ plus a constant, so that bounds h′, a second guard. A fine sweep's side shown
// clear with room for the next poses (sweep_cache.cpp) is not searched by them.
#include <algorithm>
#include <array>
#include <cmath>

#include "numeric/roots.hpp"
#include "pose/solver.hpp"

namespace footing::detail {
namespace {

// A tangency search over more of the terrain's sample steps is made in halves.
constexpr double kSplitSteps = 32;

// χ of one side, its slope and second derivative, guarded by h″ ≤ 0 (where h″ > 0 the tangent
// line runs inside the solid on both sides of X: the robot is not free there at that pitch or
// near it, so the event changes nothing) and by h′ within the slopes [want_lo, want_hi] wanted.
struct Chi {
  const Terrain& t;
  Vec2 p_A;
  double sc;  // σ·c_s
  double want_lo, want_hi;
  numeric::ValueSlope operator()(double x) const {
    const Jet j = t.smooth_jet(x);
    const double D = std::sqrt(1 + j.dh * j.dh), dx = x - p_A.x();
    numeric::ValueSlope v{
        (j.h - p_A.y()) - j.dh * dx - sc * D, -j.d2h * dx - sc * j.dh * j.d2h / D,
        -j.d3h * dx - j.d2h - sc * (j.d2h * j.d2h / (D * D * D) + j.dh * j.d3h / D)};
    v.guard = {j.d2h, std::max(want_lo - j.dh, j.dh - want_hi)};
    v.dguard = {j.d3h, j.d2h};
    return v;
  }
};

// χ without the guard h″ ≤ 0, for showing a room clear: a root it drops would still be an event
// of the search.
struct UnguardedChi {
  const Chi& chi;
  numeric::ValueSlope operator()(double x) const {
    numeric::ValueSlope v = chi(x);
    v.guard[0] = numeric::kNaN;
    return v;
  }
};

}  // namespace

// One segment's search against one analytic piece, both sides of its line.
class TangencySearch {
 public:
  TangencySearch(Solver& s, int k, const Vec2& e, double c_s, double r_min, double r_max,
                 int piece_i, const InnerPoint& inner)
      : s_(s),
        k_(k),
        e_(e),
        c_s_(c_s),
        r_min_(r_min),
        r_max_(r_max),
        piece_i_(piece_i),
        inner_(inner),
        jb_(s.smooth_bounds_),
        phi_e_(s.m_.robot.from_tip_A().line_angle[k]),
        X_(r_max * (1 + 1e-9)),
        ac_(std::abs(c_s)) {}

  void run();

 private:
  // Side 0 is σ = +1, side 1 σ = −1; with c_s = 0 both are one line, searched as side 0.
  static double sign_of(int side) { return side == 0 ? 1.0 : -1.0; }
  bool has_side(int side) const { return side == 0 || c_s_ != 0.0; }
  bool reaches_from(double sign) const;
  double find_d_lo();
  bool spared_by_rooms();
  bool narrow_to_sector();
  numeric::Certificate certificate(double reach) const;
  double slope(double sign, const Vec2& end, double unbounded) const;
  void find_halves();
  void search_side(int side);
  void search(const Chi& chi, numeric::Within within);
  // The fine sweep's room (sweep_cache.cpp's rooms, for this search).
  void find_room();
  void keep(TangencyClear& clear);
  bool show_clear(Chi& chi, double sign, double u_lo, double u_hi);

  Solver& s_;
  const int k_;
  const Vec2 e_;
  const double c_s_, r_min_, r_max_;
  const int piece_i_;
  const InnerPoint& inner_;
  const JetBounds& jb_;
  const double phi_e_, X_, ac_;
  std::array<bool, 2> reach_side_{false, false};  // the pitches a side can give meet the range
  std::array<bool, 2> spared_{false, false};      // a room covers the side's search
  double d_lo_ = numeric::kNaN;                   // no touch point within d_lo of x_A (find_d_lo)
  double x_lo_ = 0, x_hi_ = 0;                    // the x searched
  // The fine sweep: whether this pose is one's next, its margin, and the x region of its room.
  bool fine_ = false;
  double margin_ = 0;
  bool room_found_ = false;
  double room_lo_ = kInf, room_hi_ = -kInf;
  // A wide search's two halves of the range (find_halves).
  struct Half {
    double x_lo, x_hi;
    Vec2 lo_edge, hi_edge;
  };
  std::array<Half, 2> halves_{};
  bool split_ = false, halves_found_ = false;
  numeric::Certificate cert_{0};
  double min_width_ = 0;
};

void Solver::smooth_tangencies(int k, const Vec2& e, double c_s, double r_min, double r_max,
                               int piece_i, const InnerPoint& inner) {
  TangencySearch(*this, k, e, c_s, r_min, r_max, piece_i, inner).run();
}

void TangencySearch::run() {
  reach_side_ = {reaches_from(1.0), c_s_ != 0.0 && reaches_from(-1.0)};
  if (!reach_side_[0] && !reach_side_[1]) return;
  if (spared_by_rooms()) return;
  const Vec2 &p_A = s_.p_A_, &previous = s_.previous_pivot_;
  const double step = std::abs(p_A.y() - previous.y()) + jb_.d1 * std::abs(p_A.x() - previous.x());
  fine_ = s_.sweep_fine(step, r_max_);
  margin_ = Solver::sweep_margin(step, r_max_);
  if (!narrow_to_sector()) return;
  find_d_lo();
  cert_ = certificate(X_);
  min_width_ = s_.sample_step_ / 1024.0;
  s_.range_edges();  // read only where the range is not `all`
  split_ = !s_.range_cone_.all && x_hi_ - x_lo_ > kSplitSteps * s_.sample_step_;
  for (int side : {0, 1})
    if (has_side(side) && reach_side_[side] && !spared_[side]) search_side(side);
}

// The pitches side σ can give, centre + atan h′ (|h′| ≤ d1), against the range wanted: the
// cheapest test first.
bool TangencySearch::reaches_from(double sign) const {
  const double p_lo = std::max(s_.lo_, s_.range_lo_), p_hi = std::min(s_.hi_, s_.range_hi_);
  const double centre = wrap_near((sign < 0 ? kPi : 0.0) - phi_e_, s_.theta_A_);
  return centre + jb_.slope_angle > p_lo && centre - jb_.slope_angle < p_hi;
}

// No touch point within d_lo of x_A, found where first wanted. The segment's points are r_min or
// more from the pivot, and the touch point is in the band. Leg A's line passes through the pivot,
// where χ has a double root: keep clear of it. Where h″ keeps its sign, the graph lies strictly on
// one side of each tangent line, so no tangent line there passes through the pivot, a point of
// the graph: no tangency of leg A within the radius r about x_A over which
// |h″ − h″(x_A)| ≤ |h‴(x_A)|·r + d4·r²/2 stays below |h″(x_A)|.
double TangencySearch::find_d_lo() {
  if (d_lo_ == d_lo_) return d_lo_;
  const Vec2& p_A = s_.p_A_;
  const double dy = std::max(std::abs(jb_.h_hi - p_A.y()), std::abs(jb_.h_lo - p_A.y()));
  const double d_min = std::sqrt(std::max(r_min_ * r_min_ - dy * dy, 0.0)) * (1 - 1e-9);
  double gap = 0.0;
  if (k_ == 0) {
    // Foot A's jet where it stands on the analytic piece (off a vertex).
    const Jet j = s_.smooth_A_ ? s_.jet_A_ : s_.t_.smooth_jet(p_A.x());
    const double a2 = std::abs(j.d2h), a3 = std::abs(j.d3h);
    const double convex = 2 * a2 / (a3 + std::sqrt(a3 * a3 + 2 * jb_.d4 * a2)) * (1 - 1e-9);
    gap = std::max(1e-9 * (1 + std::abs(p_A.x())), convex);
  }
  d_lo_ = std::max(d_min, gap);
  return d_lo_;
}

// Whether the rooms a fine sweep showed clear cover every side this pose would search (each side
// covered is marked spared).
bool TangencySearch::spared_by_rooms() {
  auto& kept = s_.ws_.sweep.tangency[k_];
  const Terrain* terrain = s_.m_.terrain.get();
  if (!s_.ws_.sweep.enabled ||
      (kept[0].terrain.get() != terrain && kept[1].terrain.get() != terrain))
    return false;
  bool all_spared = true;
  for (int side : {0, 1}) {
    if (!has_side(side)) break;
    if (!reach_side_[side]) continue;
    spared_[side] = s_.covers(kept[side], k_, c_s_, r_min_, r_max_, find_d_lo());
    if (spared_[side]) ++s_.ws_.sweep.tangency_searches_spared;
    all_spared = all_spared && spared_[side];
  }
  return all_spared;
}

// The x searched: within X of x_A on the piece, and at a pitch in the range the segment's points
// lie in its cone of directions about the pivot. False where that leaves nothing to search; where
// the room is empty too, the next poses need not look.
bool TangencySearch::narrow_to_sector() {
  const Piece& pc = s_.ws_.pieces[piece_i_];
  const Vec2& p_A = s_.p_A_;
  x_lo_ = std::max(pc.p0.x(), p_A.x() - X_), x_hi_ = std::min(pc.p1.x(), p_A.x() + X_);
  const Cone& cone = s_.segment_cone_[k_];
  if (cone.all) return true;
  const auto [e_lo, e_hi] = sector_band_extent(p_A, r_min_, r_max_, cone, jb_.h_lo, jb_.h_hi);
  x_lo_ = std::max(x_lo_, e_lo);
  x_hi_ = std::min(x_hi_, e_hi);
  if (x_lo_ < x_hi_) return true;
  if (fine_) {
    find_room();
    if (!(room_lo_ < room_hi_))
      for (int side : {0, 1})
        if (has_side(side) && reach_side_[side] && !spared_[side])
          keep(s_.ws_.sweep.tangency[k_][side]);
  }
  return false;
}

// The guards are h″, whose slope is h‴ and second derivative h⁗, and h′'s distance outside the
// slopes wanted, whose slope is ±h″ and second derivative ±h‴. |x − x_A| ≤ reach.
numeric::Certificate TangencySearch::certificate(double reach) const {
  const JetBounds& jb = jb_;
  return numeric::Certificate{
      jb.d3 * reach + jb.d2 + ac_ * (jb.d2 * jb.d2 + jb.d3),
      jb.d4 * reach + 2 * jb.d3 + ac_ * (4 * jb.d2 * jb.d3 + 3 * jb.d2 * jb.d2 * jb.d2 + jb.d4),
      {jb.d3, jb.d2},
      {jb.d4, jb.d3}};
}

// The slope a pitch gives the tangent, tan(pitch − centre), from the pitch's direction `end`
// turned by the segment's (turned a half-turn more on side −1): `unbounded` where the pitch is a
// quarter turn or more from the centre.
double TangencySearch::slope(double sign, const Vec2& end, double unbounded) const {
  const Vec2 v =
      sign * Vec2(end.x() * e_.x() - end.y() * e_.y(), end.x() * e_.y() + end.y() * e_.x());
  return v.x() > 0 ? v.y() / v.x() : unbounded;
}

// A wide search is made in two halves of the range, each over the x extent of the segment's
// sector over its own pitches and for its own slopes: the touch points no half's sector reaches
// are not searched (the Fourier zig-zag's spine: 0.39× the evaluations of χ). Wide: over an extent
// of more than kSplitSteps of the terrain's sample steps, where the cells are many and cost more
// than the halves' extents. Each half's middle and width by the half-angle formulas, without
// trigonometry.
void TangencySearch::find_halves() {
  if (halves_found_) return;
  halves_found_ = true;
  const Rotation &mid = s_.range_mid_, &half = s_.range_half_;
  const double hc = std::sqrt(0.5 * (1 + half.c)), hs = half.s / (2 * hc);
  const auto& d = s_.m_.robot.from_tip_A().directions[k_];
  const auto& pitch_edges = s_.range_edges_;
  for (int h = 0; h < 2; ++h) {
    const double sine = h == 0 ? -hs : hs;  // the half's middle, turned from the range's
    const Rotation to_mid = Rotation::between(
        Vec2::UnitX(), Vec2(mid.c * hc - mid.s * sine, mid.s * hc + mid.c * sine));
    const Cone cone = Cone::swept(to_mid, hc, hs, d.mid, d.cos_half, d.sin_half);
    Half& half_range = halves_[h];
    half_range.x_lo = x_lo_, half_range.x_hi = x_hi_;
    if (!cone.all) {
      const auto [e_lo, e_hi] =
          sector_band_extent(s_.p_A_, r_min_, r_max_, cone, jb_.h_lo, jb_.h_hi);
      half_range.x_lo = std::max(x_lo_, e_lo);
      half_range.x_hi = std::min(x_hi_, e_hi);
    }
    const Vec2 middle(mid.c, mid.s);
    half_range.lo_edge = h == 0 ? pitch_edges.first : middle;
    half_range.hi_edge = h == 0 ? middle : pitch_edges.second;
  }
}

// Over the cells of [x_lo, x_hi] whatever is wanted, so that each root has one bracket; none
// within d_lo of x_A.
void TangencySearch::search(const Chi& chi, numeric::Within within) {
  const double x_A = s_.p_A_.x();
  auto& out = s_.ws_.samples;
  if (d_lo_ > 0) {
    numeric::isolate_roots(chi, x_lo_, std::min(x_hi_, x_A - d_lo_), cert_, min_width_, out,
                           within);
    numeric::isolate_roots(chi, std::max(x_lo_, x_A + d_lo_), x_hi_, cert_, min_width_, out,
                           within);
  } else {
    numeric::isolate_roots(chi, x_lo_, x_hi_, cert_, min_width_, out, within);
  }
}

void TangencySearch::search_side(int side) {
  const double sign = sign_of(side);
  // The slopes the range's pitches give the tangent: ±∞ where an end is a quarter turn or more
  // from the centre. The guard wants them: this range's, but the wider range's while a room is
  // shown clear.
  const auto& pitch_edges = s_.range_edges_;
  const bool all = s_.range_cone_.all;
  const double u_lo = all ? -kInf : slope(sign, pitch_edges.first, -kInf);
  const double u_hi = all ? kInf : slope(sign, pitch_edges.second, kInf);
  Chi chi{s_.t_, s_.p_A_, sign * c_s_, u_lo, u_hi};
  TangencyClear& clear = s_.ws_.sweep.tangency[k_][side];
  if (fine_ && clear.wait > 0) {
    --clear.wait;
  } else if (fine_ && (k_ != 0 || d_lo_ > margin_)) {
    if (show_clear(chi, sign, u_lo, u_hi)) {
      keep(clear);
      if (s_.covers(clear, k_, c_s_, r_min_, r_max_, d_lo_)) {
        ++s_.ws_.sweep.tangency_searches_spared;
        return;
      }
    } else {
      Solver::wait_after_failure(clear);
    }
  }
  auto& roots = s_.ws_.samples;
  roots.clear();
  if (split_) {
    find_halves();
    for (const Half& half_range : halves_) {
      chi.want_lo = slope(sign, half_range.lo_edge, -kInf);
      chi.want_hi = slope(sign, half_range.hi_edge, kInf);
      if (half_range.x_lo < half_range.x_hi) search(chi, {half_range.x_lo, half_range.x_hi});
    }
    // In increasing x, as one search finds them; a root both halves find, once (the same bits).
    std::sort(roots.begin(), roots.end());
    roots.erase(std::unique(roots.begin(), roots.end()), roots.end());
  } else {
    search(chi, {});
  }
  for (double x : roots) {
    const Jet j = s_.t_.smooth_jet2(x);
    const Vec2 touch(x, j.h), tg = sign * Vec2(1.0, j.dh).normalized();
    const double pitch = angle_of(tg) - phi_e_;
    if (inner_(touch, Rotation(pitch)))
      s_.add(pitch, feature_on_segment(k_, 0.5), touch, -1, piece_i_);
  }
}

// The room a fine sweep shows clear: the x region of the pitch range widened by kSweepTurn, of
// the band widened by the margin, widened by the margin; the range stays under a half-turn.
void TangencySearch::find_room() {
  if (room_found_) return;
  room_found_ = true;
  const Rotation wide_half = s_.wider_half();
  const auto& d = s_.m_.robot.from_tip_A().directions[k_];
  const Cone wider =
      Cone::swept(s_.range_mid_, wide_half.c, wide_half.s, d.mid, d.cos_half, d.sin_half);
  const Vec2& p_A = s_.p_A_;
  room_lo_ = p_A.x() - X_ - margin_;
  room_hi_ = p_A.x() + X_ + margin_;
  if (!wider.all) {
    const auto [e_lo, e_hi] =
        sector_band_extent(p_A, r_min_, r_max_, wider, jb_.h_lo - margin_, jb_.h_hi + margin_);
    room_lo_ = std::max(room_lo_, e_lo - margin_);
    room_hi_ = std::min(room_hi_, e_hi + margin_);
  }
}

// What a side shown clear keeps: what covers reads.
void TangencySearch::keep(TangencyClear& clear) {
  const auto& d = s_.m_.robot.from_tip_A().directions[k_];
  s_.keep_room(clear, margin_);
  clear.c_s = c_s_, clear.r_min = r_min_, clear.r_max = r_max_, clear.line_angle = phi_e_;
  clear.body = {d.mid.x(), d.mid.y(), d.cos_half, d.sin_half};
  clear.gap = std::max(find_d_lo() - margin_, 0.0);
}

// |χ| > margin wherever the slope is within the widened range's: the guard h″ ≤ 0 is left out.
// The room reaches beyond this pose's pieces, which end at its reach: shown only where the
// terrain there is one analytic piece too. Always so on today's analytic terrains (one piece,
// whatever the window); the test guards a terrain that mixes pieces.
bool TangencySearch::show_clear(Chi& chi, double sign, double u_lo, double u_hi) {
  find_room();
  auto& room_pieces = s_.ws_.sweep.room_pieces;
  s_.t_.pieces(room_lo_, room_hi_, room_pieces);
  if (!(room_pieces.size() == 1 && room_pieces[0].kind == PieceKind::smooth &&
        room_pieces[0].p0.x() <= room_lo_ && room_pieces[0].p1.x() >= room_hi_))
    return false;
  const double x_A = s_.p_A_.x();
  const numeric::Certificate room_cert =
      certificate(std::max(x_A - room_lo_, room_hi_ - x_A) * (1 + 1e-9));
  const double room_gap = d_lo_ - margin_;
  const UnguardedChi unguarded{chi};
  const auto shown_over = [&](double a, double b) {
    return numeric::clear_of(unguarded, a, b, room_cert, margin_, min_width_);
  };
  static const Rotation turn(kSweepTurn);
  const auto& pitch_edges = s_.range_edges_;
  chi.want_lo = u_lo == -kInf ? -kInf : slope(sign, turn.inverse(pitch_edges.first), -kInf);
  chi.want_hi = u_hi == kInf ? kInf : slope(sign, turn(pitch_edges.second), kInf);
  const bool shown = room_gap > 0 ? shown_over(room_lo_, std::min(room_hi_, x_A - room_gap)) &&
                                        shown_over(std::max(room_lo_, x_A + room_gap), room_hi_)
                                  : shown_over(room_lo_, room_hi_);
  chi.want_lo = u_lo, chi.want_hi = u_hi;
  return shown;
}

}  // namespace footing::detail

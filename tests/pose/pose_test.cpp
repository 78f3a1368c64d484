// Rest pose (docs/model.md §3). Expectations come from hand geometry written here (circle–line and
// circle–circle intersections, tangent lines), from docs/model.md §7, from symmetry, and from an
// independent method: a dense sampler of the robot against the terrain, evaluated here from its
// spec (height and signed distance, never through src/terrain), and a brute-force rest pose that
// scans the pitch down from the top of the window with that sampler and bisects to the first
// penetration.
#include "footing/pose.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "footing/model.hpp"
#include "pose/sweep_cache.hpp"
#include "pose/workspace.hpp"
#include "support/examples.hpp"
#include "support/scenarios.hpp"
#include "support/tolerances.hpp"

namespace footing {
namespace {

using test::describe_scenario;
using test::kAngleTol;
using test::kGeometryTol;
using test::kPenetrationTol;
using test::make_model;
using test::property_scale;
using test::random_scenario;
using test::RandomKind;
using test::RandomScenario;
using test::robot;

constexpr double kPi = std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double deg(double d) { return d * kPi / 180.0; }

// The brute force bisects to a penetration of this much: far above rounding (1e-17 m), far below
// the accuracy asked of the solver; its pitch lies below the exact one by this over the rate at
// which the contact sinks (≥ 1e-3 m/rad but for the rarest grazes), well inside kBrutePitchTol.
constexpr double kBruteTouch = 1e-13;
// Solver pitch against the brute force's.
constexpr double kBrutePitchTol = 1e-9;
// Pitch step of the brute-force scan and the nose-down probe of property (d).
constexpr double kScanStep = 1e-3;
constexpr double kProbe = 1e-6;

// ---------------------------------------------------------------------------------------------
// The terrain, evaluated here from its spec.

struct RefTerrain {
  std::function<double(double)> top;  // the surface above x (highest boundary point); −inf: none
  std::function<double(double)> solid;  // a point (x, y) is inside the solid iff y < solid(x)
  std::function<double(double)> slope;  // h′(x) where smooth
  // Signed distance to the boundary, + outside, − inside: exact for straight faces and arcs
  // (vertical faces included), (y − h)/sqrt(1 + h′²) on smooth graphs (exact to first order near
  // the curve, which is all the checks look at).
  std::function<double(const Vec2&)> sd;
  std::vector<Vec2> points;  // polyline only: the profile
  double feature = kInf;     // shortest feature (face, disc, wavelength), m: sampled 8 times
  bool steep = false;        // faces up to vertical: the vertical gap says nothing of distance
};

double segment_distance(const Vec2& a, const Vec2& b, const Vec2& p) {
  return distance(Segment{a, b}, p);
}

// Distance from p to the upper half of the circle (c, r) standing on y = 0.
double upper_arc_distance(const Vec2& c, double r, const Vec2& p) {
  const Vec2 v = p - c;
  if (v.y() >= 0 && v.norm() > 0) return std::abs(v.norm() - r);
  return std::min((p - Vec2(c.x() - r, 0)).norm(), (p - Vec2(c.x() + r, 0)).norm());
}

double poly_eval(const std::vector<Vec2>& p, double x, bool want_top) {
  if (x < p.front().x() || x > p.back().x()) return -kInf;
  // At a point's x several boundary points share the vertical: the top is the highest; a point
  // there is inside only below the lowest (between them it is on a vertical face, or on an end
  // wall, where the outside is void).
  double at_lo = kInf, at_hi = -kInf;
  bool on_point = false;
  for (const Vec2& v : p)
    if (v.x() == x) on_point = true, at_lo = std::min(at_lo, v.y()), at_hi = std::max(at_hi, v.y());
  if (on_point) {
    if (want_top) return at_hi;
    if (x == p.front().x() || x == p.back().x()) return -kInf;
    return at_lo;
  }
  const auto it =
      std::upper_bound(p.begin(), p.end(), x, [](double u, const Vec2& v) { return u < v.x(); });
  const Vec2 &b = *it, &a = *(it - 1);
  return a.y() + (b.y() - a.y()) * (x - a.x()) / (b.x() - a.x());
}

RefTerrain reference(const TerrainSpec& spec) {
  RefTerrain ref;
  if (std::holds_alternative<FlatSpec>(spec)) {
    ref.top = ref.solid = [](double) { return 0.0; };
    ref.slope = [](double) { return 0.0; };
  } else if (const auto* s = std::get_if<SlopeSpec>(&spec)) {
    const double m = std::tan(s->angle);
    ref.top = ref.solid = [m](double x) { return m * x; };
    ref.slope = [m](double) { return m; };
  } else if (const auto* z = std::get_if<ZigzagSpec>(&spec)) {
    const double r = z->half_base, T = 2 * r + z->gap, t = std::tan(z->angle);
    ref.top = ref.solid = [=](double x) {
      const double u = x - T * std::floor(x / T);
      return u <= r ? u * t : (u <= 2 * r ? (2 * r - u) * t : 0.0);
    };
    ref.slope = [=](double x) {
      const double u = x - T * std::floor(x / T);
      return u < r ? t : (u < 2 * r ? -t : 0.0);
    };
    ref.feature = r;
  } else if (const auto* f = std::get_if<ZigzagFourierSpec>(&spec)) {
    // The triangle t·(r − |x − r|) on [0, 2r] has, with ω = 2π/T and u = x − r,
    //   ∫ tri·cos(nωx) dx = cos(nωr)·2t∫_0^r (r − u)·cos(nωu) du = cos(nωr)·2t·(1 − cos nωr)/(nω)²
    // (the odd part integrates to zero), and the same with sin(nωr) for ∫ tri·sin(nωx); times
    // 2/T these are a_n and b_n; the mean is the area r²t over T.
    const double r = f->half_base, T = 2 * r + f->gap, t = std::tan(f->angle), w = 2 * kPi / T;
    std::vector<double> a(f->harmonics + 1), b(f->harmonics + 1);
    a[0] = r * r * t / T;
    for (int n = 1; n <= f->harmonics; ++n) {
      const double k = n * w, c = 2 / T * 2 * t * (1 - std::cos(k * r)) / (k * k);
      a[n] = c * std::cos(k * r);
      b[n] = c * std::sin(k * r);
    }
    const auto jet = [a, b, w](double x, int order) {
      // cos(nωx), sin(nωx) by Chebyshev's recurrence.
      const double c1 = std::cos(w * x), s1 = std::sin(w * x);
      double cp = 1, sp = 0, cc = c1, ss = s1, h = a[0], dh = 0;
      for (std::size_t n = 1; n < a.size(); ++n) {
        h += a[n] * cc + b[n] * ss;
        dh += w * static_cast<double>(n) * (b[n] * cc - a[n] * ss);
        const double c_next = 2 * c1 * cc - cp, s_next = 2 * c1 * ss - sp;
        cp = cc, sp = ss, cc = c_next, ss = s_next;
      }
      return order == 0 ? h : dh;
    };
    ref.top = ref.solid = [jet](double x) { return jet(x, 0); };
    ref.slope = [jet](double x) { return jet(x, 1); };
    ref.feature = T / f->harmonics;  // the shortest wavelength
  } else if (const auto* sn = std::get_if<SinusoidSpec>(&spec)) {
    const double A = sn->amplitude, w = 2 * kPi / sn->period, ph = sn->phase, B = sn->offset;
    ref.top = ref.solid = [=](double x) { return A * std::sin(w * x + ph) + B; };
    ref.slope = [=](double x) { return A * w * std::cos(w * x + ph); };
    ref.feature = sn->period;
  } else if (const auto* c = std::get_if<CylindersSpec>(&spec)) {
    std::function<double(double)> h, dh;
    if (c->discs.empty()) {
      const double r = c->radius, P = 2 * r + c->gap;
      h = [=](double x) {
        const double u = x - P * std::round(x / P);
        return std::abs(u) < r ? std::sqrt(r * r - u * u) : 0.0;
      };
      dh = [=](double x) {
        const double u = x - P * std::round(x / P);
        return std::abs(u) < r ? -u / std::sqrt(r * r - u * u) : 0.0;
      };
      ref.feature = r;
    } else {
      const std::vector<Disc> ds = c->discs;
      h = [ds](double x) {
        for (const Disc& d : ds)
          if (std::abs(x - d.centre) < d.radius)
            return std::sqrt(d.radius * d.radius - (x - d.centre) * (x - d.centre));
        return 0.0;
      };
      dh = [ds](double x) {
        for (const Disc& d : ds)
          if (std::abs(x - d.centre) < d.radius)
            return -(x - d.centre) /
                   std::sqrt(d.radius * d.radius - (x - d.centre) * (x - d.centre));
        return 0.0;
      };
      for (const Disc& d : ds) ref.feature = std::min(ref.feature, d.radius);
    }
    ref.top = ref.solid = h;
    ref.slope = dh;
  } else if (const auto* pl = std::get_if<PolylineSpec>(&spec)) {
    const std::vector<Vec2> p = pl->points;
    ref.points = p;
    ref.top = [p](double x) { return poly_eval(p, x, true); };
    ref.solid = [p](double x) { return poly_eval(p, x, false); };
    ref.slope = [p](double x) {
      const auto it = std::upper_bound(p.begin(), p.end(), x,
                                       [](double u, const Vec2& v) { return u < v.x(); });
      if (it == p.begin() || it == p.end()) return 0.0;
      const Vec2 &b = *it, &a = *(it - 1);
      return (b.y() - a.y()) / (b.x() - a.x());
    };
    for (std::size_t i = 1; i < p.size(); ++i)
      if (p[i].x() > p[i - 1].x()) ref.feature = std::min(ref.feature, p[i].x() - p[i - 1].x());
  }
  const auto solid = ref.solid;
  const auto slope = ref.slope;
  const auto sign_of = [solid](const Vec2& q) { return q.y() < solid(q.x()) ? -1.0 : 1.0; };
  ref.steep =
      std::holds_alternative<PolylineSpec>(spec) || std::holds_alternative<CylindersSpec>(spec);
  if (const auto* pl = std::get_if<PolylineSpec>(&spec)) {
    // The profile's segments and the end walls; only those within horizontal reach of the
    // vertical gap can be nearer than it.
    const std::vector<Vec2> p = pl->points;
    ref.sd = [p, solid, sign_of](const Vec2& q) {
      const double h = solid(q.x());
      const double reach = h == -kInf ? kInf : std::abs(q.y() - h);
      double d = std::min({reach, segment_distance({p.front().x(), -1e6}, p.front(), q),
                           segment_distance(p.back(), {p.back().x(), -1e6}, q)});
      for (std::size_t i = 0; i + 1 < p.size(); ++i)
        if (p[i + 1].x() >= q.x() - reach && p[i].x() <= q.x() + reach)
          d = std::min(d, segment_distance(p[i], p[i + 1], q));
      return sign_of(q) * d;
    };
  } else if (const auto* z = std::get_if<ZigzagSpec>(&spec)) {
    const double r = z->half_base, T = 2 * r + z->gap, H = r * std::tan(z->angle);
    ref.sd = [=](const Vec2& q) {
      const double g = q.y() - solid(q.x()), reach = std::abs(g);
      const long k0 = static_cast<long>(std::floor((q.x() - reach) / T)) - 1;
      const long k1 = static_cast<long>(std::floor((q.x() + reach) / T)) + 1;
      if (k1 - k0 > 8) return g;  // far above: faces are no steeper than tan θ, so not near zero
      double d = reach;
      for (long k = k0; k <= k1; ++k) {
        const double x0 = static_cast<double>(k) * T;
        d = std::min({d, segment_distance({x0, 0}, {x0 + r, H}, q),
                      segment_distance({x0 + r, H}, {x0 + 2 * r, 0}, q),
                      segment_distance({x0 + 2 * r, 0}, {x0 + T, 0}, q)});
      }
      return sign_of(q) * d;
    };
  } else if (const auto* c = std::get_if<CylindersSpec>(&spec)) {
    std::vector<Disc> ds = c->discs;
    const bool periodic = ds.empty();
    const double r = c->radius, P = 2 * r + c->gap;
    std::sort(ds.begin(), ds.end(),
              [](const Disc& a, const Disc& b) { return a.centre < b.centre; });
    ref.sd = [=](const Vec2& q) {
      const double g = q.y() - solid(q.x()), reach = std::abs(g);
      double d = reach;
      // Arcs, and the ground beside each (between neighbours, or out to infinity at the ends).
      const auto disc_and_ground = [&](const Disc& e, double ground_to) {
        d = std::min(d, upper_arc_distance({e.centre, 0}, e.radius, q));
        if (ground_to > e.centre + e.radius)
          d = std::min(d, segment_distance({e.centre + e.radius, 0}, {ground_to, 0}, q));
      };
      if (periodic) {
        const long k0 = static_cast<long>(std::floor((q.x() - reach - r) / P)) - 1;
        const long k1 = static_cast<long>(std::ceil((q.x() + reach + r) / P)) + 1;
        for (long k = std::max(k0, k1 - 64); k <= k1; ++k)
          disc_and_ground({static_cast<double>(k) * P, r}, static_cast<double>(k + 1) * P - r);
      } else {
        for (std::size_t i = 0; i < ds.size(); ++i)
          disc_and_ground(ds[i], i + 1 < ds.size() ? ds[i + 1].centre - ds[i + 1].radius : 1e6);
        d = std::min(d, segment_distance({-1e6, 0}, {ds.front().centre - ds.front().radius, 0}, q));
      }
      return sign_of(q) * d;
    };
  } else {
    ref.sd = [solid, slope](const Vec2& q) {
      const double m = slope(q.x());
      return (q.y() - solid(q.x())) / std::sqrt(1 + m * m);
    };
  }
  return ref;
}

// Distance from p to the terrain's boundary curve.
double off_terrain(const RefTerrain& ref, const Vec2& p) { return std::abs(ref.sd(p)); }

// The outward normal at a boundary point that is not a vertex: perpendicular to the polyline's
// segment through it (walking left to right the solid is on the right: the normal is the
// direction rotated counter-clockwise), or (−h′, 1)/norm on a graph.
std::optional<Vec2> ref_normal(const RefTerrain& ref, const Vec2& p) {
  if (ref.points.empty()) return Vec2(-ref.slope(p.x()), 1.0).normalized();
  const auto& q = ref.points;
  for (std::size_t i = 0; i + 1 < q.size(); ++i)
    if (distance(Segment{q[i], q[i + 1]}, p) < 1e-9) return perp((q[i + 1] - q[i]).normalized());
  return std::nullopt;
}

// ---------------------------------------------------------------------------------------------
// The robot, placed here from its spec (docs/model.md §1): x_b = (cos β, sin β), y_b = (−sin β, cos
// β); H1 = A + L1·y_b, H2 = H1 + Ls·x_b, B = H2 − L2·y_b, G = M + c_x·x_b + d·y_b, M = (H1 + H2)/2.

struct Placed {
  Vec2 A, H1, H2, B, G;
  std::array<Segment, 3> segments() const {
    return {Segment{A, H1}, Segment{H1, H2}, Segment{H2, B}};
  }
};

Placed place(const RobotSpec& r, const Vec2& p_A, double beta) {
  const Vec2 xb(std::cos(beta), std::sin(beta)), yb(-std::sin(beta), std::cos(beta));
  Placed p;
  p.A = p_A;
  p.H1 = p_A + r.leg_lengths[0] * yb;
  p.H2 = p.H1 + r.spine_length * xb;
  p.B = p.H2 - r.leg_lengths[1] * yb;
  p.G = 0.5 * (p.H1 + p.H2) + r.com_offset[0] * xb + r.com_offset[1] * yb;
  return p;
}

double link_length(const RobotSpec& r) {
  return std::hypot(r.spine_length, r.leg_lengths[1] - r.leg_lengths[0]);
}
double link_angle(const RobotSpec& r) {
  return std::atan2(-(r.leg_lengths[1] - r.leg_lengths[0]), r.spine_length);
}

// ---------------------------------------------------------------------------------------------
// The dense sampler: the least signed distance to the boundary along a segment (negative: that
// far inside the solid), sampled every `spacing` m and refined by golden section around every
// sampled local minimum, so penetrations narrower than the spacing (a tangency, a vertex grazing a
// side) are found too.

double golden_min(const std::function<double(double)>& g, double lo, double hi,
                  int iterations = 64) {
  const double k = 0.5 * (std::sqrt(5.0) - 1.0);
  double a = lo, b = hi, c = b - k * (b - a), d = a + k * (b - a);
  double gc = g(c), gd = g(d), best = std::min(gc, gd);
  for (int i = 0; i < iterations; ++i) {
    if (gc < gd)
      b = d, d = c, gd = gc, c = b - k * (b - a), gc = g(c);
    else
      a = c, c = d, gc = gd, d = a + k * (b - a), gd = g(d);
    best = std::min({best, gc, gd});
  }
  return best;
}

// The clearance the checks use: the signed distance where it can be near zero; on terrains of
// bounded slope, the vertical gap where that exceeds 1 mm (then the distance is far from zero).
double clear(const RefTerrain& ref, const Vec2& p) {
  if (ref.steep) return ref.sd(p);
  const double g = p.y() - ref.solid(p.x());
  return std::abs(g) > 1e-3 ? g : ref.sd(p);
}

// fast: the vertical gap alone (for the coarse scan); exact: `clear`. The cells at both ends are
// always refined: a penetration right beside an end (leg A entering a curved face at foot A, a
// leg's side crossing a peak next to its tip) leaves no sampled local minimum.
enum class Sampling { fast, exact };

double least_gap(const RefTerrain& ref, const Segment& s, double spacing, double u_from = 0.0,
                 Sampling mode = Sampling::exact) {
  const Vec2 e = s.b - s.a;
  const double len = e.norm();
  const auto g = [&](double u) {
    const Vec2 p = s.a + u * e;
    if (mode == Sampling::exact) return clear(ref, p);
    const double h = ref.solid(p.x());
    return h == -kInf ? kInf : p.y() - h;
  };
  const int iterations = mode == Sampling::exact ? 64 : 40;
  const int n = std::max(2, static_cast<int>(std::ceil(len * (1 - u_from) / spacing)));
  const auto u_at = [&](int i) { return u_from + (1 - u_from) * i / n; };
  double best = std::min({g(u_from), g(1.0), golden_min(g, u_at(0), u_at(1), iterations),
                          golden_min(g, u_at(n - 1), u_at(n), iterations)});
  // Every sampled local minimum is refined; where faces reach vertical, so is every cell with an
  // end within one cell's length of the terrain: a dip there can lie between a sample barely
  // clear and a rising one (a leg by a cusp between two discs). Elsewhere the gap's slope along a
  // segment is bounded and a dip shows as a sampled minimum.
  const double cell = ref.steep ? len * (1 - u_from) / n : -kInf;
  double g_prev = g(u_at(0)), g_cur = g(u_at(1));
  for (int i = 1; i < n; ++i) {
    const double g_next = g(u_at(i + 1));
    best = std::min(best, g_cur);
    if (g_cur < g_prev && g_cur <= g_next) {
      best = std::min(best, golden_min(g, u_at(i - 1), u_at(i + 1), iterations));
    }
    if (std::min(g_cur, g_next) < cell)
      best = std::min(best, golden_min(g, u_at(i), u_at(i + 1), iterations));
    g_prev = g_cur;
    g_cur = g_next;
  }
  return best;
}

double least_gap(const RefTerrain& ref, const Placed& p, double spacing,
                 Sampling mode = Sampling::exact) {
  double best = kInf;
  for (const Segment& s : p.segments())
    best = std::min(best, least_gap(ref, s, spacing, 0.0, mode));
  return best;
}

double spacing_for(const RefTerrain& ref, double wanted) {
  return std::min(wanted, ref.feature / 8);
}

// ---------------------------------------------------------------------------------------------
// The brute-force rest pose: scan the pitch down from the top of the window θ_A ± π/2 in steps of
// kScanStep until the robot is free, go on while it stays free, then bisect to the first
// penetration.

struct Brute {
  PoseStatus status = PoseStatus::no_pose;
  NoPoseReason reason = NoPoseReason::none;
  double pitch = 0;
};

Brute brute_rest(const RefTerrain& ref, const RobotSpec& r, const Vec2& p_A, double theta_A) {
  const double scan = spacing_for(ref, 2e-3), fine = spacing_for(ref, 1e-3);
  const auto free_at = [&](double beta, double spacing, Sampling mode) {
    return least_gap(ref, place(r, p_A, beta), spacing, mode) >= -kBruteTouch;
  };
  const double top = theta_A + kPi / 2, bottom = theta_A - kPi / 2;
  Brute out;
  double beta = top - kScanStep / 2;
  while (beta > bottom && !free_at(beta, scan, Sampling::fast)) beta -= kScanStep;
  if (beta <= bottom) {
    out.reason = NoPoseReason::body_inside;
    return out;
  }
  double lo = beta - kScanStep;
  while (lo > bottom && free_at(lo, scan, Sampling::fast)) beta = lo, lo -= kScanStep;
  if (lo <= bottom) {
    if (free_at(bottom + 1e-9, spacing_for(ref, 1e-4), Sampling::exact)) {
      out.reason = NoPoseReason::out_of_reach;
      return out;
    }
    lo = bottom + 1e-9;
  }
  double hi = beta;  // free; lo is not
  for (int i = 0; i < 60 && hi - lo > 1e-13; ++i) {
    const double mid = 0.5 * (lo + hi);
    (free_at(mid, fine, Sampling::exact) ? hi : lo) = mid;
  }
  out.status = PoseStatus::ok;
  out.pitch = hi;
  return out;
}

// ---------------------------------------------------------------------------------------------
// Scenarios

// ---------------------------------------------------------------------------------------------
// Checks every ok pose must pass, whatever produced it.

// (c) rigid consistency: the reported points are the robot placed at the reported pitch, and the
// pitch lies in the window around θ_A (given where foot A is not on a vertex).
void expect_consistent(const Pose& p, const RobotSpec& r, const std::string& what) {
  const Placed e = place(r, p.feet_W[0], p.pitch);
  EXPECT_LT((p.hips_W[0] - e.H1).norm(), 1e-12) << what;
  EXPECT_LT((p.hips_W[1] - e.H2).norm(), 1e-12) << what;
  EXPECT_LT((p.feet_W[1] - e.B).norm(), 1e-12) << what;
  EXPECT_LT((p.com_W - e.G).norm(), 1e-12) << what;
  EXPECT_NEAR((p.feet_W[1] - p.feet_W[0]).norm(), link_length(r), 1e-12) << what;
  EXPECT_LT((p.contacts[0].point_W - p.feet_W[0]).norm(), 1e-15) << what;
  EXPECT_EQ(p.contacts[0].feature, Feature::A_tip) << what;
  EXPECT_GT(p.pitch, p.window_lo) << what;
  EXPECT_LT(p.pitch, p.window_hi) << what;
  EXPECT_NEAR(p.window_hi - p.window_lo, kPi, 1e-12) << what;
}

// (a) never penetrates: the dense sampler at 1e-4 m finds no point deeper than kPenetrationTol.
// (b) both contact points lie on the terrain, and the second on the robot feature it names.
// (d) lowering the nose by kProbe penetrates.
void expect_rest_properties(const Pose& p, const RefTerrain& ref, const RobotSpec& r,
                            const std::string& what) {
  expect_consistent(p, r, what);
  const Placed at = place(r, p.feet_W[0], p.pitch);
  const double gap = least_gap(ref, at, spacing_for(ref, 1e-4));
  EXPECT_GE(gap, -kPenetrationTol) << "penetrates: " << what;

  EXPECT_LT(off_terrain(ref, p.contacts[0].point_W), kGeometryTol) << what;
  const Contact& c = p.contacts[1];
  EXPECT_LT(off_terrain(ref, c.point_W), kGeometryTol)
      << "second contact off the terrain: " << what;
  const auto segs = at.segments();
  switch (c.feature) {
    case Feature::B_tip:
      EXPECT_LT((c.point_W - at.B).norm(), kGeometryTol) << what;
      break;
    case Feature::B_leg:
      EXPECT_LT(distance(segs[2], c.point_W), kGeometryTol) << what;
      break;
    case Feature::A_leg:
      EXPECT_LT(distance(segs[0], c.point_W), kGeometryTol) << what;
      break;
    case Feature::spine:
      EXPECT_LT(distance(segs[1], c.point_W), kGeometryTol) << what;
      break;
    case Feature::A_tip:
      ADD_FAILURE() << "second contact is foot A: " << what;
      break;
  }
  // body_contact: the spine or leg A's side touches, as the sampler sees it. Leg A always nears
  // the terrain at foot A: a touch is looked for beyond its first micrometre, its absence beyond
  // its first 2 %.
  const double spine_gap = least_gap(ref, segs[1], spacing_for(ref, 1e-4));
  const double L1 = r.leg_lengths[0];
  const double touch_gap =
      std::min(spine_gap, least_gap(ref, segs[0], spacing_for(ref, 1e-4), 1e-6 / L1));
  const double body_gap =
      std::min(spine_gap, least_gap(ref, segs[0], spacing_for(ref, 1e-4), 0.02));
  // (Leg A tangent to a curved face at foot A itself is a side contact at the foot.)
  const bool leg_at_foot = c.feature == Feature::A_leg && (c.point_W - at.A).norm() < kGeometryTol;
  if (p.body_contact && !leg_at_foot) {
    EXPECT_LT(touch_gap, 1e-9) << "body_contact without a touching body: " << what;
  } else if (!p.body_contact) {
    EXPECT_GT(body_gap, 1e-10) << "the body touches but body_contact is false: " << what;
    EXPECT_TRUE(c.feature == Feature::B_tip || c.feature == Feature::B_leg) << what;
  }
  // Normals are unit and outward: a little way along the normal is outside the solid.
  for (const Contact& k : p.contacts) {
    EXPECT_NEAR(k.normal_W.norm(), 1.0, 1e-12) << what;
    EXPECT_NEAR(k.tangent_angle, std::atan2(-k.normal_W.x(), k.normal_W.y()), kAngleTol) << what;
    const Vec2 out = k.point_W + 1e-6 * k.normal_W;
    EXPECT_GE(ref.sd(out), -1e-12) << "normal points into the solid: " << what;
  }
  // On a smooth piece the normal is the terrain's own.
  if (!c.on_vertex && c.normal_count == 1) {
    if (const auto n = ref_normal(ref, c.point_W)) {
      EXPECT_LT((c.normal_W - *n).norm(), 1e-9) << "second contact's normal: " << what;
    }
  }

  // A side tangent to a curved face at foot A itself enters it only to second order, r·δ²/2:
  // probe farther there.
  const double delta = (c.point_W - at.A).norm() < kGeometryTol ? 1e-4 : kProbe;
  const double probe =
      least_gap(ref, place(r, p.feet_W[0], p.pitch - delta), spacing_for(ref, 1e-4));
  EXPECT_LT(probe, -kBruteTouch) << "lowering the nose by " << delta << " rad stays free: " << what;
}

// ---------------------------------------------------------------------------------------------
// Hand geometry helpers.

// Points where the circle (c, R) meets segment [p0, p1].
std::vector<Vec2> circle_segment(const Vec2& c, double R, const Vec2& p0, const Vec2& p1) {
  const Vec2 d = p1 - p0, w = p0 - c;
  const double a = d.squaredNorm(), b = 2 * d.dot(w), cc = w.squaredNorm() - R * R;
  const double disc = b * b - 4 * a * cc;
  std::vector<Vec2> out;
  if (disc < 0) return out;
  for (double sgn : {-1.0, 1.0}) {
    const double s = (-b + sgn * std::sqrt(disc)) / (2 * a);
    if (s >= 0 && s <= 1) out.push_back(p0 + s * d);
  }
  return out;
}

// Points where circles (c0, R0) and (c1, R1) meet.
std::vector<Vec2> circle_circle(const Vec2& c0, double R0, const Vec2& c1, double R1) {
  const double d = (c1 - c0).norm();
  const double a = (R0 * R0 - R1 * R1 + d * d) / (2 * d);
  const double h = std::sqrt(R0 * R0 - a * a);
  const Vec2 e = (c1 - c0) / d, m = c0 + a * e;
  return {m + h * perp(e), m - h * perp(e)};
}

// Of the candidate tip positions, the first the tip reaches when it sweeps clockwise about p_A
// from the top of the window: the largest angle of B − A below the start angle.
Vec2 first_in_sweep(const Vec2& p_A, const std::vector<Vec2>& hits, double start_angle) {
  double best = -kInf;
  Vec2 pick = Vec2::Zero();
  for (const Vec2& h : hits) {
    const double a = wrap_near(angle_of(h - p_A), start_angle - kPi);
    if (a > best) best = a, pick = h;
  }
  return pick;
}

// The pitch at which tip B is at p_B: the link's world angle is β + γ.
double pitch_for_tip(const RobotSpec& r, const Vec2& p_A, const Vec2& p_B) {
  return angle_of(p_B - p_A) - link_angle(r);
}

struct HandCase {
  TerrainSpec terrain;
  RobotSpec robot;
  double q;
};

// Solves, checks the properties every pose has, and compares with the brute force (θ_A given).
Pose solve_and_check(const HandCase& h, double theta_A, bool brute = true) {
  const Model m = make_model(h.terrain, h.robot);
  Workspace ws;
  const Pose p = rest_pose(m, ws, h.q);
  const std::string what = describe_scenario(h.terrain, h.robot, h.q);
  EXPECT_EQ(p.status, PoseStatus::ok) << describe(p) << " " << what;
  if (p.status != PoseStatus::ok) return p;
  const RefTerrain ref = reference(h.terrain);
  expect_rest_properties(p, ref, h.robot, what);
  EXPECT_NEAR(p.window_lo, theta_A - kPi / 2, kAngleTol) << what;
  EXPECT_NEAR(p.window_hi, theta_A + kPi / 2, kAngleTol) << what;
  if (brute) {
    const Brute b = brute_rest(ref, h.robot, p.feet_W[0], theta_A);
    EXPECT_EQ(b.status, PoseStatus::ok) << what;
    EXPECT_NEAR(p.pitch, b.pitch, kBrutePitchTol) << "brute force disagrees: " << what;
  }
  return p;
}

void expect_point(const Vec2& got, const Vec2& want, const std::string& what,
                  double tol = kGeometryTol) {
  EXPECT_LT((got - want).norm(), tol) << what << ": got (" << got.x() << ", " << got.y()
                                      << "), want (" << want.x() << ", " << want.y() << ")";
}

void expect_tip_rest(const Pose& p, const Vec2& want_B, const RobotSpec& r, const Vec2& n_B,
                     const std::string& what) {
  expect_point(p.feet_W[1], want_B, what + " tip B");
  expect_point(p.contacts[1].point_W, want_B, what + " contact B");
  EXPECT_EQ(p.contacts[1].feature, Feature::B_tip) << what;
  EXPECT_FALSE(p.body_contact) << what;
  EXPECT_NEAR(p.pitch, pitch_for_tip(r, p.feet_W[0], want_B), kAngleTol) << what;
  EXPECT_LT((p.contacts[1].normal_W - n_B).norm(), 1e-12) << what;
  EXPECT_NEAR(p.contacts[1].tangent_angle, angle_of(Vec2(n_B.y(), -n_B.x())), kAngleTol) << what;
}

Vec2 face_normal(double theta) { return {-std::sin(theta), std::cos(theta)}; }

// ---------------------------------------------------------------------------------------------
// Slope and flat ground (docs/model.md §7)

// On slope(θ) the link lies on the slope: B = A + L_AB·(cos θ, sin θ), β + γ = θ, both normals
// (−sin θ, cos θ).
TEST(RestPoseSlope, BothTipsOnTheSlopeAtTheLinkLength) {
  const double cases[][4] = {{20, 0.3, 0.1, 0.1},   {20, 0.3, 0.08, 0.14}, {-35, 0.3, 0.15, 0.05},
                             {55, 0.2, 0.05, 0.12}, {-60, 0.25, 0.1, 0.1}, {8, 0.4, 0.2, 0.03}};
  for (const auto& c : cases) {
    const double th = deg(c[0]);
    const RobotSpec r = robot(c[1], c[2], c[3], Vec2(0.01, 0.02));
    const double q = 0.1;
    const HandCase h{SlopeSpec{th}, r, q};
    const Pose p = solve_and_check(h, th);
    const Vec2 A(q, q * std::tan(th));
    const Vec2 B = A + link_length(r) * Vec2(std::cos(th), std::sin(th));
    const std::string what = "slope " + std::to_string(c[0]);
    expect_point(p.feet_W[0], A, what + " A");
    expect_tip_rest(p, B, r, face_normal(th), what);
    EXPECT_NEAR(p.pitch, th - link_angle(r), kAngleTol) << what;
    EXPECT_LT((p.contacts[0].normal_W - face_normal(th)).norm(), 1e-12) << what;
    EXPECT_NEAR(p.contacts[0].tangent_angle, th, kAngleTol) << what;
    EXPECT_EQ(p.contacts[0].normal_count, 1) << what;
    EXPECT_EQ(p.seed_case, SeedCase::none) << what;
  }
}

// Flat ground, L2 ≠ L1: tan β = (L2 − L1)/Ls, the tips L_AB apart (docs/model.md §7).
TEST(RestPoseFlat, UnequalLegsPitchTheSpine) {
  for (const auto& legs : {std::array<double, 2>{0.05, 0.2}, std::array<double, 2>{0.2, 0.05},
                           std::array<double, 2>{0.1, 0.1}}) {
    const RobotSpec r = robot(0.25, legs[0], legs[1]);
    const Pose p = solve_and_check({FlatSpec{}, r, -0.4}, 0.0);
    const double L = std::sqrt(0.25 * 0.25 + std::pow(legs[1] - legs[0], 2));
    EXPECT_NEAR(std::tan(p.pitch), (legs[1] - legs[0]) / 0.25, 1e-12);
    expect_tip_rest(p, Vec2(-0.4 + L, 0.0), r, Vec2::UnitY(), "flat");
  }
}

// On one line within the robot's reach the rest pose is decided in closed form; the same line
// drawn as a polyline with a collinear vertex inside the reach goes through the event walk. The
// two must agree on every pose, down to the contact and what touches.
TEST(RestPoseSlope, OneLineInClosedFormAgreesWithTheEventWalk) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const auto U = [&](double a, double b) { return a + (b - a) * u01(rng); };
  for (int i = 0; i < 300; ++i) {
    const double th = U(-1.3, 1.3), q = U(-0.3, 0.3);
    const RobotSpec r =
        robot(U(0.05, 0.4), U(0.02, 0.3), U(0.02, 0.3), Vec2(U(-0.05, 0.05), U(-0.05, 0.05)));
    const double reach = std::hypot(r.spine_length, std::max(r.leg_lengths[0], r.leg_lengths[1]));
    // The kink-free vertex sits within the reach, ahead of or behind foot A.
    const double xv = q + (u01(rng) < 0.5 ? -1 : 1) * U(0.1, 0.9) * reach * std::cos(th);
    const double k = std::tan(th);
    const Model line = make_model(SlopeSpec{th}, r);
    const Model drawn = make_model(PolylineSpec{{{-3, -3 * k}, {xv, xv * k}, {3, 3 * k}}}, r);
    Workspace ws;
    const Pose a = rest_pose(line, ws, q), b = rest_pose(drawn, ws, q);
    const std::string what = describe_scenario(SlopeSpec{th}, r, q);
    ASSERT_EQ(a.status, b.status) << what;
    ASSERT_EQ(a.status, PoseStatus::ok) << what;
    EXPECT_NEAR(a.pitch, b.pitch, kAngleTol) << what;
    EXPECT_EQ(a.contacts[1].feature, b.contacts[1].feature) << what;
    EXPECT_EQ(a.body_contact, b.body_contact) << what;
    expect_point(a.contacts[1].point_W, b.contacts[1].point_W, what + " contact");
    EXPECT_LT((a.contacts[1].normal_W - b.contacts[1].normal_W).norm(), 1e-12) << what;
  }
}

// ---------------------------------------------------------------------------------------------
// Zig-zag: the seed's five cases (its §1), each with the tips on faces known by hand. The tip lands
// where the circle of radius L_AB about A first meets the face it reaches, sweeping clockwise from
// the top of the window.

struct ZigzagCase {
  const char* name;
  ZigzagSpec z;
  RobotSpec r;
  double q;
  Vec2 face0, face1;  // the face foot B lands on
  SeedCase seed;
};

TEST(RestPoseZigzag, TheSeedsFiveCases) {
  const double t30 = std::tan(deg(30)), t20 = std::tan(deg(20));
  const std::vector<ZigzagCase> cases = {
      // Both tips on the rising face [0, 0.5] of a long triangle.
      {"same_face",
       {deg(30), 0.5, 0.1},
       robot(0.2, 0.1, 0.1),
       0.1,
       {0, 0},
       {0.5, 0.5 * t30},
       SeedCase::same_face},
      // Same, unequal legs.
      {"same_face unequal",
       {deg(30), 0.5, 0.1},
       robot(0.2, 0.08, 0.12),
       0.1,
       {0, 0},
       {0.5, 0.5 * t30},
       SeedCase::same_face},
      // A on the falling face of triangle 0, B on the rising face of triangle 1 (T = 0.22).
      {"valley",
       {deg(30), 0.1, 0.02},
       robot(0.15, 0.08, 0.08),
       0.14,
       {0.22, 0},
       {0.32, 0.1 * t30},
       SeedCase::valley},
      // A on the rising face, B on the falling face of the same triangle.
      {"ridge",
       {deg(20), 0.1, 0.05},
       robot(0.12, 0.1, 0.1),
       0.05,
       {0.1, 0.1 * t20},
       {0.2, 0},
       SeedCase::ridge},
      // A on a falling face, B in the gap after it.
      {"face_gap",
       {deg(30), 0.1, 0.2},
       robot(0.15, 0.08, 0.08),
       0.15,
       {0.2, 0},
       {0.4, 0},
       SeedCase::face_gap},
      // A in the gap, B on the next rising face.
      {"gap_face",
       {deg(30), 0.1, 0.2},
       robot(0.15, 0.08, 0.08),
       0.3,
       {0.4, 0},
       {0.5, 0.1 * t30},
       SeedCase::face_gap},
      // Both in one wide gap, equal and unequal legs.
      {"gap_gap",
       {deg(30), 0.1, 0.5},
       robot(0.15, 0.08, 0.08),
       0.25,
       {0.2, 0},
       {0.7, 0},
       SeedCase::gap_gap},
      {"gap_gap unequal",
       {deg(30), 0.1, 0.5},
       robot(0.15, 0.06, 0.1),
       0.25,
       {0.2, 0},
       {0.7, 0},
       SeedCase::gap_gap},
  };
  for (const ZigzagCase& c : cases) {
    const RefTerrain ref = reference(c.z);
    const Vec2 A(c.q, ref.top(c.q));
    const double theta_A = std::atan(ref.slope(c.q));
    const auto hits = circle_segment(A, link_length(c.r), c.face0, c.face1);
    ASSERT_FALSE(hits.empty()) << c.name;
    const Vec2 B = first_in_sweep(A, hits, theta_A + kPi / 2 + link_angle(c.r));
    const Pose p = solve_and_check({c.z, c.r, c.q}, theta_A);
    const double face = angle_of(c.face1 - c.face0);
    expect_tip_rest(p, B, c.r, face_normal(face), c.name);
    EXPECT_EQ(p.seed_case, c.seed) << c.name << ": got " << to_string(p.seed_case);
    EXPECT_NEAR(p.contacts[0].tangent_angle, theta_A, kAngleTol) << c.name;
    EXPECT_NEAR(p.contacts[1].tangent_angle, face, kAngleTol) << c.name;
  }
}

// ---------------------------------------------------------------------------------------------
// Cylinders: the seed's Case 1 (tip on a disc) and Case 2 (leg side tangent to a disc).

TEST(RestPoseCylinders, Case1TipOnTheNextDisc) {
  // A on disc 0 at 60°; B lands on disc 1 (centre 0.2): |B − c1| = r, |B − A| = L_AB.
  const double r = 0.05, gap = 0.1;
  for (const RobotSpec& rb :
       {robot(0.21, 0.1, 0.12), robot(0.2, 0.1, 0.1), robot(0.17, 0.12, 0.09)}) {
    const Vec2 A = r * Vec2(std::cos(deg(60)), std::sin(deg(60))), c1(2 * r + gap, 0.0);
    const double theta_A = deg(60) - kPi / 2;  // the tangent at angle φ on a disc is φ − 90°
    auto hits = circle_circle(A, link_length(rb), c1, r);
    std::erase_if(hits, [](const Vec2& v) { return v.y() < 0; });  // upper half only
    ASSERT_FALSE(hits.empty());
    const Vec2 B = first_in_sweep(A, hits, theta_A + kPi / 2 + link_angle(rb));
    const Pose p = solve_and_check({CylindersSpec{r, gap, {}}, rb, A.x()}, theta_A);
    expect_point(p.feet_W[0], A, "A on disc 0");
    expect_tip_rest(p, B, rb, (B - c1) / r, "case 1");
    EXPECT_NEAR((p.feet_W[1] - c1).norm(), r, kGeometryTol);
    EXPECT_NEAR((p.feet_W[1] - p.feet_W[0]).norm(), link_length(rb), kGeometryTol);
  }
}

TEST(RestPoseCylinders, Case2LegSideTangentToADisc) {
  // Foot A on flat ground at x = 0, one disc centred at c = 0.25. The disc touches leg B's rear
  // side when its centre is r behind the leg's line along the spine: x_b·(c − A) = Ls − r. With
  // r = Ls − c·cos 30° that happens at β = 30°; in body coordinates the touch is c·sin 30° = 0.125
  // below foot A's level, between the hip (L1 = 0.05 above) and the tip (L2 − L1 = 0.15 below), and
  // for β > 30° all of leg B is more than r ahead of the centre, so nothing touched before.
  // The tip stays above the ground: Ls·sin β − (L2 − L1)·cos β > 0.
  const double Ls = 0.3, L1 = 0.05, L2 = 0.2, c = 0.25, beta = deg(30);
  const double r = Ls - c * std::cos(beta);
  const RobotSpec rb = robot(Ls, L1, L2);
  const Pose p = solve_and_check({CylindersSpec{0.05, 0.1, {{c, r}}}, rb, 0.0}, 0.0);
  const Vec2 xb(std::cos(beta), std::sin(beta)), centre(c, 0.0);
  EXPECT_NEAR(p.pitch, beta, kAngleTol);
  ASSERT_EQ(p.contacts[1].feature, Feature::B_leg);
  EXPECT_FALSE(p.body_contact);
  const Vec2 P = p.contacts[1].point_W;
  expect_point(P, centre + r * xb, "touch point");
  // The distance from the disc's centre to the leg's line is r; the touch lies between H2 and B.
  const Vec2 H2 = p.hips_W[1], B = p.feet_W[1], leg = (B - H2).normalized();
  EXPECT_NEAR(std::abs(cross(leg, centre - H2)), r, kGeometryTol);
  const double along = (P - H2).dot(leg);
  EXPECT_GT(along, 0.0);
  EXPECT_LT(along, L2);
  EXPECT_GT(B.y(), 0.0) << "the tip hangs free";
  // The normal is the disc's outward normal there, the leg's normal towards the robot.
  EXPECT_LT((p.contacts[1].normal_W - xb).norm(), 1e-9);
}

// The rest-pose search visits only the pieces within each point's or segment's x extent over the
// pitch range it searches; these two poses rest on a disc at the edge of such an extent.

TEST(RestPoseCylinders, SpineOnADiscBetweenTheHips) {
  // Foot A on the steep right flank of a small disc; the long spine comes to rest on a big disc
  // whose top lies between the hips' x, beyond the x extent of either hip (and of tip B).
  const double q = 0.1836, c_A = 0.1748, r_A = 0.0095;
  const Vec2 big(0.3784, 0.0);
  const double r_big = 0.149;
  const RobotSpec rb = robot(0.451, 0.102, 0.153);
  const double theta_A = std::acos((q - c_A) / r_A) - kPi / 2;  // the tangent at angle φ is φ − 90°
  const Pose p = solve_and_check(
      {CylindersSpec{0.05, 0.1, {{-0.0374, 0.1059}, {c_A, r_A}, {big.x(), r_big}}}, rb, q},
      theta_A);
  ASSERT_EQ(p.status, PoseStatus::ok);
  EXPECT_EQ(p.contacts[1].feature, Feature::spine);
  EXPECT_TRUE(p.body_contact);
  // The spine's line passes r from the disc's centre, touching it between the hips.
  const Vec2 H1 = p.hips_W[0], H2 = p.hips_W[1], along = (H2 - H1).normalized();
  EXPECT_NEAR(std::abs(cross(along, big - H1)), r_big, kGeometryTol);
  const double s = (p.contacts[1].point_W - H1).dot(along);
  EXPECT_GT(s, 0.0);
  EXPECT_LT(s, (H2 - H1).norm());
  EXPECT_NEAR((p.contacts[1].point_W - big).norm(), r_big, kGeometryTol);
}

TEST(RestPoseCylinders, HipBehindThePivotOfARobotTurnedOver) {
  // Legs far longer than the spine, foot A on a disc's rising flank: the window reaches past a
  // quarter turn, and the robot turns over backwards until hip B, having passed straight behind
  // the pivot, rests on the big disc there (a small one lies between, below it; with it, enough
  // pieces are within reach for the search to narrow them by x).
  const double q = -0.5292, c_A = -0.4484, r_A = 0.126;
  const Vec2 behind(-0.8236, 0.0);
  const double r_behind = 0.149;
  const RobotSpec rb = robot(0.037, 0.158, 0.157);
  const double theta_A = std::acos((q - c_A) / r_A) - kPi / 2;
  const Pose p = solve_and_check(
      {CylindersSpec{0.05, 0.1, {{behind.x(), r_behind}, {-0.6089, 0.025}, {c_A, r_A}}}, rb, q},
      theta_A);
  ASSERT_EQ(p.status, PoseStatus::ok);
  EXPECT_GT(p.pitch, kPi / 2) << "turned over";
  EXPECT_EQ(p.contacts[1].feature, Feature::spine);
  expect_point(p.contacts[1].point_W, p.hips_W[1], "at hip B");
  EXPECT_NEAR((p.hips_W[1] - behind).norm(), r_behind, kGeometryTol);
  EXPECT_LT(p.hips_W[1].x(), p.feet_W[0].x() - 0.1) << "behind the pivot";
}

// ---------------------------------------------------------------------------------------------
// A foot in a concave corner: two normals.

TEST(RestPoseCorner, FootAInAZigzagValleyVertex) {
  // No gap: the V corner at x = 2r between the falling face (normal (sin θ, cos θ)) and the next
  // rising face (normal (−sin θ, cos θ)); θ_A is their mean, 0. Leg A is free for β ∈ [θ − 90°,
  // 90° − θ]; lowering from there B lands on the rising face: B = A + L_AB·(cos θ, sin θ).
  const double th = deg(30), r = 0.1;
  const RobotSpec rb = robot(0.08, 0.1, 0.1);
  const Pose p = solve_and_check({ZigzagSpec{th, r, 0.0}, rb, 2 * r}, 0.0);
  const Vec2 A(2 * r, 0.0);
  expect_point(p.feet_W[0], A, "A at the valley");
  expect_tip_rest(p, A + 0.08 * Vec2(std::cos(th), std::sin(th)), rb, face_normal(th),
                  "valley vertex");
  const Contact& a = p.contacts[0];
  EXPECT_TRUE(a.on_vertex);
  ASSERT_EQ(a.normal_count, 2);
  expect_point(a.normals_W[0], Vec2(std::sin(th), std::cos(th)), "left face normal", 1e-12);
  expect_point(a.normals_W[1], Vec2(-std::sin(th), std::cos(th)), "right face normal", 1e-12);
  expect_point(a.normal_W, Vec2::UnitY(), "mean normal", 1e-12);
  EXPECT_NEAR(a.tangent_angle, 0.0, kAngleTol);
  EXPECT_EQ(p.seed_case, SeedCase::none) << "a tip on a vertex has no seed case";
}

TEST(RestPoseCorner, FootAInAZigzagGapCorner) {
  // The corner where the falling face meets the gap (θ_A = −θ/2); B lands in the gap.
  const double th = deg(30), r = 0.1;
  const RobotSpec rb = robot(0.15, 0.08, 0.08);
  const Pose p = solve_and_check({ZigzagSpec{th, r, 0.3}, rb, 2 * r}, -th / 2);
  expect_tip_rest(p, Vec2(2 * r + 0.15, 0.0), rb, Vec2::UnitY(), "gap corner");
  ASSERT_EQ(p.contacts[0].normal_count, 2);
  expect_point(p.contacts[0].normals_W[0], Vec2(std::sin(th), std::cos(th)), "falling face", 1e-12);
  expect_point(p.contacts[0].normals_W[1], Vec2::UnitY(), "gap", 1e-12);
}

TEST(RestPoseCorner, FootAWhereADiscMeetsTheGroundIsHeldAtOnePitch) {
  // Foot A in the corner right of disc 0 (x = r): the disc's tangent there is vertical, so leg A
  // enters the disc at any β > 0 (points at s < 2r·sin β along it are inside), while at β < 0 foot
  // B (equal legs, on the ground at β = 0) is below the ground. The free set near the top is the
  // single pitch β = 0 (docs/model.md §3). Leg A, vertical, touches the disc at its own tip only
  // (the disc curves away from its tangent): no body contact.
  const double r = 0.05, gap = 0.3;
  const RobotSpec rb = robot(0.2, 0.1, 0.1);
  const Pose p = solve_and_check({CylindersSpec{r, gap, {}}, rb, r}, -kPi / 4, /*brute=*/false);
  ASSERT_EQ(p.status, PoseStatus::ok);
  EXPECT_NEAR(p.pitch, 0.0, kAngleTol);
  expect_tip_rest(p, Vec2(r + 0.2, 0.0), rb, Vec2::UnitY(), "disc corner");
  const Contact& a = p.contacts[0];
  EXPECT_TRUE(a.on_vertex);
  ASSERT_EQ(a.normal_count, 2);
  expect_point(a.normals_W[0], Vec2::UnitX(), "disc normal at its foot", 1e-12);
  expect_point(a.normals_W[1], Vec2::UnitY(), "ground normal", 1e-12);
  EXPECT_NEAR(a.tangent_angle, -kPi / 4, kAngleTol);
  // A single free pitch: at β = δ leg A's line passes r·cos δ from the disc's centre, so it is
  // r·(1 − cos δ) ≈ r·δ²/2 inside; at β = −δ tip B is L_AB·sin δ below the ground.
  const RefTerrain ref = reference(CylindersSpec{r, gap, {}});
  const double d = 1e-4;
  EXPECT_LT(least_gap(ref, place(rb, p.feet_W[0], d), 1e-4), -r * d * d / 4);
  EXPECT_LT(least_gap(ref, place(rb, p.feet_W[0], -d), 1e-4), -0.2 * d / 2);
}

TEST(RestPoseCorner, LegATangentToADiscAtItsFootHoldsTheNose) {
  // Foot A in the corner left of disc 0 (x = −r): leg A is free while it leans back, β ≥ 0, and at
  // β = 0 it is tangent to the disc at the foot; with L2 < L1 tip B is then still above the ground
  // and the spine above the disc, so β* = 0 with nothing but leg A holding the nose: reported as
  // leg A's side at the foot, normal from the disc into the leg (−x). (No brute force: at β = −δ
  // the leg enters the disc within r·δ²/2 of the corner's x, below double resolution for
  // δ < 1e-8.)
  const double r = 0.05, gap = 0.3;
  const RobotSpec rb = robot(0.2, 0.1, 0.08);
  const Pose p = solve_and_check({CylindersSpec{r, gap, {}}, rb, -r}, kPi / 4, /*brute=*/false);
  const RefTerrain ref = reference(CylindersSpec{r, gap, {}});
  const double d = 1e-4;  // leg A then r·(1 − cos δ) inside the disc
  EXPECT_LT(least_gap(ref, place(rb, p.feet_W[0], -d), 1e-4), -r * d * d / 4);
  EXPECT_GE(least_gap(ref, place(rb, p.feet_W[0], 1e-3), 1e-4), 0.0);
  EXPECT_NEAR(p.pitch, 0.0, kAngleTol);
  EXPECT_EQ(p.contacts[1].feature, Feature::A_leg);
  EXPECT_TRUE(p.body_contact);
  expect_point(p.contacts[1].point_W, Vec2(-r, 0), "at the foot");
  expect_point(p.contacts[1].normal_W, -Vec2::UnitX(), "leg normal", 1e-12);
  EXPECT_GT(p.feet_W[1].y(), 0.01);
}

TEST(RestPoseCorner, TipBComesToRestInAStepsBottomCorner) {
  // A at (0, −0.1) in a pit; the corner where the ground meets a riser at (0.3, 0), L_AB = |corner
  // − A|: sweeping clockwise the tip comes down and to the right, across both faces, into the
  // corner itself, and rests there with both normals. Nothing else is within reach: the pit's
  // edge (0.05, 0) is 0.112 from A, nearer than the spine (≥ L1) and only reachable by leg A at
  // β = −26.6°; the riser's top (0.3, 0.2) is farther than any robot point.
  const Vec2 A(0, -0.1), corner(0.3, 0);
  const RobotSpec rb = robot((corner - A).norm(), 0.15, 0.15);
  const PolylineSpec pit{{{-1, -0.1}, {0.05, -0.1}, {0.05, 0}, {0.3, 0}, {0.3, 0.2}, {1, 0.2}}};
  const Pose p = solve_and_check({pit, rb, 0.0}, 0.0);
  EXPECT_NEAR(p.pitch, std::atan2(0.1, 0.3), kAngleTol);
  expect_point(p.feet_W[1], corner, "B in the corner");
  EXPECT_FALSE(p.body_contact);
  const Contact& b = p.contacts[1];
  EXPECT_EQ(b.feature, Feature::B_tip);
  EXPECT_TRUE(b.on_vertex);
  ASSERT_EQ(b.normal_count, 2);
  expect_point(b.normals_W[0], Vec2::UnitY(), "ground", 1e-12);
  expect_point(b.normals_W[1], -Vec2::UnitX(), "riser", 1e-12);
  expect_point(b.normal_W, Vec2(-1, 1).normalized(), "mean", 1e-12);
}

TEST(RestPoseCorner, TipBOnAZigzagPeak) {
  // L_AB is the distance from A (in a gap) to the next peak: the tip comes down on the peak
  // itself (the rising face lies inside the circle, the falling face outside).
  const double th = deg(30), r = 0.1, q = -0.1;
  const Vec2 A(q, 0.0), peak(r, r * std::tan(th));
  const RobotSpec rb = robot((peak - A).norm(), 0.1, 0.1);
  const Pose p = solve_and_check({ZigzagSpec{th, r, 0.2}, rb, q}, 0.0);
  expect_point(p.feet_W[1], peak, "B on the peak");
  const Contact& b = p.contacts[1];
  EXPECT_EQ(b.feature, Feature::B_tip);
  EXPECT_TRUE(b.on_vertex);
  ASSERT_EQ(b.normal_count, 2);
  expect_point(b.normals_W[0], face_normal(th), "rising", 1e-12);
  expect_point(b.normals_W[1], face_normal(-th), "falling", 1e-12);
  EXPECT_EQ(p.seed_case, SeedCase::none);
}

// ---------------------------------------------------------------------------------------------
// No pose, for each reason.

TEST(RestPoseNoPose, OutsideAPolyline) {
  const Model m = make_model(PolylineSpec{{{-1, 0}, {1, 0}}}, robot(0.2, 0.1, 0.1));
  Workspace ws;
  for (double q : {-1.2, 1.0000001, 3.0, std::numeric_limits<double>::quiet_NaN()}) {
    const Pose p = rest_pose(m, ws, q);
    EXPECT_EQ(p.status, PoseStatus::no_pose) << q;
    EXPECT_EQ(p.reason, NoPoseReason::outside_terrain) << q;
    EXPECT_FALSE(describe(p).empty());
  }
}

TEST(RestPoseNoPose, NothingWithinReachAtACliffEdge) {
  // A mesa ending at x = 0. Foot A at q = −0.02 (window (−90°, 90°)): leg A points up at every
  // pitch; the spine dips below y = 0 only at x ≥ q + L1/|sin β| > 0 (L1 > |q|), and leg B, from
  // H2, stays at x ≥ q + (L1 − L2)·|sin β| + Ls·cos β > 0 when L1 ≥ L2 + |q|: the whole robot is
  // over the void whenever it is below the mesa's top. Foot A on the edge itself (window
  // (−135°, 45°)): the same holds at the window's bottom when L1 ≥ Ls + L2.
  const PolylineSpec mesa{{{-1, 0}, {0, 0}}};
  const struct {
    RobotSpec r;
    double q;
    double theta_A;
  } cases[] = {{robot(0.2, 0.15, 0.1), -0.02, 0.0}, {robot(0.2, 0.35, 0.1), 0.0, -kPi / 4}};
  for (const auto& c : cases) {
    const Model m = make_model(mesa, c.r);
    Workspace ws;
    const Pose p = rest_pose(m, ws, c.q);
    EXPECT_EQ(p.status, PoseStatus::no_pose) << c.q;
    EXPECT_EQ(p.reason, NoPoseReason::out_of_reach) << c.q << ": " << describe(p);
    const Brute b = brute_rest(reference(mesa), c.r, Vec2(c.q, 0), c.theta_A);
    EXPECT_EQ(b.reason, NoPoseReason::out_of_reach) << "the brute force finds something to rest on";
  }
}

TEST(RestPoseNoPose, BodyInsideAtEveryPitch) {
  // Foot A at the bottom of a well 0.02 wide and 0.5 deep: leg A (0.1) leaves the well unless
  // |β| < asin(0.01/0.1), and then the spine (0.2) crosses a wall.
  const PolylineSpec well{{{-1, 0}, {-0.01, 0}, {-0.01, -0.5}, {0.01, -0.5}, {0.01, 0}, {1, 0}}};
  const RobotSpec rb = robot(0.2, 0.1, 0.1);
  const Model m = make_model(well, rb);
  Workspace ws;
  const Pose p = rest_pose(m, ws, 0.0);
  EXPECT_EQ(p.status, PoseStatus::no_pose);
  EXPECT_EQ(p.reason, NoPoseReason::body_inside) << describe(p);
  const Brute b = brute_rest(reference(well), rb, Vec2(0, -0.5), 0.0);
  EXPECT_EQ(b.reason, NoPoseReason::body_inside);
}

TEST(RestPoseNoPose, BodyInsideThroughEveryEventOfTheWalk) {
  // Foot A in the corner where a disc meets the ground on its right, leg A (0.08) shorter than the
  // disc's diameter: leaning back, leg A or the spine is in the disc; leaning forward, tip B or
  // leg B is in the ground or the next disc. The walk tests its way past every event down to the
  // window's bottom; the brute force agrees that no pitch is free.
  const CylindersSpec discs{0.05, 0.05, {}};
  const RobotSpec rb = robot(0.3, 0.08, 0.12);
  const Model m = make_model(discs, rb);
  Workspace ws;
  for (const double q : {-0.1, 0.05, 0.2}) {
    const Pose p = rest_pose(m, ws, q);
    EXPECT_EQ(p.status, PoseStatus::no_pose) << q;
    EXPECT_EQ(p.reason, NoPoseReason::body_inside) << q << ": " << describe(p);
    const Brute b = brute_rest(reference(discs), rb, Vec2(q, 0), 0.5 * (p.window_lo + p.window_hi));
    EXPECT_EQ(b.reason, NoPoseReason::body_inside) << q;
  }
}

// The words the outputs print for each reason (docs/cli.md, stand's no_pose_reason), declared
// with the reasons themselves in footing/pose.hpp.
TEST(RestPoseNoPose, EachReasonHasItsWord) {
  EXPECT_EQ(to_string(NoPoseReason::none), "");
  EXPECT_EQ(to_string(NoPoseReason::outside_terrain), "outside_terrain");
  EXPECT_EQ(to_string(NoPoseReason::body_inside), "body_inside");
  EXPECT_EQ(to_string(NoPoseReason::out_of_reach), "out_of_reach");
}

// ---------------------------------------------------------------------------------------------
// The body touches (the seed's Assumption 0.1 broken): flagged.

TEST(RestPoseBody, SpineRestsOnAZigzagPeak) {
  // Short legs (0.03), feet far apart: the spine comes down on the peak w = (0.05, r·tan 60°) ahead
  // of A = (−0.1, 0). The spine's line is at L1 from A: |w − A|·sin(α − β) = L1.
  const double th = deg(60), r = 0.05, q = -0.1, L1 = 0.03;
  const RobotSpec rb = robot(0.3, L1, 0.03);
  const Vec2 A(q, 0), peak(r, r * std::tan(th)), w = peak - A;
  const double beta = angle_of(w) - std::asin(L1 / w.norm());
  const Pose p = solve_and_check({ZigzagSpec{th, r, 0.2}, rb, q}, 0.0);
  EXPECT_NEAR(p.pitch, beta, kAngleTol);
  EXPECT_EQ(p.contacts[1].feature, Feature::spine);
  EXPECT_TRUE(p.body_contact);
  expect_point(p.contacts[1].point_W, peak, "on the peak");
  expect_point(p.contacts[1].normal_W, Vec2(-std::sin(beta), std::cos(beta)), "spine normal",
               1e-12);
  EXPECT_EQ(p.seed_case, SeedCase::none);
}

TEST(RestPoseBody, LegASideOnASpike) {
  // A spike (0, 0)–(0.01, 0.03)–(0.03, −0.3) just ahead of A = (−0.01, 0): as the nose goes down
  // leg A tilts forward onto the apex, at β = atan2(0.03, 0.02) − 90°, while B is still high above
  // the low ground.
  const PolylineSpec spike{{{-1, 0}, {0, 0}, {0.01, 0.03}, {0.03, -0.3}, {1, -0.3}}};
  const RobotSpec rb = robot(0.2, 0.1, 0.1);
  const Pose p = solve_and_check({spike, rb, -0.01}, 0.0);
  const double psi = std::atan2(0.03, 0.02);
  EXPECT_NEAR(p.pitch, psi - kPi / 2, kAngleTol);
  EXPECT_EQ(p.contacts[1].feature, Feature::A_leg);
  EXPECT_TRUE(p.body_contact);
  expect_point(p.contacts[1].point_W, Vec2(0.01, 0.03), "apex");
  // The leg's normal, from the spike into the leg: up and back.
  expect_point(p.contacts[1].normal_W, Vec2(-std::sin(psi), std::cos(psi)), "leg normal", 1e-12);
}

// ---------------------------------------------------------------------------------------------
// Polyline steps and stairs.

TEST(RestPoseSteps, TipOnTheStepsTop) {
  // Step 0.05 at x = 0.2, A at 0, L_AB = 0.3: B = (sqrt(0.3² − 0.05²), 0.05), beyond the edge.
  const RobotSpec rb = robot(0.3, 0.1, 0.1);
  const Pose p = solve_and_check({PolylineSpec{}, rb, 0.0}, 0.0);
  expect_tip_rest(p, Vec2(std::sqrt(0.09 - 0.0025), 0.05), rb, Vec2::UnitY(), "step top");
}

TEST(RestPoseSteps, TipAgainstARiser) {
  // A riser too high to step on: the tip meets x = 0.2 at y = sqrt(0.3² − 0.2²) < 0.3, normal −x.
  const RobotSpec rb = robot(0.3, 0.1, 0.1);
  const Pose p =
      solve_and_check({PolylineSpec{{{-1, 0}, {0.2, 0}, {0.2, 0.3}, {1, 0.3}}}, rb, 0.0}, 0.0);
  expect_tip_rest(p, Vec2(0.2, std::sqrt(0.09 - 0.04)), rb, -Vec2::UnitX(), "riser");
  EXPECT_NEAR(p.contacts[1].tangent_angle, kPi / 2, kAngleTol);
}

TEST(RestPoseSteps, TipBelowAStepDown) {
  const RobotSpec rb = robot(0.3, 0.1, 0.1);
  const Pose p =
      solve_and_check({PolylineSpec{{{-1, 0.05}, {0.1, 0.05}, {0.1, 0}, {1, 0}}}, rb, 0.0}, 0.0);
  expect_tip_rest(p, Vec2(std::sqrt(0.09 - 0.0025), 0.0), rb, Vec2::UnitY(), "step down");
  EXPECT_NEAR(p.pitch, -std::asin(0.05 / 0.3), kAngleTol);
}

TEST(RestPoseSteps, SpineOnAStepsEdge) {
  // Legs of 0.03 and a deep drop 0.1 ahead: the spine's line, L1 from A, rests on the edge:
  // 0.1·sin(−β) = L1.
  const RobotSpec rb = robot(0.3, 0.03, 0.03);
  const Pose p =
      solve_and_check({PolylineSpec{{{-1, 0}, {0.1, 0}, {0.1, -0.5}, {1, -0.5}}}, rb, 0.0}, 0.0);
  const double beta = -std::asin(0.03 / 0.1);
  EXPECT_NEAR(p.pitch, beta, kAngleTol);
  EXPECT_EQ(p.contacts[1].feature, Feature::spine);
  EXPECT_TRUE(p.body_contact);
  expect_point(p.contacts[1].point_W, Vec2(0.1, 0), "edge");
  expect_point(p.contacts[1].normal_W, Vec2(-std::sin(beta), std::cos(beta)), "spine normal",
               1e-12);
}

TEST(RestPoseSteps, Stairs) {
  // Rise 0.05, run 0.1. From A = (−0.05, 0) the circle of radius 0.3 meets the third tread
  // (y = 0.15) at x = −0.05 + sqrt(0.3² − 0.15²) = 0.2098 > 0.2, i.e. on it, at 30°; the lower
  // corners are nearer to A than any point of leg B, and the spine passes them higher up.
  const PolylineSpec stairs{
      {{-1, 0}, {0, 0}, {0, 0.05}, {0.1, 0.05}, {0.1, 0.1}, {0.2, 0.1}, {0.2, 0.15}, {1, 0.15}}};
  const RobotSpec rb = robot(0.3, 0.1, 0.1);
  const Pose p = solve_and_check({stairs, rb, -0.05}, 0.0);
  expect_tip_rest(p, Vec2(-0.05 + std::sqrt(0.09 - 0.0225), 0.15), rb, Vec2::UnitY(), "stairs");
  EXPECT_NEAR(p.pitch, deg(30), kAngleTol);
  // Down the same stairs from A = (−0.05, 0.15) on the top tread: the circle meets no tread or
  // riser above the bottom, and the bottom at x = −0.05 + sqrt(0.3² − 0.15²) = 0.2098 > 0.2.
  // The convex corners stay between the link and the spine, where the robot has no part.
  const Pose d = solve_and_check({PolylineSpec{{{-1, 0.15},
                                                {0, 0.15},
                                                {0, 0.1},
                                                {0.1, 0.1},
                                                {0.1, 0.05},
                                                {0.2, 0.05},
                                                {0.2, 0},
                                                {1, 0}}},
                                  rb, -0.05},
                                 0.0);
  expect_tip_rest(d, Vec2(-0.05 + std::sqrt(0.09 - 0.0225), 0.0), rb, Vec2::UnitY(),
                  "down the stairs");
  EXPECT_NEAR(d.pitch, -deg(30), kAngleTol);
}

// ---------------------------------------------------------------------------------------------
// Mirror symmetry. A robot with equal legs and its CoM on the spine's middle is symmetric about
// its body y-axis; on a terrain symmetric about x = x_v, with A and B placed symmetrically, the
// pose is symmetric: level spine, tips at equal heights, G on the axis, mirrored normals.
// (The robot facing −x is not modelled, so the mirror image of a general pose is a different
// robot's pose; that case is tested below with the brute force.)

void expect_symmetric(const Pose& p, double x_v, const std::string& what) {
  EXPECT_NEAR(p.pitch, 0.0, kAngleTol) << what;
  EXPECT_NEAR(p.feet_W[0].x() + p.feet_W[1].x(), 2 * x_v, kGeometryTol) << what;
  EXPECT_NEAR(p.feet_W[0].y(), p.feet_W[1].y(), kGeometryTol) << what;
  EXPECT_NEAR(p.hips_W[0].x() + p.hips_W[1].x(), 2 * x_v, kGeometryTol) << what;
  EXPECT_NEAR(p.hips_W[0].y(), p.hips_W[1].y(), kGeometryTol) << what;
  EXPECT_NEAR(p.com_W.x(), x_v, kGeometryTol) << what;
  const Vec2 na = p.contacts[0].normal_W, nb = p.contacts[1].normal_W;
  EXPECT_NEAR(na.x(), -nb.x(), 1e-12) << what;
  EXPECT_NEAR(na.y(), nb.y(), 1e-12) << what;
  EXPECT_NEAR(p.contacts[0].tangent_angle, -p.contacts[1].tangent_angle, kAngleTol) << what;
}

TEST(RestPoseMirror, SymmetricVValley) {
  const double th = deg(30), r = 0.1, x_v = 2 * r;
  const RobotSpec rb = robot(0.12, 0.07, 0.07, Vec2(0.0, 0.01));
  const Pose p = solve_and_check({ZigzagSpec{th, r, 0.0}, rb, x_v - 0.06}, -th);
  expect_symmetric(p, x_v, "V valley");
  EXPECT_EQ(p.seed_case, SeedCase::valley);
}

TEST(RestPoseMirror, SinusoidTrough) {
  // Trough of 0.03·sin(2πx/0.5) at x = 0.375; the chord of length 0.2 centred on it.
  const SinusoidSpec s{0.03, 0.5, 0.0, 0.0};
  const double x_t = 0.375;
  const RobotSpec rb = robot(0.2, 0.08, 0.08);
  const RefTerrain ref = reference(s);
  const Pose p = solve_and_check({s, rb, x_t - 0.1}, std::atan(ref.slope(x_t - 0.1)));
  expect_symmetric(p, x_t, "sinusoid trough");
}

TEST(RestPoseMirror, CylinderGap) {
  // A on disc 0 at 45°, B at its mirror image on disc 1 about the gap's middle x = 0.1:
  // L_AB = 0.2 − 2r·cos 45°.
  const double r = 0.05, gap = 0.1;
  const double L = 2 * r + gap - 2 * r * std::cos(deg(45));
  const RobotSpec rb = robot(L, 0.06, 0.06);
  const Pose p = solve_and_check({CylindersSpec{r, gap, {}}, rb, r * std::cos(deg(45))}, -deg(45));
  expect_symmetric(p, r + gap / 2, "cylinder gap");
}

// ---------------------------------------------------------------------------------------------
// Scenarios the property tests once failed on, kept with the brute force as the expectation: leg A
// tangent to a smooth terrain a millimetre or two from foot A, which stands near an inflection.

TEST(RestPoseRegression, LegATangentNearThePivotOnAFourierZigzag) {
  const HandCase h{
      ZigzagFourierSpec{0.94471600121928978, 0.17392221983109785, 0.20316931489539042, 12},
      robot(0.29688160884413295, 0.18102801581092362, 0.06778728931380075,
            Vec2(-0.023017638388670256, 0.041110686094531432)),
      -0.39959853393401573};
  const RefTerrain ref = reference(h.terrain);
  const Pose p = solve_and_check(h, std::atan(ref.slope(h.q)));
  EXPECT_EQ(p.contacts[1].feature, Feature::A_leg);
  EXPECT_TRUE(p.body_contact);
  EXPECT_LT((p.contacts[1].point_W - p.feet_W[0]).norm(), 5e-3);
}

TEST(RestPoseRegression, LegATangentNearThePivotOnASinusoid) {
  const HandCase h{SinusoidSpec{0.052616358118957367, 0.28160369778919475, 2.9226858804924944,
                                -0.09080305357982274},
                   robot(0.12065749038878752, 0.18671977412991866, 0.037322889087091499,
                         Vec2(-0.049843780525209283, 0.045127199193817705)),
                   0.43141100338234972};
  const RefTerrain ref = reference(h.terrain);
  const Pose p = solve_and_check(h, std::atan(ref.slope(h.q)));
  EXPECT_EQ(p.contacts[1].feature, Feature::A_leg);
  EXPECT_TRUE(p.body_contact);
  EXPECT_LT((p.contacts[1].point_W - p.feet_W[0]).norm(), 5e-3);
}

// ---------------------------------------------------------------------------------------------
// Accuracy to rounding: tip B's contact on the seed's sinusoid against the contact equation solved
// here in extended precision (long double, 64-bit significand), by Newton's method from the
// solver's pitch. The pitch is a few units in the last place of 1 rad from it.

// The pose on a shared workspace, against a fresh one's, bit for bit.
void expect_as_fresh(const Model& m, Workspace& shared, double q, int& poses) {
  Workspace fresh;
  const Pose want = rest_pose(m, fresh, q), got = rest_pose(m, shared, q);
  ASSERT_EQ(got.status, want.status) << "q = " << q;
  const auto &got_vertices = WorkspaceAccess::of(shared).vertices,
             &want_vertices = WorkspaceAccess::of(fresh).vertices;
  ASSERT_EQ(got_vertices.size(), want_vertices.size()) << "q = " << q;
  for (std::size_t v = 0; v < want_vertices.size(); ++v)
    EXPECT_EQ(got_vertices[v].point, want_vertices[v].point) << "q = " << q << ", vertex " << v;
  if (want.status != PoseStatus::ok) return;
  ++poses;
  EXPECT_EQ(got.pitch, want.pitch) << "q = " << q;
  EXPECT_EQ(got.window_lo, want.window_lo) << "q = " << q;
  for (int c = 0; c < 2; ++c) {
    EXPECT_EQ(got.contacts[c].feature, want.contacts[c].feature) << "q = " << q;
    // The bits, signed zeros included: a workspace remembers the last tangent angles.
    EXPECT_EQ(std::bit_cast<std::uint64_t>(got.contacts[c].tangent_angle),
              std::bit_cast<std::uint64_t>(want.contacts[c].tangent_angle))
        << "q = " << q << ", contact " << c;
    EXPECT_EQ(got.contacts[c].point_W, want.contacts[c].point_W) << "q = " << q;
    EXPECT_EQ(got.contacts[c].on_vertex, want.contacts[c].on_vertex) << "q = " << q;
    EXPECT_EQ(got.contacts[c].normal_W, want.contacts[c].normal_W) << "q = " << q;
  }
}

TEST(RestPoseWorkspace, ReusedAcrossPosesAndTerrainsSolvesAsAFreshOne) {
  // A workspace keeps the last pose's pieces and vertices, and reuses the vertices where the next
  // pose fetches the same pieces; it remembers the last tangent angles (the zig-zag's faces share
  // their tangents' x, the slopes the angle's magnitude). On one workspace: a sweep along each of
  // six terrains (the window sliding over their pieces), the terrains in turn at each q, each
  // twice (the same pieces), two of them after one another with as many pieces, and jumps of about
  // a period (as many pieces, shifted). Every pose and vertex must be what a fresh workspace
  // gives, bit for bit.
  const RobotSpec rb = robot(0.3, 0.1, 0.12);
  const std::vector<Model> models = {make_model(CylindersSpec{0.05, 0.05, {}}, rb),
                                     make_model(ZigzagSpec{deg(30), 0.1, 0.05}, rb),
                                     make_model(CylindersSpec{0.05, 0.08, {}}, rb),
                                     make_model(ZigzagSpec{deg(30), 0.1, 0.0}, rb),
                                     make_model(SlopeSpec{deg(20)}, rb),
                                     make_model(SlopeSpec{deg(-20)}, rb)};
  Workspace shared;
  int poses = 0;
  for (const Model& m : models)
    for (int i = 0; i <= 400; ++i) expect_as_fresh(m, shared, -0.2 + 0.001 * i, poses);
  for (int i = 0; i <= 100; ++i)
    for (const Model& m : models)
      for (int twice = 0; twice < 2; ++twice) expect_as_fresh(m, shared, -0.2 + 0.004 * i, poses);
  // Jumps of about a period: as many pieces, shifted.
  for (const Model& m : models)
    for (int i = 0; i <= 100; ++i)
      for (double jump : {0.0, 0.15, 0.25, 0.4})
        expect_as_fresh(m, shared, -0.2 + 0.003 * i + jump, poses);
  EXPECT_GT(poses, 3000);
}

TEST(RestPoseWorkspace, AFineSweepSparesTangencySearchesAndSolvesAsAFreshOne) {
  // On an analytic terrain a fine sweep's tangency searches and hips' searches are shown clear
  // with room for the next poses, which then skip them. Through a period of the seed's sinusoid, of
  // the Fourier zig-zag, and of a steep sinusoid on which the spine and the legs' sides rest for
  // some q (the searches then find what holds the pose, and the room must not hide it): every pose
  // as a fresh workspace solves it, bit for bit, and most searches spared.
  struct Case {
    TerrainSpec terrain;
    RobotSpec robot;
    double from, to;
  };
  const std::vector<Case> cases = {
      {SinusoidSpec{}, robot(0.3, 0.1, 0.12), 0.0, 0.4},
      {ZigzagFourierSpec{}, robot(0.3, 0.1, 0.12), 0.0, 0.25},
      {SinusoidSpec{0.05, 0.3, 0.0, 0.0}, robot(0.3, 0.04, 0.05), 0.0, 0.3},
      {SinusoidSpec{0.08, 0.3, 0.0, 0.0}, robot(0.1, 0.08, 0.02), 0.0, 0.3}};
  for (const Case& c : cases) {
    const Model m = make_model(c.terrain, c.robot);
    Workspace shared;
    int poses = 0, body = 0, hip = 0, ok = 0;
    constexpr int kSteps = 4000;
    for (int i = 0; i <= kSteps; ++i) {
      const double q = c.from + (c.to - c.from) * i / kSteps;
      expect_as_fresh(m, shared, q, poses);
      Workspace fresh;
      const Pose p = rest_pose(m, fresh, q);
      if (p.status != PoseStatus::ok) continue;
      ++ok;
      if (p.contacts[1].feature != Feature::B_tip) ++body;
      if ((p.contacts[1].point_W - p.hips_W[1]).norm() < 1e-12) ++hip;
    }
    const std::string what = describe_scenario(c.terrain, c.robot, c.from);
    EXPECT_EQ(poses, ok) << what;
    EXPECT_GT(poses, kSteps * 3 / 4) << what;
    if (c.robot.leg_lengths[1] >= 0.05) {
      // More than one search spared a pose: most of the spine's and leg B's; and hip B's.
      EXPECT_GT(detail::sweep_searches_spared(shared)[0], poses) << what;
      EXPECT_GT(detail::sweep_searches_spared(shared)[1], poses * 9 / 10) << what;
    } else {
      // On the steepest, hip B holds some poses (the room must not hide them), and about one in
      // eight of its searches is spared.
      EXPECT_GT(hip, 200) << what;
      EXPECT_GT(detail::sweep_searches_spared(shared)[1], poses / 10) << what;
    }
    if (c.robot.leg_lengths[0] < 0.05) {
      EXPECT_GT(body, 1000) << what;
    }
  }
}

TEST(RestPoseWorkspace, AJumpPastTheRoomOfAFineSweepSearchesAgain) {
  // A workspace shown clear at q0 by a fine step (q0 − 1e-7, then q0), then asked for q nearby:
  // within the room the search is spared, beyond it (the pivot moved χ by more than half the
  // margin, or moved by more than the margin, or the pitch range moved out of the one shown
  // clear) it must be searched again. On the steep sinusoid, where the legs' sides and the spine
  // hold half the poses, and on a steeper one, where hip B holds some: jumps of up to three
  // margins (the margin is 1e-3 of the segment's reach or of the hip's distance from the pivot,
  // about 0.1–0.3 mm here) from every tenth of 400 poses: each pose as a fresh workspace solves
  // it, bit for bit.
  struct Case {
    TerrainSpec terrain;
    RobotSpec robot;
  };
  const std::vector<Case> cases = {{SinusoidSpec{0.05, 0.3, 0.0, 0.0}, robot(0.3, 0.04, 0.05)},
                                   {SinusoidSpec{0.08, 0.3, 0.0, 0.0}, robot(0.1, 0.08, 0.02)}};
  for (const Case& c : cases) {
    const Model m = make_model(c.terrain, c.robot);
    int poses = 0, ok = 0, spared = 0, hips_spared = 0;
    for (int i = 0; i < 400; ++i) {
      const double q = 0.3 * i / 400;
      for (double jump : {-9e-4, -6e-4, -4e-4, -3e-4, -2e-4, -1e-4, -5e-5, 5e-5, 1e-4, 2e-4, 3e-4,
                          4e-4, 6e-4, 9e-4}) {
        Workspace shared;
        rest_pose(m, shared, q - jump - 1e-7);
        rest_pose(m, shared, q - jump);
        const long before = detail::sweep_searches_spared(shared)[0],
                   hips_before = detail::sweep_searches_spared(shared)[1];
        expect_as_fresh(m, shared, q, poses);
        Workspace fresh;
        ok += rest_pose(m, fresh, q).status == PoseStatus::ok;
        spared += detail::sweep_searches_spared(shared)[0] > before;
        hips_spared += detail::sweep_searches_spared(shared)[1] > hips_before;
      }
    }
    const std::string what = describe_scenario(c.terrain, c.robot, 0.0);
    EXPECT_EQ(poses, ok) << what;
    EXPECT_GT(poses, 400 * 14 * 3 / 4) << what;
    // Some jumps land within the room, some beyond it (on the steeper, only hips' rooms).
    if (c.robot.leg_lengths[1] >= 0.05) {
      EXPECT_GT(spared, poses / 20) << what;
      EXPECT_LT(spared, poses * 9 / 10) << what;
    }
    EXPECT_GT(hips_spared, poses / 20) << what;
    EXPECT_LT(hips_spared, poses * 9 / 10) << what;
  }
}

TEST(RestPoseWorkspace, TwoRobotsTakingTurnsOnOneTerrainSolveAsFreshOnes) {
  // The rooms a fine sweep shows clear hold for one robot: its segments and hips. Two robots on
  // one terrain take turns at each q of a fine sweep on the same workspace, and each pose is as a
  // fresh workspace solves it, bit for bit. In the first two cases tip B is in the same place
  // (legs 1 cm longer each, the spine as long), so the pitch ranges are the same; the one whose
  // hips stand higher goes first. On the steep sinusoid the second one's spine and legs' sides
  // hold about half the poses (its segments' rooms must not be the first one's); on the steeper
  // one its hip B holds some. In the third the robots differ in every length: the second one's
  // range lies within the first one's, whose hips' rooms it must not take for its own, and its
  // hip B holds some poses.
  struct Case {
    TerrainSpec terrain;
    RobotSpec first, second;
    bool hip_holds;  // the second robot's hip B holds some poses (else its body, often)
  };
  const std::vector<Case> cases = {
      {SinusoidSpec{0.05, 0.3, 0.0, 0.0}, robot(0.3, 0.05, 0.06), robot(0.3, 0.04, 0.05), false},
      {SinusoidSpec{0.08, 0.3, 0.0, 0.0}, robot(0.1, 0.09, 0.03), robot(0.1, 0.08, 0.02), true},
      {SinusoidSpec{0.08, 0.3, 0.0, 0.0}, robot(0.18, 0.12, 0.06), robot(0.14, 0.12, 0.04), true}};
  for (const Case& c : cases) {
    const Model second = make_model(c.terrain, c.second);
    Model first = make_model(c.terrain, c.first);
    first.terrain = second.terrain;
    Workspace shared;
    int poses = 0, ok = 0, body = 0, hip = 0;
    constexpr int kSteps = 4000;
    for (int i = 0; i <= kSteps; ++i) {
      const double q = 0.3 * i / kSteps;
      expect_as_fresh(first, shared, q, poses);
      expect_as_fresh(second, shared, q, poses);
      Workspace fresh;
      ok += rest_pose(first, fresh, q).status == PoseStatus::ok;
      const Pose p = rest_pose(second, fresh, q);
      if (p.status != PoseStatus::ok) continue;
      ++ok;
      if (p.contacts[1].feature != Feature::B_tip) ++body;
      if ((p.contacts[1].point_W - p.hips_W[1]).norm() < 1e-12) ++hip;
    }
    const std::string what = describe_scenario(c.terrain, c.second, 0.0);
    EXPECT_EQ(poses, ok) << what;
    EXPECT_GT(poses, 2 * kSteps * 3 / 4) << what;
    EXPECT_GT(detail::sweep_searches_spared(shared)[1], kSteps / 10) << what;
    if (c.hip_holds) {
      EXPECT_GT(hip, 200) << what;
    } else {
      EXPECT_GT(body, 1000) << what;
      EXPECT_GT(detail::sweep_searches_spared(shared)[0], kSteps) << what;
    }
  }
}

TEST(RestPoseAccuracy, TipBOnTheSinusoidIsExactToRounding) {
  constexpr double kPitchRounding = 4e-16;  // rad
  const SinusoidSpec s{0.02, 0.4, 0.0, 0.01};
  const double Ls = 0.30, L1 = 0.10, L2 = 0.12;
  const Model m = make_model(s, robot(Ls, L1, L2));
  Workspace ws;
  using Ld = long double;
  const Ld a = s.amplitude, w = 2 * std::numbers::pi_v<Ld> / s.period, c = s.offset;
  const auto h = [&](Ld x) { return a * std::sin(w * x) + c; };
  const auto dh = [&](Ld x) { return a * w * std::cos(w * x); };
  const Ld bx = Ls,
           by = L1 - L2;  // tip B from tip A in the body frame: the legs square to the spine
  int checked = 0;
  for (int i = 0; i <= 1000; ++i) {
    const double q = 0.4 * i / 1000;
    const Pose p = rest_pose(m, ws, q);
    if (p.status != PoseStatus::ok || p.contacts[1].feature != Feature::B_tip) continue;
    // y_B(β) − h(x_B(β)) = 0, B = A + R(β)·b.
    const Ld xa = q, ya = h(xa);
    Ld beta = p.pitch;
    for (int k = 0; k < 6; ++k) {
      const Ld cb = std::cos(beta), sb = std::sin(beta), xb = xa + cb * bx - sb * by;
      const Ld f = ya + sb * bx + cb * by - h(xb);
      const Ld df = cb * bx - sb * by + dh(xb) * (sb * bx + cb * by);
      beta -= f / df;
    }
    EXPECT_LE(static_cast<double>(std::abs(static_cast<Ld>(p.pitch) - beta)), kPitchRounding)
        << "q = " << q;
    ++checked;
  }
  EXPECT_GT(checked, 900);
}

// ---------------------------------------------------------------------------------------------
// Property tests over random terrains, robots and q (support/scenarios.hpp).

// docs/model.md §7: on a symmetric ridge (feet on two faces back to back) the spine clears the peak
// only when L1 > (L/2)·tan θ, the peak's height above the feet's line.
TEST(RestPoseMirror, SymmetricRidgeAndTheSpineClearingThePeak) {
  const double th = deg(30), r = 0.1, L = 0.12, t = std::tan(th);
  const ZigzagSpec z{th, r, 0.05};
  const double q = r - L / 2;
  {
    const RobotSpec rb = robot(L, 0.04, 0.04);  // 0.04 > (L/2)·t = 0.0346
    ASSERT_GT(0.04, L / 2 * t);
    const Pose p = solve_and_check({z, rb, q}, th);
    expect_symmetric(p, r, "ridge");
    EXPECT_EQ(p.seed_case, SeedCase::ridge);
    EXPECT_FALSE(p.body_contact);
  }
  {
    const RobotSpec rb = robot(L, 0.03, 0.03);  // 0.03 < 0.0346: the spine comes down on the peak
    const Vec2 A(q, q * t), peak(r, r * t), w = peak - A;
    const Pose p = solve_and_check({z, rb, q}, th);
    EXPECT_EQ(p.contacts[1].feature, Feature::spine);
    EXPECT_TRUE(p.body_contact);
    EXPECT_NEAR(p.pitch, angle_of(w) - std::asin(0.03 / w.norm()), kAngleTol);
    expect_point(p.contacts[1].point_W, peak, "peak");
  }
}

// The mirror image x → −x of a pose is a pose of the mirrored robot on the mirrored terrain: the
// robot still faces +x, with its legs swapped (leg 2 now at the rear), the CoM's along-spine offset
// negated, foot A at the image of B and pitch −β (y_b maps to itself). It is that robot's rest pose
// when, seen from the image of B, nothing stops the nose before the image of A — which the brute
// force decides on the mirrored scenario. Then the solver must return the mirror image exactly:
// pitch, tips, hips, CoM and normals.
struct Mirrored {
  TerrainSpec terrain;
  double shift;  // the mirrored terrain is h(−x) = h_spec(x + shift)
};

std::optional<Mirrored> mirror_terrain(const TerrainSpec& spec) {
  if (const auto* pl = std::get_if<PolylineSpec>(&spec)) {
    PolylineSpec m;
    m.points.assign(pl->points.rbegin(), pl->points.rend());
    for (Vec2& v : m.points) v.x() = -v.x();
    return Mirrored{m, 0.0};
  }
  if (const auto* sn = std::get_if<SinusoidSpec>(&spec)) {
    SinusoidSpec m = *sn;
    m.phase = kPi - sn->phase;  // A·sin(−ωx + φ) = A·sin(ωx + π − φ)
    return Mirrored{m, 0.0};
  }
  if (const auto* c = std::get_if<CylindersSpec>(&spec)) {
    CylindersSpec m = *c;
    for (Disc& d : m.discs) d.centre = -d.centre;  // identical discs are symmetric about x = 0
    return Mirrored{m, 0.0};
  }
  if (const auto* z = std::get_if<ZigzagSpec>(&spec)) return Mirrored{*z, 2 * z->half_base};
  if (const auto* f = std::get_if<ZigzagFourierSpec>(&spec)) return Mirrored{*f, 2 * f->half_base};
  if (const auto* sl = std::get_if<SlopeSpec>(&spec)) return Mirrored{SlopeSpec{-sl->angle}, 0.0};
  return std::nullopt;
}

TEST(RestPoseMirror, MirroredRobotOnTheMirroredTerrain) {
  const int n = static_cast<int>(30 * property_scale());
  std::mt19937_64 rng(0x3a11u);
  int compared = 0, tried = 0;
  for (RandomKind kind : {RandomKind::slope, RandomKind::zigzag, RandomKind::zigzag_fourier,
                          RandomKind::sinusoid, RandomKind::discs, RandomKind::polyline}) {
    for (int i = 0; i < n; ++i) {
      const RandomScenario sc = random_scenario(kind, rng);
      const Model m = make_model(sc.terrain, sc.robot);
      Workspace ws;
      const Pose p = rest_pose(m, ws, sc.q);
      if (p.status != PoseStatus::ok || p.contacts[1].feature != Feature::B_tip ||
          p.contacts[1].on_vertex || p.contacts[0].on_vertex)
        continue;
      ++tried;
      const auto mt = mirror_terrain(sc.terrain);
      ASSERT_TRUE(mt.has_value());
      RobotSpec mr = sc.robot;
      mr.leg_lengths = {sc.robot.leg_lengths[1], sc.robot.leg_lengths[0]};
      mr.com_offset = {-sc.robot.com_offset[0], sc.robot.com_offset[1]};
      // In the spec's own coordinates the mirrored scene is shifted by `shift`.
      const auto M = [&](const Vec2& v) { return Vec2(-v.x() + mt->shift, v.y()); };
      const double q = -p.feet_W[1].x() + mt->shift;
      const RefTerrain ref = reference(mt->terrain);
      const double top = ref.top(q);
      if (top == -kInf || std::abs(top - p.feet_W[1].y()) > 1e-9) continue;  // B at a cliff's foot
      const Brute b = brute_rest(ref, mr, Vec2(q, top), std::atan(ref.slope(q)));
      if (b.status != PoseStatus::ok || std::abs(b.pitch + p.pitch) > kBrutePitchTol) continue;
      ++compared;
      const std::string what = describe_scenario(sc.terrain, sc.robot, sc.q);
      const Model mm = make_model(mt->terrain, mr);
      const Pose pm = rest_pose(mm, ws, q);
      ASSERT_EQ(pm.status, PoseStatus::ok) << what;
      EXPECT_NEAR(pm.pitch, -p.pitch, kAngleTol) << what;
      expect_point(pm.feet_W[0], M(p.feet_W[1]), what + " A'");
      expect_point(pm.feet_W[1], M(p.feet_W[0]), what + " B'");
      expect_point(pm.hips_W[0], M(p.hips_W[1]), what + " H1'");
      expect_point(pm.hips_W[1], M(p.hips_W[0]), what + " H2'");
      expect_point(pm.com_W, M(p.com_W), what + " G'");
      EXPECT_EQ(pm.contacts[1].feature, Feature::B_tip) << what;
      const auto Mn = [](const Vec2& v) { return Vec2(-v.x(), v.y()); };
      expect_point(pm.contacts[0].normal_W, Mn(p.contacts[1].normal_W), what + " n_A'", 1e-9);
      expect_point(pm.contacts[1].normal_W, Mn(p.contacts[0].normal_W), what + " n_B'", 1e-9);
    }
  }
  // Most poses' images are rest poses too; require a good share compared.
  EXPECT_GT(compared, tried / 3) << compared << " of " << tried;
  std::printf("mirror: %d of %d poses compared\n", compared, tried);
}

// ---------------------------------------------------------------------------------------------
// Foot A at a round q: the pose there is the limit of the poses on either side.

// The offset of q on either side, m: well above kVertexSnap (1e-12 m), so that q ± ε never stands
// on a vertex at q.
constexpr double kSideStep = 1e-10;
// The pose at q against a one-sided limit, and one-sided limits this close in pitch are one limit
// (the pose is continuous at q), rad.
constexpr double kLimitTol = 1e-9;

// The rest pitch beside q on one side: at q + side·ε, and its limit at q.
struct Side {
  double nearest, limit;
  // How far the pitch at q may stray from the limit through the rounding of q and of the terrain's
  // points (a few units in the last place of q, δ): beside a tangency the pitch moves as √ε,
  // rounding as well.
  double rounding(double q) const {
    const double scale = std::max(std::abs(q), 1.0),
                 delta = 4 * (std::nextafter(scale, kInf) - scale);
    return std::abs(nearest - limit) * std::sqrt(delta / kSideStep);
  }
};

// The one-sided limit of the rest pitch at q from `side` (±1), from the pitches at
// q + side·ε·{1, 4, 16}: the quadratic in s = √ε through them, at s = 0. Off a vertex at q the
// pose is analytic in ε where foot A stands on a line, and in √ε beside an arc's vertical end
// (its height rises as √(2r·ε)) or where a terrain vertex grazes a leg: either way the
// extrapolation is exact to O(ε^(3/2)), far below kLimitTol. nullopt where any of them has no pose.
std::optional<Side> side_limit(const Model& m, Workspace& ws, double q, double side) {
  std::array<double, 3> b;
  for (int i = 0; i < 3; ++i) {
    const Pose p = rest_pose(m, ws, q + side * kSideStep * std::pow(4.0, i));
    if (p.status != PoseStatus::ok) return std::nullopt;
    b[i] = p.pitch;
  }
  // Lagrange's weights at 0 for the nodes s, 2s, 4s.
  return Side{b[0], (8 * b[0] - 6 * b[1] + b[2]) / 3};
}

TEST(RestPoseCorner, FootAWhereADiscsRoundedEndMeetsTheGroundIsTheLimitOfEitherSide) {
  // examples/cylinders_case1.yaml: at q = 0.25, −0.2 and 0.4 foot A stands where a disc meets the
  // ground, at c − r rounded off the x where the circle reaches the ground; there the disc's
  // tangent is vertical, and tip B rests on the next disc. The pose at q is the limit of those on
  // either side: from the ground and from the disc.
  const Scenario sc =
      load_scenario(std::string(FOOTING_SOURCE_DIR) + "/examples/cylinders_case1.yaml");
  const Model m = compile(sc.model);
  Workspace ws;
  for (const double q : {0.25, -0.2, 0.4}) {
    const Pose p = rest_pose(m, ws, q);
    ASSERT_EQ(p.status, PoseStatus::ok) << "q = " << q << ": " << describe(p);
    EXPECT_TRUE(p.contacts[0].on_vertex) << q;
    EXPECT_EQ(p.contacts[1].feature, Feature::B_tip) << q;
    for (const double side : {-1.0, 1.0}) {
      const auto beside = side_limit(m, ws, q, side);
      ASSERT_TRUE(beside) << "q = " << q << " side " << side;
      EXPECT_NEAR(p.pitch, beside->limit, kLimitTol) << "q = " << q << " side " << side;
    }
  }
}

// Every example whose terrain has vertices or piece ends, foot A at each piece end and at each
// multiple of 0.001 m over its terrain (within 1 m of the example's q on an unbounded one): where
// both sides of q have poses, q has one, that of either side where their limits agree, else that
// of one of them (foot A on top of a riser takes the top's).
TEST(RestPoseCorner, AtEveryPieceEndAndRoundQThePoseIsThatOfEitherSide) {
  int checked = 0, ends = 0, jumps = 0;
  test::for_each_example([&](const auto& path, const Scenario& sc, const Model& m) {
    const Terrain& t = *m.terrain;
    const double lo = std::isfinite(t.x_min()) ? t.x_min() : sc.q - 1.0;
    const double hi = std::isfinite(t.x_max()) ? t.x_max() : sc.q + 1.0;
    std::vector<Piece> pieces;
    t.pieces(lo, hi, pieces);
    if (pieces.size() < 2) return;  // one line or one analytic piece: no vertex, no end inside
    std::vector<double> qs;
    for (const Piece& pc : pieces)
      for (const double x : {pc.p0.x(), pc.p1.x()})
        if (x > lo && x < hi) qs.push_back(x);
    std::sort(qs.begin(), qs.end());
    qs.erase(std::unique(qs.begin(), qs.end()), qs.end());
    ends += static_cast<int>(qs.size());
    for (auto k = static_cast<long>(std::ceil(lo * 1000));
         k <= static_cast<long>(std::floor(hi * 1000)); ++k)
      qs.push_back(static_cast<double>(k) / 1000);
    Workspace ws;
    for (const double q : qs) {
      const auto left = side_limit(m, ws, q, -1), right = side_limit(m, ws, q, 1);
      if (!left || !right) continue;
      const Pose p = rest_pose(m, ws, q);
      char at[40];
      std::snprintf(at, sizeof at, " at q = %.17g", q);
      const std::string what = path.filename().string() + at;
      ASSERT_EQ(p.status, PoseStatus::ok) << what << ": " << describe(p);
      // Either side's rounding: q's own may put it on either.
      const double tol = kLimitTol + std::max(left->rounding(q), right->rounding(q));
      const auto near = [&](const Side& s) { return std::abs(p.pitch - s.limit) <= tol; };
      if (std::abs(left->limit - right->limit) > kLimitTol) {
        ++jumps;
        EXPECT_TRUE(near(*left) || near(*right)) << what << ": pitch " << p.pitch << ", limits "
                                                 << left->limit << " and " << right->limit;
        continue;
      }
      ++checked;
      EXPECT_TRUE(near(*left) && near(*right))
          << what << ": pitch " << p.pitch << ", limit " << left->limit << " and " << right->limit;
    }
  });
  std::printf("%d round q and piece ends with one limit, %d without; %d piece ends\n", checked,
              jumps, ends);
  EXPECT_GT(ends, 100);
  EXPECT_GT(checked, 1000);
}

// The seed's case from the faces the tips stand on, classified here from x mod T (none within
// 1e-9 m of a corner).
std::optional<SeedCase> zigzag_case(const ZigzagSpec& z, double x_A, double x_B) {
  const double r = z.half_base, T = 2 * r + z.gap;
  const auto face = [&](double x) -> std::optional<int> {
    const double u = x - T * std::floor(x / T);
    for (double corner : {0.0, r, 2 * r, T})
      if (std::abs(u - corner) < 1e-9) return std::nullopt;
    return u < r ? 0 : (u < 2 * r ? 1 : 2);  // rising, falling, gap
  };
  const auto fa = face(x_A), fb = face(x_B);
  if (!fa || !fb) return std::nullopt;
  if (*fa == 2 && *fb == 2) return SeedCase::gap_gap;
  if (*fa == 2 || *fb == 2) return SeedCase::face_gap;
  if (*fa == 0 && *fb == 1) return SeedCase::ridge;   // back to back
  if (*fa == 1 && *fb == 0) return SeedCase::valley;  // facing each other
  return SeedCase::same_face;                         // one face, or parallel faces
}

struct PropertyStats {
  int total = 0, ok = 0, no_pose = 0, brute = 0, failures = 0;
  int features[5] = {};
};

class RestPoseProperty : public ::testing::TestWithParam<RandomKind> {};

// Failed assertions so far in the running test.
int failed_parts() {
  const ::testing::TestResult* r =
      ::testing::UnitTest::GetInstance()->current_test_info()->result();
  int n = 0;
  for (int i = 0; i < r->total_part_count(); ++i) n += r->GetTestPartResult(i).failed() ? 1 : 0;
  return n;
}

TEST_P(RestPoseProperty, NeverPenetratesRestsOnTheTerrainAndMatchesTheBruteForce) {
  const RandomKind kind = GetParam();
  const int n = static_cast<int>(400 * property_scale());
  // Every 8th scenario against the brute force; FOOTING_BRUTE_EVERY=1 checks them all.
  const char* every = std::getenv("FOOTING_BRUTE_EVERY");
  const int brute_every = every && std::atoi(every) > 0 ? std::atoi(every) : 8;
  std::mt19937_64 rng(0x5eed0000u + static_cast<unsigned>(kind));
  Workspace ws;  // reused from pose to pose
  PropertyStats st;
  for (int i = 0; i < n && st.failures < 10; ++i) {
    const RandomScenario sc = random_scenario(kind, rng);
    const Model m = make_model(sc.terrain, sc.robot);
    const RefTerrain ref = reference(sc.terrain);
    std::ostringstream label;
    label << "#" << i << " " << describe_scenario(sc.terrain, sc.robot, sc.q);
    const std::string what = label.str();
    const Pose p = rest_pose(m, ws, sc.q);
    ++st.total;
    const int failed_before = failed_parts();
    const double top = ref.top(sc.q);
    if (top == -kInf) {
      EXPECT_EQ(p.status, PoseStatus::no_pose) << what;
      EXPECT_EQ(p.reason, NoPoseReason::outside_terrain) << what;
      continue;
    }
    const Vec2 p_A(sc.q, top);
    // θ_A from the slope written here (q is never exactly on a vertex).
    const double theta_A = std::atan(ref.slope(sc.q));
    if (p.status == PoseStatus::ok) {
      ++st.ok;
      ++st.features[static_cast<int>(p.contacts[1].feature)];
      EXPECT_LT((p.feet_W[0] - p_A).norm(), kGeometryTol) << what;
      EXPECT_NEAR(p.window_hi, theta_A + kPi / 2, 1e-9) << what;
      EXPECT_EQ(p.contacts[0].normal_count, 1) << what;
      EXPECT_LT((p.contacts[0].normal_W - Vec2(-ref.slope(sc.q), 1.0).normalized()).norm(), 1e-9)
          << what;
      expect_rest_properties(p, ref, sc.robot, what);
      if (const auto* z = std::get_if<ZigzagSpec>(&sc.terrain)) {
        const auto want = zigzag_case(*z, p.feet_W[0].x(), p.feet_W[1].x());
        if (p.contacts[1].feature == Feature::B_tip && want) {
          EXPECT_EQ(p.seed_case, *want) << "got " << to_string(p.seed_case) << ": " << what;
        } else if (p.contacts[1].feature != Feature::B_tip) {
          EXPECT_EQ(p.seed_case, SeedCase::none) << what;
        }
      } else {
        EXPECT_EQ(p.seed_case, SeedCase::none) << what;
      }
    } else {
      ++st.no_pose;
      EXPECT_NE(p.reason, NoPoseReason::outside_terrain) << what;
    }
    if (i % brute_every == 0 || p.status != PoseStatus::ok) {
      ++st.brute;
      const Brute b = brute_rest(ref, sc.robot, p_A, theta_A);
      EXPECT_EQ(p.status, b.status)
          << describe(p) << "; brute force reason " << static_cast<int>(b.reason) << ": " << what;
      if (p.status == PoseStatus::ok && b.status == PoseStatus::ok) {
        EXPECT_NEAR(p.pitch, b.pitch, kBrutePitchTol) << "brute force disagrees: " << what;
      }
      if (p.status != PoseStatus::ok && b.status != PoseStatus::ok) {
        EXPECT_EQ(p.reason, b.reason) << what;
      }
    }
    if (failed_parts() > failed_before) ++st.failures;
  }
  // Not vacuous: most scenarios give a pose.
  EXPECT_GT(st.ok, st.total / 2) << to_string(kind);
  std::ostringstream o;
  o << to_string(kind) << ": " << st.total << " scenarios, " << st.ok << " poses (B_tip "
    << st.features[1] << ", B_leg " << st.features[2] << ", A_leg " << st.features[3] << ", spine "
    << st.features[4] << "), " << st.no_pose << " without, " << st.brute << " brute-forced";
  RecordProperty("summary", o.str());
  std::printf("%s\n", o.str().c_str());
}

INSTANTIATE_TEST_SUITE_P(AllKinds, RestPoseProperty,
                         ::testing::Values(RandomKind::flat, RandomKind::slope, RandomKind::zigzag,
                                           RandomKind::zigzag_fourier, RandomKind::sinusoid,
                                           RandomKind::cylinders, RandomKind::discs,
                                           RandomKind::polyline),
                         [](const ::testing::TestParamInfo<RandomKind>& k) {
                           return to_string(k.param);
                         });

}  // namespace
}  // namespace footing

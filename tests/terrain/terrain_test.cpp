// Terrains (docs/model.md §2): every query checked against hand formulas written here — heights,
// analytic slopes and curvatures (finite differences only as a second, independent check), outward
// normals and tangents, vertices and their concavity, point and segment clearance — and every bad
// spec rejected with the field named. The Fourier zig-zag is checked against its own Fourier
// integrals computed here by quadrature of the piecewise terrain.
#include "footing/terrain.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <boost/math/quadrature/gauss.hpp>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "footing/error.hpp"
#include "support/tolerances.hpp"
#include "terrain/piece_geometry.hpp"

namespace footing {
namespace {

using test::kAngleTol;
using test::kGeometryTol;

constexpr double kPi = std::numbers::pi;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double deg(double d) { return d * kPi / 180.0; }

// Fourth-order central differences: an independent check of the analytic derivatives. Their own
// error (h⁴·f⁽⁵⁾/30, rounding/h) sets the tolerance, not the code under test.
constexpr double kFdStep = 1e-4;
constexpr double kFdTol = 1e-6;

double fd1(const std::function<double(double)>& f, double x) {
  const double h = kFdStep;
  return (-f(x + 2 * h) + 8 * f(x + h) - 8 * f(x - h) + f(x - 2 * h)) / (12 * h);
}
double fd2(const std::function<double(double)>& f, double x) {
  const double h = kFdStep;
  return (-f(x + 2 * h) + 16 * f(x + h) - 30 * f(x) + 16 * f(x - h) - f(x - 2 * h)) / (12 * h * h);
}

void expect_rejected(const TerrainSpec& spec, const std::string& field) {
  try {
    (void)compile(spec);
    ADD_FAILURE() << "accepted a terrain spec that should be rejected at " << field;
  } catch (const SpecError& e) {
    EXPECT_EQ(e.field(), field) << e.what();
  }
}

void expect_vec_near(const Vec2& got, const Vec2& want, double tol, const std::string& what) {
  EXPECT_NEAR(got.x(), want.x(), tol) << what;
  EXPECT_NEAR(got.y(), want.y(), tol) << what;
}

// A graph terrain's local quantities against the hand formulas h, h′, h″ at x (from `side`).
struct GraphRef {
  std::function<double(double)> h, dh, d2h;
};

void expect_graph(const Terrain& t, const GraphRef& ref, double x, Side side = Side::right) {
  const std::string at = "x = " + std::to_string(x);
  const auto hh = height(t, x);
  ASSERT_TRUE(hh.has_value()) << at;
  EXPECT_NEAR(*hh, ref.h(x), kGeometryTol) << at;
  const auto j = surface(t, x, side);
  ASSERT_TRUE(j.has_value()) << at;
  EXPECT_NEAR(j->h, ref.h(x), kGeometryTol) << at;
  EXPECT_NEAR(j->dh, ref.dh(x), 1e-9 * (1 + std::abs(ref.dh(x)))) << at;
  EXPECT_NEAR(j->d2h, ref.d2h(x), 1e-9 * (1 + std::abs(ref.d2h(x)))) << at;
  // Unit tangent along (1, h′), outward normal: the tangent rotated counter-clockwise, so the
  // tangent is the normal rotated clockwise (docs/model.md §2); curvature h″/(1 + h′²)^{3/2}.
  const double s = ref.dh(x), k = std::sqrt(1 + s * s);
  const auto tg = tangent(t, x, side);
  const auto n = normal(t, x, side);
  ASSERT_TRUE(tg && n) << at;
  expect_vec_near(*tg, Vec2(1 / k, s / k), 1e-12, "tangent at " + at);
  expect_vec_near(*n, Vec2(-s / k, 1 / k), 1e-12, "normal at " + at);
  expect_vec_near(*tg, Vec2(n->y(), -n->x()), 1e-15, "t = n rotated clockwise at " + at);
  EXPECT_GT(n->y(), 0.0) << "a graph's outward normal points up at " << at;
  const auto kappa = curvature(t, x, side);
  ASSERT_TRUE(kappa) << at;
  EXPECT_NEAR(*kappa, ref.d2h(x) / (k * k * k), 1e-9 * (1 + std::abs(ref.d2h(x)))) << at;
}

// Finite differences of height() against surface()'s analytic slope and h″, away from vertices.
void expect_derivatives_match_differences(const Terrain& t, double x) {
  const auto h = [&](double u) { return *height(t, u); };
  const auto dh = [&](double u) { return surface(t, u)->dh; };
  const Jet j = *surface(t, x);
  EXPECT_NEAR(j.dh, fd1(h, x), kFdTol * (1 + std::abs(j.dh))) << "x = " << x;
  EXPECT_NEAR(j.d2h, fd1(dh, x), kFdTol * (1 + std::abs(j.d2h))) << "x = " << x;
  EXPECT_NEAR(j.d2h, fd2(h, x), kFdTol * (1 + std::abs(j.d2h))) << "x = " << x;
}

struct VertexRef {
  Vec2 point;
  Vec2 t_in, t_out;
  bool concave;
};

void expect_vertices(const std::vector<Vertex>& got, const std::vector<VertexRef>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    const std::string at = "vertex " + std::to_string(i);
    expect_vec_near(got[i].point, want[i].point, kGeometryTol, at);
    expect_vec_near(got[i].t_in, want[i].t_in, 1e-12, at + " t_in");
    expect_vec_near(got[i].t_out, want[i].t_out, 1e-12, at + " t_out");
    EXPECT_EQ(got[i].concave, want[i].concave) << at;
  }
}

Vec2 dir(double angle) { return {std::cos(angle), std::sin(angle)}; }

// ---------------------------------------------------------------------------------------------
// flat and slope

TEST(TerrainFlat, HeightNormalCurvatureAndNoVertices) {
  const auto t = compile(FlatSpec{});
  EXPECT_EQ(t->kind(), TerrainKind::flat);
  const GraphRef ref{[](double) { return 0.0; }, [](double) { return 0.0; },
                     [](double) { return 0.0; }};
  for (double x : {-123.4, -1.0, 0.0, 0.37, 5e3}) expect_graph(*t, ref, x);
  EXPECT_TRUE(vertices(*t, -10, 10).empty());
  // The clearance of a point is its height; of a segment, its lower end's height (clear) or
  // minus its deepest point's depth (entering).
  for (double y : {0.3, 1e-6, 0.0, -0.02}) EXPECT_NEAR(clearance(*t, Vec2(0.4, y)), y, 1e-15);
  EXPECT_NEAR(clearance(*t, Segment{{-0.2, 0.05}, {0.3, 0.11}}), 0.05, 1e-15);
  EXPECT_NEAR(clearance(*t, Segment{{-0.2, 0.05}, {0.3, -0.03}}), -0.03, 1e-15);
}

TEST(TerrainSlope, MatchesTheLineThroughTheOrigin) {
  for (double theta : {deg(25), deg(-40), deg(5)}) {
    const auto t = compile(SlopeSpec{theta});
    EXPECT_EQ(t->kind(), TerrainKind::slope);
    const double m = std::tan(theta);
    const GraphRef ref{[m](double x) { return m * x; }, [m](double) { return m; },
                       [](double) { return 0.0; }};
    for (double x : {-3.0, -0.1, 0.0, 0.25, 2.0}) expect_graph(*t, ref, x);
    EXPECT_NEAR(angle_of(*tangent(*t, 1.0)), theta, kAngleTol);
    EXPECT_TRUE(vertices(*t, -10, 10).empty());
    // Signed distance to the line: (y − x·tan θ)·cos θ.
    const Vec2 n(-std::sin(theta), std::cos(theta));
    for (double e : {0.2, 1e-4, -1e-4, -0.05}) {
      const Vec2 foot(0.3, 0.3 * m);
      EXPECT_NEAR(clearance(*t, Vec2(foot + e * n)), e, 1e-14);
    }
    // A segment parallel to the slope at distance e; one crossing it reaches the vertical depth
    // of its lower end.
    const Vec2 along = dir(theta);
    const Segment par{Vec2(0.1, 0.1 * m) + 0.03 * n, Vec2(0.1, 0.1 * m) + 0.03 * n + 0.4 * along};
    EXPECT_NEAR(clearance(*t, par), 0.03, 1e-14);
    const Segment cross{{0.0, 0.05}, {0.2, 0.2 * m - 0.04}};
    EXPECT_NEAR(clearance(*t, cross), -0.04, 1e-14);
  }
}

// ---------------------------------------------------------------------------------------------
// zigzag

struct ZigzagRef {
  double theta, r, d;
  double T() const { return 2 * r + d; }
  double xk(double x) const { return x - T() * std::floor(x / T()); }
  double h(double x) const {
    const double u = xk(x), t = std::tan(theta);
    return u <= r ? u * t : (u <= 2 * r ? (2 * r - u) * t : 0.0);
  }
  double dh(double x) const {
    const double u = xk(x), t = std::tan(theta);
    return u < r ? t : (u < 2 * r ? -t : 0.0);
  }
};

TEST(TerrainZigzag, HeightsSlopesNormalsOnEachFace) {
  const ZigzagRef z{deg(30), 0.1, 0.05};
  const auto t = compile(ZigzagSpec{z.theta, z.r, z.d});
  EXPECT_EQ(t->kind(), TerrainKind::zigzag);
  const GraphRef ref{[&](double x) { return z.h(x); }, [&](double x) { return z.dh(x); },
                     [](double) { return 0.0; }};
  // Points inside each face of several periods, both signs of x.
  for (int k = -3; k <= 3; ++k)
    for (double u : {0.01, 0.05, 0.099, 0.101, 0.15, 0.199, 0.21, 0.24}) {
      const double x = k * z.T() + u;
      expect_graph(*t, ref, x);
    }
  // The peak height r·tan θ and the one-sided slopes at the vertices.
  EXPECT_NEAR(*height(*t, z.r), z.r * std::tan(z.theta), kGeometryTol);
  EXPECT_NEAR(surface(*t, z.r, Side::left)->dh, std::tan(z.theta), 1e-14);
  EXPECT_NEAR(surface(*t, z.r, Side::right)->dh, -std::tan(z.theta), 1e-14);
  EXPECT_NEAR(surface(*t, 2 * z.r, Side::left)->dh, -std::tan(z.theta), 1e-14);
  EXPECT_NEAR(surface(*t, 2 * z.r, Side::right)->dh, 0.0, 1e-14);
  EXPECT_NEAR(surface(*t, z.T(), Side::left)->dh, 0.0, 1e-14);
  EXPECT_NEAR(surface(*t, z.T(), Side::right)->dh, std::tan(z.theta), 1e-14);
  // The rising face's normal is (−sin θ, cos θ), the falling face's (sin θ, cos θ).
  expect_vec_near(*normal(*t, 0.05), Vec2(-std::sin(z.theta), std::cos(z.theta)), 1e-14, "rising");
  expect_vec_near(*normal(*t, 0.15), Vec2(std::sin(z.theta), std::cos(z.theta)), 1e-14, "falling");
  EXPECT_NEAR(angle_of(*tangent(*t, 0.15)), -z.theta, kAngleTol);
}

TEST(TerrainZigzag, PeaksAreConvexValleysConcave) {
  const double th = deg(30), r = 0.1;
  const Vec2 up = dir(th), down = dir(-th), flat = Vec2::UnitX();
  {
    const double d = 0.05, T = 2 * r + d;
    const auto t = compile(ZigzagSpec{th, r, d});
    // Window [−T, T): gap→rising corner at kT (concave), peak at kT + r (convex),
    // falling→gap corner at kT + 2r (concave).
    std::vector<VertexRef> want;
    for (int k = -1; k <= 0; ++k) {
      const double x0 = k * T;
      want.push_back({{x0, 0}, flat, up, true});
      want.push_back({{x0 + r, r * std::tan(th)}, up, down, false});
      want.push_back({{x0 + 2 * r, 0}, down, flat, true});
    }
    const auto got = vertices(*t, -T, T - 1e-9);
    expect_vertices(got, want);
    // The pieces on either side of the peak are the rising and the falling face.
    for (const Vertex& v : got) {
      if (v.concave) continue;
      EXPECT_EQ(zigzag_face(v.piece_in), ZigzagFace::rising);
      EXPECT_EQ(zigzag_face(v.piece_out), ZigzagFace::falling);
    }
    for (const Vertex& v : got) {
      if (v.concave && v.t_in.y() < 0) {
        EXPECT_EQ(zigzag_face(v.piece_out), ZigzagFace::gap);
      }
    }
  }
  {
    // No gap: the valleys are V corners (falling → rising), concave.
    const auto t = compile(ZigzagSpec{th, r, 0.0});
    const std::vector<VertexRef> want = {{{0, 0}, down, up, true},
                                         {{r, r * std::tan(th)}, up, down, false},
                                         {{2 * r, 0}, down, up, true}};
    expect_vertices(vertices(*t, -1e-9, 2 * r + 1e-9), want);
  }
}

TEST(TerrainZigzag, ClearanceOfPointsAndSegments) {
  const double th = deg(30), r = 0.1, tt = std::tan(th), H = r * tt;
  const auto gapped = compile(ZigzagSpec{th, r, 0.05});
  const auto v = compile(ZigzagSpec{th, r, 0.0});
  const Vec2 n_rise(-std::sin(th), std::cos(th));
  // Above a peak the nearest boundary point is the peak itself.
  EXPECT_NEAR(clearance(*gapped, Vec2(r, H + 0.013)), 0.013, 1e-14);
  // Below a peak, inside: both faces at δ·cos θ.
  EXPECT_NEAR(clearance(*gapped, Vec2(r, H - 0.01)), -0.01 * std::cos(th), 1e-14);
  // Above a V valley: both faces at δ·cos θ.
  EXPECT_NEAR(clearance(*v, Vec2(2 * r, 0.02)), 0.02 * std::cos(th), 1e-14);
  // On the normal of the rising face through an inner point: ±e.
  const Vec2 foot(0.04, 0.04 * tt);
  EXPECT_NEAR(clearance(*gapped, Vec2(foot + 0.006 * n_rise)), 0.006, 1e-14);
  EXPECT_NEAR(clearance(*gapped, Vec2(foot - 0.006 * n_rise)), -0.006, 1e-14);
  // Over a gap, near its middle: the height.
  EXPECT_NEAR(clearance(*gapped, Vec2(2 * r + 0.025, 0.004)), 0.004, 1e-14);
  // Segments: level over the peak (clear by δ, or entering to depth δ at the peak).
  EXPECT_NEAR(clearance(*gapped, Segment{{r - 0.03, H + 0.002}, {r + 0.04, H + 0.002}}), 0.002,
              1e-14);
  EXPECT_NEAR(clearance(*gapped, Segment{{r - 0.03, H - 0.002}, {r + 0.04, H - 0.002}}), -0.002,
              1e-14);
  // Parallel to the rising face at distance e, projecting inside it.
  const Segment par{Vec2(0.02, 0.02 * tt) + 0.005 * n_rise, Vec2(0.07, 0.07 * tt) + 0.005 * n_rise};
  EXPECT_NEAR(clearance(*gapped, par), 0.005, 1e-14);
  // From above the face into the solid: the deepest vertical depth is at the inner end.
  const Segment into{{0.03, 0.03 * tt + 0.01}, {0.06, 0.06 * tt - 0.007}};
  EXPECT_NEAR(clearance(*gapped, into), -0.007, 1e-14);
}

TEST(TerrainZigzag, RejectsBadSpecs) {
  for (double a : {0.0, -0.1, kPi / 2, 2.0, kNaN})
    expect_rejected(ZigzagSpec{a, 0.1, 0.05}, "terrain.angle");
  for (double r : {0.0, -0.1, kNaN, kInf})
    expect_rejected(ZigzagSpec{deg(30), r, 0.05}, "terrain.half_base");
  for (double d : {-0.01, kNaN, kInf}) expect_rejected(ZigzagSpec{deg(30), 0.1, d}, "terrain.gap");
  EXPECT_NO_THROW((void)compile(ZigzagSpec{deg(30), 0.1, 0.0}));
}

// ---------------------------------------------------------------------------------------------
// zigzag_fourier

// The Fourier integrals of the piecewise zig-zag, by composite 20-point Gauss–Legendre
// quadrature of each linear piece (a fraction of a wavelength per panel, so every panel is
// integrated to rounding): a0 = (1/T)∫h, a_n = (2/T)∫h·cos(nωx), b_n = (2/T)∫h·sin(nωx), ω = 2π/T.
struct QuadratureSeries {
  std::vector<double> a, b;
  double omega;
};

double panels_integral(const std::function<double(double)>& f, double lo, double hi, int panels) {
  using boost::math::quadrature::gauss;
  double sum = 0;
  for (int i = 0; i < panels; ++i) {
    const double a = lo + (hi - lo) * i / panels, b = lo + (hi - lo) * (i + 1) / panels;
    sum += gauss<double, 20>::integrate(f, a, b);
  }
  return sum;
}

QuadratureSeries fourier_by_quadrature(double theta, double r, double d, int N) {
  const double T = 2 * r + d, w = 2 * kPi / T, t = std::tan(theta);
  const auto integral = [&](const std::function<double(double)>& weight, int n) {
    const int panels = 4 + n;
    const double i1 = panels_integral([&](double x) { return x * t * weight(x); }, 0.0, r, panels);
    const double i2 =
        panels_integral([&](double x) { return (2 * r - x) * t * weight(x); }, r, 2 * r, panels);
    return i1 + i2;  // the gap contributes nothing: h = 0 there
  };
  QuadratureSeries q;
  q.omega = w;
  q.a.assign(N + 1, 0.0);
  q.b.assign(N + 1, 0.0);
  q.a[0] = integral([](double) { return 1.0; }, 0) / T;
  for (int n = 1; n <= N; ++n) {
    q.a[n] = 2 / T * integral([&](double x) { return std::cos(n * w * x); }, n);
    q.b[n] = 2 / T * integral([&](double x) { return std::sin(n * w * x); }, n);
  }
  return q;
}

// h, h′, h″ of a truncated series evaluated term by term.
Jet series_jet(const std::vector<double>& a, const std::vector<double>& b, double w, double x) {
  Jet j{a[0], 0, 0};
  for (std::size_t n = 1; n < a.size(); ++n) {
    const double k = w * static_cast<double>(n), c = std::cos(k * x), s = std::sin(k * x);
    j.h += a[n] * c + b[n] * s;
    j.dh += k * (b[n] * c - a[n] * s);
    j.d2h += -k * k * (a[n] * c + b[n] * s);
  }
  return j;
}

TEST(TerrainZigzagFourier, CoefficientsAreTheFourierIntegralsOfTheZigzag) {
  const double cases[][4] = {{30, 0.1, 0.05, 25},
                             {30, 0.1, 0.0, 25},
                             {55, 0.03, 0.2, 40},
                             {12, 0.4, 0.013, 10},
                             {80, 0.05, 0.05, 5}};
  for (const auto& c : cases) {
    const double th = deg(c[0]), r = c[1], d = c[2];
    const int N = static_cast<int>(c[3]);
    const auto s = zigzag_fourier_series(th, r, d, N);
    const auto q = fourier_by_quadrature(th, r, d, N);
    const double scale = r * std::tan(th);  // the peak height
    ASSERT_EQ(s.a.size(), static_cast<std::size_t>(N + 1));
    ASSERT_EQ(s.b.size(), static_cast<std::size_t>(N + 1));
    EXPECT_NEAR(s.omega, q.omega, 1e-12 * q.omega);
    EXPECT_EQ(s.b[0], 0.0);
    for (int n = 0; n <= N; ++n) {
      EXPECT_NEAR(s.a[n], q.a[n], 1e-13 * scale) << "a_" << n << " θ=" << c[0] << " d=" << d;
      EXPECT_NEAR(s.b[n], q.b[n], 1e-13 * scale) << "b_" << n << " θ=" << c[0] << " d=" << d;
    }
    // The mean is the triangle's area over the period: r²·tan θ/T.
    EXPECT_NEAR(s.a[0], r * r * std::tan(th) / (2 * r + d), 1e-15);
  }
}

TEST(TerrainZigzagFourier, NoGapIsTheClassicTriangleWave) {
  // docs/model.md §6: with d = 0, h = r·tan θ/2 − (4·r·tan θ/π²)·Σ_{odd n ≤ N} cos(2πnx/2r)/n².
  const double th = deg(30), r = 0.1, t = std::tan(th);
  for (int N : {1, 2, 7, 15}) {
    const auto terrain = compile(ZigzagFourierSpec{th, r, 0.0, N});
    EXPECT_EQ(terrain->kind(), TerrainKind::zigzag_fourier);
    const auto h = [&](double x) {
      double s = 0;
      for (int n = 1; n <= N; n += 2) s += std::cos(2 * kPi * n * x / (2 * r)) / (n * n);
      return r * t / 2 - 4 * r * t / (kPi * kPi) * s;
    };
    const auto dh = [&](double x) {
      double s = 0;
      for (int n = 1; n <= N; n += 2)
        s += -std::sin(2 * kPi * n * x / (2 * r)) * (2 * kPi / (2 * r)) / n;
      return -4 * r * t / (kPi * kPi) * s;
    };
    const auto d2h = [&](double x) {
      double s = 0;
      for (int n = 1; n <= N; n += 2)
        s += -std::cos(2 * kPi * n * x / (2 * r)) * std::pow(2 * kPi / (2 * r), 2);
      return -4 * r * t / (kPi * kPi) * s;
    };
    const GraphRef ref{h, dh, d2h};
    for (double x = -0.31; x < 0.31; x += 0.0137) expect_graph(*terrain, ref, x);
    // Even harmonics and sine terms vanish.
    const auto s = zigzag_fourier_series(th, r, 0.0, N);
    for (int n = 1; n <= N; ++n) {
      EXPECT_NEAR(s.b[n], 0.0, 1e-16) << n;
      if (n % 2 == 0) {
        EXPECT_NEAR(s.a[n], 0.0, 1e-16) << n;
      }
    }
    EXPECT_TRUE(vertices(*terrain, -1, 1).empty()) << "a finite series is smooth";
  }
}

TEST(TerrainZigzagFourier, HeightSlopeCurvatureFromTheQuadratureSeries) {
  const double th = deg(40), r = 0.08, d = 0.07;
  const int N = 12;
  const auto terrain = compile(ZigzagFourierSpec{th, r, d, N});
  const auto q = fourier_by_quadrature(th, r, d, N);
  const GraphRef ref{[&](double x) { return series_jet(q.a, q.b, q.omega, x).h; },
                     [&](double x) { return series_jet(q.a, q.b, q.omega, x).dh; },
                     [&](double x) { return series_jet(q.a, q.b, q.omega, x).d2h; }};
  for (double x = -0.5; x < 0.5; x += 0.0191) {
    expect_graph(*terrain, ref, x);
    expect_derivatives_match_differences(*terrain, x);
  }
}

// The largest error against the zig-zag shrinks like 1/N (docs/model.md §7). With d = 0 it is
// reached at the corners, where every cosine is ±1: (4·r·tan θ/π²)·Σ_{odd n > N} 1/n² ≈ 2·r·tan
// θ/(π²·N).
TEST(TerrainZigzagFourier, MaximalErrorShrinksLikeOneOverN) {
  const double th = deg(30), r = 0.1;
  for (double d : {0.0, 0.05, 0.13}) {
    const ZigzagRef z{th, r, d};
    std::vector<double> xs;
    for (int i = 0; i <= 4000; ++i) xs.push_back(z.T() * i / 4000.0);
    for (double x : {0.0, r, 2 * r}) xs.push_back(x);
    const auto max_error = [&](int N) {
      const auto t = compile(ZigzagFourierSpec{th, r, d, N});
      double e = 0;
      for (double x : xs) e = std::max(e, std::abs(*height(*t, x) - z.h(x)));
      return e;
    };
    double prev = 0;
    for (int N : {40, 80, 160, 320}) {
      const double e = max_error(N);
      if (d == 0.0) {
        // Σ_{odd n > N} 1/n² = π²/8 − Σ_{odd n ≤ N} 1/n².
        double head = 0;
        for (int n = 1; n <= N; n += 2) head += 1.0 / (double(n) * n);
        const double tail = kPi * kPi / 8 - head;
        EXPECT_NEAR(e, 4 * r * std::tan(th) / (kPi * kPi) * tail, 1e-12) << "N = " << N;
        EXPECT_NEAR(e * N, 2 * r * std::tan(th) / (kPi * kPi),
                    0.05 * 2 * r * std::tan(th) / (kPi * kPi))
            << "N = " << N;
      }
      if (prev > 0) {
        const double ratio = prev / e;
        EXPECT_GT(ratio, d == 0.0 ? 1.85 : 1.5) << "d = " << d << ", N = " << N;
        EXPECT_LT(ratio, d == 0.0 ? 2.15 : 2.6) << "d = " << d << ", N = " << N;
      }
      prev = e;
    }
  }
}

TEST(TerrainZigzagFourier, RejectsBadSpecs) {
  for (int n : {0, -3})
    expect_rejected(ZigzagFourierSpec{deg(30), 0.1, 0.05, n}, "terrain.harmonics");
  expect_rejected(ZigzagFourierSpec{deg(95), 0.1, 0.05, 5}, "terrain.angle");
  expect_rejected(ZigzagFourierSpec{deg(30), -0.1, 0.05, 5}, "terrain.half_base");
  expect_rejected(ZigzagFourierSpec{deg(30), 0.1, -0.05, 5}, "terrain.gap");
}

// ---------------------------------------------------------------------------------------------
// sinusoid

TEST(TerrainSinusoid, HeightSlopeCurvatureAndClearance) {
  const double A = 0.02, T = 0.4, phi = 0.3, B = 0.01, w = 2 * kPi / T;
  const auto t = compile(SinusoidSpec{A, T, phi, B});
  EXPECT_EQ(t->kind(), TerrainKind::sinusoid);
  const GraphRef ref{[&](double x) { return A * std::sin(w * x + phi) + B; },
                     [&](double x) { return A * w * std::cos(w * x + phi); },
                     [&](double x) { return -A * w * w * std::sin(w * x + phi); }};
  for (double x = -0.9; x < 0.9; x += 0.0317) {
    expect_graph(*t, ref, x);
    expect_derivatives_match_differences(*t, x);
  }
  EXPECT_TRUE(vertices(*t, -1, 1).empty());
  // A crest at ωx + φ = π/2 has curvature −A·ω², a trough +A·ω².
  const double crest = (kPi / 2 - phi) / w, trough = (3 * kPi / 2 - phi) / w;
  EXPECT_NEAR(*curvature(*t, crest), -A * w * w, 1e-12);
  EXPECT_NEAR(*curvature(*t, trough), A * w * w, 1e-12);
  // Above a crest the crest is nearest; below a trough (inside) the trough is nearest, and above
  // a trough too while closer than the radius of curvature 1/(A·ω²) ≈ 0.2 m.
  EXPECT_NEAR(clearance(*t, Vec2(crest, A + B + 0.03)), 0.03, 1e-12);
  EXPECT_NEAR(clearance(*t, Vec2(trough, B - A - 0.03)), -0.03, 1e-12);
  EXPECT_NEAR(clearance(*t, Vec2(trough, B - A + 0.004)), 0.004, 1e-12);
  // A level segment over the crest: clear by δ, or entering to depth δ.
  EXPECT_NEAR(clearance(*t, Segment{{crest - 0.05, A + B + 0.002}, {crest + 0.03, A + B + 0.002}}),
              0.002, 1e-12);
  EXPECT_NEAR(clearance(*t, Segment{{crest - 0.05, A + B - 0.002}, {crest + 0.03, A + B - 0.002}}),
              -0.002, 1e-12);
}

// A segment leaving the curve just before an inflection, a little steeper than the curve there:
// the curve, steepening until the inflection, rises above it and falls back below, all within a
// few millimetres — less than one sampling step. The deepest point is found here by dense
// sampling of y_s − h.
TEST(TerrainSinusoid, SegmentDippingIntoTheCurveNearAnInflection) {
  const double A = 0.05, T = 0.28, w = 2 * kPi / T;
  const auto t = compile(SinusoidSpec{A, T, 0.0, 0.0});
  const auto h = [&](double x) { return A * std::sin(w * x); };
  const auto dh = [&](double x) { return A * w * std::cos(w * x); };
  for (double x0 : {-8e-4, -2e-3, -3e-4}) {
    const double m = dh(x0) + 0.3 * (dh(0.0) - dh(x0));
    const Vec2 a(x0, h(x0)), b(x0 + 0.02, h(x0) + 0.02 * m);
    double deepest = 0;
    for (int i = 0; i <= 200000; ++i) {
      const double x = x0 + 0.02 * i / 200000.0;
      deepest = std::min(deepest, a.y() + m * (x - x0) - h(x));
    }
    ASSERT_LT(deepest, -1e-12) << "the premise: the segment enters the solid";
    EXPECT_NEAR(clearance(*t, Segment{a, b}), deepest, 1e-12 + 1e-6 * std::abs(deepest))
        << "x0 = " << x0;
  }
}

// The closed-form least height of a line above the sinusoid, against dense sampling refined by
// ternary search about the lowest sample (an independent minimiser): random sinusoids, lines
// shallow (interior minima) and steep (least at an end).
TEST(TerrainSinusoid, LeastHeightOfALineAboveTheGraphIsTheSampledMinimum) {
  constexpr double kLeastTol = 1e-13;  // m: the minimiser's and the closed form's rounding
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int interior = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const double A = 0.005 + 0.05 * u(rng), T = 0.05 + 0.5 * u(rng);
    const double phi = 6 * u(rng) - 3, B = 0.02 * u(rng), w = 2 * kPi / T;
    const auto t = compile(SinusoidSpec{A, T, phi, B});
    const double lo = 2 * u(rng) - 1, hi = lo + 0.6 * u(rng);
    const double m = (trial % 4 == 0 ? 3.0 : 1.2) * A * w * (2 * u(rng) - 1);
    const double x0 = lo + (hi - lo) * u(rng), y0 = B + 0.1 * u(rng) - 0.05;
    const auto g = [&](double x) { return y0 + m * (x - x0) - (A * std::sin(w * x + phi) + B); };
    constexpr int kSamples = 20000;
    int best = 0;
    for (int i = 1; i <= kSamples; ++i)
      if (g(lo + (hi - lo) * i / kSamples) < g(lo + (hi - lo) * best / kSamples)) best = i;
    double a = lo + (hi - lo) * std::max(best - 1, 0) / kSamples;
    double b = lo + (hi - lo) * std::min(best + 1, kSamples) / kSamples;
    for (int it = 0; it < 200; ++it) {
      const double p = a + (b - a) / 3, q = b - (b - a) / 3;
      (g(p) < g(q) ? b : a) = g(p) < g(q) ? q : p;
    }
    const double want = std::min({g(lo), g(hi), g(0.5 * (a + b))});
    if (best > 0 && best < kSamples) ++interior;
    const auto got = t->least_above_graph(y0, m, x0, lo, hi);
    ASSERT_TRUE(got.has_value());
    EXPECT_NEAR(*got, want, kLeastTol)
        << "trial " << trial << ": A = " << A << ", T = " << T << ", m = " << m;
  }
  EXPECT_GT(interior, 100) << "the premise: many lines are least inside the range";
}

TEST(TerrainSinusoid, RejectsBadSpecs) {
  expect_rejected(SinusoidSpec{-0.01, 0.4, 0, 0}, "terrain.amplitude");
  expect_rejected(SinusoidSpec{kNaN, 0.4, 0, 0}, "terrain.amplitude");
  for (double T : {0.0, -0.4, kInf}) expect_rejected(SinusoidSpec{0.02, T, 0, 0}, "terrain.period");
  expect_rejected(SinusoidSpec{0.02, 0.4, kNaN, 0}, "terrain.phase");
  expect_rejected(SinusoidSpec{0.02, 0.4, 0, kInf}, "terrain.offset");
  EXPECT_NO_THROW((void)compile(SinusoidSpec{0.0, 0.4, 0, 0}));  // a flat sinusoid is allowed
}

// ---------------------------------------------------------------------------------------------
// cylinders

// Half-discs on y = 0: h = sqrt(r² − (x − c)²) over a disc, 0 between.
struct DiscsRef {
  std::vector<Disc> discs;
  const Disc* at(double x) const {
    for (const Disc& d : discs)
      if (std::abs(x - d.centre) < d.radius) return &d;
    return nullptr;
  }
  double h(double x) const {
    const Disc* d = at(x);
    return d ? std::sqrt(d->radius * d->radius - (x - d->centre) * (x - d->centre)) : 0.0;
  }
  double dh(double x) const {
    const Disc* d = at(x);
    return d ? -(x - d->centre) / h(x) : 0.0;
  }
  double d2h(double x) const {
    const Disc* d = at(x);
    return d ? -d->radius * d->radius / std::pow(h(x), 3) : 0.0;
  }
};

DiscsRef periodic(double r, double gap, int k0, int k1) {
  DiscsRef ref;
  for (int k = k0; k <= k1; ++k) ref.discs.push_back({k * (2 * r + gap), r});
  return ref;
}

TEST(TerrainCylinders, PeriodicDiscsHeightSlopeCurvatureNormal) {
  const double r = 0.05, gap = 0.1;
  const auto t = compile(CylindersSpec{r, gap, {}});
  EXPECT_EQ(t->kind(), TerrainKind::cylinders);
  const DiscsRef ref = periodic(r, gap, -5, 5);
  const GraphRef g{[&](double x) { return ref.h(x); }, [&](double x) { return ref.dh(x); },
                   [&](double x) { return ref.d2h(x); }};
  for (double x = -0.6; x < 0.6; x += 0.0123) {
    if (std::abs(std::remainder(x, 2 * r + gap)) > r - 1e-3 &&
        std::abs(std::remainder(x, 2 * r + gap)) < r + 1e-3)
      continue;  // steep near the corners: checked with the vertices
    expect_graph(*t, g, x);
    if (ref.at(x)) {
      // On a disc: curvature −1/r, normal along the radius.
      const Disc* d = ref.at(x);
      EXPECT_NEAR(*curvature(*t, x), -1.0 / r, 1e-9);
      expect_vec_near(*normal(*t, x), (Vec2(x, ref.h(x)) - Vec2(d->centre, 0)) / r, 1e-12,
                      "radial");
      if (std::abs(x - d->centre) < 0.6 * r) expect_derivatives_match_differences(*t, x);
    }
  }
  // Corners with the ground: concave; the disc's tangent is vertical there.
  const std::vector<VertexRef> want = {{{-r, 0}, Vec2::UnitX(), Vec2::UnitY(), true},
                                       {{r, 0}, -Vec2::UnitY(), Vec2::UnitX(), true},
                                       {{2 * r + gap - r, 0}, Vec2::UnitX(), Vec2::UnitY(), true},
                                       {{2 * r + gap + r, 0}, -Vec2::UnitY(), Vec2::UnitX(), true}};
  expect_vertices(vertices(*t, -r - 1e-9, 3 * r + gap + 1e-9), want);
}

TEST(TerrainCylinders, TouchingDiscsMeetInAConcaveCusp) {
  const double r = 0.04;
  const auto t = compile(CylindersSpec{r, 0.0, {}});
  const auto vs = vertices(*t, -1e-9, 2 * r + 1e-9);
  ASSERT_EQ(vs.size(), 1u);
  expect_vec_near(vs[0].point, Vec2(r, 0), kGeometryTol, "cusp");
  expect_vec_near(vs[0].t_in, -Vec2::UnitY(), 1e-12, "cusp t_in");
  expect_vec_near(vs[0].t_out, Vec2::UnitY(), 1e-12, "cusp t_out");
  EXPECT_TRUE(vs[0].concave);
}

TEST(TerrainCylinders, ListedDiscsOfDifferentRadii) {
  // Given out of order; the last two touch at x = 0.4.
  const CylindersSpec spec{0.05, 0.1, {{0.3, 0.1}, {0.0, 0.05}, {0.5, 0.1}}};
  const auto t = compile(spec);
  const DiscsRef ref{{{0.0, 0.05}, {0.3, 0.1}, {0.5, 0.1}}};
  const GraphRef g{[&](double x) { return ref.h(x); }, [&](double x) { return ref.dh(x); },
                   [&](double x) { return ref.d2h(x); }};
  for (double x : {-0.5, -0.03, 0.0, 0.02, 0.1, 0.19, 0.25, 0.3, 0.38, 0.45, 0.55, 0.7, 3.0})
    expect_graph(*t, g, x);
  EXPECT_NEAR(*curvature(*t, 0.33), -1.0 / 0.1, 1e-9);
  const std::vector<VertexRef> want = {{{-0.05, 0}, Vec2::UnitX(), Vec2::UnitY(), true},
                                       {{0.05, 0}, -Vec2::UnitY(), Vec2::UnitX(), true},
                                       {{0.2, 0}, Vec2::UnitX(), Vec2::UnitY(), true},
                                       {{0.4, 0}, -Vec2::UnitY(), Vec2::UnitY(), true},
                                       {{0.6, 0}, -Vec2::UnitY(), Vec2::UnitX(), true}};
  expect_vertices(vertices(*t, -1, 1), want);
}

TEST(TerrainCylinders, ClearanceAgainstArcs) {
  const double r = 0.05, gap = 0.2;
  const auto t = compile(CylindersSpec{r, gap, {}});
  // Above the top, and inside under it: the arc is r − y away.
  EXPECT_NEAR(clearance(*t, Vec2(0, r + 0.02)), 0.02, 1e-14);
  EXPECT_NEAR(clearance(*t, Vec2(0, 0.03)), -(r - 0.03), 1e-14);
  // On a radius at 60°: ±e.
  const Vec2 u = dir(deg(60));
  EXPECT_NEAR(clearance(*t, Vec2((r + 0.01) * u)), 0.01, 1e-14);
  EXPECT_NEAR(clearance(*t, Vec2((r - 0.01) * u)), -0.01, 1e-14);
  // Over the middle of a gap, low: the ground.
  EXPECT_NEAR(clearance(*t, Vec2(r + gap / 2, 0.01)), 0.01, 1e-14);
  // Just beyond a disc's foot, low: nearer to the arc (|p − c| − r) than to the ground (y).
  const Vec2 near_corner(r + 0.003, 0.004);
  EXPECT_NEAR(clearance(*t, near_corner), std::min(near_corner.norm() - r, near_corner.y()), 1e-14);
  EXPECT_LT(near_corner.norm() - r, near_corner.y());
  // A segment on a line at distance r + e from the centre, the foot of the perpendicular (on the
  // upper arc, at 45°) inside it: e.
  const Vec2 m = dir(deg(45)), along = dir(deg(135));
  const Segment tan_seg{Vec2((r + 0.007) * m - 0.02 * along), Vec2((r + 0.007) * m + 0.02 * along)};
  EXPECT_NEAR(clearance(*t, tan_seg), 0.007, 1e-14);
  // A level segment through the disc at height y0: deepest vertical depth r − y0 (at the centre).
  EXPECT_NEAR(clearance(*t, Segment{{-0.1, 0.02}, {0.08, 0.02}}), -(r - 0.02), 1e-14);
  // A level segment just over the top: clear by δ.
  EXPECT_NEAR(clearance(*t, Segment{{-0.1, r + 0.001}, {0.08, r + 0.001}}), 0.001, 1e-14);
}

TEST(TerrainCylinders, RejectsBadSpecs) {
  for (double r : {0.0, -0.05, kNaN}) expect_rejected(CylindersSpec{r, 0.1, {}}, "terrain.radius");
  for (double g : {-0.01, kNaN}) expect_rejected(CylindersSpec{0.05, g, {}}, "terrain.gap");
  // Discs are named by their place in the list as written, whatever their order along x.
  expect_rejected(CylindersSpec{0.05, 0.1, {{0.0, 0.05}, {0.3, -0.1}}}, "terrain.discs[1].radius");
  expect_rejected(CylindersSpec{0.05, 0.1, {{0.3, -0.1}, {0.0, 0.05}}}, "terrain.discs[0].radius");
  expect_rejected(CylindersSpec{0.05, 0.1, {{kNaN, 0.05}}}, "terrain.discs[0].centre");
  expect_rejected(CylindersSpec{0.05, 0.1, {{0.5, 0.05}, {kNaN, 0.05}, {0.0, 0.05}}},
                  "terrain.discs[1].centre");
  expect_rejected(CylindersSpec{0.05, 0.1, {{0.5, 0.05}, {kInf, 0.05}}}, "terrain.discs[1].centre");
  // Overlapping discs: one of the two that overlap is named (the list's entries 0 and 2 here).
  try {
    (void)compile(CylindersSpec{0.05, 0.1, {{0.2, 0.1}, {0.9, 0.05}, {0.0, 0.15}}});
    ADD_FAILURE() << "overlapping discs accepted";
  } catch (const SpecError& e) {
    EXPECT_TRUE(e.field() == "terrain.discs[0]" || e.field() == "terrain.discs[2]") << e.what();
  }
  EXPECT_NO_THROW((void)compile(CylindersSpec{0.05, 0.1, {{0.0, 0.1}, {0.2, 0.1}}}));  // touching
}

// Touching discs written in decimal: 0.1 + 0.2 and 0.5 − 0.2 differ in the last bit, which is no
// overlap a person meant; they meet in one concave cusp.
TEST(TerrainCylinders, TouchingDiscsWrittenInDecimal) {
  const CylindersSpec spec{0.05, 0.1, {{0.1, 0.2}, {0.5, 0.2}}};
  ASSERT_NE(0.1 + 0.2, 0.5 - 0.2);  // the premise: the two ends differ by rounding
  std::shared_ptr<const Terrain> t;
  ASSERT_NO_THROW(t = compile(spec));
  const auto vs = vertices(*t, 0.2, 0.4);
  ASSERT_EQ(vs.size(), 1u);
  expect_vec_near(vs[0].point, Vec2(0.3, 0.0), kGeometryTol, "cusp");
  EXPECT_TRUE(vs[0].concave);
  EXPECT_NEAR(*height(*t, 0.3), 0.0, 1e-7);  // sqrt of a rounding-sized r² − u²
  EXPECT_NEAR(*height(*t, 0.25), std::sqrt(0.04 - 0.15 * 0.15), kGeometryTol);
}

// ---------------------------------------------------------------------------------------------
// polyline: steps and stairs

TEST(TerrainPolyline, StepHeightsSidesAndVertices) {
  const PolylineSpec spec{{{-1.0, 0.0}, {0.2, 0.0}, {0.2, 0.05}, {1.0, 0.05}}};
  const auto t = compile(spec);
  EXPECT_EQ(t->kind(), TerrainKind::polyline);
  EXPECT_EQ(t->x_min(), -1.0);
  EXPECT_EQ(t->x_max(), 1.0);
  EXPECT_NEAR(*height(*t, 0.1), 0.0, kGeometryTol);
  EXPECT_NEAR(*height(*t, 0.3), 0.05, kGeometryTol);
  // On the vertical face the surface is its top; one-sided quantities come from either tread.
  EXPECT_NEAR(*height(*t, 0.2), 0.05, kGeometryTol);
  EXPECT_NEAR(surface(*t, 0.2, Side::left)->h, 0.0, kGeometryTol);
  EXPECT_NEAR(surface(*t, 0.2, Side::right)->h, 0.05, kGeometryTol);
  expect_vec_near(*normal(*t, 0.2, Side::left), Vec2::UnitY(), 1e-15, "lower tread");
  // Beyond the ends there is no terrain.
  EXPECT_FALSE(height(*t, 1.0001).has_value());
  EXPECT_FALSE(height(*t, -1.0001).has_value());
  EXPECT_FALSE(surface(*t, 2.0).has_value());
  // Vertices: the cliff at the start (convex), the step's bottom (concave) and top (convex), the
  // cliff at the end (convex).
  const Vec2 up = Vec2::UnitY(), down = -Vec2::UnitY(), fwd = Vec2::UnitX();
  const std::vector<VertexRef> want = {{{-1.0, 0.0}, up, fwd, false},
                                       {{0.2, 0.0}, fwd, up, true},
                                       {{0.2, 0.05}, up, fwd, false},
                                       {{1.0, 0.05}, fwd, down, false}};
  const auto got = vertices(*t, -2, 2);
  expect_vertices(got, want);
  // The riser's outward normal (its tangent rotated counter-clockwise) points to −x.
  expect_vec_near(perp(got[1].t_out), -Vec2::UnitX(), 1e-15, "riser normal");
}

TEST(TerrainPolyline, StairsAndSlopedFaces) {
  // Three steps of rise 0.05 and run 0.1, then a 30° ramp down and a flat.
  const double rise = 0.05, run = 0.1, th = deg(30);
  const double ramp_end = 0.3 + 0.15 / std::tan(th);
  const PolylineSpec spec{{{-0.5, 0.0},
                           {0.0, 0.0},
                           {0.0, rise},
                           {run, rise},
                           {run, 2 * rise},
                           {2 * run, 2 * rise},
                           {2 * run, 3 * rise},
                           {0.3, 3 * rise},
                           {ramp_end, 0.0},
                           {1.0, 0.0}}};
  const auto t = compile(spec);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(*height(*t, k * run + 0.05), (k + 1) * rise, kGeometryTol);
    EXPECT_NEAR(surface(*t, k * run + 0.05)->dh, 0.0, 1e-15);
  }
  EXPECT_NEAR(*height(*t, 0.3 + 0.1), 3 * rise - 0.1 * std::tan(th), kGeometryTol);
  EXPECT_NEAR(surface(*t, 0.4)->dh, -std::tan(th), 1e-14);
  expect_vec_near(*normal(*t, 0.4), Vec2(std::sin(th), std::cos(th)), 1e-14, "ramp normal");
  const auto vs = vertices(*t, -0.1, 0.9);
  // Each step: a concave bottom corner, then a convex top corner; the ramp's top convex, its foot
  // concave.
  std::vector<std::pair<Vec2, bool>> want;
  for (int k = 0; k < 3; ++k) {
    want.push_back({Vec2(k * run, k * rise), true});
    want.push_back({Vec2(k * run, (k + 1) * rise), false});
  }
  want.push_back({Vec2(0.3, 3 * rise), false});
  want.push_back({Vec2(ramp_end, 0.0), true});
  ASSERT_EQ(vs.size(), want.size());
  for (std::size_t i = 0; i < vs.size(); ++i) {
    expect_vec_near(vs[i].point, want[i].first, kGeometryTol, "stairs vertex " + std::to_string(i));
    EXPECT_EQ(vs[i].concave, want[i].second) << i;
  }
  // Collinear points make no vertex.
  const auto straight = compile(PolylineSpec{{{0, 0}, {0.1, 0.1}, {0.3, 0.3}}});
  EXPECT_TRUE(vertices(*straight, 0.01, 0.29).empty());
}

TEST(TerrainPolyline, ClearanceNearAVerticalFace) {
  const auto t = compile(PolylineSpec{{{-1.0, 0.0}, {0.2, 0.0}, {0.2, 0.05}, {1.0, 0.05}}});
  // In front of the riser, closer to it than to the ground.
  EXPECT_NEAR(clearance(*t, Vec2(0.19, 0.03)), 0.01, 1e-14);
  // Inside the step, closer to the riser than to the top.
  EXPECT_NEAR(clearance(*t, Vec2(0.21, 0.03)), -0.01, 1e-14);
  // Over the top corner, in the corner's normal cone: the corner is nearest.
  EXPECT_NEAR(clearance(*t, Vec2(0.2 - 0.003, 0.05 + 0.004)), 0.005, 1e-14);
  // Off the end: the distance to the end point (no solid beyond).
  EXPECT_NEAR(clearance(*t, Vec2(1.03, 0.09)), 0.05, 1e-14);
  // A segment through the riser below the top: the depth under the upper tread.
  EXPECT_NEAR(clearance(*t, Segment{{0.15, 0.03}, {0.25, 0.03}}), -0.02, 1e-14);
  // A vertical segment in front of the riser: the riser is nearest.
  EXPECT_NEAR(clearance(*t, Segment{{0.195, 0.02}, {0.195, 0.04}}), 0.005, 1e-14);
  // A segment over the top corner, parallel to the 45° diagonal, at distance e from it.
  const Vec2 m = dir(deg(135)), along = dir(deg(45));
  const Vec2 c(0.2, 0.05);
  EXPECT_NEAR(clearance(*t, Segment{c + 0.004 * m - 0.01 * along, c + 0.004 * m + 0.01 * along}),
              0.004, 1e-14);
}

TEST(TerrainPolyline, RejectsBadSpecs) {
  expect_rejected(PolylineSpec{{{0, 0}}}, "terrain.points");
  expect_rejected(PolylineSpec{{}}, "terrain.points");
  expect_rejected(PolylineSpec{{{0, 0}, {kNaN, 0}}}, "terrain.points[1]");
  expect_rejected(PolylineSpec{{{0, 0}, {1, kInf}}}, "terrain.points[1]");
  expect_rejected(PolylineSpec{{{0, 0}, {1, 0}, {0.5, 0}}}, "terrain.points[2]");
  expect_rejected(PolylineSpec{{{0, 0}, {1, 0}, {1, 0}}}, "terrain.points[2]");
  expect_rejected(PolylineSpec{{{0, 0}, {1, 0}, {1, 1}, {1, 2}}}, "terrain.points[3]");
  expect_rejected(PolylineSpec{{{1, 0}, {1, 1}}}, "terrain.points");
  EXPECT_NO_THROW((void)compile(PolylineSpec{{{0, 0}, {1, 0}, {1, 1}, {2, 1}}}));
}

TEST(TerrainSlope, RejectsBadSpecs) {
  for (double a : {kPi / 2, -kPi / 2, 3.0, kNaN, kInf})
    expect_rejected(SlopeSpec{a}, "terrain.angle");
}

}  // namespace
}  // namespace footing

namespace footing {
namespace {

// h‴ from surface() against the hand formula (the sinusoid) or the series of Fourier integrals
// computed here by quadrature (the zig-zag's), and the published bounds of h … h⁗ against a dense
// sampling of those independent references; smooth_jet2 against surface()'s h, h′, h″. The root
// isolation is only as sound as these bounds.
TEST(TerrainAnalytic, ThirdDerivativeIsExactAndTheJetBoundsHold) {
  struct Derivatives {
    double d[5];  // h, h′, h″, h‴, h⁗
  };
  struct Case {
    std::shared_ptr<const Terrain> terrain;
    std::function<Derivatives(double)> ref;
  };
  const SinusoidSpec sin_spec{0.03, 0.25, 0.4, 0.01};
  const double w = 2 * kPi / sin_spec.period;
  std::vector<Case> cases;
  cases.push_back({compile(sin_spec), [&](double x) {
                     const double u = w * x + sin_spec.phase, A = sin_spec.amplitude;
                     return Derivatives{{A * std::sin(u) + sin_spec.offset, A * w * std::cos(u),
                                         -A * w * w * std::sin(u), -A * w * w * w * std::cos(u),
                                         A * w * w * w * w * std::sin(u)}};
                   }});
  const double fourier[][4] = {{30, 0.1, 0.05, 15}, {40, 0.08, 0.07, 12}};
  for (const auto& f : fourier) {
    const int N = static_cast<int>(f[3]);
    const auto q =
        std::make_shared<QuadratureSeries>(fourier_by_quadrature(deg(f[0]), f[1], f[2], N));
    cases.push_back({compile(ZigzagFourierSpec{deg(f[0]), f[1], f[2], N}), [q](double x) {
                       Derivatives r{{q->a[0], 0, 0, 0, 0}};
                       for (std::size_t n = 1; n < q->a.size(); ++n) {
                         const double k = q->omega * static_cast<double>(n);
                         const double c = std::cos(k * x), s = std::sin(k * x);
                         const double even = q->a[n] * c + q->b[n] * s,
                                      odd = q->b[n] * c - q->a[n] * s;
                         r.d[0] += even, r.d[1] += k * odd, r.d[2] -= k * k * even;
                         r.d[3] -= k * k * k * odd, r.d[4] += k * k * k * k * even;
                       }
                       return r;
                     }});
  }
  for (const Case& c : cases) {
    const Terrain& t = *c.terrain;
    const JetBounds jb = t.smooth_bounds();
    double most[5] = {0, 0, 0, 0, 0}, h_lo = kInf, h_hi = -kInf;
    for (double x = -0.7; x < 0.7; x += 1.3e-4) {
      const Jet j = *surface(t, x);
      const Derivatives r = c.ref(x);
      EXPECT_NEAR(j.d3h, r.d[3], 1e-9 * (1 + jb.d3)) << to_string(t.kind()) << " x = " << x;
      // The jet without h‴ is the same h, h′ and h″, to the bit.
      const Jet j2 = t.smooth_jet2(x);
      EXPECT_TRUE(j2.h == j.h && j2.dh == j.dh && j2.d2h == j.d2h)
          << to_string(t.kind()) << " x = " << x;
      h_lo = std::min(h_lo, r.d[0]), h_hi = std::max(h_hi, r.d[0]);
      for (int k = 1; k < 5; ++k) most[k] = std::max(most[k], std::abs(r.d[k]));
    }
    const auto slack = [](double bound) { return bound * (1 + 1e-9); };
    EXPECT_GE(h_lo, jb.h_lo - 1e-12) << to_string(t.kind());
    EXPECT_LE(h_hi, jb.h_hi + 1e-12) << to_string(t.kind());
    EXPECT_LE(most[1], slack(jb.d1)) << to_string(t.kind());
    EXPECT_LE(most[2], slack(jb.d2)) << to_string(t.kind());
    EXPECT_LE(most[3], slack(jb.d3)) << to_string(t.kind());
    EXPECT_LE(most[4], slack(jb.d4)) << to_string(t.kind());
    // Bounds, not overestimates by orders of magnitude: h⁗'s is reached within a factor 10.
    EXPECT_GT(most[4], jb.d4 / 10) << to_string(t.kind());
  }
}

TEST(TerrainAnalytic, ACircleShownClearMeetsTheTerrainInNoDirectionShownAfterItsCentreMoves) {
  // circle_clear's promise, which a fine sweep's hips rely on: shown with widen δ and margin
  // (2ρ + δ)·δ, a circle of the same radius about any centre less than δ away meets the terrain
  // in none of the directions shown. Checked by dense samples of |X(x) − c′|² − ρ² along the
  // graph for sign changes: 600 random circles near each of three analytic terrains, each moved
  // 0.999·δ in 8 directions. Every other circle passes within −δ to 5δ of a terrain point in a
  // direction asked about, so that the margin decides some.
  const std::vector<std::shared_ptr<const Terrain>> terrains = {
      compile(SinusoidSpec{}), compile(SinusoidSpec{0.08, 0.3, 0.0, 0.0}),
      compile(ZigzagFourierSpec{})};
  std::mt19937 rng(20261218);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  constexpr int kCircles = 600, kMoves = 8, kSamples = 4001;
  for (const auto& terrain : terrains) {
    const Terrain& t = *terrain;
    int shown = 0, not_shown = 0, checked = 0;
    std::vector<Piece> pieces;
    for (int i = 0; i < kCircles; ++i) {
      // A circle passing within a few δ of a terrain point X0 in a direction it is asked about.
      const double x = -0.3 + 0.6 * u01(rng), rho = 0.02 + 0.28 * u01(rng);
      const double delta = 1e-5 * std::pow(100.0, u01(rng)), mid = 2 * kPi * u01(rng),
                   half = 0.05 + 1.5 * u01(rng);
      const double psi = mid + half * (2 * u01(rng) - 1), miss = delta * (6 * u01(rng) - 1);
      const Vec2 near = Vec2(x, *height(t, x)) - (rho + miss) * Vec2(std::cos(psi), std::sin(psi));
      // Or, every other one, about the terrain at x within 1.2ρ in height.
      const Vec2 c = i % 2 ? near : Vec2(x, *height(t, x) + rho * (2 * u01(rng) - 1) * 1.2);
      const auto wanted =
          piece::Directions::around(Vec2(std::cos(mid), std::sin(mid)), Rotation(half), 2e-9);
      t.pieces(c.x() - rho - 2 * delta, c.x() + rho + 2 * delta, pieces);
      ASSERT_EQ(pieces.size(), 1u);
      if (!piece::circle_clear(t, pieces[0], c, rho, wanted, delta, (2 * rho + delta) * delta)) {
        ++not_shown;
        continue;
      }
      ++shown;
      const auto exact =
          piece::Directions::around(Vec2(std::cos(mid), std::sin(mid)), Rotation(half), 0.0);
      for (int k = 0; k < kMoves; ++k) {
        const double phi = 2 * kPi * k / kMoves;
        const Vec2 moved = c + 0.999 * delta * Vec2(std::cos(phi), std::sin(phi));
        const auto g = [&](double xs) {
          return (Vec2(xs, *height(t, xs)) - moved).squaredNorm() - rho * rho;
        };
        double x0 = moved.x() - rho, g0 = g(x0);
        for (int n = 1; n < kSamples; ++n) {
          const double x1 = moved.x() - rho + 2 * rho * n / (kSamples - 1), g1 = g(x1);
          if ((g0 <= 0) != (g1 <= 0)) {
            ++checked;
            const Vec2 d = Vec2(x1, *height(t, x1)) - moved;
            EXPECT_FALSE(exact.contains(d))
                << to_string(t.kind()) << " circle " << i << " moved " << k << " x = " << x1;
          }
          x0 = x1, g0 = g1;
        }
      }
    }
    // Both outcomes, and sign changes (in other directions) to check.
    EXPECT_GT(shown, kCircles / 10) << to_string(t.kind());
    EXPECT_GT(not_shown, kCircles / 10) << to_string(t.kind());
    EXPECT_GT(checked, shown) << to_string(t.kind());
  }
}

// h‴ of a disc's arc, h = √(r² − u²): −3r²u/(r² − u²)^{5/2}.
TEST(TerrainCylinders, ArcThirdDerivativeIsTheHandFormula) {
  const auto t = compile(CylindersSpec{0.05, 0.1, {}});
  for (double u = -0.045; u <= 0.045; u += 0.0037) {
    const double r = 0.05, s = std::sqrt(r * r - u * u);
    const double want = -3 * r * r * u / (s * s * s * s * s);
    EXPECT_NEAR(surface(*t, u)->d3h, want, 1e-12 * (1 + std::abs(want))) << "u = " << u;
  }
}

}  // namespace
}  // namespace footing

// The terrain kinds of docs/model.md §2. Each only says where its pieces are; every query is
// written once over pieces (queries.cpp, piece_geometry.cpp).

#include <algorithm>
#include <cmath>
#include <limits>

#include "footing/error.hpp"
#include "footing/terrain.hpp"
#include "numeric/sin_cos.hpp"
#include "numeric/text.hpp"
#include "robot/validate.hpp"

namespace footing {
namespace {

constexpr double kPi = std::numbers::pi;

Piece line(Vec2 p0, Vec2 p1, long index) {
  Piece p;
  p.kind = PieceKind::line;
  p.p0 = p0;
  p.p1 = p1;
  p.index = index;
  return p;
}

// Whether a piece from x0 to x1 (x0 ≤ x1) reaches into [x_lo, x_hi].
bool overlaps(double x0, double x1, double x_lo, double x_hi) { return x1 >= x_lo && x0 <= x_hi; }

// Appends a piece running left to right (p0.x ≤ p1.x) where it reaches into [x_lo, x_hi].
void keep(const Piece& p, double x_lo, double x_hi, std::vector<Piece>& out) {
  if (overlaps(p.p0.x(), p.p1.x(), x_lo, x_hi)) out.push_back(p);
}

template <class Spec>
class TerrainOf : public Terrain {
 public:
  explicit TerrainOf(Spec s) : spec_(std::move(s)), variant_(spec_) {}
  const TerrainSpec& spec() const override { return variant_; }

 protected:
  Spec spec_;

 private:
  TerrainSpec variant_;
};

// h = y0 + x·tan θ: flat is the case θ = 0. One infinite piece, cut a little wider than the window.
class Straight : public TerrainOf<SlopeSpec> {
 public:
  Straight(SlopeSpec s, bool flat) : TerrainOf(s), flat_(flat), slope_(std::tan(s.angle)) {}
  TerrainKind kind() const override { return flat_ ? TerrainKind::flat : TerrainKind::slope; }
  const TerrainSpec& spec() const override { return flat_ ? flat_spec_ : TerrainOf::spec(); }
  void pieces(double x_lo, double x_hi, std::vector<Piece>& out) const override {
    out.clear();
    // At least 2 m long whatever the window, so that the slope read back from the ends keeps
    // full precision (a 1e-9 m window would leave only its last digits).
    const double a = x_lo - 1.0, b = x_hi + 1.0;
    out.push_back(line({a, a * slope_}, {b, b * slope_}, 0));
  }

 private:
  bool flat_;
  double slope_;
  TerrainSpec flat_spec_ = FlatSpec{};
};

// Triangles (rising face, falling face) and flat gaps, period T = 2r + d.
class Zigzag : public TerrainOf<ZigzagSpec> {
 public:
  explicit Zigzag(ZigzagSpec s)
      : TerrainOf(s), period_(2 * s.half_base + s.gap), peak_(s.half_base * std::tan(s.angle)) {}
  TerrainKind kind() const override { return TerrainKind::zigzag; }
  void pieces(double x_lo, double x_hi, std::vector<Piece>& out) const override {
    out.clear();
    const double r = spec_.half_base;
    const auto k0 = static_cast<long>(std::floor(x_lo / period_)) - 1;
    const auto k1 = static_cast<long>(std::floor(x_hi / period_)) + 1;
    for (long k = k0; k <= k1; ++k) {
      const double x0 = static_cast<double>(k) * period_;
      const Vec2 foot0(x0, 0.0), peak(x0 + r, peak_), foot1(x0 + 2 * r, 0.0);
      const Vec2 next(x0 + period_, 0.0);
      keep(line(foot0, peak, 3 * k), x_lo, x_hi, out);
      keep(line(peak, foot1, 3 * k + 1), x_lo, x_hi, out);
      if (spec_.gap > 0) keep(line(foot1, next, 3 * k + 2), x_lo, x_hi, out);
    }
  }

 private:
  double period_, peak_;
};

// Analytic graphs: one smooth piece over the window.
template <class Spec>
class Analytic : public TerrainOf<Spec> {
 public:
  using TerrainOf<Spec>::TerrainOf;
  void pieces(double x_lo, double x_hi, std::vector<Piece>& out) const override {
    out.clear();
    Piece p;
    p.kind = PieceKind::smooth;
    p.p0 = {x_lo, this->smooth_jet2(x_lo).h};
    p.p1 = {x_hi, this->smooth_jet2(x_hi).h};
    p.index = 0;
    out.push_back(p);
  }
};

class Sinusoid : public Analytic<SinusoidSpec> {
 public:
  explicit Sinusoid(SinusoidSpec s) : Analytic(s), omega_(2 * kPi / s.period) {
    const double a = std::abs(spec_.amplitude), w = omega_;
    bounds_ = {spec_.offset - a, spec_.offset + a,  a * w,           a * w * w,
               a * w * w * w,    a * w * w * w * w, std::atan(a * w)};
  }
  TerrainKind kind() const override { return TerrainKind::sinusoid; }
  Jet smooth_jet(double x) const override {
    const double u = omega_ * x + spec_.phase;
    const auto [s, c] = numeric::sin_cos(u);
    const double a = spec_.amplitude, w = omega_;
    return {a * s + spec_.offset, a * w * c, -a * w * w * s, -a * w * w * w * c};
  }
  // h‴ is one product more: the same jet, without a second virtual call.
  Jet smooth_jet2(double x) const override { return Sinusoid::smooth_jet(x); }
  double sample_step() const override { return spec_.period / 64.0; }
  // g(x) = y0 + m·(x − x0) − h(x) has g″ = a·ω²·sin u (a ≥ 0): its interior minima are where
  // h′ = m, cos u = m/(a·ω), with sin u > 0: u = acos(m/(a·ω)) + 2πk. There h is the same, so g
  // grows with x like the line: the least of them is the first or the last.
  std::optional<double> least_above_graph(double y0, double m, double x0, double lo,
                                          double hi) const override {
    const auto g = [&](double x) { return y0 + m * (x - x0) - smooth_jet(x).h; };
    double least = std::min(g(lo), g(hi));
    const double a = spec_.amplitude, w = omega_, c = m / (a * w);
    if (!(std::abs(c) < 1) || !(hi > lo)) return least;  // g monotone: least at an end
    const double u_min = std::acos(c) - spec_.phase, two_pi = 2 * kPi;
    const double k_lo = std::ceil((w * lo - u_min) / two_pi),
                 k_hi = std::floor((w * hi - u_min) / two_pi);
    for (const double k : {k_lo, k_hi})
      if (k_lo <= k_hi) least = std::min(least, g(std::clamp((u_min + two_pi * k) / w, lo, hi)));
    return least;
  }
  JetBounds smooth_bounds() const override { return bounds_; }

 private:
  double omega_;
  JetBounds bounds_;  // read by every search: computed once
};

class ZigzagFourier : public Analytic<ZigzagFourierSpec> {
 public:
  explicit ZigzagFourier(ZigzagFourierSpec s)
      : Analytic(s), series_(zigzag_fourier_series(s.angle, s.half_base, s.gap, s.harmonics)) {
    // Each harmonic's amplitude |c_n| = hypot(a_n, b_n), times (nω)^k for the k-th derivative.
    bounds_.h_lo = bounds_.h_hi = series_.a[0];
    for (std::size_t n = 1; n < series_.a.size(); ++n) {
      const double c = std::hypot(series_.a[n], series_.b[n]),
                   k = series_.omega * static_cast<double>(n);
      bounds_.h_lo -= c;
      bounds_.h_hi += c;
      bounds_.d1 += c * k;
      bounds_.d2 += c * k * k;
      bounds_.d3 += c * k * k * k;
      bounds_.d4 += c * k * k * k * k;
    }
    bounds_.slope_angle = std::atan(bounds_.d1);
    groups_.assign((series_.a.size() - 1 + 3) / 4, Group{});
    for (std::size_t n = 1; n < series_.a.size(); ++n) {
      const double k = series_.omega * static_cast<double>(n);
      Group& g = groups_[(n - 1) / 4];
      const std::size_t chain = (n - 1) % 4;
      double power = 1;
      for (int d = 0; d < 4; ++d, power *= k) {
        g.a[d][chain / 2][chain % 2] = series_.a[n] * power;
        g.b[d][chain / 2][chain % 2] = series_.b[n] * power;
      }
    }
  }
  TerrainKind kind() const override { return TerrainKind::zigzag_fourier; }
  Jet smooth_jet(double x) const override { return evaluate<true>(x); }
  Jet smooth_jet2(double x) const override { return evaluate<false>(x); }
  double sample_step() const override {
    return 2 * kPi / series_.omega / (16.0 * std::max(4, spec_.harmonics));
  }
  JetBounds smooth_bounds() const override { return bounds_; }

 private:
  // The jet, with h‴ where kThird (else NaN): h, h′ and h″ are the same bits either way.
  template <bool kThird>
  Jet evaluate(double x) const {
    // cos(nωx), sin(nωx) by angle addition from one sine and cosine, in four chains n ≡ 1, 2, 3,
    // 4 (mod 4) each stepped by 4ωx: independent products the processor overlaps, where one chain
    // would wait on every step. Each chain sums its own terms; the sums are added at the end. The
    // chains are the lanes of one vector: each lane does the operations a scalar chain would, in
    // the same order, so the bits are the same as scalar code's, in fewer instructions.
    const auto [s1, c1] = numeric::sin_cos(series_.omega * x);
    const double c2 = c1 * c1 - s1 * s1, s2 = 2 * s1 * c1;
    const double c3 = c2 * c1 - s2 * s1, s3 = s2 * c1 + c2 * s1;
    const double c4 = c2 * c2 - s2 * s2, s4 = 2 * s2 * c2;
    // Chains 1, 2 in one pair of lanes, 3, 4 in the other.
    Pair c[2] = {{c1, c2}, {c3, c4}}, s[2] = {{s1, s2}, {s3, s4}};
    Pair h[2] = {}, d1[2] = {}, d2[2] = {}, d3[2] = {};
    for (const Group& g : groups_) {
      for (int k = 0; k < 2; ++k) {
        h[k] += g.a[0][k] * c[k] + g.b[0][k] * s[k];
        d1[k] += g.b[1][k] * c[k] - g.a[1][k] * s[k];
        d2[k] -= g.a[2][k] * c[k] + g.b[2][k] * s[k];
        if constexpr (kThird) d3[k] -= g.b[3][k] * c[k] - g.a[3][k] * s[k];
        const Pair cn = c[k] * c4 - s[k] * s4;
        s[k] = s[k] * c4 + c[k] * s4;
        c[k] = cn;
      }
    }
    return {series_.a[0] + ((h[0][0] + h[0][1]) + (h[1][0] + h[1][1])),
            (d1[0][0] + d1[0][1]) + (d1[1][0] + d1[1][1]),
            (d2[0][0] + d2[0][1]) + (d2[1][0] + d2[1][1]),
            kThird ? (d3[0][0] + d3[0][1]) + (d3[1][0] + d3[1][1])
                   : std::numeric_limits<double>::quiet_NaN()};
  }

  // Two doubles operated on lane by lane: one packed SSE2 instruction (GCC's vector extension).
  using Pair = double __attribute__((vector_size(2 * sizeof(double))));
  // Harmonics 4g + 1 … 4g + 4 (chain i: 4g + i + 1), their coefficients times (nω)^d for the
  // d-th derivative, d = 0 … 3: chains 1, 2 in the first pair, 3, 4 in the second.
  struct Group {
    Pair a[4][2], b[4][2];  // [d][pair]
  };
  FourierSeries series_;
  JetBounds bounds_;
  std::vector<Group> groups_;  // n = 1 … N, padded with zeros to a multiple of 4
};

// Half-discs standing on y = 0, with flat ground between.
class Cylinders : public TerrainOf<CylindersSpec> {
 public:
  explicit Cylinders(CylindersSpec s) : TerrainOf(std::move(s)) {
    std::sort(spec_.discs.begin(), spec_.discs.end(),
              [](const Disc& a, const Disc& b) { return a.centre < b.centre; });
  }
  TerrainKind kind() const override { return TerrainKind::cylinders; }
  void pieces(double x_lo, double x_hi, std::vector<Piece>& out) const override {
    out.clear();
    if (spec_.discs.empty()) {
      const double r = spec_.radius, pitch = 2 * r + spec_.gap;
      const auto k0 = static_cast<long>(std::floor((x_lo - r) / pitch)) - 1;
      const auto k1 = static_cast<long>(std::ceil((x_hi + r) / pitch)) + 1;
      // Each piece tested by its ends before it is built: most of the margin's are not kept.
      for (long k = k0; k <= k1; ++k) {
        const double c = static_cast<double>(k) * pitch, gap_to = c + pitch - r;
        if (overlaps(c - r, c + r, x_lo, x_hi)) out.push_back(arc(c, r, 2 * k));
        if (spec_.gap > 0 && overlaps(c + r, gap_to, x_lo, x_hi))
          out.push_back(line({c + r, 0}, {gap_to, 0}, 2 * k + 1));
      }
      return;
    }
    // Listed discs: ground (index 2i), disc i (2i + 1), ..., ground after the last.
    double ground_from = std::min(x_lo, spec_.discs.front().centre - spec_.discs.front().radius);
    long i = 0;
    for (const Disc& d : spec_.discs) {
      const double left = d.centre - d.radius;
      if (left > ground_from) keep(line({ground_from, 0}, {left, 0}, 2 * i), x_lo, x_hi, out);
      keep(arc(d.centre, d.radius, 2 * i + 1), x_lo, x_hi, out);
      ground_from = d.centre + d.radius;
      ++i;
    }
    const double to = std::max(x_hi, ground_from);
    if (to > ground_from) keep(line({ground_from, 0}, {to, 0}, 2 * i), x_lo, x_hi, out);
  }

 private:
  static Piece arc(double c, double r, long index) {
    Piece p;
    p.kind = PieceKind::arc;
    p.centre = {c, 0.0};
    p.radius = r;
    p.p0 = {c - r, 0.0};
    p.p1 = {c + r, 0.0};
    p.index = index;
    return p;
  }
};

// Straight pieces through the points; vertical walls down to a floor at both ends.
class Polyline : public TerrainOf<PolylineSpec> {
 public:
  explicit Polyline(PolylineSpec s) : TerrainOf(std::move(s)) {
    double lo = spec_.points.front().y(), hi = lo;
    for (const Vec2& p : spec_.points) lo = std::min(lo, p.y()), hi = std::max(hi, p.y());
    const double extent = (spec_.points.back().x() - spec_.points.front().x()) + (hi - lo);
    floor_ = lo - std::max(100.0, 10.0 * extent);
  }
  TerrainKind kind() const override { return TerrainKind::polyline; }
  double x_min() const override { return spec_.points.front().x(); }
  double x_max() const override { return spec_.points.back().x(); }
  void pieces(double x_lo, double x_hi, std::vector<Piece>& out) const override {
    out.clear();
    const auto& pts = spec_.points;
    const long n = static_cast<long>(pts.size());
    const auto keep = [&](const Piece& p) {
      if (std::max(p.p0.x(), p.p1.x()) >= x_lo && std::min(p.p0.x(), p.p1.x()) <= x_hi)
        out.push_back(p);
    };
    keep(line({pts.front().x(), floor_}, pts.front(), 0));
    for (long i = 0; i + 1 < n; ++i) keep(line(pts[i], pts[i + 1], i + 1));
    keep(line(pts.back(), {pts.back().x(), floor_}, n));
  }

 private:
  double floor_;
};

void check_points(const PolylineSpec& s) {
  if (s.points.size() < 2)
    throw SpecError("terrain.points", numeric::text(s.points.size(), " point(s)"),
                    "needs at least 2 points");
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    const std::string f = numeric::text("terrain.points[", i, "]");
    validate::finite(f, s.points[i].x());
    validate::finite(f, s.points[i].y());
    if (i > 0 && s.points[i].x() < s.points[i - 1].x())
      throw SpecError(f, numeric::text("[", s.points[i].x(), ", ", s.points[i].y(), "]"),
                      "x must not decrease (the terrain is a profile seen from the side)");
    if (i > 0 && s.points[i] == s.points[i - 1])
      throw SpecError(f, numeric::text("[", s.points[i].x(), ", ", s.points[i].y(), "]"),
                      "repeats the previous point");
    if (i > 1 && s.points[i].x() == s.points[i - 1].x() &&
        s.points[i - 1].x() == s.points[i - 2].x())
      throw SpecError(f, numeric::text("[", s.points[i].x(), ", ", s.points[i].y(), "]"),
                      "three points on one vertical: merge them into one vertical face");
  }
  if (s.points.front().x() == s.points.back().x())
    throw SpecError("terrain.points", "all at one x", "the profile needs some width");
}

void check_angle(double angle) {
  validate::in_open("terrain.angle", angle, 0.0, kPi / 2, "must be in (0°, 90°)");
}

}  // namespace

std::string_view to_string(TerrainKind k) {
  switch (k) {
    case TerrainKind::flat:
      return "flat";
    case TerrainKind::slope:
      return "slope";
    case TerrainKind::zigzag:
      return "zigzag";
    case TerrainKind::zigzag_fourier:
      return "zigzag_fourier";
    case TerrainKind::sinusoid:
      return "sinusoid";
    case TerrainKind::cylinders:
      return "cylinders";
    case TerrainKind::polyline:
      return "polyline";
  }
  return "?";
}

Jet Terrain::smooth_jet(double) const { return {}; }

ZigzagFace zigzag_face(long index) {
  // Zigzag numbers its pieces 3k (rising), 3k + 1 (falling), 3k + 2 (gap) in period k.
  return static_cast<ZigzagFace>(((index % 3) + 3) % 3);
}

FourierSeries zigzag_fourier_series(double angle, double r, double d, int harmonics) {
  // The triangle tri(u) = tan θ·(r − |u|), |u| ≤ r, centred on x = r, has cosine coefficients
  // c_n = (4 tan θ / T)·(1 − cos nωr)/(nω)²; shifting it by r splits each into cos and sin terms.
  const double T = 2 * r + d, w = 2 * kPi / T, t = std::tan(angle);
  FourierSeries s;
  s.omega = w;
  s.a.assign(harmonics + 1, 0.0);
  s.b.assign(harmonics + 1, 0.0);
  s.a[0] = r * r * t / T;
  for (int n = 1; n <= harmonics; ++n) {
    const double k = w * n;
    const double c = 4 * t / T * (1 - std::cos(k * r)) / (k * k);
    s.a[n] = c * std::cos(k * r);
    s.b[n] = c * std::sin(k * r);
  }
  return s;
}

std::shared_ptr<const Terrain> compile(const TerrainSpec& spec) {
  using namespace validate;
  struct Visitor {
    std::shared_ptr<const Terrain> operator()(const FlatSpec&) const {
      return std::make_shared<Straight>(SlopeSpec{0.0}, true);
    }
    std::shared_ptr<const Terrain> operator()(const SlopeSpec& s) const {
      in_open("terrain.angle", s.angle, -kPi / 2, kPi / 2, "must be in (-90°, 90°)");
      return std::make_shared<Straight>(s, false);
    }
    std::shared_ptr<const Terrain> operator()(const ZigzagSpec& s) const {
      check_angle(s.angle);
      positive("terrain.half_base", s.half_base);
      non_negative("terrain.gap", s.gap);
      return std::make_shared<Zigzag>(s);
    }
    std::shared_ptr<const Terrain> operator()(const ZigzagFourierSpec& s) const {
      check_angle(s.angle);
      positive("terrain.half_base", s.half_base);
      non_negative("terrain.gap", s.gap);
      if (s.harmonics < 1 || s.harmonics > 10000)
        throw SpecError("terrain.harmonics", numeric::text(s.harmonics),
                        "must be an integer in [1, 10000]");
      return std::make_shared<ZigzagFourier>(s);
    }
    std::shared_ptr<const Terrain> operator()(const SinusoidSpec& s) const {
      non_negative("terrain.amplitude", s.amplitude);
      positive("terrain.period", s.period);
      finite("terrain.phase", s.phase);
      finite("terrain.offset", s.offset);
      return std::make_shared<Sinusoid>(s);
    }
    std::shared_ptr<const Terrain> operator()(const CylindersSpec& s) const {
      if (s.discs.empty()) {
        positive("terrain.radius", s.radius);
        non_negative("terrain.gap", s.gap);
      }
      // Errors name a disc by its place in the list as written, so check before sorting.
      const auto field = [](std::size_t i) { return numeric::text("terrain.discs[", i, "]"); };
      for (std::size_t i = 0; i < s.discs.size(); ++i) {
        finite(field(i) + ".centre", s.discs[i].centre);
        positive(field(i) + ".radius", s.discs[i].radius);
      }
      std::vector<std::size_t> order(s.discs.size());
      for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
      std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return s.discs[a].centre < s.discs[b].centre;
      });
      for (std::size_t k = 1; k < order.size(); ++k) {
        const Disc &prev = s.discs[order[k - 1]], &d = s.discs[order[k]];
        // Touching discs written in decimal may overlap by a rounding error; the pieces join
        // within kJoinTol (1e-12 m), so that much is a touch, not an overlap.
        if (prev.centre + prev.radius - (d.centre - d.radius) > 1e-12)
          throw SpecError(field(order[k]), numeric::text("[", d.centre, ", ", d.radius, "]"),
                          "discs must not overlap (they may touch)");
      }
      return std::make_shared<Cylinders>(s);
    }
    std::shared_ptr<const Terrain> operator()(const PolylineSpec& s) const {
      check_points(s);
      return std::make_shared<Polyline>(s);
    }
  };
  return std::visit(Visitor{}, spec);
}

}  // namespace footing

// Terrains (docs/model.md §2): a curve in the plane with solid below it.
//
// Every terrain is described to the algorithms as an ordered list of pieces (straight lines,
// circular arcs, analytic graph pieces) over a window of x. The queries every terrain answers
// (height, slope, curvature, normal, tangent, vertices, clearance) are free functions written
// once over pieces, so no terrain repeats another's geometry.
#pragma once

#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string_view>
#include <variant>
#include <vector>

#include "footing/geometry.hpp"

namespace footing {

// ---------------------------------------------------------------------------------------------
// Specs: plain, editable parameters (SI units, angles in rad). Validated by compile().

struct FlatSpec {};
struct SlopeSpec {
  double angle = 20.0 * std::numbers::pi / 180.0;  ///< θ, rad, counter-clockwise from world x
};
/// The seed's §2.4: triangles of base 2r and height r·tan θ separated by flat gaps of width d.
struct ZigzagSpec {
  double angle = 30.0 * std::numbers::pi / 180.0;  ///< θ, rad, in (0, π/2)
  double half_base = 0.10;                         ///< r, m
  double gap = 0.05;                               ///< d, m, ≥ 0
};
/// The exact Fourier series of zigzag(θ, r, d), truncated after harmonic N.
struct ZigzagFourierSpec {
  double angle = 30.0 * std::numbers::pi / 180.0;
  double half_base = 0.10;
  double gap = 0.05;
  int harmonics = 15;  ///< N ≥ 1
};
/// h = A·sin(2πx/T + φ) + B.
struct SinusoidSpec {
  double amplitude = 0.02;  ///< A, m
  double period = 0.40;     ///< T, m
  double phase = 0.0;       ///< φ, rad
  double offset = 0.01;     ///< B, m (the seed: A/2)
};
/// One half-disc standing on the ground y = 0.
struct Disc {
  double centre = 0.0;   ///< x of the centre, m (the centre is on y = 0)
  double radius = 0.05;  ///< m
};
/// Half-discs on flat ground: either identical ones, radius r every 2r + gap with one centred on
/// x = 0 (when `discs` is empty), or the listed discs only.
struct CylindersSpec {
  double radius = 0.05;  ///< r, m
  double gap = 0.10;     ///< flat ground between neighbouring discs, m, ≥ 0
  std::vector<Disc> discs;
};
/// A profile through the given points, x non-decreasing (equal x: a vertical face). The terrain
/// exists between the first and last x; beyond them there is no solid (cliffs).
struct PolylineSpec {
  std::vector<Vec2> points{{-1.0, 0.0}, {0.2, 0.0}, {0.2, 0.05}, {1.0, 0.05}};
};

using TerrainSpec = std::variant<FlatSpec, SlopeSpec, ZigzagSpec, ZigzagFourierSpec, SinusoidSpec,
                                 CylindersSpec, PolylineSpec>;

enum class TerrainKind { flat, slope, zigzag, zigzag_fourier, sinusoid, cylinders, polyline };
std::string_view to_string(TerrainKind kind);

// ---------------------------------------------------------------------------------------------
// Pieces

enum class PieceKind {
  line,   ///< straight from p0 to p1 (vertical when p0.x == p1.x)
  arc,    ///< upper arc of the circle (centre, radius) from p0 (left) to p1 (right)
  smooth  ///< the terrain's analytic graph between p0.x and p1.x
};

/// One smooth stretch of terrain. `index` numbers the pieces along the whole terrain (pieces that
/// are the same stretch have the same index whatever the query window).
struct Piece {
  PieceKind kind = PieceKind::line;
  Vec2 p0 = Vec2::Zero(), p1 = Vec2::Zero();
  Vec2 centre = Vec2::Zero();  ///< arc only
  double radius = 0.0;         ///< arc only
  long index = 0;
};

/// Height and its exact derivatives on a graph piece.
struct Jet {
  double h = 0, dh = 0, d2h = 0, d3h = 0;  ///< h, h′, h″, h‴
};

/// Bounds that hold everywhere on an analytic graph: h in [h_lo, h_hi], |h′| ≤ d1, |h″| ≤ d2,
/// |h‴| ≤ d3, |h⁗| ≤ d4. They certify root isolation: a function of the terrain whose second
/// derivative is bounded on an interval has no root there once its value outweighs its slope and
/// curvature. slope_angle = atan d1, the steepest tangent's angle, read by every pose's search.
struct JetBounds {
  double h_lo = 0, h_hi = 0, d1 = 0, d2 = 0, d3 = 0, d4 = 0;
  double slope_angle = 0;
};

/// A point where the terrain's tangent jumps. t_in, t_out: unit tangents arriving and leaving
/// (left to right). Concave: the solid turns up (a valley, a foot can be held between two faces).
struct Vertex {
  Vec2 point = Vec2::Zero();
  Vec2 t_in = Vec2::UnitX(), t_out = Vec2::UnitX();
  bool concave = false;
  long piece_in = 0, piece_out = 0;
};

/// A compiled, immutable terrain.
class Terrain {
 public:
  virtual ~Terrain() = default;
  virtual TerrainKind kind() const = 0;
  /// The x range the terrain spans (infinite for the unbounded ones).
  virtual double x_min() const { return -std::numeric_limits<double>::infinity(); }
  virtual double x_max() const { return std::numeric_limits<double>::infinity(); }
  /// The pieces that overlap [x_lo, x_hi], left to right, clipped to it; written into `out`.
  virtual void pieces(double x_lo, double x_hi, std::vector<Piece>& out) const = 0;
  // The analytic graph's hooks stay on this interface, documented: the pose and the queries reach
  // a terrain only through it, and a second, private interface would cost a cast per call.
  /// The analytic graph's height h and its exact derivatives h′, h″, h‴ at x. A terrain with
  /// PieceKind::smooth pieces must return them for every x those pieces span; the default, a zero
  /// jet, belongs to terrains of lines and arcs, which have no graph to ask about.
  virtual Jet smooth_jet(double x) const;
  /// The same jet where only h, h′ and h″ are read (circles, clearance, distances). A terrain must
  /// return smooth_jet(x)'s h, h′ and h″ to the bit, and may leave d3h NaN where that saves work;
  /// the default returns smooth_jet(x) whole.
  virtual Jet smooth_jet2(double x) const { return smooth_jet(x); }
  /// The spacing at which the analytic graph is sampled to bracket roots. A terrain with smooth
  /// pieces must return a step well below its finest feature, so that a function built from the
  /// graph changes monotonicity at most once per step; the default, infinity, means no graph.
  virtual double sample_step() const { return std::numeric_limits<double>::infinity(); }
  /// Bounds that hold for the analytic graph everywhere (JetBounds). A terrain with smooth pieces
  /// must return true bounds, since they certify that a search missed no root; the default, all
  /// zero, belongs to terrains without smooth pieces, where no search reads it.
  virtual JetBounds smooth_bounds() const { return {}; }
  /// The least over x in [lo, hi] of y0 + m·(x − x0) − h(x), a line's height above the analytic
  /// graph. A terrain that knows it in closed form may return it (exact to rounding); nullopt, the
  /// default, means the caller searches for it with the certified bounds.
  virtual std::optional<double> least_above_graph(double y0, double m, double x0, double lo,
                                                  double hi) const {
    (void)y0, (void)m, (void)x0, (void)lo, (void)hi;
    return std::nullopt;
  }
  /// The spec the terrain was compiled from.
  virtual const TerrainSpec& spec() const = 0;
};

/// Validates the spec (throws SpecError naming the field) and returns the terrain.
std::shared_ptr<const Terrain> compile(const TerrainSpec& spec);

/// The exact Fourier coefficients of zigzag(θ, r, d): h = a0 + Σ a_n cos(nωx) + b_n sin(nωx),
/// ω = 2π/(2r + d); a[0] is the mean, b[0] = 0; n = 0..N.
struct FourierSeries {
  std::vector<double> a, b;
  double omega = 0;
};
FourierSeries zigzag_fourier_series(double angle, double half_base, double gap, int harmonics);

/// The faces of zigzag terrain, from a piece's index.
enum class ZigzagFace { rising, falling, gap };
ZigzagFace zigzag_face(long piece_index);

// ---------------------------------------------------------------------------------------------
// Queries, written once over pieces.

/// Which side of x to take a one-sided quantity from, where the terrain has a vertex at x.
enum class Side { left, right };

/// The surface at x: the highest terrain point above x (the top of a vertical face).
/// nullopt outside [x_min, x_max].
std::optional<double> height(const Terrain& terrain, double x);
/// Height, slope and curvature-of-graph (h″) at x, taken from the piece on `side`.
std::optional<Jet> surface(const Terrain& terrain, double x, Side side = Side::right);
/// Unit tangent t (towards +x) at x from the piece on `side`.
std::optional<Vec2> tangent(const Terrain& terrain, double x, Side side = Side::right);
/// Outward unit normal n (t rotated counter-clockwise) at x from the piece on `side`.
std::optional<Vec2> normal(const Terrain& terrain, double x, Side side = Side::right);
/// Signed curvature κ = h″/(1 + h′²)^{3/2} at x (positive where the terrain is concave up).
std::optional<double> curvature(const Terrain& terrain, double x, Side side = Side::right);
/// The vertices with x in [x_lo, x_hi].
std::vector<Vertex> vertices(const Terrain& terrain, double x_lo, double x_hi);

/// Signed distance from p to the terrain's boundary: positive outside the solid, negative inside.
double clearance(const Terrain& terrain, const Vec2& p);
/// Clearance of a segment: when it is clear of the solid, its Euclidean distance to the boundary
/// (≥ 0); when it enters the solid, minus the deepest vertical depth it reaches (< 0).
double clearance(const Terrain& terrain, const Segment& s);

/// The terrain's surface from x_lo to x_hi as a polyline for drawing: exact at line pieces and
/// vertices (vertical faces included), curved pieces sampled no coarser than `max_step`.
std::vector<Vec2> outline(const Terrain& terrain, double x_lo, double x_hi, double max_step);

// Piece-level helpers, shared by the queries and the rest-pose solver.
namespace piece {
/// Unit tangent of a piece at a point on it (towards +x; vertical lines: along p0→p1).
Vec2 tangent_at(const Terrain& terrain, const Piece& pc, const Vec2& p);
/// Height of a non-vertical piece at x (x within the piece).
double height_at(const Terrain& terrain, const Piece& pc, double x);
}  // namespace piece

}  // namespace footing

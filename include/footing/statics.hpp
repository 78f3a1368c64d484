// Statics (docs/model.md §4), stage `statics`: the line of equilibrium force pairs, contact cones,
// μ*, the interval of internal forces at the configured friction, the CoM support interval, the leg
// loads and the critical tilt. Every answer is a closed form over the cone edges (docs/statics.md):
// no LP solver, no bisection, no scanning.
//
// Frames and signs: world frame W (x right, y up). A contact force is the force the terrain exerts
// on the robot. λ is the internal force along the virtual link u = (p_B − p_A)/|p_B − p_A|:
// F_A = F_A⁰ + λ·u, F_B = F_B⁰ − λ·u; λ > 0 pushes the feet apart (the terrain squeezes the robot).
#pragma once

#include <array>
#include <optional>
#include <string_view>

#include "footing/geometry.hpp"
#include "footing/model.hpp"
#include "footing/pose.hpp"

namespace footing {

// ---------------------------------------------------------------------------------------------
// Cones

/// What a contact cone is as a set: a pointed cone (opening < π, a single ray at opening 0), a
/// closed half-plane (opening exactly π) or the whole plane (the hull of a vertex's two face cones
/// once their union spans more than π: the foot is self-locking).
enum class ConeShape { pointed, half_plane, plane };

/// The planar cone of admissible contact forces of one contact at one friction coefficient.
/// pointed: every a·lo + b·hi with a, b ≥ 0; half_plane: every F with lo × F ≥ 0 (then hi = −lo);
/// plane: every force (lo and hi are then the edges the formula would give, for display only).
struct ContactCone {
  Vec2 lo = Vec2::UnitY();  ///< unit edge at the clockwise end, world frame
  Vec2 hi = Vec2::UnitY();  ///< unit edge at the counter-clockwise end, world frame
  ConeShape shape = ConeShape::pointed;
  double opening =
      0;  ///< δ + 2·atan μ, rad: the angle from lo counter-clockwise to hi (> π: plane)
};

/// A contact as statics sees it: its point, the sector of its terrain normals and its friction.
/// With one normal both ends of the sector are that normal. At a vertex the admissible forces are
/// the hull of the two faces' friction cones, i.e. the sector widened by atan μ on each side.
struct FrictionContact {
  Vec2 point_W = Vec2::Zero();   ///< contact point, m
  Vec2 n_cw_W = Vec2::UnitY();   ///< unit normal at the clockwise end of the normal sector
  Vec2 n_ccw_W = Vec2::UnitY();  ///< unit normal at the counter-clockwise end (the sector is < π)
  double mu = 0;                 ///< friction coefficient, ≥ 0
};

/// The contact of a pose with friction coefficient `mu`; two normals are ordered so that the
/// sector from n_cw_W counter-clockwise to n_ccw_W is the shorter arc (for opposite normals, the
/// half-plane that contains world up).
FrictionContact friction_contact(const Contact& contact, double mu);

/// The coefficient above which a vertex contact's cone is the whole plane: cot(δ/2) for a normal
/// sector of angle δ; +∞ for one normal (δ = 0).
double self_locking_mu(const FrictionContact& contact);

/// The cone of a contact at its own coefficient: the normal sector widened by atan μ each side.
ContactCone contact_cone(const FrictionContact& contact);
/// The cone of a pose's contact at coefficient `mu` (normals `normals_W`, `normal_count` 1 or 2).
ContactCone contact_cone(const Contact& contact, double mu);

/// Whether `force_W` lies in the cone (closed), decided exactly on the given numbers.
bool contains(const ContactCone& cone, const Vec2& force_W);

/// The least friction coefficient at which the contact admits `force_W`: |f|/N for one normal
/// (N > 0), tan of the angle by which the force leaves a vertex's normal sector; 0 inside the
/// sector or for a zero force. At a vertex it is at most self_locking_mu (an infimum there). Null
/// when no coefficient admits the force (one normal and N ≤ 0 with the force not zero).
std::optional<double> required_mu(const FrictionContact& contact, const Vec2& force_W);

// ---------------------------------------------------------------------------------------------
// The two-contact problem, independent of how the pose was found

/// Two contacts holding a rigid body against a constant force.
struct StaticsProblem {
  std::array<FrictionContact, 2> contacts{};  ///< [0] foot A, [1] the second contact (B)
  Vec2 com_W = Vec2::Zero();                  ///< G, m
  Vec2 weight_W = Vec2(0.0, -9.81);  ///< the gravity force on the body, m·g·ĝ, N (≠ 0)
};

/// The problem of a pose: its two contacts and CoM, gravity (0, −m·g), coefficients mu[0] for
/// contacts[0] and mu[1] for contacts[1]. The pose must have status ok.
StaticsProblem statics_problem(const Model& model, const Pose& pose, std::array<double, 2> mu);

/// Which particular solution the line of equilibria is measured from.
enum class ParticularKind {
  vertical,  ///< the lever rule: both forces parallel to gravity (defined when x_A ≠ x_B)
  min_norm,  ///< x_A = x_B to 10⁻⁶ of the lever (the link along gravity, docs/statics.md): the
             ///< pair of least |F_A|² + |F_B|²
  coincident,  ///< p_A = p_B on the gravity line through G: a plane of solutions, no line; the
               ///< particular solution is the even split F_A = F_B = −W/2
  none         ///< p_A = p_B off the gravity line through G: no force pair is in equilibrium
};

/// The solutions of the three equilibrium equations: F_A = F_A⁰ + λ·u, F_B = F_B⁰ − λ·u.
struct ForceLine {
  ParticularKind kind = ParticularKind::vertical;
  Vec2 u = Vec2::UnitX();  ///< unit p_A → p_B, world frame; zero for coincident points
  std::optional<std::array<Vec2, 2>> particular;  ///< F_A⁰, F_B⁰, N; null for kind none
};

/// The line of equilibrium force pairs of the problem (docs/model.md §4). The lever rule uses the
/// two contact points whatever features they are: F_A⁰ = −W·((p_B − G) × W)/((p_B − p_A) × W).
ForceLine force_line(const StaticsProblem& problem);

/// The force pair at λ (N): F_A⁰ + λ·u, F_B⁰ − λ·u. The line must have a particular solution.
std::array<Vec2, 2> forces_at(const ForceLine& line, double lambda);

/// A set of λ (N): empty, or [lo, hi] with a null end where it is open (unbounded).
struct LambdaInterval {
  bool empty = true;
  std::optional<double> lo, hi;
};

/// The λ for which both forces lie in their cones at the contacts' own coefficients: the
/// intersection of at most six half-lines, exact. Empty when the line has no particular solution;
/// for coincident points (no line) it is not defined and returned empty.
LambdaInterval lambda_interval(const StaticsProblem& problem, const ForceLine& line);

/// Whether equilibrium exists at the contacts' own coefficients (for coincident points: whether
/// −W lies in the sum of the two cones).
bool in_equilibrium(const StaticsProblem& problem, const ForceLine& line);

/// μ*: the least friction at which equilibrium exists (docs/model.md §4.2, §8).
struct MuStar {
  /// k: the infimum of the factors for which (k·base[0], k·base[1]) gives equilibrium; null when
  /// no friction does, or only coefficients above 1e12 would (geometry degenerate to rounding,
  /// such as a link tangent to both contact faces).
  std::optional<double> factor;
  /// The coefficients the factor scales: the contacts' own (μ_A, μ_B) when they differ, (1, 1)
  /// when they are equal (then the factor is μ* itself, whatever the configured value).
  std::array<double, 2> base{1.0, 1.0};
  std::optional<std::array<double, 2>> mu;  ///< (k·base[0], k·base[1]); null with the factor
  /// Equilibrium exists at μ* itself. False when μ* is only approached: the forces need an
  /// unbounded squeeze (a foot wedged between faces), or a vertex contact turns self-locking
  /// (its cone becomes the plane) just above μ*.
  bool attained = false;
  /// The least squeeze at μ*: of the λ that give equilibrium at μ*, the one of least |λ| (for
  /// the lever rule, λ·u_x is the horizontal force the feet exchange through the terrain). Null
  /// when not attained, and for coincident points (no line).
  std::optional<double> lambda;
  std::optional<std::array<Vec2, 2>>
      forces;  ///< the μ* solution F_A, F_B, N; null when not attained, or beyond 10⁶·W
};

/// μ* of the problem, exact: the factor at which the λ interval first becomes non-empty, found
/// among the closed-form events of the cone constraints (crossings of two bounds: a quadratic in
/// the factor; a bound turning through infinity; a vertex turning self-locking), each decided once
/// between consecutive events.
MuStar mu_star(const StaticsProblem& problem, const ForceLine& line);

/// The CoM support interval (docs/model.md §4.4): with the contacts, their cones and the direction
/// of gravity fixed, the positions s = G·e of the CoM for which equilibrium exists, where
/// e = ĝ rotated counter-clockwise by 90° (world x for gravity (0, −g)). Null ends are open.
struct SupportInterval {
  bool empty = true;
  std::optional<double> lo, hi;  ///< m, along `axis_W`
  Vec2 axis_W = Vec2::UnitX();   ///< e
};

/// The support interval: the range of the moment balance over the polygon of force pairs in both
/// cones that balance the weight (the planar support region of Bretl and Lall), from its vertices
/// and recession rays, exact.
SupportInterval support_interval(const StaticsProblem& problem);

/// Signed distance (m) from s to the nearer end of the interval, negative outside; +∞ when the
/// interval has no finite end; null when it is empty.
std::optional<double> support_margin(const SupportInterval& interval, double s);

/// The critical tilt (docs/model.md §4.7): the feasible directions of gravity form a convex cone,
/// found exactly from the cone edges; its edges give the largest rotations.
struct CriticalTilt {
  bool in_equilibrium = false;  ///< equilibrium exists with gravity as given
  /// Largest clockwise rotation of the terrain (the nose goes down), rad, in [0, π/2); null when
  /// every rotation up to π/2 keeps equilibrium, or when not in equilibrium to begin with.
  std::optional<double> down;
  /// Largest counter-clockwise rotation of the terrain, rad, in [0, π/2); null likewise.
  std::optional<double> up;
};

/// The critical tilt at the contacts' own coefficients.
CriticalTilt critical_tilt(const StaticsProblem& problem);

/// Equilibrium residual of a force pair relative to m·g: the larger of |F_A + F_B + W|/|W| and
/// |moment about G|/(|W|·ℓ), with ℓ the largest distance among p_A, p_B and G (1 m if all
/// coincide).
double equilibrium_residual(const StaticsProblem& problem, const std::array<Vec2, 2>& forces);

// ---------------------------------------------------------------------------------------------
// Leg loads

/// The load a leg carries from the terrain (docs/model.md §8), N and N·m.
struct LegLoad {
  double axial = 0;       ///< F·y_b, N: compression positive
  double lateral = 0;     ///< F·x_b, N: towards the nose positive
  double hip_moment = 0;  ///< ((p − H) × F)_z, N·m: counter-clockwise positive
};

/// The load of terrain force `force_W` applied at `point_W` on a leg whose hip is `hip_W`, for a
/// spine at pitch `pitch` (rad): x_b = (cos β, sin β), y_b = (−sin β, cos β).
LegLoad leg_load(const Vec2& force_W, const Vec2& point_W, const Vec2& hip_W, double pitch);

/// The leg a contact feature belongs to: kFootA for A_tip and A_leg, kFootB for B_tip and B_leg;
/// nullopt for the spine, which belongs to neither.
std::optional<Foot> leg_of(Feature feature);

// ---------------------------------------------------------------------------------------------
// The stage

/// The parts of the statics stage a caller wants beyond the line of equilibria and the vertical
/// solution, which are always computed. A part left out leaves its fields of Statics at their
/// defaults (null, `feasible` and `mu_star_attained` false, `interval_empty` true), which read as
/// answers: only a caller that knows what it asked for reads a partial result. One another needs
/// is computed with it (leg loads read the μ* solution, the critical tilt reads feasibility).
struct StaticsParts {
  bool mu_star = true;          ///< μ*, λ at μ*, the forces there (item 2)
  bool lambda_interval = true;  ///< the λ interval and feasibility at the configured μ (item 3)
  bool support = true;          ///< the support interval and its margin (item 4)
  bool leg_loads = true;        ///< the legs' loads at μ* (item 5)
  bool critical_tilt = true;    ///< the critical tilt (item 7)
};

/// Options of the statics stage.
struct StaticsOptions {
  /// Friction coefficients [for contacts[0], for contacts[1]], ≥ 0; default the robot's static
  /// coefficients of foot A and foot B.
  std::optional<std::array<double, 2>> mu;
  StaticsParts parts;  ///< default: every part
};

/// Everything the statics stage reports for one pose. Filled by stage `statics`.
struct Statics {
  std::array<double, 2> mu{};  ///< the coefficients used, [contacts[0], contacts[1]]
  bool per_foot = false;       ///< mu[0] ≠ mu[1]: μ* is a factor, reported as a pair

  // The line of equilibria.
  ParticularKind particular_kind = ParticularKind::vertical;
  Vec2 u = Vec2::UnitX();  ///< unit p_A → p_B (second contact point); zero for coincident points
  std::optional<std::array<Vec2, 2>>
      particular;  ///< F_A⁰, F_B⁰, N (the vertical solution when vertical_defined)

  // docs/model.md §4.1: the vertical (lever-rule) solution and the friction it needs.
  bool vertical_defined = false;  ///< x_A ≠ x_B beyond 10⁻⁶ of the lever: the lever rule exists
  /// required_mu of each contact for the vertical solution; null where no coefficient admits it.
  std::array<std::optional<double>, 2> vertical_contact_mu;
  /// max over both contacts: the friction the vertical solution needs (one coefficient for both
  /// feet); null when it does not exist or a force pulls (N < 0).
  std::optional<double> vertical_mu_required;

  // Item 2: μ* and its solution.
  std::optional<double> mu_star_factor;               ///< k (the coefficient itself when !per_foot)
  std::optional<std::array<double, 2>> mu_star;       ///< (k·μ_A, k·μ_B), or (μ*, μ*)
  bool mu_star_attained = false;                      ///< see MuStar::attained
  std::optional<double> lambda_at_mu_star;            ///< the least squeeze at μ*, N
  std::optional<std::array<Vec2, 2>> mu_star_forces;  ///< F_A, F_B at μ*, N; null beyond 10⁶·W

  // Item 3: at the configured friction.
  bool feasible = false;  ///< equilibrium exists
  /// The λ interval is empty (for coincident points λ is not defined: empty, and feasible says
  /// whether equilibrium exists).
  bool interval_empty = true;
  std::optional<double> lambda_lo, lambda_hi;  ///< N; null: open at that end (or empty)

  // Item 4.
  std::optional<SupportInterval> support_interval;  ///< world x, m; null when empty
  std::optional<double> margin;                     ///< m; see support_margin

  // Item 5: for the μ* solution; null when there is none.
  std::optional<std::array<LegLoad, 2>> legs;  ///< [leg A (leg 1), leg B (leg 2)]

  // Item 7 (docs/model.md §8 `critical_tilt` = [down, up]).
  std::optional<double> critical_tilt_down, critical_tilt_up;  ///< rad
};

/// Why the forces are what they are when the two contacts are one point (ParticularKind
/// coincident or none, docs/model.md §8): no contact force has a lever about it, so equilibrium
/// needs the weight's line through it. Empty when the contacts are two points.
std::string_view one_point_note(ParticularKind kind);

/// Why the vertical solution's friction requirement is null: it pulls (a foot would have to
/// pull), or there is no vertical solution (the contacts share an x, to 10⁻⁶ of their distance
/// from G). Empty when it exists.
std::string_view no_vertical_requirement(const Statics& s);

/// Stage `statics` for a pose with status ok (throws std::invalid_argument otherwise, or for a
/// negative or non-finite coefficient).
Statics statics(const Model& model, const Pose& pose, const StaticsOptions& options = {});

}  // namespace footing

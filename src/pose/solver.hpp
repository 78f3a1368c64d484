// The rest pose's solver (docs/model.md §3), one per pose. Foot A is a pivot; every pitch at which
// some part of the robot starts or stops touching the terrain is an event (pitch_events.cpp,
// smooth_tangencies.cpp); a walk down the events decides the free set and the rest pitch
// (walk.cpp); the contact is then classified (contact.cpp). A fine sweep's searches on analytic
// terrain are spared by the rooms of sweep_cache.cpp. Its parts share this state.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <utility>

#include "footing/pose.hpp"
#include "pose/body.hpp"
#include "pose/cone.hpp"
#include "pose/workspace.hpp"

namespace footing::detail {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline constexpr double kTouchTol =
    1e-10;  // a robot point this far inside the solid still touches, m
inline constexpr double kVertexSnap =
    1e-12;                                  // q this close to a vertex's x stands on the vertex, m
inline constexpr double kMergeTol = 1e-11;  // events this close in pitch happen together, rad
inline constexpr double kDirectionSlack =
    2e-9;  // a robot point's directions over a range, widened by this, rad
inline constexpr double kRangeTol =
    1e-9;  // pitch ranges searched for deferred events overlap by this, rad
inline constexpr double kReachMargin =
    1e-9;  // relative: terrain this much beyond a segment's distances from the pivot may touch it
inline constexpr double kWitnessGap =
    1e-4;  // the interval under the rest pitch is tested this far under it, rad
// A fine sweep's rooms (sweep_cache.cpp) are shown clear over the pitch range widened by this
// turn, rad.
inline constexpr double kSweepTurn = 1e-3;

// Whether a touch point is inside robot segment k with the body turned by `rot`: its parameter
// along the segment (from q0, along unit e, of length len) is off both ends.
struct InnerPoint {
  Vec2 p_A, q0, e;
  double len;
  bool operator()(const Vec2& touch, const Rotation& rot) const {
    const double s = (rot.inverse(touch - p_A) - q0).dot(e) / len;
    return s > kEndTol && s < 1 - kEndTol;
  }
};

class Solver {
 public:
  Solver(const Model& m, Workspace& ws)
      : m_(m), t_(*m.terrain), ws_(WorkspaceAccess::of(ws)), rel_(relative_points(m.robot)) {}

  Pose solve(double q);

 private:
  friend class TangencySearch;  // smooth_tangencies.cpp

  // Foot A (contact.cpp).
  bool place_foot_a(double q, Pose& pose);

  // The pitch range a pass searches, and where in x its events can be (pitch_events.cpp).
  void set_range(double lo, double hi, const Vec2* lo_direction = nullptr);
  void set_extents();
  std::pair<int, int> pieces_within(const std::pair<double, double>& extent) const;
  Cone point_cone(const Vec2& p_unit) const;
  const std::pair<Vec2, Vec2>& range_edges() {
    if (!range_edges_found_) range_edges_ = range_cone_.edges(), range_edges_found_ = true;
    return range_edges_;
  }

  // The events (pitch_events.cpp, smooth_tangencies.cpp).
  void add(double pitch_raw, Feature f, const Vec2& point, int vertex, int piece);
  void point_events(bool deferred);
  void vertex_events();
  void tangency_events(PieceKind kind);
  void smooth_tangencies(int k, const Vec2& e, double c_s, double r_min, double r_max, int piece_i,
                         const InnerPoint& inner);
  void pivot_face_events();

  // The fine-sweep cache (sweep_cache.cpp): whether it is on and this pose a fine sweep's next
  // (the pivot moved by `step` since the last pose, small against `reach`), and the margin its
  // rooms are shown with; whether a room covers this pose's search; a room's range widened by
  // kSweepTurn, as a turn from its middle; whether this pose's range lies within a room's; what a
  // room shown clear keeps of this pose; the wait after a failure.
  bool sweep_fine(double step, double reach) const;
  static double sweep_margin(double step, double reach);
  bool covers(const TangencyClear& clear, int k, double c_s, double r_min, double r_max,
              double d_lo) const;
  bool covers(const HipClear& clear, const Vec2& p) const;
  bool hip_room(HipClear& clear, const Vec2& p, double rho, const Vec2& ahead);
  Rotation wider_half() const;
  bool range_within(const SweepRoom& room) const;
  void keep_room(SweepRoom& room, double margin) const;
  static void wait_after_failure(SweepRoom& room);

  // The free set and the rest pitch (walk.cpp). The outcome of walking down the events: the rest
  // pitch, and the pitch below it that was found not free (just under the rest pitch).
  struct Walk {
    NoPoseReason reason = NoPoseReason::none;
    double pitch = 0, below = 0;
  };
  bool rest_on_one_line(Pose& pose, double reach);
  Walk walk();
  bool free_at(double pitch) const;
  bool free_at_remembered(double pitch);

  // The contact (contact.cpp).
  void classify(Pose& pose, double pitch);
  Contact terrain_contact(Feature f, const Vec2& point, int piece);  // keeps its jet

  const Model& m_;
  const Terrain& t_;
  WorkspaceImpl& ws_;
  Relative rel_;

  // Foot A: the pivot, the tangent's angle there and the window of pitches about it.
  Vec2 p_A_ = Vec2::Zero();
  double theta_A_ = 0, lo_ = 0, hi_ = 0;
  Rotation to_window_{0.0};  // by θ_A
  int vertex_A_ = -1;
  long piece_A_ = -1;                   // the piece foot A stands on (off a vertex)
  Jet jet_A_;                           // and the terrain's jet there
  bool smooth_A_ = false;               // that piece is analytic
  Vec2 previous_pivot_ = Vec2::Zero();  // the workspace's last pose's, set by solve (NaN: none)

  // The pieces within reach.
  bool has_arcs_ = false, has_smooth_ = false;
  double top_ = kInf;  // no piece within reach rises above this
  // The terrain's jet bounds and sampling step, asked once a pose where an analytic piece is in
  // reach (each a virtual call; the step a division).
  JetBounds smooth_bounds_;
  double sample_step_ = 0;

  // The range: events are kept with pitches in (range_lo_, range_hi_].
  double range_lo_ = 0, range_hi_ = 0;
  bool first_pass_ = false;  // the first range of deferred events, from the top of the window
  // The range's pitches within the window: within the turn range_half_ of range_mid_, widened by
  // kRangeTol (a quarter turn about θ_A: the whole window). range_cone_: their directions.
  Rotation range_mid_{0.0}, range_half_{0.0};
  Cone range_cone_;
  // The unit directions of range_cone_'s edges (not `all`), found once a range: every segment's
  // tangency search reads them.
  std::pair<Vec2, Vec2> range_edges_;
  bool range_edges_found_ = false;
  // The directions of each segment's points over the range, made where vertices, arcs or
  // analytic pieces need them.
  std::array<Cone, 3> segment_cone_;
  // The x extents of the robot's points (hip A, hip B, tip B), segments and whole body over the
  // range: where their events can be (set_extents).
  std::array<std::pair<double, double>, 3> point_extent_, segment_extent_;
  std::pair<double, double> robot_extent_;  // the three segments' together
  std::array<Vec2, 3> point_ahead_;         // each point's direction at the range's middle pitch
  bool extents_ = false;                    // else every piece and vertex is within

  // The walk's clearance tests of this pose: a second walk, after the deferred events, repeats
  // the tests of the intervals those did not split, at the same pitches.
  // Left uninitialised: only the first n_tested_ are read, and a pose need not clear them.
  struct Tested {
    double pitch;
    bool free;
  };
  std::array<Tested, 32> tested_;
  int n_tested_ = 0;
};

}  // namespace footing::detail

// The hybrid simulation (docs/model.md §5): sliding phases with fixed slip signs integrated with
// dense output, the events of a named table located by bisection, and the static test at rest.

#include <algorithm>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <functional>
#include <limits>

#include "footing/dynamics.hpp"
#include "footing/statics.hpp"
#include "numeric/text.hpp"
#include "pose/kinematics.hpp"
#include "terrain/piece_geometry.hpp"

namespace footing {
namespace {

using State = std::array<double, 2>;  // q, q̇

// Thrown from the right-hand side when the branch cannot be followed (B jumps or leaves).
struct BranchLost {};

// What the integrator watches: each event is where one function of the state changes sign. A
// phase's table lists the fixed events first, in this order (their slots are their values), then
// one slot per tip and terrain vertex within reach, then one per finite end of the terrain; when
// two change sign at the same time the earlier slot wins. The requested end time is no sign
// change: the step that reaches it ends the phase.
enum class Watch : std::size_t {
  stop,        // q̇: the robot stops, the stick check follows
  lift_off_A,  // N_A: foot A lifts off
  lift_off_B,  // N_B: foot B lifts off
  branch_end,  // ∂F/∂β: B's branch ends, B would jump
  slip_B,      // t_B·p_B′: tip B's slip reverses (tip A's, t_A·p_A′ = |p_A′| > 0, cannot)
  vertex_A,    // x_A − x_v: tip A reaches the vertex at x_v
  vertex_B,    // x_B − x_v: tip B reaches it
  terrain_lo,  // min(x_A, x_B) − x_min: a tip reaches the terrain's left end
  terrain_hi,  // x_max − max(x_A, x_B): a tip reaches its right end
};
constexpr std::size_t kFixedSlots = static_cast<std::size_t>(Watch::slip_B) + 1;
constexpr std::size_t slot(Watch fixed) { return static_cast<std::size_t>(fixed); }

struct Slot {
  Watch watch;
  double x = 0;  // the vertex's x (vertex_A, vertex_B)
};

double energy(const Model& m, const Kinematics& k, double v) {
  return 0.5 * generalized_mass(m, k) * v * v + m.weight() * k.com.y();
}

// The pose the branch's kinematics place, with both tips' contacts, for the statics stage.
Pose static_pose(const Model& m, const Kinematics& k) {
  Pose p = placed_pose(m.robot, k.p_A, k.pitch);
  const auto contact = [](Feature f, const Vec2& pt, const Vec2& n, const Vec2& t) {
    Contact c;
    c.feature = f;
    c.point_W = pt;
    c.normal_W = n;
    c.normals_W = {n, n};
    c.normal_count = 1;
    c.tangent_angle = angle_of(t);
    return c;
  };
  p.contacts = {contact(Feature::A_tip, k.p_A, k.n_A, k.t_A),
                contact(Feature::B_tip, k.p_B, k.n_B, k.t_B)};
  return p;
}

// B's branch with the pitch as its coordinate, for the motion near the branch's end: there
// F_β → 0, β′ and M(q) grow without bound and q̇ → 0 (q* − q shrinks like (t* − t)²), while β moves
// at a finite rate through the fold and F_β(β) has a simple root. q(β) solves F(q, β) = 0 by
// Newton's method on q (F_q = h′_A − h′_B, away from 0 at a fold where F_ββ is not); the
// derivatives are along β (β′ = 1), so sliding_dynamics returns β̈ and energy() uses β̇.
constexpr double kChartWindow = 0.5;  // terrain fetched about each tip, m
std::optional<Kinematics> pitch_chart(const Model& m, double beta, double q_guess,
                                      std::vector<Piece>& scratch) {
  const Terrain& t = *m.terrain;
  const Robot& r = m.robot;
  const Vec2 w = rotate(r.tip_B(kFootB) - r.tip_B(kFootA), beta);
  const auto jet = [&](double x) -> std::optional<Jet> {
    if (!(x >= t.x_min() && x <= t.x_max())) return std::nullopt;
    t.pieces(x - kChartWindow, x + kChartWindow, scratch);
    return kinematics::graph_jet(t, scratch, x);
  };
  double q = q_guess;
  std::optional<Jet> jA, jB;
  bool converged = false;
  for (int i = 0; i < 60 && !converged; ++i) {
    jA = jet(q), jB = jet(q + w.x());
    if (!jA || !jB) return std::nullopt;
    const double F = jA->h + w.y() - jB->h, F_q = jA->dh - jB->dh;
    if (F_q == 0.0 || !std::isfinite(F_q)) return std::nullopt;
    q -= F / F_q;
    converged = std::abs(F / F_q) <= 1e-15 * std::max(1.0, std::abs(q));
  }
  if (!converged) return std::nullopt;
  jA = jet(q), jB = jet(q + w.x());
  if (!jA || !jB) return std::nullopt;
  const kinematics::Partials F = kinematics::point_on_curve(*jA, *jB, w);
  // q_β = −F_β/F_q and q_ββ = −(F_ββ + 2F_qβ·q_β + F_qq·q_β²)/F_q: pitch_slopes with the roles of
  // q and β exchanged.
  const auto [q_b, q_bb] = kinematics::pitch_slopes({F.b, F.q, F.bb, F.qb, F.qq});
  const Vec2 g = rotate(r.com_B() - r.tip_B(kFootA), beta), dp_A(1.0, jA->dh);
  Kinematics k;
  k.q = q;
  k.pitch = beta;
  k.p_A = {q, jA->h};
  k.p_B = k.p_A + w;
  k.com = k.p_A + g;
  k.t_A = Vec2(1.0, jA->dh).normalized();
  k.t_B = Vec2(1.0, jB->dh).normalized();
  k.n_A = perp(k.t_A);
  k.n_B = perp(k.t_B);
  k.F_beta = F.b;
  k.dpitch = 1.0;
  k.d2pitch = 0.0;
  k.dp_A = dp_A * q_b;
  k.dp_B = k.dp_A + perp(w);
  k.dcom = k.dp_A + perp(g);
  k.d2com = dp_A * q_bb + Vec2(0.0, jA->d2h * q_b * q_b) - g;
  return k;
}

class Simulator {
 public:
  Simulator(const Model& m, double t_end, double every, const DynamicsOptions& o)
      : m_(m), t_end_(t_end), every_(every), opt_(o) {}

  Simulation run(double q0, double v0);

 private:
  std::optional<Kinematics> kin(double q) {
    auto k = branch_kinematics(m_, q, pitch_, pieces_);
    if (k) pitch_ = k->pitch;
    return k;
  }
  void sample(double t, const State& x, bool stuck,
              const std::optional<std::array<double, 2>>& normal = {});
  void event(double t, EventKind kind, std::string detail) {
    sim_.events.push_back({t, kind, std::move(detail)});
  }
  void finish(SimulationStatus s, std::string message) {
    sim_.status = s;
    sim_.message = std::move(message);
  }
  // Samples due in (t0, t1].
  void samples_until(double t1, const std::function<State(double)>& state_at) {
    while (every_ > 0 && sample_time() <= t1 + 1e-15 && sample_time() <= t_end_ + 1e-15) {
      const double ts = std::min(sample_time(), t_end_);
      if (ts > last_sample_t_) sample(ts, state_at(ts), false);
      ++next_sample_;
    }
  }
  double sample_time() const { return static_cast<double>(next_sample_) * every_; }
  // The table of a phase: the fixed slots, the vertices near the tips and the terrain's ends.
  void watch_from(double q);
  // The event function of one slot at a state on the branch, with its sliding solution.
  double value(const Slot& s, const Kinematics& k, const Sliding& sliding, const State& x) const;
  // Every slot's value at a state into g (throws BranchLost off the branch).
  void values_at(const State& x, std::vector<double>& g);
  // One slot's value at a state.
  double value_at(const State& x, std::size_t i);
  bool phase(double& t, State& x, int dir);
  // Keeps (t, x) as the place the end of B's branch is integrated from along β, where the branch
  // in q is well conditioned.
  void keep_chart_point(double t, const State& x);
  // The end of B's branch along β from the chart point, searched up to t_limit: the fold's time
  // and its sample. nullopt when no fold is found there.
  std::optional<SimulationSample> fold_along_pitch(double t_limit);
  // Reports B's jump, found in q at (t, x), at the fold along β where that finds it.
  void jump(double& t, State& x, const char* detail);
  // Reports the event of slot i at (t, x), reached within a phase; true to go on with a new phase.
  bool reached(std::size_t i, double t, State& x);

  const Model& m_;
  double t_end_, every_;
  DynamicsOptions opt_;
  Simulation sim_;
  double pitch_ = 0;
  long next_sample_ = 0;
  double last_sample_t_ = -1;
  std::array<int, 2> slip_{};
  std::vector<Slot> slots_;
  std::vector<Piece> pieces_;  // scratch: the terrain near the tips
  std::vector<Piece> reach_;   // scratch: the terrain within a phase's reach
  std::vector<Vertex> vertices_;
  struct ChartPoint {
    double t = 0, pitch = 0, pitch_rate = 0;  // s, rad, rad/s
    double q = 0;
    std::array<int, 2> slip{};
  };
  std::optional<ChartPoint> chart_;
};

// A tip this close to a vertex or an end of the terrain where the branch is lost has reached it,
// m: the contact points' accuracy (docs/model.md §3).
constexpr double kReachTol = 1e-10;
// |β′|·L_AB up to which the branch in q is well conditioned (M(q) and the rounding of the
// one-coordinate system grow like β′²).
constexpr double kWellConditioned = 10.0;
// Steps of the integration along β to the fold, s: its RK4 error is far below the event
// tolerance.
constexpr double kFoldStepMax = 1e-5, kFoldStepMin = 1e-8;

void Simulator::keep_chart_point(double t, const State& x) {
  const auto k = kin(x[0]);
  if (!k || !(std::abs(k->dpitch) * m_.robot.tip_distance() <= kWellConditioned)) return;
  chart_ = ChartPoint{t, k->pitch, k->dpitch * x[1], x[0], slip_};
}

std::optional<SimulationSample> Simulator::fold_along_pitch(double t_limit) {
  if (!chart_) return std::nullopt;
  const ChartPoint c = *chart_;
  using Y = std::array<double, 2>;  // β, β̇
  double q_guess = c.q;
  const auto at = [&](double beta) {
    auto k = pitch_chart(m_, beta, q_guess, pieces_);
    if (k) q_guess = k->q;
    return k;
  };
  const auto accel = [&](const Y& y) -> std::optional<Y> {
    const auto k = at(y[0]);
    if (!k) return std::nullopt;
    const Sliding sl = sliding_dynamics(m_, *k, y[1], c.slip);
    if (!sl.solvable) return std::nullopt;
    return Y{y[1], sl.qdd};
  };
  const auto rk4 = [&](const Y& y, double h) -> std::optional<Y> {
    const auto k1 = accel(y);
    if (!k1) return std::nullopt;
    const auto k2 = accel({y[0] + 0.5 * h * (*k1)[0], y[1] + 0.5 * h * (*k1)[1]});
    if (!k2) return std::nullopt;
    const auto k3 = accel({y[0] + 0.5 * h * (*k2)[0], y[1] + 0.5 * h * (*k2)[1]});
    if (!k3) return std::nullopt;
    const auto k4 = accel({y[0] + h * (*k3)[0], y[1] + h * (*k3)[1]});
    if (!k4) return std::nullopt;
    return Y{y[0] + h / 6 * ((*k1)[0] + 2 * (*k2)[0] + 2 * (*k3)[0] + (*k4)[0]),
             y[1] + h / 6 * ((*k1)[1] + 2 * (*k2)[1] + 2 * (*k3)[1] + (*k4)[1])};
  };
  const auto k0 = at(c.pitch);
  if (!k0 || k0->F_beta == 0.0) return std::nullopt;
  const bool s0 = k0->F_beta > 0;
  // Past the fold F_β has the other sign (or the chart has no q there).
  const auto past = [&](const std::optional<Y>& y) {
    if (!y) return true;
    const auto k = at((*y)[0]);
    return !k || (k->F_beta > 0) != s0;
  };
  const double h = std::clamp((t_limit - c.t) / 64, kFoldStepMin, kFoldStepMax);
  Y y{c.pitch, c.pitch_rate};
  for (double t = c.t; t < t_limit + h;) {
    const auto next = rk4(y, h);
    if (!past(next)) {
      y = *next, t += h;
      continue;
    }
    double lo = 0, hi = h;
    while (hi - lo > opt_.event_tol && lo < 0.5 * (lo + hi) && 0.5 * (lo + hi) < hi) {
      const double mid = 0.5 * (lo + hi);
      (past(rk4(y, mid)) ? hi : lo) = mid;
    }
    const auto end = rk4(y, lo);
    if (!end) return std::nullopt;
    const auto k = at((*end)[0]);
    if (!k) return std::nullopt;
    SimulationSample s;
    s.t = t + lo;
    s.q = k->q;
    s.v = k->dp_A.x() * (*end)[1];  // q̇ = q_β·β̇
    s.energy = energy(m_, *k, (*end)[1]);
    s.normal_forces = sliding_dynamics(m_, *k, (*end)[1], c.slip).normal;
    return s;
  }
  return std::nullopt;
}

void Simulator::jump(double& t, State& x, const char* detail) {
  // The fold is searched as far past the place found in q as that is from the chart point.
  const auto fold = chart_ ? fold_along_pitch(t + (t - chart_->t) + 1e-6) : std::nullopt;
  if (fold) {
    t = fold->t;
    x = {fold->q, fold->v};
    if (t > last_sample_t_) {
      sim_.samples.push_back(*fold);
      last_sample_t_ = t;
    }
  } else if (t > last_sample_t_) {
    sample(t, x, false);
  }
  event(t, EventKind::jump, detail);
  finish(SimulationStatus::jump, "tip B would jump: the one-coordinate model ends");
}

void Simulator::sample(double t, const State& x, bool stuck,
                       const std::optional<std::array<double, 2>>& normal) {
  const auto k = kin(x[0]);
  if (!k) return;
  SimulationSample s;
  s.t = t;
  s.q = x[0];
  s.v = x[1];
  s.stuck = stuck;
  s.energy = energy(m_, *k, x[1]);
  s.normal_forces = normal ? *normal : sliding_dynamics(m_, *k, x[1], slip_).normal;
  sim_.samples.push_back(s);
  last_sample_t_ = t;
}

void Simulator::watch_from(double q) {
  slots_.clear();
  for (std::size_t i = 0; i < kFixedSlots; ++i) slots_.push_back({static_cast<Watch>(i)});
  // The vertices near the tips, read again every phase: a phase moves the robot little.
  const double reach = m_.robot.tip_distance() + 1.0;
  m_.terrain->pieces(q - reach, q + 2 * reach, reach_);
  vertices_.clear();
  piece::vertices_between(*m_.terrain, reach_, vertices_);
  for (const Vertex& v : vertices_) {
    // The top of a polyline's end cliff is the terrain's end, watched by its own slot.
    if (v.point.x() <= m_.terrain->x_min() || v.point.x() >= m_.terrain->x_max()) continue;
    slots_.push_back({Watch::vertex_A, v.point.x()});
    slots_.push_back({Watch::vertex_B, v.point.x()});
  }
  const Terrain& t = *m_.terrain;
  if (std::isfinite(t.x_min())) slots_.push_back({Watch::terrain_lo});
  if (std::isfinite(t.x_max())) slots_.push_back({Watch::terrain_hi});
}

double Simulator::value(const Slot& s, const Kinematics& k, const Sliding& sliding,
                        const State& x) const {
  switch (s.watch) {
    case Watch::stop:
      return x[1];
    case Watch::lift_off_A:
      return sliding.normal[0];
    case Watch::lift_off_B:
      return sliding.normal[1];
    case Watch::branch_end:
      return k.F_beta;
    case Watch::slip_B:
      return k.t_B.dot(k.dp_B);
    case Watch::vertex_A:
      return k.p_A.x() - s.x;
    case Watch::vertex_B:
      return k.p_B.x() - s.x;
    case Watch::terrain_lo:
      return std::min(k.p_A.x(), k.p_B.x()) - m_.terrain->x_min();
    case Watch::terrain_hi:
      return m_.terrain->x_max() - std::max(k.p_A.x(), k.p_B.x());
  }
  return 0;
}

void Simulator::values_at(const State& x, std::vector<double>& g) {
  const auto k = kin(x[0]);
  if (!k) throw BranchLost{};
  const Sliding sliding = sliding_dynamics(m_, *k, x[1], slip_);
  g.clear();
  for (const Slot& s : slots_) g.push_back(value(s, *k, sliding, x));
}

double Simulator::value_at(const State& x, std::size_t i) {
  const auto k = kin(x[0]);
  if (!k) throw BranchLost{};
  const Watch w = slots_[i].watch;
  const bool forces = w == Watch::lift_off_A || w == Watch::lift_off_B;
  return value(slots_[i], *k, forces ? sliding_dynamics(m_, *k, x[1], slip_) : Sliding{}, x);
}

bool Simulator::reached(std::size_t i, double t, State& x) {
  const Slot& s = slots_[i];
  if (s.watch == Watch::stop) {
    x[1] = 0;
    sample(t, x, false);
    event(t, EventKind::stop, "q̇ = 0");
    return true;
  }
  if (s.watch == Watch::branch_end) {
    jump(t, x, "the circle about A is tangent to the terrain at B");
    return false;
  }
  sample(t, x, false);
  switch (s.watch) {
    case Watch::lift_off_A:
    case Watch::lift_off_B:
      event(
          t, EventKind::lift_off,
          s.watch == Watch::lift_off_A ? "N_A = 0: foot A lifts off" : "N_B = 0: foot B lifts off");
      finish(SimulationStatus::lift_off, "a foot lifts off: the one-coordinate model ends");
      return false;
    case Watch::slip_B:
      event(t, EventKind::slide, "tip B's slip reverses");
      return true;
    case Watch::vertex_A:
    case Watch::vertex_B:
      event(t, EventKind::vertex,
            numeric::text("tip ", s.watch == Watch::vertex_B ? "B" : "A",
                          " reaches the vertex at x = ", numeric::general(s.x, 12)));
      finish(SimulationStatus::vertex, "a tip reaches a non-smooth point of the terrain");
      return false;
    case Watch::stop:
    case Watch::branch_end:
    case Watch::terrain_lo:
    case Watch::terrain_hi:
      break;
  }
  event(t, EventKind::terrain_end, "a tip reaches the end of the terrain");
  finish(SimulationStatus::terrain_end, "a tip reaches the end of the terrain");
  return false;
}

// One sliding phase with fixed slip signs, from (t, x) until an event; returns true to go on
// with a new phase (after a stop or a slip reversal), false when the simulation has ended.
bool Simulator::phase(double& t, State& x, int dir) {
  namespace ode = boost::numeric::odeint;
  const auto rhs = [&](const State& s, State& dsdt, double) {
    const auto k = kin(s[0]);
    if (!k) throw BranchLost{};
    dsdt = {s[1], sliding_dynamics(m_, *k, s[1], slip_).qdd};
  };
  (void)kin(x[0]);  // the branch at the phase's start guesses the next pitch
  watch_from(x[0]);
  keep_chart_point(t, x);
  auto stepper =
      ode::make_dense_output(opt_.atol, opt_.rtol, opt_.max_step, ode::runge_kutta_dopri5<State>());
  stepper.initialize(x, t, std::min(1e-4, opt_.max_step));
  std::vector<double> g0, g1;
  values_at(x, g0);
  // Leaving rest: v moves away from 0 towards dir.
  if (x[1] == 0) g0[slot(Watch::stop)] = dir;
  double& slip_B = g0[slot(Watch::slip_B)];
  if (slip_B == 0) slip_B = slip_[1] == 0 ? 1.0 : slip_[1] * (x[1] != 0 ? x[1] : dir);
  const auto state_at = [&](double ts) {
    State s;
    stepper.calc_state(ts, s);
    return s;
  };
  while (true) {
    std::pair<double, double> span;
    const double t_before = stepper.current_time();
    // A step with a stage past the end of B's branch is taken again from its start with half
    // the step, until the step is within the event tolerance: the end of the branch is then
    // located as closely as any event, whatever step the controller happened to be taking.
    const auto branch_ends = [&](const State& from, double at, double step) {
      if (step > opt_.event_tol) {
        stepper.initialize(from, at, 0.5 * step);
        return false;
      }
      t = at;
      x = from;
      // The branch is also lost where a tip passes a vertex or an end of the terrain: a tip
      // within a few such steps of one has reached it.
      if (const auto k = kin(x[0])) {
        const double reach =
            4 * step * std::max(std::abs(k->dp_A.x()), std::abs(k->dp_B.x())) * std::abs(x[1]) +
            kReachTol;
        std::vector<double> g;
        values_at(x, g);
        for (std::size_t i = kFixedSlots; i < slots_.size(); ++i)
          if (std::abs(g[i]) <= reach) {
            reached(i, t, x);
            return true;
          }
      }
      jump(t, x, "tip B cannot stay on the terrain (its branch ends)");
      return true;
    };
    try {
      span = stepper.do_step(rhs);
    } catch (const BranchLost&) {
      // The stepper keeps its state and time when a stage throws.
      if (branch_ends(stepper.current_state(), t_before, stepper.current_time_step())) return false;
      continue;
    }
    const double t0 = span.first, t1 = span.second;
    try {
      values_at(stepper.current_state(), g1);
    } catch (const BranchLost&) {
      if (branch_ends(state_at(t0), t0, t1 - t0)) return false;
      continue;
    }
    keep_chart_point(t1, stepper.current_state());
    // The earliest event function to change sign in the step, located by bisection on the
    // dense output.
    double te = std::numeric_limits<double>::infinity();
    std::size_t which = 0;
    for (std::size_t i = 0; i < g1.size() && i < g0.size(); ++i) {
      if (!((g0[i] > 0 && g1[i] <= 0) || (g0[i] < 0 && g1[i] >= 0))) continue;
      double lo = t0, hi = t1;
      const double s0 = g0[i];
      while (hi - lo > opt_.event_tol) {
        const double mid = 0.5 * (lo + hi);
        // No time between lo and hi (the spacing of doubles there exceeds event_tol): located.
        if (mid <= lo || mid >= hi) break;
        double gm;
        try {
          gm = value_at(state_at(mid), i);
        } catch (const BranchLost&) {
          gm = -s0;
        }
        ((gm > 0) == (s0 > 0) && gm != 0 ? lo : hi) = mid;
      }
      if (hi < te) te = hi, which = i;
    }
    const double stop_at = std::min(te, t_end_);
    samples_until(std::min(t1, stop_at), state_at);
    if (std::isfinite(te) && te <= t_end_) {
      x = state_at(te);
      t = te;
      return reached(which, t, x);
    }
    if (t1 >= t_end_) {
      x = state_at(t_end_);
      t = t_end_;
      if (last_sample_t_ < t_end_) sample(t, x, false);
      event(t, EventKind::end_time, "");
      finish(SimulationStatus::completed, "reached the end time");
      return false;
    }
    g0.swap(g1);
  }
}

Simulation Simulator::run(double q0, double v0) {
  Workspace ws;
  const Pose p = rest_pose(m_, ws, q0);
  if (p.status != PoseStatus::ok || p.contacts[1].feature != Feature::B_tip ||
      p.contacts[0].on_vertex || p.contacts[1].on_vertex) {
    finish(SimulationStatus::no_pose,
           p.status != PoseStatus::ok
               ? describe(p)
               : "the one-coordinate model needs both tips on smooth terrain at the start");
    return sim_;
  }
  pitch_ = p.pitch;
  double t = 0;
  State x{q0, v0};
  for (long phases = 0;; ++phases) {
    const auto k = kin(x[0]);
    if (!k) {
      finish(SimulationStatus::jump, "tip B cannot stay on the terrain");
      return sim_;
    }
    int dir = x[1] > 0 ? 1 : (x[1] < 0 ? -1 : 0);
    if (dir == 0) {
      // At rest: the static test with μ_s decides; else slide the one consistent way.
      StaticsOptions so;
      so.mu = std::array<double, 2>{m_.robot.mu_static(kFootA), m_.robot.mu_static(kFootB)};
      const Statics st = statics(m_, static_pose(m_, *k), so);
      if (st.feasible) {
        std::array<double, 2> normal{};
        if (const auto& f = st.mu_star_forces ? st.mu_star_forces : st.particular)
          normal = {(*f)[0].dot(k->n_A), (*f)[1].dot(k->n_B)};
        event(t, EventKind::stick, "the static test holds with μ_s");
        if (last_sample_t_ < t)
          sample(t, x, true, normal);
        else
          sim_.samples.back().stuck = true, sim_.samples.back().normal_forces = normal;
        while (every_ > 0 && static_cast<double>(next_sample_) * every_ <= t_end_ + 1e-15) {
          const double ts = static_cast<double>(next_sample_++) * every_;
          if (ts > last_sample_t_) sample(ts, x, true, normal);
        }
        if (last_sample_t_ < t_end_) sample(t_end_, x, true, normal);
        event(t_end_, EventKind::end_time, "");
        finish(SimulationStatus::completed, "at rest: the robot sticks");
        return sim_;
      }
      // A direction is consistent when q̈ points along it with both tips pressing; one whose q̈
      // points along it but needs a tip to pull is a lift-off at once.
      int found = 0, lifting = 0, lift_dir = 0;
      for (int d : {1, -1}) {
        const Sliding s = sliding_dynamics(m_, *k, 0.0, slip_signs(*k, d));
        if (!s.solvable || !(s.qdd * d > 0)) continue;
        if (s.normal[0] >= 0 && s.normal[1] >= 0)
          dir = d, ++found;
        else
          lift_dir = d, ++lifting;
      }
      if (found == 0 && lifting == 1) {
        slip_ = slip_signs(*k, lift_dir);
        const Sliding s = sliding_dynamics(m_, *k, 0.0, slip_);
        if (last_sample_t_ < t) sample(t, x, false);
        event(t, EventKind::lift_off,
              s.normal[0] < 0 ? "N_A < 0: foot A lifts off" : "N_B < 0: foot B lifts off");
        finish(SimulationStatus::lift_off, "a foot lifts off: the one-coordinate model ends");
        return sim_;
      }
      if (found != 1) {
        event(t, EventKind::painleve,
              found == 0 ? "no sliding direction is consistent"
                         : "both sliding directions are consistent");
        finish(SimulationStatus::painleve, "the sliding problem has no unique consistent solution");
        return sim_;
      }
      event(t, EventKind::slide, dir > 0 ? "towards +x" : "towards −x");
    }
    slip_ = slip_signs(*k, dir);
    const Sliding s = sliding_dynamics(m_, *k, x[1], slip_);
    if (!s.solvable) {
      event(t, EventKind::painleve, "the sliding system is singular");
      finish(SimulationStatus::painleve, "the sliding system is singular");
      return sim_;
    }
    if (t == 0 && last_sample_t_ < 0) sample(0, x, false);
    if (s.normal[0] < 0 || s.normal[1] < 0) {
      event(t, EventKind::lift_off,
            s.normal[0] < 0 ? "N_A < 0: foot A lifts off" : "N_B < 0: foot B lifts off");
      finish(SimulationStatus::lift_off, "a foot lifts off: the one-coordinate model ends");
      return sim_;
    }
    if (t >= t_end_) {
      event(t, EventKind::end_time, "");
      finish(SimulationStatus::completed, "reached the end time");
      return sim_;
    }
    // Every phase after the first follows a stop or a slip reversal.
    if (phases > opt_.max_stops) {
      finish(SimulationStatus::too_many_stops,
             numeric::text("too many stops (more than ", opt_.max_stops,
                           "): the motion does not settle"));
      return sim_;
    }
    if (!phase(t, x, dir)) return sim_;
  }
}

}  // namespace

Simulation simulate(const Model& model, double q0, double v0, double t_end, double sample_every,
                    const DynamicsOptions& options) {
  validate_simulation(q0, v0, t_end, sample_every, options);
  return Simulator(model, t_end, sample_every, options).run(q0, v0);
}

}  // namespace footing

// The hybrid simulation (docs/model.md §5): sliding phases with fixed slip signs integrated with
// dense output, the events of a named table located by bisection, and the static test at rest.

#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <functional>
#include <limits>

#include "footing/dynamics.hpp"
#include "footing/statics.hpp"
#include "numeric/text.hpp"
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
};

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
  sample(t, x, false);
  switch (s.watch) {
    case Watch::lift_off_A:
    case Watch::lift_off_B:
      event(
          t, EventKind::lift_off,
          s.watch == Watch::lift_off_A ? "N_A = 0: foot A lifts off" : "N_B = 0: foot B lifts off");
      finish(SimulationStatus::lift_off, "a foot lifts off: the one-coordinate model ends");
      return false;
    case Watch::branch_end:
      event(t, EventKind::jump, "the circle about A is tangent to the terrain at B");
      finish(SimulationStatus::jump, "tip B would jump: the one-coordinate model ends");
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
      event(t, EventKind::jump, "tip B cannot stay on the terrain (its branch ends)");
      finish(SimulationStatus::jump, "tip B would jump: the one-coordinate model ends");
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

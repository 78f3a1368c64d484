// Stage `dynamics` (MODEL.md §5): the pose along B's branch with exact derivatives, the 3×3
// Newton–Euler system while sliding, and the hybrid simulation with located events.
#include "footing/dynamics.hpp"

#include <Eigen/Dense>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <limits>

#include "footing/statics.hpp"
#include "numeric/text.hpp"
#include "pose/implicit.hpp"
#include "terrain/piece_geometry.hpp"

namespace footing {
namespace {

constexpr int kNewtonIterations = 60;
constexpr double kPitchTol = 1e-14;  // Newton on the pitch stops below this step, rad
constexpr int kMaxPhases =
    100000;  // sliding phases before giving up (a Zeno-like cascade of stops)

// The terrain's height and derivatives at x from the piece there (not at a vertex).
std::optional<Jet> jet(const Terrain& t, double x) {
  if (!(x >= t.x_min() && x <= t.x_max())) return std::nullopt;
  thread_local std::vector<Piece> ps;
  // A wide window: straight pieces clipped to it keep their slope exact to rounding.
  t.pieces(x - 0.5, x + 0.5, ps);
  for (const Piece& pc : ps)
    if (!piece::vertical(pc) && x >= piece::x_lo(pc) && x <= piece::x_hi(pc))
      return piece::jet_at(t, pc, x);
  return std::nullopt;
}

Vec2 tangent_of(const Jet& j) { return Vec2(1.0, j.dh).normalized(); }

// A Pose from branch kinematics, for the static test with the statics stage.
Pose pose_of(const Model& m, const Kinematics& k) {
  const Robot& r = m.robot;
  const Vec2 a = r.tip_B(kFootA);
  Pose p;
  p.status = PoseStatus::ok;
  p.q = k.q;
  p.pitch = k.pitch;
  p.feet_W = {k.p_A, k.p_B};
  p.hips_W = {k.p_A + rotate(r.hip_B(kFootA) - a, k.pitch),
              k.p_A + rotate(r.hip_B(kFootB) - a, k.pitch)};
  p.com_W = k.com;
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

double energy(const Model& m, const Kinematics& k, double v) {
  return 0.5 * generalized_mass(m, k) * v * v + m.weight() * k.com.y();
}

}  // namespace

std::optional<Kinematics> branch_kinematics(const Model& m, double q, double pitch_guess) {
  const Terrain& t = *m.terrain;
  const Robot& r = m.robot;
  const auto jA = jet(t, q);
  if (!jA) return std::nullopt;
  const Vec2 relB = r.tip_B(kFootB) - r.tip_B(kFootA);
  double beta = pitch_guess;
  Jet jB;
  Vec2 w;
  bool converged = false;
  for (int i = 0; i < kNewtonIterations; ++i) {
    w = rotate(relB, beta);
    const auto j = jet(t, q + w.x());
    if (!j) return std::nullopt;
    jB = *j;
    const double F = jA->h + w.y() - jB.h, Fb = w.x() + jB.dh * w.y();
    if (Fb == 0.0 || !std::isfinite(Fb)) return std::nullopt;
    const double step = F / Fb;
    beta -= step;
    // Converged when the step is at rounding level (F itself is only known to rounding).
    if (std::abs(step) <= kPitchTol * std::max(1.0, std::abs(beta)) ||
        (i >= 2 && std::abs(F) <= 1e-14 * (1 + std::abs(q) + r.tip_distance()))) {
      converged = true;
      break;
    }
  }
  if (!converged) return std::nullopt;
  w = rotate(relB, beta);
  const auto j = jet(t, q + w.x());
  if (!j) return std::nullopt;
  jB = *j;
  Kinematics k;
  k.q = q;
  k.pitch = beta;
  k.p_A = {q, jA->h};
  k.p_B = k.p_A + w;
  const Vec2 g = rotate(r.com_B() - r.tip_B(kFootA), beta);
  k.com = k.p_A + g;
  k.t_A = tangent_of(*jA);
  k.t_B = tangent_of(jB);
  k.n_A = perp(k.t_A);
  k.n_B = perp(k.t_B);
  const implicit::Partials F = implicit::point_on_curve(*jA, jB, w);
  k.F_beta = F.b;
  std::tie(k.dpitch, k.d2pitch) = implicit::pitch_slopes(F);
  k.dp_A = {1.0, jA->dh};
  const Vec2 d2pA(0.0, jA->d2h);
  k.dcom = k.dp_A + perp(g) * k.dpitch;
  k.d2com = d2pA + perp(g) * k.d2pitch - g * (k.dpitch * k.dpitch);
  k.dp_B = k.dp_A + perp(w) * k.dpitch;
  return k;
}

double generalized_mass(const Model& m, const Kinematics& k) {
  return m.robot.mass() * k.dcom.squaredNorm() + m.robot.inertia() * k.dpitch * k.dpitch;
}

std::array<int, 2> slip_signs(const Kinematics& k, double v) {
  const auto sgn = [](double x) { return x > 0 ? 1 : (x < 0 ? -1 : 0); };
  return {sgn(k.t_A.dot(k.dp_A) * v), sgn(k.t_B.dot(k.dp_B) * v)};
}

Sliding sliding_dynamics(const Model& m, const Kinematics& k, double v, std::array<int, 2> slip) {
  const Robot& r = m.robot;
  const double mass = r.mass(), I = r.inertia();
  const Vec2 d_A = k.n_A - r.mu_kinetic(kFootA) * slip[0] * k.t_A;
  const Vec2 d_B = k.n_B - r.mu_kinetic(kFootB) * slip[1] * k.t_B;
  const Vec2 rA = k.p_A - k.com, rB = k.p_B - k.com;
  Eigen::Matrix3d A;
  A << mass * k.dcom.x(), -d_A.x(), -d_B.x(), mass * k.dcom.y(), -d_A.y(), -d_B.y(), I * k.dpitch,
      -cross(rA, d_A), -cross(rB, d_B);
  const Eigen::Vector3d b(-mass * k.d2com.x() * v * v, -m.weight() - mass * k.d2com.y() * v * v,
                          -I * k.d2pitch * v * v);
  Sliding s;
  const Eigen::FullPivLU<Eigen::Matrix3d> lu(A);
  if (!lu.isInvertible()) return s;
  const Eigen::Vector3d x = lu.solve(b);
  s.qdd = x[0];
  s.normal = {x[1], x[2]};
  s.solvable = std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2]);
  return s;
}

std::string_view to_string(EventKind k) {
  switch (k) {
    case EventKind::stop:
      return "stop";
    case EventKind::stick:
      return "stick";
    case EventKind::slide:
      return "slide";
    case EventKind::lift_off:
      return "lift_off";
    case EventKind::jump:
      return "jump";
    case EventKind::vertex:
      return "vertex";
    case EventKind::terrain_end:
      return "terrain_end";
    case EventKind::painleve:
      return "painleve";
    case EventKind::end_time:
      return "end_time";
  }
  return "?";
}

std::string_view to_string(SimulationStatus s) {
  switch (s) {
    case SimulationStatus::completed:
      return "completed";
    case SimulationStatus::lift_off:
      return "lift_off";
    case SimulationStatus::jump:
      return "jump";
    case SimulationStatus::vertex:
      return "vertex";
    case SimulationStatus::terrain_end:
      return "terrain_end";
    case SimulationStatus::painleve:
      return "painleve";
    case SimulationStatus::no_pose:
      return "no_pose";
  }
  return "?";
}

namespace {

using State = std::array<double, 2>;  // q, q̇

// Thrown from the right-hand side when the branch cannot be followed (B jumps or leaves).
struct BranchLost {};

class Simulator {
 public:
  Simulator(const Model& m, double t_end, double every, const DynamicsOptions& o)
      : m_(m), t_end_(t_end), every_(every), opt_(o) {}

  Simulation run(double q0, double v0);

 private:
  std::optional<Kinematics> kin(double q) {
    auto k = branch_kinematics(m_, q, pitch_);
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
  // Event functions at a state: v, N_A, N_B, F_β, B's slip speed, distances to vertices and ends.
  std::vector<double> events_at(const State& x);
  bool phase(double& t, State& x, int dir);

  const Model& m_;
  double t_end_, every_;
  DynamicsOptions opt_;
  Simulation sim_;
  double pitch_ = 0;
  long next_sample_ = 0;
  double last_sample_t_ = -1;
  std::array<int, 2> slip_{};
  std::vector<double> vertex_x_;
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

std::vector<double> Simulator::events_at(const State& x) {
  const auto k = kin(x[0]);
  if (!k) throw BranchLost{};
  const Sliding s = sliding_dynamics(m_, *k, x[1], slip_);
  std::vector<double> g = {x[1], s.normal[0], s.normal[1], k->F_beta, k->t_B.dot(k->dp_B)};
  for (double xv : vertex_x_) {
    g.push_back(k->p_A.x() - xv);
    g.push_back(k->p_B.x() - xv);
  }
  const Terrain& t = *m_.terrain;
  if (std::isfinite(t.x_min())) g.push_back(std::min(k->p_A.x(), k->p_B.x()) - t.x_min());
  if (std::isfinite(t.x_max())) g.push_back(t.x_max() - std::max(k->p_A.x(), k->p_B.x()));
  return g;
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
  // The vertices near the tips (their x), re-read every phase: a phase moves the robot little.
  {
    const auto k = kin(x[0]);
    vertex_x_.clear();
    std::vector<Piece> ps;
    const double reach = m_.robot.tip_distance() + 1.0;
    m_.terrain->pieces(x[0] - reach, x[0] + 2 * reach, ps);
    std::vector<Vertex> vs;
    piece::vertices_between(*m_.terrain, ps, vs);
    for (const Vertex& v : vs) vertex_x_.push_back(v.point.x());
    (void)k;
  }
  auto stepper =
      ode::make_dense_output(opt_.atol, opt_.rtol, opt_.max_step, ode::runge_kutta_dopri5<State>());
  stepper.initialize(x, t, std::min(1e-4, opt_.max_step));
  std::vector<double> g0 = events_at(x);
  if (x[1] == 0) g0[0] = dir;  // leaving rest: v moves away from 0 towards dir
  if (g0[4] == 0) g0[4] = slip_[1] == 0 ? 1.0 : slip_[1] * (x[1] != 0 ? x[1] : dir);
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
    std::vector<double> g1;
    try {
      g1 = events_at(stepper.current_state());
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
        double gm;
        try {
          gm = events_at(state_at(mid))[i];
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
      const std::size_t nv = vertex_x_.size();
      if (which == 0) {
        x[1] = 0;
        sample(t, x, false);
        event(t, EventKind::stop, "q̇ = 0");
        return true;
      }
      sample(t, x, false);
      if (which == 1 || which == 2) {
        event(t, EventKind::lift_off,
              which == 1 ? "N_A = 0: foot A lifts off" : "N_B = 0: foot B lifts off");
        finish(SimulationStatus::lift_off, "a foot lifts off: the one-coordinate model ends");
        return false;
      }
      if (which == 3) {
        event(t, EventKind::jump, "the circle about A is tangent to the terrain at B");
        finish(SimulationStatus::jump, "tip B would jump: the one-coordinate model ends");
        return false;
      }
      if (which == 4) {
        event(t, EventKind::slide, "tip B's slip reverses");
        return true;
      }
      if (which < 5 + 2 * nv) {
        const double xv = vertex_x_[(which - 5) / 2];
        event(t, EventKind::vertex,
              numeric::text("tip ", (which - 5) % 2 ? "B" : "A",
                            " reaches the vertex at x = ", numeric::general(xv, 12)));
        finish(SimulationStatus::vertex, "a tip reaches a non-smooth point of the terrain");
        return false;
      }
      event(t, EventKind::terrain_end, "a tip reaches the end of the terrain");
      finish(SimulationStatus::terrain_end, "a tip reaches the end of the terrain");
      return false;
    }
    if (t1 >= t_end_) {
      x = state_at(t_end_);
      t = t_end_;
      if (last_sample_t_ < t_end_) sample(t, x, false);
      event(t, EventKind::end_time, "");
      finish(SimulationStatus::completed, "reached the end time");
      return false;
    }
    g0 = g1;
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
  for (int n = 0; n < kMaxPhases; ++n) {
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
      const Statics st = statics(m_, pose_of(m_, *k), so);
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
    if (!phase(t, x, dir)) return sim_;
  }
  finish(SimulationStatus::painleve, "too many stops: the motion does not settle");
  return sim_;
}

}  // namespace

Simulation simulate(const Model& model, double q0, double v0, double t_end, double sample_every,
                    const DynamicsOptions& options) {
  return Simulator(model, t_end, sample_every, options).run(q0, v0);
}

}  // namespace footing

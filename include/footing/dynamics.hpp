// Dynamics (docs/model.md §5): the seed's d'Alembert model in the one coordinate q = x_A, both tips
// on a smooth terrain, fixed legs, Coulomb friction with static and kinetic coefficients, events.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "footing/model.hpp"
#include "footing/pose.hpp"

namespace footing {

/// The pose as a function of q on the branch where tip B stays on the terrain, with its exact
/// derivatives (implicit differentiation of F(q, β) = h(q) + w_y − h(q + w_x) = 0, w = R(β)·(B −
/// A)).
struct Kinematics {
  double q = 0, pitch = 0;                                          ///< m, rad
  Vec2 p_A = Vec2::Zero(), p_B = Vec2::Zero(), com = Vec2::Zero();  ///< world frame, m
  Vec2 n_A = Vec2::UnitY(), n_B = Vec2::UnitY();   ///< outward terrain normals at the tips
  Vec2 t_A = Vec2::UnitX(), t_B = Vec2::UnitX();   ///< unit tangents (towards +x)
  double dpitch = 0, d2pitch = 0;                  ///< β′, β″
  Vec2 dcom = Vec2::Zero(), d2com = Vec2::Zero();  ///< G′, G″
  Vec2 dp_A = Vec2::Zero(), dp_B = Vec2::Zero();   ///< p_A′, p_B′ (both tangent to the terrain)
  double F_beta = 0;  ///< ∂F/∂β: B's branch ends (B would jump) where it vanishes
};

/// Solves the branch at q by Newton's method on the pitch from `pitch_guess` (a nearby solution).
/// nullopt when it does not converge, or a tip is off the terrain's x range. `scratch` holds the
/// terrain pieces near the tips, reused from call to call.
std::optional<Kinematics> branch_kinematics(const Model& model, double q, double pitch_guess,
                                            std::vector<Piece>& scratch);
/// The same with a buffer of its own.
std::optional<Kinematics> branch_kinematics(const Model& model, double q, double pitch_guess);

/// The generalised mass M(q) = m·|G′|² + I_G·β′², kg.
double generalized_mass(const Model& model, const Kinematics& k);

/// The accelerations and normal forces of the Newton–Euler system while sliding.
struct Sliding {
  double qdd = 0;                  ///< q̈, m/s²
  std::array<double, 2> normal{};  ///< N_A, N_B, N (≥ 0 while both tips press)
  bool solvable = false;           ///< the 3×3 system is regular
};

/// m·G̈ = F_A + F_B + W and I_G·β̈ = Σ (p_i − G) × F_i with G̈ = G′q̈ + G″v², β̈ = β′q̈ + β″v² and
/// F_i = N_i·(n_i − μ_k,i·s_i·t_i), solved for (q̈, N_A, N_B). s_i ∈ {−1, 0, +1} is the sign of the
/// tip's slip velocity along t_i (0: no friction at that tip).
Sliding sliding_dynamics(const Model& model, const Kinematics& k, double v,
                         std::array<int, 2> slip);

/// The slip signs of both tips for motion in the direction of `v` (or of `direction` when v = 0).
std::array<int, 2> slip_signs(const Kinematics& k, double v_or_direction);

/// Integration and event settings (scenario keys dynamics.*).
struct DynamicsOptions {
  double rtol = 1e-10;       ///< relative tolerance of the integrator
  double atol = 1e-12;       ///< absolute tolerance (m, m/s)
  double max_step = 1e-2;    ///< largest integration step, s
  double event_tol = 1e-12;  ///< events are located to this, s (well within 1e-9 s)
  /// Sliding phases started again after a stop or a slip reversal, at most: one more ends the
  /// simulation with status too_many_stops (a motion that chatters without settling).
  long max_stops = 100000;

  /// Throws SpecError naming the field (dynamics.rtol, ...), its value and the allowed range
  /// where a simulation would hang or mislead: rtol, atol, max_step and event_tol must be finite
  /// numbers > 0, max_stops >= 0.
  void validate() const;
};

/// Throws SpecError where simulate's arguments would hang or mislead: options.validate(); q0 and
/// v0 finite; t_end and sample_every finite and >= 0 (sample_every 0: samples at the events
/// only); at most 1e9 steps of max_step and 1e7 samples up to t_end.
void validate_simulation(double q0, double v0, double t_end, double sample_every,
                         const DynamicsOptions& options);

enum class EventKind {
  stop,         ///< q̇ reaches 0
  stick,        ///< at rest, the static test holds: the robot stays
  slide,        ///< it starts (or goes on) sliding, in the direction the detail names
  lift_off,     ///< N_A or N_B reaches 0: the one-coordinate model ends
  jump,         ///< B's branch ends: tip B would jump
  vertex,       ///< a tip reaches a non-smooth point of the terrain
  terrain_end,  ///< a tip reaches the end of the terrain
  painleve,     ///< the sliding system is singular or has no consistent solution
  end_time      ///< the requested end time
};
std::string_view to_string(EventKind k);

struct SimulationEvent {
  double t = 0;
  EventKind kind = EventKind::end_time;
  std::string detail;
};

/// One sample of the motion. Energy E = T + V, V = m·g·y_G (datum y = 0).
struct SimulationSample {
  double t = 0, q = 0, v = 0;
  std::array<double, 2> normal_forces{};  ///< N_A, N_B (while stuck: those of the μ* solution)
  double energy = 0;
  bool stuck = false;
};

enum class SimulationStatus {
  completed,
  lift_off,
  jump,
  vertex,
  terrain_end,
  painleve,
  too_many_stops,  ///< more than DynamicsOptions::max_stops stops: the motion does not settle
  no_pose
};
std::string_view to_string(SimulationStatus s);

struct Simulation {
  SimulationStatus status = SimulationStatus::completed;
  std::string message;
  std::vector<SimulationSample> samples;  ///< every `sample_every` plus every event time
  std::vector<SimulationEvent> events;
};

/// Simulates from the rest pose at q0 with q̇ = v0 until t_end (s), sampling every
/// `sample_every` (s). Kinetic friction μ_k while sliding, static test with μ_s at rest.
/// Throws SpecError for arguments validate_simulation refuses.
Simulation simulate(const Model& model, double q0, double v0, double t_end, double sample_every,
                    const DynamicsOptions& options = {});

}  // namespace footing

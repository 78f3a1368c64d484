// The friction a robot needs to stand on a slope of θ degrees (argument; default 20), at a few
// places of foot A: μ* = tan θ wherever both feet are on the slope.
#include <cstdio>
#include <cstdlib>
#include <footing/analysis.hpp>
#include <numbers>

int main(int argc, char** argv) {
  const double theta_deg = argc > 1 ? std::atof(argv[1]) : 20.0;

  footing::ModelSpec spec;  // spec → compile → immutable model
  spec.robot.spine_length = 0.30;
  spec.robot.leg_lengths = {0.10, 0.12};
  spec.robot.mass = 1.5;
  spec.terrain = footing::SlopeSpec{theta_deg * std::numbers::pi / 180.0};
  const footing::Model model = footing::compile(spec);  // throws footing::SpecError

  footing::Workspace ws;  // scratch memory: one per thread
  for (double q : {-0.2, 0.0, 0.15, 0.4}) {
    const footing::Analysis a = footing::analyze(model, ws, q);
    if (a.pose.status != footing::PoseStatus::ok || !a.statics || !a.statics->mu_star_factor) {
      // No pose, or no μ*, is an outcome, not an error.
      std::printf("q = %g: %s\n", q, footing::describe(a.pose).c_str());
      continue;
    }
    std::printf("q = %g  pitch = %.12g rad  mu* = %.12g\n", q, a.pose.pitch,
                *a.statics->mu_star_factor);
  }
}

// The limits on what one simulation may ask for, checked before it starts (docs/cli.md, "Limits").
#include <fmt/format.h>

#include "cli.hpp"

namespace footing::cli {

std::optional<std::string> too_many_samples(double t_end, double every) {
  // The samples are held in memory until written: about 1.4 kB each while a JSON document of
  // them is built.
  const double intervals = t_end / every;
  if (intervals <= kMaxSampleIntervals) return std::nullopt;
  return fmt::format(
      "asks for {:.0f} sample intervals over {:g} s; at most {:.0f} (the sample limit, "
      "docs/cli.md)",
      intervals, t_end, kMaxSampleIntervals);
}

std::optional<std::string> too_long_a_simulation(double t_end, double max_step) {
  // The integrator takes at least t_end / max_step steps, each a few microseconds.
  const double steps = t_end / max_step;
  if (steps <= kMaxSimulationSteps) return std::nullopt;
  return fmt::format(
      "longer than {:.0f} steps of dynamics.max_step = {:g} s, at most {:g} s (the simulation "
      "length limit, docs/cli.md)",
      kMaxSimulationSteps, max_step, kMaxSimulationSteps * max_step);
}

}  // namespace footing::cli

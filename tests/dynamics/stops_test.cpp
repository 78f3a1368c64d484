// A motion that keeps stopping ends with its own status, too_many_stops, once more than
// DynamicsOptions::max_stops new sliding phases would start.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "footing/dynamics.hpp"
#include "footing/output.hpp"
#include "footing/scenario.hpp"

namespace {

using namespace footing;

long count(const Simulation& s, EventKind k) {
  return std::count_if(s.events.begin(), s.events.end(),
                       [k](const SimulationEvent& e) { return e.kind == k; });
}

// Frictionless on the seed's sinusoid and released at rest at q = 0.05, the robot swings between
// two turning points, stopping at each: a conservative motion, its stops half a period apart.
TEST(Stops, MoreThanMaxStopsEndsWithTooManyStops) {
  const Model m = compile(
      load_scenario(std::string(FOOTING_SOURCE_DIR) + "/examples/dynamics_sinusoid.yaml").model);
  const double t_end = 3.0;
  const Simulation free = simulate(m, 0.05, 0.0, t_end, 0.01);
  ASSERT_EQ(free.status, SimulationStatus::completed) << free.message;
  ASSERT_GE(count(free, EventKind::stop), 4);
  std::vector<double> stops;
  for (const SimulationEvent& e : free.events)
    if (e.kind == EventKind::stop) stops.push_back(e.t);
  // The swing's half period, by conservation: every stop another half period on.
  for (std::size_t i = 1; i < stops.size(); ++i)
    EXPECT_NEAR(stops[i] - stops[i - 1], stops[0], 1e-7) << i;

  for (long max_stops : {0L, 1L, 2L}) {
    DynamicsOptions o;
    o.max_stops = max_stops;
    const Simulation s = simulate(m, 0.05, 0.0, t_end, 0.01, o);
    EXPECT_EQ(s.status, SimulationStatus::too_many_stops) << s.message;
    EXPECT_EQ(s.message, "too many stops (more than " + std::to_string(max_stops) +
                             "): the motion does not settle");
    // The phase after the last stop allowed ends at the next stop: max_stops + 1 stops, the same
    // as the free run's, and the motion ends there.
    ASSERT_EQ(count(s, EventKind::stop), max_stops + 1);
    const double last = stops[static_cast<std::size_t>(max_stops)];
    for (std::size_t i = 0; i < s.events.size(); ++i) {
      EXPECT_EQ(s.events[i].kind, free.events[i].kind) << i;
      EXPECT_EQ(s.events[i].t, free.events[i].t) << i;
    }
    ASSERT_FALSE(s.samples.empty());
    EXPECT_EQ(s.samples.back().t, last);
    EXPECT_EQ(to_string(s.status), "too_many_stops");
    EXPECT_EQ(to_json(s)["status"], "too_many_stops");
  }
  // Enough stops allowed: the run is the free one.
  DynamicsOptions o;
  o.max_stops = count(free, EventKind::stop);
  EXPECT_EQ(simulate(m, 0.05, 0.0, t_end, 0.01, o).status, SimulationStatus::completed);
}

}  // namespace

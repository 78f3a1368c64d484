// What the dynamics refuse: DynamicsOptions::validate and validate_simulation name the field, its
// value and the allowed range for settings that would hang or mislead, and simulate calls them.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "footing/dynamics.hpp"
#include "footing/error.hpp"
#include "footing/scenario.hpp"

namespace {

using namespace footing;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// The frictionless sinusoid of the seed's §2.3: released at rest it oscillates and stops at each
// turning point.
Model sinusoid() {
  return compile(
      load_scenario(std::string(FOOTING_SOURCE_DIR) + "/examples/dynamics_sinusoid.yaml").model);
}

template <class F>
SpecError refusal(F&& f) {
  try {
    f();
  } catch (const SpecError& e) {
    return e;
  }
  ADD_FAILURE() << "no SpecError";
  return SpecError("", "", "");
}

TEST(Options, TheDefaultsAreValid) {
  EXPECT_NO_THROW(DynamicsOptions{}.validate());
  EXPECT_NO_THROW(validate_simulation(0.05, 0.0, 3.0, 0.01, {}));
  EXPECT_NO_THROW(validate_simulation(0.05, -1.0, 0.0, 0.0, {}));  // t_end 0, events only
}

TEST(Options, EachToleranceAndTheLargestStepMustBeFiniteAndPositive) {
  for (auto [field, member] : {std::pair{"dynamics.rtol", &DynamicsOptions::rtol},
                               std::pair{"dynamics.atol", &DynamicsOptions::atol},
                               std::pair{"dynamics.max_step", &DynamicsOptions::max_step},
                               std::pair{"dynamics.event_tol", &DynamicsOptions::event_tol}}) {
    for (double bad : {0.0, -0.0, -1e-3, kNaN, kInf, -kInf}) {
      DynamicsOptions o;
      o.*member = bad;
      const SpecError e = refusal([&] { o.validate(); });
      EXPECT_EQ(e.field(), field);
      EXPECT_EQ(e.value(), fmt::format("{}", bad));
      EXPECT_EQ(e.rule(), "must be a finite number > 0") << field;
    }
    DynamicsOptions o;
    o.*member = 1e-300;  // tiny but positive is the caller's choice
    EXPECT_NO_THROW(o.validate()) << field;
  }
  DynamicsOptions o;
  o.max_stops = -1;
  const SpecError e = refusal([&] { o.validate(); });
  EXPECT_EQ(e.field(), "dynamics.max_stops");
  EXPECT_EQ(e.value(), "-1");
  EXPECT_EQ(e.rule(), "must be >= 0");
  o.max_stops = 0;
  EXPECT_NO_THROW(o.validate());
}

TEST(Options, SimulateRefusesArgumentsThatWouldHangOrMislead) {
  const Model m = sinusoid();
  struct Case {
    double q0, v0, t_end, every;
    const char* field;
    const char* rule;
  };
  for (const Case& c : {
           Case{0.05, 0, kNaN, 0.01, "t_end", "must be a finite number >= 0"},
           Case{0.05, 0, -1.0, 0.01, "t_end", "must be a finite number >= 0"},
           Case{0.05, 0, kInf, 0.01, "t_end", "must be a finite number >= 0"},
           Case{0.05, 0, 1.0, -0.01, "sample_every", "must be a finite number >= 0"},
           Case{0.05, 0, 1.0, kNaN, "sample_every", "must be a finite number >= 0"},
           Case{0.05, 0, 1.0, kInf, "sample_every", "must be a finite number >= 0"},
           Case{0.05, kNaN, 1.0, 0.01, "v0", "must be a finite number"},
           Case{kInf, 0, 1.0, 0.01, "q0", "must be a finite number"},
           // 1e9 steps of max_step = 0.01 s reach 1e7 s; 1e7 samples of 1e-8 s reach 0.1 s.
           Case{0.05, 0, 2e7, 0.0, "t_end",
                "must be <= 1e+07 s: at most 1e+09 steps of dynamics.max_step = 0.01 s"},
           Case{0.05, 0, 1.0, 1e-8, "sample_every",
                "must be 0 or >= 1e-07 s: at most 1e+07 samples up to t_end = 1 s"},
       }) {
    const SpecError e = refusal([&] { (void)simulate(m, c.q0, c.v0, c.t_end, c.every); });
    EXPECT_EQ(e.field(), c.field);
    EXPECT_EQ(e.rule(), c.rule) << c.field;
  }
  // The options are checked too: with max_step = 0 the integrator would never leave t = 0.
  DynamicsOptions o;
  o.max_step = 0;
  EXPECT_EQ(refusal([&] { (void)simulate(m, 0.05, 0.0, 1.0, 0.01, o); }).field(),
            "dynamics.max_step");
  // At the limits themselves a run is allowed.
  EXPECT_NO_THROW(validate_simulation(0.05, 0.0, 1e7, 0.0, {}));
  EXPECT_NO_THROW(validate_simulation(0.05, 0.0, 1.0, 1e-7, {}));
}

// An event tolerance finer than the spacing of doubles near the event's time (1.1e-16 s just
// above 0.5 s) cannot be met: the bisection stops where no time lies between its ends, and finds
// the event where the default tolerance does.
TEST(Options, AnEventToleranceFinerThanTheTimesSpacingStillEnds) {
  const Model m = sinusoid();
  DynamicsOptions fine;
  fine.event_tol = 1e-20;
  const Simulation a = simulate(m, 0.05, 0.0, 1.0, 0.1), b = simulate(m, 0.05, 0.0, 1.0, 0.1, fine);
  EXPECT_EQ(b.status, SimulationStatus::completed) << b.message;
  ASSERT_EQ(a.events.size(), b.events.size());
  ASSERT_GE(b.events.size(), 3u);
  EXPECT_EQ(b.events[1].kind, EventKind::stop);
  for (std::size_t i = 0; i < a.events.size(); ++i) {
    EXPECT_EQ(a.events[i].kind, b.events[i].kind);
    EXPECT_NEAR(a.events[i].t, b.events[i].t, 1e-10) << i;
  }
  EXPECT_GT(b.events[1].t, 0.5);  // where 1e-20 s is below the spacing of doubles
}

}  // namespace

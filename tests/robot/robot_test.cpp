// Robot: validation of every field (SpecError naming it, docs/scenario.md keys) and the rigid
// geometry of docs/model.md §1 derived by hand.
#include "footing/robot.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <optional>
#include <string>

#include "footing/error.hpp"
#include "footing/model.hpp"
#include "footing/pose.hpp"
#include "support/tolerances.hpp"

namespace footing {
namespace {

using test::kAngleTol;
using test::kGeometryTol;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// compile() must throw a SpecError whose field() is exactly `field`.
void expect_rejected(const RobotSpec& spec, const std::string& field) {
  try {
    (void)compile(spec);
    ADD_FAILURE() << "accepted a spec that should be rejected at " << field;
  } catch (const SpecError& e) {
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_FALSE(e.rule().empty()) << e.what();
    EXPECT_FALSE(e.value().empty()) << e.what();
  }
}

RobotSpec with(const std::function<void(RobotSpec&)>& edit) {
  RobotSpec s;
  edit(s);
  return s;
}

std::string indexed(const std::string& key, int i) { return key + "[" + std::to_string(i) + "]"; }

TEST(RobotCompile, AcceptsTheDefault) {
  const RobotSpec s;
  const Robot r = compile(s);
  EXPECT_EQ(r.spine_length(), s.spine_length);
  EXPECT_EQ(r.leg_length(kFootA), s.leg_lengths[0]);
  EXPECT_EQ(r.leg_length(kFootB), s.leg_lengths[1]);
  EXPECT_EQ(r.mass(), s.mass);
  EXPECT_EQ(r.mu_static(kFootA), s.mu_static[0]);
  EXPECT_EQ(r.mu_kinetic(kFootB), 0.5);  // none given: min(0.5, μ_s = 0.6)
  EXPECT_TRUE(r.uniform_friction());
  // Default inertia: a uniform rod about its middle, m·Ls²/12 (docs/model.md §1).
  EXPECT_NEAR(r.inertia(), s.mass * s.spine_length * s.spine_length / 12.0, 1e-15);
}

// A foot given no μ_k has min(0.5, its μ_s); one given keeps its own, whatever its μ_s.
TEST(RobotCompile, KineticFrictionDefaultsFootByFootToTheSmallerOfHalfAndStatic) {
  RobotSpec s;
  s.mu_static = {0.3, 0.8};
  Robot r = compile(s);
  EXPECT_EQ(r.mu_kinetic(kFootA), 0.3);
  EXPECT_EQ(r.mu_kinetic(kFootB), 0.5);
  s.mu_kinetic[1] = 0.7;
  r = compile(s);
  EXPECT_EQ(r.mu_kinetic(kFootA), 0.3);
  EXPECT_EQ(r.mu_kinetic(kFootB), 0.7);
  s.mu_static[1] = 0.6;  // below the μ_k given
  expect_rejected(s, "robot.friction.kinetic[1]");
}

TEST(RobotCompile, RejectsBadSpineLength) {
  for (double v : {0.0, -0.3, kNaN, kInf, -kInf})
    expect_rejected(with([&](RobotSpec& s) { s.spine_length = v; }), "robot.spine_length");
}

TEST(RobotCompile, RejectsBadMass) {
  for (double v : {0.0, -1.0, kNaN, kInf})
    expect_rejected(with([&](RobotSpec& s) { s.mass = v; }), "robot.mass");
}

TEST(RobotCompile, RejectsBadFriction) {
  for (int i = 0; i < 2; ++i) {
    for (double v : {-0.01, kNaN, kInf}) {
      // A negative static coefficient (kinetic lowered too, so only the static one is wrong).
      expect_rejected(with([&](RobotSpec& s) {
                        s.mu_static[i] = v;
                        s.mu_kinetic[i] = 0.0;
                      }),
                      indexed("robot.friction.static", i));
      expect_rejected(with([&](RobotSpec& s) { s.mu_kinetic[i] = v; }),
                      indexed("robot.friction.kinetic", i));
    }
    // μ_k > μ_s is rejected on the kinetic key; μ_k = μ_s is allowed.
    expect_rejected(with([&](RobotSpec& s) {
                      s.mu_static[i] = 0.4;
                      s.mu_kinetic[i] = 0.41;
                    }),
                    indexed("robot.friction.kinetic", i));
    EXPECT_NO_THROW((void)compile(with([&](RobotSpec& s) {
      s.mu_static[i] = 0.4;
      s.mu_kinetic[i] = 0.4;
    })));
    // Frictionless feet are allowed.
    EXPECT_NO_THROW((void)compile(with([&](RobotSpec& s) {
      s.mu_static[i] = 0.0;
      s.mu_kinetic[i] = 0.0;
    })));
  }
}

TEST(RobotCompile, RejectsLegLengthsOutsideTheirLimits) {
  for (int i = 0; i < 2; ++i) {
    const std::string key = indexed("robot.leg_lengths", i);
    for (double v : {0.0, -0.1, kNaN, kInf})
      expect_rejected(with([&](RobotSpec& s) { s.leg_lengths[i] = v; }), key);
    // Just below the minimum and just above the maximum.
    expect_rejected(with([&](RobotSpec& s) {
                      s.leg_min[i] = 0.05;
                      s.leg_lengths[i] = std::nextafter(0.05, 0.0);
                    }),
                    key);
    expect_rejected(with([&](RobotSpec& s) {
                      s.leg_max[i] = 0.2;
                      s.leg_lengths[i] = std::nextafter(0.2, 1.0);
                    }),
                    key);
    // The limits themselves are allowed.
    EXPECT_NO_THROW((void)compile(with([&](RobotSpec& s) {
      s.leg_min[i] = 0.05;
      s.leg_lengths[i] = 0.05;
    })));
    EXPECT_NO_THROW((void)compile(with([&](RobotSpec& s) {
      s.leg_max[i] = 0.2;
      s.leg_lengths[i] = 0.2;
    })));
  }
}

TEST(RobotCompile, RejectsBadLegLimits) {
  for (int i = 0; i < 2; ++i) {
    for (double v : {0.0, -0.01, kNaN})
      expect_rejected(with([&](RobotSpec& s) { s.leg_min[i] = v; }), indexed("robot.leg_min", i));
    for (double v : {0.0, kNaN, kInf})
      expect_rejected(with([&](RobotSpec& s) { s.leg_max[i] = v; }), indexed("robot.leg_max", i));
    // An empty range: max below min.
    expect_rejected(with([&](RobotSpec& s) {
                      s.leg_min[i] = 0.2;
                      s.leg_max[i] = 0.1;
                    }),
                    indexed("robot.leg_max", i));
  }
}

TEST(RobotCompile, RejectsNonFiniteComOffsetAndBadInertia) {
  for (int i = 0; i < 2; ++i)
    for (double v : {kNaN, kInf})
      expect_rejected(with([&](RobotSpec& s) { s.com_offset[i] = v; }),
                      indexed("robot.com_offset", i));
  for (double v : {-1e-3, kNaN, kInf})
    expect_rejected(with([&](RobotSpec& s) { s.inertia = v; }), "robot.inertia");
  // I_G = 0 (the seed's point mass) is allowed and kept.
  const Robot r = compile(with([](RobotSpec& s) { s.inertia = 0.0; }));
  EXPECT_EQ(r.inertia(), 0.0);
}

TEST(RobotCompile, RejectsACentreOfMassFarBeyondTheRobot) {
  // Ten robot sizes (spine + longer leg = 0.3 + 0.12 m) either way, and no further.
  for (int i = 0; i < 2; ++i) {
    for (double v : {4.3, -4.3, 1000.0})
      expect_rejected(with([&](RobotSpec& s) { s.com_offset[i] = v; }),
                      indexed("robot.com_offset", i));
    for (double v : {4.1, -4.1})
      EXPECT_NO_THROW((void)compile(with([&](RobotSpec& s) { s.com_offset[i] = v; })));
  }
}

// One pose's work grows with the terrain's periods across the robot's reach: more than 10⁴ are
// refused, naming the terrain's key when the terrain is too fine for the default robot. The default
// robot reaches √(0.3² + 0.1²) = 0.316 m from A.
TEST(ModelCompile, RejectsTerrainDetailBeyondTheLimitAcrossTheRobotsReach) {
  const double reach = std::sqrt(0.3 * 0.3 + 0.1 * 0.1);
  const auto field_of = [](const ModelSpec& ms) -> std::string {
    try {
      (void)compile(ms);
    } catch (const SpecError& e) {
      return e.field();
    }
    return "";
  };
  const double period = 2 * reach / 1e4;  // exactly at the limit
  for (const double f : {0.99, 1.01}) {
    const bool refused = f < 1.0;
    ModelSpec ms;
    ms.terrain = SinusoidSpec{0.02, period * f, 0.0, 0.01};
    EXPECT_EQ(field_of(ms), refused ? "terrain.period" : "") << f;
    ms.terrain = ZigzagSpec{0.5, period * f / 2, 0.0};
    EXPECT_EQ(field_of(ms), refused ? "terrain.half_base" : "") << f;
    ms.terrain = CylindersSpec{period * f / 2, 0.0, {}};
    EXPECT_EQ(field_of(ms), refused ? "terrain.radius" : "") << f;
  }
  ModelSpec ms;
  ms.terrain = ZigzagFourierSpec{0.5, 0.1, 0.05, 10000};  // highest harmonic: 25 µm
  EXPECT_EQ(field_of(ms), "terrain.harmonics");
  ms.terrain = ZigzagFourierSpec{0.5, 0.1, 0.05, 3900};
  EXPECT_EQ(field_of(ms), "");
  // A long spine reaches over more periods; on flat ground it has none.
  ms.robot.spine_length = 1e6;
  ms.terrain = ZigzagSpec{};
  EXPECT_EQ(field_of(ms), "robot.spine_length");
  ms.terrain = FlatSpec{};
  EXPECT_EQ(field_of(ms), "");
}

// A terrain the default robot stands on is not at fault: a robot that reaches over too many of its
// periods is refused on its own longest dimension, the message naming the keys that set the reach,
// the reach and the period. At a period of 0.2 m, 10⁴ periods are 2 × 1 km of reach.
TEST(ModelCompile, AHugeRobotIsRefusedOnItsOwnKeyWithItsReachAndTheTerrainsPeriod) {
  const auto error_of = [](const ModelSpec& ms) -> std::optional<SpecError> {
    try {
      (void)compile(ms);
    } catch (const SpecError& e) {
      return e;
    }
    return std::nullopt;
  };
  ModelSpec ms;
  const double period = 0.2;
  ms.terrain = SinusoidSpec{0.02, period, 0.0, 0.01};
  ms.robot.spine_length = 2e3;  // reach √(2000² + 0.1²) m: 2·reach/T = 2·10⁴ periods
  auto e = error_of(ms);
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->field(), "robot.spine_length");
  EXPECT_EQ(e->value(), "2000");
  for (const char* part : {"robot's reach", "robot.spine_length", "robot.leg_lengths",
                           "robot.com_offset", "2 × 2000 m", "terrain.period", "its period = 0.2 m",
                           "spans 2e+04 periods of the terrain", "at most 10000"})
    EXPECT_NE(e->rule().find(part), std::string::npos) << part << " in " << e->rule();
  ms.robot.spine_length = 1e4 * period / 2 / 1.01;  // just within the limit
  EXPECT_FALSE(error_of(ms).has_value());
  // A long leg: refused on that foot's leg length.
  ms.robot.spine_length = 0.3;
  ms.robot.leg_max = {1e4, 1e4};
  ms.robot.leg_lengths = {0.1, 5e3};
  e = error_of(ms);
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->field(), "robot.leg_lengths[1]");
  // A period too fine for the default robot is the terrain's fault, whatever the robot.
  ms.terrain = SinusoidSpec{0.02, 1e-7, 0.0, 0.01};
  e = error_of(ms);
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->field(), "terrain.period");
}

TEST(ModelCompile, RejectsBadGravityAndPassesRobotErrorsThrough) {
  for (double g : {0.0, -9.81, kNaN, 1e-320, 1e-7, 2e6, kInf}) {
    ModelSpec ms;
    ms.gravity = g;
    try {
      (void)compile(ms);
      ADD_FAILURE() << "gravity " << g << " accepted";
    } catch (const SpecError& e) {
      EXPECT_EQ(e.field(), "gravity");
    }
  }
  ModelSpec ms;
  ms.robot.mass = -2.0;
  try {
    (void)compile(ms);
    ADD_FAILURE() << "negative mass accepted through the model";
  } catch (const SpecError& e) {
    EXPECT_EQ(e.field(), "robot.mass");
  }
  ms.robot.mass = 2.0;
  const Model m = compile(ms);
  EXPECT_NEAR(m.weight(), 2.0 * 9.81, 1e-14);
}

// Body-frame points (docs/model.md §1): H1 = (−Ls/2, 0), H2 = (Ls/2, 0), A = (−Ls/2, −L1),
// B = (Ls/2, −L2), G = (c_x, d).
TEST(RobotGeometry, BodyFramePoints) {
  RobotSpec s;
  s.spine_length = 0.4;
  s.leg_lengths = {0.07, 0.19};
  s.com_offset = {0.03, -0.02};
  const Robot r = compile(s);
  EXPECT_EQ(r.hip_B(kFootA), Vec2(-0.2, 0.0));
  EXPECT_EQ(r.hip_B(kFootB), Vec2(0.2, 0.0));
  EXPECT_EQ(r.tip_B(kFootA), Vec2(-0.2, -0.07));
  EXPECT_EQ(r.tip_B(kFootB), Vec2(0.2, -0.19));
  EXPECT_EQ(r.com_B(), Vec2(0.03, -0.02));
}

// L_AB is the hypotenuse of the right triangle with legs Ls and L2 − L1 (docs/model.md §1, §6: not
// the seed's Ls²/sqrt(Ls² + (L2 − L1)²)); γ = atan2(−(L2 − L1), Ls); on flat ground the link is
// level, β + γ = 0, so tan β = (L2 − L1)/Ls (docs/model.md §7).
TEST(RobotGeometry, VirtualLinkAndFlatGroundPitch) {
  const double cases[][3] = {{0.3, 0.1, 0.12},  {0.3, 0.12, 0.1}, {0.2, 0.1, 0.1},
                             {0.5, 0.05, 0.45}, {0.1, 0.3, 0.02}, {0.25, 0.15, 0.08}};
  for (const auto& c : cases) {
    RobotSpec s;
    s.spine_length = c[0];
    s.leg_lengths = {c[1], c[2]};
    const Robot r = compile(s);
    const double dl = c[2] - c[1];
    EXPECT_NEAR(r.tip_distance(), std::sqrt(c[0] * c[0] + dl * dl), 1e-15);
    // The seed's §1.7 value differs whenever the legs differ.
    if (dl != 0.0) {
      EXPECT_GT(r.tip_distance() - c[0] * c[0] / std::sqrt(c[0] * c[0] + dl * dl), 1e-6);
    }
    // The link measured from the body points themselves.
    const Vec2 ab = r.tip_B(kFootB) - r.tip_B(kFootA);
    EXPECT_NEAR(ab.norm(), r.tip_distance(), 1e-15);
    EXPECT_NEAR(r.link_angle(), std::atan2(ab.y(), ab.x()), kAngleTol);
    EXPECT_NEAR(std::tan(-r.link_angle()), dl / c[0], 1e-14);

    // The same through the pose: on flat ground the tips are L_AB apart at tan β = (L2 − L1)/Ls.
    ModelSpec ms;
    ms.robot = s;
    ms.terrain = FlatSpec{};
    const Model m = compile(ms);
    Workspace ws;
    const Pose p = rest_pose(m, ws, 0.37);
    ASSERT_EQ(p.status, PoseStatus::ok);
    EXPECT_NEAR(p.pitch, std::atan(dl / c[0]), kAngleTol);
    EXPECT_NEAR((p.feet_W[1] - Vec2(0.37 + std::sqrt(c[0] * c[0] + dl * dl), 0.0)).norm(), 0.0,
                kGeometryTol);
  }
}

// The compiled robot's segment lines about tip A, by hand from the body points: leg A from tip A
// up to hip A (straight up, through tip A: offset 0), the spine from hip A to hip B (level, at
// leg A's length above tip A), leg B from hip B down to tip B (straight down, the spine's length
// to the right of tip A; its direction turned a quarter-turn counter-clockwise points right).
TEST(RobotGeometry, SegmentLinesFromTipA) {
  RobotSpec s;
  s.spine_length = 0.4;
  s.leg_lengths = {0.07, 0.19};
  const Robot r = compile(s);
  const auto& f = r.from_tip_A();
  const double length[] = {0.07, 0.4, 0.19};
  const Vec2 direction[] = {{0.0, 1.0}, {1.0, 0.0}, {0.0, -1.0}};
  const double offset[] = {0.0, 0.07, 0.4};  // perp(direction) · (any point of the line)
  for (int k = 0; k < 3; ++k) {
    SCOPED_TRACE(k);
    EXPECT_NEAR(f.line_length[k], length[k], 1e-15);
    EXPECT_NEAR((f.line_direction[k] - direction[k]).norm(), 0.0, 1e-15);
    EXPECT_NEAR(f.line_offset[k], offset[k], 1e-15);
  }
  EXPECT_EQ(f.line_offset[0], 0.0);  // leg A's line passes through tip A exactly

  // A robot turned by its unequal legs and offset centre of mass: the invariants. The direction is
  // the unit vector from each segment's first point to its second, and both ends lie on the line
  // at the offset.
  s.leg_lengths = {0.05, 0.23};
  s.com_offset = {0.03, -0.02};
  const Robot t = compile(s);
  const auto& g = t.from_tip_A();
  const Vec2 a = t.tip_B(kFootA);
  const Vec2 ends[][2] = {{Vec2::Zero(), t.hip_B(kFootA) - a},
                          {t.hip_B(kFootA) - a, t.hip_B(kFootB) - a},
                          {t.hip_B(kFootB) - a, t.tip_B(kFootB) - a}};
  for (int k = 0; k < 3; ++k) {
    SCOPED_TRACE(k);
    const Vec2 along = ends[k][1] - ends[k][0];
    EXPECT_NEAR(g.line_length[k], std::hypot(along.x(), along.y()), 1e-15);
    EXPECT_NEAR(g.line_direction[k].norm(), 1.0, 1e-15);
    EXPECT_NEAR(g.line_direction[k].dot(along), g.line_length[k], 1e-15);
    const Vec2 normal(-g.line_direction[k].y(), g.line_direction[k].x());
    for (const Vec2& p : ends[k]) EXPECT_NEAR(normal.dot(p), g.line_offset[k], 1e-15);
    EXPECT_NEAR(g.line_angle[k], std::atan2(along.y(), along.x()), kAngleTol);
  }
}

// The distinct spec of each foot is kept apart: friction and legs per foot.
TEST(RobotGeometry, PerFootValuesAreKept) {
  RobotSpec s;
  s.mu_static = {0.7, 0.3};
  s.mu_kinetic = {0.6, 0.2};
  s.leg_lengths = {0.05, 0.2};
  const Robot r = compile(s);
  EXPECT_EQ(r.mu_static(kFootA), 0.7);
  EXPECT_EQ(r.mu_static(kFootB), 0.3);
  EXPECT_EQ(r.mu_kinetic(kFootA), 0.6);
  EXPECT_EQ(r.mu_kinetic(kFootB), 0.2);
  EXPECT_FALSE(r.uniform_friction());
  EXPECT_EQ(r.leg_length(kFootA), 0.05);
  EXPECT_EQ(r.leg_length(kFootB), 0.2);
  EXPECT_EQ(r.spec().mu_static[1], 0.3);
}

}  // namespace
}  // namespace footing

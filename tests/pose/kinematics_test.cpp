// The one kinematics of the pose along q (stage pose_derivatives, and the dynamics'
// branch_kinematics) against an independent method: central differences of the rest pose itself,
// at several q on several terrains, each compared within the difference's own error bound.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <string>

#include "footing/dynamics.hpp"
#include "footing/pose.hpp"
#include "footing/scenario.hpp"
#include "support/differences.hpp"

namespace {

using namespace footing;

using test::Difference;
using test::first;
using test::same_contacts;
using test::second;

struct Checked {
  int poses = 0, tips = 0, sides = 0;
};

void expect_within(double got, const Difference& d, const std::string& what) {
  EXPECT_LE(std::abs(got - d.value), d.bound)
      << what << ": " << got << " against " << d.value << " ± " << d.bound;
}

// The rest pose's derivatives along q by differences; the contact's only where it is a tip.
struct Differences {
  Difference dpitch, d2pitch, dfoot, d2foot;
  std::array<Difference, 2> dcom, d2com, dcontact;
  bool tip = false;
};

void expect_matches(const PoseDerivatives& d, const Differences& e, bool foot_second,
                    const std::string& where) {
  expect_within(d.dpitch, e.dpitch, where + " β′");
  expect_within(d.d2pitch, e.d2pitch, where + " β″");
  for (int i = 0; i < 2; ++i) {
    const std::string axis = i == 0 ? "x" : "y";
    expect_within(d.dcom[i], e.dcom[i], where + " G′" + axis);
    expect_within(d.d2com[i], e.d2com[i], where + " G″" + axis);
    if (e.tip) expect_within(d.dcontact_B[i], e.dcontact[i], where + " p_B′" + axis);
  }
  EXPECT_EQ(d.dfoot_A.x(), 1.0) << where;
  expect_within(d.dfoot_A.y(), e.dfoot, where + " p_A′y");
  if (foot_second) expect_within(d.d2foot_A.y(), e.d2foot, where + " p_A″y");
}

// Every derivative pose_derivatives and branch_kinematics report at q, against the rest pose.
void check_at(const Model& m, double q, Checked& n, const std::string& name) {
  const std::string where = fmt::format("{} q = {}", name, q);
  Workspace ws;
  if (!same_contacts(m, ws, q)) return;
  const Pose p = rest_pose(m, ws, q);
  const auto d = pose_derivatives(m, ws, p);
  ASSERT_TRUE(d) << where;
  const auto at = [&](auto read) {
    return [&m, read](double x) {
      Workspace w;
      return read(rest_pose(m, w, x));
    };
  };
  const auto pitch = at([](const Pose& r) { return r.pitch; });
  const auto com_x = at([](const Pose& r) { return r.com_W.x(); });
  const auto com_y = at([](const Pose& r) { return r.com_W.y(); });
  const auto foot_y = at([](const Pose& r) { return r.feet_W[0].y(); });
  Differences e;
  e.dpitch = first(pitch, q), e.d2pitch = second(pitch, q);
  e.dcom = {first(com_x, q), first(com_y, q)}, e.d2com = {second(com_x, q), second(com_y, q)};
  e.dfoot = first(foot_y, q), e.d2foot = second(foot_y, q);
  e.tip = p.contacts[1].feature == Feature::B_tip;
  if (e.tip) {
    // A tip is the material point at its contact: its velocity is the contact point's.
    e.dcontact = {first(at([](const Pose& r) { return r.feet_W[1].x(); }), q),
                  first(at([](const Pose& r) { return r.feet_W[1].y(); }), q)};
  }
  expect_matches(*d, e, true, where);
  ++n.poses;
  if (!e.tip) {
    ++n.sides;
    return;
  }
  // The dynamics follow the same branch: the same derivatives, from its own Newton solve.
  const auto k = branch_kinematics(m, q, p.pitch);
  ASSERT_TRUE(k) << where;
  EXPECT_NEAR(k->pitch, p.pitch, 1e-12) << where;
  PoseDerivatives b;
  b.dpitch = k->dpitch, b.d2pitch = k->d2pitch, b.dcom = k->dcom, b.d2com = k->d2com;
  b.dfoot_A = k->dp_A, b.dcontact_B = k->dp_B;
  expect_matches(b, e, false, where + " branch");  // the branch keeps no p_A″
  ++n.tips;
}

TEST(Kinematics, DerivativesAlongQMatchCentralDifferencesOfTheRestPose) {
  Checked n;
  for (const char* name :
       {"sinusoid.yaml", "dynamics_sinusoid.yaml", "zigzag_fourier.yaml", "dynamics_fourier.yaml",
        "cylinders_case1.yaml", "cylinders_case2.yaml", "slope_unequal_legs.yaml", "step.yaml"}) {
    const Scenario sc = load_scenario(std::string(FOOTING_SOURCE_DIR) + "/examples/" + name);
    const Model m = compile(sc.model);
    // Across the terrain's features, and finely beside the example's own q (the leg side of
    // cylinders Case 2 rests on its disc only over about 1 cm).
    for (int i = -6; i <= 6; ++i) check_at(m, sc.q + 0.0137 * i, n, fmt::format("{}", name));
    for (int i = 1; i <= 8; ++i) check_at(m, sc.q + 0.0011 * i, n, fmt::format("{}", name));
  }
  // Most places keep their contacts; both kinds of second contact are checked.
  EXPECT_GT(n.poses, 120);
  EXPECT_GT(n.tips, 100);
  EXPECT_GE(n.sides, 3);
}

}  // namespace

#include "footing/output.hpp"

#include <fmt/format.h>

#include <cmath>

namespace footing {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

nlohmann::ordered_json xy(const Vec2& v) { return nlohmann::ordered_json::array({v.x(), v.y()}); }

std::string fmt_xy(const Vec2& v) { return fmt::format("({:+.9f}, {:+.9f})", v.x(), v.y()); }

}  // namespace

nlohmann::ordered_json to_json(const Pose& p) {
  nlohmann::ordered_json j;
  j["q"] = p.q;
  j["status"] = std::string(to_string(p.status));
  j["message"] = describe(p);
  if (p.status != PoseStatus::ok) {
    j["pose"] = nullptr;
    j["contacts"] = nlohmann::ordered_json::array();
    j["body_contact"] = false;
    j["seed_case"] = nullptr;
    return j;
  }
  j["pose"] = {{"pitch", p.pitch},
               {"com", xy(p.com_W)},
               {"hips", {xy(p.hips_W[0]), xy(p.hips_W[1])}},
               {"feet", {xy(p.feet_W[0]), xy(p.feet_W[1])}}};
  auto contacts = nlohmann::ordered_json::array();
  for (const Contact& c : p.contacts) {
    nlohmann::ordered_json cj = {{"feature", std::string(to_string(c.feature))},
                         {"point", xy(c.point_W)},
                         {"normal", xy(c.normal_W)},
                         {"tangent_angle", c.tangent_angle},
                         {"on_vertex", c.on_vertex}};
    if (c.normal_count == 2) cj["normals"] = {xy(c.normals_W[0]), xy(c.normals_W[1])};
    contacts.push_back(cj);
  }
  j["contacts"] = contacts;
  j["body_contact"] = p.body_contact;
  j["seed_case"] = p.seed_case == SeedCase::none ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(to_string(p.seed_case));
  return j;
}

std::string describe(const Terrain& t) {
  struct V {
    std::string operator()(const FlatSpec&) const { return "flat"; }
    std::string operator()(const SlopeSpec& s) const { return fmt::format("slope θ = {:g}°", s.angle * kDeg); }
    std::string operator()(const ZigzagSpec& s) const {
      return fmt::format("zigzag θ = {:g}°, r = {:g} m, d = {:g} m", s.angle * kDeg, s.half_base, s.gap);
    }
    std::string operator()(const ZigzagFourierSpec& s) const {
      return fmt::format("zigzag_fourier θ = {:g}°, r = {:g} m, d = {:g} m, N = {}", s.angle * kDeg, s.half_base,
                         s.gap, s.harmonics);
    }
    std::string operator()(const SinusoidSpec& s) const {
      return fmt::format("sinusoid A = {:g} m, T = {:g} m, φ = {:g}°, B = {:g} m", s.amplitude, s.period,
                         s.phase * kDeg, s.offset);
    }
    std::string operator()(const CylindersSpec& s) const {
      if (!s.discs.empty()) return fmt::format("cylinders: {} listed discs", s.discs.size());
      return fmt::format("cylinders r = {:g} m, gap = {:g} m", s.radius, s.gap);
    }
    std::string operator()(const PolylineSpec& s) const {
      return fmt::format("polyline of {} points, x in [{:g}, {:g}] m", s.points.size(), s.points.front().x(),
                         s.points.back().x());
    }
  };
  return std::visit(V{}, t.spec());
}

std::string to_table(const Model& m, const Pose& p) {
  std::string s;
  const auto row = [&](std::string_view name, const std::string& value) {
    s += fmt::format("  {:<22} {}\n", name, value);
  };
  s += fmt::format("Rest pose on {}\n", describe(*m.terrain));
  const Robot& r = m.robot;
  s += fmt::format("Robot: Ls = {:g} m, L1 = {:g} m, L2 = {:g} m, m = {:g} kg, L_AB = {:.9f} m\n\n", r.spine_length(),
                   r.leg_length(kFootA), r.leg_length(kFootB), r.mass(), r.tip_distance());
  row("q (x of foot A)", fmt::format("{:g} m", p.q));
  row("status", p.status == PoseStatus::ok && !p.body_contact ? std::string("ok")
                                                                 : fmt::format("{}: {}", to_string(p.status), describe(p)));
  if (p.status != PoseStatus::ok) return s;
  row("pitch β", fmt::format("{:+.12f} rad  ({:+.6f}°)", p.pitch, p.pitch * kDeg));
  row("centre of mass G", fmt_xy(p.com_W) + " m");
  row("hip H1, hip H2", fmt_xy(p.hips_W[0]) + "  " + fmt_xy(p.hips_W[1]) + " m");
  row("foot A, foot B", fmt_xy(p.feet_W[0]) + "  " + fmt_xy(p.feet_W[1]) + " m");
  row("body touches terrain", p.body_contact ? "yes (the seed's Assumption 0.1 does not hold)" : "no");
  row("seed's zig-zag case", p.seed_case == SeedCase::none ? "-" : std::string(to_string(p.seed_case)));
  s += fmt::format("\n  {:<8} {:<30} {:<34} {}\n", "contact", "point (m)", "outward normal", "tangent angle");
  for (const Contact& c : p.contacts) {
    std::string normal = fmt::format("({:+.6f}, {:+.6f})", c.normal_W.x(), c.normal_W.y());
    if (c.normal_count == 2) normal += " vertex";
    s += fmt::format("  {:<8} {:<30} {:<34} {:+.6f}°\n", to_string(c.feature), fmt_xy(c.point_W), normal,
                     c.tangent_angle * kDeg);
  }
  return s;
}

}  // namespace footing

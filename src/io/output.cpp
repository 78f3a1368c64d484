#include "footing/output.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string_view>
#include <type_traits>
#include <utility>

#include "footing/sweep.hpp"
#include "io/force_components.hpp"

namespace footing {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

// A number as written: −0 as 0 (x + 0.0 is +0 for x = ±0), and in a fixed-point text a value
// that rounds to zero at `decimals` as 0 too, never "-0.000000".
double unsigned_zero(double v) { return v + 0.0; }
double shown(double v, int decimals) {
  return std::abs(v) < 0.5 * std::pow(10.0, -decimals) ? 0.0 : v;
}

nlohmann::ordered_json xy(const Vec2& v) {
  return nlohmann::ordered_json::array({unsigned_zero(v.x()), unsigned_zero(v.y())});
}

std::string fmt_xy(const Vec2& v) {
  return fmt::format("({:+.9f}, {:+.9f})", shown(v.x(), 9), shown(v.y(), 9));
}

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
  j["seed_case"] = p.seed_case == SeedCase::none ? nlohmann::ordered_json(nullptr)
                                                 : nlohmann::ordered_json(to_string(p.seed_case));
  return j;
}

std::string describe(const Terrain& t) {
  struct V {
    std::string operator()(const FlatSpec&) const { return "flat"; }
    std::string operator()(const SlopeSpec& s) const {
      return fmt::format("slope θ = {:g}°", s.angle * kDeg);
    }
    std::string operator()(const ZigzagSpec& s) const {
      return fmt::format("zigzag θ = {:g}°, r = {:g} m, d = {:g} m", s.angle * kDeg, s.half_base,
                         s.gap);
    }
    std::string operator()(const ZigzagFourierSpec& s) const {
      return fmt::format("zigzag_fourier θ = {:g}°, r = {:g} m, d = {:g} m, N = {}", s.angle * kDeg,
                         s.half_base, s.gap, s.harmonics);
    }
    std::string operator()(const SinusoidSpec& s) const {
      return fmt::format("sinusoid A = {:g} m, T = {:g} m, φ = {:g}°, B = {:g} m", s.amplitude,
                         s.period, s.phase * kDeg, s.offset);
    }
    std::string operator()(const CylindersSpec& s) const {
      if (!s.discs.empty()) return fmt::format("cylinders: {} listed discs", s.discs.size());
      return fmt::format("cylinders r = {:g} m, gap = {:g} m", s.radius, s.gap);
    }
    std::string operator()(const PolylineSpec& s) const {
      return fmt::format("polyline of {} points, x in [{:g}, {:g}] m", s.points.size(),
                         s.points.front().x(), s.points.back().x());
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
  s += fmt::format("Robot: Ls = {:g} m, L1 = {:g} m, L2 = {:g} m, m = {:g} kg, L_AB = {:.9f} m\n\n",
                   r.spine_length(), r.leg_length(kFootA), r.leg_length(kFootB), r.mass(),
                   r.tip_distance());
  row("q (x of foot A)", fmt::format("{:g} m", p.q));
  row("status", p.status == PoseStatus::ok && !p.body_contact
                    ? std::string("ok")
                    : fmt::format("{}: {}", to_string(p.status), describe(p)));
  if (p.status != PoseStatus::ok) return s;
  row("pitch β",
      fmt::format("{:+.12f} rad  ({:+.6f}°)", shown(p.pitch, 12), shown(p.pitch * kDeg, 6)));
  row("centre of mass G", fmt_xy(p.com_W) + " m");
  row("hip H1, hip H2", fmt_xy(p.hips_W[0]) + "  " + fmt_xy(p.hips_W[1]) + " m");
  row("foot A, foot B", fmt_xy(p.feet_W[0]) + "  " + fmt_xy(p.feet_W[1]) + " m");
  row("body touches terrain",
      p.body_contact ? "yes (the seed's Assumption 0.1 does not hold)" : "no");
  row("seed's zig-zag case",
      p.seed_case == SeedCase::none ? "-" : std::string(to_string(p.seed_case)));
  s += fmt::format("\n  {:<8} {:<30} {:<34} {}\n", "contact", "point (m)", "outward normal",
                   "tangent angle");
  for (const Contact& c : p.contacts) {
    std::string normal =
        fmt::format("({:+.6f}, {:+.6f})", shown(c.normal_W.x(), 6), shown(c.normal_W.y(), 6));
    if (c.normal_count == 2) normal += " vertex";
    s += fmt::format("  {:<8} {:<30} {:<34} {:+.6f}°\n", to_string(c.feature), fmt_xy(c.point_W),
                     normal, shown(c.tangent_angle * kDeg, 6));
  }
  return s;
}

}  // namespace footing

namespace footing {
namespace {

using ojson = nlohmann::ordered_json;

template <class T>
ojson opt(const std::optional<T>& v) {
  if constexpr (std::is_floating_point_v<T>)
    return v ? ojson(unsigned_zero(*v)) : ojson(nullptr);
  else
    return v ? ojson(*v) : ojson(nullptr);
}
ojson number(double v) { return std::isfinite(v) ? ojson(unsigned_zero(v)) : ojson(nullptr); }

ojson forces_json(const std::array<Vec2, 2>& f) { return ojson::array({xy(f[0]), xy(f[1])}); }

// μ values: one number with one coefficient, [μ_A, μ_B] per foot.
ojson mu_json(const Statics& s, const std::array<double, 2>& mu) {
  return s.per_foot ? ojson::array({mu[0], mu[1]}) : ojson(mu[0]);
}

}  // namespace

std::pair<ojson, ojson> friction_needed_json(const Analysis& a) {
  if (!a.statics) return {ojson(nullptr), ojson(nullptr)};
  const Statics& s = *a.statics;
  return {s.mu_star ? mu_json(s, *s.mu_star) : ojson(nullptr), opt(s.vertical_mu_required)};
}

ojson to_json(const Model& model, const Analysis& a) {
  ojson j = to_json(a.pose);
  if (!a.statics) {
    j["statics"] = nullptr;
    return j;
  }
  const Statics& s = *a.statics;
  if (const std::string_view note = one_point_note(s.particular_kind); !note.empty())
    j["message"] = fmt::format("{}; {}", describe(a.pose), note);
  ojson st;
  ojson vertical;
  vertical["forces"] =
      s.vertical_defined && s.particular ? forces_json(*s.particular) : ojson(nullptr);
  const auto [mu_star, mu_required] = friction_needed_json(a);
  vertical["mu_required"] = mu_required;
  st["vertical"] = vertical;
  st["mu_star"] = mu_star;
  st["lambda_at_mu_star"] = opt(s.lambda_at_mu_star);
  st["mu_star_attained"] = s.mu_star_attained;
  st["mu_star_forces"] = s.mu_star_forces ? forces_json(*s.mu_star_forces) : ojson(nullptr);
  st["mu"] = mu_json(s, s.mu);
  st["feasible"] = s.feasible;
  st["lambda_interval"] =
      s.interval_empty ? ojson(nullptr) : ojson::array({opt(s.lambda_lo), opt(s.lambda_hi)});
  st["support_interval"] =
      s.support_interval ? ojson::array({opt(s.support_interval->lo), opt(s.support_interval->hi)})
                         : ojson(nullptr);
  st["margin"] = s.margin ? number(*s.margin) : ojson(nullptr);
  st["margin_unbounded"] = s.margin && std::isinf(*s.margin);
  if (s.legs) {
    ojson legs = ojson::array();
    for (const LegLoad& l : *s.legs)
      legs.push_back({{"axial", l.axial}, {"lateral", l.lateral}, {"hip_moment", l.hip_moment}});
    st["legs"] = legs;
  } else {
    st["legs"] = nullptr;
  }
  st["dV"] = opt(a.dV);
  st["d2V"] = opt(a.d2V);
  st["critical_tilt"] = ojson::array({opt(s.critical_tilt_down), opt(s.critical_tilt_up)});
  (void)model;
  j["statics"] = st;
  return j;
}

std::string to_table(const Model& m, const Analysis& a) {
  std::string s = to_table(m, a.pose);
  if (!a.statics) return s;
  const Statics& st = *a.statics;
  const auto row = [&](std::string_view name, const std::string& value) {
    s += fmt::format("  {:<38} {}\n", name, value);
  };
  const auto val = [](const std::optional<double>& v, std::string_view unit) {
    return v ? fmt::format("{:.9g}{}{}", unsigned_zero(*v), unit.empty() ? "" : " ", unit)
             : std::string("none");
  };
  const auto pair = [&](const std::array<double, 2>& v) {
    return st.per_foot ? fmt::format("[{:.9g}, {:.9g}]", v[0], v[1]) : fmt::format("{:.9g}", v[0]);
  };
  const auto force_row = [&](std::string_view name, const std::array<Vec2, 2>& f) {
    const auto [na, ta] = components(a.pose.contacts[0], f[0]);
    const auto [nb, tb] = components(a.pose.contacts[1], f[1]);
    row(name, fmt::format("A: N = {:.6f} N, f = {:+.6f} N   B: N = {:.6f} N, f = {:+.6f} N",
                          shown(na, 6), shown(ta, 6), shown(nb, 6), shown(tb, 6)));
  };
  s += "\nStatics (weight m·g = " + fmt::format("{:g} N, μ = {})\n", m.weight(), pair(st.mu));
  if (const std::string_view note = one_point_note(st.particular_kind); !note.empty())
    row("one contact point", std::string(note));
  if (st.vertical_defined && st.particular)
    force_row("vertical (lever rule) forces", *st.particular);
  row("friction the vertical solution needs",
      st.vertical_mu_required ? val(st.vertical_mu_required, "")
                              : fmt::format("none: {}", no_vertical_requirement(st)));
  row("μ* (least friction that holds)",
      st.mu_star ? pair(*st.mu_star) + (st.mu_star_attained ? "" : " (approached, not attained)")
                 : "none: no friction holds");
  if (st.mu_star_forces)
    force_row("forces at μ*", *st.mu_star_forces);
  else if (st.lambda_at_mu_star)
    row("forces at μ*", "not shown: beyond 10⁶·m·g, which doubles cannot show in equilibrium");
  row("λ at μ* (least squeeze)", val(st.lambda_at_mu_star, "N"));
  row("holds at the configured μ", st.feasible ? "yes" : "no");
  if (!st.interval_empty)
    row("λ interval",
        fmt::format("[{}, {}] N", st.lambda_lo ? fmt::format("{:.9g}", *st.lambda_lo) : "-∞",
                    st.lambda_hi ? fmt::format("{:.9g}", *st.lambda_hi) : "+∞"));
  else
    row("λ interval", "empty");
  if (st.support_interval)
    row("CoM support interval (x)",
        fmt::format(
            "[{}, {}] m",
            st.support_interval->lo ? fmt::format("{:.9g}", *st.support_interval->lo) : "-∞",
            st.support_interval->hi ? fmt::format("{:.9g}", *st.support_interval->hi) : "+∞"));
  else
    row("CoM support interval (x)", "empty");
  row("margin of x_G",
      st.margin ? (std::isinf(*st.margin) ? std::string("unbounded") : val(st.margin, "m"))
                : "none");
  if (st.legs)
    for (int i = 0; i < 2; ++i)
      row(i == 0 ? "leg A: axial, lateral, hip moment" : "leg B: axial, lateral, hip moment",
          fmt::format("{:+.6f} N, {:+.6f} N, {:+.6f} N·m", shown((*st.legs)[i].axial, 6),
                      shown((*st.legs)[i].lateral, 6), shown((*st.legs)[i].hip_moment, 6)));
  row("V′, V″ along q",
      a.dV ? fmt::format("{:+.9g} N, {:+.9g} N/m", unsigned_zero(*a.dV), unsigned_zero(*a.d2V))
           : "none (not differentiable here)");
  const auto tilt = [&](const std::optional<double>& t) {
    return t ? fmt::format("{:.6f}°", shown(*t * kDeg, 6))
             : std::string(st.feasible ? "beyond 90°" : "-");
  };
  row("critical tilt (down, up)", tilt(st.critical_tilt_down) + ", " + tilt(st.critical_tilt_up));
  return s;
}

ojson to_json(const Simulation& sim) {
  ojson j;
  j["status"] = std::string(to_string(sim.status));
  j["message"] = sim.message;
  ojson samples = ojson::array();
  for (const SimulationSample& s : sim.samples)
    samples.push_back({{"t", s.t},
                       {"q", s.q},
                       {"v", s.v},
                       {"normal_forces", {s.normal_forces[0], s.normal_forces[1]}},
                       {"energy", s.energy},
                       {"stuck", s.stuck}});
  j["samples"] = samples;
  ojson events = ojson::array();
  for (const SimulationEvent& e : sim.events)
    events.push_back({{"t", e.t}, {"kind", std::string(to_string(e.kind))}, {"detail", e.detail}});
  j["events"] = events;
  return j;
}

std::string to_csv(const Simulation& sim) {
  std::string out = "t,q,v,N_A,N_B,energy,stuck\n";
  for (const SimulationSample& s : sim.samples)
    fmt::format_to(std::back_inserter(out), "{},{},{},{},{},{},{}\n", s.t, s.q, s.v,
                   s.normal_forces[0], s.normal_forces[1], s.energy, s.stuck ? "true" : "false");
  return out;
}

}  // namespace footing

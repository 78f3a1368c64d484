// The HTML report of a set of cases.
#include "footing/report.hpp"

#include <fmt/format.h>

#include <cmath>

#include "footing/analysis.hpp"
#include "footing/dynamics.hpp"
#include "footing/figures.hpp"
#include "footing/output.hpp"
#include "footing/stand.hpp"
#include "report/svg.hpp"

namespace footing {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = 180.0 / kPi;
constexpr int kSweepPoints = 241;
const double kNaN = std::nan("");

std::string f6(double v) { return fmt::format("{:.6g}", v); }
std::string opt6(const std::optional<double>& v, const char* none = "none") {
  return v ? f6(*v) : none;
}

// Normal and tangential components of a contact force on the contact's (mean) normal.
std::pair<double, double> split(const Contact& c, const Vec2& f) {
  return {f.dot(c.normal_W), f.dot(Vec2(c.normal_W.y(), -c.normal_W.x()))};
}

struct SeedRow {
  std::string quantity, seed, footing, note;
};

// The seed's formulas evaluated for this case, beside footing's answer.
std::vector<SeedRow> seed_rows(const Model& m, const Analysis& a) {
  std::vector<SeedRow> rows;
  const Robot& r = m.robot;
  const double Ls = r.spine_length(), dl = r.leg_length(kFootB) - r.leg_length(kFootA);
  rows.push_back(
      {"virtual link A–B (m)", f6(Ls * Ls / std::hypot(Ls, dl)), f6(r.tip_distance()),
       "the seed's L_Arm = sin α·L_Spine; the link is the hypotenuse √(Ls² + (L2 − L1)²)"});
  if (dl != 0 && std::abs(dl) <= Ls)
    rows.push_back(
        {"pitch on flat ground (°)", f6(std::asin(dl / Ls) * kDeg), f6(std::atan(dl / Ls) * kDeg),
         "the seed's L_Spine·sin β = h2 − h1 holds for vertical legs; legs ⟂ spine give tan β"});
  if (a.statics) {
    const Statics& s = *a.statics;
    rows.push_back({"friction needed", opt6(s.vertical_mu_required, "none (a force pulls)"),
                    s.mu_star ? f6((*s.mu_star)[0]) : "none: no friction holds",
                    "the seed checks its one closed-form (vertical) solution; μ* is the least over "
                    "all internal forces"});
  }
  const Contact& cA = a.pose.contacts[0];
  const double th1 = cA.tangent_angle;
  rows.push_back(
      {"normal at foot A",
       fmt::format("({:.4f}, {:.4f})", -std::sin(kPi - th1), std::cos(kPi - th1)),
       fmt::format("({:.4f}, {:.4f})", cA.normal_W.x(), cA.normal_W.y()),
       "the seed's n̂1 = (−sin(π − θ1), cos(π − θ1)) points into the terrain for acute θ1"});
  const TerrainSpec& ts = m.terrain->spec();
  if (const auto* sl = std::get_if<SlopeSpec>(&ts);
      sl && a.statics && a.statics->particular && a.statics->vertical_defined) {
    const double half = m.weight() * std::cos(sl->angle) / 2;
    const auto [na, ta] = split(cA, (*a.statics->particular)[0]);
    const auto [nb, tb] = split(a.pose.contacts[1], (*a.statics->particular)[1]);
    (void)ta, (void)tb;
    rows.push_back(
        {"normal forces N_A, N_B (N)", fmt::format("{}, {}", f6(half), f6(half)),
         fmt::format("{}, {}", f6(na), f6(nb)),
         "the seed's §1.2 writes both moment equations with one angle, which forces N_A = N_B"});
  }
  if (const auto* zf = std::get_if<ZigzagFourierSpec>(&ts)) {
    const double T = 2 * zf->half_base + zf->gap, x = a.pose.q, t = std::tan(zf->angle);
    double seed = 0;
    for (int n = 1; n <= zf->harmonics; n += 2) seed += std::cos(2 * kPi * n * x / T) / (n * n);
    seed *= 8 * zf->half_base * t / (kPi * kPi);
    const double xk = x - T * std::floor(x / T), rr = zf->half_base;
    const double exact = xk <= rr ? xk * t : xk <= 2 * rr ? (2 * rr - xk) * t : 0.0;
    rows.push_back({"terrain height at foot A (m)", f6(seed),
                    fmt::format("{} (zig-zag itself: {})", f6(a.pose.feet_W[0].y()), f6(exact)),
                    "the seed's series doubles the amplitude, flips its sign and drops the mean; "
                    "footing's is exact"});
  }
  return rows;
}

std::string values_table(const Model& m, const Analysis& a) {
  std::string s = "<table class=\"values\">";
  const auto row = [&](const std::string& k, const std::string& v) {
    s += fmt::format("<tr><th>{}</th><td>{}</td></tr>", svg::escape(k), svg::escape(v));
  };
  const Pose& p = a.pose;
  row("status", p.status == PoseStatus::ok ? "ok" : describe(p));
  if (p.status == PoseStatus::ok) {
    row("pitch β", fmt::format("{:.6f}° ({:.9f} rad)", p.pitch * kDeg, p.pitch));
    row("foot A", fmt::format("({:.6f}, {:.6f}) m", p.feet_W[0].x(), p.feet_W[0].y()));
    row("second contact",
        fmt::format("{} at ({:.6f}, {:.6f}) m{}", to_string(p.contacts[1].feature),
                    p.contacts[1].point_W.x(), p.contacts[1].point_W.y(),
                    p.contacts[1].normal_count == 2 ? ", in a vertex" : ""));
    row("centre of mass", fmt::format("({:.6f}, {:.6f}) m", p.com_W.x(), p.com_W.y()));
    row("body touches terrain", p.body_contact ? "yes" : "no");
    if (p.seed_case != SeedCase::none)
      row("seed's zig-zag case", std::string(to_string(p.seed_case)));
  }
  if (a.statics) {
    const Statics& st = *a.statics;
    const auto forces = [&](const std::array<Vec2, 2>& f) {
      const auto [na, ta] = split(p.contacts[0], f[0]);
      const auto [nb, tb] = split(p.contacts[1], f[1]);
      return fmt::format("N_A {:.4f}, f_A {:+.4f}; N_B {:.4f}, f_B {:+.4f} N", na, ta, nb, tb);
    };
    if (st.vertical_defined && st.particular) row("vertical solution", forces(*st.particular));
    row("friction the vertical solution needs",
        opt6(st.vertical_mu_required, "none (a force pulls)"));
    row("μ*", st.mu_star ? f6((*st.mu_star)[0]) + (st.per_foot ? ", " + f6((*st.mu_star)[1]) : "")
                         : "none");
    if (st.mu_star_forces) row("μ* solution", forces(*st.mu_star_forces));
    row("λ at μ*", opt6(st.lambda_at_mu_star) + " N");
    row(fmt::format("holds at μ = {:.3g}", st.mu[0]), st.feasible ? "yes" : "no");
    row("λ interval", st.interval_empty
                          ? "empty"
                          : fmt::format("[{}, {}] N", st.lambda_lo ? f6(*st.lambda_lo) : "−∞",
                                        st.lambda_hi ? f6(*st.lambda_hi) : "+∞"));
    row("support interval of x_G",
        st.support_interval
            ? fmt::format("[{}, {}] m",
                          st.support_interval->lo ? f6(*st.support_interval->lo) : "−∞",
                          st.support_interval->hi ? f6(*st.support_interval->hi) : "+∞")
            : "empty");
    row("margin",
        st.margin ? (std::isinf(*st.margin) ? "unbounded" : f6(*st.margin) + " m") : "none");
    if (st.legs)
      for (int i = 0; i < 2; ++i)
        row(i == 0 ? "leg A load" : "leg B load",
            fmt::format("axial {:+.4f} N, lateral {:+.4f} N, hip moment {:+.5f} N·m",
                        (*st.legs)[i].axial, (*st.legs)[i].lateral, (*st.legs)[i].hip_moment));
    row("V′, V″",
        a.dV ? fmt::format("{:+.5g} N, {:+.5g} N/m", *a.dV, *a.d2V) : "not differentiable here");
    row("critical tilt down, up",
        fmt::format(
            "{}, {}",
            st.critical_tilt_down ? fmt::format("{:.3f}°", *st.critical_tilt_down * kDeg) : "-",
            st.critical_tilt_up ? fmt::format("{:.3f}°", *st.critical_tilt_up * kDeg) : "-"));
  }
  (void)m;
  return s + "</table>";
}

// The intervals where the robot holds, in a sentence (the shaded bands of the friction plot).
std::string where_it_holds(const Stand& st) {
  std::string spans;
  int n = 0;
  for (const StandInterval& i : st.intervals)
    if (i.holds) spans += fmt::format("{}[{:.6f}, {:.6f}]", n++ ? ", " : "", i.from, i.to);
  const std::string mu =
      st.per_foot ? fmt::format("[{:g}, {:g}]", st.mu[0], st.mu[1]) : fmt::format("{:g}", st.mu[0]);
  if (n == 0) return "At μ = " + mu + " it holds nowhere in this period.";
  if (n == 1 && st.intervals.size() == 1)
    return "At μ = " + mu + " it holds over the whole period.";
  return fmt::format("At μ = {} it holds on {} m (shaded in the friction plot: footing stand).", mu,
                     spans);
}

struct SweepSeries {
  std::vector<double> q, pitch, mu_star, mu_vertical, margin, nA_v, nB_v, fA_v, fB_v, nA_s, nB_s,
      fA_s, fB_s;
};

SweepSeries sweep(const Model& m, double lo, double hi) {
  SweepSeries s;
  Workspace ws;
  // The plots read μ*, its forces, the vertical solution and the margin.
  AnalysisOptions needs = analysis_for_mu_star();
  needs.statics.parts.support = true;
  for (int i = 0; i < kSweepPoints; ++i) {
    const double q = lo + (hi - lo) * i / (kSweepPoints - 1);
    const Analysis a = analyze(m, ws, q, needs);
    s.q.push_back(q);
    const bool ok = a.pose.status == PoseStatus::ok;
    s.pitch.push_back(ok ? a.pose.pitch * kDeg : kNaN);
    const Statics* st = a.statics ? &*a.statics : nullptr;
    s.mu_star.push_back(st && st->mu_star_factor ? (*st->mu_star)[0] : kNaN);
    s.mu_vertical.push_back(st && st->vertical_mu_required ? *st->vertical_mu_required : kNaN);
    s.margin.push_back(st && st->margin && std::isfinite(*st->margin) ? *st->margin * 1000 : kNaN);
    const auto push = [&](const std::optional<std::array<Vec2, 2>>& f, std::vector<double>& na,
                          std::vector<double>& fa, std::vector<double>& nb,
                          std::vector<double>& fb) {
      if (!ok || !f) {
        for (auto* v : {&na, &fa, &nb, &fb}) v->push_back(kNaN);
        return;
      }
      const auto [a1, a2] = split(a.pose.contacts[0], (*f)[0]);
      const auto [b1, b2] = split(a.pose.contacts[1], (*f)[1]);
      na.push_back(a1), fa.push_back(a2), nb.push_back(b1), fb.push_back(b2);
    };
    push(st && st->vertical_defined ? st->particular : std::nullopt, s.nA_v, s.fA_v, s.nB_v,
         s.fB_v);
    push(st ? st->mu_star_forces : std::nullopt, s.nA_s, s.fA_s, s.nB_s, s.fB_s);
  }
  return s;
}

// The case's motion from its rest pose: q, q̇, normal forces and energy against time, and the
// robot moving.
std::string dynamics_section(const Model& m, const Scenario& sc) {
  const Simulation sim = simulate(m, sc.q, sc.v0, sc.t_end, sc.t_end / 300, sc.dynamics);
  std::string s =
      fmt::format("<h3>Dynamics: released at q = {:g} m with q̇ = {:g} m/s, {:g} s — {}</h3>", sc.q,
                  sc.v0, sc.t_end, svg::escape(sim.message));
  if (sim.samples.empty()) return s;
  std::vector<double> t, q, v, na, nb, e;
  for (const SimulationSample& x : sim.samples) {
    t.push_back(x.t), q.push_back(x.q), v.push_back(x.v), na.push_back(x.normal_forces[0]),
        nb.push_back(x.normal_forces[1]), e.push_back(x.energy);
  }
  s += "<div class=\"row\"><div class=\"figure\">" + motion_animation_svg(m, sim, 760) + "</div>";
  s += "<div><table class=\"grid\"><tr><th>t (s)</th><th>event</th><th>detail</th></tr>";
  for (const SimulationEvent& ev : sim.events)
    s += fmt::format("<tr><td>{:.9f}</td><td>{}</td><td>{}</td></tr>", ev.t, to_string(ev.kind),
                     svg::escape(ev.detail));
  s += "</table></div></div><div class=\"row\">";
  const auto fig = [&](const Plot& p) {
    s += "<div class=\"figure\">" + line_plot_svg(p) + "</div>";
  };
  fig({"Position of foot A", "t (s)", "q (m)", t, {{"q", q, "#1d3557", false}}, std::nullopt});
  fig({"Velocity", "t (s)", "q̇ (m/s)", t, {{"q̇", v, "#457b9d", false}}, std::nullopt});
  fig({"Normal forces",
       "t (s)",
       "N (N)",
       t,
       {{"N_A", na, "#9b2226", false}, {"N_B", nb, "#e76f51", false}},
       std::nullopt});
  fig({"Energy T + V (datum y = 0)",
       "t (s)",
       "E (J)",
       t,
       {{"E", e, "#2a9d8f", false}},
       std::nullopt});
  return s + "</div>";
}

const char* kStyle = R"css(
body { font-family: "DejaVu Sans", Helvetica, Arial, sans-serif; margin: 0; background: #f4f5f7; color: #1d2433; }
header { background: #1d3557; color: #fff; padding: 22px 32px; }
header h1 { margin: 0 0 6px 0; font-size: 26px; }
header p { margin: 0; opacity: 0.85; }
main { padding: 20px 32px 40px 32px; max-width: 1400px; }
section.case { background: #fff; border-radius: 10px; box-shadow: 0 1px 4px rgba(0,0,0,0.08); padding: 18px 22px; margin: 22px 0; }
h2 { margin: 0 0 4px 0; font-size: 20px; color: #1d3557; }
p.sub { margin: 0 0 14px 0; color: #555; }
.row { display: flex; flex-wrap: wrap; gap: 18px; align-items: flex-start; }
.figure { border: 1px solid #e3e5ea; border-radius: 8px; overflow: hidden; background: #fff; }
table { border-collapse: collapse; font-size: 13px; }
table.values th { text-align: left; font-weight: normal; color: #555; padding: 4px 12px 4px 0; white-space: nowrap; vertical-align: top; }
table.values td { padding: 4px 0; font-variant-numeric: tabular-nums; }
table.grid th, table.grid td { border-bottom: 1px solid #e6e8ec; padding: 6px 10px; text-align: left; }
table.grid th { background: #eef1f6; }
table.grid tr:nth-child(even) td { background: #fafbfc; }
td.bad { color: #9b2226; } td.good { color: #2a7d4f; }
h3 { font-size: 15px; margin: 18px 0 8px 0; color: #333; }
)css";

}  // namespace

std::pair<double, double> period_window(const Model& m, double q) {
  const Robot& r = m.robot;
  struct V {
    double q, Ls;
    const Terrain& t;
    std::pair<double, double> aligned(double T) const {
      const double q0 = T * std::floor(q / T);
      return {q0, q0 + T};
    }
    std::pair<double, double> operator()(const FlatSpec&) const { return {q - Ls, q + Ls}; }
    std::pair<double, double> operator()(const SlopeSpec&) const { return {q - Ls, q + Ls}; }
    std::pair<double, double> operator()(const ZigzagSpec& s) const {
      return aligned(2 * s.half_base + s.gap);
    }
    std::pair<double, double> operator()(const ZigzagFourierSpec& s) const {
      return aligned(2 * s.half_base + s.gap);
    }
    std::pair<double, double> operator()(const SinusoidSpec& s) const { return aligned(s.period); }
    std::pair<double, double> operator()(const CylindersSpec& s) const {
      if (s.discs.empty()) return aligned(2 * s.radius + s.gap);
      double lo = s.discs.front().centre - s.discs.front().radius, hi = lo;
      for (const Disc& d : s.discs)
        lo = std::min(lo, d.centre - d.radius), hi = std::max(hi, d.centre + d.radius);
      return {lo - Ls, hi};
    }
    std::pair<double, double> operator()(const PolylineSpec&) const {
      return {t.x_min(), t.x_max()};
    }
  };
  return std::visit(V{q, r.spine_length(), *m.terrain}, m.terrain->spec());
}

std::vector<ReportCase> builtin_report_cases() {
  std::vector<ReportCase> cases;
  for (const BuiltinScenario& b : builtin_scenarios())
    cases.push_back({b.name, load_scenario_text(b.text, "built-in " + b.name + ".yaml", {})});
  return cases;
}

std::string report_html(const std::vector<ReportCase>& cases,
                        const std::function<void(long, long)>& progress) {
  std::string summary, body;
  summary +=
      "<table class=\"grid\"><tr><th>case</th><th>terrain</th><th>q (m)</th><th>second "
      "contact</th><th>seed case</th>"
      "<th>seed: friction needed</th><th>μ*</th><th>holds at μ</th><th>margin (mm)</th></tr>";
  long done = 0;
  for (const ReportCase& c : cases) {
    const Model m = compile(c.scenario.model);
    Workspace ws;
    const Analysis a = analyze(m, ws, c.scenario.q);
    const std::string id = "case-" + c.name;
    const Statics* st = a.statics ? &*a.statics : nullptr;
    summary += fmt::format(
        "<tr><td><a "
        "href=\"#{}\">{}</a></td><td>{}</td><td>{:g}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</"
        "td><td "
        "class=\"{}\">{}</td><td>{}</td></tr>",
        id, svg::escape(c.name), svg::escape(describe(*m.terrain)), c.scenario.q,
        a.pose.status == PoseStatus::ok ? std::string(to_string(a.pose.contacts[1].feature))
                                        : "no pose",
        a.pose.seed_case == SeedCase::none ? "-" : std::string(to_string(a.pose.seed_case)),
        st ? opt6(st->vertical_mu_required, "-") : "-",
        st && st->mu_star ? f6((*st->mu_star)[0]) : "none", st && st->feasible ? "good" : "bad",
        st ? (st->feasible ? "yes" : "no") : "-",
        st && st->margin ? (std::isinf(*st->margin) ? std::string("∞")
                                                    : fmt::format("{:.3g}", *st->margin * 1000))
                         : "-");

    body += fmt::format(
        "<section class=\"case\" id=\"{}\"><h2>{}</h2><p class=\"sub\">{} — {}; foot A at q = {:g} "
        "m</p>",
        id, svg::escape(c.name), svg::escape(describe(*m.terrain)), svg::escape(c.scenario.source),
        c.scenario.q);
    body +=
        "<div class=\"row\"><div class=\"figure\">" + free_body_diagram_svg(m, a, 760) + "</div>";
    body += "<div>" + values_table(m, a) + "</div></div>";
    body +=
        "<h3>The seed's answer beside footing's</h3><table "
        "class=\"grid\"><tr><th>quantity</th><th>seed</th>"
        "<th>footing</th><th>why they differ</th></tr>";
    for (const SeedRow& r : seed_rows(m, a))
      body += fmt::format("<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
                          svg::escape(r.quantity), svg::escape(r.seed), svg::escape(r.footing),
                          svg::escape(r.note));
    body += "</table>";
    const auto [lo, hi] = period_window(m, c.scenario.q);
    const SweepSeries s = sweep(m, lo, hi);
    const Stand held = stand(m, lo, hi, kSweepPoints);
    body += fmt::format(
        "<h3>Over one terrain period: q from {:.4g} to {:.4g} m ({} poses)</h3><p "
        "class=\"sub\">{}</p><div class=\"row\">",
        lo, hi, kSweepPoints, svg::escape(where_it_holds(held)));
    const auto fig = [&](const Plot& p) {
      body += "<div class=\"figure\">" + line_plot_svg(p) + "</div>";
    };
    fig({"Normal forces",
         "q (m)",
         "N (N)",
         s.q,
         {{"N_A vertical", s.nA_v, "#e76f51", true},
          {"N_B vertical", s.nB_v, "#f4a261", true},
          {"N_A at μ*", s.nA_s, "#9b2226", false},
          {"N_B at μ*", s.nB_s, "#1d3557", false}},
         c.scenario.q});
    fig({"Friction forces",
         "q (m)",
         "f (N)",
         s.q,
         {{"f_A vertical", s.fA_v, "#e76f51", true},
          {"f_B vertical", s.fB_v, "#f4a261", true},
          {"f_A at μ*", s.fA_s, "#9b2226", false},
          {"f_B at μ*", s.fB_s, "#1d3557", false}},
         c.scenario.q});
    fig(friction_needed_plot(held, s.q, s.mu_star, s.mu_vertical, c.scenario.q));
    fig({"Margin of the CoM",
         "q (m)",
         "margin (mm)",
         s.q,
         {{"margin", s.margin, "#2a9d8f", false}},
         c.scenario.q});
    fig({"Pitch", "q (m)", "β (°)", s.q, {{"pitch", s.pitch, "#457b9d", false}}, c.scenario.q});
    body += "</div>";
    if (c.scenario.t_end > 0) body += dynamics_section(m, c.scenario);
    body += "</section>\n";
    if (progress) progress(++done, static_cast<long>(cases.size()));
  }
  summary += "</table>";
  return fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>footing "
      "report</title><style>{}</style></head>"
      "<body><header><h1>footing report</h1><p>Rest poses, forces and friction of the two-legged "
      "robot: {} case(s). "
      "Forces are those the terrain exerts on the robot; λ is the internal force along the link "
      "A–B.</p></header>"
      "<main><h2>Summary</h2>{}\n{}</main></body></html>\n",
      kStyle, cases.size(), summary, body);
}

}  // namespace footing

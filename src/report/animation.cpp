// The robot moving along the terrain (animated SVG).
#include <algorithm>
#include <cmath>

#include "footing/figures.hpp"
#include "report/svg.hpp"

namespace footing {

std::string motion_animation_svg(const Model& m, const Simulation& sim, int width_px) {
  const Robot& r = m.robot;
  const Vec2 a = r.tip_B(kFootA);
  // The robot's outline A → H1 → H2 → B and its CoM at each sample.
  std::vector<std::array<Vec2, 5>> frames;
  double pitch = 0;
  bool have = false;
  for (const SimulationSample& s : sim.samples) {
    if (!have) {
      Workspace ws;
      const Pose p = rest_pose(m, ws, s.q);
      if (p.status != PoseStatus::ok) continue;
      pitch = p.pitch;
      have = true;
    }
    const auto k = branch_kinematics(m, s.q, pitch);
    if (!k) continue;
    pitch = k->pitch;
    const auto at = [&](const Vec2& b) -> Vec2 { return k->p_A + rotate(b - a, k->pitch); };
    frames.push_back({k->p_A, at(r.hip_B(kFootA)), at(r.hip_B(kFootB)), k->p_B, k->com});
  }
  const double W = width_px;
  if (frames.empty()) {
    svg::Canvas c(W, 80);
    c.text(W / 2, 44, "no motion to show", 14, "#555", "middle");
    return c.str();
  }
  double xmin = frames[0][0].x(), xmax = xmin, ymin = frames[0][0].y(), ymax = ymin;
  for (const auto& f : frames)
    for (const Vec2& p : f)
      xmin = std::min(xmin, p.x()), xmax = std::max(xmax, p.x()), ymin = std::min(ymin, p.y()),
      ymax = std::max(ymax, p.y());
  const double pad = 0.12 * std::max(xmax - xmin, ymax - ymin);
  xmin -= pad, xmax += pad, ymin -= pad, ymax += pad;
  const double scale = W / (xmax - xmin), H = std::clamp((ymax - ymin) * scale, 200.0, 520.0);
  ymax = ymin + H / scale;
  const auto X = [&](double x) { return (x - xmin) * scale; };
  const auto Y = [&](double y) { return (ymax - y) * scale; };
  svg::Canvas c(W, H + 26);
  c.rect(0, 0, W, H + 26, "#ffffff", "none", 0);
  const auto outline_pts = outline(*m.terrain, xmin, xmax, (xmax - xmin) / 600);
  if (!outline_pts.empty()) {
    std::string poly = fmt::format("{:.2f},{:.2f} ", X(outline_pts.front().x()), H);
    for (const Vec2& q : outline_pts)
      poly += fmt::format("{:.2f},{:.2f} ", X(q.x()), std::min(Y(q.y()), H));
    poly += fmt::format("{:.2f},{:.2f}", X(outline_pts.back().x()), H);
    c.polygon(poly, "#efe6d5", "#8a6d3b", 2);
  }
  const double loop = std::max(2.0, sim.samples.back().t - sim.samples.front().t);
  std::string shapes, cx, cy, key_times;
  const double t0 = sim.samples.front().t, span = std::max(1e-12, sim.samples.back().t - t0);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const auto& f = frames[i];
    if (i) shapes += ';', cx += ';', cy += ';', key_times += ';';
    for (int j = 0; j < 4; ++j) shapes += fmt::format("{:.1f},{:.1f} ", X(f[j].x()), Y(f[j].y()));
    cx += fmt::format("{:.1f}", X(f[4].x()));
    cy += fmt::format("{:.1f}", Y(f[4].y()));
    // Key times run from exactly 0 to exactly 1.
    const double kt = i == 0 ? 0.0
                      : i + 1 == frames.size()
                          ? 1.0
                          : std::clamp((sim.samples[i].t - t0) / span, 0.0, 1.0);
    key_times += fmt::format("{:.6f}", kt);
  }
  // The path of the CoM, and the first and last poses as faint ghosts.
  std::string trace;
  for (const auto& f : frames) trace += fmt::format("{:.1f},{:.1f} ", X(f[4].x()), Y(f[4].y()));
  c.polyline(trace, "#2a9d8f", 1.5, R"(stroke-dasharray="4 3")");
  for (const auto* f : {&frames.front(), &frames.back()}) {
    std::string ghost;
    for (int j = 0; j < 4; ++j)
      ghost += fmt::format("{:.1f},{:.1f} ", X((*f)[j].x()), Y((*f)[j].y()));
    c.polyline(ghost, "#9aa9bf", 3, R"(stroke-opacity="0.45" stroke-linejoin="round")");
  }
  const auto& f0 = frames.front();
  std::string first;
  for (int j = 0; j < 4; ++j) first += fmt::format("{:.1f},{:.1f} ", X(f0[j].x()), Y(f0[j].y()));
  c.raw(fmt::format(
      R"(<polyline points="{}" fill="none" stroke="#1d3557" stroke-width="5" stroke-linejoin="round" stroke-linecap="round"><animate attributeName="points" dur="{:.3f}s" repeatCount="indefinite" values="{}" keyTimes="{}"/></polyline>)",
      first, loop, shapes, key_times));
  c.raw(fmt::format(
      R"(<circle cx="{:.1f}" cy="{:.1f}" r="6" fill="#ffffff" stroke="#333" stroke-width="2"><animate attributeName="cx" dur="{:.3f}s" repeatCount="indefinite" values="{}" keyTimes="{}"/><animate attributeName="cy" dur="{:.3f}s" repeatCount="indefinite" values="{}" keyTimes="{}"/></circle>)",
      X(f0[4].x()), Y(f0[4].y()), loop, cx, key_times, loop, cy, key_times));
  c.text(
      12, H + 18,
      fmt::format(
          "{} · {:.3g} s of motion, looping · {} · faint: first and last pose, dashed: path of G",
          to_string(sim.status), span, sim.message),
      12, "#333");
  return c.str();
}

}  // namespace footing

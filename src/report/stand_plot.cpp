// The friction-needed plot with the intervals where the robot holds shaded: the report's, the
// viewer's page draws its own from /api/view's "stand", and `footing stand --out FILE.svg`.
#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <utility>

#include "footing/figures.hpp"
#include "footing/output.hpp"

namespace footing {

std::vector<Band> holding_bands(const Stand& st) {
  std::vector<Band> bands;
  for (const StandInterval& i : st.intervals)
    if (i.holds) bands.push_back({i.from, i.to});
  return bands;
}

Plot friction_needed_plot(const Stand& st, std::vector<double> q, std::vector<double> mu_star,
                          std::vector<double> mu_vertical, std::optional<double> marker_x) {
  std::vector<double> mu(q.size(), st.mu[0]);
  Plot p{"Friction needed",
         "q (m)",
         "μ",
         std::move(q),
         {{"vertical solution (the seed)", std::move(mu_vertical), "#e76f51", true},
          {"μ* (footing)", std::move(mu_star), "#1d3557", false},
          {fmt::format("μ = {:g}", st.mu[0]), std::move(mu), "#6c757d", true}},
         marker_x};
  p.bands = holding_bands(st);
  p.bands_label = "holds (footing stand)";
  return p;
}

std::string stand_plot_svg(const Model& model, const Stand& st, int points, int width_px,
                           int height_px) {
  const double from = st.intervals.front().from, to = st.intervals.back().to;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> q, mu_star, mu_vertical;
  Workspace ws;
  AnalysisOptions needs = analysis_for_mu_star();
  needs.statics.mu = st.mu;
  for (int k = 0; k < points; ++k) {
    q.push_back(k + 1 == points ? to : from + (to - from) * k / (points - 1));
    const Analysis a = analyze(model, ws, q.back(), needs);
    const Statics* s = a.statics ? &*a.statics : nullptr;
    mu_star.push_back(s && s->mu_star ? (*s->mu_star)[0] : nan);
    mu_vertical.push_back(s && s->vertical_mu_required ? *s->vertical_mu_required : nan);
  }
  return line_plot_svg(
      friction_needed_plot(st, std::move(q), std::move(mu_star), std::move(mu_vertical)), width_px,
      height_px);
}

}  // namespace footing

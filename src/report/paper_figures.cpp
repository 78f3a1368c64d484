// The paper figures' layout: panels stacked on one q axis, a legend row above them, text sized
// for a journal column. Each kind of output becomes marks of one Drawing (report/drawing.hpp).
#include "footing/paper_figures.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "footing/analysis.hpp"
#include "footing/output.hpp"
#include "footing/scenario.hpp"
#include "footing/stand.hpp"
#include "footing/terrain.hpp"
#include "report/drawing.hpp"
#include "report/scales.hpp"

namespace footing {
namespace {

using drawing::Anchor;
using drawing::Box;
using drawing::Drawing;
using drawing::Pen;
using drawing::Point;
using drawing::Shape;
using drawing::Text;

constexpr double kPtPerMm = 72 / 25.4;
constexpr double kTickSize = 8, kLabelSize = 8.5, kLegendSize = 8;     // pt
constexpr double kAxisWidth = 0.5, kDataWidth = 1.0, kTickLength = 3;  // pt

// Colours that stay apart in print and for colour-blind readers (Okabe and Ito's palette).
constexpr const char* kBlue = "#0072b2";
constexpr const char* kOrange = "#e69f00";
constexpr const char* kVermilion = "#d55e00";
constexpr const char* kGreen = "#009e73";
constexpr const char* kPurple = "#cc79a7";
constexpr const char* kSky = "#56b4e9";
constexpr const char* kGrey = "#999999";
constexpr const char* kInk = "#222222";

// About text's width in DejaVu Sans at `size` pt, a little over rather than under: digits are
// 0.64 em, capitals up to 0.77, lower-case letters 0.28 to 0.98 and 0.55 on average, points and
// minus signs narrower.
double text_width(const std::string& s, double size) {
  double em = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if ((c & 0xc0) == 0x80) continue;  // a UTF-8 continuation byte
    em += c == '.' || c == ',' || c == ' '                   ? 0.32
          : c == '-' || c == '(' || c == ')'                 ? 0.40
          : (c >= '0' && c <= '9') || (c >= 'A' && c <= 'Z') ? 0.66
                                                             : 0.60;
  }
  return em * size;
}

struct Axis {
  double lo = 0, hi = 1;
  std::vector<double> ticks;
  std::string label;
};

// An axis over [lo, hi] widened to its outer ticks (or exactly [lo, hi] when `tight`), after
// widening by `pad` of its span on each side (so that a line at an extreme is not hidden under
// the frame).
Axis make_axis(double lo, double hi, std::string label, bool tight = false, int target = 5,
               double pad = 0) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) lo = 0, hi = 1;
  if (!(hi > lo)) {
    const double d = std::abs(lo) > 0 ? std::abs(lo) * 0.1 : 1.0;
    lo -= d, hi += d;
  }
  const double margin = pad * (hi - lo);
  lo -= margin, hi += margin;
  Axis a{lo, hi, scales::nice(lo, hi, target), std::move(label)};
  if (!tight && !a.ticks.empty()) {
    const double step = a.ticks.size() > 1 ? a.ticks[1] - a.ticks[0] : hi - lo;
    if (a.ticks.front() > lo) a.ticks.insert(a.ticks.begin(), a.ticks.front() - step);
    if (a.ticks.back() < hi) a.ticks.push_back(a.ticks.back() + step);
    a.lo = a.ticks.front(), a.hi = a.ticks.back();
  }
  std::erase_if(a.ticks, [&](double t) {
    return t < a.lo - 1e-9 * (a.hi - a.lo) || t > a.hi + 1e-9 * (a.hi - a.lo);
  });
  return a;
}

struct Frame {
  double left = 0, top = 0, width = 0, height = 0;
  Axis x, y;
  int clip = -1;
  double X(double v) const { return left + (v - x.lo) / (x.hi - x.lo) * width; }
  double Y(double v) const { return top + height - (v - y.lo) / (y.hi - y.lo) * height; }
  double bottom() const { return top + height; }
};

// One entry of the legend: a line sample (pen) or a swatch (fill).
struct LegendEntry {
  std::string label;
  std::optional<Pen> pen;
  std::string fill = {};
  double opacity = 1;
};

Shape stroke(std::vector<Point> pts, Pen pen, std::string role, int clip = -1) {
  Shape s;
  s.points = std::move(pts);
  s.pen = std::move(pen);
  s.role = std::move(role);
  s.clip = clip;
  return s;
}

Shape patch(double x0, double y0, double x1, double y1, std::string fill, double opacity,
            std::string role, int clip = -1) {
  Shape s;
  s.points = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  s.closed = true;
  s.fill = std::move(fill);
  s.fill_opacity = opacity;
  s.role = std::move(role);
  s.clip = clip;
  return s;
}

Text text(double x, double y, std::string s, double size, Anchor anchor, std::string role,
          double angle = 0) {
  Text t;
  t.at = {x, y};
  t.text = std::move(s);
  t.size = size;
  t.colour = kInk;
  t.anchor = anchor;
  t.angle_deg = angle;
  t.role = std::move(role);
  return t;
}

// The figure's page: panels of given heights stacked on one x axis, a legend above, and room on
// the right for what a kind adds there (a colour bar).
class Page {
 public:
  Page(double width_mm, const Axis& x, const std::vector<Axis>& ys,
       const std::vector<double>& heights, const std::vector<LegendEntry>& legend,
       double right_margin = 8) {
    d_.width = width_mm * kPtPerMm;
    double tick_width = 0;
    for (const Axis& y : ys)
      for (double t : y.ticks)
        tick_width = std::max(tick_width, text_width(scales::label(t), kTickSize));
    const double left = 3 + kLabelSize + 4 + tick_width + kTickLength + 2;
    const double plot_width = d_.width - left - right_margin;
    legend_ = legend;
    const double legend_height = layout_legend(left, plot_width);
    double top = 6 + legend_height;
    for (std::size_t i = 0; i < ys.size(); ++i) {
      Frame f{left, top, plot_width, heights[i], x, ys[i]};
      d_.clips.push_back({f.left, f.top, f.left + f.width, f.bottom()});
      f.clip = static_cast<int>(d_.clips.size()) - 1;
      frames_.push_back(f);
      top += heights[i] + 8;
    }
    d_.height = top - 8 + kTickLength + 2 + kTickSize + 4 + kLabelSize + 4;
  }
  Drawing& drawing() { return d_; }
  const Frame& frame(std::size_t i) const { return frames_[i]; }
  std::size_t panels() const { return frames_.size(); }

  // Axes last, over the data: the box, ticks outward, tick labels, the axis labels; only the
  // bottom panel labels x.
  void axes() {
    for (std::size_t i = 0; i < frames_.size(); ++i) {
      const Frame& f = frames_[i];
      const bool bottom = i + 1 == frames_.size();
      const Pen axis{kInk, kAxisWidth};
      for (double t : f.x.ticks) {
        d_.add(stroke({{f.X(t), f.bottom()}, {f.X(t), f.bottom() + kTickLength}}, axis, "tick-x"));
        if (bottom)
          d_.add(text(f.X(t), f.bottom() + kTickLength + 1.5 + kTickSize * 0.8, scales::label(t),
                      kTickSize, Anchor::middle, "tick-label-x"));
      }
      for (double t : f.y.ticks) {
        d_.add(stroke({{f.left - kTickLength, f.Y(t)}, {f.left, f.Y(t)}}, axis, "tick-y"));
        d_.add(text(f.left - kTickLength - 2, f.Y(t) + kTickSize * 0.35, scales::label(t),
                    kTickSize, Anchor::end, "tick-label-y"));
      }
      Shape box = patch(f.left, f.top, f.left + f.width, f.bottom(), "", 1, "frame");
      box.pen = axis;
      d_.add(box);
      d_.add(text(3 + kLabelSize * 0.8, f.top + f.height / 2, f.y.label, kLabelSize, Anchor::middle,
                  "axis-label-y", 90));
      if (bottom)
        d_.add(text(f.left + f.width / 2,
                    f.bottom() + kTickLength + 1.5 + kTickSize + 3 + kLabelSize * 0.8, f.x.label,
                    kLabelSize, Anchor::middle, "axis-label-x"));
    }
    draw_legend();
  }

  // A curve of (x, y) in panel p, broken where a value is not finite and before each i where
  // breaks[i] holds, clipped to the panel.
  void curve(std::size_t p, const std::vector<double>& x, const std::vector<double>& y,
             const Pen& pen, const std::string& role, const std::vector<bool>& breaks = {}) {
    const Frame& f = frames_[p];
    std::vector<Point> run;
    const auto flush = [&] {
      if (run.size() > 1) d_.add(stroke(run, pen, role, f.clip));
      if (run.size() == 1)  // an isolated value: a short mark, so that it is seen
        d_.add(stroke({{run[0].x - 1, run[0].y}, {run[0].x + 1, run[0].y}}, pen, role, f.clip));
      run.clear();
    };
    for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) {
      if (i < breaks.size() && breaks[i]) flush();
      if (!std::isfinite(y[i]) || !std::isfinite(x[i])) {
        flush();
        continue;
      }
      // Far beyond the panel a value would only lose precision in the file: held at its edge.
      const double py = std::clamp(f.Y(y[i]), f.top - f.height, f.bottom() + f.height);
      run.push_back({f.X(x[i]), py});
    }
    flush();
  }
  // A horizontal line across panel p at y.
  void level(std::size_t p, double y, const Pen& pen, const std::string& role) {
    const Frame& f = frames_[p];
    d_.add(stroke({{f.left, f.Y(y)}, {f.left + f.width, f.Y(y)}}, pen, role, f.clip));
  }
  // A band over x in [x0, x1] across the height of every panel.
  void band(double x0, double x1, const std::string& fill, double opacity,
            const std::string& role) {
    for (const Frame& f : frames_)
      d_.add(patch(f.X(x0), f.top, f.X(x1), f.bottom(), fill, opacity, role, f.clip));
  }
  // A vertical line at x across every panel.
  void mark(double x, const Pen& pen, const std::string& role) {
    for (const Frame& f : frames_)
      d_.add(stroke({{f.X(x), f.top}, {f.X(x), f.bottom()}}, pen, role, f.clip));
  }

 private:
  static constexpr double kRow = kLegendSize + 3.5, kSample = 12, kGap = 8;
  double layout_legend(double left, double width) {
    double x = left, rows = legend_.empty() ? 0 : 1;
    for (const LegendEntry& e : legend_) {
      const double w = kSample + 3 + text_width(e.label, kLegendSize);
      if (x > left && x + w > left + width) x = left, rows += 1;
      at_.push_back({x, 4 + rows * kRow - 3});
      x += w + kGap;
    }
    return rows * kRow;
  }
  void draw_legend() {
    for (std::size_t i = 0; i < legend_.size(); ++i) {
      const LegendEntry& e = legend_[i];
      const Point p = at_[i];
      if (e.pen)
        d_.add(stroke({{p.x, p.y - kLegendSize * 0.3}, {p.x + kSample, p.y - kLegendSize * 0.3}},
                      *e.pen, "legend-sample"));
      else
        d_.add(patch(p.x, p.y - kLegendSize * 0.7, p.x + kSample, p.y + 0.5, e.fill, e.opacity,
                     "legend-sample"));
      d_.add(text(p.x + kSample + 3, p.y, e.label, kLegendSize, Anchor::start, "legend"));
    }
  }
  Drawing d_;
  std::vector<Frame> frames_;
  std::vector<LegendEntry> legend_;
  std::vector<Point> at_;
};

// The top of a friction axis: every value where they are moderate, else the bulk of them (a
// value near a singular pose can be huge) and the configured μ with room above it.
double friction_top(std::vector<double> values, std::optional<double> mu) {
  std::erase_if(values, [](double v) { return !std::isfinite(v); });
  if (values.empty()) return mu ? 1.5 * *mu : 1;
  std::sort(values.begin(), values.end());
  const double most =
      values[static_cast<std::size_t>(0.9 * static_cast<double>(values.size() - 1))];
  double top = std::min(values.back(), std::max(1.5 * most, mu ? 2 * *mu : 0.0));
  if (mu) top = std::max(top, 1.15 * *mu);
  return top > 0 ? top : 1;
}

// The edges of the cell of sample i along sorted q: halfway to its neighbours.
std::pair<double, double> cell(const std::vector<double>& q, std::size_t i) {
  const double lo = i > 0 ? 0.5 * (q[i - 1] + q[i]) : q[i];
  const double hi = i + 1 < q.size() ? 0.5 * (q[i] + q[i + 1]) : q[i];
  return {lo, hi};
}

// Bands over the runs of samples where `on(i)` holds.
template <class On>
void runs(Page& page, const std::vector<double>& q, On on, const std::string& fill, double opacity,
          const std::string& role) {
  for (std::size_t i = 0; i < q.size();) {
    if (!on(i)) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j + 1 < q.size() && on(j + 1)) ++j;
    page.band(cell(q, i).first, cell(q, j).second, fill, opacity, role);
    i = j + 1;
  }
}

std::optional<double> configured_mu(const FigureOptions& o) {
  if (o.mu) return o.mu;
  if (o.model && o.model->robot.uniform_friction()) return o.model->robot.mu_static(kFootA);
  return std::nullopt;
}

std::string mu_text(double mu) { return fmt::format("μ = {:g}", mu); }

Drawing sweep_figure(const SweepFigureData& d, const FigureOptions& o) {
  const std::optional<double> mu = configured_mu(o);
  bool per_foot = false;
  for (std::size_t i = 0; i < d.mu_star_A.size() && i < d.mu_star_B.size(); ++i)
    per_foot = per_foot || (std::isfinite(d.mu_star_A[i]) && d.mu_star_A[i] != d.mu_star_B[i]);
  const std::vector<double>& mu_star = d.mu_star_A.empty() ? d.mu_star_B : d.mu_star_A;
  std::vector<double> all = mu_star;
  all.insert(all.end(), d.vertical_mu_required.begin(), d.vertical_mu_required.end());
  if (per_foot) all.insert(all.end(), d.mu_star_B.begin(), d.mu_star_B.end());
  const auto [qlo, qhi] = std::minmax_element(d.q.begin(), d.q.end());
  const Axis x = make_axis(*qlo, *qhi, "q (m)", true, 6);
  std::vector<Axis> ys = {make_axis(0, friction_top(all, mu), "friction coefficient")};
  const double W = o.width_mm * kPtPerMm;
  std::vector<double> heights = {0.5 * W};
  std::vector<Vec2> ground;
  if (o.model) {
    const Terrain& t = *o.model->terrain;
    const double lo = std::max(*qlo, t.x_min()), hi = std::min(*qhi, t.x_max());
    if (hi > lo) ground = outline(t, lo, hi, (*qhi - *qlo) / 400);
    double ylo = std::numeric_limits<double>::infinity(), yhi = -ylo;
    for (const Vec2& p : ground) ylo = std::min(ylo, p.y()), yhi = std::max(yhi, p.y());
    if (!ground.empty()) {
      ys.push_back(make_axis(ylo, yhi, "terrain y (m)", false, 3));
      heights.push_back(0.22 * W);
    }
  }
  std::vector<LegendEntry> legend;
  const Pen star{kBlue, kDataWidth}, star_B{kSky, kDataWidth, {3, 1.5}},
      vertical{kOrange, kDataWidth, {3.5, 2}}, mu_pen{kInk, 0.6, {1, 1.5}};
  if (!mu_star.empty()) legend.push_back({per_foot ? "μ* (factor k), foot A" : "μ*", star});
  if (per_foot) legend.push_back({"foot B", star_B});
  if (!d.vertical_mu_required.empty()) legend.push_back({"vertical solution", vertical});
  if (mu) legend.push_back({mu_text(*mu), mu_pen});
  if (!d.feasible.empty()) legend.push_back({"holds", std::nullopt, kGreen, 0.2});
  const bool gaps = std::count(d.posed.begin(), d.posed.end(), 0) > 0;
  if (gaps) legend.push_back({"no pose", std::nullopt, kGrey, 0.35});
  Page page(o.width_mm, x, ys, heights, legend);
  if (!d.feasible.empty())
    runs(
        page, d.q, [&](std::size_t i) { return d.feasible[i] == 1; }, kGreen, 0.2, "holds");
  if (gaps)
    runs(
        page, d.q, [&](std::size_t i) { return d.posed[i] == 0; }, kGrey, 0.35, "no-pose");
  if (mu) page.level(0, *mu, mu_pen, "mu");
  page.curve(0, d.q, d.vertical_mu_required, vertical, "vertical");
  page.curve(0, d.q, mu_star, star, "mu-star");
  if (per_foot) page.curve(0, d.q, d.mu_star_B, star_B, "mu-star-B");
  if (!ground.empty()) {
    const Frame& f = page.frame(1);
    std::vector<Point> pts = {{f.X(ground.front().x()), f.bottom()}};
    for (const Vec2& p : ground) pts.push_back({f.X(p.x()), f.Y(p.y())});
    pts.push_back({f.X(ground.back().x()), f.bottom()});
    Shape s;
    s.points = pts;
    s.closed = true;
    s.fill = "#d9d4c7";
    s.clip = f.clip;
    s.role = "terrain";
    page.drawing().add(s);
    std::vector<double> gx, gy;
    for (const Vec2& p : ground) gx.push_back(p.x()), gy.push_back(p.y());
    page.curve(1, gx, gy, Pen{"#5c5346", kDataWidth * 0.8}, "terrain-line");
  }
  page.axes();
  return std::move(page.drawing());
}

// A stand report's reasons in words; others (a hand-written report's) as they are.
std::string reason_words(const std::string& reason) {
  if (reason == "mu_star_above_mu") return "μ* above μ";
  if (reason == "no_equilibrium") return "no equilibrium";
  if (reason == "no_pose") return "no pose";
  return reason;
}

// Whether q has a pose, and its factor k.
std::pair<bool, double> stand_answer(const Model& model, Workspace& ws, double q) {
  const Analysis a = analyze(model, ws, q, analysis_for_mu_star());
  const bool posed = a.pose.status == PoseStatus::ok;
  return {posed, a.statics && a.statics->mu_star_factor ? *a.statics->mu_star_factor
                                                        : std::numeric_limits<double>::quiet_NaN()};
}

// How far a sample's μ* (or k) may pass its interval's extremes in the report, and the report's
// μ where it says whether the robot holds: those extremes are values the pose takes where the
// report's golden-section search stopped, not the exact extremum, and "holds" is the statics'
// own test, not k ≤ μ computed apart. A changed scenario moves μ* by far more.
constexpr double kStandMuStarAbsolute = 1e-6, kStandMuStarRelative = 1e-6;
double slack(double v) { return kStandMuStarAbsolute + kStandMuStarRelative * std::abs(v); }

// Whether a sample (a pose or none, its k) gives the answer the report gives over `s` and, with
// `extremes`, a k within the interval's extremes.
bool agrees(const StandBand& s, bool posed, double k, double limit, bool extremes) {
  if (s.reason == "no_pose") return !posed;
  if (!posed) return false;
  const bool has_k = !std::isnan(k);
  if (s.reason == "no_equilibrium" && has_k) return false;
  if (s.holds && !(has_k && k <= limit + slack(limit))) return false;
  if (s.reason == "mu_star_above_mu" && !(has_k && k >= limit - slack(limit))) return false;
  // A report written by hand may give no extremes; then the answer is all there is to check.
  if (!extremes || !std::isfinite(s.mu_star_min) || !std::isfinite(s.mu_star_max)) return true;
  return has_k && k >= s.mu_star_min - slack(s.mu_star_min) &&
         k <= s.mu_star_max + slack(s.mu_star_max);
}

// What the report says over `s`, in words, with μ*'s extremes where it gives them.
std::string band_words(const StandBand& s, const std::string& symbol) {
  const std::string answer = s.holds            ? "the robot holds"
                             : s.reason.empty() ? "the robot does not hold"
                                                : reason_words(s.reason);
  if (!std::isfinite(s.mu_star_min) || !std::isfinite(s.mu_star_max)) return answer;
  return fmt::format("{} with {} from {:.8g} to {:.8g}", answer, symbol, s.mu_star_min,
                     s.mu_star_max);
}

// About kStandCurvePoints samples over the whole range, at least three an interval.
constexpr int kStandCurvePoints = 801;

Drawing stand_figure(const StandFigureData& d, const FigureOptions& o) {
  const std::optional<double> mu = o.mu ? o.mu : d.mu ? d.mu : configured_mu(o);
  double qlo = d.intervals.front().from, qhi = d.intervals.front().to;
  std::vector<double> all;
  for (const StandBand& s : d.intervals) {
    qlo = std::min(qlo, s.from), qhi = std::max(qhi, s.to);
    all.push_back(s.mu_star_min), all.push_back(s.mu_star_max);
  }
  // With the scenario, μ* itself over the report's range; else its extremes over each interval.
  // With per-foot friction the report's μ* is the factor k, which holds up to 1.
  const StandCurve curve = o.stand_curve ? *o.stand_curve
                           : o.model     ? stand_curve(d, *o.model, "--scenario")
                                         : StandCurve{};
  all.insert(all.end(), curve.k.begin(), curve.k.end());
  const bool factor = !d.mu && !o.mu;
  const std::optional<double> level = mu ? mu : factor ? std::optional<double>(1.0) : std::nullopt;
  const Axis x = make_axis(qlo, qhi, "q (m)", true, 6);
  const Axis y = make_axis(0, friction_top(all, level), factor ? "μ* (factor k)" : "μ*");
  // The reasons, each its own colour, in the order they first appear.
  static const char* kReasonColours[] = {kVermilion, kPurple, kOrange, kSky, kGrey};
  std::map<std::string, std::size_t> reason_index;
  std::vector<std::string> reasons;
  for (const StandBand& s : d.intervals)
    if (!s.holds && !reason_index.count(s.reason)) {
      reason_index[s.reason] = std::min<std::size_t>(reasons.size(), 4);
      reasons.push_back(s.reason);
    }
  std::vector<LegendEntry> legend = {{"holds", std::nullopt, kGreen, 0.22}};
  for (std::size_t k = 0; k < reasons.size() && k < 5; ++k) {
    std::string label = k == 4 && reasons.size() > 5 ? "does not hold: other reasons"
                        : reasons[k].empty()         ? "does not hold"
                                                     : "no: " + reason_words(reasons[k]);
    if (label.size() > 48) label = label.substr(0, 45) + "…";
    legend.push_back({label, std::nullopt, kReasonColours[k], 0.22});
  }
  const Pen star{kBlue, kDataWidth};
  if (o.model)
    legend.push_back({factor ? "k" : "μ*", star});
  else
    legend.push_back(
        {factor ? "k from min to max" : "μ* from min to max", std::nullopt, kBlue, 0.75});
  const Pen mu_pen{kInk, 0.6, {1, 1.5}};
  if (level) legend.push_back({mu ? mu_text(*mu) : std::string("k = 1"), mu_pen});
  Page page(o.width_mm, x, {y}, {0.55 * o.width_mm * kPtPerMm}, legend);
  const Frame& f = page.frame(0);
  for (const StandBand& s : d.intervals) {
    const std::string colour = s.holds ? kGreen : kReasonColours[reason_index[s.reason]];
    page.band(s.from, s.to, colour, 0.22, s.holds ? "holds" : "does-not-hold");
    if (!o.model && std::isfinite(s.mu_star_min) && std::isfinite(s.mu_star_max)) {
      // At least a hairline tall, so that a constant μ* shows.
      const double y0 = f.Y(s.mu_star_min), y1 = std::min(f.Y(s.mu_star_max), y0 - 0.8);
      page.drawing().add(patch(f.X(s.from), y1, std::max(f.X(s.to), f.X(s.from) + 0.8), y0, kBlue,
                               0.75, "mu-star-range", f.clip));
    }
  }
  if (o.model) page.curve(0, curve.q, curve.k, star, "mu-star");
  if (level) page.level(0, *level, mu_pen, "mu");
  page.axes();
  return std::move(page.drawing());
}

Drawing plan_figure(const PlanFigureData& d, const FigureOptions& o) {
  const auto [qlo, qhi] = std::minmax_element(d.q.begin(), d.q.end());
  const Axis x = make_axis(*qlo, *qhi, "q (m)", true, 6);
  double llo = std::numeric_limits<double>::infinity(), lhi = -llo;
  for (const auto* s : {&d.L1, &d.L2})
    for (double v : *s)
      if (std::isfinite(v)) llo = std::min(llo, v), lhi = std::max(lhi, v);
  double vlo = std::numeric_limits<double>::infinity(), vhi = -vlo;
  for (double v : d.value)
    if (std::isfinite(v)) vlo = std::min(vlo, v), vhi = std::max(vhi, v);
  // The objectives named in the model's symbols, others as the plan names them.
  const std::string objective = d.objective.empty()        ? "objective"
                                : d.objective == "mu_star" ? "μ*"
                                : d.objective == "margin"  ? "margin (m)"
                                                           : d.objective;
  const bool has_value = std::isfinite(vlo);
  std::vector<Axis> ys = {make_axis(llo, lhi, "leg length (m)", false, 4, 0.03)};
  const double W = o.width_mm * kPtPerMm;
  std::vector<double> heights = {0.38 * W};
  if (has_value)
    ys.push_back(make_axis(vlo, vhi, objective, false, 4, 0.03)), heights.push_back(0.26 * W);
  const Pen l1{kBlue, kDataWidth}, l2{kVermilion, kDataWidth, {3.5, 2}}, value{kGreen, kDataWidth},
      jump{kInk, 0.6, {2, 1.5}};
  std::vector<LegendEntry> legend = {{"L₁ (rear)", l1}, {"L₂ (front)", l2}};
  if (has_value) legend.push_back({"objective " + objective, value});
  const bool plateaus = std::count(d.plateau.begin(), d.plateau.end(), true) > 0;
  const bool jumps = std::count(d.jump.begin(), d.jump.end(), true) > 0;
  if (plateaus) legend.push_back({"plateau", std::nullopt, kSky, 0.25});
  if (jumps) legend.push_back({"jump", jump});
  Page page(o.width_mm, x, ys, heights, legend);
  if (plateaus)
    runs(
        page, d.q, [&](std::size_t i) { return d.plateau[i]; }, kSky, 0.25, "plateau");
  for (std::size_t i = 0; i < d.q.size(); ++i)
    if (d.jump[i]) page.mark(d.q[i], jump, "jump");
  // No line across a jump: the plan has nothing between its two sides.
  page.curve(0, d.q, d.L1, l1, "L1", d.jump);
  page.curve(0, d.q, d.L2, l2, "L2", d.jump);
  if (has_value) page.curve(1, d.q, d.value, value, "value", d.jump);
  page.axes();
  return std::move(page.drawing());
}

Drawing map_figure(const MapFigureData& d, const FigureOptions& o) {
  const std::optional<double> mu = o.mu ? o.mu
                                   : o.model && !o.model->robot.uniform_friction()
                                       ? std::optional<double>(1.0)  // μ* is the factor k
                                       : configured_mu(o);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& row : d.mu_star)
    for (double v : row)
      if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  if (!std::isfinite(lo)) lo = 0, hi = 1;
  if (!(hi > lo)) hi = lo + (lo != 0 ? std::abs(lo) * 0.1 : 1);
  // Cells centred on the grid points: the axes span the cells' outer edges.
  const auto half = [](const std::vector<double>& v) {
    // One value alone: a cell a tenth of its magnitude wide.
    return v.size() > 1 ? 0.5 * (v.back() - v.front()) / static_cast<double>(v.size() - 1)
                        : std::max(0.05 * std::abs(v[0]), 1e-3);
  };
  // A range may run downwards (--q 0.4:0:N): the axes run upwards all the same.
  const double hx = std::abs(half(d.q)), hy = std::abs(half(d.values));
  const auto [q0, q1] = std::minmax_element(d.q.begin(), d.q.end());
  const auto [v0, v1] = std::minmax_element(d.values.begin(), d.values.end());
  const Axis x = make_axis(*q0 - hx, *q1 + hx, "q (m)", true, 6);
  const Axis y = make_axis(*v0 - hy, *v1 + hy, key_axis_label(d.key), true, 5);
  const Pen contour_pen{"#ffffff", 1.2, {}, true};
  std::vector<LegendEntry> legend;
  if (mu) legend.push_back({fmt::format("contour μ* = {:g}", *mu), Pen{kInk, 1.2}});
  legend.push_back({"no pose or no μ*", std::nullopt, "#d9d9d9"});
  // The colour bar, its tick labels and its label on the right.
  const std::vector<double> bar_ticks = make_axis(lo, hi, "", true, 4).ticks;
  double bar_tick_width = 0;
  for (double t : bar_ticks)
    bar_tick_width = std::max(bar_tick_width, text_width(scales::label(t), kTickSize));
  const double bw = 7, bar = 6 + bw + 3 + bar_tick_width + 3 + kLabelSize + 2;
  Page page(o.width_mm, x, {y}, {0.6 * o.width_mm * kPtPerMm}, legend, bar);
  const Frame& f = page.frame(0);
  Drawing& dr = page.drawing();
  for (std::size_t r = 0; r < d.values.size(); ++r)
    for (std::size_t k = 0; k < d.q.size(); ++k) {
      const double v = d.mu_star[r][k];
      // Each cell overlaps its neighbours by a hair, so that no seam shows between them.
      dr.add(patch(f.X(d.q[k] - hx), f.Y(d.values[r] + hy) - 0.1, f.X(d.q[k] + hx) + 0.1,
                   f.Y(d.values[r] - hy),
                   std::isfinite(v) ? scales::viridis((v - lo) / (hi - lo)) : "#d9d9d9", 1, "cell",
                   f.clip));
    }
  if (mu) {
    // The contour over a dark halo reads on both ends of the ramp.
    const auto segments = contour(d.q, d.values, d.mu_star, *mu);
    for (const Pen& pen : {Pen{kInk, 2.0, {}, true}, contour_pen})
      for (const ContourSegment& s : segments)
        dr.add(stroke({{f.X(s.x0), f.Y(s.y0)}, {f.X(s.x1), f.Y(s.y1)}}, pen,
                      pen.colour == kInk ? "contour-halo" : "contour", f.clip));
  }
  // The colour bar.
  const double bx = f.left + f.width + 6;
  const int steps = 48;
  for (int i = 0; i < steps; ++i) {
    const double t0 = static_cast<double>(i) / steps, t1 = static_cast<double>(i + 1) / steps;
    dr.add(patch(bx, f.bottom() - t1 * f.height - 0.1, bx + bw, f.bottom() - t0 * f.height,
                 scales::viridis(0.5 * (t0 + t1)), 1, "colour-bar"));
  }
  Shape box = patch(bx, f.top, bx + bw, f.bottom(), "", 1, "colour-bar-frame");
  box.pen = Pen{kInk, kAxisWidth};
  dr.add(box);
  for (double t : bar_ticks) {
    const double ty = f.bottom() - (t - lo) / (hi - lo) * f.height;
    dr.add(stroke({{bx + bw, ty}, {bx + bw + 2, ty}}, Pen{kInk, kAxisWidth}, "colour-tick"));
    dr.add(text(bx + bw + 3, ty + kTickSize * 0.35, scales::label(t), kTickSize, Anchor::start,
                "colour-tick-label"));
  }
  if (mu && *mu >= lo && *mu <= hi) {
    const double ty = f.bottom() - (*mu - lo) / (hi - lo) * f.height;
    dr.add(stroke({{bx, ty}, {bx + bw, ty}}, Pen{kInk, 1.2}, "colour-bar-mu"));
  }
  dr.add(text(bx + bw + 3 + bar_tick_width + 3 + kLabelSize * 0.8, f.top + f.height / 2, "μ*",
              kLabelSize, Anchor::middle, "colour-bar-label", 90));
  page.axes();
  return std::move(page.drawing());
}

}  // namespace

std::string key_axis_label(const std::string& key) {
  const std::string base = key.substr(0, key.find('['));
  for (const FieldDoc& f : scenario_fields())
    if (f.key == base && !f.unit.empty()) return fmt::format("{} ({})", key, f.unit);
  return key;
}

// The scenario held to the report where the report itself looked: at its seeds (q_i as footing
// stand spaces them), each in the interval the report put it in, with its answer and a μ* within
// that interval's extremes (which include every seed's). There the report's own scenario agrees
// to the bit; one that gives another answer or another μ* is not the one the report came from,
// and its curve would mislead. Between the seeds a report may have missed what the curve shows,
// so the curve is drawn there, not held to the report. A report without seeds is held to its
// answers at the middles of its intervals.
void check_stand_scenario(const StandFigureData& d, const Model& model, const std::string& source,
                          Workspace& ws) {
  const double limit = d.mu ? *d.mu : 1.0;
  const std::string symbol = d.mu ? "μ*" : "k";
  const auto check = [&](double q, bool extremes) {
    const auto [posed, k] = stand_answer(model, ws, q);
    // The interval holding q; at an end shared by two, either.
    bool ok = false;
    const StandBand* band = nullptr;
    for (const StandBand& s : d.intervals)
      if (q >= s.from && q <= s.to) {
        band = band ? band : &s;
        ok = ok || agrees(s, posed, k, limit, extremes);
      }
    if (!band || ok) return;
    throw InputError(source, 0, "",
                     fmt::format("at q = {:.12g} it gives {}, but the report says {} there: it is "
                                 "not the scenario the report was made from",
                                 q,
                                 !posed          ? std::string("no pose")
                                 : std::isnan(k) ? std::string("no equilibrium")
                                                 : fmt::format("{} = {:.8g}", symbol, k),
                                 band_words(*band, symbol)));
  };
  if (d.seeds) {
    for (long i = 0; i < d.seeds->count; ++i)
      check(stand_seed(d.seeds->from, d.seeds->to, d.seeds->count, i), true);
  } else {
    for (const StandBand& s : d.intervals) check(0.5 * (s.from + s.to), false);
  }
}

// Each interval sampled on its own, its ends included, once the scenario is shown to be the
// report's. The curve is broken (NaN) over an interval without a pose.
StandCurve stand_curve(const StandFigureData& d, const Model& model, const std::string& source) {
  if (d.intervals.empty()) throw std::invalid_argument("a stand report has at least one interval");
  if (d.mu.has_value() != model.robot.uniform_friction())
    throw InputError(source, 0, "robot.friction.static",
                     d.mu ? "has a coefficient per foot, the report one for both: it is not the "
                            "scenario the report was made from"
                          : "has one coefficient for both feet, the report one per foot: it is "
                            "not the scenario the report was made from");
  Workspace ws;
  check_stand_scenario(d, model, source, ws);
  const double span = std::max(d.intervals.back().to - d.intervals.front().from, 1e-300);
  StandCurve c;
  for (std::size_t i = 0; i < d.intervals.size(); ++i) {
    const StandBand& s = d.intervals[i];
    const bool posed_here = s.reason != "no_pose";
    const int n =
        std::max(3, static_cast<int>(std::ceil(kStandCurvePoints * (s.to - s.from) / span)));
    for (int j = 0; j < n; ++j) {
      const double q = j == n - 1 ? s.to : s.from + (s.to - s.from) * j / (n - 1);
      const double k = stand_answer(model, ws, q).second;
      if (posed_here) c.q.push_back(q), c.k.push_back(k);
    }
    if (!posed_here)
      c.q.push_back(0.5 * (s.from + s.to)), c.k.push_back(std::numeric_limits<double>::quiet_NaN());
  }
  return c;
}

std::string paper_figure(const FigureData& data, const FigureOptions& options,
                         FigureFormat format) {
  if (!(options.width_mm >= 40 && options.width_mm <= 400))
    throw std::invalid_argument("a figure's width must be 40 to 400 mm");
  const Drawing d = std::visit(
      [&](const auto& v) -> Drawing {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, SweepFigureData>) return sweep_figure(v, options);
        if constexpr (std::is_same_v<T, StandFigureData>) return stand_figure(v, options);
        if constexpr (std::is_same_v<T, PlanFigureData>) return plan_figure(v, options);
        if constexpr (std::is_same_v<T, MapFigureData>) return map_figure(v, options);
      },
      data);
  return format == FigureFormat::svg ? drawing::to_svg(d) : drawing::to_pdf(d);
}

}  // namespace footing

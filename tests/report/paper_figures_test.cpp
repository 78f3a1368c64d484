// The paper figures: contours against analytic fields, the readers against hand-written fixtures
// (tests/report/fixtures/README.md), the SVG's marks read back to data coordinates through its
// own tick marks, the PDF's page against --width, and footing plot on real sweep and map outputs.
// The figures are rendered to PNG under <build>/paper-figures/ to be looked at.
#include "footing/paper_figures.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <regex>
#include <sstream>
#include <string>

#include "footing/analysis.hpp"
#include "footing/output.hpp"
#include "footing/scenario.hpp"
#include "footing/stand.hpp"
#include "support/process.hpp"

namespace {

namespace fs = std::filesystem;
using namespace footing;
using footing::test::run_shell;

// Coordinates in the SVG are written to 0.01 pt: a mark read back is within half of that of the
// drawn place, and a data value read through two ticks within a few such steps.
constexpr double kSvgPt = 0.011;
constexpr double kMmPerPt = 25.4 / 72;

const fs::path kFixtures = fs::path(FOOTING_SOURCE_DIR) / "tests/report/fixtures";
const std::string kFooting = std::string(FOOTING_BINARY_DIR) + "/footing";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path work_dir() {
  const fs::path d = fs::path(FOOTING_BINARY_DIR) / "paper-figures";
  fs::create_directories(d);
  return d;
}

// --- contours ------------------------------------------------------------------------------

std::vector<double> linspace(double a, double b, int n) {
  std::vector<double> v;
  for (int i = 0; i < n; ++i) v.push_back(a + (b - a) * i / (n - 1));
  return v;
}

template <class F>
std::vector<std::vector<double>> field(const std::vector<double>& x, const std::vector<double>& y,
                                       F f) {
  std::vector<std::vector<double>> v(y.size(), std::vector<double>(x.size()));
  for (std::size_t r = 0; r < y.size(); ++r)
    for (std::size_t c = 0; c < x.size(); ++c) v[r][c] = f(x[c], y[r]);
  return v;
}

TEST(Contour, OfALinearFieldLiesOnItsLineAndCrossesTheGrid) {
  const auto x = linspace(0, 1, 23), y = linspace(-0.5, 0.5, 17);
  const double a = 0.7, b = -1.3, level = 0.2;
  const auto v = field(x, y, [&](double px, double py) { return a * px + b * py; });
  const auto segs = contour(x, y, v, level);
  ASSERT_FALSE(segs.empty());
  double x_lo = 1, x_hi = 0;
  for (const ContourSegment& s : segs) {
    // Linear interpolation of a linear field is exact: on the line to rounding.
    EXPECT_NEAR(a * s.x0 + b * s.y0, level, 1e-12);
    EXPECT_NEAR(a * s.x1 + b * s.y1, level, 1e-12);
    x_lo = std::min({x_lo, s.x0, s.x1}), x_hi = std::max({x_hi, s.x0, s.x1});
  }
  // The line y = (0.7x − 0.2)/1.3 stays within y ∈ [−0.5, 0.5] for x ∈ [0, 1]: it crosses the
  // whole grid from x = 0 to x = 1.
  EXPECT_NEAR(x_lo, 0, 1e-12);
  EXPECT_NEAR(x_hi, 1, 1e-12);
}

TEST(Contour, OfACircleIsClosedAndWithinTheInterpolationError) {
  const int n = 41;
  const auto x = linspace(-1, 1, n), y = linspace(-1, 1, n);
  // R off the grid nodes and their spacing: no corner exactly on the level.
  const double R = 0.613, h = 2.0 / (n - 1);
  const auto v = field(x, y, [](double px, double py) { return px * px + py * py; });
  const auto segs = contour(x, y, v, R * R);
  // Along an edge r² is a parabola of second derivative 2: linear interpolation misplaces its
  // root by at most (2/8)h² / |d(r²)/ds| ≤ h²/4 / (2R·cos) — within h²/(4R) away from the
  // grazing edges, and here every crossing is.
  const double bound = h * h / (4 * R) * 2;
  std::vector<std::pair<double, double>> ends;
  for (const ContourSegment& s : segs) {
    EXPECT_NEAR(std::hypot(s.x0, s.y0), R, bound);
    EXPECT_NEAR(std::hypot(s.x1, s.y1), R, bound);
    ends.emplace_back(s.x0, s.y0), ends.emplace_back(s.x1, s.y1);
  }
  // Closed: every end meets exactly one other (the same edge crossing seen from both cells).
  for (std::size_t i = 0; i < ends.size(); ++i) {
    int met = 0;
    for (std::size_t j = 0; j < ends.size(); ++j)
      if (i != j &&
          std::hypot(ends[i].first - ends[j].first, ends[i].second - ends[j].second) < 1e-12)
        ++met;
    EXPECT_EQ(met, 1) << "end " << i;
  }
  // Its length approaches the circumference as the polygon is inscribed: within the bound.
  double length = 0;
  for (const ContourSegment& s : segs) length += std::hypot(s.x1 - s.x0, s.y1 - s.y0);
  EXPECT_NEAR(length, 2 * M_PI * R, 2 * M_PI * bound + 0.01);
}

TEST(Contour, ASaddleIsSplitByItsCentreAndANaNCornerGivesNothing) {
  const std::vector<double> x = {0, 1}, y = {0, 1};
  // Corners (0,0) = 1, (1,0) = 0, (1,1) = 1, (0,1) = 0: centre 0.5. At level 0.4 the centre is
  // above, joined to the corners above: the contour cuts off the corners below, (1,0) and (0,1).
  const std::vector<std::vector<double>> v = {{1, 0}, {0, 1}};
  const auto cut = contour(x, y, v, 0.4);
  ASSERT_EQ(cut.size(), 2U);
  for (const ContourSegment& s : cut) {
    const double mx = 0.5 * (s.x0 + s.x1), my = 0.5 * (s.y0 + s.y1);
    EXPECT_TRUE((mx > 0.5 && my < 0.5) || (mx < 0.5 && my > 0.5)) << mx << " " << my;
  }
  // At 0.6 the centre is below: the corners above, (0,0) and (1,1), are cut off.
  for (const ContourSegment& s : contour(x, y, v, 0.6)) {
    const double mx = 0.5 * (s.x0 + s.x1), my = 0.5 * (s.y0 + s.y1);
    EXPECT_TRUE((mx < 0.5 && my < 0.5) || (mx > 0.5 && my > 0.5)) << mx << " " << my;
  }
  EXPECT_TRUE(contour(x, y, {{1, std::nan("")}, {0, 1}}, 0.5).empty());
}

// --- readers -------------------------------------------------------------------------------

TEST(FigureData, StandReportIsReadWithItsReasonsAndNullsAndExtraKeysIgnored) {
  const FigureData d = read_figure_data(kFixtures / "stand.json");
  const auto* s = std::get_if<StandFigureData>(&d);
  ASSERT_NE(s, nullptr);
  ASSERT_EQ(s->intervals.size(), 6U);
  EXPECT_EQ(s->mu, 0.6);
  EXPECT_TRUE(s->intervals[0].holds);
  EXPECT_EQ(s->intervals[1].reason, "slips: mu_star above mu");
  EXPECT_EQ(s->intervals[1].mu_star_max, 0.92);
  EXPECT_TRUE(std::isnan(s->intervals[2].mu_star_min));
  EXPECT_EQ(s->intervals[5].to, 0.4);
}

// A report's scenario and overrides are read in order; an older report without "set" (or with
// a null one) has none, one without "scenario" no scenario; a "set" that is not a list of texts is
// refused. "scenario_path" null is the built-in default, whatever "scenario" says; in an older
// report without "scenario_path", "scenario": "built-in default" is.
TEST(FigureData, StandReportsScenarioAndOverridesAreReadInOrder) {
  const std::string intervals = R"("intervals": [{"from": 0, "to": 0.4, "holds": true}])";
  const auto read = [&](const std::string& keys) {
    return std::get<StandFigureData>(read_figure_data("{" + keys + intervals + "}", "in.json"));
  };
  const auto s = read(R"("scenario": "a/b.yaml", "scenario_path": "/x/a/b.yaml", )"
                      R"("set": ["robot.mass=2", "robot.mass=1"], )");
  EXPECT_EQ(s.scenario, "a/b.yaml");
  EXPECT_EQ(s.scenario_path, fs::path("/x/a/b.yaml"));
  EXPECT_FALSE(s.builtin_default);
  EXPECT_EQ(s.set, (std::vector<std::string>{"robot.mass=2", "robot.mass=1"}));
  const auto older = read(R"("scenario": "a.yaml", )");
  EXPECT_EQ(older.scenario, "a.yaml");
  EXPECT_FALSE(older.scenario_path);
  EXPECT_FALSE(older.builtin_default);
  EXPECT_TRUE(older.set.empty());
  EXPECT_TRUE(read(R"("scenario": "a.yaml", "set": null, )").set.empty());
  // The built-in default: a null path, or an older report's name for it.
  const auto builtin = read(R"("scenario": "built-in default", "scenario_path": null, )");
  EXPECT_TRUE(builtin.builtin_default);
  EXPECT_FALSE(builtin.scenario_path);
  EXPECT_TRUE(read(R"("scenario": "built-in default", )").builtin_default);
  // A file of that name, recorded with its path, is a file.
  const auto named =
      read(R"("scenario": "built-in default", "scenario_path": "/x/built-in default", )");
  EXPECT_FALSE(named.builtin_default);
  EXPECT_EQ(named.scenario_path, fs::path("/x/built-in default"));
  const auto fixture = std::get<StandFigureData>(read_figure_data(kFixtures / "stand.json"));
  EXPECT_FALSE(fixture.scenario);
  EXPECT_FALSE(fixture.builtin_default);
  EXPECT_FALSE(recorded_stand_scenario(fixture, kFixtures / "stand.json"));
  for (const std::string bad : {R"("set": "robot.mass=2")", R"("set": [1])", R"("scenario": 3)",
                                R"("scenario_path": 3)", R"("scenario_path": ["a"])"}) {
    try {
      (void)read_figure_data("{" + bad + ", " + intervals + "}", "in.json");
      ADD_FAILURE() << "accepted: " << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("in.json"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(bad.substr(1, bad.find('"', 1) - 1)), std::string::npos)
          << e.what();
    }
  }
}

TEST(FigureData, PlanJsonAndCsvReadTheSame) {
  const FigureData j = read_figure_data(kFixtures / "plan.json");
  const FigureData c = read_figure_data(kFixtures / "plan.csv");
  const auto* pj = std::get_if<PlanFigureData>(&j);
  const auto* pc = std::get_if<PlanFigureData>(&c);
  ASSERT_NE(pj, nullptr);
  ASSERT_NE(pc, nullptr);
  EXPECT_EQ(pj->objective, "mu_star");
  ASSERT_EQ(pj->q.size(), 16U);
  EXPECT_EQ(pj->q, pc->q);
  EXPECT_EQ(pj->L1, pc->L1);
  EXPECT_EQ(pj->L2, pc->L2);
  EXPECT_EQ(pj->value, pc->value);
  EXPECT_EQ(pj->plateau, pc->plateau);
  EXPECT_EQ(pj->jump, pc->jump);
  EXPECT_EQ(std::count(pj->jump.begin(), pj->jump.end(), true), 1);
  EXPECT_EQ(std::count(pj->plateau.begin(), pj->plateau.end(), true), 4);
}

TEST(FigureData, BadFilesAreRefusedNamingTheFileAndWhatIsWrong) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"", "is empty"},
      {"a,b\n1,2\n", "not a sweep"},
      {"q,mu_star_A\n", "no rows"},
      {"q,mu_star_A\n0.1\n", "1 cells for the header's 2 columns"},
      {"q,mu_star_A\n0.1,x\n", "'x' is not a number"},
      {"q,L1,L2,jump\n0,0.1,0.1,maybe\n", "'maybe' is not true or false"},
      {"k,q,status,mu_star\n1,0,ok,0.1\n1,0.1,ok,0.1\n2,0,ok,0.1\n", "not a grid"},
  };
  for (const auto& [text, said] : cases) {
    try {
      (void)read_figure_data(text, "in.csv");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("in.csv"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(said), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW((void)read_figure_data("{}", "in.json"), InputError);
  EXPECT_THROW((void)read_figure_data("{\"intervals\": [{\"from\": 0}]}", "in.json"), InputError);
  EXPECT_THROW((void)read_figure_data("{\"plan\": [{\"q\": 0, \"leg_lengths\": [1]}]}", "in.json"),
               InputError);
  EXPECT_THROW((void)read_figure_data("[1", "in.json"), InputError);
  EXPECT_THROW((void)read_figure_data("x", "in.txt"), InputError);
  EXPECT_THROW((void)read_figure_data(std::string("\x93NUMPY\x01\x00", 8), "in.npy"), InputError);
}

// --- the SVG read back ---------------------------------------------------------------------

// One tag of the SVG, scanned by hand (std::regex recurses once per character it matches, and a
// long polyline's points overflow the stack under the sanitizers).
struct Tag {
  std::string name;
  std::map<std::string, std::string> attr;
  bool closing = false, self_closing = false;
  std::size_t end = 0;  // just past its '>'
};

bool name_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == ':' || c == '-';
}

// The tag starting at svg[at] == '<': nullopt unless every attribute is quoted and it ends in '>'.
std::optional<Tag> tag_at(const std::string& svg, std::size_t at) {
  Tag t;
  std::size_t i = at + 1;
  if (i < svg.size() && svg[i] == '/') t.closing = true, ++i;
  const std::size_t name0 = i;
  while (i < svg.size() && name_char(svg[i])) ++i;
  if (i == name0 || !std::isalpha(static_cast<unsigned char>(svg[name0]))) return std::nullopt;
  t.name = svg.substr(name0, i - name0);
  while (true) {
    const std::size_t space0 = i;
    while (i < svg.size() && std::isspace(static_cast<unsigned char>(svg[i]))) ++i;
    if (i >= svg.size()) return std::nullopt;
    if (svg[i] == '>') return t.end = i + 1, t;
    if (svg[i] == '/' && i + 1 < svg.size() && svg[i + 1] == '>')
      return t.self_closing = true, t.end = i + 2, t;
    if (i == space0 || t.closing) return std::nullopt;  // attributes follow white space
    const std::size_t key0 = i;
    while (i < svg.size() && name_char(svg[i])) ++i;
    if (i == key0 || i + 1 >= svg.size() || svg[i] != '=' || svg[i + 1] != '"') return std::nullopt;
    const std::size_t value0 = i + 2, quote = svg.find('"', value0);
    if (quote == std::string::npos) return std::nullopt;
    const std::string value = svg.substr(value0, quote - value0);
    if (value.find('<') != std::string::npos) return std::nullopt;
    t.attr[svg.substr(key0, i - key0)] = value;
    i = quote + 1;
  }
}

// Well-formed enough for any XML reader: one root, every element closed in order, every
// attribute quoted, no bare '<' or '&' in text.
void expect_well_formed(const std::string& svg) {
  std::vector<std::string> open;
  const std::size_t start = svg.find("<svg");
  ASSERT_NE(start, std::string::npos);
  std::size_t at = start;
  int roots = 0;
  for (std::size_t lt = svg.find('<', at); lt != std::string::npos; lt = svg.find('<', at)) {
    const std::string between = svg.substr(at, lt - at);
    for (std::size_t amp = between.find('&'); amp != std::string::npos;
         amp = between.find('&', amp + 1)) {
      const std::string entity = between.substr(amp, 6);
      EXPECT_TRUE(entity.rfind("&lt;", 0) == 0 || entity.rfind("&gt;", 0) == 0 ||
                  entity.rfind("&amp;", 0) == 0 || entity.rfind("&quot;", 0) == 0)
          << entity;
    }
    const std::optional<Tag> t = tag_at(svg, lt);
    ASSERT_TRUE(t) << "stray markup: " << svg.substr(lt, 80);
    at = t->end;
    if (t->closing) {
      ASSERT_FALSE(open.empty()) << "</" << t->name << "> closes nothing";
      EXPECT_EQ(open.back(), t->name);
      open.pop_back();
    } else if (!t->self_closing) {
      if (open.empty()) ++roots;
      open.push_back(t->name);
    }
  }
  EXPECT_TRUE(open.empty());
  EXPECT_EQ(roots, 1);
  EXPECT_EQ(svg.substr(at).find_first_not_of(" \n"), std::string::npos);
}

struct Mark {
  std::map<std::string, std::string> attr;
  std::string text;
  double num(const std::string& k) const { return std::stod(attr.at(k)); }
};

// The elements of class `role`, with their attributes and text (an element's text up to its
// closing tag, where nothing else comes first).
std::vector<Mark> marks(const std::string& svg, const std::string& role) {
  std::vector<Mark> out;
  for (std::size_t lt = svg.find('<'); lt != std::string::npos; lt = svg.find('<', lt + 1)) {
    const std::optional<Tag> t = tag_at(svg, lt);
    if (!t || t->closing) continue;
    const auto cls = t->attr.find("class");
    if (cls == t->attr.end() || cls->second != role) continue;
    Mark m;
    m.attr = t->attr;
    if (!t->self_closing) {
      const std::size_t next = svg.find('<', t->end);
      const std::optional<Tag> after = next == std::string::npos ? std::nullopt : tag_at(svg, next);
      if (after && after->closing && after->name == t->name)
        m.text = svg.substr(t->end, next - t->end);
    }
    out.push_back(m);
  }
  return out;
}

// The points of a polyline or polygon.
std::vector<std::pair<double, double>> points_of(const Mark& m) {
  std::vector<std::pair<double, double>> p;
  std::istringstream in(m.attr.at("points"));
  std::string xy;
  while (in >> xy) {
    const auto comma = xy.find(',');
    p.emplace_back(std::stod(xy.substr(0, comma)), std::stod(xy.substr(comma + 1)));
  }
  return p;
}

// The y axis of the first panel read from its tick marks and labels: data = a + b·(pt).
struct ReadAxis {
  double a = 0, b = 0;
  double at(double pt) const { return a + b * pt; }
};
// Through ticks `first` and `second` (the next by default): the further apart, the less the
// ticks' rounding in the file tilts the axis read back.
ReadAxis read_axis(const std::string& svg, const std::string& which, std::size_t first = 0,
                   std::size_t second = 0) {
  const auto ticks = marks(svg, "tick-" + which), labels = marks(svg, "tick-label-" + which);
  if (second <= first) second = first + 1;
  EXPECT_GT(ticks.size(), second);
  const auto pos = [&](std::size_t i) {
    const auto p = points_of(ticks[i]);
    return which == "y" ? p[0].second : p[0].first;
  };
  // Each tick's label, in the same order.
  const double p0 = pos(first), p1 = pos(second);
  const double v0 = std::stod(labels[first].text), v1 = std::stod(labels[second].text);
  ReadAxis r;
  r.b = (v1 - v0) / (p1 - p0);
  r.a = v0 - r.b * p0;
  return r;
}

FigureOptions options_with(std::optional<Model> model = std::nullopt, double width_mm = 89) {
  FigureOptions o;
  o.width_mm = width_mm;
  o.model = std::move(model);
  return o;
}

TEST(PaperFigure, StandBandsAndTheMuLineSitAtTheirDataCoordinates) {
  const FigureData d = read_figure_data(kFixtures / "stand.json");
  const std::string svg = paper_figure(d, options_with(), FigureFormat::svg);
  expect_well_formed(svg);
  EXPECT_NE(svg.find(R"(width="89.00mm")"), std::string::npos);
  ASSERT_EQ(marks(svg, "axis-label-x").size(), 1U);
  EXPECT_EQ(marks(svg, "axis-label-x")[0].text, "q (m)");
  EXPECT_EQ(marks(svg, "axis-label-y")[0].text, "μ*");
  const ReadAxis y = read_axis(svg, "y");
  const auto mu = marks(svg, "mu");
  ASSERT_EQ(mu.size(), 1U);
  EXPECT_NEAR(y.at(points_of(mu[0])[0].second), 0.6, kSvgPt * std::abs(y.b) * 2);
  // Three bands hold and three do not, at the intervals' q.
  const auto holds = marks(svg, "holds"), no = marks(svg, "does-not-hold");
  ASSERT_EQ(holds.size(), 3U);
  ASSERT_EQ(no.size(), 3U);
  const ReadAxis x = read_axis(svg, "x");
  EXPECT_NEAR(x.at(points_of(no[0])[0].first), 0.08, kSvgPt * std::abs(x.b) * 2);
  EXPECT_NEAR(x.at(points_of(no[0])[1].first), 0.13, kSvgPt * std::abs(x.b) * 2);
  // μ* ranges for the five intervals with a pose; the legend names every reason.
  EXPECT_EQ(marks(svg, "mu-star-range").size(), 5U);
  std::string legend;
  for (const Mark& m : marks(svg, "legend")) legend += m.text + "|";
  for (const char* r : {"slips: mu_star above mu", "no pose", "body contact"})
    EXPECT_NE(legend.find(r), std::string::npos) << legend;
}

// A real stand report drawn with its scenario: μ* itself, read back through the axes, is the
// analysis's μ* at the same q; the report's extremes bound it over each interval; and a scenario
// that is not the report's is refused.
TEST(PaperFigure, StandWithItsScenarioDrawsMuStarAsTheAnalysisGivesIt) {
  const fs::path sc = fs::path(FOOTING_SOURCE_DIR) / "examples/sinusoid.yaml";
  const Model model = compile(load_scenario(sc, {"robot.friction.static=0.2"}).model);
  const std::string report = to_json(stand(model, 0.0, 0.4, 101)).dump();
  const FigureData d = read_figure_data(report, "stand.json");
  const std::string svg = paper_figure(d, options_with(model), FigureFormat::svg);
  expect_well_formed(svg);
  EXPECT_TRUE(marks(svg, "mu-star-range").empty());
  const auto curves = marks(svg, "mu-star");
  ASSERT_EQ(curves.size(), 1U);  // a pose everywhere: one unbroken curve
  // One panel: its first and last ticks.
  const ReadAxis x = read_axis(svg, "x", 0, marks(svg, "tick-x").size() - 1),
                 y = read_axis(svg, "y", 0, marks(svg, "tick-y").size() - 1);
  const auto& bands = std::get<StandFigureData>(d).intervals;
  Workspace ws;
  int checked = 0;
  for (const auto& [px, py] : points_of(curves[0])) {
    const double q = x.at(px), drawn = y.at(py);
    const auto factor = [&](double at) {
      const Analysis a = analyze(model, ws, at, analysis_for_mu_star());
      EXPECT_TRUE(a.statics && a.statics->mu_star_factor) << at;
      return a.statics && a.statics->mu_star_factor ? *a.statics->mu_star_factor : 0.0;
    };
    // The q read back is off by up to the SVG's rounding; μ* moves with it by its slope.
    const double dq = kSvgPt * std::abs(x.b) * 2, k = factor(q);
    const auto [k_lo, k_hi] = std::minmax({k, factor(q - dq), factor(q + dq)});
    const double tol = kSvgPt * std::abs(y.b) * 2;
    EXPECT_GE(drawn, k_lo - tol) << q;
    EXPECT_LE(drawn, k_hi + tol) << q;
    for (const auto& b : bands)
      if (q > b.from + dq && q < b.to - dq) {
        EXPECT_GE(k, b.mu_star_min - 1e-12) << q;
        EXPECT_LE(k, b.mu_star_max + 1e-12) << q;
      }
    ++checked;
  }
  EXPECT_GT(checked, 400);
  // The legend names the reason in words.
  std::string legend;
  for (const Mark& m : marks(svg, "legend")) legend += m.text + "|";
  EXPECT_NE(legend.find("no: μ* above μ"), std::string::npos) << legend;
  // Another robot gives another answer somewhere: refused, naming --scenario.
  const Model other =
      compile(load_scenario(sc, {"robot.friction.static=0.2", "robot.spine_length=0.25"}).model);
  try {
    (void)paper_figure(d, options_with(other), FigureFormat::svg);
    ADD_FAILURE() << "a scenario that is not the report's was drawn";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--scenario"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not the scenario the report was made from"),
              std::string::npos)
        << e.what();
  }
}

// Every example's own stand report drawn with its own scenario, at two friction coefficients, is
// accepted; on the cylinders the μ* curve breaks over each interval without a pose. With a
// coefficient per foot the curve is the factor k, drawn against k = 1, and a scenario with one
// coefficient is refused.
TEST(PaperFigure, EveryStandReportIsDrawnWithItsOwnScenario) {
  for (const auto& entry : fs::directory_iterator(fs::path(FOOTING_SOURCE_DIR) / "examples")) {
    if (entry.path().extension() != ".yaml") continue;
    for (const char* mu : {"0.1", "0.3"}) {
      const std::vector<std::string> sets = {"robot.friction.kinetic=0.05",
                                             std::string("robot.friction.static=") + mu};
      const Model model = compile(load_scenario(entry.path(), sets).model);
      // Sparse seeds too: a report that missed what lies between them is still its scenario's.
      for (const long seeds : {3L, 11L}) {
        const FigureData sparse =
            read_figure_data(to_json(stand(model, 0.0, 0.4, seeds)).dump(), "stand.json");
        EXPECT_NO_THROW((void)paper_figure(sparse, options_with(model), FigureFormat::svg))
            << entry.path() << " at " << mu << ", " << seeds << " seeds";
      }
      const std::string report = to_json(stand(model, 0.0, 0.4, 101)).dump();
      const FigureData d = read_figure_data(report, "stand.json");
      std::string svg;
      EXPECT_NO_THROW(svg = paper_figure(d, options_with(model), FigureFormat::svg))
          << entry.path() << " at " << mu;
      if (entry.path().filename() == "cylinders_case1.yaml") {
        int gaps = 0;
        for (const auto& b : std::get<StandFigureData>(d).intervals) gaps += b.reason == "no_pose";
        ASSERT_GT(gaps, 0);
        EXPECT_EQ(marks(svg, "mu-star").size(), static_cast<std::size_t>(gaps + 1));
      }
    }
  }
  const fs::path sc = fs::path(FOOTING_SOURCE_DIR) / "examples/sinusoid.yaml";
  const Model per_foot = compile(load_scenario(sc, {"robot.friction.static=[0.2,0.3]"}).model);
  const FigureData d =
      read_figure_data(to_json(stand(per_foot, 0.0, 0.4, 101)).dump(), "stand.json");
  const std::string svg = paper_figure(d, options_with(per_foot), FigureFormat::svg);
  EXPECT_EQ(marks(svg, "axis-label-y")[0].text, "μ* (factor k)");
  const ReadAxis y = read_axis(svg, "y", 0, marks(svg, "tick-y").size() - 1);
  ASSERT_EQ(marks(svg, "mu").size(), 1U);
  EXPECT_NEAR(y.at(points_of(marks(svg, "mu")[0])[0].second), 1.0, kSvgPt * std::abs(y.b) * 2);
  const Model uniform = compile(load_scenario(sc, {}).model);
  EXPECT_THROW((void)paper_figure(d, options_with(uniform), FigureFormat::svg), InputError);
}

// The same file with a larger amplitude gives the report's answer at the middle of each interval
// (a pose that holds or does not alike), so that only μ* itself tells the two apart: a seed's μ*
// outside its interval's extremes refuses it. So does a report whose extremes were narrowed,
// while the report's own scenario is drawn.
TEST(PaperFigure, StandScenarioWhoseMuStarLeavesTheReportsExtremesIsRefused) {
  const fs::path sc = fs::path(FOOTING_SOURCE_DIR) / "examples/sinusoid.yaml";
  const Model model = compile(load_scenario(sc).model);
  const Model larger = compile(load_scenario(sc, {"terrain.amplitude=0.03"}).model);
  ASSERT_NE(model.robot.mu_static(kFootA), 0.0);
  StandFigureData d = std::get<StandFigureData>(
      read_figure_data(to_json(stand(model, 0.0, 0.4, 41)).dump(), "stand.json"));
  ASSERT_TRUE(d.mu);
  Workspace ws;
  for (const StandBand& b : d.intervals) {
    const Analysis a = analyze(larger, ws, 0.5 * (b.from + b.to), analysis_for_mu_star());
    ASSERT_EQ(a.pose.status == PoseStatus::ok, b.reason != "no_pose");
    if (a.statics && a.statics->mu_star_factor) {
      ASSERT_EQ(*a.statics->mu_star_factor <= *d.mu, b.holds);
    }
  }
  const auto refused = [&](const StandFigureData& report, const Model& m) {
    try {
      (void)paper_figure(report, options_with(m), FigureFormat::svg);
      return std::string();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
  };
  const std::string why = refused(d, larger);
  EXPECT_EQ(why.rfind("--scenario: at q = ", 0), 0U) << why;
  EXPECT_NE(why.find("it gives μ* = "), std::string::npos) << why;
  EXPECT_NE(why.find("not the scenario the report was made from"), std::string::npos) << why;
  EXPECT_EQ(refused(d, model), "");
  // The widest interval with a range said to reach only halfway: the samples over it pass that.
  StandBand& widest = *std::max_element(
      d.intervals.begin(), d.intervals.end(),
      [](const StandBand& a, const StandBand& b) { return a.to - a.from < b.to - b.from; });
  ASSERT_GT(widest.mu_star_max - widest.mu_star_min, 0.01);
  widest.mu_star_max = 0.5 * (widest.mu_star_min + widest.mu_star_max);
  EXPECT_NE(refused(d, model).find("not the scenario the report was made from"), std::string::npos);
}

// A curve given with the model is drawn as it is, not sampled and checked again: the recorded
// scenario's own curve draws what paper_figure samples itself, and a curve given otherwise is what
// is drawn.
TEST(PaperFigure, AStandCurveGivenWithItsModelIsDrawnAsItIs) {
  const fs::path sc = fs::path(FOOTING_SOURCE_DIR) / "examples/sinusoid.yaml";
  const std::vector<std::string> sets = {"robot.friction.static=0.2"};
  const Model model = compile(load_scenario(sc, sets).model);
  nlohmann::ordered_json doc = {
      {"scenario", "sinusoid.yaml"}, {"scenario_path", sc.string()}, {"set", sets}};
  doc.update(to_json(stand(model, 0.0, 0.4, 101)));
  const StandFigureData d = std::get<StandFigureData>(read_figure_data(doc.dump(), "stand.json"));
  const std::optional<StandScenario> own = recorded_stand_scenario(d, "stand.json");
  ASSERT_TRUE(own);
  FigureOptions given = options_with(own->model);
  given.stand_curve = own->curve;
  const std::string sampled = paper_figure(d, options_with(model), FigureFormat::svg);
  EXPECT_EQ(paper_figure(d, given, FigureFormat::svg), sampled);
  for (double& k : given.stand_curve->k) k *= 0.5;
  const std::string halved = paper_figure(d, given, FigureFormat::svg);
  ASSERT_EQ(marks(halved, "mu-star").size(), 1U);
  const ReadAxis y = read_axis(sampled, "y", 0, marks(sampled, "tick-y").size() - 1),
                 y_halved = read_axis(halved, "y", 0, marks(halved, "tick-y").size() - 1);
  const auto drawn = points_of(marks(sampled, "mu-star")[0]),
             drawn_halved = points_of(marks(halved, "mu-star")[0]);
  ASSERT_EQ(drawn.size(), drawn_halved.size());
  for (std::size_t i = 0; i < drawn.size(); ++i)
    EXPECT_NEAR(y_halved.at(drawn_halved[i].second), 0.5 * y.at(drawn[i].second),
                kSvgPt * (std::abs(y.b) + std::abs(y_halved.b)) * 2);
}

// The built-in default is rebuilt with the report's overrides, which decide: the slope at 10°
// holds at μ = 0.3 everywhere, the default one at 20° nowhere (tan 20° ≈ 0.36). A report names it
// by a null "scenario_path"; an older one, without that key, by "scenario" alone.
TEST(PaperFigure, StandReportOnTheBuiltInDefaultIsDrawnWithItsOwnOverrides) {
  const std::vector<std::string> sets = {"robot.friction.static=0.3", "terrain.angle_deg=10"};
  const Model model = compile(load_scenario(std::nullopt, sets).model);
  const nlohmann::ordered_json report = to_json(stand(model, 0.0, 0.4, 21));
  for (const bool older : {false, true}) {
    SCOPED_TRACE(older ? "without scenario_path" : "with scenario_path null");
    nlohmann::ordered_json doc = {{"scenario", "built-in default"}, {"set", sets}};
    if (!older) doc["scenario_path"] = nullptr;
    doc.update(report);
    StandFigureData d = std::get<StandFigureData>(read_figure_data(doc.dump(), "stand.json"));
    ASSERT_EQ(d.intervals.size(), 1U);
    ASSERT_TRUE(d.intervals[0].holds);
    const std::optional<StandScenario> own = recorded_stand_scenario(d, "stand.json");
    ASSERT_TRUE(own);
    EXPECT_EQ(paper_figure(d, options_with(own->model), FigureFormat::svg),
              paper_figure(d, options_with(model), FigureFormat::svg));
    d.set.pop_back();
    try {
      (void)recorded_stand_scenario(d, "stand.json");
      ADD_FAILURE() << "the default slope was taken for the 10° one";
    } catch (const InputError& e) {
      EXPECT_EQ(e.source(), "stand.json");
      EXPECT_NE(std::string(e.what()).find("built-in default with the report's 1 --set"),
                std::string::npos)
          << e.what();
      EXPECT_NE(std::string(e.what()).find("not the scenario the report was made from"),
                std::string::npos)
          << e.what();
    }
  }
}

TEST(PaperFigure, PlanHasBothLegsTheObjectiveAndItsJumpMarked) {
  const FigureData d = read_figure_data(kFixtures / "plan.json");
  const std::string svg = paper_figure(d, options_with(), FigureFormat::svg);
  expect_well_formed(svg);
  // Each leg broken at the one jump: two pieces each.
  EXPECT_EQ(marks(svg, "L1").size(), 2U);
  EXPECT_EQ(marks(svg, "L2").size(), 2U);
  EXPECT_EQ(marks(svg, "value").size(), 2U);
  const auto jumps = marks(svg, "jump");
  ASSERT_EQ(jumps.size(), 2U);  // across both panels
  const ReadAxis x = read_axis(svg, "x");
  EXPECT_NEAR(x.at(points_of(jumps[0])[0].first), 0.16, kSvgPt * std::abs(x.b) * 2);
  // L1's first piece at 0.1 m read through the legs panel's ticks.
  const ReadAxis y = read_axis(svg, "y");
  for (const auto& p : points_of(marks(svg, "L1")[0]))
    EXPECT_NEAR(y.at(p.second), 0.1, kSvgPt * std::abs(y.b) * 2);
  EXPECT_EQ(marks(svg, "axis-label-y")[0].text, "leg length (m)");
  EXPECT_EQ(marks(svg, "axis-label-y")[1].text, "μ*");
}

TEST(PaperFigure, MapContourOfAnAnalyticFieldReadsBackOnItsLine) {
  // μ* = 0.2 + 2q + value on a grid: the contour at μ = 0.5 is the line 2q + value = 0.3.
  MapFigureData m;
  m.key = "robot.leg_lengths[1]";
  m.q = linspace(0, 0.1, 11);
  m.values = linspace(0.08, 0.2, 7);
  m.mu_star = field(m.q, m.values, [](double q, double v) { return 0.2 + 2 * q + v; });
  FigureOptions o;
  o.mu = 0.5;
  const std::string svg = paper_figure(m, o, FigureFormat::svg);
  expect_well_formed(svg);
  EXPECT_EQ(marks(svg, "axis-label-y")[0].text, "robot.leg_lengths[1] (m)");
  EXPECT_EQ(marks(svg, "axis-label-x")[0].text, "q (m)");
  EXPECT_EQ(marks(svg, "colour-bar-label")[0].text, "μ*");
  EXPECT_EQ(marks(svg, "cell").size(), 77U);
  const ReadAxis x = read_axis(svg, "x"), y = read_axis(svg, "y");
  const auto contour_marks = marks(svg, "contour");
  ASSERT_FALSE(contour_marks.empty());
  for (const Mark& c : contour_marks)
    for (const auto& p : points_of(c))
      EXPECT_NEAR(2 * x.at(p.first) + y.at(p.second), 0.3,
                  kSvgPt * 2 * (2 * std::abs(x.b) + std::abs(y.b)));
}

TEST(PaperFigure, PdfIsOnePageOfTheAskedWidth) {
  const FigureData d = read_figure_data(kFixtures / "stand.json");
  for (double width : {89.0, 183.0}) {
    const std::string pdf = paper_figure(d, options_with(std::nullopt, width), FigureFormat::pdf);
    ASSERT_EQ(pdf.rfind("%PDF-", 0), 0U);
    EXPECT_NE(pdf.find("%%EOF", pdf.size() - 16), std::string::npos);
    std::smatch m;
    ASSERT_TRUE(
        std::regex_search(pdf, m, std::regex(R"(/MediaBox \[ *0 +0 +([\d.]+) +([\d.]+) *\])")));
    EXPECT_NEAR(std::stod(m[1]), width / kMmPerPt, 0.01);
    EXPECT_EQ(std::count(pdf.begin(), pdf.end(), '\n') > 0, true);
    EXPECT_EQ(std::regex_search(pdf, std::regex("/Type /Page[^s]")), true);
    // Same height as the SVG of the same figure.
    const std::string svg = paper_figure(d, options_with(std::nullopt, width), FigureFormat::svg);
    std::smatch h;
    ASSERT_TRUE(std::regex_search(svg, h, std::regex(R"(height="([\d.]+)mm")")));
    EXPECT_NEAR(std::stod(m[2]) * kMmPerPt, std::stod(h[1]), 0.01);
  }
  EXPECT_THROW((void)paper_figure(d, options_with(std::nullopt, 10), FigureFormat::pdf),
               std::invalid_argument);
}

TEST(PaperFigure, SweepShadesWhereItHoldsAndDrawsBothFeetWhereTheyDiffer) {
  // Hand-written rows: q 0 to 0.4, μ* per foot differing on rows 2 and 3, no pose on row 4,
  // holding on rows 0 to 2.
  const std::string csv =
      "q,status,vertical_mu_required,mu_star_A,mu_star_B,feasible,extra\n"
      "0,ok,0.3,0.2,0.2,true,x\n0.1,ok,0.35,0.25,0.25,true,x\n0.2,ok,0.4,0.3,0.45,true,x\n"
      "0.3,ok,0.5,0.4,0.6,false,x\n0.4,no_pose,,,,false,x\n";
  const FigureData d = read_figure_data(csv, "sweep.csv");
  const std::string svg = paper_figure(d, options_with(), FigureFormat::svg);
  expect_well_formed(svg);
  // No scenario: no μ line and no terrain panel (one x axis label, one panel's y label).
  EXPECT_TRUE(marks(svg, "mu").empty());
  EXPECT_TRUE(marks(svg, "terrain").empty());
  EXPECT_EQ(marks(svg, "axis-label-y").size(), 1U);
  EXPECT_EQ(marks(svg, "mu-star").size(), 1U);
  EXPECT_EQ(marks(svg, "mu-star-B").size(), 1U);
  // One band where it holds, rows 0 to 2: from q = 0 to halfway to row 3; the no-pose band from
  // halfway before row 4 to its q.
  const ReadAxis x = read_axis(svg, "x");
  const auto holds = marks(svg, "holds"), none = marks(svg, "no-pose");
  ASSERT_EQ(holds.size(), 1U);
  ASSERT_EQ(none.size(), 1U);
  const double tol = kSvgPt * std::abs(x.b) * 2;
  EXPECT_NEAR(x.at(points_of(holds[0])[0].first), 0, tol);
  EXPECT_NEAR(x.at(points_of(holds[0])[1].first), 0.25, tol);
  EXPECT_NEAR(x.at(points_of(none[0])[0].first), 0.35, tol);
  EXPECT_NEAR(x.at(points_of(none[0])[1].first), 0.4, tol);
  // With --mu the line is drawn, at that μ.
  FigureOptions o;
  o.mu = 0.42;
  const std::string with_mu = paper_figure(d, o, FigureFormat::svg);
  const ReadAxis y = read_axis(with_mu, "y");
  ASSERT_EQ(marks(with_mu, "mu").size(), 1U);
  EXPECT_NEAR(y.at(points_of(marks(with_mu, "mu")[0])[0].second), 0.42, kSvgPt * std::abs(y.b) * 2);
}

// --- the command line ----------------------------------------------------------------------

bool have(const std::string& tool) {
  return run_shell("command -v " + tool + " >/dev/null").code == 0;
}

// The PNG's size from its IHDR chunk.
std::pair<int, int> png_size(const fs::path& p) {
  const std::string b = slurp(p);
  if (b.size() < 24 || b.compare(1, 3, "PNG") != 0) return {0, 0};
  const auto be = [&](std::size_t at) {
    return (static_cast<unsigned char>(b[at]) << 24) |
           (static_cast<unsigned char>(b[at + 1]) << 16) |
           (static_cast<unsigned char>(b[at + 2]) << 8) | static_cast<unsigned char>(b[at + 3]);
  };
  return {be(16), be(20)};
}

TEST(PlotCommand, DrawsRealSweepsAndMapsAsSvgAndPdf) {
  const fs::path dir = work_dir();
  const std::string sc = std::string(FOOTING_SOURCE_DIR) + "/examples/sinusoid.yaml";
  const std::string low_mu = " --set robot.friction.static=0.3 --set robot.friction.kinetic=0.2";
  const auto ok = [](const std::string& cmd) {
    const auto r = run_shell(cmd);
    EXPECT_EQ(r.code, 0) << cmd << "\n" << r.err;
  };
  ok(kFooting + " sweep " + sc + " --q 0:0.4:201 --out " + (dir / "sweep.csv").string() +
     " --quiet");
  ok(kFooting + " sweep " + sc + " --q 0:0.4:201 --out " + (dir / "sweep.npy").string() +
     " --quiet");
  ok(kFooting + " map " + sc + low_mu +
     " --q 0:0.4:21 --vary terrain.amplitude=0.005:0.04:8 --out " + (dir / "map.csv").string() +
     " --quiet");
  const std::vector<std::pair<std::string, std::string>> figures = {
      {"sweep.csv", " --scenario " + sc},        {"sweep.npy", " --scenario " + sc},
      {"map.csv", " --scenario " + sc + low_mu}, {(kFixtures / "stand.json").string(), ""},
      {(kFixtures / "plan.json").string(), ""},  {(kFixtures / "plan.csv").string(), ""}};
  for (const auto& [input, extra] : figures) {
    const fs::path in = input.find('/') == std::string::npos ? dir / input : fs::path(input);
    const std::string stem = in.stem().string() + "_" + in.extension().string().substr(1);
    ok(kFooting + " plot " + in.string() + extra + " --out " + (dir / (stem + ".svg")).string());
    ok(kFooting + " plot " + in.string() + extra + " --width 120 --out " +
       (dir / (stem + ".pdf")).string());
    const std::string svg = slurp(dir / (stem + ".svg"));
    expect_well_formed(svg);
    EXPECT_NE(svg.find(">q (m)</text>"), std::string::npos) << stem;
    const std::string pdf = slurp(dir / (stem + ".pdf"));
    EXPECT_EQ(pdf.rfind("%PDF-", 0), 0U) << stem;
    if (have("pdfinfo")) {
      const auto info = run_shell("pdfinfo " + (dir / (stem + ".pdf")).string());
      std::smatch m;
      ASSERT_TRUE(
          std::regex_search(info.out, m, std::regex(R"(Page size:\s+([\d.]+) x ([\d.]+) pts)")))
          << info.out;
      EXPECT_NEAR(std::stod(m[1]), 120 / kMmPerPt, 0.01);
      EXPECT_TRUE(std::regex_search(info.out, std::regex(R"(Pages:\s+1\n)"))) << info.out;
    }
    if (have("pdftoppm")) {
      // Rendered at 150 dpi for a person to look at: 120 mm is 708.66 px.
      const fs::path png = dir / stem;
      ok("pdftoppm -png -r 150 -singlefile " + (dir / (stem + ".pdf")).string() + " " +
         png.string());
      EXPECT_NEAR(png_size(png.string() + ".png").first, 120 / 25.4 * 150, 1.0);
    }
  }
  // The sweep's μ line at the scenario's μ = 0.6, read through the figure's own ticks; the
  // terrain panel beneath it.
  const std::string sweep = slurp(dir / "sweep_csv.svg");
  const ReadAxis y = read_axis(sweep, "y");
  ASSERT_EQ(marks(sweep, "mu").size(), 1U);
  EXPECT_NEAR(y.at(points_of(marks(sweep, "mu")[0])[0].second), 0.6, kSvgPt * std::abs(y.b) * 2);
  EXPECT_EQ(marks(sweep, "terrain").size(), 1U);
  EXPECT_EQ(slurp(dir / "sweep_csv.svg"), slurp(dir / "sweep_npy.svg"));
  // The map of a μ that some of its points exceed has a contour.
  EXPECT_FALSE(marks(slurp(dir / "map_csv.svg"), "contour").empty());
}

// `footing ARGS` run from `dir`.
test::Outcome footing_in(const fs::path& dir, const std::string& args) {
  return run_shell("cd '" + dir.string() + "' && " + kFooting + " " + args);
}

// `footing plot REPORT` without --scenario draws the range bars (one an interval with μ*) and
// says why on one line, naming the report, ending with what to do; exit 0.
void expect_drawn_with_bars(const fs::path& report, const std::string& why) {
  SCOPED_TRACE(report.filename().string());
  const fs::path out = fs::path(report).replace_extension(".svg");
  fs::remove(out);
  const auto r =
      run_shell(kFooting + " plot '" + report.string() + "' --out '" + out.string() + "'");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err.rfind("footing: warning: " + report.string() + ": scenario: ", 0), 0U) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(why), std::string::npos) << r.err;
  const std::string hint = "; drawn with μ*'s range over each interval; give --scenario FILE\n";
  EXPECT_TRUE(r.err.size() > hint.size() &&
              r.err.compare(r.err.size() - hint.size(), hint.size(), hint) == 0)
      << r.err;
  const std::string fig = slurp(out);
  expect_well_formed(fig);
  EXPECT_TRUE(marks(fig, "mu-star").empty());
  std::size_t with_mu_star = 0;
  const nlohmann::json doc = nlohmann::json::parse(slurp(report));
  for (const auto& i : doc["intervals"]) with_mu_star += !i["mu_star_min"].is_null();
  EXPECT_EQ(marks(fig, "mu-star-range").size(), with_mu_star);
}

// A new folder under work_dir() with examples/sinusoid.yaml copied into it as `copy`.
fs::path folder_with_sinusoid(const std::string& name, const fs::path& copy) {
  const fs::path dir = work_dir() / name;
  fs::remove_all(dir);
  fs::create_directories((dir / copy).parent_path());
  fs::copy_file(fs::path(FOOTING_SOURCE_DIR) / "examples/sinusoid.yaml", dir / copy);
  return dir;
}

// The longer spine changes μ* everywhere: the scenario without it is not the report's.
const std::string kSpineSets = " --set robot.friction.static=0.2 --set robot.spine_length=0.32";

// A stand report drawn without --scenario: from the scenario and overrides it records (its file
// found by its path from the test's folder and the report's own alike) μ* is the curve that
// --scenario and the same --set draw. Overrides that no longer match it, an older report's missing
// ones that do, and a scenario that is gone: each still gives a figure, the first and last with the
// range bars and a one-line warning naming the report and why.
TEST(PlotCommand, StandReportIsDrawnWithTheScenarioItRecords) {
  const fs::path dir = folder_with_sinusoid("own", "sinusoid.yaml");
  const fs::path sc = fs::path(FOOTING_SOURCE_DIR) / "examples/sinusoid.yaml";
  const std::string sets = kSpineSets;
  const auto in_dir = [&](const std::string& args) { return footing_in(dir, args); };
  const auto plot = [&](const std::string& args) { return run_shell(kFooting + " plot " + args); };
  ASSERT_EQ(in_dir("stand sinusoid.yaml --q 0:0.4:101" + sets + " --out own.json").code, 0);
  ASSERT_EQ(in_dir("stand sinusoid.yaml --q 0:0.4:101 --out plain.json").code, 0);
  const nlohmann::json own = nlohmann::json::parse(slurp(dir / "own.json"));
  const FigureData data = read_figure_data(dir / "own.json");
  const auto& recorded = std::get<StandFigureData>(data);
  EXPECT_EQ(recorded.scenario, "sinusoid.yaml");
  EXPECT_EQ(recorded.set,
            (std::vector<std::string>{"robot.friction.static=0.2", "robot.spine_length=0.32"}));
  ASSERT_GT(own["intervals"].size(), 1U);

  // From the test's folder the file is found by its path; from the report's own, there too.
  const auto beside = plot((dir / "own.json").string() + " --out " + (dir / "own.svg").string());
  ASSERT_EQ(beside.code, 0) << beside.err;
  EXPECT_EQ(beside.err, "");
  const auto here = in_dir("plot own.json --out here.svg");
  ASSERT_EQ(here.code, 0) << here.err;
  EXPECT_EQ(here.err, "");
  const auto told = plot((dir / "own.json").string() + " --scenario " + sc.string() + sets +
                         " --out " + (dir / "told.svg").string());
  ASSERT_EQ(told.code, 0) << told.err;
  const std::string svg = slurp(dir / "own.svg"), told_svg = slurp(dir / "told.svg");
  expect_well_formed(svg);
  const auto curve = marks(svg, "mu-star"), told_curve = marks(told_svg, "mu-star");
  ASSERT_EQ(curve.size(), 1U);
  ASSERT_EQ(told_curve.size(), 1U);
  EXPECT_GT(points_of(curve[0]).size(), 700U);
  EXPECT_EQ(points_of(curve[0]), points_of(told_curve[0]));
  EXPECT_TRUE(marks(svg, "mu-star-range").empty());
  EXPECT_EQ(svg, told_svg);
  EXPECT_EQ(svg, slurp(dir / "here.svg"));
  // --scenario told without the spine is refused, as before: exit 2, no figure.
  const auto refused =
      plot((dir / "own.json").string() + " --scenario " + sc.string() +
           " --set robot.friction.static=0.2 --out " + (dir / "refused.svg").string());
  EXPECT_EQ(refused.code, 2);
  EXPECT_NE(refused.err.find("--scenario"), std::string::npos) << refused.err;
  EXPECT_FALSE(fs::exists(dir / "refused.svg"));

  nlohmann::json edited = own;
  edited["set"][1] = "robot.spine_length=0.25";
  std::ofstream(dir / "edited.json") << edited.dump(1);
  expect_drawn_with_bars(dir / "edited.json", "not the scenario the report was made from");
  // An older report has no "set": the scenario as the file gives it.
  nlohmann::json older = nlohmann::json::parse(slurp(dir / "plain.json"));
  ASSERT_EQ(older["set"], nlohmann::json::array());
  older.erase("set");
  std::ofstream(dir / "older.json") << older.dump(1);
  const auto old = plot((dir / "older.json").string() + " --out " + (dir / "older.svg").string());
  EXPECT_EQ(old.code, 0) << old.err;
  EXPECT_EQ(old.err, "");
  EXPECT_EQ(marks(slurp(dir / "older.svg"), "mu-star").size(), 1U);
  // Gone: found neither by its path nor from here nor beside the report.
  fs::remove(dir / "sinusoid.yaml");
  expect_drawn_with_bars(dir / "own.json",
                         "sinusoid.yaml is found neither at " + (dir / "sinusoid.yaml").string());
}

// The file is found wherever plot runs: by the absolute path the report records (from inside
// the report's own folder, where the name stand was given leads nowhere), and, where the report
// and its scenario moved together, by the file's name beside the report. A "set" of null is none.
// A report that names no file, or a folder, is drawn with the bars and says so.
TEST(PlotCommand, StandReportFindsItsScenarioFromAnyFolder) {
  const fs::path dir = folder_with_sinusoid("anywhere", "sub/s.yaml");
  fs::create_directories(dir / "out");
  fs::create_directories(dir / "moved");
  const auto ran =
      footing_in(dir, "stand sub/s.yaml --q 0:0.4:101" + kSpineSets + " --out out/stand.json");
  ASSERT_EQ(ran.code, 0) << ran.err;
  const nlohmann::json doc = nlohmann::json::parse(slurp(dir / "out/stand.json"));
  EXPECT_EQ(doc["scenario"], "sub/s.yaml");
  ASSERT_TRUE(doc["scenario_path"].is_string());
  EXPECT_TRUE(fs::path(doc["scenario_path"].get<std::string>()).is_absolute());
  EXPECT_TRUE(fs::equivalent(doc["scenario_path"].get<std::string>(), dir / "sub/s.yaml"));
  const auto told =
      footing_in(dir, "plot out/stand.json --scenario sub/s.yaml" + kSpineSets + " --out told.svg");
  ASSERT_EQ(told.code, 0) << told.err;
  const std::string told_svg = slurp(dir / "told.svg");
  ASSERT_EQ(marks(told_svg, "mu-star").size(), 1U);

  const auto inside = footing_in(dir / "out", "plot stand.json --out inside.svg");
  EXPECT_EQ(inside.code, 0) << inside.err;
  EXPECT_EQ(inside.err, "");
  EXPECT_EQ(slurp(dir / "out/inside.svg"), told_svg);

  fs::copy_file(dir / "out/stand.json", dir / "moved/stand.json");
  fs::copy_file(dir / "sub/s.yaml", dir / "moved/s.yaml");
  fs::remove(dir / "sub/s.yaml");
  const auto moved = footing_in(dir, "plot moved/stand.json --out moved.svg");
  EXPECT_EQ(moved.code, 0) << moved.err;
  EXPECT_EQ(moved.err, "");
  EXPECT_EQ(slurp(dir / "moved.svg"), told_svg);

  ASSERT_EQ(footing_in(dir / "moved", "stand s.yaml --q 0:0.4:41 --out plain.json").code, 0);
  nlohmann::json plain = nlohmann::json::parse(slurp(dir / "moved/plain.json"));
  plain["set"] = nullptr;
  std::ofstream(dir / "null_set.json") << plain.dump(1);
  const auto null_set = footing_in(dir, "plot null_set.json --out null_set.svg");
  EXPECT_EQ(null_set.code, 0) << null_set.err;
  EXPECT_EQ(null_set.err, "");
  EXPECT_EQ(marks(slurp(dir / "null_set.svg"), "mu-star").size(), 1U);

  nlohmann::json unnamed = plain;
  unnamed["scenario"] = "";
  unnamed.erase("scenario_path");
  std::ofstream(dir / "unnamed.json") << unnamed.dump(1);
  expect_drawn_with_bars(dir / "unnamed.json", "is empty: it names no scenario file");
  nlohmann::json folder = plain;
  folder["scenario"] = (dir / "sub").string();
  folder["scenario_path"] = (dir / "sub").string();
  std::ofstream(dir / "folder.json") << folder.dump(1);
  expect_drawn_with_bars(dir / "folder.json",
                         (dir / "sub").string() + " is a directory, not a file");
}

// --set alone on a stand report is applied after the overrides it records, to the scenario it
// records: one that keeps μ* (the kinetic coefficient) draws what --scenario with every --set
// draws; one that changes it is refused like --scenario (exit 2, no figure), as is a scenario that
// cannot be found.
TEST(PlotCommand, SetOnAStandReportIsAppliedOverTheScenarioItRecords) {
  const fs::path dir = folder_with_sinusoid("over", "sinusoid.yaml");
  ASSERT_EQ(
      footing_in(dir, "stand sinusoid.yaml --q 0:0.4:101" + kSpineSets + " --out own.json").code,
      0);
  const std::string kinetic = " --set robot.friction.kinetic=0.05";
  const auto told = footing_in(
      dir, "plot own.json --scenario sinusoid.yaml" + kSpineSets + kinetic + " --out told.svg");
  ASSERT_EQ(told.code, 0) << told.err;
  const auto over = footing_in(dir, "plot own.json" + kinetic + " --out over.svg");
  EXPECT_EQ(over.code, 0) << over.err;
  EXPECT_EQ(over.err, "");
  EXPECT_EQ(slurp(dir / "over.svg"), slurp(dir / "told.svg"));
  const auto refused = [&](const std::string& sets, const std::string& why) {
    SCOPED_TRACE(sets);
    const auto r = footing_in(dir, "plot own.json" + sets + " --out refused.svg");
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_EQ(r.err.rfind("footing: own.json: scenario: ", 0), 0U) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(why), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "refused.svg"));
  };
  refused(" --set robot.spine_length=0.25", "with the report's 2 --set and 1 --set given: at q = ");
  refused(" --set robot.spine_length=0.25", "not the scenario the report was made from");
  fs::remove(dir / "sinusoid.yaml");
  refused(kinetic, "sinusoid.yaml is not found at " + (dir / "sinusoid.yaml").string());
}

// A scenario file named "built-in default" is a file: the report records its path, and plot
// draws from it, not from the built-in default.
TEST(PlotCommand, AScenarioFileNamedLikeTheBuiltInDefaultIsAFile) {
  const fs::path dir = folder_with_sinusoid("named", "built-in default");
  ASSERT_EQ(
      footing_in(dir, "stand 'built-in default' --q 0:0.4:41" + kSpineSets + " --out stand.json")
          .code,
      0);
  const nlohmann::json doc = nlohmann::json::parse(slurp(dir / "stand.json"));
  EXPECT_EQ(doc["scenario"], "built-in default");
  EXPECT_TRUE(fs::equivalent(doc["scenario_path"].get<std::string>(), dir / "built-in default"));
  const auto own = run_shell(kFooting + " plot " + (dir / "stand.json").string() + " --out " +
                             (dir / "own.svg").string());
  EXPECT_EQ(own.code, 0) << own.err;
  EXPECT_EQ(own.err, "");
  const auto told = footing_in(
      dir, "plot stand.json --scenario 'built-in default'" + kSpineSets + " --out told.svg");
  ASSERT_EQ(told.code, 0) << told.err;
  EXPECT_EQ(slurp(dir / "own.svg"), slurp(dir / "told.svg"));
  EXPECT_EQ(marks(slurp(dir / "own.svg"), "mu-star").size(), 1U);
}

TEST(PlotCommand, BadInputIsOneLineExitTwoAndNoFile) {
  const fs::path dir = work_dir() / "bad";
  fs::create_directories(dir);
  std::ofstream(dir / "empty.csv").close();
  std::ofstream(dir / "other.csv") << "a,b\n1,2\n";
  std::ofstream(dir / "sweep.csv") << "q,mu_star_A\n0.1,0.2\n";
  const fs::path out = dir / "fig.svg";
  const std::vector<std::string> cases = {
      (dir / "empty.csv").string(),
      (dir / "other.csv").string(),
      (dir / "missing.csv").string(),
      (kFixtures / "README.md").string(),
      (dir / "sweep.csv").string() + " --width 5",
      (dir / "sweep.csv").string() + " --scenario " + (dir / "nope.yaml").string(),
      (dir / "sweep.csv").string() + " --mu -1",
  };
  for (const std::string& args : cases) {
    fs::remove(out);
    const auto r = run_shell(kFooting + " plot " + args + " --out " + out.string());
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_EQ(r.err.rfind("footing: ", 0), 0U) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
  const auto r = run_shell(kFooting + " plot " + (dir / "sweep.csv").string() + " --out " +
                           (dir / "fig.png").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_FALSE(fs::exists(dir / "fig.png"));
  EXPECT_EQ(run_shell(kFooting + " plot --help").code, 0);
}

TEST(MapCommand, SvgHasUnitsOnBothAxesAndTheContourAtMu) {
  const fs::path dir = work_dir();
  const std::string sc = std::string(FOOTING_SOURCE_DIR) + "/examples/sinusoid.yaml";
  const auto r = run_shell(kFooting + " map " + sc +
                           " --set robot.friction.static=0.3 --set robot.friction.kinetic=0.2"
                           " --q 0:0.4:21 --vary terrain.amplitude=0.005:0.04:8 --out " +
                           (dir / "heat.svg").string() + " --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string svg = slurp(dir / "heat.svg");
  expect_well_formed(svg);
  EXPECT_NE(svg.find(">q (m)</text>"), std::string::npos);
  EXPECT_NE(svg.find(">terrain.amplitude (m)</text>"), std::string::npos);
  EXPECT_NE(svg.find(">μ* = μ = 0.3</text>"), std::string::npos);
  EXPECT_FALSE(marks(svg, "contour").empty());
  EXPECT_EQ(marks(svg, "colour-bar-level").size(), 1U);
}

// The map's summary against the map's own rows, summed up here.
TEST(MapCommand, SummaryIsTheWorstAndMeanMuStarAndTheFractionThatHolds) {
  const fs::path dir = work_dir();
  const std::string sc = std::string(FOOTING_SOURCE_DIR) + "/examples/zigzag_valley.yaml";
  const auto r = run_shell(
      kFooting + " map " + sc + " --q 0.2:0.45:11 --vary robot.leg_lengths[1]=0.08:0.16:5 --out " +
      (dir / "zig.csv").string() + " --summary " + (dir / "zig_summary.csv").string() + " --quiet");
  ASSERT_EQ(r.code, 0) << r.err;
  const FigureData d = read_figure_data(dir / "zig.csv");
  const auto& m = std::get<MapFigureData>(d);
  std::istringstream map_rows(slurp(dir / "zig.csv"));
  std::string line;
  std::getline(map_rows, line);
  EXPECT_EQ(line,
            "robot.leg_lengths[1],q,status,mu_star,feasible,margin,vertical_mu_required,"
            "contact_B_feature,body_contact");
  std::map<std::string, int> holding;
  std::vector<std::string> value_text;
  while (std::getline(map_rows, line)) {
    const auto first = line.substr(0, line.find(','));
    if (value_text.empty() || value_text.back() != first) value_text.push_back(first);
    if (line.find(",true,") != std::string::npos) ++holding[first];
  }
  std::istringstream in(slurp(dir / "zig_summary.csv"));
  std::getline(in, line);
  EXPECT_EQ(line, "robot.leg_lengths[1],points,posed,worst_mu_star,mean_mu_star,holding_fraction");
  for (std::size_t r2 = 0; r2 < m.values.size(); ++r2) {
    ASSERT_TRUE(std::getline(in, line));
    std::vector<std::string> cell;
    std::stringstream ls(line);
    for (std::string c; std::getline(ls, c, ',');) cell.push_back(c);
    ASSERT_EQ(cell.size(), 6U) << line;
    EXPECT_EQ(cell[0], value_text[r2]);
    EXPECT_EQ(cell[1], "11");
    double worst = -1, sum = 0;
    int n = 0;
    for (double v : m.mu_star[r2])
      if (std::isfinite(v)) worst = std::max(worst, v), sum += v, ++n;
    if (n == 0) {
      EXPECT_EQ(cell[3], "");
      continue;
    }
    EXPECT_EQ(std::stod(cell[3]), worst);
    EXPECT_NEAR(std::stod(cell[4]), sum / n, 1e-15 * worst);
    EXPECT_DOUBLE_EQ(std::stod(cell[5]), holding[value_text[r2]] / 11.0);
  }
  // A summary of a shard would cover part of the map: refused.
  const auto s = run_shell(kFooting + " map " + sc +
                           " --q 0.2:0.45:11 --vary robot.leg_lengths[1]=0.08:0.16:5 --out " +
                           (dir / "zig2.csv").string() + " --summary " +
                           (dir / "zig2_summary.csv").string() + " --shard 1/2 --quiet");
  EXPECT_EQ(s.code, 2);
  EXPECT_FALSE(fs::exists(dir / "zig2.csv"));
}

}  // namespace

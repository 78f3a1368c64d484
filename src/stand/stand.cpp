// Where the robot stands over a range of q: seeds, bracketed changes of the answer, and the
// extrema of μ* and the margin refined between seeds (docs/design.md, "Where can it stand?").
#include "footing/stand.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace footing {

std::string_view to_string(StandReason r) {
  switch (r) {
    case StandReason::none:
      return "";
    case StandReason::mu_star_above_mu:
      return "mu_star_above_mu";
    case StandReason::no_equilibrium:
      return "no_equilibrium";
    case StandReason::no_pose:
      return "no_pose";
  }
  return "";
}

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
// Rounds of "bracket the changes, refine the extrema": a round runs again only when a search
// between seeds met a new change; each round's searches start only from points not yet refined.
constexpr int kMaxRounds = 8;
// A seed is an extremum worth refining when it stands out from a neighbour by more than rounding
// (μ* on a slope is tan θ at every q, to the last bit or two).
constexpr double kRoundOff = 1e-12;

// What decides the intervals: a new one starts wherever any of these changes.
struct Answer {
  bool holds = false;
  StandReason reason = StandReason::no_pose;
  NoPoseReason no_pose_reason = NoPoseReason::none;
  std::array<Feature, 2> features{Feature::A_tip, Feature::A_tip};  // A_tip, A_tip without pose
  bool body_contact = false;
  bool operator==(const Answer&) const = default;
};

struct Sample {
  double q = 0;
  Answer answer;
  double mu_star = kNaN, margin = kNaN;  // NaN: does not exist; the margin may be +∞
  bool refined = false;                  // an extremum search started here, or visited it
};

class Search {
 public:
  Search(const Model& model, Workspace& ws, const StandOptions& o) : model_(model), ws_(ws), o_(o) {
    needs_.derivatives = false;
    needs_.statics.mu = o.mu;
    needs_.statics.parts.leg_loads = false;
    needs_.statics.parts.critical_tilt = false;
  }

  Sample at(double q) {
    ++analyses;
    const Analysis a = analyze(model_, ws_, q, needs_);
    Sample s;
    s.q = q;
    if (a.pose.status != PoseStatus::ok) {
      s.answer.no_pose_reason = a.pose.reason;
      return s;
    }
    const Statics& st = *a.statics;
    s.answer.holds = st.feasible;
    s.answer.reason = st.feasible         ? StandReason::none
                      : st.mu_star_factor ? StandReason::mu_star_above_mu
                                          : StandReason::no_equilibrium;
    s.answer.features = {a.pose.contacts[0].feature, a.pose.contacts[1].feature};
    s.answer.body_contact = a.pose.body_contact;
    s.mu_star = st.mu_star_factor.value_or(kNaN);
    s.margin = st.margin.value_or(kNaN);
    return s;
  }

  // Bisects every pair of neighbours whose answers differ, or where μ* or the margin stops
  // existing (the extrema's one-sided limits there), until each change lies in a bracket no wider
  // than the tolerance; every midpoint joins the samples.
  void bracket_changes() {
    sort();
    const auto differ = [](const Sample& a, const Sample& b) {
      return a.answer != b.answer || std::isnan(a.mu_star) != std::isnan(b.mu_star) ||
             std::isnan(a.margin) != std::isnan(b.margin);
    };
    std::vector<std::pair<Sample, Sample>> open;
    for (std::size_t i = 1; i < samples.size(); ++i)
      if (differ(samples[i - 1], samples[i])) open.emplace_back(samples[i - 1], samples[i]);
    while (!open.empty()) {
      const auto [a, b] = open.back();
      open.pop_back();
      const double m = a.q + (b.q - a.q) / 2;
      if (!(b.q - a.q > o_.tolerance) || m <= a.q || m >= b.q) continue;
      samples.push_back(at(m));
      const Sample& s = samples.back();
      if (differ(a, s)) open.emplace_back(a, s);
      if (differ(s, b)) open.emplace_back(s, b);
    }
    sort();
  }

  // Golden-section search from every sample that is an extremum among neighbours of its own
  // answer: the least and largest μ*, the least margin. Returns whether a point it visited has
  // another answer than the sample it started from.
  bool refine_extrema() {
    std::vector<Sample> visited;
    bool met_change = false;
    for (std::size_t i = 1; i + 1 < samples.size(); ++i) {
      Sample& c = samples[i];
      if (c.refined) continue;
      c.refined = true;
      const Sample &l = samples[i - 1], &r = samples[i + 1];
      if (l.answer != c.answer || r.answer != c.answer) continue;
      const auto try_extremum = [&](auto value) {
        const double fl = value(l), fc = value(c), fr = value(r);
        if (!std::isfinite(fl) || !std::isfinite(fc) || !std::isfinite(fr)) return;
        const double round_off = kRoundOff * std::max(1.0, std::abs(fc));
        if (!(fc <= fl && fc <= fr) || std::max(fl - fc, fr - fc) <= round_off) return;
        golden_section(l.q, r.q, value, [&](const Sample& s) {
          met_change = met_change || s.answer != c.answer;
          visited.push_back(s);
          visited.back().refined = true;
        });
      };
      try_extremum([](const Sample& s) { return s.mu_star; });
      try_extremum([](const Sample& s) { return -s.mu_star; });
      try_extremum([](const Sample& s) { return s.margin; });
    }
    samples.insert(samples.end(), visited.begin(), visited.end());
    return met_change;
  }

  std::vector<Sample> samples;
  long analyses = 0;

 private:
  void sort() {
    std::sort(samples.begin(), samples.end(),
              [](const Sample& a, const Sample& b) { return a.q < b.q; });
  }

  // The least of value(sample at q) on [a, b], to the extremum tolerance; a point where the value
  // does not exist counts as +∞. Every point visited is handed to `visit`.
  template <class Value, class Visit>
  void golden_section(double a, double b, Value value, Visit visit) {
    const double r = (std::sqrt(5.0) - 1) / 2;
    const auto f = [&](double q) {
      const Sample s = at(q);
      visit(s);
      const double v = value(s);
      return std::isnan(v) ? kInf : v;
    };
    double x1 = b - r * (b - a), x2 = a + r * (b - a);
    double f1 = f(x1), f2 = f(x2);
    while (b - a > o_.extremum_tolerance && x1 < x2) {
      if (f1 <= f2) {
        b = x2, x2 = x1, f2 = f1;
        x1 = b - r * (b - a);
        f1 = f(x1);
      } else {
        a = x1, x1 = x2, f1 = f2;
        x2 = a + r * (b - a);
        f2 = f(x2);
      }
    }
  }

  const Model& model_;
  Workspace& ws_;
  const StandOptions& o_;
  AnalysisOptions needs_;
};

void check(bool ok, const std::string& rule) {
  if (!ok) throw std::invalid_argument("stand: " + rule);
}

}  // namespace

Stand stand(const Model& model, Workspace& ws, double from, double to, long count,
            const StandOptions& options) {
  check(std::isfinite(from) && std::isfinite(to) && from < to && std::isfinite(to - from),
        "the range must have finite ends with from < to");
  check(count >= 2 && count <= kMaxStandSeeds,
        "the seed count must be in [2, " + std::to_string(kMaxStandSeeds) + "]");
  check(std::isfinite(options.tolerance) && options.tolerance > 0 &&
            std::isfinite(options.extremum_tolerance) && options.extremum_tolerance > 0,
        "the tolerances must be finite and > 0");
  if (options.mu)
    for (double m : *options.mu)
      check(std::isfinite(m) && m >= 0, "a friction coefficient must be finite and >= 0");

  Search search(model, ws, options);
  search.samples.reserve(static_cast<std::size_t>(count) + 1024);
  for (long i = 0; i < count; ++i)
    search.samples.push_back(search.at(stand_seed(from, to, count, i)));
  for (int round = 1;; ++round) {
    search.bracket_changes();
    if (round == kMaxRounds || !search.refine_extrema()) break;
  }
  search.bracket_changes();  // the points the last searches visited, in order

  Stand out;
  out.from = from, out.to = to, out.seeds = count;
  out.mu = options.mu.value_or(
      std::array<double, 2>{model.robot.mu_static(kFootA), model.robot.mu_static(kFootB)});
  out.per_foot = out.mu[0] != out.mu[1];
  out.analyses = search.analyses;
  const std::vector<Sample>& s = search.samples;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (i == 0 || s[i].answer != s[i - 1].answer) {
      const double end = i == 0 ? from : s[i - 1].q + (s[i].q - s[i - 1].q) / 2;
      if (i > 0) out.intervals.back().to = end;
      StandInterval n;
      n.from = end;
      n.holds = s[i].answer.holds;
      n.reason = s[i].answer.reason;
      n.no_pose_reason = s[i].answer.no_pose_reason;
      if (n.reason != StandReason::no_pose) n.features = s[i].answer.features;
      n.body_contact = s[i].answer.body_contact;
      out.intervals.push_back(n);
    }
    StandInterval& n = out.intervals.back();
    if (std::isfinite(s[i].mu_star)) {
      n.mu_star_min = std::min(n.mu_star_min.value_or(kInf), s[i].mu_star);
      n.mu_star_max = std::max(n.mu_star_max.value_or(-kInf), s[i].mu_star);
    }
    if (!std::isnan(s[i].margin)) n.margin_min = std::min(n.margin_min.value_or(kInf), s[i].margin);
  }
  out.intervals.back().to = to;
  return out;
}

double stand_seed(double from, double to, long count, long i) {
  return i + 1 == count
             ? to
             : from + (to - from) * static_cast<double>(i) / static_cast<double>(count - 1);
}

Stand stand(const Model& model, double from, double to, long count, const StandOptions& options) {
  Workspace ws;
  return stand(model, ws, from, to, count, options);
}

}  // namespace footing

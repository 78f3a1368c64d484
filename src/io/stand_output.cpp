// What `footing stand` writes: the intervals as JSON, CSV and a table.
#include <fmt/format.h>

#include <cmath>

#include "footing/output.hpp"

namespace footing {
namespace {

using ojson = nlohmann::ordered_json;

ojson word(std::string_view w) { return w.empty() ? ojson(nullptr) : ojson(std::string(w)); }

template <class T>
ojson opt(const std::optional<T>& v) {
  return v && std::isfinite(*v) ? ojson(*v) : ojson(nullptr);
}

bool unbounded(const StandInterval& i) { return i.margin_min && std::isinf(*i.margin_min); }

// A CSV cell: the shortest text that reads back to the same double; "inf" for a margin without
// bound; empty where the value does not exist.
std::string cell(const std::optional<double>& v) {
  if (!v) return "";
  return std::isinf(*v) ? std::string("inf") : fmt::format("{}", *v);
}

}  // namespace

ojson to_json(const Stand& st) {
  ojson intervals = ojson::array();
  for (const StandInterval& i : st.intervals) {
    ojson features = nullptr;
    if (i.features)
      features = ojson::array(
          {std::string(to_string((*i.features)[0])), std::string(to_string((*i.features)[1]))});
    intervals.push_back({{"from", i.from},
                         {"to", i.to},
                         {"holds", i.holds},
                         {"reason", word(to_string(i.reason))},
                         {"no_pose_reason", word(to_string(i.no_pose_reason))},
                         {"features", features},
                         {"body_contact", i.body_contact},
                         {"mu_star_min", opt(i.mu_star_min)},
                         {"mu_star_max", opt(i.mu_star_max)},
                         {"margin_min", opt(i.margin_min)},
                         {"margin_unbounded", unbounded(i)}});
  }
  return {{"q", {{"from", st.from}, {"to", st.to}}},
          {"seeds", st.seeds},
          {"mu", st.per_foot ? ojson(st.mu) : ojson(st.mu[0])},
          {"intervals", std::move(intervals)},
          {"analyses", st.analyses}};
}

std::string to_csv(const Stand& st) {
  std::string s =
      "from,to,holds,reason,no_pose_reason,contact_A_feature,contact_B_feature,body_contact,"
      "mu_star_min,mu_star_max,margin_min\n";
  for (const StandInterval& i : st.intervals)
    s += fmt::format("{},{},{},{},{},{},{},{},{},{},{}\n", i.from, i.to, i.holds,
                     to_string(i.reason), to_string(i.no_pose_reason),
                     i.features ? to_string((*i.features)[0]) : "",
                     i.features ? to_string((*i.features)[1]) : "", i.body_contact,
                     cell(i.mu_star_min), cell(i.mu_star_max), cell(i.margin_min));
  return s;
}

std::string to_table(const Stand& st) {
  std::string s =
      st.per_foot
          ? fmt::format("Where it stands at μ = [{:g}, {:g}] (μ*: the factor on that pair)\n\n",
                        st.mu[0], st.mu[1])
          : fmt::format("Where it stands at μ = {:g}\n\n", st.mu[0]);
  s += fmt::format("  {:>15} {:>15}  {:<5}  {:<26} {:<13} {:<4}  {:>10} {:>10} {:>11}\n",
                   "from (m)", "to (m)", "holds", "why not", "features", "body", "μ* min", "μ* max",
                   "margin (mm)");
  const auto number = [](const std::optional<double>& v, double scale) {
    if (!v) return std::string("-");
    return std::isinf(*v) ? std::string("∞") : fmt::format("{:.6f}", *v * scale);
  };
  for (const StandInterval& i : st.intervals) {
    std::string why(to_string(i.reason));
    if (i.reason == StandReason::no_pose) why += ": " + std::string(to_string(i.no_pose_reason));
    const std::string features =
        i.features ? fmt::format("{}+{}", to_string((*i.features)[0]), to_string((*i.features)[1]))
                   : "-";
    s += fmt::format("  {:>15.10f} {:>15.10f}  {:<5}  {:<26} {:<13} {:<4}  {:>10} {:>10} {:>11}\n",
                     i.from, i.to, i.holds ? "yes" : "no", why.empty() ? "-" : why, features,
                     i.body_contact ? "yes" : "no", number(i.mu_star_min, 1),
                     number(i.mu_star_max, 1), number(i.margin_min, 1000));
  }
  s += fmt::format("\n  {} interval(s), {} analyses\n", st.intervals.size(), st.analyses);
  return s;
}

}  // namespace footing

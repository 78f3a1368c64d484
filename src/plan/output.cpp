// What `footing plan` writes: the JSON document, the schedule as CSV and .npy, and the table.
#include "footing/output.hpp"

#include <fmt/format.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

#include "footing/plan.hpp"
#include "numeric/text.hpp"

namespace footing {
namespace {

using ojson = nlohmann::ordered_json;

// A value as JSON: null where there is none or it is unbounded (then `unbounded` says so).
ojson value_json(const std::optional<double>& v) {
  return v && std::isfinite(*v) ? ojson(*v) : ojson(nullptr);
}
bool unbounded(const std::optional<double>& v) { return v && std::isinf(*v); }

ojson plateau_json(const std::optional<Plateau>& p) {
  if (!p) return nullptr;
  return ojson{{"leg_lengths_min", {p->leg_A[0], p->leg_B[0]}},
               {"leg_lengths_max", {p->leg_A[1], p->leg_B[1]}},
               {"points", p->points},
               {"grid_points", p->grid_points},
               {"tie_break", kPlateauTieBreak}};
}

std::string freedom_text(const PlanOptions& o) {
  if (o.fixed_leg) return fmt::format("leg {} fixed", static_cast<int>(*o.fixed_leg));
  return o.fixed_sum ? "sum fixed" : "both free";
}

bool holds(const LegChoice& c) { return c.analysis.statics && c.analysis.statics->feasible; }

double number_or_nan(const std::optional<double>& v) {
  return v ? *v : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

PlanReport plan_report(const Model& model, const QValues& q, const PlanOptions& options,
                       bool robust, const RunOptions& run) {
  PlanReport r;
  r.options = options;
  r.schedule = plan(model, q, options, run);
  r.holds = hold_intervals(r.schedule);
  if (robust) {
    r.robust = robust_design(model, q, options, run);
    const Model m = with_leg_lengths(model, r.robust->leg_lengths);
    Workspace ws;
    for (long i = 0; i < q.size(); ++i)
      r.robust_values.push_back(plan_value(options.objective, analyze(m, ws, q.at(i))));
  }
  return r;
}

ojson to_json(const Model& model, const PlanReport& r) {
  const RobotSpec& spec = model.robot.spec();
  ojson doc;
  doc["objective"] = to_string(r.options.objective);
  doc["freedom"] = freedom_text(r.options);
  doc["leg_limits"] = {{"min", spec.leg_min}, {"max", spec.leg_max}};
  doc["grid"] = r.options.grid;
  ojson plan = ojson::array();
  for (const LegChoice& c : r.schedule) {
    plan.push_back({{"q", c.q},
                    {"leg_lengths", c.leg_lengths},
                    {"objective", to_string(r.options.objective)},
                    {"value", value_json(c.value)},
                    {"value_unbounded", unbounded(c.value)},
                    {"plateau", plateau_json(c.plateau)},
                    {"jump", c.jump},
                    {"holds", holds(c)},
                    {"pose", to_json(with_leg_lengths(model, c.leg_lengths), c.analysis)}});
  }
  doc["plan"] = std::move(plan);
  ojson verdict = ojson::array();
  for (const HoldInterval& h : r.holds)
    verdict.push_back({{"from", h.from}, {"to", h.to}, {"holds", h.holds}});
  doc["traversable"] = std::move(verdict);
  if (r.robust) {
    const RobustDesign& d = *r.robust;
    doc["robust"] = {{"leg_lengths", d.leg_lengths},
                     {"worst_value", value_json(d.worst_value)},
                     {"worst_value_unbounded", unbounded(d.worst_value)},
                     {"worst_q", d.worst_q},
                     {"missing", d.missing},
                     {"plateau", plateau_json(d.plateau)}};
  } else {
    doc["robust"] = nullptr;
  }
  return doc;
}

std::string plan_csv(const PlanReport& r) {
  std::string out = r.robust ? "q,L1,L2,value,plateau,jump,holds,robust_value\n"
                             : "q,L1,L2,value,plateau,jump,holds\n";
  const auto number = [&](const std::optional<double>& v) {
    if (v) out += std::isinf(*v) ? (*v > 0 ? "inf" : "-inf") : numeric::shortest(*v);
  };
  for (std::size_t i = 0; i < r.schedule.size(); ++i) {
    const LegChoice& c = r.schedule[i];
    out += numeric::text(c.q, ",", c.leg_lengths[0], ",", c.leg_lengths[1], ",");
    number(c.value);
    out += numeric::text(",", c.plateau ? 1 : 0, ",", c.jump ? 1 : 0, ",", holds(c) ? 1 : 0);
    if (r.robust) {
      out += ',';
      number(r.robust_values[i]);
    }
    out += '\n';
  }
  return out;
}

std::string plan_npy(const PlanReport& r) {
  constexpr std::string_view kDouble = std::endian::native == std::endian::little ? "<f8" : ">f8";
  std::vector<std::pair<std::string, std::string>> fields;
  for (const char* name : {"q", "L1", "L2", "value"}) fields.emplace_back(name, kDouble);
  for (const char* name : {"plateau", "jump", "holds"}) fields.emplace_back(name, "|b1");
  if (r.robust) fields.emplace_back("robust_value", kDouble);
  std::string out = npy_structured_header(fields, static_cast<long>(r.schedule.size()));
  const auto put = [&](double v) {
    char bytes[sizeof v];
    std::memcpy(bytes, &v, sizeof v);
    out.append(bytes, sizeof v);
  };
  for (std::size_t i = 0; i < r.schedule.size(); ++i) {
    const LegChoice& c = r.schedule[i];
    for (const double v : {c.q, c.leg_lengths[0], c.leg_lengths[1], number_or_nan(c.value)}) put(v);
    for (const bool b : {c.plateau.has_value(), c.jump, holds(c)}) out += b ? '\x01' : '\x00';
    if (r.robust) put(number_or_nan(r.robust_values[i]));
  }
  return out;
}

std::string plan_table(const Model& model, const PlanReport& r) {
  const RobotSpec& spec = model.robot.spec();
  std::string out = fmt::format("objective {} ({}), leg limits L1 [{}, {}] m, L2 [{}, {}] m\n",
                                to_string(r.options.objective), freedom_text(r.options),
                                spec.leg_min[0], spec.leg_max[0], spec.leg_min[1], spec.leg_max[1]);
  out += fmt::format("{:>12} {:>12} {:>12} {:>16}  {}\n", "q (m)", "L1 (m)", "L2 (m)", "value",
                     "notes");
  for (const LegChoice& c : r.schedule) {
    std::string notes;
    if (!holds(c)) notes += "does not hold; ";
    if (c.jump) notes += "jump; ";
    if (c.plateau)
      notes += fmt::format("plateau L1 [{:.6g}, {:.6g}] L2 [{:.6g}, {:.6g}] ({} of {} grid points)",
                           c.plateau->leg_A[0], c.plateau->leg_A[1], c.plateau->leg_B[0],
                           c.plateau->leg_B[1], c.plateau->points, c.plateau->grid_points);
    while (!notes.empty() && (notes.back() == ' ' || notes.back() == ';')) notes.pop_back();
    out += fmt::format("{:>12.6g} {:>12.9f} {:>12.9f} {:>16}  {}\n", c.q, c.leg_lengths[0],
                       c.leg_lengths[1], c.value ? numeric::shortest(*c.value) : "none", notes);
  }
  if (std::any_of(r.schedule.begin(), r.schedule.end(),
                  [](const LegChoice& c) { return c.plateau.has_value(); }))
    out += fmt::format("on a plateau the choice is {}\n", kPlateauTieBreak);
  out += "traversable with the legs adapted at each q:\n";
  for (const HoldInterval& h : r.holds)
    out += fmt::format("  q in [{}, {}] m: {}\n", h.from, h.to,
                       h.holds ? "holds" : "no leg pair holds");
  if (r.robust) {
    const RobustDesign& d = *r.robust;
    out += fmt::format("robust design: L1 = {:.9f} m, L2 = {:.9f} m, worst value {} at q = {} m",
                       d.leg_lengths[0], d.leg_lengths[1],
                       d.worst_value ? numeric::shortest(*d.worst_value) : "none", d.worst_q);
    if (d.missing > 0) out += fmt::format(" ({} q without a value)", d.missing);
    out += '\n';
  }
  return out;
}

}  // namespace footing

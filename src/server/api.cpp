// The viewer's API: every request is a scenario (base + "set" overrides) and a question about it.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <nlohmann/json.hpp>
#include <numbers>
#include <type_traits>
#include <variant>

#include "footing/error.hpp"
#include "footing/figures.hpp"
#include "footing/output.hpp"
#include "footing/plan.hpp"
#include "footing/report.hpp"
#include "footing/scenario.hpp"
#include "footing/server.hpp"
#include "footing/stand.hpp"
#include "footing/sweep.hpp"

namespace footing {

extern const char* const kViewerPage;  // viewer.html, built in

namespace {

using json = nlohmann::json;

struct BadRequest {
  std::string key, message;
};

// Text from a request (a path, a value) may hold any bytes: a byte that is not UTF-8 is written
// as U+FFFD, never thrown on.
std::string dump(const json& j) { return j.dump(-1, ' ', false, json::error_handler_t::replace); }

ApiResponse error(int status, const std::string& key, const std::string& message) {
  return error_response(status, key, message);
}

double number(const json& j, const char* key, double fallback, double lo, double hi) {
  if (!j.contains(key)) return fallback;
  if (!j[key].is_number()) throw BadRequest{key, fmt::format("{}: must be a number", key)};
  const double v = j[key].get<double>();
  if (!std::isfinite(v) || v < lo || v > hi)
    throw BadRequest{key, fmt::format("{} = {}: must be in [{}, {}]", key, v, lo, hi)};
  return v;
}

Scenario scenario_of(const json& j, const ViewerBase& base) {
  std::vector<std::string> sets;
  if (j.contains("set")) {
    if (!j["set"].is_array())
      throw BadRequest{"set", "set: must be a list of \"KEY=VALUE\" strings"};
    for (const auto& s : j["set"]) {
      if (!s.is_string()) throw BadRequest{"set", "set: must be a list of \"KEY=VALUE\" strings"};
      sets.push_back(s.get<std::string>());
      // The page describes scenarios by value; the server reads no file a request names.
      if (sets.back().rfind("terrain.file", 0) == 0)
        throw BadRequest{"terrain.file",
                         "terrain.file: the viewer reads no files; give terrain.points"};
    }
  }
  if (j.contains("base")) {
    if (j["base"] != "default" && j["base"] != "server")
      throw BadRequest{
          "base",
          "base: must be \"server\" (the scenario the server was started with) or \"default\""};
    if (j["base"] == "default") return ViewerBase{}.scenario.load(sets);
  }
  return base.scenario.load(sets);
}

// A request's sweep length: `count`, 200 by default.
long sweep_count(const json& j, const ApiLimits& lim) {
  return static_cast<long>(number(j, "count", 200, 1, static_cast<double>(lim.max_sweep)));
}

// The library's sweep over `range` on this request's thread, each analysis handed to `row` in
// order with its index.
void sweep_analyses(const Model& model, const Range& range, const AnalysisOptions& needs,
                    const std::function<void(long, const Analysis&)>& row) {
  struct Rows final : SweepSink {
    const std::function<void(long, const Analysis&)>& row;
    explicit Rows(const std::function<void(long, const Analysis&)>& r) : row(r) {}
    void write(const SweepBlock& b, const std::string&) override {
      for (long r = 0; r < b.rows; ++r) row(b.first + r, b.analyses[static_cast<std::size_t>(r)]);
    }
  } rows(row);
  RunOptions one_thread;
  one_thread.threads = 1;  // the server's own threads answer other requests meanwhile
  sweep(model, {.q = range, .columns = {}, .keep_analyses = true, .analysis = needs}, one_thread,
        rows);
}

// The scenario's values of the keys the page edits (a pair as [foot A, foot B] when they differ).
json page_values(const Scenario& sc) {
  const auto deg = [](double rad) { return std::round(rad * 180 / std::numbers::pi * 1e9) / 1e9; };
  const auto pair = [](const std::array<double, 2>& v) {
    return v[0] == v[1] ? json(v[0]) : json(v);
  };
  json v = json::object();
  v["terrain.type"] = std::string(to_string(static_cast<TerrainKind>(sc.model.terrain.index())));
  std::visit(
      [&](const auto& t) {
        if constexpr (requires { t.angle; }) v["terrain.angle_deg"] = deg(t.angle);
        if constexpr (requires { t.half_base; }) v["terrain.half_base"] = t.half_base;
        if constexpr (requires { t.gap; }) v["terrain.gap"] = t.gap;
        if constexpr (requires { t.harmonics; }) v["terrain.harmonics"] = t.harmonics;
        if constexpr (requires { t.amplitude; }) v["terrain.amplitude"] = t.amplitude;
        if constexpr (requires { t.period; }) v["terrain.period"] = t.period;
        if constexpr (requires { t.phase; }) v["terrain.phase_deg"] = deg(t.phase);
        if constexpr (requires { t.offset; }) v["terrain.offset"] = t.offset;
        if constexpr (requires { t.radius; }) v["terrain.radius"] = t.radius;
      },
      sc.model.terrain);
  const RobotSpec& r = sc.model.robot;
  v["robot.spine_length"] = r.spine_length;
  v["robot.leg_lengths[0]"] = r.leg_lengths[0];
  v["robot.leg_lengths[1]"] = r.leg_lengths[1];
  v["robot.mass"] = r.mass;
  v["robot.com_offset[0]"] = r.com_offset[0];
  v["robot.com_offset[1]"] = r.com_offset[1];
  v["robot.friction.static"] = pair(r.mu_static);
  v["robot.friction.kinetic"] = pair(kinetic_friction(r));
  return v;
}

ApiResponse answer(const std::string& path, const json& j, const ViewerBase& base,
                   const ApiLimits& lim) {
  const Scenario sc = scenario_of(j, base);
  if (path == "/api/scenario") {
    const json out = {
        {"source", sc.source}, {"file", base.file}, {"q", sc.q}, {"values", page_values(sc)}};
    return {200, "application/json", dump(out)};
  }
  const Model model = compile(sc.model);
  Workspace ws;
  if (path == "/api/pose" || path == "/api/draw") {
    const Analysis a = analyze(model, ws, number(j, "q", sc.q, -1e6, 1e6));
    if (path == "/api/pose") return {200, "application/json", to_json(model, a).dump()};
    return {200, "image/svg+xml", free_body_diagram_svg(model, a)};
  }
  if (path ==
      "/api/view") {  // the page's redraw in one answer: the pose, its diagram, and μ* over a range
    const Analysis a = analyze(model, ws, number(j, "q", sc.q, -1e6, 1e6));
    json out = {{"pose", to_json(model, a)}, {"svg", free_body_diagram_svg(model, a)}};
    if (j.contains("sweep")) {
      const json& s = j["sweep"];
      if (!s.is_object())
        throw BadRequest{"sweep", "sweep: must be {\"from\": X, \"to\": X, \"count\": N}"};
      const double from = number(s, "from", 0, -1e6, 1e6), to = number(s, "to", 0, -1e6, 1e6);
      const Range range{from, to, sweep_count(s, lim)};
      json rows = json::array();
      sweep_analyses(model, range, analysis_for_mu_star(), [&](long i, const Analysis& at) {
        const auto [mu_star, mu_required] = friction_needed_json(at);
        rows.push_back({range.at(i), json(mu_star), json(mu_required)});
      });
      out["sweep"] = std::move(rows);
      // Where it holds over the same range, the sweep's count as the seeds (footing stand).
      if (range.count >= 2 && from < to)
        out["stand"] = to_json(stand(model, ws, from, to, range.count))["intervals"];
    }
    return {200, "application/json", out.dump()};
  }
  if (path == "/api/sweep") {
    const auto [lo, hi] = period_window(model, sc.q);
    const double from = number(j, "from", lo, -1e6, 1e6), to = number(j, "to", hi, -1e6, 1e6);
    std::string out = "[";
    sweep_analyses(model, {from, to, sweep_count(j, lim)}, {}, [&](long i, const Analysis& a) {
      if (i) out += ",";
      out += to_json(model, a).dump();
    });
    return {200, "application/json", out + "]"};
  }
  if (path == "/api/stand") {
    const auto [lo, hi] = period_window(model, sc.q);
    const double from = number(j, "from", lo, -1e6, 1e6), to = number(j, "to", hi, -1e6, 1e6);
    if (!(from < to))
      throw BadRequest{"to", fmt::format("to = {}: must be above from = {}", to, from)};
    const long count = std::max(2L, sweep_count(j, lim));
    // As `footing stand` records its run: the scenario and the overrides given to it.
    nlohmann::ordered_json out = {{"scenario", sc.source},
                                  {"set", j.contains("set") ? j["set"] : json::array()}};
    out.update(to_json(stand(model, ws, from, to, count)));
    return {200, "application/json", out.dump()};
  }
  if (path == "/api/simulate" || path == "/api/animate") {
    const double t_end = number(j, "t_end", 2.0, 1e-6, lim.max_t_end);
    const double every = number(j, "samples_every", t_end / 200,
                                t_end / static_cast<double>(lim.max_samples), t_end);
    const Simulation sim = simulate(model, number(j, "q0", sc.q, -1e6, 1e6),
                                    number(j, "v0", 0, -1e3, 1e3), t_end, every, sc.dynamics);
    if (path == "/api/simulate") return {200, "application/json", to_json(sim).dump()};
    return {200, "image/svg+xml", motion_animation_svg(model, sim)};
  }
  if (path == "/api/plan") {  // the best legs at one q: `footing plan --q Q --format json`
    PlanOptions o;
    if (j.contains("objective")) {
      const auto& v = j["objective"];
      try {
        o.objective = parse_plan_objective(v.is_string() ? v.get<std::string>() : "");
      } catch (const std::invalid_argument& e) {
        throw BadRequest{"objective", fmt::format("objective: {}", e.what())};
      }
    }
    const double at = number(j, "q", sc.q, -1e6, 1e6);
    RunOptions one_thread;
    one_thread.threads = 1;
    return {200, "application/json",
            dump(to_json(model, plan_report(model, Range{at, at, 1}, o, false, one_thread)))};
  }
  return error(404, "path", "no such endpoint: " + path);
}

}  // namespace

ApiResponse error_response(int status, const std::string& key, const std::string& message) {
  return {status, "application/json", dump(json{{"error", message}, {"key", key}})};
}

ApiResponse request_too_large(const ApiLimits& lim) {
  return error(413, "body", fmt::format("the request is larger than {} bytes", lim.max_body));
}

ApiResponse head_too_large(const ApiLimits& lim) {
  return error(431, "head",
               fmt::format("the request line and headers are larger than {} bytes", lim.max_head));
}

ApiResponse request_timeout(const ApiLimits& lim) {
  return error(
      408, "time",
      fmt::format("the request did not arrive whole within {} ms", lim.request_time.count()));
}

ApiResponse bad_request() { return error(400, "request", "bad request"); }

ApiResponse unavailable(const std::string& why) { return error(503, "server", why); }

namespace {

ApiResponse answer_request(const std::string& method, const std::string& path,
                           const std::string& body, const ViewerBase& base, const ApiLimits& lim) {
  if (method == "GET" && (path == "/" || path == "/index.html"))
    return {200, "text/html; charset=utf-8", kViewerPage};
  if (path.rfind("/api/", 0) != 0) return error(404, "path", "not found: " + path);
  if (method != "POST") return error(405, "method", "the API takes POST with a JSON body");
  if (body.size() > lim.max_body) return request_too_large(lim);
  json j;
  try {
    j = body.empty() ? json::object() : json::parse(body);
  } catch (const json::exception&) {
    return error(400, "body", "the body is not valid JSON");
  }
  if (!j.is_object()) return error(400, "body", "the body must be a JSON object");
  try {
    return answer(path, j, base, lim);
  } catch (const BadRequest& e) {
    return error(400, e.key, e.message);
  } catch (const InputError& e) {
    return error(400, e.key(), e.what());
  } catch (const SpecError& e) {
    return error(400, e.field(), e.what());
  }
}

}  // namespace

ApiResponse handle_request(const std::string& method, const std::string& path,
                           const std::string& body, const ViewerBase& base, const ApiLimits& lim) {
  try {
    return answer_request(method, path, body, base, lim);
  } catch (const std::bad_alloc&) {
    return unavailable(fmt::format("the request needs more than the {} MiB one request may use",
                                   lim.max_memory >> 20));
  } catch (const std::exception& e) {
    return error(500, "internal", std::string("internal error: ") + e.what());
  } catch (...) {
    return error(500, "internal", "internal error");
  }
}

}  // namespace footing

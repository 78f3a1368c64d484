// footing.Scenario's compiled part: loading (as the command line loads a file and its --set
// overrides), the model's numbers, and the terrain's outline for plots.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "footing/output.hpp"
#include "footing/report.hpp"

namespace footing::python {

std::shared_ptr<const Loaded> load(Origin origin) {
  Scenario sc = origin.file   ? load_scenario(std::filesystem::path(*origin.file), origin.overrides)
                : origin.text ? load_scenario_text(*origin.text, origin.source, origin.directory,
                                                   origin.overrides)
                              : load_scenario(std::nullopt, origin.overrides);
  auto model = std::make_shared<const Model>(compile(sc.model));
  return std::make_shared<const Loaded>(Loaded{std::move(origin), std::move(sc), std::move(model)});
}

py::tuple xy(const Vec2& v) { return py::make_tuple(v.x(), v.y()); }

void bind_scenario(py::module_& m, py::class_<PyScenario>& cls) {
  cls.def(
      py::init([](std::optional<std::string> file, std::optional<std::string> text,
                  std::string source, std::string directory, std::vector<std::string> overrides) {
        return PyScenario{load(Origin{std::move(file), std::move(text), std::move(source),
                                      std::move(directory), std::move(overrides)})};
      }),
      py::arg("file"), py::arg("text"), py::arg("source"), py::arg("directory"),
      py::arg("overrides"),
      "Loads a file (text None), YAML text, or the built-in default (both None), then applies\n"
      "each 'KEY=VALUE' override as --set does. Use footing.Scenario's constructors.");
  cls.def_property_readonly(
      "_origin",
      [](const PyScenario& s) {
        const Origin& o = s.loaded->origin;
        return py::make_tuple(o.file, o.text, o.source, o.directory, o.overrides);
      },
      "(file, text, source, directory, overrides): what with_() loads again.");
  cls.def_property_readonly(
      "source", [](const PyScenario& s) { return s.loaded->scenario.source; },
      "Where the scenario came from: its file, or what gave its text.");
  cls.def_property_readonly(
      "overrides", [](const PyScenario& s) { return s.loaded->origin.overrides; },
      "The 'KEY=VALUE' overrides applied, in order (VALUE in YAML, as --set takes it).");
  cls.def_property_readonly(
      "q", [](const PyScenario& s) { return s.loaded->scenario.q; },
      "The scenario's own q (key q): x of foot A where pose() is not told, m.");
  cls.def_property_readonly(
      "t_end", [](const PyScenario& s) { return s.loaded->scenario.t_end; },
      "Key dynamics.t_end: how long the report simulates this case (0: not), s.");
  cls.def_property_readonly(
      "v0", [](const PyScenario& s) { return s.loaded->scenario.v0; },
      "Key dynamics.v0: q̇ at the start of that simulation, m/s.");
  cls.def_property_readonly(
      "gravity", [](const PyScenario& s) { return s.model().gravity; }, "g, m/s².");
  cls.def_property_readonly(
      "mass", [](const PyScenario& s) { return s.model().robot.mass(); }, "m, kg.");
  cls.def_property_readonly(
      "weight", [](const PyScenario& s) { return s.model().weight(); }, "m·g, N.");
  cls.def_property_readonly(
      "spine_length", [](const PyScenario& s) { return s.model().robot.spine_length(); }, "Ls, m.");
  cls.def_property_readonly(
      "leg_lengths",
      [](const PyScenario& s) {
        const Robot& r = s.model().robot;
        return py::make_tuple(r.leg_length(kFootA), r.leg_length(kFootB));
      },
      "(L1, L2): legs A and B, m.");
  cls.def_property_readonly(
      "mu",
      [](const PyScenario& s) {
        const Robot& r = s.model().robot;
        return py::make_tuple(r.mu_static(kFootA), r.mu_static(kFootB));
      },
      "(μ_A, μ_B): the static friction coefficients the statics use (robot.friction.static).");
  cls.def_property_readonly(
      "mu_kinetic",
      [](const PyScenario& s) {
        const Robot& r = s.model().robot;
        return py::make_tuple(r.mu_kinetic(kFootA), r.mu_kinetic(kFootB));
      },
      "(μ_k,A, μ_k,B): the kinetic coefficients the dynamics use.");
  cls.def_property_readonly(
      "terrain_type", [](const PyScenario& s) { return to_string(s.model().terrain->kind()); },
      "The terrain's type: flat, slope, zigzag, zigzag_fourier, sinusoid, cylinders, polyline.");
  cls.def_property_readonly(
      "terrain", [](const PyScenario& s) { return describe(*s.model().terrain); },
      "One line naming the terrain and its parameters ('slope θ = 20°').");
  cls.def_property_readonly(
      "x_range",
      [](const PyScenario& s) {
        return py::make_tuple(s.model().terrain->x_min(), s.model().terrain->x_max());
      },
      "(x_min, x_max): the terrain's extent, m (±inf where it has none).");
  cls.def(
      "period",
      [](const PyScenario& s, std::optional<double> q) {
        const auto [lo, hi] = period_window(s.model(), q.value_or(s.loaded->scenario.q));
        return py::make_tuple(lo, hi);
      },
      py::arg("q") = py::none(),
      "(lo, hi): the q range of one terrain period around q (default: the scenario's q), m, as\n"
      "the report's sweep plots use it; for a polyline, its extent.");
  cls.def(
      "outline",
      [](const PyScenario& s, double x_lo, double x_hi, double max_step) {
        if (!(x_lo < x_hi) || !(max_step > 0))
          throw std::invalid_argument("outline: x_lo < x_hi and max_step > 0 are required");
        const std::vector<Vec2> points = outline(*s.model().terrain, x_lo, x_hi, max_step);
        py::array_t<double> x(static_cast<py::ssize_t>(points.size())),
            y(static_cast<py::ssize_t>(points.size()));
        auto xs = x.mutable_unchecked<1>();
        auto ys = y.mutable_unchecked<1>();
        for (std::size_t i = 0; i < points.size(); ++i) {
          xs(static_cast<py::ssize_t>(i)) = points[i].x();
          ys(static_cast<py::ssize_t>(i)) = points[i].y();
        }
        return py::make_tuple(x, y);
      },
      py::arg("x_lo"), py::arg("x_hi"), py::arg("max_step") = 1e-3,
      "(x, y) arrays: the terrain's surface from x_lo to x_hi as a polyline for drawing, m; exact\n"
      "at line pieces and vertices (vertical faces included), curves sampled no coarser than\n"
      "max_step.");
  m.def(
      "_builtin_scenarios",
      [] {
        std::vector<std::pair<std::string, std::string>> out;
        for (const BuiltinScenario& b : builtin_scenarios()) out.emplace_back(b.name, b.text);
        return out;
      },
      "[(name, YAML text)]: the examples/ files built in.");
  m.def(
      "_scenario_keys",
      [] {
        py::list out;
        for (const FieldDoc& f : scenario_fields()) {
          py::dict d;
          d["key"] = f.key;
          d["type"] = f.type;
          d["unit"] = f.unit;
          d["default"] = f.fallback;
          d["applies"] = f.applies;
          d["doc"] = f.doc;
          out.append(d);
        }
        return out;
      },
      "Every scenario key: dicts of key, type, unit, default, applies, doc.");
}

}  // namespace footing::python

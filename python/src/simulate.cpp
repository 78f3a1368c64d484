// Scenario.simulate: the robot sliding from a rest pose (docs/dynamics.md), its samples as NumPy
// arrays and its events.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "footing/dynamics.hpp"
#include "footing/figures.hpp"
#include "footing/output.hpp"

namespace footing::python {

namespace {

struct PySimulation {
  std::shared_ptr<const Model> model;
  std::shared_ptr<const Simulation> sim;
};

// One number of every sample as an array.
template <class T, class Get>
py::array_t<T> samples(const PySimulation& s, Get get) {
  const auto& all = s.sim->samples;
  py::array_t<T> a(static_cast<py::ssize_t>(all.size()));
  T* out = a.mutable_data();
  for (std::size_t i = 0; i < all.size(); ++i) out[i] = get(all[i]);
  return a;
}

}  // namespace

void bind_simulate(py::module_& m, py::class_<PyScenario>& cls) {
  py::class_<SimulationEvent>(m, "Event", "One event of a simulation.")
      .def_readonly("t", &SimulationEvent::t, "When, s.")
      .def_property_readonly(
          "kind", [](const SimulationEvent& e) { return to_string(e.kind); },
          "stop, stick, slide, lift_off, jump, vertex, terrain_end, painleve or end_time.")
      .def_readonly("detail", &SimulationEvent::detail, "What happened, in words.")
      .def("__repr__", [](const SimulationEvent& e) {
        return "Event(t=" + std::to_string(e.t) + ", kind='" + std::string(to_string(e.kind)) +
               "', detail='" + e.detail + "')";
      });

  py::class_<PySimulation>(
      m, "Simulation",
      "A simulated motion: samples (every samples_every s and at every event)\n"
      "as arrays, the events, and how it ended.")
      .def_property_readonly(
          "status", [](const PySimulation& s) { return to_string(s.sim->status); },
          "completed, lift_off, jump, vertex, terrain_end, painleve, too_many_stops or no_pose.")
      .def_property_readonly(
          "message", [](const PySimulation& s) { return s.sim->message; }, "How it ended.")
      .def_property_readonly(
          "t",
          [](const PySimulation& s) { return samples<double>(s, [](auto& x) { return x.t; }); },
          "Sample times, s.")
      .def_property_readonly(
          "q",
          [](const PySimulation& s) { return samples<double>(s, [](auto& x) { return x.q; }); },
          "x of foot A, m.")
      .def_property_readonly(
          "v",
          [](const PySimulation& s) { return samples<double>(s, [](auto& x) { return x.v; }); },
          "q̇, m/s (also as qdot).")
      .def_property_readonly(
          "qdot",
          [](const PySimulation& s) { return samples<double>(s, [](auto& x) { return x.v; }); },
          "q̇, m/s.")
      .def_property_readonly(
          "N_A",
          [](const PySimulation& s) {
            return samples<double>(s, [](auto& x) { return x.normal_forces[0]; });
          },
          "Normal force at tip A, N (while stuck: the μ* solution's).")
      .def_property_readonly(
          "N_B",
          [](const PySimulation& s) {
            return samples<double>(s, [](auto& x) { return x.normal_forces[1]; });
          },
          "Normal force at tip B, N.")
      .def_property_readonly(
          "energy",
          [](const PySimulation& s) {
            return samples<double>(s, [](auto& x) { return x.energy; });
          },
          "E = T + m·g·y_G (datum y = 0), J.")
      .def_property_readonly(
          "stuck",
          [](const PySimulation& s) { return samples<bool>(s, [](auto& x) { return x.stuck; }); },
          "The robot is at rest and the static test holds.")
      .def_property_readonly(
          "events", [](const PySimulation& s) { return s.sim->events; }, "The events, in order.")
      .def(
          "to_dict", [](const PySimulation& s) { return to_python(to_json(*s.sim)); },
          "The document of `footing simulate --format json`.")
      .def(
          "animation_svg",
          [](const PySimulation& s, int width) {
            return motion_animation_svg(*s.model, *s.sim, width);
          },
          py::arg("width") = 820,
          "The robot moving through the samples: an animated SVG (plays in a browser).")
      .def("__repr__", [](const PySimulation& s) {
        return "Simulation(" + std::string(to_string(s.sim->status)) + ", " +
               std::to_string(s.sim->samples.size()) + " samples, " +
               std::to_string(s.sim->events.size()) + " events)";
      });

  cls.def(
      "_simulate",
      [](const PyScenario& s, std::optional<double> q0, double v0, double t_end, double every) {
        const Scenario& sc = s.loaded->scenario;
        std::shared_ptr<const Simulation> sim;
        {
          py::gil_scoped_release release;
          sim = std::make_shared<const Simulation>(
              simulate(s.model(), q0.value_or(sc.q), v0, t_end, every, sc.dynamics));
        }
        return PySimulation{s.loaded->model, std::move(sim)};
      },
      py::arg("q0"), py::arg("v0"), py::arg("t_end"), py::arg("samples_every"));
}

}  // namespace footing::python

// footing._footing: the compiled core of the Python package `footing` (docs/python.md). Each
// binding file binds one idea over the public API of include/footing/.
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "footing/error.hpp"

namespace footing::python {

namespace {

PyObject* scenario_error = nullptr;

// ScenarioError(message) with its parts as attributes: source, line (None when unknown), key,
// rule, value (None but for a value a model rejects).
void raise_scenario_error(const char* message, py::object source, py::object line,
                          const std::string& key, const std::string& rule, py::object value) {
  py::object error = py::reinterpret_borrow<py::object>(scenario_error)(message);
  error.attr("source") = std::move(source);
  error.attr("line") = std::move(line);
  error.attr("key") = key;
  error.attr("rule") = rule;
  error.attr("value") = std::move(value);
  PyErr_SetObject(scenario_error, error.ptr());
}

}  // namespace

py::handle scenario_error_type() { return scenario_error; }

void bind_errors(py::module_& m) {
  scenario_error = PyErr_NewExceptionWithDoc(
      "footing.ScenarioError",
      "Bad input in a scenario (a file, YAML text, a dict, an override) or a simulation's\n"
      "arguments. str(error) is the command line's message without its 'footing: ' prefix.\n"
      "Attributes: source (the file or what gave the value; None when not known), line (1-based;\n"
      "None when not known), key (the scenario key or argument), rule (what is allowed), value\n"
      "(the rejected value as text, for a value a model rejects; else None).",
      PyExc_ValueError, nullptr);
  if (scenario_error == nullptr) throw py::error_already_set();
  m.add_object("ScenarioError", py::handle(scenario_error));
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      raise_scenario_error(e.what(), py::str(e.source()),
                           e.line() > 0 ? py::object(py::int_(e.line())) : py::object(py::none()),
                           e.key(), e.rule(), py::none());
    } catch (const SpecError& e) {
      raise_scenario_error(e.what(), py::none(), py::none(), e.field(), e.rule(),
                           py::str(e.value()));
    }
  });
}

}  // namespace footing::python

PYBIND11_MODULE(_footing, m) {
  using namespace footing::python;
  m.doc() = "The compiled core of footing; use the package `footing` (docs/python.md).";
  m.attr("__version__") = FOOTING_VERSION;
  bind_errors(m);
  py::class_<PyScenario> cls(m, "Scenario", "A loaded scenario and its compiled model.");
  bind_scenario(m, cls);
  bind_pose(m, cls);
  bind_sweep(m, cls);
  bind_simulate(m, cls);
}

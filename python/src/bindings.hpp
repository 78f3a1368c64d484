// The pieces the binding files share: the loaded scenario, the Python objects of the results, and
// how footing's errors become Python's.
#pragma once

#include <pybind11/pybind11.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "footing/analysis.hpp"
#include "footing/scenario.hpp"

namespace footing::python {

namespace py = pybind11;

/// Where a scenario came from, so that a changed copy is loaded as the command line loads a
/// file with its --set overrides: a file (read again), YAML text, or the built-in default.
struct Origin {
  std::optional<std::string> file;
  std::optional<std::string> text;
  std::string source;                  ///< names the text in messages
  std::string directory;               ///< resolves the text's relative paths
  std::vector<std::string> overrides;  ///< "KEY=VALUE", VALUE in YAML, as --set takes them
};

/// A loaded scenario and its compiled model, read-only once made; the poses it gives share it.
struct Loaded {
  Origin origin;
  Scenario scenario;
  std::shared_ptr<const Model> model;
};

/// footing.Scenario's compiled part. pose() reuses one workspace (calls hold the GIL).
struct PyScenario {
  std::shared_ptr<const Loaded> loaded;
  std::shared_ptr<Workspace> ws = std::make_shared<Workspace>();
  const Model& model() const { return *loaded->model; }
};

/// One analysis, as pose() returns it: the pose, the statics and the model they belong to.
struct PyPose {
  std::shared_ptr<const Model> model;
  std::shared_ptr<const Analysis> analysis;
};

/// Loads a scenario as load_scenario / load_scenario_text do (throws InputError).
std::shared_ptr<const Loaded> load(Origin origin);

/// A JSON document as Python objects (dict, list, float, int, str, bool, None), key order kept.
py::object to_python(const nlohmann::ordered_json& j);

/// A 2-vector as a tuple (x, y).
py::tuple xy(const Vec2& v);

/// footing.ScenarioError, made in bind_errors.
py::handle scenario_error_type();

void bind_errors(py::module_& m);
void bind_scenario(py::module_& m, py::class_<PyScenario>& cls);
void bind_pose(py::module_& m, py::class_<PyScenario>& cls);
void bind_sweep(py::module_& m, py::class_<PyScenario>& cls);
void bind_simulate(py::module_& m, py::class_<PyScenario>& cls);

}  // namespace footing::python

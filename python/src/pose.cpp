// footing.Pose: one analysis (rest pose, contacts, statics) with attributes named as the keys of
// `footing pose --format json`, its document (to_dict) and its free-body diagram.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>

#include "bindings.hpp"
#include "footing/figures.hpp"
#include "footing/output.hpp"

namespace footing::python {

namespace {

// The statics of a pose (a view of the pose's analysis).
struct PyStatics {
  std::shared_ptr<const Analysis> analysis;
  const Statics& s() const { return *analysis->statics; }
};

py::object opt(const std::optional<double>& v) {
  return v ? py::object(py::float_(*v)) : py::object(py::none());
}
py::object pair(const std::array<Vec2, 2>& v) { return py::make_tuple(xy(v[0]), xy(v[1])); }
py::object pair(const std::optional<std::array<Vec2, 2>>& v) {
  return v ? pair(*v) : py::object(py::none());
}
// μ values as the JSON has them: one number with one coefficient, (μ_A, μ_B) per foot.
py::object mu_value(const Statics& s, const std::array<double, 2>& mu) {
  return s.per_foot ? py::object(py::make_tuple(mu[0], mu[1])) : py::object(py::float_(mu[0]));
}
py::object interval(bool empty, const std::optional<double>& lo, const std::optional<double>& hi) {
  return empty ? py::object(py::none()) : py::object(py::make_tuple(opt(lo), opt(hi)));
}

double finite_q(const PyScenario& s, std::optional<double> q) {
  const double v = q.value_or(s.loaded->scenario.q);
  if (!std::isfinite(v))
    throw std::invalid_argument("q " + std::to_string(v) + ": must be a finite number");
  return v;
}

}  // namespace

py::object to_python(const nlohmann::ordered_json& j) {
  using T = nlohmann::ordered_json::value_t;
  switch (j.type()) {
    case T::null:
    case T::discarded:
      return py::none();
    case T::boolean:
      return py::bool_(j.get<bool>());
    case T::number_integer:
      return py::int_(j.get<std::int64_t>());
    case T::number_unsigned:
      return py::int_(j.get<std::uint64_t>());
    case T::number_float:
      return py::float_(j.get<double>());
    case T::string:
      return py::str(j.get_ref<const std::string&>());
    case T::array: {
      py::list out;
      for (const auto& v : j) out.append(to_python(v));
      return out;
    }
    case T::object: {
      py::dict out;
      for (const auto& [k, v] : j.items()) out[py::str(k)] = to_python(v);
      return out;
    }
    case T::binary:
      break;
  }
  throw std::logic_error("to_python: a JSON value of no Python type");
}

void bind_pose(py::module_& m, py::class_<PyScenario>& cls) {
  py::class_<Contact>(m, "Contact", "One contact between robot and terrain (world frame, m).")
      .def_property_readonly(
          "feature", [](const Contact& c) { return to_string(c.feature); },
          "What touches: A_tip, B_tip, B_leg, A_leg or spine.")
      .def_property_readonly(
          "point", [](const Contact& c) { return xy(c.point_W); }, "(x, y) of the contact, m.")
      .def_property_readonly(
          "normal", [](const Contact& c) { return xy(c.normal_W); },
          "The outward terrain normal (the normalised mean of the two at a vertex).")
      .def_property_readonly(
          "normals",
          [](const Contact& c) {
            return c.normal_count == 2
                       ? py::object(py::make_tuple(xy(c.normals_W[0]), xy(c.normals_W[1])))
                       : py::object(py::none());
          },
          "At a vertex, the (left face, right face) normals; else None.")
      .def_property_readonly(
          "tangent_angle", [](const Contact& c) { return c.tangent_angle; },
          "θ = atan2(t_y, t_x) of the tangent (the normal turned clockwise), rad.")
      .def_property_readonly(
          "on_vertex", [](const Contact& c) { return c.on_vertex; },
          "The point is a vertex of the terrain.")
      .def("__repr__", [](const Contact& c) {
        return "Contact(" + std::string(to_string(c.feature)) + " at (" +
               std::to_string(c.point_W.x()) + ", " + std::to_string(c.point_W.y()) + "))";
      });

  py::class_<LegLoad>(m, "LegLoad", "The load a leg carries from the terrain at the μ* solution.")
      .def_readonly("axial", &LegLoad::axial, "F·y_b, N: compression positive.")
      .def_readonly("lateral", &LegLoad::lateral, "F·x_b, N: towards the nose positive.")
      .def_readonly("hip_moment", &LegLoad::hip_moment,
                    "((p − H) × F)_z, N·m: counter-clockwise positive.")
      .def("__repr__", [](const LegLoad& l) {
        return "LegLoad(axial=" + std::to_string(l.axial) +
               ", lateral=" + std::to_string(l.lateral) +
               ", hip_moment=" + std::to_string(l.hip_moment) + ")";
      });

  py::class_<PyStatics>(m, "Statics",
                        "The forces holding a pose (docs/model.md §4). Forces are the terrain's\n"
                        "on the robot, world frame, N; λ is the internal force along the link\n"
                        "A → B (λ > 0 pushes the feet apart); None where a value does not exist.")
      .def_property_readonly(
          "mu", [](const PyStatics& p) { return mu_value(p.s(), p.s().mu); },
          "The configured static friction: a number, or (μ_A, μ_B) when the feet differ.")
      .def_property_readonly(
          "per_foot", [](const PyStatics& p) { return p.s().per_foot; },
          "μ_A ≠ μ_B: μ values are pairs, μ* a factor on both.")
      .def_property_readonly(
          "vertical_forces",
          [](const PyStatics& p) {
            return p.s().vertical_defined && p.s().particular ? pair(*p.s().particular)
                                                              : py::object(py::none());
          },
          "((F_Ax, F_Ay), (F_Bx, F_By)): the vertical (lever-rule) solution, N; None when x_A =\n"
          "x_B.")
      .def_property_readonly(
          "vertical_mu_required",
          [](const PyStatics& p) { return opt(p.s().vertical_mu_required); },
          "The friction the vertical solution needs (max over both contacts); None when it does\n"
          "not exist or a force pulls.")
      .def_property_readonly(
          "mu_star",
          [](const PyStatics& p) {
            return p.s().mu_star ? mu_value(p.s(), *p.s().mu_star) : py::object(py::none());
          },
          "μ*: the least friction at which equilibrium exists (a pair per foot); None when no\n"
          "friction gives equilibrium.")
      .def_property_readonly(
          "mu_star_attained", [](const PyStatics& p) { return p.s().mu_star_attained; },
          "Equilibrium exists at μ* itself (not only approached).")
      .def_property_readonly(
          "lambda_at_mu_star", [](const PyStatics& p) { return opt(p.s().lambda_at_mu_star); },
          "The least squeeze λ at μ*, N.")
      .def_property_readonly(
          "mu_star_forces", [](const PyStatics& p) { return pair(p.s().mu_star_forces); },
          "((F_Ax, F_Ay), (F_Bx, F_By)) at μ*, N.")
      .def_property_readonly(
          "feasible", [](const PyStatics& p) { return p.s().feasible; },
          "Equilibrium exists at the configured μ: the pose holds.")
      .def_property_readonly(
          "lambda_interval",
          [](const PyStatics& p) {
            return interval(p.s().interval_empty, p.s().lambda_lo, p.s().lambda_hi);
          },
          "(λ_lo, λ_hi): the internal forces giving equilibrium at the configured μ, N (None at\n"
          "an open end); None when empty.")
      .def_property_readonly(
          "support_interval",
          [](const PyStatics& p) {
            const auto& si = p.s().support_interval;
            return si ? interval(false, si->lo, si->hi) : py::object(py::none());
          },
          "(lo, hi): the CoM positions along world x (for gravity −y) with equilibrium, m (None\n"
          "at an open end); None when empty.")
      .def_property_readonly(
          "margin", [](const PyStatics& p) { return opt(p.s().margin); },
          "Signed distance of x_G to the nearer end of the support interval, m (negative\n"
          "outside, inf when no end is finite); None when the interval is empty.")
      .def_property_readonly(
          "legs",
          [](const PyStatics& p) {
            return p.s().legs ? py::object(py::make_tuple((*p.s().legs)[0], (*p.s().legs)[1]))
                              : py::object(py::none());
          },
          "(leg A, leg B) LegLoad at the μ* solution; None when there is none.")
      .def_property_readonly(
          "dV", [](const PyStatics& p) { return opt(p.analysis->dV); },
          "V′ = m·g·dy_G/dq, N; None where the pose is not differentiable in q.")
      .def_property_readonly(
          "d2V", [](const PyStatics& p) { return opt(p.analysis->d2V); },
          "V″ = m·g·d²y_G/dq², N/m; None likewise.")
      .def_property_readonly(
          "critical_tilt",
          [](const PyStatics& p) {
            return py::make_tuple(opt(p.s().critical_tilt_down), opt(p.s().critical_tilt_up));
          },
          "(down, up): the largest clockwise (nose down) and counter-clockwise rotations of the\n"
          "terrain keeping equilibrium, rad; None where every rotation up to π/2 does, or the\n"
          "pose does not hold.");

  py::class_<PyPose>(m, "Pose",
                     "The analysis at one q: the rest pose, its contacts and statics. Attributes\n"
                     "are named as the keys of `footing pose --format json`; to_dict() is that\n"
                     "document. World frame (x right, y up), m and rad. Pose attributes are None\n"
                     "when there is no pose.")
      .def_property_readonly(
          "q", [](const PyPose& p) { return p.analysis->pose.q; }, "x of foot A, m.")
      .def_property_readonly(
          "status", [](const PyPose& p) { return to_string(p.analysis->pose.status); },
          "'ok' or 'no_pose'.")
      .def_property_readonly(
          "ok", [](const PyPose& p) { return p.analysis->pose.status == PoseStatus::ok; },
          "There is a rest pose.")
      .def_property_readonly(
          "message", [](const PyPose& p) { return describe(p.analysis->pose); },
          "'ok', or why there is no pose.")
      .def_property_readonly(
          "pitch",
          [](const PyPose& p) {
            return p.analysis->pose.status == PoseStatus::ok
                       ? py::object(py::float_(p.analysis->pose.pitch))
                       : py::object(py::none());
          },
          "β: from world x to the spine, counter-clockwise (nose up > 0), rad.")
      .def_property_readonly(
          "com",
          [](const PyPose& p) {
            return p.analysis->pose.status == PoseStatus::ok
                       ? py::object(xy(p.analysis->pose.com_W))
                       : py::object(py::none());
          },
          "(x, y) of the centre of mass G, m.")
      .def_property_readonly(
          "hips",
          [](const PyPose& p) {
            const Pose& q = p.analysis->pose;
            return q.status == PoseStatus::ok
                       ? py::object(py::make_tuple(xy(q.hips_W[0]), xy(q.hips_W[1])))
                       : py::object(py::none());
          },
          "((x, y) of hip H1, (x, y) of hip H2), m.")
      .def_property_readonly(
          "feet",
          [](const PyPose& p) {
            const Pose& q = p.analysis->pose;
            return q.status == PoseStatus::ok
                       ? py::object(py::make_tuple(xy(q.feet_W[0]), xy(q.feet_W[1])))
                       : py::object(py::none());
          },
          "((x, y) of tip A, (x, y) of tip B), m.")
      .def_property_readonly(
          "contacts",
          [](const PyPose& p) {
            const Pose& q = p.analysis->pose;
            return q.status == PoseStatus::ok ? py::make_tuple(q.contacts[0], q.contacts[1])
                                              : py::tuple();
          },
          "(foot A's contact, the second contact); () when there is no pose.")
      .def_property_readonly(
          "body_contact", [](const PyPose& p) { return p.analysis->pose.body_contact; },
          "The body (spine, hips, leg A's side) touches the terrain.")
      .def_property_readonly(
          "seed_case",
          [](const PyPose& p) {
            const SeedCase c = p.analysis->pose.seed_case;
            return c == SeedCase::none || p.analysis->pose.status != PoseStatus::ok
                       ? py::object(py::none())
                       : py::object(py::str(std::string(to_string(c))));
          },
          "The seed's zig-zag case (same_face, valley, ridge, face_gap, gap_gap) or None.")
      .def_property_readonly(
          "statics",
          [](const PyPose& p) {
            return p.analysis->statics ? py::cast(PyStatics{p.analysis}) : py::object(py::none());
          },
          "The forces holding the pose (Statics); None when there is no pose.")
      .def(
          "to_dict", [](const PyPose& p) { return to_python(to_json(*p.model, *p.analysis)); },
          "The document of `footing pose --format json` (docs/cli.md): the same keys and values.")
      .def(
          "svg",
          [](const PyPose& p, int width) {
            return free_body_diagram_svg(*p.model, *p.analysis, width);
          },
          py::arg("width") = 820, "The free-body diagram as SVG text (width in px).")
      .def("_repr_svg_",
           [](const PyPose& p) { return free_body_diagram_svg(*p.model, *p.analysis); })
      .def("__repr__", [](const PyPose& p) {
        const Pose& q = p.analysis->pose;
        std::string s = "Pose(q=" + std::to_string(q.q) + ", " + std::string(to_string(q.status));
        if (q.status == PoseStatus::ok) s += ", pitch=" + std::to_string(q.pitch);
        if (p.analysis->statics && p.analysis->statics->mu_star)
          s += ", mu_star=" + std::to_string(p.analysis->statics->mu_star_factor.value_or(NAN));
        return s + ")";
      });

  cls.def(
      "pose",
      [](PyScenario& s, std::optional<double> q) {
        auto a = std::make_shared<const Analysis>(analyze(s.model(), *s.ws, finite_q(s, q)));
        return PyPose{s.loaded->model, std::move(a)};
      },
      py::arg("q") = py::none(),
      "The full analysis at q (x of foot A, m; default: the scenario's q), as `footing pose`\n"
      "computes it: a footing.Pose.\n\n"
      "Attributes (world frame: x right, y up; m, rad, N): q, status ('ok' or 'no_pose'),\n"
      "message, pitch (β, nose up > 0), com, hips, feet ((x, y) pairs), contacts (Contact:\n"
      "feature, point, normal, normals, tangent_angle, on_vertex), body_contact, seed_case and\n"
      "statics (Statics: mu, mu_star, mu_star_attained, lambda_at_mu_star, mu_star_forces,\n"
      "vertical_forces, vertical_mu_required, feasible, lambda_interval, support_interval,\n"
      "margin, legs, dV, d2V, critical_tilt). pose.to_dict() is the document of\n"
      "`footing pose --format json`, the same keys and values; in Jupyter a pose shows its\n"
      "free-body diagram.");
  cls.def(
      "_analyze_each",
      [](PyScenario& s, py::array_t<double, py::array::c_style | py::array::forcecast> q) {
        long ok = 0;
        const double* v = q.data();
        for (py::ssize_t i = 0; i < q.size(); ++i)
          ok += analyze(s.model(), *s.ws, v[i]).pose.status == PoseStatus::ok;
        return ok;
      },
      py::arg("q"),
      "Runs pose()'s analysis at each q in one call and returns how many have a pose: what\n"
      "pose() costs without its Python call and result (bench/python_sweep.py).");
  cls.def(
      "_draw",
      [](PyScenario& s, std::optional<double> q, int width) {
        const Analysis a = analyze(s.model(), *s.ws, finite_q(s, q));
        return free_body_diagram_svg(s.model(), a, width);
      },
      py::arg("q") = py::none(), py::arg("width") = 820);
}

}  // namespace footing::python

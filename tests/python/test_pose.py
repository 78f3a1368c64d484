"""Scenario.pose against `footing pose --format json`: every example, the same document."""

import math

import footing
import pytest

from conftest import cli_json


def places(s):
    """The scenario's own q and two more, one of them a period away where the terrain has one."""
    lo, hi = s.period()
    return [s.q, lo + 0.37 * (hi - lo), lo + 0.81 * (hi - lo)]


def test_every_examples_pose_is_the_command_lines_document(example):
    s = footing.Scenario.from_file(example)
    for q in places(s):
        assert s.pose(q).to_dict() == cli_json("pose", example, "--q", repr(q), "--format", "json")


def test_attributes_are_the_documents_values(example):
    s = footing.Scenario.from_file(example)
    for q in places(s):
        p = s.pose(q)
        d = p.to_dict()
        assert (p.q, p.status, p.message) == (d["q"], d["status"], d["message"])
        assert p.body_contact == d["body_contact"] and p.seed_case == d["seed_case"]
        if d["pose"] is None:
            assert p.pitch is None and p.statics is None and p.contacts == ()
            continue
        assert p.pitch == d["pose"]["pitch"]
        assert list(p.com) == d["pose"]["com"]
        assert [list(h) for h in p.hips] == d["pose"]["hips"]
        assert [list(f) for f in p.feet] == d["pose"]["feet"]
        for c, e in zip(p.contacts, d["contacts"]):
            assert (c.feature, list(c.point), list(c.normal)) == (e["feature"], e["point"],
                                                                  e["normal"])
            assert (c.tangent_angle, c.on_vertex) == (e["tangent_angle"], e["on_vertex"])
            assert (None if c.normals is None else [list(n) for n in c.normals]) == e.get("normals")
        st, e = p.statics, d["statics"]
        listed = lambda v: None if v is None else [list(x) if isinstance(x, tuple) else x for x in v]
        assert st.mu_star == (tuple(e["mu_star"]) if isinstance(e["mu_star"], list)
                              else e["mu_star"])
        assert st.vertical_mu_required == e["vertical"]["mu_required"]
        assert listed(st.vertical_forces) == e["vertical"]["forces"]
        assert listed(st.mu_star_forces) == e["mu_star_forces"]
        assert (st.lambda_at_mu_star, st.mu_star_attained) == (e["lambda_at_mu_star"],
                                                               e["mu_star_attained"])
        assert st.feasible == e["feasible"]
        assert listed(st.lambda_interval) == e["lambda_interval"]
        assert listed(st.support_interval) == e["support_interval"]
        if e["margin_unbounded"]:
            assert st.margin == math.inf
        else:
            assert st.margin == e["margin"]
        legs = None if st.legs is None else [
            {"axial": l.axial, "lateral": l.lateral, "hip_moment": l.hip_moment} for l in st.legs]
        assert legs == e["legs"]
        assert (st.dV, st.d2V, list(st.critical_tilt)) == (e["dV"], e["d2V"], e["critical_tilt"])


def test_default_q_is_the_scenarios_and_the_default_scenario_is_the_command_lines():
    s = footing.Scenario()
    assert s.pose().to_dict() == cli_json("pose", "--format", "json")


def test_a_built_in_case_is_its_example_file():
    from conftest import EXAMPLES
    import os

    for path in EXAMPLES:
        name = os.path.basename(path)[:-5]
        a, b = footing.Scenario.builtin(name), footing.Scenario.from_file(path)
        assert a.pose().to_dict() == b.pose().to_dict()
    with pytest.raises(ValueError, match="sinusoid"):
        footing.Scenario.builtin("moon")


def test_keywords_dicts_yaml_and_overrides_load_the_same_scenario(tmp_path):
    d = {"q": 0.1, "robot": {"spine_length": 0.3, "leg_lengths": [0.1, 0.12]},
         "terrain": {"type": "sinusoid", "amplitude": 0.02, "period": 0.4}}
    text = ("q: 0.1\nrobot: {spine_length: 0.3, leg_lengths: [0.1, 0.12]}\n"
            "terrain: {type: sinusoid, amplitude: 0.02, period: 0.4}\n")
    (tmp_path / "s.yaml").write_text(text)
    expected = cli_json("pose", tmp_path / "s.yaml", "--format", "json")
    for s in (footing.Scenario(**d), footing.Scenario.from_dict(d), footing.Scenario.from_yaml(text),
              footing.Scenario.from_file(tmp_path / "s.yaml"),
              footing.Scenario(**{"q": 0.1, "robot.spine_length": 0.3, "robot.leg_lengths": [0.1, 0.12],
                                  "terrain.type": "sinusoid", "terrain.amplitude": 0.02,
                                  "terrain.period": 0.4})):
        assert s.pose().to_dict() == expected
    changed = footing.Scenario.from_yaml(text).with_(**{"robot.leg_lengths[1]": 0.15, "robot.mass": 2})
    assert changed.overrides == ["robot.leg_lengths[1]=0.15", "robot.mass=2"]
    assert changed.leg_lengths == (0.1, 0.15) and changed.mass == 2
    assert changed.pose().to_dict() == cli_json(
        "pose", tmp_path / "s.yaml", "--set", "robot.leg_lengths[1]=0.15", "--set", "robot.mass=2",
        "--format", "json")
    # The original is unchanged.
    assert footing.Scenario.from_yaml(text).leg_lengths == (0.1, 0.12)


def test_draw_is_the_command_lines_diagram(tmp_path):
    from conftest import EXAMPLES, run_cli

    path = EXAMPLES[0]
    s = footing.Scenario.from_file(path)
    run_cli("draw", path, "--q", repr(s.q), "--out", tmp_path / "d.svg")
    drawing = s.draw()
    assert drawing == (tmp_path / "d.svg").read_text()
    assert drawing._repr_svg_() == drawing == s.pose()._repr_svg_()
    assert drawing.startswith("<svg") or drawing.startswith("<?xml")


def test_a_non_finite_q_is_refused():
    with pytest.raises(ValueError, match="finite"):
        footing.Scenario().pose(float("nan"))

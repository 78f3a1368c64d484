"""Bad input raises footing.ScenarioError with the command line's message, key and line: the
kinds of bad input the command line's own tests use (tests/cli/cli_test.cpp)."""

import footing
import pytest

from conftest import run_cli


def cli_message(*args):
    code, out, err = run_cli(*args, check=False)
    assert code == 2 and out == "", err
    assert err.startswith("footing: ") and err.endswith("\n") and err.count("\n") == 1
    return err[len("footing: "):-1]


FILES = {
    "unknown.yaml": "robot:\n  spine_lenght: 0.3\n",
    "type.yaml": "robot:\n  mass: heavy\n",
    "range.yaml": "\nrobot:\n  mass: -1\n",
    "malformed.yaml": "robot: [1, 2\n",
    "csv.yaml": "terrain:\n  type: polyline\n  file: bad.csv\n",
    "not_a_map.yaml": "- 1\n- 2\n",
}
# File cases: (file, what the message mentions, the key, the line).
FILE_CASES = [
    ("unknown.yaml", "spine_length", "robot.spine_lenght", 2),
    ("type.yaml", "robot.mass", "robot.mass", 2),
    ("range.yaml", ":3: robot.mass", "robot.mass", 3),
    ("malformed.yaml", "malformed.yaml", None, None),
    ("csv.yaml", "bad.csv:3", None, None),
    ("not_a_map.yaml", "YAML map", "file", 1),
]


@pytest.fixture
def files(tmp_path):
    for name, text in FILES.items():
        (tmp_path / name).write_text(text)
    (tmp_path / "bad.csv").write_text("x,y\n0,0\n1,zero\n")
    return tmp_path


@pytest.mark.parametrize("name,mention,key,line", FILE_CASES, ids=[c[0] for c in FILE_CASES])
def test_a_bad_file_is_the_command_lines_message(files, name, mention, key, line):
    path = files / name
    expected = cli_message("pose", path)
    with pytest.raises(footing.ScenarioError) as e:
        footing.Scenario.from_file(path)
    assert str(e.value) == expected and mention in expected
    assert isinstance(e.value, ValueError)
    if key is not None:
        assert e.value.key == key and e.value.line == line
    assert e.value.source is not None
    # The same text given as YAML names its source in the same words.
    with pytest.raises(footing.ScenarioError) as t:
        footing.Scenario.from_yaml(path.read_text(), source=str(path), directory=files)
    assert str(t.value) == expected


def test_an_unreadable_file():
    expected = cli_message("pose", "/nonexistent/scenario.yaml")
    with pytest.raises(footing.ScenarioError) as e:
        footing.Scenario.from_file("/nonexistent/scenario.yaml")
    assert str(e.value) == expected and "cannot be read" in expected
    assert e.value.key == "file" and e.value.line is None


# Override cases: (--set KEY=VALUE as the command line takes it, the same as with_ takes it,
# what the message mentions).
SET_CASES = [
    ("robot.leg_lengths=[0.1]", {"robot.leg_lengths": [0.1]}, "robot.leg_lengths"),
    ("robot.leg_lengths=[0.1,5]", {"robot.leg_lengths": "[0.1,5]"}, "limits"),
    ("terrain.type=moon", {"terrain.type": "moon"}, "unknown terrain type"),
    ("terrain.radius=0.1", {"terrain.radius": 0.1}, "does not apply"),
    ("robot.friction.kinetic=0.9", {"robot.friction.kinetic": 0.9}, "kinetic"),
    ("gravity=.nan", {"gravity": float("nan")}, "gravity"),
    ("robot.mass=0", {"robot.mass": 0}, "robot.mass"),
    ("robot.mas=1", {"robot.mas": 1}, "did you mean"),
]


@pytest.mark.parametrize("arg,changes,mention", SET_CASES, ids=[c[0] for c in SET_CASES])
def test_a_bad_override_is_the_command_lines_message(arg, changes, mention):
    expected = cli_message("pose", "--set", arg)
    with pytest.raises(footing.ScenarioError) as e:
        footing.Scenario().with_(**changes)
    assert str(e.value) == expected and mention in expected
    assert e.value.key == arg.split("=")[0].split("[")[0] or e.value.key in expected
    assert e.value.source == f"--set {arg}"


def test_a_bad_keyword_or_dict_names_its_key():
    with pytest.raises(footing.ScenarioError) as e:
        footing.Scenario(robot={"mass": -1})
    assert e.value.key == "robot.mass" and "must be > 0" in str(e.value)
    assert str(e.value).startswith("keyword arguments:")
    with pytest.raises(footing.ScenarioError) as e:
        footing.Scenario.from_dict({"terrain": {"type": "moon"}})
    assert e.value.key == "terrain.type" and str(e.value).startswith("dict:")


def test_bad_simulation_arguments_are_scenario_errors():
    s = footing.Scenario.builtin("dynamics_sinusoid")
    with pytest.raises(footing.ScenarioError) as e:
        s.simulate(t_end=float("inf"))
    assert e.value.key == "t_end" and "finite" in e.value.rule
    with pytest.raises(footing.ScenarioError) as e:
        s.with_(**{"dynamics.rtol": -1})
    assert str(e.value) == cli_message("simulate", "--t-end", "1", "--set", "dynamics.rtol=-1")

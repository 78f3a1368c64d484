"""Scenario.sweep and Scenario.map against `footing sweep` and `footing map` (.npy, bit for bit),
for any thread count, and the arguments they refuse."""

import footing
import numpy as np
import pytest

from conftest import EXAMPLES, assert_table_is_npy, cli_npy, same_bits


def period_range(s, count):
    lo, hi = s.period()
    return (lo, hi, count)


def test_every_examples_sweep_is_the_command_lines_npy(example, tmp_path):
    s = footing.Scenario.from_file(example)
    lo, hi, n = period_range(s, 301)
    npy = cli_npy(tmp_path, "sweep", example, "--q", f"{lo!r}:{hi!r}:{n}")
    assert_table_is_npy(s.sweep((lo, hi, n)), npy)


def test_chosen_columns_are_the_command_lines_in_their_order(tmp_path):
    path = EXAMPLES[0]
    s = footing.Scenario.from_file(path)
    columns = ["mu_star_A", "q", "status", "feasible", "margin", "contact_B_feature", "seed_case"]
    npy = cli_npy(tmp_path, "sweep", path, "--q", "-0.2:0.5:257", "--columns", ",".join(columns))
    table = s.sweep("-0.2:0.5:257", columns=columns)
    assert list(table) == columns
    assert_table_is_npy(table, npy)
    assert_table_is_npy(s.sweep((-0.2, 0.5, 257), columns=",".join(columns)), npy)


def test_a_list_of_q_gives_the_rows_of_those_q():
    s = footing.Scenario.builtin("sinusoid")
    q = np.array([0.3, -0.1, 0.05, 0.05, 1.7])
    table = s.sweep(q, columns=["q", "pitch", "mu_star_A"])
    assert same_bits(table["q"], q)
    for k, x in enumerate(q):
        p = s.pose(x)
        assert table["pitch"][k] == p.pitch and table["mu_star_A"][k] == p.statics.mu_star
    # A range's q are Range's own doubles, which linspace need not reproduce to the last bit.
    assert same_bits(s.sweep((0.0, 0.4, 7), columns=["q"])["q"],
                     footing._footing._range_values(0.0, 0.4, 7))


@pytest.mark.parametrize("name", ["sinusoid", "zigzag_valley", "cylinders_case2", "step"])
def test_the_same_bits_for_1_2_and_7_threads_and_any_block(name):
    s = footing.Scenario.builtin(name)
    r = period_range(s, 2001)
    one = s.sweep(r, threads=1)
    for threads, block in ((2, 256), (7, 256), (7, 1), (2, 1000)):
        other = s.sweep(r, threads=threads, block=block)
        for column in one:
            a, b = one[column], other[column]
            assert same_bits(a, b) if a.dtype.kind == "f" else np.array_equal(a, b), column


def test_progress_is_told_between_blocks_and_its_error_stops_the_sweep():
    s = footing.Scenario.builtin("sinusoid")
    seen = []
    s.sweep((0, 0.4, 1000), columns=["q"], progress=lambda done, total: seen.append((done, total)),
            block=100, threads=1)
    assert seen and seen[-1] == (1000, 1000)
    assert all(t == 1000 for _, t in seen) and [d for d, _ in seen] == sorted(d for d, _ in seen)

    def stop(done, total):
        raise RuntimeError("stop here")

    with pytest.raises(RuntimeError, match="stop here"):
        s.sweep((0, 0.4, 100000), columns=["q"], progress=stop, block=100)


def test_bad_arguments_say_what_is_allowed():
    s = footing.Scenario()
    with pytest.raises(ValueError, match="COUNT"):
        s.sweep((0.0, 1.0, 0))
    with pytest.raises(ValueError, match="FROM:TO:COUNT"):
        s.sweep("0:1")
    with pytest.raises(ValueError, match="no column 'pich'"):
        s.sweep((0, 1, 5), columns=["q", "pich"])
    with pytest.raises(ValueError, match="names a column twice"):
        s.sweep((0, 1, 5), columns=["q", "pitch", "q"])
    with pytest.raises(ValueError, match="threads"):
        s.sweep((0, 1, 5), threads=-1)
    with pytest.raises(ValueError, match="one-dimensional"):
        s.sweep(np.zeros((2, 2)))


def test_map_is_the_command_lines_map(tmp_path):
    path = [p for p in EXAMPLES if p.endswith("zigzag_valley.yaml")][0]
    s = footing.Scenario.from_file(path)
    npy = cli_npy(tmp_path, "map", path, "--q", "0.2:0.45:31", "--vary",
                  "robot.leg_lengths[1]=0.08:0.16:9")
    m = s.map((0.2, 0.45, 31), "robot.leg_lengths[1]", "0.08:0.16:9", threads=2)
    assert m["mu_star"].shape == (9, 31) and m.key == "robot.leg_lengths[1]"
    grid = lambda a: a.reshape(9, 31)
    assert same_bits(grid(npy["robot.leg_lengths[1]"])[:, 0], m["values"])
    assert same_bits(grid(npy["q"])[0], m["q"])
    for name in ("mu_star", "margin", "vertical_mu_required"):
        # The .npy file writes a missing number as NaN, as the map's arrays hold it.
        assert same_bits(grid(npy[name]), m[name]), name
    assert np.array_equal(grid(npy["feasible"]), m["feasible"])
    assert np.array_equal(grid(np.char.decode(npy["status"], "ascii")) == "ok", m["ok"])


def test_a_bad_map_value_is_the_command_lines_error():
    s = footing.Scenario()
    with pytest.raises(footing.ScenarioError) as e:
        s.map((0, 0.1, 3), "robot.mass", (-1, 2, 2))
    assert str(e.value) == "values robot.mass=-1: robot.mass: robot.mass = -1: must be > 0"
    assert e.value.key == "robot.mass"
    with pytest.raises(footing.ScenarioError, match="did you mean 'robot.mass'"):
        s.map((0, 0.1, 3), "robot.mas", (1, 2, 2))

"""footing.plot draws what its results hold: each function returns the Axes it drew on."""

import matplotlib

matplotlib.use("Agg")

import footing  # noqa: E402
import footing.plot  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def low_friction_sinusoid():
    return footing.Scenario.builtin("sinusoid").with_(**{"robot.friction.static": 0.2,
                                                          "robot.friction.kinetic": 0.1})


def test_friction_draws_mu_star_the_configured_mu_and_shades_where_it_holds():
    s = low_friction_sinusoid()
    ax = footing.plot.friction(s, (0.0, 0.4, 401))
    table = s.sweep((0.0, 0.4, 401), columns=["q", "mu_star_A", "feasible"])
    lines = {l.get_label(): l for l in ax.get_lines()}
    assert np.array_equal(lines["μ*"].get_ydata(), table["mu_star_A"], equal_nan=True)
    assert np.all(np.asarray(lines["μ = 0.2"].get_ydata()) == 0.2)
    # One shaded span per run of holding q, each covering exactly those samples.
    holds = table["feasible"]
    runs = np.count_nonzero(np.diff(np.concatenate(([0], holds.astype(int), [0]))) == 1)
    spans = [(p.get_xy()[:, 0].min(), p.get_xy()[:, 0].max()) for p in ax.patches]
    assert runs >= 2 and len(spans) == runs
    covered = np.zeros(len(holds), dtype=bool)
    for x0, x1 in spans:
        inside = (table["q"] >= x0) & (table["q"] <= x1)
        assert holds[inside].all()
        covered |= inside
    assert np.array_equal(covered, holds)
    plt.close("all")


def test_terrain_and_robot_draw_the_outline_and_the_pose():
    s = footing.Scenario.builtin("cylinders_case2")
    ax = footing.plot.terrain(s, (-0.1, 0.4))
    x, y = s.outline(-0.1, 0.4)
    assert any(np.array_equal(l.get_xdata(), x) and np.array_equal(l.get_ydata(), y)
               for l in ax.get_lines())
    p = s.pose()
    ax = footing.plot.robot(p, s)
    lines = {l.get_label(): l for l in ax.get_lines()}
    (h1, h2), (fa, fb) = p.hips, p.feet
    assert np.array_equal(lines["spine"].get_xydata(), [h1, h2])
    assert np.array_equal(lines["leg A"].get_xydata(), [h1, fa])
    assert np.array_equal(lines["leg B"].get_xydata(), [h2, fb])
    assert np.array_equal(lines["centre of mass"].get_xydata(), [p.com])
    plt.close("all")


def test_heat_map_shows_mu_star_with_its_contour_at_mu():
    s = footing.Scenario.builtin("zigzag_valley")
    m = s.map((0.2, 0.45, 26), "robot.leg_lengths[1]", (0.08, 0.16, 9))
    ax = footing.plot.heat_map(m, mu=0.3)
    mesh = ax.collections[0]
    assert np.array_equal(np.ma.filled(mesh.get_array(), np.nan).reshape(m["mu_star"].shape),
                          m["mu_star"], equal_nan=True)
    assert len(ax.collections) > 1  # the contour
    plt.close("all")

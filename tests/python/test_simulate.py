"""Scenario.simulate against `footing simulate --format json`."""

import footing
import numpy as np

from conftest import EXAMPLES, cli_json


def test_every_dynamics_example_is_the_command_lines_simulation():
    for path in [p for p in EXAMPLES if "dynamics_" in p]:
        s = footing.Scenario.from_file(path)
        sim = s.simulate(None, 0.0, 1.5, 0.05)
        doc = cli_json("simulate", path, "--t-end", "1.5", "--samples-every", "0.05",
                       "--format", "json")
        assert sim.to_dict() == doc
        samples = doc["samples"]
        assert np.array_equal(sim.t, [x["t"] for x in samples])
        assert np.array_equal(sim.q, [x["q"] for x in samples])
        assert np.array_equal(sim.qdot, sim.v) and len(sim.v) == len(samples)
        assert [(e.t, e.kind, e.detail) for e in sim.events] == [
            (e["t"], e["kind"], e["detail"]) for e in doc["events"]]
        assert sim.status == doc["status"]


def test_a_slide_on_a_slope_keeps_its_energy_without_friction():
    s = footing.Scenario(terrain={"type": "slope", "angle_deg": 25},
                         robot={"friction": {"static": 0.0, "kinetic": 0.0}})
    sim = s.simulate(0.0, 0.0, 0.5, 0.01)
    assert sim.status == "completed" and len(sim.t) >= 51
    # Sliding down a slope of 25° with no friction: q̈ = g sin θ cos θ along x, from rest.
    g, theta = s.gravity, np.radians(25)
    expected = -0.5 * g * np.sin(theta) * np.cos(theta) * sim.t ** 2
    assert np.allclose(sim.q, expected, atol=1e-8)
    assert np.ptp(sim.energy) <= 1e-8 * s.weight

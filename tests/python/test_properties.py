"""Property tests over random robots and terrains (hypothesis): equilibrium of every reported
force pair, μ* against the vertical solution and the λ interval, and a sweep against its poses
one by one."""

import math

import footing
import numpy as np
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

# Equilibrium residuals relative to m·g (tests/support/tolerances.hpp: 1e-9).
EQUILIBRIUM = 1e-9

robots = st.fixed_dictionaries({
    "spine_length": st.floats(0.12, 0.5),
    "leg_lengths": st.tuples(st.floats(0.04, 0.2), st.floats(0.04, 0.2)).map(list),
    "mass": st.floats(0.2, 5.0),
    "com_offset": st.tuples(st.floats(-0.05, 0.05), st.floats(-0.03, 0.03)).map(list),
    "friction": st.floats(0.05, 1.5).flatmap(
        lambda mu: st.fixed_dictionaries({"static": st.just(mu),
                                          "kinetic": st.floats(0.0, 1.0).map(lambda k: k * mu)})),
})
terrains = st.one_of(
    st.fixed_dictionaries({"type": st.just("slope"), "angle_deg": st.floats(-35, 35)}),
    st.fixed_dictionaries({"type": st.just("sinusoid"), "amplitude": st.floats(0.002, 0.04),
                           "period": st.floats(0.15, 0.9), "phase_deg": st.floats(0, 360),
                           "offset": st.floats(-0.02, 0.05)}),
    st.fixed_dictionaries({"type": st.just("zigzag"), "angle_deg": st.floats(5, 50),
                           "half_base": st.floats(0.03, 0.2), "gap": st.floats(0.0, 0.15)}),
    st.fixed_dictionaries({"type": st.just("cylinders"), "radius": st.floats(0.01, 0.1),
                           "gap": st.floats(0.0, 0.2)}),
)


def scenario_or_reject(robot, terrain):
    try:
        return footing.Scenario(robot=robot, terrain=terrain)
    except footing.ScenarioError:
        assume(False)


def residual(s, pose, forces):
    """max(|F_A + F_B + W|, |moment about G| / ℓ) / (m·g): docs/model.md §4's equilibrium."""
    w = s.weight
    (fax, fay), (fbx, fby) = forces
    pa, pb = pose.contacts[0].point, pose.contacts[1].point
    gx, gy = pose.com
    force = math.hypot(fax + fbx, fay + fby - w)
    moment = ((pa[0] - gx) * fay - (pa[1] - gy) * fax) + ((pb[0] - gx) * fby - (pb[1] - gy) * fbx)
    length = max(math.hypot(pa[0] - gx, pa[1] - gy), math.hypot(pb[0] - gx, pb[1] - gy),
                 math.hypot(pa[0] - pb[0], pa[1] - pb[1]), 1e-300)
    return max(force, abs(moment) / length) / w


def inside(value, interval, slack):
    lo, hi = interval
    return (lo is None or value >= lo - slack) and (hi is None or value <= hi + slack)


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.filter_too_much])
@given(robots, terrains, st.floats(-0.5, 0.5))
def test_statics_of_random_poses(robot, terrain, q):
    s = scenario_or_reject(robot, terrain)
    p = s.pose(q)
    assume(p.ok)
    st_ = p.statics
    for forces in (st_.vertical_forces, st_.mu_star_forces):
        if forces is not None:
            assert residual(s, p, forces) <= EQUILIBRIUM
    mu = s.mu[0]
    if st_.mu_star is not None and st_.vertical_mu_required is not None:
        # The vertical solution is one equilibrium: μ* is the least friction of them all.
        assert st_.mu_star <= st_.vertical_mu_required * (1 + 1e-12) + 1e-15
    if st_.mu_star is not None and st_.mu_star_attained and st_.mu_star <= mu:
        assert st_.feasible and st_.lambda_interval is not None
        assert inside(st_.lambda_at_mu_star, st_.lambda_interval, EQUILIBRIUM * s.weight)
    if st_.mu_star is not None and st_.mu_star > mu * (1 + 1e-12):
        assert not st_.feasible


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.filter_too_much])
@given(robots, terrains, st.lists(st.floats(-0.5, 0.5), min_size=1, max_size=40),
       st.sampled_from([1, 2, 7]))
def test_a_sweep_is_its_poses_one_by_one(robot, terrain, qs, threads):
    s = scenario_or_reject(robot, terrain)
    table = s.sweep(qs, threads=threads, block=7)
    for k, q in enumerate(qs):
        p = s.pose(q)
        assert table["q"][k] == q and table["status"][k] == p.status
        if not p.ok:
            assert math.isnan(table["pitch"][k])
            continue
        st_ = p.statics
        nan = lambda v: math.nan if v is None else v
        expected = {
            "pitch": p.pitch, "com_x": p.com[0], "com_y": p.com[1],
            "contact_B_x": p.contacts[1].point[0], "contact_B_y": p.contacts[1].point[1],
            "vertical_mu_required": nan(st_.vertical_mu_required),
            "mu_star_A": nan(st_.mu_star), "lambda_at_mu_star": nan(st_.lambda_at_mu_star),
            "lambda_lo": nan(st_.lambda_interval and st_.lambda_interval[0]),
            "lambda_hi": nan(st_.lambda_interval and st_.lambda_interval[1]),
            "margin": nan(st_.margin), "dV": nan(st_.dV), "d2V": nan(st_.d2V),
            "tilt_down": nan(st_.critical_tilt[0]), "tilt_up": nan(st_.critical_tilt[1]),
        }
        for column, value in expected.items():
            got = table[column][k]
            assert (math.isnan(got) and math.isnan(value)) or got == value, column
        assert table["feasible"][k] == st_.feasible
        assert table["body_contact"][k] == p.body_contact
        assert table["contact_B_feature"][k] == p.contacts[1].feature
        assert table["seed_case"][k] == (p.seed_case or "")

#!/usr/bin/python3
"""The sweep one pose at a time with scipy.optimize: the way it is usually written.

For each q, in a Python loop:

- the rest pose: foot A's tip at (q, h(q)); the pitch beta at which tip B meets the terrain is the
  root of r(beta) = y_B(beta) - h(x_B(beta)), found by scipy.optimize.brentq over footing's pitch
  window (theta_A - pi/2, theta_A + pi/2). On the terrains modelled here (sinusoid, slope) with
  the robot's reach much larger than the terrain's relief, r changes sign once on that window.
  The hand model is assumed: tip B is the second contact and the body touches nothing (checked
  against footing's sweep by compare.py, not here).
- the vertical solution (the lever rule) by numpy.linalg.solve of Sum F_y and Sum M with no
  horizontal forces, and its friction requirement max |f_i| / N_i;
- mu*, the least friction coefficient at which forces in both cones balance the weight, with
  scipy.optimize.linprog (HiGHS) over the four force components. min max_i |f_i| / N_i is a
  generalised fractional programme, not an LP: it is solved by the Dinkelbach-type iteration of
  Crouzeix, Ferland and Schaible, starting from the vertical solution: each step is one LP, four
  or five per pose on the sinusoid, one on a slope (where the vertical solution is optimal);
- the interval of internal forces lambda that keep both forces in their cones at the configured
  mu: two LPs (minimise and maximise lambda).

Run alone: /usr/bin/python3 bench/reference/scipy_per_pose.py examples/sinusoid.yaml --q 0:0.4:201
"""

import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import scenario as scenario_file  # noqa: E402  (first: it limits BLAS to one thread)

import numpy as np  # noqa: E402
from scipy.optimize import brentq, linprog  # noqa: E402


FIELDS = scenario_file.FIELDS


def normal_tangent(slope):
    """Outward unit normal and unit tangent (towards +x) of a graph of the given slope."""
    w = math.hypot(1.0, slope)
    return np.array([-slope / w, 1.0 / w]), np.array([1.0 / w, slope / w])


def rest_pose(s, h, dh, q):
    """Pitch, foot A, tip B and the centre of mass for foot A at x = q; None when r(beta) does not
    change sign over the window."""
    pa = np.array([q, h(q)])
    L, gamma = s.link, s.gamma

    def residual(beta):
        phi = beta + gamma
        return pa[1] + L * math.sin(phi) - h(pa[0] + L * math.cos(phi))

    theta_a = math.atan(dh(q))
    eps = 1e-9
    try:
        beta = brentq(residual, theta_a - math.pi / 2 + eps, theta_a + math.pi / 2 - eps)
    except ValueError:  # no sign change over the window: an even number of crossings, or none
        return None
    c, sn = math.cos(beta), math.sin(beta)
    rot = np.array([[c, -sn], [sn, c]])
    mid = pa - rot @ np.array([-s.spine / 2, -s.leg_a])  # the spine's middle M
    pb = mid + rot @ np.array([s.spine / 2, -s.leg_b])
    com = mid + rot @ np.array(s.com)
    return beta, pa, pb, com


def equilibrium_rows(s, pa, pb, com):
    """A_eq, b_eq for x = (F_Ax, F_Ay, F_Bx, F_By): Sum F = -W, Sum M about G = 0."""
    ra, rb = pa - com, pb - com
    a_eq = np.array([[1.0, 0.0, 1.0, 0.0],
                     [0.0, 1.0, 0.0, 1.0],
                     [-ra[1], ra[0], -rb[1], rb[0]]])
    b_eq = np.array([0.0, s.mass * s.gravity, 0.0])
    return a_eq, b_eq


def ratio(x, na, ta, nb, tb):
    """max_i |f_i| / N_i of the forces x, infinite when a normal force pulls."""
    worst = 0.0
    for n, t, f in ((na, ta, x[:2]), (nb, tb, x[2:])):
        normal = n @ f
        if normal <= 0:
            return math.inf
        worst = max(worst, abs(t @ f) / normal)
    return worst


def mu_star(a_eq, b_eq, x0, na, ta, nb, tb, weight, max_steps=50):
    """Least max_i |f_i|/N_i over the equilibria and the forces there, from the forces x0
    (Dinkelbach type); (None, None) when no equilibrium has both N_i >= 0.

    Step k solves  min z  s.t.  (+-f_i(x) - t_k N_i(x)) / w_i <= z,  N_i(x) >= 0,  z >= -1,
    equilibrium, with w_i = N_i(x_k) (the weight m g where x_k has no positive N_i), then
    t_{k+1} = ratio(x_{k+1}); it stops when the LP finds no improvement. z >= -1 keeps the LP
    bounded where squeezing the feet together without limit lowers both ratios.
    """
    x, t = x0, ratio(x0, na, ta, nb, tb)
    if not t < math.inf:
        t = 1e6
    zero = np.zeros(2)
    a_eq_z = np.hstack([a_eq, np.zeros((3, 1))])
    for _ in range(max_steps):
        wa, wb = na @ x[:2], nb @ x[2:]
        wa, wb = (wa if wa > 0 else weight), (wb if wb > 0 else weight)
        rows = []
        for sign in (1.0, -1.0):
            rows.append(np.concatenate([(sign * ta - t * na) / wa, zero, [-1.0]]))
            rows.append(np.concatenate([zero, (sign * tb - t * nb) / wb, [-1.0]]))
        rows.append(np.concatenate([-na, zero, [0.0]]))
        rows.append(np.concatenate([zero, -nb, [0.0]]))
        res = linprog(c=[0, 0, 0, 0, 1], A_ub=np.array(rows), b_ub=np.zeros(len(rows)),
                      A_eq=a_eq_z, b_eq=b_eq, bounds=[(None, None)] * 4 + [(-1.0, None)],
                      method="highs")
        if res.status == 2:  # no forces in the cones balance the weight, whatever the friction
            return None, None
        if res.status != 0:
            raise RuntimeError(f"linprog: {res.message}")
        x_next = res.x[:4]
        t_next = ratio(x_next, na, ta, nb, tb)
        if not t_next < t:  # no improvement: t is the optimum
            break
        x, t = x_next, t_next
        if res.fun > -1e-15:
            break
    return t, x


def lambda_interval(a_eq, b_eq, u, force_a0, mu, na, ta, nb, tb):
    """[lambda_lo, lambda_hi] at friction mu (None for an open end); None when empty."""
    zero = np.zeros(2)
    rows = [np.concatenate([ta - mu * na, zero]), np.concatenate([-ta - mu * na, zero]),
            np.concatenate([zero, tb - mu * nb]), np.concatenate([zero, -tb - mu * nb])]
    c = np.concatenate([u, zero])  # lambda = (F_A - F_A0) . u
    ends = []
    for sense in (1.0, -1.0):
        res = linprog(c=sense * c, A_ub=np.array(rows), b_ub=np.zeros(4), A_eq=a_eq, b_eq=b_eq,
                      bounds=[(None, None)] * 4, method="highs")
        if res.status == 2:
            return None
        if res.status == 3:
            ends.append(None)
            continue
        if res.status != 0:
            raise RuntimeError(f"linprog: {res.message}")
        ends.append(u @ res.x[:2] - u @ force_a0)
    return ends[0], ends[1]


def analyse(s, h, dh, q):
    """One pose: the row of FIELDS for foot A at x = q (all None where brentq has no bracket)."""
    pose = rest_pose(s, h, dh, q)
    if pose is None:
        return (None,) * len(FIELDS)
    beta, pa, pb, com = pose
    na, ta = normal_tangent(dh(pa[0]))
    nb, tb = normal_tangent(dh(pb[0]))
    weight = s.mass * s.gravity
    # The vertical solution: F_Ax = F_Bx = 0, Sum F_y = mg, Sum M about G = 0.
    ra, rb = np.linalg.solve(np.array([[1.0, 1.0], [pa[0] - com[0], pb[0] - com[0]]]),
                             np.array([weight, 0.0]))
    xv = np.array([0.0, ra, 0.0, rb])
    vert = (na @ xv[:2], ta @ xv[:2], nb @ xv[2:], tb @ xv[2:])
    mu_v = ratio(xv, na, ta, nb, tb)
    a_eq, b_eq = equilibrium_rows(s, pa, pb, com)
    mu_s, xs = mu_star(a_eq, b_eq, xv, na, ta, nb, tb, weight)
    u = (pb - pa) / np.linalg.norm(pb - pa)
    if xs is None:
        at_mu_star = (None,) * 5
    else:
        at_mu_star = (u @ (xs[:2] - xv[:2]), na @ xs[:2], ta @ xs[:2], nb @ xs[2:], tb @ xs[2:])
    interval = lambda_interval(a_eq, b_eq, u, xv[:2], s.mu, na, ta, nb, tb)
    lo, hi = interval if interval is not None else (None, None)
    return (beta, com[0], com[1], pb[0], pb[1], *vert, mu_v if mu_v < math.inf else None,
            mu_s, *at_mu_star, lo, hi)


def sweep(s, qs):
    """Every pose of qs, one after the other: a dict of FIELDS to numpy arrays (NaN for null)."""
    h, dh = scenario_file.terrain_functions(s, math)
    rows = [analyse(s, h, dh, float(q)) for q in qs]
    return {name: np.array([np.nan if r[i] is None else r[i] for r in rows], dtype=float)
            for i, name in enumerate(FIELDS)}


if __name__ == "__main__":
    scenario_file.run_alone(__doc__.split("\n")[0], sweep)

#!/usr/bin/python3
"""The sweep vectorised over all q at once with NumPy: the way an expert writes it.

- The rest pose: foot A at (q, h(q)); the angle phi = beta + gamma of the link A -> B solves
  r(phi) = y_A + L sin(phi) - h(x_A + L cos(phi)) = 0, r'(phi) = L cos(phi) + h'(x_B) L sin(phi).
  Newton's method runs on every q at once from phi_0 = atan2(h(q + L) - h(q), L) until no step
  exceeds 1e-14 rad (or 50 steps), then takes one more; a pose whose last step still exceeds
  1e-12 rad is reported as NaN. The hand model is assumed: tip B is the second contact and the
  body touches nothing (compare.py checks that against footing's sweep).
- Statics in closed form (docs/model.md section 4, docs/statics.md). The lever rule gives the vertical
  solution R_A = mg (x_B - x_G)/(x_B - x_A), R_B = mg - R_A; on the contact frames
  N_i0 = R_i n_iy, f_i0 = R_i t_iy. The equilibria are F_A = F_A0 + lambda u, F_B = F_B0 - lambda u,
  so N_i and f_i are affine in lambda:
      f_A = f_A0 + (u.t_A) lambda,  N_A = N_A0 + (u.n_A) lambda,
      f_B = f_B0 - (u.t_B) lambda,  N_B = N_B0 - (u.n_B) lambda.
  Each ratio |f_i|/N_i is quasi-convex in lambda where N_i > 0, and so is their maximum g. Its
  minimum, mu*, lies where one ratio vanishes (f_i = 0) or where the two are equal
  (f_A N_B - s f_B N_A = 0, s = +-1: two quadratics in lambda). g is evaluated at these at most
  six candidates and the least value taken: mu* and lambda at mu*, exact to rounding. This holds
  for two point contacts with the CoM between them, where mu* is attained at a finite lambda.
- At the configured mu, each cone gives two half-lines mu N_i -+ f_i >= 0 in lambda; their
  intersection is [lambda_lo, lambda_hi].

Run alone: /usr/bin/python3 bench/reference/numpy_vectorised.py examples/sinusoid.yaml --q 0:0.4:100001
"""

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import scenario as scenario_file  # noqa: E402  (first: it limits BLAS to one thread)

import numpy as np  # noqa: E402


FIELDS = scenario_file.FIELDS


def rest_pose(s, h, dh, q, tol=1e-14, max_steps=50):
    """pitch, foot A, tip B, centre of mass (arrays; NaN where Newton did not converge) and the
    number of Newton steps taken."""
    L, gamma = s.link, s.gamma
    xa, ya = q, h(q)
    phi = np.arctan2(h(xa + L) - ya, L)
    for steps in range(1, max_steps + 1):
        c, sn = np.cos(phi), np.sin(phi)
        xb = xa + L * c
        step = (ya + L * sn - h(xb)) / (L * c + dh(xb) * L * sn)
        phi = phi - step
        if np.max(np.abs(step)) <= tol:
            break
    c, sn = np.cos(phi), np.sin(phi)
    step = (ya + L * sn - h(xa + L * c)) / (L * c + dh(xa + L * c) * L * sn)
    phi = np.where(np.abs(step) <= 1e-12, phi - step, np.nan)
    beta = phi - gamma
    cb, sb = np.cos(beta), np.sin(beta)
    # The spine's middle M = p_A - R(beta) A_body, A_body = (-Ls/2, -L1); then B and G from M.
    mx = xa - (cb * (-s.spine / 2) - sb * (-s.leg_a))
    my = ya - (sb * (-s.spine / 2) + cb * (-s.leg_a))
    xb = mx + cb * (s.spine / 2) - sb * (-s.leg_b)
    yb = my + sb * (s.spine / 2) + cb * (-s.leg_b)
    gx = mx + cb * s.com[0] - sb * s.com[1]
    gy = my + sb * s.com[0] + cb * s.com[1]
    return beta, (xa, ya), (xb, yb), (gx, gy), steps + 1


def frame(slope):
    """Outward unit normal (nx, ny) and unit tangent (tx, ty) of a graph of the given slope."""
    w = np.hypot(1.0, slope)
    return (-slope / w, 1.0 / w), (1.0 / w, slope / w)


def quadratic_roots(c2, c1, c0):
    """Both real roots of c2 x^2 + c1 x + c0 (NaN where none), stable; a linear c2 = 0 gives one."""
    disc = c1 * c1 - 4 * c2 * c0
    root = np.sqrt(np.where(disc >= 0, disc, np.nan))
    qq = -0.5 * (c1 + np.copysign(root, c1))
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(c2 != 0, qq / c2, np.nan), np.where(qq != 0, c0 / qq, np.nan)


def statics(s, pa, pb, com, na, ta, nb, tb):
    weight = s.mass * s.gravity
    ra = weight * (pb[0] - com[0]) / (pb[0] - pa[0])
    rb = weight - ra
    na0, fa0, nb0, fb0 = ra * na[1], ra * ta[1], rb * nb[1], rb * tb[1]
    with np.errstate(divide="ignore", invalid="ignore"):
        mu_vertical = np.where((na0 > 0) & (nb0 > 0),
                               np.maximum(np.abs(fa0) / na0, np.abs(fb0) / nb0), np.nan)
    dx, dy = pb[0] - pa[0], pb[1] - pa[1]
    norm = np.hypot(dx, dy)
    ux, uy = dx / norm, dy / norm
    a_a, b_a = ux * ta[0] + uy * ta[1], ux * na[0] + uy * na[1]
    a_b, b_b = -(ux * tb[0] + uy * tb[1]), -(ux * nb[0] + uy * nb[1])

    with np.errstate(divide="ignore", invalid="ignore"):
        candidates = [-fa0 / a_a, -fb0 / a_b]
    for sign in (1.0, -1.0):  # f_A N_B - sign f_B N_A = 0
        c2 = a_a * b_b - sign * a_b * b_a
        c1 = fa0 * b_b + a_a * nb0 - sign * (fb0 * b_a + a_b * na0)
        c0 = fa0 * nb0 - sign * fb0 * na0
        candidates.extend(quadratic_roots(c2, c1, c0))
    lam = np.stack(candidates, axis=1)
    fa, nfa = fa0[:, None] + a_a[:, None] * lam, na0[:, None] + b_a[:, None] * lam
    fb, nfb = fb0[:, None] + a_b[:, None] * lam, nb0[:, None] + b_b[:, None] * lam
    with np.errstate(divide="ignore", invalid="ignore"):
        g = np.maximum(np.where(nfa > 0, np.abs(fa) / nfa, np.inf),
                       np.where(nfb > 0, np.abs(fb) / nfb, np.inf))
    g = np.where(np.isnan(lam), np.inf, g)
    best = np.argmin(g, axis=1)
    rows = np.arange(len(best))
    lam_star = lam[rows, best]
    mu_star = np.where(np.isfinite(g[rows, best]), g[rows, best], np.nan)

    # lambda interval at mu: alpha + beta lambda >= 0 for mu N_i - sign f_i, i = A, B.
    lo = np.full_like(ra, -np.inf)
    hi = np.full_like(ra, np.inf)
    empty = np.zeros(ra.shape, dtype=bool)
    for n0, f0, b, a in ((na0, fa0, b_a, a_a), (nb0, fb0, b_b, a_b)):
        for sign in (1.0, -1.0):
            alpha, beta = s.mu * n0 - sign * f0, s.mu * b - sign * a
            with np.errstate(divide="ignore", invalid="ignore"):
                end = -alpha / beta
            lo = np.where(beta > 0, np.maximum(lo, end), lo)
            hi = np.where(beta < 0, np.minimum(hi, end), hi)
            empty |= (beta == 0) & (alpha < 0)
    empty |= lo > hi
    lo = np.where(empty | np.isinf(lo), np.nan, lo)
    hi = np.where(empty | np.isinf(hi), np.nan, hi)

    return {"vertical_N_A": na0, "vertical_f_A": fa0, "vertical_N_B": nb0, "vertical_f_B": fb0,
            "vertical_mu_required": mu_vertical, "mu_star": mu_star, "lambda_at_mu_star": lam_star,
            "mu_star_N_A": na0 + b_a * lam_star, "mu_star_f_A": fa0 + a_a * lam_star,
            "mu_star_N_B": nb0 + b_b * lam_star, "mu_star_f_B": fb0 + a_b * lam_star,
            "lambda_lo": lo, "lambda_hi": hi}


def sweep(s, q):
    """Every pose of the array q at once: a dict of FIELDS to arrays (NaN for null)."""
    h, dh = scenario_file.terrain_functions(s, np)
    q = np.asarray(q, dtype=float)
    beta, pa, pb, com, steps = rest_pose(s, h, dh, q)
    na, ta = frame(dh(pa[0]))
    nb, tb = frame(dh(pb[0]))
    out = {"pitch": beta, "com_x": com[0], "com_y": com[1], "contact_B_x": pb[0],
           "contact_B_y": pb[1]}
    out.update(statics(s, pa, pb, com, na, ta, nb, tb))
    out["newton_steps"] = steps
    return out


if __name__ == "__main__":
    scenario_file.run_alone(__doc__.split("\n")[0], sweep, lambda out: f" ({out['newton_steps']} Newton steps)")

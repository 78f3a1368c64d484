"""footing's results drawn with matplotlib: each function draws on `ax` (default: a new figure's
axes) and returns the Axes.

    import footing, footing.plot
    s = footing.Scenario.builtin("sinusoid")
    footing.plot.friction(s, s.period() + (801,))      # μ* against q, where it holds shaded
    footing.plot.terrain(s, ax=...)                    # the terrain under it
    footing.plot.robot(s.pose(0.12))                   # the robot in its pose
    footing.plot.heat_map(s.map((0, 0.4, 81), "robot.leg_lengths[1]", (0.08, 0.16, 41)), s.mu[0])
"""

import numpy as np

# The columns friction() reads.
_FRICTION_COLUMNS = ["q", "status", "mu_star_A", "mu_star_B", "vertical_mu_required", "feasible"]


def _axes(ax):
    if ax is not None:
        return ax
    import matplotlib.pyplot as plt

    return plt.figure(figsize=(7, 3.2)).add_subplot()


def _runs(mask):
    """[(first, last)] index runs where mask is True."""
    edges = np.flatnonzero(np.diff(np.concatenate(([0], mask.astype(np.int8), [0]))))
    return list(zip(edges[::2], edges[1::2] - 1))


def friction(scenario, q, ax=None, table=None, threads=0):
    """μ* (the least friction that holds the pose) and the vertical solution's requirement
    against q, with the configured μ as a horizontal line and the q where the pose holds at it
    shaded. q: what Scenario.sweep takes; `table` a sweep already computed with at least the
    columns q, mu_star_A, mu_star_B, vertical_mu_required, feasible (then q is not swept)."""
    ax = _axes(ax)
    t = table if table is not None else scenario.sweep(q, columns=_FRICTION_COLUMNS,
                                                       threads=threads)
    x = t["q"]
    mu_a, mu_b = scenario.mu
    for lo, hi in _runs(t["feasible"]):
        # Each holding sample's half-spacing either side, so a single q still shows.
        left = x[lo] - (x[lo] - x[lo - 1]) / 2 if lo > 0 else x[lo]
        right = x[hi] + (x[hi + 1] - x[hi]) / 2 if hi + 1 < len(x) else x[hi]
        ax.axvspan(left, right, color="tab:green", alpha=0.15, lw=0)
    ax.plot([], [], color="tab:green", alpha=0.3, lw=8, label="holds at μ")
    if mu_a == mu_b:
        ax.plot(x, t["mu_star_A"], color="tab:blue", label="μ*")
        ax.axhline(mu_a, color="black", ls="--", lw=1, label=f"μ = {mu_a:g}")
    else:
        ax.plot(x, t["mu_star_A"], color="tab:blue", label="μ* at foot A")
        ax.plot(x, t["mu_star_B"], color="tab:cyan", label="μ* at foot B")
        ax.axhline(mu_a, color="black", ls="--", lw=1, label=f"μ_A = {mu_a:g}")
        ax.axhline(mu_b, color="grey", ls="--", lw=1, label=f"μ_B = {mu_b:g}")
    ax.plot(x, t["vertical_mu_required"], color="tab:orange", ls=":",
            label="vertical solution needs")
    ax.set_xlabel("q, x of foot A (m)")
    ax.set_ylabel("friction coefficient")
    ax.set_xlim(x[0], x[-1])
    finite = np.concatenate([v[np.isfinite(v)] for v in (t["mu_star_A"], t["mu_star_B"])]
                            + [np.array([mu_a, mu_b])])
    top = float(np.max(finite))
    vertical = t["vertical_mu_required"][np.isfinite(t["vertical_mu_required"])]
    if vertical.size:  # the vertical solution's peaks shown up to twice the rest's scale
        top = max(top, min(float(np.max(vertical)), 2 * top))
    ax.set_ylim(0, 1.3 * top)
    ax.legend(loc="upper center", ncol=4, fontsize="small", frameon=False)
    ax.set_title(f"Friction needed on {scenario.terrain}")
    return ax


def terrain(scenario, x_range=None, ax=None, max_step=1e-3):
    """The terrain's surface from x_range = (lo, hi) (default: one period around the scenario's
    q), the solid below it filled. World frame, m, equal scales."""
    ax = _axes(ax)
    lo, hi = x_range if x_range is not None else scenario.period()
    x, y = scenario.outline(lo, hi, max_step)
    bottom = float(np.min(y)) - 0.05 * max(float(np.ptp(y)), hi - lo)
    ax.fill_between(x, y, bottom, color="#c9b79c", lw=0)
    ax.plot(x, y, color="#6b5a3e", lw=1.2)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_aspect("equal", adjustable="datalim")
    return ax


def robot(pose, scenario=None, ax=None, margin=0.05):
    """The robot in its pose (spine, legs, hips, feet, centre of mass, contacts with their
    normals) over the terrain around it when `scenario` is given. World frame, m, equal scales."""
    ax = _axes(ax)
    if not pose.ok:
        ax.set_title(f"q = {pose.q:g} m: {pose.message}")
        return ax
    (h1, h2), (fa, fb) = pose.hips, pose.feet
    xs = [h1[0], h2[0], fa[0], fb[0]]
    lo, hi = min(xs) - margin, max(xs) + margin
    if scenario is not None:
        terrain(scenario, (lo, hi), ax=ax)
    ax.plot([h1[0], h2[0]], [h1[1], h2[1]], color="black", lw=3, solid_capstyle="round",
            label="spine")
    ax.plot([h1[0], fa[0]], [h1[1], fa[1]], color="tab:blue", lw=2, label="leg A")
    ax.plot([h2[0], fb[0]], [h2[1], fb[1]], color="tab:red", lw=2, label="leg B")
    ax.plot(*zip(h1, h2), "o", color="black", ms=4)
    ax.plot(*pose.com, "o", color="white", mec="black", ms=8, label="centre of mass")
    size = 0.25 * (hi - lo)
    for c in pose.contacts:
        ax.plot(*c.point, "s", color="tab:purple", ms=5)
        ax.annotate("", xy=(c.point[0] + 0.3 * size * c.normal[0],
                            c.point[1] + 0.3 * size * c.normal[1]),
                    xytext=c.point, arrowprops=dict(arrowstyle="->", color="tab:purple"))
    s = pose.statics
    extra = f", μ* = {s.mu_star:.4g}" if s is not None and isinstance(s.mu_star, float) else ""
    ax.set_title(f"q = {pose.q:g} m, β = {np.degrees(pose.pitch):.3f}°{extra}")
    ax.set_aspect("equal", adjustable="datalim")
    ax.legend(loc="upper right", fontsize="small")
    return ax


def heat_map(result, mu=None, ax=None, cmap="viridis"):
    """A map (Scenario.map's result) as a heat map of μ* over q and the varied key, with the
    contour μ* = mu (the configured friction: inside it the pose holds). NaN cells (no μ*)
    stay blank. Returns the Axes; its colour bar is on the same figure."""
    ax = _axes(ax)
    q, v, m = result["q"], result["values"], result["mu_star"]
    mesh = ax.pcolormesh(q, v, np.ma.masked_invalid(m), shading="nearest", cmap=cmap)
    ax.figure.colorbar(mesh, ax=ax, label="μ*")
    finite = m[np.isfinite(m)]
    # The contour where μ* crosses μ; a cell without μ* counts as above any μ (it never holds).
    if (mu is not None and len(q) > 1 and len(v) > 1 and finite.size
            and np.min(finite) < mu < max(np.max(finite), np.inf if finite.size < m.size else 0)):
        above = np.where(np.isfinite(m), m, 2 * max(mu, np.max(finite)))
        cs = ax.contour(q, v, above, levels=[mu], colors="white", linewidths=1.5)
        ax.clabel(cs, fmt=lambda level: f"μ = {mu:g}", fontsize="small")
        ax.plot([], [], color="white", label=f"μ* = μ = {mu:g}")
    ax.set_xlabel("q, x of foot A (m)")
    ax.set_ylabel(getattr(result, "key", "") or "value")
    ax.set_title("μ* over q and " + (getattr(result, "key", "") or "the value"))
    return ax

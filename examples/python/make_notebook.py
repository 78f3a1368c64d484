#!/usr/bin/python3
"""Writes footing_tour.ipynb from the cells below (the notebook is committed; run this after
changing them): /usr/bin/python3 examples/python/make_notebook.py"""

import os

import nbformat

HERE = os.path.dirname(os.path.abspath(__file__))

CELLS = [
    ("md", """# A tour of footing in Python

Load a seed case, sweep one terrain period, see where the robot holds, draw a pose, map μ* over a
leg length and simulate a slide. Run from this folder with the package on the path:
`PYTHONPATH=build/release/python` (docs/python.md). Figures are saved to `$FOOTING_FIGURES`
(default `figures/`)."""),
    ("code", """import os
import matplotlib.pyplot as plt
import numpy as np
import footing, footing.plot
from IPython.display import SVG, display

figures = os.environ.get("FOOTING_FIGURES", "figures")
os.makedirs(figures, exist_ok=True)
print(footing.__version__, footing.builtin_names())"""),
    ("md", "## A seed case and one period of its terrain"),
    ("code", """# The seed's sinusoid with less friction than its file gives, so that it does not hold everywhere.
s = footing.Scenario.from_file("../sinusoid.yaml").with_(**{"robot.friction.static": 0.2,
                                                            "robot.friction.kinetic": 0.15})
lo, hi = s.period()
table = s.sweep((lo, hi, 2001))           # every column, on all cores
holds = table["feasible"]
print(s, f"\\nq from {lo:g} to {hi:g} m: holds at mu = {s.mu[0]:g} on {holds.mean():.1%} of it")
print("largest mu*:", np.nanmax(table["mu_star_A"]), "at q =", table["q"][np.nanargmax(table["mu_star_A"])])"""),
    ("code", """fig, (top, bottom) = plt.subplots(2, 1, figsize=(8, 5.5), sharex=True,
                                 gridspec_kw={"height_ratios": [2, 1]})
footing.plot.friction(s, None, ax=top, table=table)
footing.plot.terrain(s, (lo, hi + s.spine_length), ax=bottom)
bottom.set_xlim(lo, hi)
fig.tight_layout()
fig.savefig(os.path.join(figures, "friction.png"), dpi=110, bbox_inches="tight")"""),
    ("md", "## One pose: its numbers, its free-body diagram and the robot over the terrain"),
    ("code", """p = s.pose(0.12)
st = p.statics
print(f"pitch {np.degrees(p.pitch):.4f} deg, mu* {st.mu_star:.6f}, lambda interval {st.lambda_interval}, "
      f"margin {st.margin:.4f} m, holds: {st.feasible}")
drawing = s.draw(0.12)
open(os.path.join(figures, "pose.svg"), "w").write(drawing)
display(SVG(drawing))"""),
    ("code", """ax = footing.plot.robot(p, s)
ax.figure.savefig(os.path.join(figures, "robot.png"), dpi=110, bbox_inches="tight")"""),
    ("md", "## μ* over q and the front leg's length"),
    ("code", """v = footing.Scenario.from_file("../zigzag_valley.yaml").with_(**{"robot.friction.static": 0.3,
                                                                 "robot.friction.kinetic": 0.2})
m = v.map((0.2, 0.45, 101), "robot.leg_lengths[1]", (0.08, 0.16, 41))
ax = footing.plot.heat_map(m, mu=v.mu[0])
ax.figure.savefig(os.path.join(figures, "map.png"), dpi=110, bbox_inches="tight")"""),
    ("md", "## A slide"),
    ("code", """d = footing.Scenario.from_file("../dynamics_sinusoid.yaml")
sim = d.simulate(q0=None, v0=0.0, t_end=3.0, samples_every=0.005)
print(sim)
for e in sim.events[:8]:
    print(f"  t = {e.t:.6f} s  {e.kind:<10} {e.detail}")
fig, axes = plt.subplots(3, 1, figsize=(8, 6), sharex=True)
axes[0].plot(sim.t, sim.q); axes[0].set_ylabel("q (m)")
axes[1].plot(sim.t, sim.qdot); axes[1].set_ylabel("q̇ (m/s)")
axes[2].plot(sim.t, sim.N_A, label="N_A"); axes[2].plot(sim.t, sim.N_B, label="N_B")
axes[2].set_ylabel("normal force (N)"); axes[2].set_xlabel("t (s)"); axes[2].legend()
for e in sim.events:
    if e.kind in ("stop", "stick"):
        for a in axes:
            a.axvline(e.t, color="grey", lw=0.5, ls=":")
axes[0].set_title(f"Sliding on {d.terrain}: {sim.status}")
fig.tight_layout()
fig.savefig(os.path.join(figures, "slide.png"), dpi=110, bbox_inches="tight")"""),
]


def main():
    nb = nbformat.v4.new_notebook()
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    nb.cells = [nbformat.v4.new_markdown_cell(text) if kind == "md" else nbformat.v4.new_code_cell(text)
                for kind, text in CELLS]
    nbformat.write(nb, os.path.join(HERE, "footing_tour.ipynb"))


if __name__ == "__main__":
    main()

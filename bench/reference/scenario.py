"""The parameters the Python references need, read from a footing scenario file (YAML).

Only what the hand model uses is read: the robot (spine, legs perpendicular to it, mass, centre of
mass, one friction coefficient for both feet), gravity, and a sinusoid or slope terrain. Defaults
are footing's (docs/scenario.md). Anything else the file sets that would change the answer is
refused rather than ignored.
"""

import math
import os
import sys
from dataclasses import dataclass

# One thread for NumPy's BLAS, so that single-thread comparisons are single-threaded; set here,
# before any of the scripts imports numpy.
for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import yaml  # noqa: E402

# glibc's malloc hands large freed blocks back to the kernel (mmap'd blocks at once, the heap's top
# beyond trim_threshold), so an array program that makes and drops arrays of 10^5 doubles touches
# fresh pages on every pass. On a virtual machine that returns freed guest memory to its host, a
# fresh page costs 7-10 us: NumPy's whole-array sweep of 10^5 poses then spends six sevenths of its
# time in page faults, and a figure depends on the allocator's state, not on the code. With these
# limits freed memory is kept and reused, as on a machine where touching a page is cheap. 32 MiB
# is mmap_threshold's largest value: a single array beyond it (a sweep of over 4.19 million
# doubles) is still mmap'd. (mmap_max=0 would cover every size, but it slows threaded code.)
REUSE_FREED_MEMORY = ("glibc.malloc.mmap_threshold=33554432:"
                      "glibc.malloc.trim_threshold=4294967296")


def reuse_freed_memory(fresh):
    """Re-runs this script, as it was started (sys.orig_argv), with REUSE_FREED_MEMORY in
    GLIBC_TUNABLES (which glibc reads only at start), or with it taken out when `fresh` (the
    --fresh-memory option); other tunables are kept. Returns the memory policy's name."""
    ours = REUSE_FREED_MEMORY.split(":")
    given = os.environ.get("GLIBC_TUNABLES", "")
    kept = [t for t in given.split(":") if t and t not in ours]
    wanted = ":".join(kept if fresh else kept + ours)
    if wanted != given:
        if wanted:
            os.environ["GLIBC_TUNABLES"] = wanted
        else:
            del os.environ["GLIBC_TUNABLES"]
        os.execv(sys.executable, sys.orig_argv)
    if fresh:
        return "the allocator's defaults (freed memory returned to the kernel)"
    return f"freed memory reused (GLIBC_TUNABLES={REUSE_FREED_MEMORY})"

# What both references compute per pose, named as footing's CSV columns (mu_star: both feet).
FIELDS = ("pitch", "com_x", "com_y", "contact_B_x", "contact_B_y", "vertical_N_A", "vertical_f_A",
          "vertical_N_B", "vertical_f_B", "vertical_mu_required", "mu_star", "lambda_at_mu_star",
          "mu_star_N_A", "mu_star_f_A", "mu_star_N_B", "mu_star_f_B", "lambda_lo", "lambda_hi")


def terrain_functions(s, lib):
    """h(x) and h'(x), written with lib's functions: math for scalars, numpy for arrays."""
    if s.terrain == "sinusoid":
        k = 2 * lib.pi / s.period
        return (lambda x: s.amplitude * lib.sin(k * x + s.phase) + s.offset,
                lambda x: s.amplitude * k * lib.cos(k * x + s.phase))
    t = lib.tan(s.slope_angle)
    return (lambda x: x * t), (lambda x: t + 0 * x)


@dataclass(frozen=True)
class Scenario:
    spine: float  # Ls, m
    leg_a: float  # L1, rear leg (foot A), m
    leg_b: float  # L2, front leg (foot B), m
    mass: float  # kg
    gravity: float  # m/s^2
    com: tuple  # (along the spine, along the spine normal) from the spine's middle, m
    mu: float  # static friction, both feet
    terrain: str  # "sinusoid" or "slope"
    amplitude: float = 0.0  # sinusoid: h = A sin(2 pi x / T + phase) + offset
    period: float = 1.0
    phase: float = 0.0
    offset: float = 0.0
    slope_angle: float = 0.0  # slope: h = x tan(angle)

    @property
    def link(self):
        """L_AB, the fixed distance from tip A to tip B (m)."""
        return math.hypot(self.spine, self.leg_b - self.leg_a)

    @property
    def gamma(self):
        """The body-frame angle of A -> B (rad); its world angle is pitch + gamma."""
        return math.atan2(-(self.leg_b - self.leg_a), self.spine)


def _pair(value, what):
    if isinstance(value, (int, float)):
        return float(value), float(value)
    if isinstance(value, list) and len(value) == 2:
        return float(value[0]), float(value[1])
    raise ValueError(f"{what}: expected a number or a pair, got {value!r}")


def _angle(table, key, default):
    if key + "_deg" in table:
        return math.radians(float(table[key + "_deg"]))
    if key in table:
        return float(table[key])
    return default


_ROBOT_KEYS = {"spine_length", "leg_lengths", "leg_min", "leg_max", "mass", "com_offset",
               "inertia", "friction"}


def load(path):
    with open(path, encoding="utf-8") as f:
        doc = yaml.safe_load(f) or {}
    robot = doc.get("robot", {}) or {}
    terrain = doc.get("terrain", {}) or {}
    unknown = set(robot) - _ROBOT_KEYS
    if unknown:
        raise ValueError(f"{path}: robot keys the references do not model: {sorted(unknown)}")
    legs = _pair(robot.get("leg_lengths", [0.10, 0.12]), "robot.leg_lengths")
    com = _pair(robot.get("com_offset", [0.0, 0.0]), "robot.com_offset")
    friction = (robot.get("friction", {}) or {}).get("static", 0.6)
    mu_a, mu_b = _pair(friction, "robot.friction.static")
    if mu_a != mu_b:
        raise ValueError(f"{path}: the references take one friction coefficient for both feet")
    kind = terrain.get("type", "slope")
    common = dict(spine=float(robot.get("spine_length", 0.30)), leg_a=legs[0], leg_b=legs[1],
                  mass=float(robot.get("mass", 1.0)), gravity=float(doc.get("gravity", 9.81)),
                  com=com, mu=mu_a, terrain=kind)
    if kind == "sinusoid":
        return Scenario(**common, amplitude=float(terrain.get("amplitude", 0.02)),
                        period=float(terrain.get("period", 0.40)),
                        phase=_angle(terrain, "phase", 0.0),
                        offset=float(terrain.get("offset", 0.01)))
    if kind == "slope":
        return Scenario(**common, slope_angle=_angle(terrain, "angle", math.radians(20.0)))
    raise ValueError(f"{path}: terrain type {kind!r}: the references model sinusoid and slope only")


def parse_range(text):
    """FROM:TO:COUNT as footing reads it: COUNT values, both ends included."""
    lo, hi, count = text.split(":")
    return float(lo), float(hi), int(count)


def grid(lo, hi, count):
    """The q values footing computes for FROM:TO:COUNT (the same arithmetic, so the same doubles)."""
    if count == 1:
        return [lo]
    return [lo + (hi - lo) * i / (count - 1) for i in range(count)]


def run_alone(description, sweep, summary=lambda out: ""):
    """A reference run by itself: SCENARIO --q FROM:TO:COUNT [--out FILE.csv]; sweep(s, q) gives
    a dict of FIELDS to arrays, written as CSV (footing's column names) or summarised."""
    import argparse
    import time

    import numpy as np

    ap = argparse.ArgumentParser(description=description)
    ap.add_argument("scenario")
    ap.add_argument("--q", required=True, help="FROM:TO:COUNT, as footing sweep")
    ap.add_argument("--out", help="CSV file (default: a summary on stdout)")
    args = ap.parse_args()
    s = load(args.scenario)
    q = np.array(grid(*parse_range(args.q)))
    t0 = time.perf_counter()
    out = sweep(s, q)
    dt = time.perf_counter() - t0
    if args.out:
        np.savetxt(args.out, np.column_stack([q] + [out[k] for k in FIELDS]), delimiter=",",
                   fmt="%.17g", header=",".join(("q",) + FIELDS), comments="")
    print(f"{len(q)} poses in {dt:.3f} s: {len(q) / dt:.0f} poses/s{summary(out)}")

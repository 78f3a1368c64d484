#!/usr/bin/python3
"""footing sweep against the two Python references on the same sweep: agreement and poses/second.

For each case (a scenario and a q range) it runs `footing sweep --threads 1` over COUNT poses,
writing NumPy's .npy (and, timed apart, only the compared columns to .npy, whose cells must be
the full run's bit for bit, and CSV), the vectorised NumPy reference on the same q (read
back from footing's .npy file, so the doubles are the same) and the per-pose SciPy reference on an evenly spaced subset of them. It keeps the rows where
the hand model holds (status ok, contact_B_feature B_tip, body_contact false: it says how many
it drops), checks that every reference value agrees with footing's to the tolerance of its field,
and prints poses per second of each and the ratios. With --hand-model (bench/hand_model.cpp,
built by the bench preset) it adds the floor: the same hand model as tight C++, one pose at a
time, timed in one process beside footing's library sweep of the same q (no process start, no
file), and checked against footing there.

  /usr/bin/python3 bench/reference/compare.py --footing build/release/footing
  /usr/bin/python3 bench/reference/compare.py --footing build/bench/footing \
      --hand-model build/bench/bench/hand_model
  /usr/bin/python3 bench/reference/compare.py --check-only      # a few hundred poses, no timing

--check-only also perturbs each compared footing value, one row at a time, by ten times its
tolerance and requires the comparison to catch every one. --perturb COLUMN=DELTA adds DELTA to a
footing column before comparing (the comparison must then fail). Exit status: 0 when everything
agrees, 3 when something disagrees (a reference, or footing's compared columns asked for alone),
2 for bad input.
"""

import argparse
import csv
import math
import os
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)
import scenario as scenario_file  # noqa: E402  (first: it limits BLAS to one thread)
import numpy_vectorised  # noqa: E402
import scipy_per_pose  # noqa: E402

import numpy as np  # noqa: E402

# The default cases: one sinusoid period (every pose there is B_tip with no body contact) and a
# stretch of the slope with unequal legs.
CASES = ("examples/sinusoid.yaml=0:0.4", "examples/slope_unequal_legs.yaml=-0.2:0.2")

# Compared fields: reference name, footing CSV column, kind of tolerance.
# Geometry to 1e-10 m or rad (footing's contact accuracy, docs/model.md section 3); friction ratios to
# 1e-9; forces and lambda to 1e-9 of the larger of m g and the value itself (footing's equilibrium
# accuracy, docs/model.md section 4).
TOLERANCE = {"geometry": 1e-10, "ratio": 1e-9, "force": 1e-9}
GEOMETRY, RATIO, FORCE = "geometry", "ratio", "force"
FIELDS = (("pitch", "pitch", GEOMETRY), ("com_x", "com_x", GEOMETRY), ("com_y", "com_y", GEOMETRY),
          ("contact_B_x", "contact_B_x", GEOMETRY), ("contact_B_y", "contact_B_y", GEOMETRY),
          ("vertical_N_A", "vertical_N_A", FORCE), ("vertical_f_A", "vertical_f_A", FORCE),
          ("vertical_N_B", "vertical_N_B", FORCE), ("vertical_f_B", "vertical_f_B", FORCE),
          ("vertical_mu_required", "vertical_mu_required", RATIO),
          ("mu_star", "mu_star_A", RATIO), ("mu_star", "mu_star_B", RATIO),
          ("lambda_at_mu_star", "lambda_at_mu_star", FORCE),
          ("mu_star_N_A", "mu_star_N_A", FORCE), ("mu_star_f_A", "mu_star_f_A", FORCE),
          ("mu_star_N_B", "mu_star_N_B", FORCE), ("mu_star_f_B", "mu_star_f_B", FORCE),
          ("lambda_lo", "lambda_lo", FORCE), ("lambda_hi", "lambda_hi", FORCE))


# The columns the references compute (and those that say where the hand model holds): footing
# asked for these alone computes only what they need, as a user who wants them would ask.
COMPARED_COLUMNS = ["q", "status", "contact_B_feature", "body_contact"] + [c for _, c, _ in FIELDS]


def run_footing(footing, scenario, lo, hi, count, out, columns=None):
    """Wall-clock seconds of one `footing sweep` run (process start to exit, `out` written)."""
    cmd = [footing, "sweep", scenario, "--q", f"{lo!r}:{hi!r}:{count}", "--threads", "1",
           "--quiet", "--out", out] + (["--columns", ",".join(columns)] if columns else [])
    t0 = time.perf_counter()
    done = subprocess.run(cmd, capture_output=True, text=True)
    dt = time.perf_counter() - t0
    if done.returncode != 0:
        sys.exit(f"compare: {' '.join(cmd)} exited {done.returncode}: {done.stderr.strip()}")
    return dt


def read_footing(path):
    """footing's .npy sweep as columns: numbers as floats (NaN: no value), words as str, flags
    as bools."""
    table = np.load(path)
    return {name: np.char.decode(table[name], "ascii") if table.dtype[name].kind == "S" else table[name]
            for name in table.dtype.names}


def allowed(tolerance, values):
    """The largest difference allowed from footing's values: max(absolute, relative x |value|)."""
    absolute, relative = tolerance
    return np.maximum(absolute, relative * np.nan_to_num(np.abs(values), nan=0.0))


def differences(reference, footing, rows, tolerances):
    """Per compared column: (largest |reference - footing|, where, how many rows disagree)."""
    out = {}
    for ref_name, column, _ in FIELDS:
        r, f = reference[ref_name], footing[column][rows]
        d = np.where(np.isnan(r) & np.isnan(f), 0.0, np.abs(r - f))
        d = np.where(np.isnan(r) != np.isnan(f), np.inf, d)  # null on one side only
        bad = int(np.count_nonzero(~(d <= allowed(tolerances[column], f))))
        worst = int(np.argmax(np.where(np.isnan(d), np.inf, d))) if len(d) else 0
        out[column] = (float(d[worst]) if len(d) else 0.0, worst, bad)
    return out


def mutations_caught(reference, footing, rows, tolerances):
    """Moves one of footing's values by ten times its tolerance, for each compared column at three
    rows (first, middle, last finite value), one at a time: how many the comparison catches, and
    how many were tried."""
    caught = tried = 0
    for _, column, _ in FIELDS:
        finite = np.flatnonzero(np.isfinite(footing[column][rows]))
        for k in (finite[[0, len(finite) // 2, -1]] if len(finite) else ()):
            bumped = dict(footing)
            bumped[column] = footing[column].copy()
            row = rows[k]
            bumped[column][row] += 10 * allowed(tolerances[column], footing[column][row])
            tried += 1
            caught += differences(reference, bumped, rows, tolerances)[column][2] > 0
    return caught, tried


def rate(poses, seconds):
    return poses / seconds if seconds > 0 else math.inf


def fmt_rate(x):
    return f"{x:,.0f}".replace(",", " ")


def run_hand_model(hand_model, scenario, lo, hi, count, repeats):
    """The C++ hand model's and footing's library figures in one process: ns per pose by name."""
    cmd = [hand_model, scenario, repr(lo), repr(hi), str(count), str(repeats)]
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"compare: {' '.join(cmd)} exited {done.returncode}: "
                 f"{(done.stdout + done.stderr).strip()}")
    return {k: float(v) for k, v in (line.split() for line in done.stdout.splitlines()[1:])}


def compare_case(case, footing, tmp, poses, scipy_poses, repeats, check_only, perturb,
                 hand_model=None):
    """One case: prints its tables; 0 when it agrees, 3 when not, 2 for bad input."""
    failed = False
    path, _, qrange = case.partition("=")
    lo, hi = (float(v) for v in qrange.split(":"))
    if not os.path.isabs(path) and not os.path.exists(path):
        path = os.path.join(ROOT, path)
    s = scenario_file.load(path)
    weight = s.mass * s.gravity
    tolerances = {c: (TOLERANCE[kind] * weight, TOLERANCE[kind]) if kind == FORCE
                  else (TOLERANCE[kind], 0.0) for _, c, kind in FIELDS}
    npy_path, csv_path = os.path.join(tmp, "sweep.npy"), os.path.join(tmp, "sweep.csv")
    some_path = os.path.join(tmp, "compared.npy")

    # The first footing run gives the rows and q; then the timed runs, interleaved (footing to
    # .npy, to .npy with the compared columns only, and to CSV, its 1-pose start-up, NumPy, SciPy)
    # so that each repetition sees the machine in the same state.
    t_footing = [run_footing(footing, path, lo, hi, poses, npy_path)]
    f = read_footing(npy_path)
    # The compared columns alone are the full rows' cells, bit for bit.
    t_some = [run_footing(footing, path, lo, hi, poses, some_path, COMPARED_COLUMNS)]
    some = read_footing(some_path)
    for column in COMPARED_COLUMNS:
        a, b = f[column], some[column]
        # Doubles compared as their bits: -0.0 is not 0.0 here, nor one NaN another.
        same = (np.array_equal(a.view(np.uint64), b.view(np.uint64)) if a.dtype.kind == "f"
                else np.array_equal(a, b))
        if not same:
            print(f"compare: {case}: footing's column {column} differs when asked for alone",
                  file=sys.stderr)
            failed = True
    for column, delta in perturb.items():
        f[column] = f[column] + delta
    valid = (f["status"] == "ok") & (f["contact_B_feature"] == "B_tip") & ~f["body_contact"]
    rows = np.flatnonzero(valid)
    if len(rows) == 0:
        print(f"compare: {case}: no pose where the hand model holds", file=sys.stderr)
        return 2
    q = f["q"][rows]
    # SciPy's poses: evenly spaced among the valid ones, each one of footing's own q.
    pick = np.linspace(0, len(rows) - 1, min(scipy_poses, len(rows)))
    pick = np.unique(np.round(pick).astype(int))

    t_csv, t_start, t_numpy, t_scipy = [], [], [], []
    for k in range(repeats):
        if k > 0:
            t_footing.append(run_footing(footing, path, lo, hi, poses, npy_path))
            t_some.append(run_footing(footing, path, lo, hi, poses, some_path, COMPARED_COLUMNS))
        if not check_only:
            t_csv.append(run_footing(footing, path, lo, hi, poses, csv_path))
            t_start.append(run_footing(footing, path, lo, lo, 1, os.path.join(tmp, "one.npy")))
        t0 = time.perf_counter()
        ref_numpy = numpy_vectorised.sweep(s, q)
        t_numpy.append(time.perf_counter() - t0)
        if k < (1 if check_only else 3):
            t0 = time.perf_counter()
            ref_scipy = scipy_per_pose.sweep(s, q[pick])
            t_scipy.append(time.perf_counter() - t0)

    d_numpy = differences(ref_numpy, f, rows, tolerances)
    d_scipy = differences(ref_scipy, f, rows[pick], tolerances)

    print(f"\n== {os.path.relpath(path, ROOT)}, q {lo:g} to {hi:g}: {len(rows)} of {poses} poses "
          f"with tip B on the terrain and no body contact"
          + ("" if len(rows) == poses else f" ({poses - len(rows)} dropped)"))
    print(f"   NumPy: {ref_numpy['newton_steps']} Newton steps; SciPy on {len(pick)} of them")
    print(f"   {'footing column':22} {'tolerance':>19} {'max |NumPy - footing|':>22}"
          f" {'max |SciPy - footing|':>22}")
    for _, column, _ in FIELDS:
        marks = []
        for d in (d_numpy, d_scipy):
            worst, _, bad = d[column]
            marks.append(f"{worst:.2e}" + (f" FAIL({bad})" if bad else ""))
            failed |= bad > 0
        absolute, relative = tolerances[column]
        tol = f"{absolute:.1e}" + (f", {relative:.0e} rel" if relative else "")
        print(f"   {column:22} {tol:>19} {marks[0]:>22} {marks[1]:>22}")

    if check_only:
        for name, ref, at in (("NumPy", ref_numpy, rows), ("SciPy", ref_scipy, rows[pick])):
            caught, tried = mutations_caught(ref, f, at, tolerances)
            print(f"   wrong footing values caught against {name}: {caught} of {tried}")
            failed |= caught != tried
        return 3 if failed else 0

    med_f, med_start = statistics.median(t_footing), statistics.median(t_start)
    med_csv, med_some = statistics.median(t_csv), statistics.median(t_some)
    med_n, med_s = statistics.median(t_numpy), statistics.median(t_scipy)
    r_f, r_f_net = rate(poses, med_f), rate(poses, med_f - med_start)
    r_n, r_s = rate(len(rows), med_n), rate(len(pick), med_s)
    print(f"\n   single thread, medians of {repeats} runs ({len(t_scipy)} for SciPy)")
    print(f"   {'':38} {'poses':>8} {'seconds':>9} {'poses/s':>11} {'footing/it':>11}")
    table = (("footing sweep CLI to .npy, wall clock", poses, med_f, r_f),
             ("  less process start (1-pose run)", poses, med_f - med_start, r_f_net),
             ("footing, the compared columns only", poses, med_some, rate(poses, med_some)),
             ("footing sweep CLI to CSV", poses, med_csv, rate(poses, med_csv)),
             ("NumPy vectorised", len(rows), med_n, r_n),
             ("SciPy per pose", len(pick), med_s, r_s))
    if hand_model:
        ns = run_hand_model(hand_model, path, lo, hi, poses, repeats)
        table += (("C++ hand model, in process, CPU time", poses, ns["hand_model_ns"] * poses * 1e-9,
                   1e9 / ns["hand_model_ns"]),
                  ("footing library sweep, same, CPU time", poses,
                   ns["footing_sweep_ns"] * poses * 1e-9, 1e9 / ns["footing_sweep_ns"]))
    for label, n, sec, r in table:
        print(f"   {label:38} {n:8d} {sec:9.3f} {fmt_rate(r):>11} {r_f / r:11.3g}")
    if hand_model:
        print(f"   per pose in process, compared columns: footing library sweep "
              f"{ns['footing_sweep_ns']:.0f} ns, C++ hand model {ns['hand_model_ns']:.0f} ns: "
              f"footing/hand model = {ns['footing_sweep_ns'] / ns['hand_model_ns']:.3g}× the time")
    r_csv, r_some = rate(poses, med_csv), rate(poses, med_some)
    print(f"   footing/NumPy = {r_f / r_n:.3g}, footing/SciPy = {r_f / r_s:.3g} "
          f"(poses per second, footing timed with its .npy write of every column and process "
          f"start; with CSV {r_csv / r_n:.3g} and {r_csv / r_s:.3g})")
    print(f"   the compared columns only (what the references compute, {len(COMPARED_COLUMNS)} "
          f"columns to .npy): footing/NumPy = {r_some / r_n:.3g}, footing/SciPy = {r_some / r_s:.3g}")

    return 3 if failed else 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog=__doc__.split("\n", 1)[1])
    ap.add_argument("--footing", default="build/release/footing", help="the footing binary")
    ap.add_argument("--case", action="append", metavar="SCENARIO=FROM:TO",
                    help=f"a scenario and a q range (repeatable; default {' and '.join(CASES)})")
    ap.add_argument("--poses", type=int, help="poses for footing and NumPy (default 100001)")
    ap.add_argument("--scipy-poses", type=int, help="poses for SciPy, a subset (default 2001)")
    ap.add_argument("--repeats", type=int, help="timed runs of each; medians (default 5, SciPy 3)")
    ap.add_argument("--hand-model", metavar="BIN",
                    help="the C++ hand model (bench/hand_model.cpp): adds the floor to the table")
    ap.add_argument("--check-only", action="store_true",
                    help="agreement only, 301 poses, no timing; also checks that wrong values fail")
    ap.add_argument("--perturb", action="append", default=[], metavar="COLUMN=DELTA",
                    help="add DELTA to footing's COLUMN before comparing")
    ap.add_argument("--fresh-memory", action="store_true",
                    help="time with glibc's default allocator limits, which return freed memory "
                         "to the kernel (default: freed memory reused, see scenario.py)")
    args = ap.parse_args()
    if not args.check_only:
        print(f"memory: {scenario_file.reuse_freed_memory(args.fresh_memory)}", flush=True)

    footing = args.footing
    if not os.path.isabs(footing) and not os.path.exists(footing):
        footing = os.path.join(ROOT, footing)
    if not os.access(footing, os.X_OK):
        print(f"compare: no footing binary at {args.footing}", file=sys.stderr)
        return 2
    hand_model = args.hand_model
    if hand_model and not os.path.isabs(hand_model) and not os.path.exists(hand_model):
        hand_model = os.path.join(ROOT, hand_model)
    if hand_model and not os.access(hand_model, os.X_OK):
        print(f"compare: no hand model binary at {args.hand_model}", file=sys.stderr)
        return 2
    poses = args.poses or (301 if args.check_only else 100001)
    scipy_poses = min(poses, args.scipy_poses or (301 if args.check_only else 2001))
    repeats = args.repeats or (1 if args.check_only else 5)
    perturb = {}
    for item in args.perturb:
        column, _, delta = item.partition("=")
        if column not in {c for _, c, _ in FIELDS}:
            print(f"compare: --perturb {item}: not a compared column", file=sys.stderr)
            return 2
        perturb[column] = float(delta)

    with tempfile.TemporaryDirectory(prefix="footing_compare_") as tmp:
        failed = False
        for case in args.case or CASES:
            code = compare_case(case, footing, tmp, poses, scipy_poses, repeats, args.check_only,
                                perturb, hand_model)
            if code == 2:
                return 2
            failed |= code != 0
    print("\nagreement: " + ("FAILED" if failed else "all fields within tolerance"))
    return 3 if failed else 0


if __name__ == "__main__":
    sys.exit(main())

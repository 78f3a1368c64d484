#!/usr/bin/python3
"""footing's Python package against the vectorised NumPy reference, in one Python process.

For each of compare.py's default cases (one sinusoid period, a stretch of the slope with unequal
legs) it times `scenario.sweep(numpy.linspace(FROM, TO, POSES), columns=...)` with the columns
the reference computes (and those saying where the hand model holds), on every core and on one
thread, and bench/reference/numpy_vectorised.py's sweep on the same q; it checks that both agree
(compare.py's tolerances) and prints poses per second and their ratio. Then the cost of one
`scenario.pose(q)` call beyond its analysis: pose(q) in a Python loop against the same analyses
run in one call (`_analyze_each`, the analysis pose() runs, with no Python call or result per q).

  PYTHONPATH=build/release/python /usr/bin/python3 bench/python_sweep.py
  PYTHONPATH=build/release/python /usr/bin/python3 bench/python_sweep.py --poses 20001 --repeats 3

It runs with freed memory kept for reuse unless given --fresh-memory (bench/reference/scenario.py,
REUSE_FREED_MEMORY: where a fresh page is dear, NumPy's whole-array temporaries would be timed, not
its arithmetic). Each figure is the least time of --repeats runs, the runs of each kind interleaved. footing/NumPy is poses per second over poses per second, each counted
on the poses it was given (NumPy gets only those where the hand model holds; on these cases, all).
"""

import argparse
import os
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(HERE, "reference"))
import compare  # noqa: E402  (imports scenario first: one BLAS thread for NumPy)
import numpy_vectorised  # noqa: E402
import scenario as scenario_file  # noqa: E402

import footing  # noqa: E402
import numpy as np  # noqa: E402


def least_time(repeats, run):
    """The least wall-clock time of `repeats` runs: on a shared machine the steadiest figure
    (other work only ever adds time)."""
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        run()
        times.append(time.perf_counter() - t0)
    return min(times)


def sweep_case(case, poses, repeats):
    path, _, qrange = case.partition("=")
    lo, hi = (float(v) for v in qrange.split(":"))
    path = os.path.join(ROOT, path)
    s = footing.Scenario.from_file(path)
    ref = scenario_file.load(path)
    q = np.linspace(lo, hi, poses)
    columns = compare.COMPARED_COLUMNS
    table = s.sweep(q, columns=columns)
    valid = (table["status"] == "ok") & (table["contact_B_feature"] == "B_tip") & ~table["body_contact"]
    rows = np.flatnonzero(valid)
    # Agreement first: the timings compare the same numbers.
    weight = ref.mass * ref.gravity
    tolerances = {c: (compare.TOLERANCE[k] * weight, compare.TOLERANCE[k]) if k == compare.FORCE
                  else (compare.TOLERANCE[k], 0.0) for _, c, k in compare.FIELDS}
    d = compare.differences(numpy_vectorised.sweep(ref, q[rows]), table, rows, tolerances)
    bad = {c: v for c, v in d.items() if v[2]}
    if bad:
        sys.exit(f"python_sweep: {case}: footing and NumPy disagree on {sorted(bad)}")

    threads = os.cpu_count()
    runs = {"all": lambda: s.sweep(q, columns=columns),
            "one": lambda: s.sweep(q, columns=columns, threads=1),
            "full": lambda: s.sweep(q),
            "numpy": lambda: numpy_vectorised.sweep(ref, q[rows])}
    least = {k: float("inf") for k in runs}
    for _ in range(repeats):  # interleaved, so that each sees the machine in the same states
        for k, run in runs.items():
            least[k] = min(least[k], least_time(1, run))
    t_all, t_one, t_full, t_numpy = least["all"], least["one"], least["full"], least["numpy"]
    r_numpy = len(rows) / t_numpy
    print(f"\n== {os.path.relpath(path, ROOT)}, q {lo:g} to {hi:g}: {poses} poses "
          f"({len(rows)} where the hand model holds), least of {repeats} runs")
    print(f"   {'':48} {'seconds':>9} {'poses/s':>12} {'/ NumPy':>8}")
    for label, n, t in ((f"scenario.sweep, compared columns, {threads} threads", poses, t_all),
                        ("scenario.sweep, compared columns, 1 thread", poses, t_one),
                        (f"scenario.sweep, every column, {threads} threads", poses, t_full),
                        ("numpy_vectorised.sweep (one thread)", len(rows), t_numpy)):
        r = n / t
        rate = f"{r:,.0f}".replace(",", " ")
        print(f"   {label:48} {t:9.4f} {rate:>12} {r / r_numpy:8.3g}")
    return s, q


def pose_overhead(s, q, repeats, label):
    values = [float(x) for x in q]
    t_each = t_pose = float("inf")
    for _ in range(3 * repeats):  # interleaved; short runs, so more of them
        t_each = min(t_each, least_time(1, lambda: s._analyze_each(q)))
        t_pose = min(t_pose, least_time(1, lambda: [s.pose(x) for x in values]))
    n = len(q)
    print(f"   {label:34} analysis {1e6 * t_each / n:7.3f} µs, pose(q) {1e6 * t_pose / n:7.3f} µs: "
          f"{1e6 * (t_pose - t_each) / n:6.3f} µs a call beyond the analysis")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog=__doc__.split("\n", 1)[1])
    ap.add_argument("--poses", type=int, default=100001, help="poses a sweep (default 100001)")
    ap.add_argument("--pose-calls", type=int, default=20001,
                    help="pose(q) calls timed (default 20001)")
    ap.add_argument("--repeats", type=int, default=7, help="timed runs; the least (default 7)")
    ap.add_argument("--fresh-memory", action="store_true",
                    help="time with glibc's default allocator limits, which return freed memory "
                         "to the kernel (default: freed memory reused, see "
                         "bench/reference/scenario.py)")
    args = ap.parse_args()
    memory = scenario_file.reuse_freed_memory(args.fresh_memory)
    print(f"footing {footing.__version__} from {os.path.dirname(footing.__file__)}, "
          f"{os.cpu_count()} cores, NumPy {np.__version__}; memory: {memory}")
    for case in compare.CASES:
        s, q = sweep_case(case, args.poses, args.repeats)
        print("   one pose(q) at a time:")
        fine = np.linspace(q[0], q[-1], args.pose_calls)
        shuffled = np.random.default_rng(1).permutation(fine)
        pose_overhead(s, fine, args.repeats, "along the range, in order")
        pose_overhead(s, shuffled, args.repeats, "the same q, shuffled")
    return 0


if __name__ == "__main__":
    sys.exit(main())

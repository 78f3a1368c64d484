"""Ctrl-C stops a long sweep: SIGINT to a Python process in the middle of one raises
KeyboardInterrupt there soon after (between blocks), and the process can go on."""

import os
import signal
import subprocess
import sys
import time

PROGRAM = r"""
import footing, sys, time
s = footing.Scenario.builtin("zigzag_fourier")
print("sweeping", flush=True)
t0 = time.perf_counter()
try:
    s.sweep((0.0, 50.0, 20_000_000), columns=["mu_star_A"])
    print("finished", flush=True)
except KeyboardInterrupt:
    print(f"interrupted {time.perf_counter() - t0:.3f}", flush=True)
# The scenario is usable after the interruption.
print(len(s.sweep((0.0, 0.1, 11), columns=["q"])["q"]), flush=True)
"""


def test_sigint_interrupts_a_big_sweep():
    p = subprocess.Popen([sys.executable, "-c", PROGRAM], stdout=subprocess.PIPE, text=True,
                         env=os.environ)
    assert p.stdout.readline() == "sweeping\n"
    time.sleep(1.0)  # well inside the sweep: 20 million poses take minutes
    p.send_signal(signal.SIGINT)
    # Finishing instead would take minutes: the timeout is the hang guard, not a speed bound.
    out, _ = p.communicate(timeout=120)
    lines = out.split()
    assert lines[0] == "interrupted", out
    assert lines[-1] == "11"

"""The installed package (run by ctest as python.Install.ImportsFromThePrefix after
install.Package has run `cmake --install` into PREFIX): it imports from PREFIX, not from the
build tree, with its stubs, and computes.

    PYTHONPATH=PREFIX/lib/python3.11/site-packages /usr/bin/python3 tests/python/installed.py PREFIX
"""

import os
import sys

import footing

prefix = os.path.realpath(sys.argv[1])
package = os.path.dirname(os.path.realpath(footing.__file__))
if not package.startswith(prefix + os.sep):
    sys.exit(f"footing imported from {package}, not from under {prefix}")
for name in ("__init__.pyi", "_footing.pyi", "plot.pyi", "py.typed", "plot.py"):
    if not os.path.exists(os.path.join(package, name)):
        sys.exit(f"{name} is not installed in {package}")
pose = footing.Scenario.builtin("slope_equal_legs").pose()
# On a slope of θ with the feet on one face, μ* = tan θ (docs/model.md §7).
import math

theta = math.radians(20)
if not (pose.ok and abs(pose.statics.mu_star - math.tan(theta)) < 1e-12):
    sys.exit(f"mu* on the 20° slope: {pose.statics.mu_star}, not tan 20° = {math.tan(theta)}")
print(f"footing {footing.__version__} imports from {package}")

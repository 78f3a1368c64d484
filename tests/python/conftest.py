"""What the Python package's tests share: the command line to compare with, the examples and a
temporary folder. ctest sets FOOTING_CLI (the footing binary) and PYTHONPATH (the build tree's
python/ folder); run by hand:

    PYTHONPATH=build/release/python FOOTING_CLI=build/release/footing \
        /usr/bin/python3 -m pytest tests/python
"""

import glob
import json
import os
import subprocess

import numpy as np
import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
EXAMPLES = sorted(glob.glob(os.path.join(ROOT, "examples", "*.yaml")))
CLI = os.environ.get("FOOTING_CLI", os.path.join(ROOT, "build", "release", "footing"))


def run_cli(*args, check=True):
    """The command line's exit code, standard output and standard error."""
    done = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True)
    if check and done.returncode != 0:
        raise AssertionError(f"footing {' '.join(map(str, args))}: {done.stderr}")
    return done.returncode, done.stdout, done.stderr


def cli_json(*args):
    return json.loads(run_cli(*args)[1])


def cli_npy(tmp_path, *args):
    out = tmp_path / "out.npy"
    run_cli(*args, "--quiet", "--out", out)
    return np.load(out)


def same_bits(a, b):
    """Two float arrays hold the same doubles, bit for bit (−0.0 is not 0.0, NaN payloads count)."""
    a, b = np.ascontiguousarray(a, dtype=np.float64), np.ascontiguousarray(b, dtype=np.float64)
    return a.shape == b.shape and np.array_equal(a.view(np.uint64), b.view(np.uint64))


def assert_table_is_npy(table, npy):
    """A sweep's dict of arrays holds the .npy file's cells: numbers bit for bit, flags equal,
    words equal to the byte strings' text."""
    assert list(table) == list(npy.dtype.names)
    for name in npy.dtype.names:
        column, expected = table[name], npy[name]
        kind = npy.dtype[name].kind
        if kind == "f":
            assert same_bits(column, expected), name
        elif kind == "S":
            assert np.array_equal(column, np.char.decode(expected, "ascii")), name
        else:
            assert column.dtype == np.bool_ and np.array_equal(column, expected), name


@pytest.fixture(params=EXAMPLES, ids=lambda p: os.path.basename(p)[:-5])
def example(request):
    return request.param

"""footing: exact statics and dynamics of a two-legged planar robot on terrain.

    import footing
    s = footing.Scenario.from_file("examples/sinusoid.yaml")
    p = s.pose(0.12)                                # attributes, p.to_dict(), p.statics.mu_star
    table = s.sweep(numpy.linspace(0, 0.4, 4001))   # {column name: NumPy array}

Scenario loads a scenario as the command line does (a file, YAML text, a dict or keywords, then
overrides as --set takes them); its methods run the library: pose, draw, sweep, map, simulate.
footing.plot draws their results with matplotlib. docs/python.md is the guide.
"""

import numbers as _numbers
import os as _os

import numpy as _np

from . import _footing
from ._footing import Contact, Event, LegLoad, Pose, ScenarioError, Simulation, Statics
from ._values import nest as _nest
from ._values import yaml_document as _yaml_document
from ._values import yaml_value as _yaml_value

__version__ = _footing.__version__
__all__ = ["Scenario", "ScenarioError", "Pose", "Statics", "Contact", "LegLoad", "Simulation",
           "Event", "Drawing", "MapResult", "SWEEP_COLUMNS", "builtin_names", "scenario_keys"]

#: Every sweep column, in the order of the full row: (name, kind), kind "number", "flag" or "word".
SWEEP_COLUMNS = tuple(tuple(c) for c in _footing._sweep_columns())
_BUILTIN = dict(_footing._builtin_scenarios())


def builtin_names():
    """The names of the built-in scenarios: the seed cases of examples/ (sinusoid,
    zigzag_valley, ...), for Scenario.builtin."""
    return sorted(_BUILTIN)


def scenario_keys():
    """Every scenario key, as `footing scenario-keys` documents it: a list of dicts with key,
    type, unit, default, applies (the terrain types it applies to; "" for all) and doc."""
    return _footing._scenario_keys()


class Drawing(str):
    """SVG text that Jupyter shows as a picture (str subclass: write it to a .svg file)."""

    def _repr_svg_(self):
        return str(self)


class MapResult(dict):
    """scenario.map's result: a dict of arrays. "q" (N,) and "values" (M,) are the grid's axes;
    "mu_star", "margin", "vertical_mu_required" (float, M x N: NaN where a value does not exist,
    margin +inf where the support interval has no finite end), "feasible" and "ok" (bool, M x N)
    hold row i = values[i], column j = q[j]. Attribute `key` is the varied key."""

    key = ""


def _as_range(q):
    """(from, to, count) of a range given as a tuple or "FROM:TO:COUNT", or None for a list."""
    if isinstance(q, str):
        text = q
    elif (isinstance(q, tuple) and len(q) == 3 and isinstance(q[2], _numbers.Integral)
          and not isinstance(q[2], bool)):
        text = f"{float(q[0])!r}:{float(q[1])!r}:{int(q[2])}"
    else:
        return None
    try:
        return _footing._parse_range(text)
    except ValueError as e:
        raise ValueError(f"q {text}: {e}") from None


def _columns_text(columns):
    if columns is None:
        return ""
    if isinstance(columns, str):
        columns = [c.strip() for c in columns.split(",")]
    columns = list(columns)
    if not columns:
        raise ValueError("columns: an empty list (None: every column)")
    return ",".join(columns)


class Scenario(_footing.Scenario):
    """A scenario (robot, terrain, gravity, q, dynamics settings) loaded and compiled.

    Scenario() is the built-in default (a 20° slope); Scenario(**keys) builds one from scenario
    keys: nested dicts (robot={"mass": 1.0}) or dotted keys (**{"robot.mass": 1.0}).
    Scenario.from_file, from_yaml, from_dict and builtin load the others. Every key, value and
    rule is checked as the command line checks it: bad input raises ScenarioError (a
    ValueError) with the command line's message and its key and line. `footing scenario-keys`
    (or footing.scenario_keys()) lists the keys.
    """

    def __init__(self, **keys):
        if keys:
            _footing.Scenario.__init__(self, None, _yaml_document(keys), "keyword arguments", "",
                                       [])
        else:
            _footing.Scenario.__init__(self, None, None, "", "", [])

    @classmethod
    def _make(cls, file, text, source, directory, overrides):
        s = cls.__new__(cls)
        _footing.Scenario.__init__(s, file, text, source, directory, list(overrides))
        return s

    @classmethod
    def from_file(cls, path):
        """Loads a scenario file (YAML) as `footing pose PATH` does; its relative paths
        (terrain.file) are read from its folder. ScenarioError names the file, line and key."""
        return cls._make(_os.fspath(path), None, "", "", [])

    @classmethod
    def from_yaml(cls, text, source="YAML text", directory="."):
        """Loads a scenario from YAML text. `source` names it in messages; relative paths in it
        are read from `directory`."""
        return cls._make(None, str(text), str(source), _os.fspath(directory), [])

    @classmethod
    def from_dict(cls, keys, source="dict", directory="."):
        """Loads a scenario from a dict of scenario keys as a file holds them ({"robot":
        {"mass": 1.0}, "terrain": {"type": "sinusoid"}}; dotted keys also fold in)."""
        return cls._make(None, _yaml_document(dict(keys)), str(source), _os.fspath(directory), [])

    @classmethod
    def builtin(cls, name):
        """A built-in seed case by name (footing.builtin_names(): the files of examples/)."""
        if name not in _BUILTIN:
            raise ValueError(f"no built-in scenario '{name}'; there are {', '.join(builtin_names())}")
        return cls._make(None, _BUILTIN[name], f"{name}.yaml", "", [])

    def with_(self, **changes):
        """A changed copy: each KEY=VALUE applied as `--set KEY=VALUE` applies it, after this
        scenario's own overrides, and checked the same way (ScenarioError with the same message).
        Keys are dotted scenario keys, given with ** for the dots and brackets:
        s.with_(**{"robot.leg_lengths": [0.1, 0.15], "robot.leg_lengths[1]": 0.12}). A str value
        is YAML text, as --set takes it; numbers, lists and dicts are written as YAML."""
        file, text, source, directory, overrides = self._origin
        extra = [f"{k}={_yaml_value(v)}" for k, v in changes.items()]
        return type(self)._make(file, text, source, directory, list(overrides) + extra)

    def __repr__(self):
        return f"Scenario({self.source!r}, {self.terrain!r})" + (
            f" with {', '.join(self.overrides)}" if self.overrides else "")

    def draw(self, q=None, width=820):
        """The free-body diagram of the pose at q as SVG text (a Drawing, which Jupyter shows):
        terrain, robot, CoM and weight, normals, friction cones at the configured μ, the
        vertical and μ* solutions, the λ interval, scales. As `footing draw` writes it."""
        return Drawing(self._draw(q, int(width)))

    def sweep(self, q, columns=None, threads=0, progress=None, block=256):
        """The full analysis at every q, as `footing sweep --out FILE.npy` computes it, returned
        as a dict {column name: 1-D NumPy array}, in column order.

        q: any 1-D array-like of x of foot A (m), or a range (from, to, count) (count an int;
        count values from `from` to `to` inclusive, as --q FROM:TO:COUNT, the same doubles), or
        the text "FROM:TO:COUNT".
        columns: a list (or comma-separated text) of column names, in the order wanted (default
        None: every column, footing.SWEEP_COLUMNS). Fewer columns compute less; their cells are
        the full analysis's.
        threads: 0 uses every core; the result is the same bits for any count. The GIL is
        released while it runs; Ctrl-C stops it between blocks of `block` rows
        (KeyboardInterrupt). progress: None or a callable progress(done, total), called between
        blocks. Memory: the result's arrays and a few blocks per thread.

        Columns (docs/cli.md has each one's meaning):
          q (m); status ('ok', 'no_pose'); pitch (rad, nose up > 0); com_x, com_y, foot_A_x,
          foot_A_y, contact_B_x, contact_B_y (m); contact_B_feature ('B_tip', 'B_leg', 'A_leg',
          'spine', 'A_tip'); body_contact (bool); seed_case ('' or the zig-zag case);
          vertical_N_A, vertical_f_A, vertical_N_B, vertical_f_B (the vertical solution's normal
          and tangential forces on each foot's contact frame, N); vertical_mu_required;
          mu_star_A, mu_star_B (μ* per foot; equal when the feet's μ are); lambda_at_mu_star (N);
          mu_star_N_A, mu_star_f_A, mu_star_N_B, mu_star_f_B (N); feasible (bool: holds at the
          configured μ); lambda_lo, lambda_hi (N); support_lo, support_hi, margin (m); dV (N),
          d2V (N/m); tilt_down, tilt_up (rad).
        Numbers are float64 with NaN where a value does not exist (no pose, an open end) and
        margin +inf where the support interval has no finite end; flags are bool (False where
        missing); words are str arrays ('' where missing). The cells are the .npy file's, bit for
        bit (its byte strings as str)."""
        names = _columns_text(columns)
        r = _as_range(q)
        if r is not None:
            raw = self._sweep_range(r[0], r[1], r[2], names, int(threads), int(block), progress)
        else:
            values = _np.asarray(q, dtype=float)
            if values.ndim == 0:
                values = values.reshape(1)
            if values.ndim != 1:
                raise ValueError(f"q must be one-dimensional, not of shape {values.shape}")
            raw = self._sweep_list(values, names, int(threads), int(block), progress)
        out = {}
        for name, kind, array, words in raw:
            if kind == "word":
                table = _np.array([""] + list(words))
                array = table[array.astype(_np.int16) + 1]
            out[name] = array
        return out

    def map(self, q, key, values, threads=0, progress=None, block=256):
        """μ*, feasibility and margin on a grid over q and one scenario key, as `footing map`
        computes them: a MapResult (dict) with axes "q" (N,) and "values" (M,) and M x N arrays
        "mu_star" (μ* as the factor on the configured μ; NaN: none), "feasible", "margin" (m),
        "vertical_mu_required" and "ok" (a pose exists); row i is values[i], column j is q[j].

        q and values: ranges (from, to, count) or "FROM:TO:COUNT". key: a scenario key
        (robot.leg_lengths, robot.leg_lengths[1], terrain.gap, ...), each value set as --set
        sets it (ScenarioError naming "values KEY=VALUE" for a bad one, before any point is
        computed). threads, progress and Ctrl-C as in sweep."""
        qr, vr = _as_range(q), _as_range(values)
        if qr is None or vr is None:
            raise ValueError("map: q and values must be ranges (from, to, count) or "
                             "'FROM:TO:COUNT'")
        raw = self._map(tuple(qr), str(key), tuple(vr), int(threads), int(block), progress)
        out = MapResult(q=_footing._range_values(*qr), values=_footing._range_values(*vr))
        out.update(raw)
        out.key = str(key)
        return out

    def simulate(self, q0=None, v0=0.0, t_end=None, samples_every=None):
        """The robot sliding from the rest pose at q0 (m; default the scenario's q) with
        q̇ = v0 (m/s) until t_end (s; default the scenario's dynamics.t_end), as
        `footing simulate` runs it: a footing.Simulation with arrays t (s), q (m), v = qdot
        (m/s), N_A, N_B (N), energy (J), stuck (bool), the list of events (Event: t, kind,
        detail), status and message. samples_every: the sample interval, s (None: 0.01 as the
        command line; 0: samples at the events only). Kinetic friction while sliding, static
        at rest; the scenario's dynamics.* settings. Bad arguments raise ScenarioError."""
        if t_end is None:
            t_end = self.t_end
            if not t_end > 0:
                raise ValueError("simulate: t_end is needed (the scenario sets no dynamics.t_end)")
        every = 0.01 if samples_every is None else float(samples_every)
        return self._simulate(None if q0 is None else float(q0), float(v0), float(t_end), every)


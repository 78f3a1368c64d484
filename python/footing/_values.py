"""Python values as the YAML text the scenario reader takes (the VALUE of --set KEY=VALUE)."""

import json
import math
import numbers


def yaml_value(value):
    """The YAML text of one value: a str is taken as YAML text already, as --set takes it
    ("cylinders", "[0.1, 0.15]"); numbers are written to read back to the same double; bools as
    true/false; None as null; sequences and mappings in YAML's flow style."""
    if isinstance(value, str):
        return value
    if isinstance(value, bool):
        return "true" if value else "false"
    if value is None:
        return "null"
    if isinstance(value, numbers.Integral):
        return str(int(value))
    if isinstance(value, numbers.Real):
        v = float(value)
        if math.isnan(v):
            return ".nan"
        if math.isinf(v):
            return ".inf" if v > 0 else "-.inf"
        return repr(v)
    if isinstance(value, dict):
        return "{" + ", ".join(f"{json.dumps(str(k))}: {_nested(v)}" for k, v in value.items()) + "}"
    if hasattr(value, "tolist"):  # a NumPy array or scalar
        return yaml_value(value.tolist())
    try:
        items = list(value)
    except TypeError:
        raise TypeError(f"a scenario value must be a number, text, list or dict, not "
                        f"{type(value).__name__}") from None
    return "[" + ", ".join(_nested(v) for v in items) + "]"


def _nested(value):
    # Inside a flow collection a text is quoted, so that commas and brackets stay its own.
    return json.dumps(value) if isinstance(value, str) else yaml_value(value)


def yaml_document(keys):
    """A mapping of scenario keys (nested dicts, or dotted keys such as "robot.mass") as one YAML
    flow document."""
    return yaml_value(nest(keys))


def nest(keys):
    """Dotted keys ("robot.mass": 1) folded into nested dicts ({"robot": {"mass": 1}})."""
    out = {}
    for key, value in keys.items():
        parts = str(key).split(".")
        at = out
        for p in parts[:-1]:
            at = at.setdefault(p, {})
            if not isinstance(at, dict):
                raise TypeError(f"{key}: {p} is given both as a value and as a map")
        if isinstance(value, dict) and isinstance(at.get(parts[-1]), dict):
            at[parts[-1]].update(value)
        else:
            at[parts[-1]] = value
    return out

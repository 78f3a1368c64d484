"""The package's surface: its type stubs name what the modules hold, and every public class,
method and property says what it does (help() reads these)."""

import ast
import inspect
import os

import footing
import footing._footing
import footing.plot

PACKAGE = os.path.dirname(footing.__file__)


def stub_names(module_file):
    """{class name: set of member names but __init__} and the set of functions of a .pyi file."""
    tree = ast.parse(open(os.path.join(PACKAGE, module_file)).read())
    classes, functions = {}, set()
    for node in tree.body:
        if isinstance(node, ast.ClassDef):
            classes[node.name] = set()
            for n in node.body:
                if isinstance(n, ast.FunctionDef) and not n.name.startswith("__"):
                    classes[node.name].add(n.name)
                elif isinstance(n, ast.AnnAssign) and isinstance(n.target, ast.Name):
                    classes[node.name].add(n.target.id)
        elif isinstance(node, ast.FunctionDef):
            functions.add(node.name)
    return classes, functions


def own_members(cls):
    """Members defined on the class itself, not on object or pybind11's base."""
    return {name for name in vars(cls) if not (name.startswith("__") and name.endswith("__"))}


def test_the_core_stubs_are_the_core_modules_members():
    classes, functions = stub_names("_footing.pyi")
    for name, members in classes.items():
        cls = getattr(footing._footing, name)
        runtime = own_members(cls)
        if name == "ScenarioError":  # attributes set on each instance
            continue
        assert members == runtime, (name, members ^ runtime)
    runtime_functions = {n for n, v in vars(footing._footing).items()
                         if callable(v) and not inspect.isclass(v) and not n.startswith("__")}
    assert functions == runtime_functions


def test_the_package_stubs_are_the_packages_members():
    classes, functions = stub_names("__init__.pyi")
    for name in ("Scenario", "Drawing"):
        assert classes[name] == own_members(getattr(footing, name)), name
    assert functions == {n for n in footing.__all__ if inspect.isfunction(getattr(footing, n))}
    _, plots = stub_names("plot.pyi")
    assert plots == {n for n, v in vars(footing.plot).items()
                     if inspect.isfunction(v) and not n.startswith("_")}


def test_every_public_thing_has_a_docstring():
    missing = []
    for module in (footing, footing._footing, footing.plot):
        for name, value in vars(module).items():
            if name.startswith("_") or not (callable(value) or inspect.isclass(value)):
                continue
            if not (value.__doc__ or "").strip():
                missing.append(f"{module.__name__}.{name}")
            if inspect.isclass(value):
                for member, attr in vars(value).items():
                    if member.startswith("_"):
                        continue
                    doc = getattr(attr, "__doc__", None)
                    if not (doc or "").strip():
                        missing.append(f"{module.__name__}.{name}.{member}")
    assert not missing


def test_help_of_sweep_tells_columns_units_and_conventions():
    doc = " ".join(footing.Scenario.sweep.__doc__.split())
    for word in ("mu_star_A", "tilt_up", "NaN", "+inf", "(m)", "(N)", "threads", "KeyboardInterrupt",
                 "bit for bit"):
        assert word in doc, word

"""The binding surface: every public name of pivotplan._core has a docstring and a stub."""
import ast
from pathlib import Path

import pivotplan as pp
from pivotplan import _core

STUB = Path(pp.__file__).with_name("_core.pyi")


def _public(obj):
    return [n for n in dir(obj) if not n.startswith("_")]


def test_every_binding_has_a_docstring():
    missing = []
    for name in _public(_core):
        obj = getattr(_core, name)
        if not (getattr(obj, "__doc__", None) or "").strip():
            missing.append(name)
        if isinstance(obj, type) and not issubclass(obj, BaseException):
            is_enum = hasattr(obj, "__members__")
            for attr in _public(obj):
                if is_enum and attr in ("name", "value"):
                    continue  # pybind11's own enum properties
                member = getattr(obj, attr)
                if isinstance(member, (int, float, str)) or type(member) is obj:
                    continue  # enum values, constants
                if not (getattr(member, "__doc__", None) or "").strip():
                    missing.append(f"{name}.{attr}")
    assert not missing, f"bindings without a docstring: {missing}"


def test_stub_lists_every_public_binding():
    tree = ast.parse(STUB.read_text())
    stubbed = {n.name for n in tree.body if isinstance(n, (ast.ClassDef, ast.FunctionDef))}
    stubbed |= {t.id for n in tree.body if isinstance(n, ast.Assign) for t in n.targets
                if isinstance(t, ast.Name)}
    stubbed |= {n.target.id for n in tree.body if isinstance(n, ast.AnnAssign)}
    missing = sorted(set(_public(_core)) - stubbed)
    assert not missing, (f"_core.pyi is missing {missing}: regenerate it with "
                         "pybind11-stubgen pivotplan._core (see README)")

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
                         "python scripts/gen_stubs.py (see README)")


def _stub_classes():
    tree = ast.parse(STUB.read_text())
    return [n for n in tree.body if isinstance(n, ast.ClassDef)]


def test_stub_static_methods_are_static_at_runtime():
    # A method the package adds in Python (RobotModel.mesh_summary) is an instance method; the
    # generator alone wrote it as a @staticmethod taking the robot.
    wrong = []
    for c in _stub_classes():
        cls = getattr(_core, c.name, None)
        for f in (n for n in c.body if isinstance(n, ast.FunctionDef)):
            static = any(isinstance(d, ast.Name) and d.id == "staticmethod"
                         for d in f.decorator_list)
            runtime = vars(cls).get(f.name) if cls is not None else None
            if runtime is not None and static != isinstance(runtime, staticmethod):
                wrong.append(f"{c.name}.{f.name}")
    assert not wrong, f"_core.pyi: static in the stub and not at runtime, or back: {wrong}"
    robot = pp.RobotModel.default()
    assert robot.mesh_summary() == pp.RobotModel.mesh_summary(robot)


def test_stub_arguments_defaulting_to_none_accept_none():
    def optional(a):
        return (a is None or (isinstance(a, ast.Constant) and a.value is None)
                or (isinstance(a, ast.BinOp) and isinstance(a.op, ast.BitOr)
                    and (optional(a.left) or optional(a.right)))
                or ast.unparse(a) == "typing.Any")
    wrong = []
    for c in _stub_classes():
        for f in (n for n in c.body if isinstance(n, ast.FunctionDef)):
            args = f.args.args[len(f.args.args) - len(f.args.defaults):]
            pairs = list(zip(args, f.args.defaults)) + list(zip(f.args.kwonlyargs,
                                                                  f.args.kw_defaults))
            for a, d in pairs:
                if isinstance(d, ast.Constant) and d.value is None and not optional(a.annotation):
                    wrong.append(f"{c.name}.{f.name}({a.arg}: {ast.unparse(a.annotation)})")
    assert not wrong, f"_core.pyi: None defaults on arguments typed without None: {wrong}"

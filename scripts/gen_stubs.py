"""Regenerate python/pivotplan/_core.pyi from the built extension.

    python scripts/gen_stubs.py          # needs pybind11-stubgen (pip install pybind11-stubgen)

pybind11-stubgen writes the stub; two things it cannot see are then put right:
- methods the package adds to _core classes in Python (pivotplan/__init__.py): a plain function
  on a class is an instance method, which the generator writes as a @staticmethod whose first
  argument is the instance;
- an argument whose default is None: the generator annotates it with the bound type alone
  (`acm: AllowedCollisionMatrix = None`), which type checkers refuse; it becomes `T | None`.
tests/test_bindings.py checks the committed stub for both.
"""
from __future__ import annotations

import os
import re
import subprocess
import sys
import tempfile
import types
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
STUB = ROOT / "python" / "pivotplan" / "_core.pyi"
_NONE_DEFAULT = re.compile(r"(\b\w+): ([A-Za-z_][\w.]*) = None\b")


def python_methods(core) -> dict[str, set[str]]:
    """Class name -> names of the plain Python functions set on that _core class."""
    out: dict[str, set[str]] = {}
    for cname in dir(core):
        cls = getattr(core, cname)
        if isinstance(cls, type):
            names = {n for n, v in vars(cls).items() if isinstance(v, types.FunctionType)}
            if names:
                out[cname] = names
    return out


def fix(text: str, methods: dict[str, set[str]]) -> str:
    lines = text.splitlines()
    out: list[str] = []
    cls = None
    for line in lines:
        m = re.match(r"class (\w+)", line)
        if m:
            cls = m.group(1)
        elif line and not line.startswith((" ", "\t")):
            cls = None
        d = re.match(r"    def (\w+)\((\w+)(: [^,)]*)?(,\s*|\))", line)
        if cls and d and d.group(1) in methods.get(cls, ()) and out and \
                out[-1].strip() == "@staticmethod":
            out.pop()  # an instance method: its first argument is self
            line = line[:d.start(2)] + "self" + line[d.end(3) if d.group(3) else d.end(2):]
        out.append(_NONE_DEFAULT.sub(lambda k: f"{k.group(1)}: {k.group(2)} | None = None"
                                     if k.group(2) not in ("typing.Any", "None") else k.group(0),
                                     line))
    return "\n".join(out) + "\n"


def main() -> int:
    sys.path.insert(0, str(ROOT / "python"))
    import pivotplan  # noqa: F401  (adds the Python-level methods)
    from pivotplan import _core
    with tempfile.TemporaryDirectory() as tmp:
        subprocess.run([sys.executable, "-m", "pybind11_stubgen", "pivotplan._core", "-o", tmp],
                       check=True, cwd=ROOT / "python",
                       env={**os.environ, "PYTHONPATH": str(ROOT / "python")})
        text = (Path(tmp) / "pivotplan" / "_core.pyi").read_text()
    STUB.write_text(fix(text, python_methods(_core)))
    print(f"wrote {STUB}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

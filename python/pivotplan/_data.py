"""Bundled data files (URDFs, scenes, the object knowledge base)."""
from __future__ import annotations

from pathlib import Path

_DATA_DIR = Path(__file__).resolve().parent / "data"


def data_path(name: str = "") -> Path:
    """Path of a bundled data file, e.g. ``data_path("urdf/donbot.urdf")``.

    Raises FileNotFoundError naming the file and what is available if it does not exist.
    """
    path = (_DATA_DIR / name).resolve()
    if _DATA_DIR not in path.parents and path != _DATA_DIR:
        raise ValueError(f"data_path: {name!r} points outside the bundled data directory")
    if not path.exists():
        available = sorted(str(p.relative_to(_DATA_DIR)) for p in _DATA_DIR.rglob("*") if p.is_file())
        raise FileNotFoundError(f"no bundled data file {name!r}; available: {', '.join(available)}")
    return path

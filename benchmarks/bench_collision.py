"""Run the collision benchmark of a CMake build dir and print its JSON.

Usage: python benchmarks/bench_collision.py BUILD_DIR [REPETITIONS]
       (e.g. build/dev; the executable is BUILD_DIR/cpp/bench_collision)
"""
from __future__ import annotations

import json
import pathlib
import subprocess
import sys


def main(argv: list[str]) -> int:
    if len(argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    exe = pathlib.Path(argv[1]) / "cpp" / "bench_collision"
    if not exe.exists():
        print(f"{exe} not found: build with -DPIVOTPLAN_BUILD_BENCH=ON", file=sys.stderr)
        return 2
    out = subprocess.run([str(exe), *argv[2:3]], check=True, capture_output=True, text=True)
    print(json.dumps(json.loads(out.stdout), indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

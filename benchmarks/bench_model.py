"""FK and Jacobian time per call for the default robot (C++), printed as JSON.

    python benchmarks/bench_model.py [--build-dir build/release]
Target (issue 2): FK of all links plus Jacobians of 10 frames under 5 us.
"""
from __future__ import annotations

import argparse
import json

from _runner import run_json

if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--build-dir")
    args = ap.parse_args()
    print(json.dumps(run_json("bench_kinematics", args.build_dir)))

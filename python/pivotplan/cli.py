"""The ``pivotplan`` command line."""
from __future__ import annotations

import argparse
import sys

import numpy as np


def _cmd_model(args: argparse.Namespace) -> int:
    """Load a robot, print its chain, joint limits and a forward-kinematics check."""
    import pivotplan as pp

    if args.urdf:
        model = pp.RobotModel.from_urdf(args.urdf, args.root, args.tip)
    else:
        model = pp.RobotModel.default()
    if model.dof == 0:
        raise ValueError(f"{args.urdf}: the chain {model.root} -> {model.tip} has no moving "
                         f"joints (--root and --tip must be different links with a joint "
                         f"between them)")
    print(f"robot: {model.source}")
    print(f"chain: {model.root} -> {model.tip}, {model.dof} dofs")
    print(f"{'joint':24s} {'type':11s} {'lower':>9s} {'upper':>9s} {'vel':>6s}")
    for name, kind, lo, hi, v in zip(model.joint_names, model.joint_types, model.lower,
                                     model.upper, model.velocity_limits):
        print(f"{name:24s} {kind:11s} {lo:9.3f} {hi:9.3f} {v:6.2f}")
    q = np.zeros(model.dof)
    X = model.forward_kinematics(q, model.tip)
    print(f"X_W{model.tip} at q = 0: p = {np.array2string(X[:3, 3], precision=4)}")
    # Check the Jacobian against central differences of FK (the same test the suite runs).
    rng = np.random.default_rng(0)
    lo = np.where(np.isfinite(model.lower), model.lower, -np.pi)
    hi = np.where(np.isfinite(model.upper), model.upper, np.pi)
    q = rng.uniform(np.maximum(lo, -2.0), np.minimum(hi, 2.0))
    J = model.jacobian(q, model.tip)
    h = 1e-6
    Jfd = np.zeros((3, model.dof))
    for i in range(model.dof):
        dq = np.zeros(model.dof)
        dq[i] = h
        Jfd[:, i] = (model.forward_kinematics(q + dq, model.tip)[:3, 3]
                     - model.forward_kinematics(q - dq, model.tip)[:3, 3]) / (2 * h)
    err = float(np.abs(J[:3] - Jfd).max())
    print(f"Jacobian vs finite differences at a random q: max error {err:.2e}")
    return 0 if err < 1e-6 else 1


def build_parser() -> argparse.ArgumentParser:
    from . import __version__
    from ._args import nonempty
    from .experiments import EXPERIMENTS, load

    parser = argparse.ArgumentParser(
        prog="pivotplan",
        description="Planning and grasp control for shelf replenishment by gripper pivoting.")
    parser.add_argument("--version", action="version", version=f"pivotplan {__version__}")
    parser.add_argument("--debug", action="store_true",
                        help="show the Python traceback of an error (default: one line)")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")

    p = sub.add_parser("model", help="print a robot's chain, limits and a kinematics check")
    p.add_argument("--urdf", help="URDF file (default: the bundled robot)")
    p.add_argument("--root", default="map", type=nonempty, help="root link (with --urdf)")
    p.add_argument("--tip", default="tool_frame", type=nonempty, help="tip link (with --urdf)")
    p.set_defaults(func=_cmd_model)

    try:
        from . import demo as _demo
    except ImportError:
        _demo = None
    if _demo is not None:
        p = sub.add_parser("demo", help=_demo.HELP)
        _demo.add_arguments(p)
        p.set_defaults(func=_demo.run)

    from .views import command as _view
    p = sub.add_parser("view", help=_view.HELP)
    _view.add_arguments(p)
    p.set_defaults(func=_view.run)

    from .io import emulate as _emulate
    p = sub.add_parser("emulate", help=_emulate.HELP)
    _emulate.add_arguments(p)
    p.set_defaults(func=_emulate.run)

    from .rt import execute_rt as _execute
    p = sub.add_parser("execute", help=_execute.HELP)
    _execute.add_arguments(p)
    p.set_defaults(func=_execute.run)

    from . import calibrate as _calibrate
    p = sub.add_parser("calibrate", help=_calibrate.HELP)
    _calibrate.add_arguments(p)
    p.set_defaults(func=_calibrate.run)

    pe = sub.add_parser("experiment", help="run one of the paper's experiments")
    esub = pe.add_subparsers(dest="experiment", metavar="NAME")
    for name in EXPERIMENTS:
        mod = load(name)
        ep = esub.add_parser(name, help=mod.HELP)
        ep.set_defaults(experiment_name=name)
        mod.add_arguments(ep)
        ep.set_defaults(func=mod.run)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if not hasattr(args, "func"):
        parser.print_help()
        return 2
    try:
        return int(args.func(args) or 0)
    except KeyboardInterrupt:
        print("pivotplan: interrupted", file=sys.stderr)
        return 130
    except Exception as exc:  # every error is one line on stderr (--debug: the traceback)
        if getattr(args, "debug", False):
            raise
        message = exc.args[0] if isinstance(exc, KeyError) and exc.args else exc
        print(f"pivotplan: error: {type(exc).__name__ if not str(message) else ''}{message}",
              file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
